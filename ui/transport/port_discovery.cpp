#include "transport/port_discovery.hpp"

#include <QDir>
#include <QRegularExpression>
#include <QSerialPortInfo>
#include <algorithm>

namespace ers::transport {

QStringList availablePorts() {
    QStringList ports;
    for (const QSerialPortInfo& info : QSerialPortInfo::availablePorts()) ports << info.systemLocation();
    const QDir dev("/dev");
    for (const QString& name : dev.entryList({"rfcomm*", "ttyUSB*", "ttyACM*"}, QDir::System | QDir::Files)) {
        ports << dev.absoluteFilePath(name);
    }
    ports.removeDuplicates();
    ports.sort();
    return ports;
}

QString portFamily(const QString& device) {
    static const QRegularExpression re("^(/dev/(?:ttyUSB|ttyACM|rfcomm))\\d+$");
    auto m = re.match(device);
    return m.hasMatch() ? m.captured(1) : QString();
}

QString findReplacementPort(const QString& lost, const QStringList& available) {
    const QString family = portFamily(lost);
    if (family.isEmpty()) return {};
    QString best;
    int best_number = 1 << 30;
    for (const QString& p : available) {
        if (p == lost || portFamily(p) != family) continue;
        int n = p.mid(family.size()).toInt();
        if (n < best_number) {
            best_number = n;
            best = p;
        }
    }
    return best;
}

}  // namespace ers::transport
