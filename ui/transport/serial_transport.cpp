#include "transport/serial_transport.hpp"

#include <QFileInfo>

#include "transport/port_discovery.hpp"

namespace ers::transport {

QList<int> SerialSettings::supportedBaudRates() {
    return {9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600};
}

QString SerialSettings::validate() const {
    if (device.isEmpty()) return "no serial device chosen";
    if (!supportedBaudRates().contains(baud)) {
        QStringList rates;
        for (int r : supportedBaudRates()) rates << QString::number(r);
        return QString("baud %1 is not one of %2").arg(baud).arg(rates.join(", "));
    }
    return {};
}

void SerialSettings::save(QSettings& s, const QString& group) const {
    s.beginGroup(group);
    s.setValue("device", device);
    s.setValue("baud", baud);
    s.setValue("auto_reconnect", auto_reconnect);
    s.setValue("follow_renamed_device", follow_renamed_device);
    s.endGroup();
}

SerialSettings SerialSettings::load(QSettings& s, const QString& group) {
    SerialSettings out;
    s.beginGroup(group);
    out.device = s.value("device", out.device).toString();
    out.baud = s.value("baud", out.baud).toInt();
    out.auto_reconnect = s.value("auto_reconnect", out.auto_reconnect).toBool();
    out.follow_renamed_device = s.value("follow_renamed_device", out.follow_renamed_device).toBool();
    s.endGroup();
    if (!supportedBaudRates().contains(out.baud)) out.baud = SerialSettings{}.baud;
    return out;
}

SerialTransport::SerialTransport(SerialSettings settings, QObject* parent)
    : Transport(parent), settings_(std::move(settings)) {
    reconnect_timer_.setInterval(kReconnectInterval);
    connect(&reconnect_timer_, &QTimer::timeout, this, &SerialTransport::onReconnectTimer);
}

SerialTransport::~SerialTransport() {
    close();
}

bool SerialTransport::tryOpen(const QString& device, QString* why) {
    if (!QFileInfo::exists(device)) {
        *why = device + ": no such device";
        return false;
    }
    auto port = std::make_unique<QSerialPort>();
    port->setPortName(device);
    if (!port->open(QIODevice::ReadWrite)) {
        *why = device + ": cannot open: " + port->errorString();
        return false;
    }
    // Apply after opening (QSerialPort applies to the open descriptor) and check each took.
    bool ok = port->setBaudRate(settings_.baud) && port->setDataBits(QSerialPort::Data8) &&
              port->setParity(QSerialPort::NoParity) && port->setStopBits(QSerialPort::OneStop) &&
              port->setFlowControl(QSerialPort::NoFlowControl);
    if (!ok) {
        *why = device + ": cannot apply " + QString::number(settings_.baud) + " 8N1: " + port->errorString();
        port->close();
        return false;
    }
    // Bytes queued before we opened (a robot talking to nobody) are stale: drop them.
    port->clear(QSerialPort::AllDirections);
    port->clearError();
    connect(port.get(), &QSerialPort::readyRead, this, [this] {
        if (port_) emit bytesReceived(port_->readAll());
    });
    connect(port.get(), &QSerialPort::errorOccurred, this, &SerialTransport::onError);
    port_ = std::move(port);
    return true;
}

bool SerialTransport::open() {
    if (QString why = settings_.validate(); !why.isEmpty()) {
        emit errorOccurred(why);
        return false;
    }
    close();
    wanted_open_ = true;
    QString why;
    if (tryOpen(settings_.device, &why)) {
        last_error_.clear();
        emit opened(endpoint());
        return true;
    }
    last_error_ = why;
    emit errorOccurred(why);
    if (settings_.auto_reconnect) reconnect_timer_.start();
    return false;
}

void SerialTransport::close() {
    const bool was_open = port_ != nullptr;
    wanted_open_ = false;
    reconnect_timer_.stop();
    if (port_) {
        port_->disconnect(this);
        port_->close();
        port_.reset();
    }
    if (was_open) emit closed("closed");
}

void SerialTransport::reopen() {
    if (!wanted_open_) return;
    if (port_) {
        port_->disconnect(this);
        port_->close();
        port_.reset();
        emit closed("reopening");
    }
    onReconnectTimer();
    if (!port_ && settings_.auto_reconnect) reconnect_timer_.start();
}

bool SerialTransport::isOpen() const {
    return port_ && port_->isOpen();
}

QString SerialTransport::endpoint() const {
    return QString("%1 @ %2 8N1").arg(settings_.device).arg(settings_.baud);
}

void SerialTransport::write(const QByteArray& bytes) {
    if (port_ && port_->isOpen()) port_->write(bytes);
}

void SerialTransport::onError(QSerialPort::SerialPortError error) {
    if (error == QSerialPort::NoError || error == QSerialPort::TimeoutError) return;
    const QString message = settings_.device + ": " + (port_ ? port_->errorString() : QString("error"));
    if (error == QSerialPort::ResourceError || error == QSerialPort::PermissionError ||
        error == QSerialPort::DeviceNotFoundError) {
        // The device went away (unplugged, rfcomm released, pty master closed): close and keep looking.
        if (port_) {
            port_->disconnect(this);
            port_->close();
            port_.reset();
        }
        emit closed(message);
        if (wanted_open_ && settings_.auto_reconnect) reconnect_timer_.start();
    }
    emit errorOccurred(message);
}

void SerialTransport::onReconnectTimer() {
    if (port_ || !wanted_open_) {
        reconnect_timer_.stop();
        return;
    }
    QString why;
    QString device = settings_.device;
    bool ok = tryOpen(device, &why);
    if (!ok && settings_.follow_renamed_device && !QFileInfo::exists(device)) {
        QString other = findReplacementPort(device, availablePorts());
        if (!other.isEmpty() && tryOpen(other, &why)) {
            settings_.device = other;  // remembered: the next open() uses the new name
            ok = true;
        }
    }
    if (ok) {
        reconnect_timer_.stop();
        last_error_.clear();
        emit opened(endpoint());
    } else if (why != last_error_) {
        last_error_ = why;
        emit errorOccurred(why);
    }
}

}  // namespace ers::transport
