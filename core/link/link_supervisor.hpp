#pragma once
// The link supervisor: MAVLink-style heartbeats (5 Hz both ways), the link judged alive or lost from
// heartbeats alone (lost after 1 s of silence, whatever the OS says of the port), and acknowledged messages
// (Command, Mode, EmergencyStop) retried until acknowledged or given up. Paper 2.1's Bluetooth RS-232C link
// between robot and host PC, hardened as a ground station expects. It moves bytes only: the caller gives it
// the bytes a port received and sends the bytes it hands out; it knows nothing of ports (docs/protocol.md).
//   LinkSupervisor sup({.role = Role::Host});
//   sup.set_handlers({.on_message = ..., .on_state = ...});
//   sup.receive(bytes_from_port);  sup.tick();  port.write(sup.take_outgoing());
//
// Thread-safety: none. One thread owns a supervisor and makes every call (receive, tick, send_*,
// take_outgoing); handlers run synchronously on that thread, inside receive() or tick().

#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "link/frame_codec.hpp"
#include "link/frame_decoder.hpp"
#include "link/messages.hpp"

namespace ers::link {

/// A monotonic clock in seconds. Injected so tests drive time by hand.
using Clock = std::function<double()>;
/// std::chrono::steady_clock in seconds.
Clock steady_clock_seconds();

enum class LinkState {
    Waiting,  // no heartbeat heard yet since construction or reset()
    Up,       // a peer heartbeat within link_timeout_s
    Lost,     // heard before, silent for link_timeout_s
};
const char* to_string(LinkState s);

struct SupervisorParams {
    Role role = Role::Host;           // what our heartbeats say; peer heartbeats of our own role are ignored
    double heartbeat_period_s = 0.2;  // 5 Hz
    double link_timeout_s = 1.0;      // Up -> Lost after this long without a peer heartbeat
    double retry_interval_s = 0.25;   // resend an unacknowledged Command / Mode after this long
    int max_attempts = 4;             // then it is reported TimedOut (1 s in all)
    double estop_retry_interval_s = 0.1;  // EmergencyStop is resent faster and longer
    int estop_max_attempts = 20;
};

/// What became of one acknowledged message.
struct CommandOutcome {
    enum class Kind { Acked, Nacked, TimedOut };
    Kind kind = Kind::Acked;
    MessageId message = MessageId::Command;
    std::uint16_t command_id = 0;
    AckResult result = AckResult::Accepted;  // the robot's answer (Acked / Nacked)
    int attempts = 0;                        // transmissions, 1 = no retry
    double round_trip_s = 0.0;               // first transmission to the answer
};

struct LinkCounters {
    LinkState state = LinkState::Waiting;
    double heartbeat_age_s = std::numeric_limits<double>::infinity();  // since the last peer heartbeat
    double rx_bytes_per_s = 0.0;
    double tx_bytes_per_s = 0.0;
    DecoderStats rx;  // frames, CRC errors, lost frames, unknown ids, ...
    std::uint64_t frames_sent = 0;
    std::uint64_t bytes_sent = 0;
    std::uint64_t heartbeats_received = 0;
    std::uint64_t heartbeats_sent = 0;
    std::uint64_t commands_sent = 0;  // acknowledged messages submitted (not counting retries)
    std::uint64_t commands_acked = 0;
    std::uint64_t commands_nacked = 0;
    std::uint64_t commands_timed_out = 0;
    std::uint64_t retries = 0;
    std::uint64_t duplicates = 0;     // repeated acknowledged messages answered from memory
    std::uint64_t own_echoes = 0;     // heartbeats of our own role (a looped-back line)
    std::uint64_t peer_restarts = 0;  // peer uptime went backwards
    std::uint64_t link_losses = 0;
};

class LinkSupervisor {
  public:
    struct Handlers {
        /// Every accepted message except Heartbeat and Ack (those the supervisor consumes) and except
        /// repeats of an acknowledged message already delivered.
        std::function<void(const DecodedFrame&)> on_message = nullptr;
        std::function<void(LinkState)> on_state = nullptr;
        std::function<void(const CommandOutcome&)> on_outcome = nullptr;
        /// Every peer heartbeat (its mode and state are the robot's status on the host).
        std::function<void(const Heartbeat&)> on_heartbeat = nullptr;
    };

    explicit LinkSupervisor(SupervisorParams params = {}, Clock clock = steady_clock_seconds());

    void set_handlers(Handlers handlers) { handlers_ = std::move(handlers); }
    /// What our heartbeats report (robot: its mode and state).
    void set_local_status(OperatingMode mode, RobotState state);

    /// Bytes the port received.
    void receive(std::span<const std::uint8_t> bytes);
    /// Sends due heartbeats and retries, times out answers, updates the link state. Call at >= 20 Hz.
    void tick();
    /// The bytes to write to the port now (moved out; empty when there is nothing).
    std::vector<std::uint8_t> take_outgoing();
    bool has_outgoing() const { return !outgoing_.empty(); }

    /// Unacknowledged messages: Telemetry, Verdict (and Heartbeat / Ack, though tick and acknowledge send
    /// those). Sent once.
    void send(const Message& message);
    /// Acknowledged messages: numbered (the returned command_id), sent now, resent until the peer's Ack.
    std::uint16_t send_command(Command command);
    std::uint16_t send_mode(OperatingMode mode);
    std::uint16_t send_emergency_stop(bool release = false);
    /// The receiving side's answer to an acknowledged message delivered by on_message. It is remembered, so
    /// a retry of the same command_id is answered again without being delivered twice.
    void acknowledge(MessageId acked, std::uint16_t command_id, AckResult result);

    /// Forget partial input and the peer's sequence (after the port was reopened). Pending commands stay.
    void reset_input();

    LinkState state() const { return state_; }
    bool link_up() const { return state_ == LinkState::Up; }
    double heartbeat_age_s() const;
    LinkCounters counters() const;
    std::size_t pending_count() const { return pending_.size(); }
    const SupervisorParams& params() const { return params_; }
    double now() const { return clock_(); }

  private:
    struct Pending {
        Message message;
        MessageId id;
        std::uint16_t command_id;
        double first_sent_s;
        double last_sent_s;
        int attempts;
    };
    struct Answered {
        MessageId id;
        std::uint16_t command_id;
        std::optional<AckResult> result;  // nullopt: delivered, not answered yet
    };

    void queue_frame(const Message& message);
    void set_state(LinkState s);
    void handle_heartbeat(const Heartbeat& hb);
    void handle_ack(const Ack& ack);
    bool handle_acknowledged(const DecodedFrame& frame, MessageId id, std::uint16_t command_id);
    std::uint16_t submit(Message message, MessageId id);

    SupervisorParams params_;
    Clock clock_;
    Handlers handlers_;
    FrameDecoder decoder_;
    FrameEncoder encoder_;
    std::vector<std::uint8_t> outgoing_;
    std::vector<DecodedFrame> frames_;
    std::deque<Pending> pending_;
    std::deque<Answered> answered_;  // the last kAnsweredMemory acknowledged messages received
    std::deque<std::pair<double, std::size_t>> tx_window_;
    LinkState state_ = LinkState::Waiting;
    OperatingMode local_mode_ = OperatingMode::Autonomous;
    RobotState local_state_ = RobotState::Idle;
    double start_s_ = 0.0;
    double last_heartbeat_sent_s_ = -1e300;
    double last_peer_heartbeat_s_ = -1e300;
    bool have_peer_uptime_ = false;
    std::uint32_t last_peer_uptime_ms_ = 0;
    std::uint16_t next_command_id_ = 1;
    LinkCounters counters_;
};

}  // namespace ers::link
