#include "sim/gait.hpp"

#include <algorithm>
#include <cmath>

namespace ers::sim {

namespace {
constexpr double kDeg = M_PI / 180.0;
// Heel-strike jolt shape: rises in ~15 ms and has mostly died out ~60 ms after the strike.
constexpr double kJoltRise_s = 0.015;

double jolt(double since_strike_s) {
    if (since_strike_s < 0) return 0.0;
    const double u = since_strike_s / kJoltRise_s;
    return u * std::exp(1.0 - u);  // peaks at 1 when u = 1
}
}  // namespace

Gait::Gait(GaitParams params) : params_(params) {}

double Gait::phase(double t) const {
    if (params_.step_frequency_hz <= 0) return 0.0;
    const double cycles = std::max(0.0, t) * params_.step_frequency_hz / 2.0;
    return cycles - std::floor(cycles);
}

SupportPhase Gait::support(double t) const {
    const double p = phase(t);
    const double in_step = p < 0.5 ? p * 2.0 : (p - 0.5) * 2.0;  // [0, 1) within one step
    if (in_step < params_.double_support) return SupportPhase::Double;
    return p < 0.5 ? SupportPhase::SingleLeft : SupportPhase::SingleRight;
}

HeadOffset Gait::head_offset(double t) const {
    HeadOffset o;
    if (t < 0 || params_.step_frequency_hz <= 0) return o;
    const double p = phase(t);                                  // 0 = left heel strike
    const double s = p < 0.5 ? p * 2.0 : (p - 0.5) * 2.0;       // phase within the current step
    const double since_strike = s / params_.step_frequency_hz;  // seconds since the last heel strike
    const double step_angle = 2.0 * M_PI * s;
    const double cycle_angle = 2.0 * M_PI * p;

    // Inverted pendulum: the head is lowest at heel strike (double support), highest at mid stance.
    o.position_m.z() = -params_.bob_m * std::cos(step_angle) - params_.heel_strike_m * jolt(since_strike);
    // The body shifts over the stance foot: left (+y) while the left foot carries it.
    o.position_m.y() = params_.sway_m * std::sin(cycle_angle);
    // Small surge: the head runs ahead of the mean walking speed at mid stance.
    o.position_m.x() = 0.15 * params_.stride_m * std::sin(step_angle) / (2.0 * M_PI);
    // Leaning over the stance foot puts the left side down (negative roll) during left stance; lags sway.
    o.roll = -params_.roll_deg * kDeg * std::sin(cycle_angle - 0.3);
    // Nodding twice per cycle, plus the jolt of each heel strike (head tips down).
    o.pitch =
        params_.pitch_deg * kDeg * std::sin(step_angle) + params_.heel_strike_deg * kDeg * jolt(since_strike);
    // Hips and shoulders twist once per cycle.
    o.yaw = params_.yaw_deg * kDeg * std::cos(cycle_angle);
    return o;
}

}  // namespace ers::sim
