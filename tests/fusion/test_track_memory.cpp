// The obstacle track's memory: its class is the majority of its recent sightings, and an established track
// stays in the verdict for a while after the recogniser loses it, as long as the robot walks on towards it
// and the range sensors still answer (ObstacleFusionParams::track_class_window, persist_frames).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "fusion/obstacle_fusion.hpp"

using namespace ers;
using namespace ers::fusion;

namespace {
constexpr double kDeg = M_PI / 180.0;

/// What the recogniser says on frame i (detected, class), what the range sensors read and the robot's
/// heading.
struct FrameScript {
    std::function<bool(int)> seen;
    std::function<ObstacleClass(int)> cls = [](int) { return ObstacleClass::Slope; };
    double echo_m = 0.9;  // ultrasonic and infrared (NaN: no echo)
    std::function<double(int)> yaw = [](int) { return 0.0; };
};

/// Runs `frames` frames of a robot walking at 1.5 steps/s (stride 8 cm) and returns every verdict.
std::vector<Verdict> run(const FrameScript& script, int frames, ObstacleFusionParams params = {}) {
    params.stride_m = 0.08;
    ObstacleFusion fusion(params);
    const cv::Mat frame(240, 320, CV_8UC3, cv::Scalar(90, 100, 110));  // no edges: the ROI's bottom
    std::vector<Verdict> verdicts;
    Telemetry last;
    for (int i = 0; i < frames; ++i) {
        ObstacleFusionInput in;
        in.frame = frame;
        in.t = i / 30.0;
        in.intrinsics = CameraIntrinsics::from_hfov(320, 240, 56.0);
        in.detected = script.seen(i);
        in.cls = in.detected ? script.cls(i) : ObstacleClass::None;
        in.roi = in.detected ? cv::Rect(100, 120, 120, 60) : cv::Rect();
        in.roi_kind = RoiKind::Outline;
        Telemetry s;
        s.t = in.t;
        s.walking = true;
        s.step_count = static_cast<std::uint32_t>(1.5 * in.t);
        s.pitch = 12.0 * kDeg;
        s.yaw = script.yaw(i);
        s.ultrasonic_m = s.infrared_m = script.echo_m;
        in.telemetry.push_back(s);
        in.latest_telemetry = i > 0 ? &last : nullptr;
        last = s;
        verdicts.push_back(fusion.update(in).verdict);
    }
    return verdicts;
}
}  // namespace

TEST(TrackMemory, AnEstablishedObstacleStaysWhenTheRecogniserLosesIt) {
    FrameScript script;
    script.seen = [](int i) { return i < 60; };
    const auto v = run(script, 120);
    ASSERT_EQ(v[59].cls, ObstacleClass::Slope);
    EXPECT_FALSE(v[59].remembered);
    // Lost on frame 60: still the slope, its distance carried on by odometry (closing at 0.12 m/s).
    for (int i : {61, 80, 110}) {
        EXPECT_EQ(v[i].cls, ObstacleClass::Slope) << i;
        EXPECT_TRUE(v[i].remembered) << i;
        EXPECT_TRUE(v[i].climbable) << i;
        ASSERT_TRUE(v[i].distance.valid) << i;
    }
    EXPECT_NEAR(v[60].distance.distance_m - v[110].distance.distance_m, 0.12 * 50 / 30.0, 0.05);
    // Dead reckoning: the uncertainty grows with the time since it was seen.
    EXPECT_GT(v[110].distance.sd_m, v[61].distance.sd_m + 0.01);
}

TEST(TrackMemory, ItEndsAfterPersistFrames) {
    FrameScript script;
    script.seen = [](int i) { return i < 60; };
    ObstacleFusionParams p;
    p.persist_frames = 20;
    const auto v = run(script, 120, p);
    EXPECT_TRUE(v[79].remembered);  // the 20th frame without it
    EXPECT_EQ(v[80].cls, ObstacleClass::None);
    EXPECT_FALSE(v[80].distance.valid);
}

TEST(TrackMemory, NoEchoNoMemory) {
    // A false alarm on open floor: nothing answers the range sensors, so the track is dropped as before.
    FrameScript script;
    script.seen = [](int i) { return i < 60; };
    script.echo_m = NAN;
    const auto v = run(script, 100);
    EXPECT_EQ(v[59].cls, ObstacleClass::Slope);
    for (int i = 60; i < 100; ++i) EXPECT_FALSE(v[i].remembered) << i;
    EXPECT_EQ(v[70].cls, ObstacleClass::None);
}

TEST(TrackMemory, NotAfterTheRobotTurnsAway) {
    FrameScript script;
    script.seen = [](int i) { return i < 60; };
    script.yaw = [](int i) { return i < 70 ? 0.0 : 30.0 * kDeg; };
    const auto v = run(script, 100);
    EXPECT_TRUE(v[65].remembered);
    EXPECT_EQ(v[75].cls, ObstacleClass::None);
}

TEST(TrackMemory, AShortTrackIsNotEstablished) {
    FrameScript script;
    script.seen = [](int i) { return i >= 40 && i < 50; };  // 10 frames, established_frames is 30
    const auto v = run(script, 80);
    EXPECT_EQ(v[45].cls, ObstacleClass::Slope);
    EXPECT_EQ(v[60].cls, ObstacleClass::None);
    for (const Verdict& x : v) EXPECT_FALSE(x.remembered);
}

TEST(TrackMemory, TheClassIsTheTracksMajority) {
    // A slope called wall on every third frame (close to a ramp the cascade's box sees its face) stays a
    // slope; with a window of one frame the verdict follows the recogniser.
    FrameScript script;
    script.seen = [](int) { return true; };
    script.cls = [](int i) { return i >= 30 && i % 3 == 0 ? ObstacleClass::Wall : ObstacleClass::Slope; };
    const auto smoothed = run(script, 90);
    for (int i = 30; i < 90; ++i) EXPECT_EQ(smoothed[i].cls, ObstacleClass::Slope) << i;
    ObstacleFusionParams raw;
    raw.track_class_window = 1;
    const auto v = run(script, 90, raw);
    EXPECT_EQ(v[60].cls, ObstacleClass::Wall);
    EXPECT_EQ(v[61].cls, ObstacleClass::Slope);
}

// Not the memory, but the same scripted walk: the filter's own sd falls to millimetres over a few dozen
// frames of readings it takes as independent; the verdict states at least distance_sd_floor_relative of the
// distance.
TEST(TrackMemory, TheStatedSdIsNotBelowTheFloor) {
    FrameScript script;
    script.seen = [](int) { return true; };
    script.cls = [](int) { return ObstacleClass::Wall; };  // its echoes enter the filter every frame
    ObstacleFusionParams bare;
    bare.distance_sd_floor_relative = 0;
    const auto own = run(script, 90, bare);
    const auto stated = run(script, 90);
    const double floor = ObstacleFusionParams{}.distance_sd_floor_relative;
    ASSERT_GT(floor, 0);
    ASSERT_TRUE(own[89].distance.valid && stated[89].distance.valid);
    EXPECT_LT(own[89].distance.sd_m, floor * own[89].distance.distance_m) << "the floor would not matter";
    EXPECT_DOUBLE_EQ(own[89].distance.distance_m, stated[89].distance.distance_m) << "estimate unchanged";
    for (int i = 10; i < 90; ++i) {
        ASSERT_TRUE(stated[i].distance.valid) << i;
        EXPECT_GE(stated[i].distance.sd_m, floor * stated[i].distance.distance_m - 1e-12) << i;
    }
}
