#pragma once
// The simulated walking robot: it walks through a scenario, renders its head camera frame by frame and
// samples its sensors at the telemetry rate, with exact ground truth for both. This is the robot the
// console drives when no hardware is plugged in, and the source of every training and test stream.
//   SimulatedRobot robot(*load_scenario("wall-ahead", 1), {320, 240}, 1);
//   auto frame = robot.next_frame();     // image, depth, labels, truth (gt.jsonl line)
//   for (auto& tm : robot.telemetry_until(frame.truth.t)) send(tm);
//
// Determinism: the same scenario, seed and size give the same frames and telemetry, byte for byte, however
// often and in whatever order frames and telemetry are asked for (noise is drawn per frame / per sample
// index from the seed, not from a shared stream).

#include <cstdint>
#include <memory>
#include <vector>

#include "sim/ground_truth.hpp"
#include "sim/renderer.hpp"
#include "sim/scenario.hpp"

namespace ers::sim {

/// What the robot is told to do (from the link or the console).
struct MotionCommand {
    enum class Kind { Walk, Stop, Turn, SideStep, ClimbStairs, ClimbSlope, AvoidLeft, AvoidRight };
    Kind kind = Kind::Walk;
    double value = 0.0;  // Turn: rad/s (+ left); SideStep: metres (+ left); Walk: speed scale (0 = default 1)
};

class SimulatedRobot {
  public:
    struct Frame {
        int index = 0;
        double t = 0.0;
        cv::Mat image;   // CV_8UC3 BGR, what the camera sends
        cv::Mat depth;   // CV_32F metres
        cv::Mat labels;  // CV_16U, see sim/renderer.hpp
        FrameTruth truth;
    };

    SimulatedRobot(Scenario scenario, cv::Size size, std::uint64_t seed);
    ~SimulatedRobot();
    SimulatedRobot(SimulatedRobot&&) noexcept;
    SimulatedRobot& operator=(SimulatedRobot&&) noexcept;

    /// Advances time by one camera frame (1 / fps) and renders it. Frame 0 is at t = 0.
    Frame next_frame();
    /// Telemetry samples due (at k / telemetry_hz) up to and including time t, not returned before.
    std::vector<Telemetry> telemetry_until(double t);
    /// Telemetry at the current time, without consuming the stream.
    Telemetry telemetry_now() const;
    /// Advances time to t seconds (no-op if t <= time()) without rendering, for users that need only the
    /// motion and telemetry (ers-robot-sim). The frames in between are skipped: the next next_frame() is the
    /// first one due after t. A command() after it takes effect from t (not from the last frame's time).
    void advance_to(double t);

    void command(const MotionCommand& cmd);
    void emergency_stop();
    bool walking() const;
    /// The base was stopped by something in the way (a wall, a box, stairs or a slope it was not told to
    /// climb) and has not been commanded since.
    bool bumped() const;
    /// Bumps so far. A bump is cleared by the next command (Telemetry::blocked tells the host, which may
    /// answer within the same frame), so whoever scores a run counts these, not bumped() after the frame.
    std::uint32_t bumps() const;

    double time() const;
    const Scenario& scenario() const;
    const CameraIntrinsics& intrinsics() const;
    CameraPose camera_pose() const;  // at the current time

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace ers::sim
