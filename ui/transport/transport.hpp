#pragma once
// A byte transport to the robot: the serial port of paper 2.1's Bluetooth RS-232C link, or TCP. It only moves
// bytes (STYLE 5): framing, heartbeats and retries are core/link's, wired by RobotLink (robot_link.hpp).
//   transport->write(bytes);  connect(transport, &Transport::bytesReceived, ...);
//
// Thread-safety: a Transport is a QObject used from the thread it lives in; cross-thread calls go through
// queued connections or QMetaObject::invokeMethod.

#include <QByteArray>
#include <QObject>
#include <QString>

namespace ers::transport {

class Transport : public QObject {
    Q_OBJECT
  public:
    using QObject::QObject;
    ~Transport() override = default;

    /// Opens with the settings given at construction or by the subclass's configure(). Returns false and
    /// emits errorOccurred with a message naming the device when it cannot open now; with auto-reconnect on,
    /// it keeps trying in the background.
    virtual bool open() = 0;
    virtual void close() = 0;
    /// Closes and opens again (the link supervisor lost heartbeats though the OS says the port is fine).
    virtual void reopen() = 0;
    virtual bool isOpen() const = 0;
    /// What it is connected to, e.g. "/dev/rfcomm0 @ 115200 8N1" or "127.0.0.1:5760".
    virtual QString endpoint() const = 0;
    /// Queues bytes for sending; dropped when closed (the supervisor retries what matters).
    virtual void write(const QByteArray& bytes) = 0;

  signals:
    void bytesReceived(const QByteArray& bytes);
    void opened(const QString& endpoint);
    void closed(const QString& reason);
    void errorOccurred(const QString& message);
};

}  // namespace ers::transport
