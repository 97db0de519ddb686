#pragma once
// RobotLink: the host end of paper 2.1's robot link as one QObject for the console. It owns a transport
// (serial or TCP) and a core LinkSupervisor (heartbeats 5 Hz, loss after 1 s, acked commands), decodes the
// robot's telemetry and reports everything as signals; commands go in through slots.
//   auto* link = new RobotLink(this);
//   connect(link, &RobotLink::telemetryReceived, panel, &LinkPanel::showTelemetry);
//   link->connectSerial({.device = "/dev/rfcomm0", .baud = 115200});
//   link->sendCommand({.kind = ers::link::CommandKind::Walk});
//
// Thread-safety: a QObject with thread affinity. Call its methods from the thread it lives in (the GUI
// thread, or a worker thread after moveToThread); from other threads use queued connections or
// QMetaObject::invokeMethod (all types in its signals and slots are registered metatypes, see
// registerLinkMetaTypes). Signals are emitted from its own thread.

#include <QElapsedTimer>
#include <QObject>
#include <QStringList>
#include <QTimer>
#include <chrono>
#include <memory>

#include "common/telemetry.hpp"
#include "link/link_supervisor.hpp"
#include "link/raw_log.hpp"
#include "transport/serial_transport.hpp"
#include "transport/tcp_transport.hpp"

namespace ers::transport {

/// Registers the link types for queued (cross-thread) signals. RobotLink's constructor calls it.
void registerLinkMetaTypes();

class RobotLink : public QObject {
    Q_OBJECT
  public:
    static constexpr std::chrono::milliseconds kTickInterval{20};       // supervisor tick, 50 Hz
    static constexpr std::chrono::milliseconds kCountersInterval{250};  // countersUpdated, 4 Hz
    static constexpr std::chrono::milliseconds kReopenAfterLoss{1500};  // cycle the port when lost this long

    explicit RobotLink(QObject* parent = nullptr, link::SupervisorParams params = {});
    ~RobotLink() override;

    /// Serial ports a robot may be on (QSerialPortInfo + /dev/rfcomm*, /dev/ttyUSB*, /dev/ttyACM*).
    static QStringList availablePorts();

    link::LinkState state() const { return supervisor_->state(); }
    link::LinkCounters counters() const { return supervisor_->counters(); }
    bool transportOpen() const { return transport_ && transport_->isOpen(); }
    QString endpoint() const { return transport_ ? transport_->endpoint() : QString(); }
    /// The serial settings in use (device updated if it followed a renamed port), for QSettings.
    SerialSettings serialSettings() const;
    /// The latest telemetry and robot heartbeat (default-constructed before the first).
    const ers::Telemetry& lastTelemetry() const { return last_telemetry_; }
    const link::Heartbeat& lastRobotHeartbeat() const { return last_heartbeat_; }

  public slots:
    /// Opens the serial port (8N1). False with errorOccurred when the settings are invalid or the device
    /// cannot open now ("/dev/ttyUSB9: no such device"); it keeps retrying when auto_reconnect is on.
    bool connectSerial(const ers::transport::SerialSettings& settings);
    bool connectTcp(const ers::transport::TcpSettings& settings);
    void disconnectLink();

    /// Acknowledged messages: the returned id comes back in commandOutcome.
    quint16 sendCommand(const ers::link::Command& command);
    quint16 setMode(ers::link::OperatingMode mode);
    quint16 emergencyStop();
    quint16 releaseEmergencyStop();
    /// Not acknowledged; send when the verdict changes.
    void sendVerdict(const ers::link::Verdict& verdict);

    /// Logs every raw byte in and out (link/raw_log.hpp); empty path stops. False when it cannot open.
    bool setRawLog(const QString& path);
    /// Test hook: stop transmitting (heartbeats included) while still receiving — the robot's fail-safe.
    void setTransmitPaused(bool paused) { transmit_paused_ = paused; }

  signals:
    void telemetryReceived(const ers::Telemetry& telemetry, const ers::link::Telemetry& wire);
    void heartbeatReceived(const ers::link::Heartbeat& heartbeat);
    void verdictEchoed(const ers::link::Verdict& verdict);  // a Verdict received (a robot that echoes them)
    void linkStateChanged(ers::link::LinkState state);
    void commandOutcome(const ers::link::CommandOutcome& outcome);
    void countersUpdated(const ers::link::LinkCounters& counters);
    void transportOpened(const QString& endpoint);
    void transportClosed(const QString& reason);
    void errorOccurred(const QString& message);

  private:
    void attach(std::unique_ptr<Transport> transport);
    void onBytes(const QByteArray& bytes);
    void onTick();
    void flush();

    std::unique_ptr<link::LinkSupervisor> supervisor_;
    std::unique_ptr<Transport> transport_;
    link::RawLogWriter raw_log_;
    QTimer tick_timer_;
    QTimer counters_timer_;
    QElapsedTimer lost_since_;
    ers::Telemetry last_telemetry_;
    link::Heartbeat last_heartbeat_;
    bool transmit_paused_ = false;
};

}  // namespace ers::transport
