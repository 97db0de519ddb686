#pragma once
// Plain value types the console's controllers hand to its panels (issue 7): link settings chosen in the
// Robot link panel, the link's status, the run's statistics. No behaviour; registered as Qt meta-types so
// they travel through queued signals.
//   LinkSettings s;  s.kind = LinkSettings::Kind::Serial;  s.port = "/dev/rfcomm0";  link.open(s);

#include <QMetaType>
#include <QString>
#include <cstdint>
#include <limits>

#include "common/telemetry.hpp"
#include "pipeline/pipeline.hpp"

namespace ers::ui {

/// Where the robot is: the in-process simulated robot over a real pseudo-terminal, a serial device, or TCP.
struct LinkSettings {
    enum class Kind { SimulatedRobot, Serial, Tcp };
    Kind kind = Kind::SimulatedRobot;
    QString port;                     // Serial: device path or name ("/dev/ttyUSB0", "ttyUSB0")
    int baud = 115200;                // Serial: 9600 .. 921600, 8N1
    QString host = "127.0.0.1";       // Tcp
    int tcp_port = 5760;              // Tcp
    QString scenario = "open-floor";  // SimulatedRobot: the scenario the robot walks in
    std::uint64_t seed = 1;           // SimulatedRobot
};

/// The link as the Robot link panel shows it.
struct LinkStatus {
    bool open = false;           // a port is open
    QString endpoint;            // what it is connected to
    QString state = "closed";    // "closed", "waiting", "up", "lost"
    std::uint64_t received = 0;  // frames accepted
    std::uint64_t lost = 0;      // sequence gaps
    std::uint64_t crc_errors = 0;
    std::uint64_t sent = 0;  // frames sent
    std::uint64_t commands_acked = 0;
    std::uint64_t commands_nacked = 0;
    double heartbeat_age_s = std::numeric_limits<double>::infinity();
    double rx_bytes_per_s = 0.0;
    QString robot_state;  // from the robot's heartbeat ("walking", "emergency stop", ...)
};

/// The run as the status bar shows it (measured on the GUI thread, over the last second).
struct RunStats {
    double fps = 0.0;           // results shown per second
    double ms_per_frame = 0.0;  // pipeline total_ms, mean over the last second
    std::uint64_t frames = 0;   // processed by the pipeline
    std::uint64_t dropped = 0;  // results overwritten before the GUI took them
    double latency_ms = 0.0;    // capture -> hand-over to the GUI, last frame
};

}  // namespace ers::ui

Q_DECLARE_METATYPE(ers::pipeline::FrameResult)
Q_DECLARE_METATYPE(ers::Telemetry)
Q_DECLARE_METATYPE(ers::ui::LinkStatus)
Q_DECLARE_METATYPE(ers::ui::RunStats)
