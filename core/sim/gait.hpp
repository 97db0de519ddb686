#pragma once
// A biped's walking gait as seen by its head camera: the periodic bob, sway, roll, pitch and yaw of each
// step, heel-strike jolts and single/double support phases. Paper 1 (walking pattern) and 2.1 (the camera
// sways with every step). Defaults are documented in docs/simulation.md.
//   Gait gait(GaitParams{});  auto head = gait.head_offset(t);

#include <Eigen/Core>

namespace ers::sim {

struct GaitParams {
    double step_frequency_hz = 1.5;  // steps per second (two steps per gait cycle)
    double stride_m = 0.08;          // forward distance per step; speed = stride * frequency
    double bob_m = 0.012;            // vertical head bob amplitude (twice per cycle)
    double sway_m = 0.015;           // lateral sway amplitude (once per cycle)
    double roll_deg = 2.5;           // roll oscillation amplitude
    double pitch_deg = 2.0;          // pitch oscillation amplitude
    double yaw_deg = 1.5;            // yaw oscillation amplitude
    double heel_strike_deg = 1.2;    // pitch jolt at each heel strike, decaying over ~60 ms
    double heel_strike_m = 0.004;    // vertical jolt at heel strike
    double double_support = 0.2;     // fraction of each step with both feet on the floor
};

/// Head motion relative to the robot's walking base at time t while walking (zero when standing).
struct HeadOffset {
    Eigen::Vector3d position_m{0, 0, 0};  // in the robot's base frame: x forward, y left, z up
    double roll = 0, pitch = 0, yaw = 0;  // radians, CameraPose's sign conventions
};

enum class SupportPhase { Double, SingleLeft, SingleRight };

class Gait {
  public:
    explicit Gait(GaitParams params = {});
    const GaitParams& params() const { return params_; }
    double speed_mps() const { return params_.stride_m * params_.step_frequency_hz; }

    /// Head offset at gait time t (seconds since walking began).
    HeadOffset head_offset(double t) const;
    /// Phase within the gait cycle in [0, 1): 0 = left heel strike, 0.5 = right heel strike.
    double phase(double t) const;
    SupportPhase support(double t) const;

  private:
    GaitParams params_;
};

}  // namespace ers::sim
