#pragma once
// The serial transport (QSerialPort): paper 2.1's Bluetooth RS-232C link as the host sees it, a tty such
// as /dev/rfcomm0, a USB adapter /dev/ttyUSB0, or the pty an `ers-robot-sim --pty` prints. 8N1, no flow
// control, 9600-921600 baud. It reconnects by itself when the port comes back, also under a new name of the
// same family (port_discovery.hpp). Settings are a plain value struct, remembered in QSettings.
//   SerialTransport port({.device = "/dev/rfcomm0", .baud = 115200});
//   if (!port.open()) ...   // errorOccurred said why; it keeps retrying in the background
//
// Thread-safety: as Transport (one thread; the QSerialPort lives in the same thread as this object).

#include <QSerialPort>
#include <QSettings>
#include <QTimer>
#include <chrono>
#include <memory>

#include "transport/transport.hpp"

namespace ers::transport {

struct SerialSettings {
    QString device;              // full path, e.g. /dev/rfcomm0, /dev/ttyUSB0, /dev/pts/5, or a symlink
    int baud = 115200;           // one of supportedBaudRates(); data bits 8, no parity, 1 stop bit
    bool auto_reconnect = true;  // keep trying while closed, follow a renamed USB / RFCOMM device
    bool follow_renamed_device = true;

    static QList<int> supportedBaudRates();  // 9600 ... 921600
    /// Empty when valid, else what is wrong ("baud 1234 is not one of 9600, ...").
    QString validate() const;
    void save(QSettings& settings, const QString& group = "link/serial") const;
    static SerialSettings load(QSettings& settings, const QString& group = "link/serial");
    bool operator==(const SerialSettings&) const = default;
};

class SerialTransport : public Transport {
    Q_OBJECT
  public:
    static constexpr std::chrono::milliseconds kReconnectInterval{250};

    explicit SerialTransport(SerialSettings settings = {}, QObject* parent = nullptr);
    ~SerialTransport() override;

    /// New settings (take effect at the next open()).
    void configure(const SerialSettings& settings) { settings_ = settings; }
    /// The settings in use, with `device` updated when it followed a renamed device.
    const SerialSettings& settings() const { return settings_; }

    bool open() override;
    void close() override;
    void reopen() override;
    bool isOpen() const override;
    QString endpoint() const override;
    void write(const QByteArray& bytes) override;

  private:
    bool tryOpen(const QString& device, QString* why);
    void onError(QSerialPort::SerialPortError error);
    void onReconnectTimer();

    SerialSettings settings_;
    std::unique_ptr<QSerialPort> port_;
    QTimer reconnect_timer_;
    bool wanted_open_ = false;
    QString last_error_;
};

}  // namespace ers::transport
