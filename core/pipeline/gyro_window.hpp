#pragma once
// The gyro's rotation prior for the tracker, frame by frame, from a stream of telemetry: the samples of the
// last second, and the rotation from one frame's time to the next when the samples cover that interval.
// Shared by the pipeline, `ers track` and `ers bench tracking`, so all three give the tracker the same prior.
//   GyroWindow gyro;
//   gyro.add(source.telemetry());
//   if (auto R = gyro.rotation_to(frame_t)) tracker->set_rotation_prior(*R);

#include <deque>
#include <optional>
#include <vector>

#include <opencv2/core/matx.hpp>

#include "common/telemetry.hpp"

namespace ers::pipeline {

class GyroWindow {
  public:
    /// Samples in time order (the link's and the simulator's order); older than a second are dropped at
    /// the next rotation_to.
    void add(const std::vector<Telemetry>& samples);

    /// The camera's rotation from the previous call's time to t (tracking::gyro_rotation over the samples
    /// due by t), or nothing: on the first call, when t does not advance, or when the samples do not cover
    /// the interval (none at or before its start, or none within 0.1 s of its end). Telemetry on another
    /// clock or a stalled link so gives no prior rather than a wrong one. Each call moves the start on.
    std::optional<cv::Matx33d> rotation_to(double t);

  private:
    std::deque<Telemetry> samples_;
    std::optional<double> previous_t_;
};

}  // namespace ers::pipeline
