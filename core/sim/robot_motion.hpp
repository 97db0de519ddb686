#pragma once
// How the simulated robot's walking base moves: integrated in fixed 1 ms ticks from the scenario and the
// motion commands (walk, stop, turn, side-step, climb, avoid), following the terrain height on stairs and
// slopes it climbs and stopping (a bump) at walls, boxes and anything it was not told to climb. The head
// camera's pose is the base plus the mount and the gait offset (sim/gait.hpp). Used by SimulatedRobot.
//   MotionModel m(scenario);  BaseState s = m.initial_state();  s = m.step(s);  CameraPose p = m.head_pose(s,
//   gait);

#include <cstdint>

#include "sim/gait.hpp"
#include "sim/robot.hpp"
#include "sim/scenario.hpp"
#include "sim/sensors.hpp"

namespace ers::sim {

/// The walking base at one tick. Positions world frame (metres), yaw radians about +z.
struct BaseState {
    double t = 0.0;
    double x = 0.0, y = 0.0, z = 0.0;  // z: height of the feet (terrain), smoothed
    double yaw = 0.0;
    double gait_time = 0.0;   // seconds of stepping so far (the gait's clock)
    double amplitude = 0.0;   // 0 standing .. 1 walking: gait motion and speed ramp with it
    bool walking = false;     // the legs are told to step
    bool bumped = false;      // stopped by something in the way
    std::uint32_t bumps = 0;  // bumps so far (a command clears `bumped`, not this)
    std::uint32_t steps = 0;  // heel strikes so far
    // The command being carried out.
    MotionCommand::Kind kind = MotionCommand::Kind::Stop;
    double speed_scale = 1.0;
    double turn_rate = 0.0;       // rad/s, + left
    double side_remaining = 0.0;  // metres still to side-step, + left
    double turn_remaining = 0.0;  // rad still to turn in place (avoid), + left
    bool resume_walk = false;     // walk again after the side-step
    bool climb_stairs = false, climb_slope = false;
    bool estop = false;
};

/// Linear interpolation between two consecutive ticks (discrete fields from `a`).
BaseState interpolate(const BaseState& a, const BaseState& b, double w);

class MotionModel {
  public:
    static constexpr double kTick_s = 0.001;
    static constexpr double kBodyRadius_m = 0.1;  // footprint used for bumps
    static constexpr double kSideStepSpeed_mps = 0.06;
    static constexpr double kAvoidTurnRate_rad_s = 0.6;
    static constexpr double kAvoidTurn_rad = 0.7854;  // 45 degrees
    static constexpr double kRamp_s = 0.3;            // start / stop of the gait

    explicit MotionModel(const Scenario& scenario);
    BaseState initial_state() const;
    BaseState step(const BaseState& s) const;
    void apply(const MotionCommand& cmd, BaseState& s) const;
    void emergency_stop(BaseState& s) const;

    CameraPose head_pose(const BaseState& s, const Gait& gait) const;
    SensorPose ultrasonic_pose(const BaseState& s, const Gait& gait) const;
    SensorPose infrared_pose(const BaseState& s, const Gait& gait) const;

    /// Height of the walkable surface at world (x, y): the floor, a stair tread or a ramp.
    double terrain_height(double x, double y) const;

  private:
    bool blocked(const BaseState& from, double x, double y) const;
    const Scenario& scenario_;
    bool fixed_;
};

}  // namespace ers::sim
