#pragma once
// The robot's side of paper 2.1's link, played by the simulator: a SimulatedRobot (gait and sensors in a
// scenario) behind a LinkSupervisor on a byte channel (pty, serial device or TCP). It sends telemetry at
// 20 Hz and heartbeats at 5 Hz, executes and acknowledges commands, latches on EmergencyStop and stops
// walking (fail-safe) when the host's heartbeat has been silent for `failsafe_timeout_s`.
// `ers-robot-sim` is a thin main() around it; the console runs the same service in-process on a thread.
//   auto svc = RobotService::create({.scenario = "stairs-ahead"}, ChannelSpec{});  // a new pty
//   if (!svc) { std::cerr << svc.error().what() << "\n"; return 2; }
//   (*svc)->start();  connect_host_to((*svc)->endpoint());  ...  (*svc)->stop();
//
// Thread-safety: create() and the destructor from one thread; start(), stop(), endpoint(), status() and
// silence() from any thread. run() blocks the calling thread (use it or start(), not both).

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "common/result.hpp"
#include "link/messages.hpp"

namespace ers::robot_sim {

class ByteChannel;

/// Which channel the robot listens on.
struct ChannelSpec {
    enum class Kind { Pty, Device, Tcp };
    Kind kind = Kind::Pty;
    std::string pty_link{};  // Pty: optional stable symlink to the slave (replaced on every start)
    std::string device{};    // Device: path, e.g. /dev/ttyUSB0
    int baud = 115200;       // Device: 9600-921600, 8N1
    int tcp_port = 5760;     // Tcp: on 127.0.0.1; 0 = any free port
};

struct RobotServiceParams {
    std::string scenario = "open-floor";  // a built-in name or a scenario file (sim/scenario.hpp)
    std::uint64_t seed = 1;
    double failsafe_timeout_s = 0.6;  // stop walking after this long without a host heartbeat (< 1 s)
    bool wait_for_host = true;        // stand still until the host's first heartbeat, then walk as scripted
    double autonomous_hold_s = 3.0;   // autonomous mode: at most one verdict-driven action per this long
    std::string log_path{};           // optional JSON-lines log of every received message and event
    std::string raw_log_path{};       // optional raw byte log of both directions (link/raw_log.hpp)
    bool log_to_stderr = false;       // also print events and received commands (not verdicts) on stderr
};

/// A snapshot of the robot's state, for tests and the console.
struct RobotStatus {
    double time_s = 0.0;  // simulated time since start
    bool walking = false;
    bool emergency_stopped = false;
    bool fail_safe = false;
    bool host_link_up = false;
    link::OperatingMode mode = link::OperatingMode::Autonomous;
    link::RobotState state = link::RobotState::Idle;
    std::uint64_t commands_executed = 0;
    std::uint64_t commands_rejected = 0;
    std::uint64_t emergency_stops = 0;
    std::uint64_t verdicts = 0;
    std::uint64_t telemetry_sent = 0;
    std::uint64_t host_heartbeats = 0;
    std::uint64_t crc_errors = 0;
    link::CommandKind last_command = link::CommandKind::Stop;
    std::uint32_t step_count = 0;
};

class RobotService {
  public:
    /// Loads the scenario and opens the channel. Errors name the scenario file or the device.
    static Result<std::unique_ptr<RobotService>> create(RobotServiceParams params, ChannelSpec channel);
    ~RobotService();
    RobotService(const RobotService&) = delete;
    RobotService& operator=(const RobotService&) = delete;

    /// Where the host connects (pty slave path, device path, "127.0.0.1:PORT").
    std::string endpoint() const;
    /// Runs the loop on the calling thread until `stop` becomes true (or stop() is called).
    void run(const std::atomic<bool>& stop);
    /// Runs the loop on an internal thread; stop() ends and joins it (also done by the destructor).
    void start();
    void stop();
    RobotStatus status() const;
    /// Test hook: while true the robot neither reads nor sends (a radio out of range).
    void silence(bool on) { silenced_ = on; }

  private:
    struct Impl;
    explicit RobotService(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
    std::thread thread_;
    std::atomic<bool> stop_flag_{false};
    std::atomic<bool> silenced_{false};
};

}  // namespace ers::robot_sim
