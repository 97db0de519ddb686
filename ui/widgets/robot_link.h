#pragma once
// The console's end of the robot link (paper 2.1's Bluetooth RS-232C; issue 6's protocol). The port, the
// framing, heartbeats, loss detection, reconnection and acked commands are ers::transport::RobotLink's (the
// same class ers-robot-sim's tests drive); this adapter adds what only the console needs: the default
// simulated robot (an in-process ers::robot_sim::RobotService on its own thread behind a REAL
// pseudo-terminal, opened through QSerialPort like any serial device, so the serial code path runs), the
// pipeline's command and verdict forwarding, manual actions, and the panel's LinkStatus.
//   RobotLink link;  link.open(LinkSettings{});   // the simulated robot over a pty
//   link.sendEmergencyStop(false);
//
// Thread-safety: a QObject of the GUI thread; the port is asynchronous, nothing here blocks.

#include <QObject>
#include <QStringList>
#include <QTimer>
#include <chrono>
#include <memory>

#include "console_types.h"
#include "fusion/decision.hpp"
#include "link/link_supervisor.hpp"
#include "override_panel.h"
#include "transport/robot_link.hpp"

namespace ers::robot_sim {
class RobotService;
}

namespace ers::ui {

class RobotLink : public QObject {
    Q_OBJECT
  public:
    explicit RobotLink(QObject* parent = nullptr);
    ~RobotLink() override;

    /// Serial ports present (QSerialPortInfo, plus /dev/rfcomm*, /dev/ttyUSB*, /dev/ttyACM* it misses).
    static QStringList availablePorts();

    /// Closes any open link and opens `settings`. Errors (no such device, refused) go out through message()
    /// and, with auto-connect, are retried.
    bool open(const LinkSettings& settings);
    void close();
    bool isOpen() const;
    LinkStatus status() const;
    LinkSettings settings() const { return settings_; }
    /// Applies to the next open(): whether a closed or vanished port is retried (and followed when renamed).
    void setAutoReconnect(bool on) { auto_reconnect_ = on; }
    bool autoReconnect() const { return auto_reconnect_; }

    // Host to robot.
    /// The pipeline's command in autonomous mode: sent when its action changes; the verdict when its class
    /// changes or the distance moved by 5 cm (at most 5 Hz).
    void forward(const pipeline::FrameResult& result);
    void sendCommand(const fusion::Command& command);
    void sendManual(ManualAction action);
    void sendMode(bool manual);
    void sendEmergencyStop(bool release);

    /// The in-process simulated robot (nullptr for other links): tests read what it received.
    robot_sim::RobotService* simulatedRobot() const { return robot_.get(); }
    /// The underlying link (counters, raw byte log).
    transport::RobotLink& link() { return link_; }

  signals:
    void telemetryReceived(const ers::Telemetry& telemetry);
    void statusChanged(const ers::ui::LinkStatus& status);
    /// A message that went to the robot, described ("Command{id=3 kind=walk}"), for the log and recording.
    void sent(const QString& description);
    void message(const QString& text, bool error);

  private:
    void submit(const link::Message& m);
    quint16 send(const link::Command& m);

    LinkSettings settings_;
    bool wanted_ = false;  // the operator asked for this link (auto-reconnect keeps trying)
    bool auto_reconnect_ = true;
    std::unique_ptr<robot_sim::RobotService> robot_;
    transport::RobotLink link_;
    QString endpoint_;
    QTimer status_timer_;
    QString robot_state_;
    bool blocked_ = false;  // the newest telemetry's Telemetry::blocked
    fusion::Action last_action_ = fusion::Action::Walk;
    bool have_last_action_ = false;
    int last_renewal_ = 0;  // Command::renewal of the last command sent (a renewed avoid is sent again)
    fusion::Verdict last_verdict_;
    std::chrono::steady_clock::time_point last_verdict_sent_{};
    bool manual_ = false;
};

/// The wire command for a pipeline command (NaN fields become 0).
link::Command to_link_command(const fusion::Command& command);

}  // namespace ers::ui
