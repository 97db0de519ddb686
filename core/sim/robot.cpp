#include "sim/robot.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

#include "sim/random.hpp"
#include "sim/robot_motion.hpp"
#include "sim/scene_truth.hpp"

namespace ers::sim {

namespace {
constexpr double kDeg = M_PI / 180.0;
constexpr double kLookahead_s = 0.2;      // the base is integrated this far beyond the frame time
constexpr double kHistory_s = 10.0;       // and kept this far back (for late telemetry requests)
constexpr double kAttitudeNoise = 0.003;  // rad, the robot's own attitude estimate
}  // namespace

struct SimulatedRobot::Impl {
    Scenario scenario;
    std::uint64_t seed;
    CameraIntrinsics K;
    Renderer renderer;
    Gait gait;
    MotionModel motion;
    std::deque<BaseState> history;  // one state per tick
    long first_tick = 0;            // tick index of history.front()
    int next_frame_index = 0;
    double now = 0.0;      // time of the last frame
    long next_sample = 0;  // next telemetry sample to hand out

    Impl(Scenario s, cv::Size size, std::uint64_t sd)
        : scenario(std::move(s)),
          seed(sd),
          K(CameraIntrinsics::from_hfov(size.width, size.height, scenario.mount.hfov_deg)),
          renderer(scenario.scene, K),
          gait(scenario.gait),
          motion(scenario) {
        history.push_back(motion.initial_state());
    }

    long tick_of(double t) const { return static_cast<long>(std::floor(t / MotionModel::kTick_s + 1e-9)); }

    void extend_to(double t) {
        const long want = tick_of(t) + 1;
        while (first_tick + static_cast<long>(history.size()) <= want)
            history.push_back(motion.step(history.back()));
    }

    void trim() {
        const long keep_from = tick_of(now - kHistory_s);
        while (first_tick < keep_from && history.size() > 2) {
            history.pop_front();
            ++first_tick;
        }
    }

    BaseState state_at(double t) {
        extend_to(t);
        const double ft = t / MotionModel::kTick_s;
        long i = static_cast<long>(std::floor(ft));
        double w = ft - static_cast<double>(i);
        if (i < first_tick) i = first_tick, w = 0.0;
        const BaseState& a = history[static_cast<std::size_t>(i - first_tick)];
        const BaseState& b = history[static_cast<std::size_t>(i + 1 - first_tick)];
        return interpolate(a, b, w);
    }

    CameraPose head_pose(double t) { return motion.head_pose(state_at(t), gait); }

    Telemetry sample(long k) {
        const double t = static_cast<double>(k) / scenario.sensors.telemetry_hz;
        const BaseState s = state_at(t);
        const CameraPose head = motion.head_pose(s, gait);
        Telemetry out;
        out.t = t;
        measure_ranges(scenario.scene, t, motion.ultrasonic_pose(s, gait), motion.infrared_pose(s, gait),
                       scenario.sensors, seed, static_cast<std::uint64_t>(k), out);
        // True attitude rates: central differences of the head attitude over +-2.5 ms.
        const double h = 0.0025;
        const CameraPose a = head_pose(std::max(0.0, t - h)), b = head_pose(t + h);
        const double dt = (t + h) - std::max(0.0, t - h);
        double yaw_diff = std::remainder(b.yaw - a.yaw, 2 * M_PI);
        const double rates[3] = {(b.roll - a.roll) / dt, (b.pitch - a.pitch) / dt, yaw_diff / dt};
        measure_gyro(rates, scenario.sensors, seed, static_cast<std::uint64_t>(k), out);
        const std::uint64_t idx = static_cast<std::uint64_t>(k) * 3;
        out.roll = head.roll + kAttitudeNoise * hash_gauss(seed, streams::kAttitude, idx);
        out.pitch = head.pitch + kAttitudeNoise * hash_gauss(seed, streams::kAttitude, idx + 1);
        out.yaw = head.yaw + kAttitudeNoise * hash_gauss(seed, streams::kAttitude, idx + 2);
        out.gait_phase = s.amplitude > 0 ? gait.phase(s.gait_time) : 0.0;
        out.step_count = s.steps;
        out.battery_v = 8.2 - 0.8 * std::min(1.0, t / 1800.0);  // a 2S pack draining over half an hour
        out.walking = s.walking;
        out.blocked = s.bumped;
        return out;
    }
};

SimulatedRobot::SimulatedRobot(Scenario scenario, cv::Size size, std::uint64_t seed)
    : impl_(std::make_unique<Impl>(std::move(scenario), size, seed)) {}
SimulatedRobot::~SimulatedRobot() = default;
SimulatedRobot::SimulatedRobot(SimulatedRobot&&) noexcept = default;
SimulatedRobot& SimulatedRobot::operator=(SimulatedRobot&&) noexcept = default;

SimulatedRobot::Frame SimulatedRobot::next_frame() {
    Impl& m = *impl_;
    Frame f;
    f.index = m.next_frame_index++;
    f.t = f.index / m.scenario.fps;
    m.now = f.t;
    m.extend_to(f.t + kLookahead_s);
    const BaseState s = m.state_at(f.t);
    const CameraPose pose = m.motion.head_pose(s, m.gait);
    const double exposure = m.scenario.effects.exposure_s;
    const CameraPose previous = m.head_pose(std::max(0.0, f.t - exposure));
    const bool blur = m.scenario.effects.motion_blur > 0 && exposure > 0;
    RenderedFrame r =
        m.renderer.render(pose, f.t, m.scenario.effects, blur ? &previous : nullptr,
                          hash64(m.seed, streams::kFrameNoise, static_cast<std::uint64_t>(f.index)));
    // Own copies: Renderer::render reuses per-thread buffers between calls.
    f.image = r.image.clone();
    f.depth = r.depth.clone();
    f.labels = r.labels.clone();
    f.truth.frame = f.index;
    f.truth.t = f.t;
    f.truth.camera = pose;
    f.truth.objects = objects_in_view(m.scenario.scene, f.t, m.K, pose, r.labels);
    f.truth.obstacle = obstacle_ahead(m.scenario.scene, pose, s.yaw, r.labels);
    const long nearest = std::lround(f.t * m.scenario.sensors.telemetry_hz);
    f.truth.sensors = m.sample(nearest);
    m.trim();
    return f;
}

void SimulatedRobot::advance_to(double t) {
    Impl& m = *impl_;
    if (!(t > m.now)) return;
    m.now = t;
    const long next = static_cast<long>(std::floor(t * m.scenario.fps + 1e-9)) + 1;
    m.next_frame_index = std::max(m.next_frame_index, static_cast<int>(next));
    m.extend_to(t + kLookahead_s);
    m.trim();
}

std::vector<Telemetry> SimulatedRobot::telemetry_until(double t) {
    Impl& m = *impl_;
    std::vector<Telemetry> out;
    const double hz = m.scenario.sensors.telemetry_hz;
    const double until = std::min(t, m.now);
    // Samples that fell out of the kept history are skipped rather than invented.
    const long oldest = static_cast<long>(std::ceil(m.first_tick * MotionModel::kTick_s * hz - 1e-9));
    if (m.next_sample < oldest) m.next_sample = oldest;
    while (static_cast<double>(m.next_sample) / hz <= until + 1e-9) out.push_back(m.sample(m.next_sample++));
    return out;
}

Telemetry SimulatedRobot::telemetry_now() const {
    Impl& m = *impl_;
    const long k = static_cast<long>(std::floor(m.now * m.scenario.sensors.telemetry_hz + 1e-9));
    return m.sample(k);
}

void SimulatedRobot::command(const MotionCommand& cmd) {
    Impl& m = *impl_;
    // Drop the look-ahead and apply the command from the current frame time on.
    const long keep = m.tick_of(m.now) - m.first_tick + 1;
    while (static_cast<long>(m.history.size()) > std::max(1L, keep)) m.history.pop_back();
    m.motion.apply(cmd, m.history.back());
    m.extend_to(m.now + kLookahead_s);
}

void SimulatedRobot::emergency_stop() {
    Impl& m = *impl_;
    const long keep = m.tick_of(m.now) - m.first_tick + 1;
    while (static_cast<long>(m.history.size()) > std::max(1L, keep)) m.history.pop_back();
    m.motion.emergency_stop(m.history.back());
    m.extend_to(m.now + kLookahead_s);
}

bool SimulatedRobot::walking() const {
    return impl_->state_at(impl_->now).walking;
}
bool SimulatedRobot::bumped() const {
    return impl_->state_at(impl_->now).bumped;
}
std::uint32_t SimulatedRobot::bumps() const {
    return impl_->state_at(impl_->now).bumps;
}
double SimulatedRobot::time() const {
    return impl_->now;
}
const Scenario& SimulatedRobot::scenario() const {
    return impl_->scenario;
}
const CameraIntrinsics& SimulatedRobot::intrinsics() const {
    return impl_->K;
}
CameraPose SimulatedRobot::camera_pose() const {
    return impl_->head_pose(impl_->now);
}

}  // namespace ers::sim
