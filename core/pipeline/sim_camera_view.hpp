#pragma once
// The camera view a simulated stream's frame gets, as the pipeline would give it to the recogniser: the
// robot's intrinsics and the pose from the newest telemetry sample received by the frame's time (the mount
// alone until the first sample). The evaluations share it so that their base-row gate sees what `ers run`
// sees.
//   SimCameraView views(robot);
//   auto frame = robot.next_frame();
//   recognition::CameraView view = views.at(frame.truth.t);   // consumes robot.telemetry_until(t)

#include "common/telemetry.hpp"
#include "recognition/obstacle_recognizer.hpp"
#include "sim/robot.hpp"

namespace ers::pipeline {

class SimCameraView {
  public:
    explicit SimCameraView(sim::SimulatedRobot& robot) : robot_(robot) {}
    /// Takes the robot's telemetry up to time t (seconds) and returns the view at t.
    recognition::CameraView at(double t);

  private:
    sim::SimulatedRobot& robot_;
    Telemetry newest_;
    bool has_newest_ = false;
};

}  // namespace ers::pipeline
