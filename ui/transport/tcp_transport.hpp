#pragma once
// The TCP transport (QTcpSocket): a robot reachable over TCP/IP (the paper's future work), or
// `ers-robot-sim --tcp PORT`, which listens on 127.0.0.1. Same bytes as the serial link; reconnects by
// itself.
//   TcpTransport robot({.host = "127.0.0.1", .port = 5760});  robot.open();
//
// Thread-safety: as Transport.

#include <QSettings>
#include <QTcpSocket>
#include <QTimer>
#include <chrono>
#include <memory>

#include "transport/transport.hpp"

namespace ers::transport {

struct TcpSettings {
    QString host = "127.0.0.1";
    int port = 5760;  // 1-65535
    bool auto_reconnect = true;

    QString validate() const;  // empty when valid
    void save(QSettings& settings, const QString& group = "link/tcp") const;
    static TcpSettings load(QSettings& settings, const QString& group = "link/tcp");
    bool operator==(const TcpSettings&) const = default;
};

class TcpTransport : public Transport {
    Q_OBJECT
  public:
    static constexpr std::chrono::milliseconds kReconnectInterval{500};

    explicit TcpTransport(TcpSettings settings = {}, QObject* parent = nullptr);
    ~TcpTransport() override;

    void configure(const TcpSettings& settings) { settings_ = settings; }
    const TcpSettings& settings() const { return settings_; }

    /// Starts connecting; true when the settings are valid (the connection itself is asynchronous:
    /// opened() or errorOccurred() follow).
    bool open() override;
    void close() override;
    void reopen() override;
    bool isOpen() const override;
    QString endpoint() const override;
    void write(const QByteArray& bytes) override;

  private:
    void connectNow();

    TcpSettings settings_;
    QTcpSocket socket_;
    QTimer reconnect_timer_;
    bool wanted_open_ = false;
    QString last_error_;
};

}  // namespace ers::transport
