#include "transport/tcp_transport.hpp"

namespace ers::transport {

QString TcpSettings::validate() const {
    if (host.isEmpty()) return "no host given";
    if (port < 1 || port > 65535) return QString("port %1 is not in 1-65535").arg(port);
    return {};
}

void TcpSettings::save(QSettings& s, const QString& group) const {
    s.beginGroup(group);
    s.setValue("host", host);
    s.setValue("port", port);
    s.setValue("auto_reconnect", auto_reconnect);
    s.endGroup();
}

TcpSettings TcpSettings::load(QSettings& s, const QString& group) {
    TcpSettings out;
    s.beginGroup(group);
    out.host = s.value("host", out.host).toString();
    out.port = s.value("port", out.port).toInt();
    out.auto_reconnect = s.value("auto_reconnect", out.auto_reconnect).toBool();
    s.endGroup();
    return out;
}

TcpTransport::TcpTransport(TcpSettings settings, QObject* parent)
    : Transport(parent), settings_(std::move(settings)) {
    reconnect_timer_.setInterval(kReconnectInterval);
    reconnect_timer_.setSingleShot(true);
    connect(&reconnect_timer_, &QTimer::timeout, this, &TcpTransport::connectNow);
    socket_.setSocketOption(QAbstractSocket::LowDelayOption, 1);
    connect(&socket_, &QTcpSocket::readyRead, this, [this] { emit bytesReceived(socket_.readAll()); });
    connect(&socket_, &QTcpSocket::connected, this, [this] {
        last_error_.clear();
        emit opened(endpoint());
    });
    connect(&socket_, &QTcpSocket::disconnected, this, [this] {
        emit closed(endpoint() + ": disconnected");
        if (wanted_open_ && settings_.auto_reconnect) reconnect_timer_.start();
    });
    connect(&socket_, &QTcpSocket::errorOccurred, this, [this](QAbstractSocket::SocketError) {
        QString why = endpoint() + ": " + socket_.errorString();
        if (why != last_error_) {
            last_error_ = why;
            emit errorOccurred(why);
        }
        if (wanted_open_ && settings_.auto_reconnect &&
            socket_.state() == QAbstractSocket::UnconnectedState) {
            reconnect_timer_.start();
        }
    });
}

TcpTransport::~TcpTransport() {
    wanted_open_ = false;
    socket_.disconnect(this);
    socket_.abort();
}

bool TcpTransport::open() {
    if (QString why = settings_.validate(); !why.isEmpty()) {
        emit errorOccurred(why);
        return false;
    }
    wanted_open_ = true;
    socket_.abort();
    connectNow();
    return true;
}

void TcpTransport::connectNow() {
    if (!wanted_open_ || socket_.state() != QAbstractSocket::UnconnectedState) return;
    socket_.connectToHost(settings_.host, static_cast<quint16>(settings_.port));
}

void TcpTransport::close() {
    wanted_open_ = false;
    reconnect_timer_.stop();
    socket_.disconnectFromHost();
    if (socket_.state() != QAbstractSocket::UnconnectedState) socket_.abort();
}

void TcpTransport::reopen() {
    if (!wanted_open_) return;
    socket_.abort();  // emits disconnected -> reconnect timer
    if (!reconnect_timer_.isActive()) reconnect_timer_.start();
}

bool TcpTransport::isOpen() const {
    return socket_.state() == QAbstractSocket::ConnectedState;
}

QString TcpTransport::endpoint() const {
    return QString("%1:%2").arg(settings_.host).arg(settings_.port);
}

void TcpTransport::write(const QByteArray& bytes) {
    if (isOpen()) socket_.write(bytes);
}

}  // namespace ers::transport
