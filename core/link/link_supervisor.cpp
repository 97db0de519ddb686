#include "link/link_supervisor.hpp"

#include <chrono>
#include <cmath>

namespace ers::link {
namespace {
constexpr std::size_t kAnsweredMemory = 32;
}

Clock steady_clock_seconds() {
    return [] {
        using namespace std::chrono;
        return duration<double>(steady_clock::now().time_since_epoch()).count();
    };
}

const char* to_string(LinkState s) {
    switch (s) {
        case LinkState::Waiting:
            return "waiting";
        case LinkState::Up:
            return "up";
        case LinkState::Lost:
            return "lost";
    }
    return "unknown";
}

LinkSupervisor::LinkSupervisor(SupervisorParams params, Clock clock)
    : params_(params), clock_(clock ? std::move(clock) : steady_clock_seconds()) {
    start_s_ = clock_();
    // Start numbering from the clock so a restarted host does not reuse the ids a robot still remembers.
    next_command_id_ =
        static_cast<std::uint16_t>(1 + static_cast<std::uint64_t>(std::fabs(start_s_) * 1000.0) % 60000);
}

void LinkSupervisor::set_local_status(OperatingMode mode, RobotState state) {
    local_mode_ = mode;
    local_state_ = state;
}

void LinkSupervisor::queue_frame(const Message& message) {
    std::size_t before = outgoing_.size();
    encoder_.encode_into(message, outgoing_);
    std::size_t n = outgoing_.size() - before;
    ++counters_.frames_sent;
    counters_.bytes_sent += n;
    double now = clock_();
    tx_window_.emplace_back(now, n);
    while (!tx_window_.empty() && (tx_window_.front().first <= now - 1.0 || tx_window_.size() > 4096)) {
        tx_window_.pop_front();
    }
}

void LinkSupervisor::set_state(LinkState s) {
    if (s == state_) return;
    if (s == LinkState::Lost) {
        ++counters_.link_losses;
        answered_.clear();  // a new session may reuse command ids
    }
    state_ = s;
    if (handlers_.on_state) handlers_.on_state(s);
}

void LinkSupervisor::send(const Message& message) {
    queue_frame(message);
}

std::uint16_t LinkSupervisor::submit(Message message, MessageId id) {
    std::uint16_t command_id = next_command_id_++;
    if (next_command_id_ == 0) next_command_id_ = 1;
    std::visit(
        [&](auto& m) {
            if constexpr (requires { m.command_id; }) m.command_id = command_id;
        },
        message);
    double now = clock_();
    queue_frame(message);
    pending_.push_back({std::move(message), id, command_id, now, now, 1});
    ++counters_.commands_sent;
    return command_id;
}

std::uint16_t LinkSupervisor::send_command(Command command) {
    return submit(command, MessageId::Command);
}
std::uint16_t LinkSupervisor::send_mode(OperatingMode mode) {
    return submit(Mode{0, mode}, MessageId::Mode);
}
std::uint16_t LinkSupervisor::send_emergency_stop(bool release) {
    return submit(EmergencyStop{0, release}, MessageId::EmergencyStop);
}

void LinkSupervisor::acknowledge(MessageId acked, std::uint16_t command_id, AckResult result) {
    for (auto& a : answered_) {
        if (a.id == acked && a.command_id == command_id) a.result = result;
    }
    queue_frame(Ack{acked, command_id, result});
}

void LinkSupervisor::reset_input() {
    decoder_.reset();
}

double LinkSupervisor::heartbeat_age_s() const {
    if (last_peer_heartbeat_s_ < -1e299) return std::numeric_limits<double>::infinity();
    return clock_() - last_peer_heartbeat_s_;
}

LinkCounters LinkSupervisor::counters() const {
    LinkCounters c = counters_;
    double now = clock_();
    c.state = state_;
    c.heartbeat_age_s = heartbeat_age_s();
    c.rx = decoder_.stats();
    c.rx_bytes_per_s = decoder_.bytes_per_second(now);
    double tx = 0;
    for (const auto& [t, n] : tx_window_) {
        if (t > now - 1.0) tx += static_cast<double>(n);
    }
    c.tx_bytes_per_s = tx;
    return c;
}

void LinkSupervisor::handle_heartbeat(const Heartbeat& hb) {
    if (hb.role == params_.role) {
        ++counters_.own_echoes;  // our own heartbeat came back (an echoing line): not a peer
        return;
    }
    ++counters_.heartbeats_received;
    if (have_peer_uptime_ && hb.uptime_ms + 500 < last_peer_uptime_ms_) {
        ++counters_.peer_restarts;
        answered_.clear();
    }
    have_peer_uptime_ = true;
    last_peer_uptime_ms_ = hb.uptime_ms;
    last_peer_heartbeat_s_ = clock_();
    set_state(LinkState::Up);
    if (handlers_.on_heartbeat) handlers_.on_heartbeat(hb);
}

void LinkSupervisor::handle_ack(const Ack& ack) {
    for (auto it = pending_.begin(); it != pending_.end(); ++it) {
        if (it->id != ack.acked_id || it->command_id != ack.command_id) continue;
        CommandOutcome outcome;
        outcome.kind = ack.accepted() ? CommandOutcome::Kind::Acked : CommandOutcome::Kind::Nacked;
        outcome.message = it->id;
        outcome.command_id = it->command_id;
        outcome.result = ack.result;
        outcome.attempts = it->attempts;
        outcome.round_trip_s = clock_() - it->first_sent_s;
        ++(ack.accepted() ? counters_.commands_acked : counters_.commands_nacked);
        pending_.erase(it);
        if (handlers_.on_outcome) handlers_.on_outcome(outcome);
        return;
    }
    // An Ack for nothing pending (a duplicate answer to a retry): ignored.
}

bool LinkSupervisor::handle_acknowledged(const DecodedFrame&, MessageId id, std::uint16_t command_id) {
    for (const auto& a : answered_) {
        if (a.id != id || a.command_id != command_id) continue;
        ++counters_.duplicates;
        if (a.result) queue_frame(Ack{id, command_id, *a.result});
        return false;  // already delivered
    }
    answered_.push_back({id, command_id, std::nullopt});
    if (answered_.size() > kAnsweredMemory) answered_.pop_front();
    return true;
}

void LinkSupervisor::receive(std::span<const std::uint8_t> bytes) {
    decoder_.feed(bytes, clock_(), frames_);
    for (const auto& frame : frames_) {
        bool deliver = std::visit(
            [&](const auto& m) -> bool {
                using T = std::decay_t<decltype(m)>;
                if constexpr (std::is_same_v<T, Heartbeat>) {
                    handle_heartbeat(m);
                    return false;
                } else if constexpr (std::is_same_v<T, Ack>) {
                    handle_ack(m);
                    return false;
                } else if constexpr (std::is_same_v<T, Command> || std::is_same_v<T, Mode> ||
                                     std::is_same_v<T, EmergencyStop>) {
                    return handle_acknowledged(frame, message_id(frame.message), m.command_id);
                } else {
                    return true;
                }
            },
            frame.message);
        if (deliver && handlers_.on_message) handlers_.on_message(frame);
    }
}

void LinkSupervisor::tick() {
    const double now = clock_();
    if (now - last_heartbeat_sent_s_ >= params_.heartbeat_period_s) {
        // Keep the 5 Hz grid (no drift) unless we fell far behind.
        last_heartbeat_sent_s_ = (now - last_heartbeat_sent_s_ < 2 * params_.heartbeat_period_s)
                                     ? last_heartbeat_sent_s_ + params_.heartbeat_period_s
                                     : now;
        Heartbeat hb;
        hb.role = params_.role;
        hb.mode = local_mode_;
        hb.state = local_state_;
        hb.uptime_ms = static_cast<std::uint32_t>(std::max(0.0, (now - start_s_) * 1000.0));
        queue_frame(hb);
        ++counters_.heartbeats_sent;
    }
    for (auto it = pending_.begin(); it != pending_.end();) {
        const bool estop = it->id == MessageId::EmergencyStop;
        const double interval = estop ? params_.estop_retry_interval_s : params_.retry_interval_s;
        const int max_attempts = estop ? params_.estop_max_attempts : params_.max_attempts;
        if (now - it->last_sent_s < interval) {
            ++it;
            continue;
        }
        if (it->attempts >= max_attempts) {
            CommandOutcome outcome;
            outcome.kind = CommandOutcome::Kind::TimedOut;
            outcome.message = it->id;
            outcome.command_id = it->command_id;
            outcome.attempts = it->attempts;
            outcome.round_trip_s = now - it->first_sent_s;
            ++counters_.commands_timed_out;
            it = pending_.erase(it);
            if (handlers_.on_outcome) handlers_.on_outcome(outcome);
            continue;
        }
        queue_frame(it->message);
        it->last_sent_s = now;
        ++it->attempts;
        ++counters_.retries;
        ++it;
    }
    if (state_ == LinkState::Up && now - last_peer_heartbeat_s_ > params_.link_timeout_s) {
        set_state(LinkState::Lost);
    }
}

std::vector<std::uint8_t> LinkSupervisor::take_outgoing() {
    std::vector<std::uint8_t> out;
    out.swap(outgoing_);
    return out;
}

}  // namespace ers::link
