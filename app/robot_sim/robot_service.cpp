#include "robot_service.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "common/json.hpp"
#include "link/link_supervisor.hpp"
#include "link/raw_log.hpp"
#include "robot_channel.hpp"
#include "sim/robot.hpp"

namespace ers::robot_sim {

using namespace ers::link;

struct RobotService::Impl {
    RobotServiceParams params;
    std::unique_ptr<ByteChannel> channel;
    std::unique_ptr<sim::SimulatedRobot> robot;
    Clock clock = steady_clock_seconds();
    double t0 = clock();
    LinkSupervisor link{{.role = Role::Robot}, clock};
    std::ofstream log;
    RawLogWriter raw_log;

    bool estop = false;
    bool fail_safe = false;
    bool heard_host = false;
    bool autostart_pending = false;
    OperatingMode mode = OperatingMode::Autonomous;
    CommandKind last_kind = CommandKind::Stop;
    double last_autonomous_action_s = -1e9;
    std::uint32_t step_count = 0;

    mutable std::mutex status_mutex;
    RobotStatus status;

    double sim_time() const { return clock() - t0; }

    void log_event(const std::string& event, const std::string& detail) {
        if (params.log_to_stderr && !(event == "rx" && detail.rfind("Verdict", 0) == 0)) {
            std::fprintf(stderr, "ers-robot-sim: %.3f %s %s\n", sim_time(), event.c_str(), detail.c_str());
        }
        if (!log.is_open()) return;
        Json j = Json::object();
        j["t"] = sim_time();
        j["event"] = event;
        j["detail"] = detail;
        log << j.dump() << "\n";
        log.flush();
    }

    RobotState robot_state() const {
        if (estop) return RobotState::EmergencyStopped;
        if (fail_safe) return RobotState::FailSafe;
        if (!robot->walking()) return link::RobotState::Stopped;
        if (last_kind == CommandKind::ClimbStairs || last_kind == CommandKind::ClimbSlope) {
            return RobotState::Climbing;
        }
        if (last_kind == CommandKind::Turn) return RobotState::Turning;
        return RobotState::Walking;
    }

    std::uint16_t status_flags() const {
        std::uint16_t f = 0;
        if (estop) f |= status::kEmergencyStop;
        if (fail_safe) f |= status::kFailSafe;
        if (mode == OperatingMode::Manual) f |= status::kManualMode;
        if (link.link_up()) f |= status::kHostLinkUp;
        if (robot_state() == RobotState::Climbing) f |= status::kClimbing;
        return f;
    }

    static bool finite(float v) { return std::isfinite(v); }

    AckResult validate(const Command& c) const {
        switch (c.kind) {
            case CommandKind::Walk:
                if (!finite(c.speed_scale) || c.speed_scale < 0 || c.speed_scale > 3)
                    return AckResult::RejectedInvalid;
                break;
            case CommandKind::Turn:
                if (!finite(c.turn_rate_rad_s) || std::fabs(c.turn_rate_rad_s) > 2)
                    return AckResult::RejectedInvalid;
                break;
            case CommandKind::SideStep:
                if (!finite(c.side_step_m) || std::fabs(c.side_step_m) > 0.5)
                    return AckResult::RejectedInvalid;
                break;
            case CommandKind::ClimbStairs:
                if (!finite(c.stair_height_m) || !finite(c.stair_depth_m) || c.stair_height_m <= 0 ||
                    c.stair_height_m > 0.3 || c.stair_depth_m <= 0 || c.stair_count == 0) {
                    return AckResult::RejectedInvalid;
                }
                break;
            case CommandKind::ClimbSlope:
                if (!finite(c.slope_deg) || c.slope_deg <= 0 || c.slope_deg > 45)
                    return AckResult::RejectedInvalid;
                break;
            default:
                break;
        }
        if (estop && c.kind != CommandKind::Stop) return AckResult::RejectedEmergencyStop;
        return AckResult::Accepted;
    }

    void execute(const Command& c) {
        sim::MotionCommand m;
        using K = sim::MotionCommand::Kind;
        switch (c.kind) {
            case CommandKind::Walk:
                m = {K::Walk, c.speed_scale};
                break;
            case CommandKind::Stop:
                m = {K::Stop, 0.0};
                break;
            case CommandKind::Turn:
                m = {K::Turn, c.turn_rate_rad_s};
                break;
            case CommandKind::SideStep:
                m = {K::SideStep, c.side_step_m};
                break;
            case CommandKind::ClimbStairs:
                m = {K::ClimbStairs, static_cast<double>(c.stair_count)};
                break;
            case CommandKind::ClimbSlope:
                m = {K::ClimbSlope, c.slope_deg};
                break;
            case CommandKind::AvoidLeft:
                m = {K::AvoidLeft, 0.0};
                break;
            case CommandKind::AvoidRight:
                m = {K::AvoidRight, 0.0};
                break;
        }
        robot->command(m);
        last_kind = c.kind;
        fail_safe = false;  // an explicit command after a fail-safe resumes
        autostart_pending = false;
    }

    void on_message(const DecodedFrame& frame) {
        log_event("rx", describe(frame.message));
        if (auto* c = std::get_if<Command>(&frame.message)) {
            AckResult r = validate(*c);
            if (r == AckResult::Accepted) {
                execute(*c);
                std::lock_guard lock(status_mutex);
                ++status.commands_executed;
            } else {
                std::lock_guard lock(status_mutex);
                ++status.commands_rejected;
            }
            link.acknowledge(MessageId::Command, c->command_id, r);
            log_event("ack", std::string(to_string(c->kind)) + ": " + to_string(r));
        } else if (auto* m = std::get_if<Mode>(&frame.message)) {
            mode = m->mode;
            link.acknowledge(MessageId::Mode, m->command_id, AckResult::Accepted);
        } else if (auto* e = std::get_if<EmergencyStop>(&frame.message)) {
            if (e->release) {
                estop = false;
            } else {
                robot->emergency_stop();
                estop = true;
                autostart_pending = false;
                last_kind = CommandKind::Stop;
                std::lock_guard lock(status_mutex);
                ++status.emergency_stops;
            }
            link.acknowledge(MessageId::EmergencyStop, e->command_id, AckResult::Accepted);
            log_event(e->release ? "estop-release" : "estop", "");
        } else if (auto* v = std::get_if<Verdict>(&frame.message)) {
            {
                std::lock_guard lock(status_mutex);
                ++status.verdicts;
            }
            react_autonomously(*v);
        }
    }

    /// Autonomous mode: the robot acts on the host's verdicts itself (paper 2.3: climb or avoid).
    void react_autonomously(const Verdict& v) {
        if (mode != OperatingMode::Autonomous || estop || fail_safe || !robot->walking()) return;
        if (sim_time() - last_autonomous_action_s < params.autonomous_hold_s || !std::isfinite(v.distance_m))
            return;
        Command c;
        if (v.cls == VerdictClass::Wall || (v.cls != VerdictClass::None && !v.climbable)) {
            if (v.distance_m > 0.45f) return;
            c.kind = CommandKind::AvoidLeft;
        } else if (v.cls == VerdictClass::Stairs && v.distance_m < 0.3f) {
            c = {.kind = CommandKind::ClimbStairs,
                 .stair_height_m = v.stair_height_m,
                 .stair_depth_m = v.stair_depth_m,
                 .stair_count = v.stair_count};
        } else if (v.cls == VerdictClass::Slope && v.distance_m < 0.3f) {
            c = {.kind = CommandKind::ClimbSlope, .slope_deg = v.slope_deg};
        } else {
            return;
        }
        if (validate(c) != AckResult::Accepted) return;
        execute(c);
        last_autonomous_action_s = sim_time();
        log_event("autonomous", to_string(c.kind));
    }

    void step(bool silenced) {
        std::uint8_t buffer[4096];
        if (channel->wait_readable(5)) {
            for (;;) {
                std::size_t n = channel->read(buffer);
                if (n == 0) break;
                if (silenced) continue;  // out of radio range: the bytes never arrive
                raw_log.write(sim_time(), Direction::Rx, std::span(buffer, n));
                link.receive(std::span(buffer, n));
            }
        }
        const double t = sim_time();
        const bool host_fresh = link.heartbeat_age_s() <= params.failsafe_timeout_s;
        if (host_fresh && !heard_host) {
            heard_host = true;
            log_event("host", "first heartbeat");
        }
        if (autostart_pending && host_fresh && !estop) {
            robot->command({sim::MotionCommand::Kind::Walk, 0.0});
            last_kind = CommandKind::Walk;
            autostart_pending = false;
        }
        if (heard_host && !host_fresh && !fail_safe) {
            // Fail-safe: the host is silent. Stop, whatever we were doing.
            if (robot->walking()) robot->command({sim::MotionCommand::Kind::Stop, 0.0});
            fail_safe = true;
            last_kind = CommandKind::Stop;
            log_event("fail-safe", "no host heartbeat for " + std::to_string(link.heartbeat_age_s()) + " s");
        }
        if (fail_safe && host_fresh && robot_state() == RobotState::FailSafe && !robot->walking()) {
            // The host is back: stay stopped until it commands, but leave the fail-safe state.
            fail_safe = false;
            log_event("host", "heartbeat back");
        }
        // Only motion and telemetry are needed here: the camera is never rendered.
        robot->advance_to(t);
        for (const auto& sample : robot->telemetry_until(t)) {
            step_count = sample.step_count;
            // Telemetry streams once a host has been heard (heartbeats always): before that it would only
            // fill the line's buffers with stale samples.
            if (silenced || !heard_host) continue;
            link.send(to_message(sample, status_flags()));
            std::lock_guard lock(status_mutex);
            ++status.telemetry_sent;
        }
        link.set_local_status(mode, robot_state());
        link.tick();
        auto out = link.take_outgoing();
        if (!out.empty() && !silenced) {
            raw_log.write(sim_time(), Direction::Tx, out);
            channel->write(out);
        }
        std::lock_guard lock(status_mutex);
        auto c = link.counters();
        status.time_s = t;
        status.walking = robot->walking();
        status.emergency_stopped = estop;
        status.fail_safe = fail_safe;
        status.host_link_up = link.link_up();
        status.mode = mode;
        status.state = robot_state();
        status.host_heartbeats = c.heartbeats_received;
        status.crc_errors = c.rx.crc_errors;
        status.last_command = last_kind;
        status.step_count = step_count;
    }
};

RobotService::RobotService(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

RobotService::~RobotService() {
    stop();
}

Result<std::unique_ptr<RobotService>> RobotService::create(RobotServiceParams params, ChannelSpec spec) {
    auto scenario = sim::load_scenario(params.scenario, params.seed);
    if (!scenario) return scenario.error();
    Result<std::unique_ptr<ByteChannel>> channel = Error{"no channel", ""};
    switch (spec.kind) {
        case ChannelSpec::Kind::Pty:
            channel = open_pty_channel(spec.pty_link);
            break;
        case ChannelSpec::Kind::Device:
            channel = open_serial_channel(spec.device, spec.baud);
            break;
        case ChannelSpec::Kind::Tcp:
            channel = open_tcp_channel(spec.tcp_port);
            break;
    }
    if (!channel) return channel.error();
    auto impl = std::make_unique<Impl>();
    impl->params = params;
    impl->channel = std::move(*channel);
    const bool scripted_walk = scenario->walking;
    // Telemetry only: the camera is never rendered (advance_to), so the frame size is nominal.
    scenario->effects = sim::SensorEffects::none();
    impl->robot = std::make_unique<sim::SimulatedRobot>(std::move(*scenario), cv::Size(32, 24), params.seed);
    if (!params.log_path.empty()) {
        impl->log.open(params.log_path, std::ios::out | std::ios::trunc);
        if (!impl->log) return Error{"cannot open the log for writing", params.log_path};
    }
    if (!params.raw_log_path.empty()) {
        if (auto s = impl->raw_log.open(params.raw_log_path); !s) return s.error();
    }
    if (params.wait_for_host && scripted_walk) {
        impl->robot->command({sim::MotionCommand::Kind::Stop, 0.0});
        impl->autostart_pending = true;
    }
    Impl* raw = impl.get();
    impl->link.set_handlers({.on_message = [raw](const DecodedFrame& f) { raw->on_message(f); },
                             .on_state = [raw](LinkState s) { raw->log_event("link", to_string(s)); }});
    impl->t0 = impl->clock();
    impl->log_event("start", "scenario " + params.scenario + " on " + impl->channel->endpoint());
    return std::unique_ptr<RobotService>(new RobotService(std::move(impl)));
}

std::string RobotService::endpoint() const {
    return impl_->channel->endpoint();
}

void RobotService::run(const std::atomic<bool>& stop) {
    while (!stop && !stop_flag_) impl_->step(silenced_);
    impl_->log_event("stop", "");
}

void RobotService::start() {
    if (thread_.joinable()) return;
    stop_flag_ = false;
    thread_ = std::thread([this] {
        std::atomic<bool> never{false};
        run(never);
    });
}

void RobotService::stop() {
    stop_flag_ = true;
    if (thread_.joinable()) thread_.join();
}

RobotStatus RobotService::status() const {
    std::lock_guard lock(impl_->status_mutex);
    return impl_->status;
}

}  // namespace ers::robot_sim
