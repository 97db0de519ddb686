// GyroWindow: the tracker's rotation prior from a telemetry stream, given only when the samples cover the
// frame interval.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "pipeline/gyro_window.hpp"

namespace {

using ers::Telemetry;
using ers::pipeline::GyroWindow;

// 20 Hz samples of a constant yaw rate from t0 to t1.
std::vector<Telemetry> yawing(double t0, double t1, double rate) {
    std::vector<Telemetry> out;
    for (double t = t0; t <= t1 + 1e-9; t += 0.05) {
        Telemetry s;
        s.t = t;
        s.gyro_rad_s[2] = rate;
        out.push_back(s);
    }
    return out;
}

// The rotation angle of R (radians).
double angle(const cv::Matx33d& R) {
    return std::acos(std::clamp((cv::trace(R) - 1.0) / 2.0, -1.0, 1.0));
}

TEST(GyroWindow, GivesTheRotationOverACoveredInterval) {
    GyroWindow g;
    g.add(yawing(0.0, 1.0, 0.3));
    EXPECT_FALSE(g.rotation_to(0.5).has_value()) << "the first frame has no interval";
    const auto R = g.rotation_to(0.6);
    ASSERT_TRUE(R.has_value());
    EXPECT_NEAR(angle(*R), 0.3 * 0.1, 1e-3);
}

TEST(GyroWindow, GivesNothingWhenTheSamplesDoNotCoverTheInterval) {
    GyroWindow late;  // samples start after the interval's start
    late.add(yawing(0.55, 1.0, 0.3));
    (void)late.rotation_to(0.5);
    EXPECT_FALSE(late.rotation_to(0.6).has_value());

    GyroWindow stalled;  // the newest sample is more than 0.1 s before the frame
    stalled.add(yawing(0.0, 0.3, 0.3));
    (void)stalled.rotation_to(0.4);
    EXPECT_FALSE(stalled.rotation_to(0.5).has_value());

    GyroWindow backwards;  // time does not advance
    backwards.add(yawing(0.0, 1.0, 0.3));
    (void)backwards.rotation_to(0.6);
    EXPECT_FALSE(backwards.rotation_to(0.6).has_value());
    EXPECT_FALSE(backwards.rotation_to(0.5).has_value());
}

TEST(GyroWindow, ForgetsSamplesOlderThanASecond) {
    GyroWindow g;
    g.add(yawing(0.0, 0.2, 0.3));
    (void)g.rotation_to(0.1);
    // A frame 2 s later: the old samples are gone, so the interval [0.1, 2.1] is not covered.
    g.add(yawing(2.05, 2.1, 0.3));
    EXPECT_FALSE(g.rotation_to(2.1).has_value());
    g.add(yawing(2.15, 2.2, 0.3));
    EXPECT_TRUE(g.rotation_to(2.15).has_value());
}

}  // namespace
