#include "sim/robot_motion.hpp"

#include <algorithm>
#include <cmath>

namespace ers::sim {

namespace {
constexpr double kDeg = M_PI / 180.0;

double lerp(double a, double b, double w) {
    return a + (b - a) * w;
}

// (x, y) in the frame of a rectangle at `origin` turned by `yaw`.
Eigen::Vector2d local(const Eigen::Vector2d& origin, double yaw, double x, double y) {
    const double dx = x - origin.x(), dy = y - origin.y();
    return {std::cos(yaw) * dx + std::sin(yaw) * dy, -std::sin(yaw) * dx + std::cos(yaw) * dy};
}

// Does a circle of radius r at p (local frame) touch the rectangle [x0, x1] x [y0, y1]?
bool touches(const Eigen::Vector2d& p, double x0, double x1, double y0, double y1, double r) {
    const double cx = std::clamp(p.x(), x0, x1), cy = std::clamp(p.y(), y0, y1);
    return (p.x() - cx) * (p.x() - cx) + (p.y() - cy) * (p.y() - cy) < r * r;
}

struct Offset {
    Eigen::Vector3d p;
    double roll, pitch, yaw;
};
Offset scaled_offset(const BaseState& s, const Gait& gait) {
    const HeadOffset o = gait.head_offset(s.gait_time);
    const double a = s.amplitude;
    return {o.position_m * a, o.roll * a, o.pitch * a, o.yaw * a};
}

Eigen::Vector3d body_point(const BaseState& s, const Eigen::Vector3d& local_p) {
    const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
    return {s.x + c * local_p.x() - sn * local_p.y(), s.y + sn * local_p.x() + c * local_p.y(),
            s.z + local_p.z()};
}
}  // namespace

BaseState interpolate(const BaseState& a, const BaseState& b, double w) {
    BaseState s = a;
    s.t = lerp(a.t, b.t, w);
    s.x = lerp(a.x, b.x, w);
    s.y = lerp(a.y, b.y, w);
    s.z = lerp(a.z, b.z, w);
    s.yaw = a.yaw + std::remainder(b.yaw - a.yaw, 2 * M_PI) * w;
    s.gait_time = lerp(a.gait_time, b.gait_time, w);
    s.amplitude = lerp(a.amplitude, b.amplitude, w);
    return s;
}

MotionModel::MotionModel(const Scenario& scenario)
    : scenario_(scenario), fixed_(scenario.camera == MountKind::Fixed) {}

BaseState MotionModel::initial_state() const {
    BaseState s;
    s.x = scenario_.start_xy.x();
    s.y = scenario_.start_xy.y();
    s.yaw = scenario_.start_yaw;
    s.z = terrain_height(s.x, s.y);
    if (!fixed_ && scenario_.walking) {
        s.kind = MotionCommand::Kind::Walk;
        s.walking = true;
        s.amplitude = 1.0;  // already walking at t = 0
        s.turn_rate = scenario_.turn_rate_rad_s;
    }
    return s;
}

double MotionModel::terrain_height(double x, double y) const {
    double h = 0.0;
    for (const Stairs& st : scenario_.scene.stairs) {
        const Eigen::Vector2d p = local(st.start, st.yaw, x, y);
        const double run = st.steps * st.tread_m;
        if (std::abs(p.y()) > st.width_m / 2 || p.x() < 0 || p.x() > run + st.landing_m) continue;
        const int step = std::min(st.steps - 1, static_cast<int>(p.x() / st.tread_m));
        h = std::max(h, p.x() >= run ? st.steps * st.riser_m : (step + 1) * st.riser_m);
    }
    for (const Slope& sl : scenario_.scene.slopes) {
        const Eigen::Vector2d p = local(sl.start, sl.yaw, x, y);
        if (std::abs(p.y()) > sl.width_m / 2 || p.x() < 0 || p.x() > sl.length_m + sl.top_m) continue;
        const double t = std::tan(sl.angle_deg * kDeg);
        h = std::max(h, std::min(p.x(), sl.length_m) * t);
    }
    return h;
}

bool MotionModel::blocked(const BaseState& from, double x, double y) const {
    const double r = kBodyRadius_m;
    const Scene& sc = scenario_.scene;
    for (const Wall& w : sc.walls) {
        const Eigen::Vector2d p = local(w.centre, w.yaw, x, y);
        if (touches(p, -w.thickness_m / 2, w.thickness_m / 2, -w.width_m / 2, w.width_m / 2, r)) return true;
    }
    for (const Box& b : sc.boxes) {
        const Eigen::Vector2d p = local(b.centre, b.yaw, x, y);
        if (touches(p, -b.size_m.x() / 2, b.size_m.x() / 2, -b.size_m.y() / 2, b.size_m.y() / 2, r))
            return true;
    }
    // Stairs and slopes stop the robot unless it climbs them (or is already on them).
    auto climbable = [&](const Eigen::Vector2d& origin, double yaw, double length, double width,
                         bool allowed) {
        const Eigen::Vector2d p = local(origin, yaw, x, y), q = local(origin, yaw, from.x, from.y);
        const bool now_on = touches(q, 0, length, -width / 2, width / 2, r);
        return !allowed && !now_on && touches(p, 0, length, -width / 2, width / 2, r);
    };
    const bool auto_climb = scenario_.auto_climb;
    for (const Stairs& st : sc.stairs)
        if (climbable(st.start, st.yaw, st.steps * st.tread_m + st.landing_m, st.width_m,
                      auto_climb || from.climb_stairs))
            return true;
    for (const Slope& sl : sc.slopes)
        if (climbable(sl.start, sl.yaw, sl.length_m + sl.top_m, sl.width_m, auto_climb || from.climb_slope))
            return true;
    return false;
}

BaseState MotionModel::step(const BaseState& in) const {
    BaseState s = in;
    const double dt = kTick_s;
    s.t = in.t + dt;
    if (fixed_) return s;  // a tripod never moves

    using K = MotionCommand::Kind;
    double forward = 0.0, lateral = 0.0, turn = 0.0;
    const double speed = scenario_.gait.stride_m * scenario_.gait.step_frequency_hz;
    if (s.estop) {
        s.walking = false;
    } else {
        switch (s.kind) {
            case K::Stop:
                s.walking = false;
                break;
            case K::Walk:
            case K::ClimbStairs:
            case K::ClimbSlope:
            case K::Turn:
                s.walking = true;
                forward = speed * s.speed_scale;
                turn = s.turn_rate;
                break;
            case K::SideStep: {
                s.walking = true;
                const double d = std::copysign(std::min(std::abs(s.side_remaining), kSideStepSpeed_mps * dt),
                                               s.side_remaining);
                lateral = d / dt;
                s.side_remaining -= d * s.amplitude;
                if (std::abs(s.side_remaining) < 1e-6) s.kind = s.resume_walk ? K::Walk : K::Stop;
                break;
            }
            case K::AvoidLeft:
            case K::AvoidRight: {
                s.walking = true;
                const double d = std::copysign(
                    std::min(std::abs(s.turn_remaining), kAvoidTurnRate_rad_s * dt), s.turn_remaining);
                turn = d / dt;
                s.turn_remaining -= d * s.amplitude;
                if (std::abs(s.turn_remaining) < 1e-6) s.kind = K::Walk, s.turn_rate = 0.0;
                break;
            }
        }
    }
    // The gait starts and stops over kRamp_s; speed follows it.
    const double target = s.walking ? 1.0 : 0.0;
    s.amplitude = std::clamp(s.amplitude + std::copysign(dt / kRamp_s, target - s.amplitude), 0.0, 1.0);
    if (s.estop) s.amplitude = std::max(0.0, s.amplitude - 4 * dt / kRamp_s);  // freezes fast
    if (s.amplitude > 0) {
        const double f = scenario_.gait.step_frequency_hz;
        const double before = std::floor(s.gait_time * f);
        s.gait_time += dt;
        if (std::floor(s.gait_time * f) > before) ++s.steps;
    }
    const double a = s.amplitude;
    const double yaw = s.yaw + turn * a * dt;
    const double c = std::cos(yaw), sn = std::sin(yaw);
    const double nx = s.x + (forward * c - lateral * sn) * a * dt;
    const double ny = s.y + (forward * sn + lateral * c) * a * dt;
    s.yaw = std::remainder(yaw, 2 * M_PI);
    if ((nx != s.x || ny != s.y) && blocked(in, nx, ny)) {
        if (!s.bumped) ++s.bumps;
        s.bumped = true;
        s.kind = K::Stop;
        s.walking = false;
    } else {
        s.x = nx;
        s.y = ny;
    }
    const double ground = terrain_height(s.x, s.y);
    s.z += (ground - s.z) * std::min(1.0, dt / 0.1);
    return s;
}

void MotionModel::apply(const MotionCommand& cmd, BaseState& s) const {
    using K = MotionCommand::Kind;
    if (fixed_) return;
    s.estop = false;
    s.bumped = false;
    switch (cmd.kind) {
        case K::Walk:
            s.kind = K::Walk;
            s.speed_scale = cmd.value > 0 ? cmd.value : 1.0;
            s.turn_rate = scenario_.turn_rate_rad_s;
            break;
        case K::Stop:
            s.kind = K::Stop;
            break;
        case K::Turn:
            s.kind = K::Turn;
            s.turn_rate = cmd.value;
            break;
        case K::SideStep:
            s.resume_walk = s.kind != K::Stop;
            s.kind = K::SideStep;
            s.side_remaining = cmd.value;
            break;
        case K::ClimbStairs:
            s.kind = K::ClimbStairs;
            s.climb_stairs = true;
            s.turn_rate = 0.0;
            break;
        case K::ClimbSlope:
            s.kind = K::ClimbSlope;
            s.climb_slope = true;
            s.turn_rate = 0.0;
            break;
        case K::AvoidLeft:
        case K::AvoidRight:
            s.kind = cmd.kind;
            s.turn_remaining =
                (cmd.kind == K::AvoidLeft ? 1.0 : -1.0) * (cmd.value > 0 ? cmd.value : kAvoidTurn_rad);
            break;
    }
}

void MotionModel::emergency_stop(BaseState& s) const {
    s.estop = true;
    s.walking = false;
    s.kind = MotionCommand::Kind::Stop;
}

CameraPose MotionModel::head_pose(const BaseState& s, const Gait& gait) const {
    const Offset o = scaled_offset(s, gait);
    CameraPose p;
    p.position = body_point(s, o.p + Eigen::Vector3d(0, 0, scenario_.mount.height_m));
    p.roll = o.roll;
    p.pitch = scenario_.mount.pitch_deg * kDeg + o.pitch;
    p.yaw = std::remainder(s.yaw + o.yaw, 2 * M_PI);
    return p;
}

SensorPose MotionModel::ultrasonic_pose(const BaseState& s, const Gait& gait) const {
    const Offset o = scaled_offset(s, gait);
    SensorPose p;
    p.origin = body_point(s, {0.05, o.p.y(), scenario_.sensors.ultrasonic_height_m + o.p.z()});
    p.yaw = s.yaw + o.yaw;
    p.pitch = 0.5 * o.pitch;
    return p;
}

SensorPose MotionModel::infrared_pose(const BaseState& s, const Gait& gait) const {
    const Offset o = scaled_offset(s, gait);
    SensorPose p;
    p.origin = body_point(s, {0.05, o.p.y(), scenario_.sensors.infrared_height_m + o.p.z()});
    p.yaw = s.yaw + o.yaw;
    p.pitch = 0.5 * o.pitch;
    return p;
}

}  // namespace ers::sim
