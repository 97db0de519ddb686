#include "pipeline/gyro_window.hpp"

#include "tracking/tracker.hpp"

namespace ers::pipeline {

void GyroWindow::add(const std::vector<Telemetry>& samples) {
    for (const Telemetry& s : samples) samples_.push_back(s);
}

std::optional<cv::Matx33d> GyroWindow::rotation_to(double t) {
    while (!samples_.empty() && samples_.front().t < t - 1.0) samples_.pop_front();
    const std::optional<double> t0 = previous_t_;
    previous_t_ = t;
    if (!t0 || !(t > *t0) || samples_.empty()) return std::nullopt;
    std::vector<Telemetry> due;
    for (const Telemetry& s : samples_)
        if (s.t <= t) due.push_back(s);
    if (due.empty() || due.front().t > *t0 || due.back().t < t - 0.1) return std::nullopt;
    return tracking::gyro_rotation(due, *t0, t);
}

}  // namespace ers::pipeline
