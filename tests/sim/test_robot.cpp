// The simulated robot: determinism, camera sway, motion commands, ground truth (sim/robot.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "sim/robot.hpp"
#include "sim/scenario.hpp"

using namespace ers::sim;

namespace {
const cv::Size kSmall{160, 120};

Scenario bare_floor(MountKind camera) {
    Scenario s;
    s.name = "bare-floor";
    s.scene.floor.texture = TextureKind::Tiles;
    s.scene.floor.contrast = 0.8f;
    s.scene.floor.scale_m = 0.15f;
    s.scene.light.shadows = false;
    s.camera = camera;
    s.effects = SensorEffects::none();
    return s;
}

Scenario wall_at(double face_x, MountKind camera) {
    Scenario s = bare_floor(camera);
    Wall w;
    w.thickness_m = 0.1;
    w.centre = {face_x + 0.05, 0.0};
    w.width_m = 3.0;
    w.height_m = 1.0;
    w.material.texture = TextureKind::Bricks;
    s.scene.walls.push_back(w);
    return s;
}

// Mean absolute global image shift between consecutive frames (phase correlation on the lower half).
double mean_global_motion(SimulatedRobot& robot, int frames) {
    cv::Mat prev;
    double total = 0;
    for (int i = 0; i < frames; ++i) {
        cv::Mat grey, f;
        cv::cvtColor(robot.next_frame().image, grey, cv::COLOR_BGR2GRAY);
        grey(cv::Rect(0, grey.rows / 2, grey.cols, grey.rows / 2)).convertTo(f, CV_64F);
        if (!prev.empty()) {
            const cv::Point2d shift = cv::phaseCorrelate(prev, f);
            total += std::hypot(shift.x, shift.y);
        }
        prev = f;
    }
    return total / (frames - 1);
}
}  // namespace

TEST(SimulatedRobot, SameScenarioSeedAndSizeGiveTheSameBytes) {
    auto scenario = load_scenario("people-crossing", 5);
    ASSERT_TRUE(scenario.ok());
    SimulatedRobot a(*scenario, kSmall, 5), b(*scenario, kSmall, 5);
    std::vector<ers::Telemetry> tb;
    for (int i = 0; i < 8; ++i) {
        // b is asked for telemetry between frames: that must not change any frame.
        if (i % 2)
            for (const auto& t : b.telemetry_until(b.time())) tb.push_back(t);
        b.telemetry_now();
        const auto fa = a.next_frame(), fb = b.next_frame();
        ASSERT_EQ(fa.image.size(), fb.image.size());
        EXPECT_EQ(cv::norm(fa.image, fb.image, cv::NORM_INF), 0.0) << "frame " << i;
        EXPECT_EQ(to_json(fa.truth).dump(), to_json(fb.truth).dump()) << "frame " << i;
    }
    // Telemetry streams agree too, whenever they are drained.
    for (const auto& t : b.telemetry_until(b.time())) tb.push_back(t);
    const auto ta = a.telemetry_until(a.time());
    ASSERT_FALSE(ta.empty());
    ASSERT_EQ(ta.size(), tb.size());
    for (std::size_t i = 0; i < ta.size(); ++i) {
        EXPECT_EQ(ta[i].t, tb[i].t);
        EXPECT_EQ(to_json(ta[i]).dump(), to_json(tb[i]).dump());
    }
    SimulatedRobot c(*scenario, kSmall, 6);
    const auto f0 = SimulatedRobot(*scenario, kSmall, 5).next_frame();
    EXPECT_GT(cv::norm(c.next_frame().image, f0.image, cv::NORM_L1), 0.0);  // another seed, other noise
}

TEST(SimulatedRobot, WalkingCameraSwaysAndFixedOneDoesNot) {
    SimulatedRobot walking(bare_floor(MountKind::Walking), kSmall, 1);
    SimulatedRobot fixed(bare_floor(MountKind::Fixed), kSmall, 1);
    const double moving = mean_global_motion(walking, 12);
    const double still = mean_global_motion(fixed, 12);
    EXPECT_GT(moving, 0.5) << "walking camera global motion (px/frame)";
    EXPECT_LT(still, 0.05) << "fixed camera global motion (px/frame)";
    EXPECT_EQ(fixed.camera_pose().position,
              SimulatedRobot(bare_floor(MountKind::Fixed), kSmall, 1).camera_pose().position);
}

TEST(SimulatedRobot, WallBaseLandsOnThePredictedRow) {
    SimulatedRobot robot(wall_at(1.5, MountKind::Fixed), {320, 240}, 1);
    const auto f = robot.next_frame();
    const CameraPose pose = f.truth.camera;
    const cv::Point2d base = robot.intrinsics().project(pose.world_to_camera({1.5, 0.0, 0.0}));
    int row = -1;  // first floor pixel below the wall in the centre column
    for (int y = 0; y < f.labels.rows; ++y)
        if (f.labels.at<std::uint16_t>(y, 160) == 1) {
            row = y;
            break;
        }
    EXPECT_NEAR(row, base.y, 1.0);
    EXPECT_EQ(f.truth.obstacle.cls, ObstacleClass::Wall);
    EXPECT_NEAR(f.truth.obstacle.distance_m, 1.5, 1e-6);
}

TEST(SimulatedRobot, UltrasonicReadsAWallWithinItsNoise) {
    for (double d : {0.5, 1.0, 1.5}) {
        // The ranger sits 5 cm ahead of the base: its face is d from the sensor.
        SimulatedRobot robot(wall_at(d + 0.05, MountKind::Fixed), kSmall, 3);
        robot.next_frame();
        for (int i = 0; i < 40; ++i) robot.next_frame();
        const auto samples = robot.telemetry_until(robot.time());
        ASSERT_GE(samples.size(), 20u);
        const double sigma = robot.scenario().sensors.ultrasonic_noise_m + 0.01 * d;
        double mean = 0;
        for (const auto& s : samples) {
            EXPECT_NEAR(s.ultrasonic_true_m, d, 1e-3);
            EXPECT_NEAR(s.ultrasonic_m, d, 4 * sigma);
            mean += s.ultrasonic_m / samples.size();
        }
        EXPECT_NEAR(mean, d, 2 * sigma);
    }
}

TEST(SimulatedRobot, StairsTruthCarriesTheScenarioRiserAndTread) {
    auto scenario = load_scenario("stairs-ahead", 11);
    ASSERT_TRUE(scenario.ok());
    const Stairs st = scenario->scene.stairs.at(0);
    SimulatedRobot robot(*scenario, kSmall, 11);
    const auto f = robot.next_frame();
    EXPECT_EQ(f.truth.obstacle.cls, ObstacleClass::Stairs);
    EXPECT_DOUBLE_EQ(f.truth.obstacle.riser_m, st.riser_m);
    EXPECT_DOUBLE_EQ(f.truth.obstacle.tread_m, st.tread_m);
    EXPECT_EQ(f.truth.obstacle.steps, st.steps);
    EXPECT_GT(f.truth.obstacle.roi[2], 0);
    // And the gt.jsonl line carries them.
    auto back = frame_truth_from_json(to_json(f.truth));
    ASSERT_TRUE(back.ok());
    EXPECT_NEAR(back->obstacle.riser_m, st.riser_m, 1e-9);
    EXPECT_NEAR(back->obstacle.tread_m, st.tread_m, 1e-9);
}

TEST(SimulatedRobot, WalksAtStrideTimesFrequencyAndStopsAtAWall) {
    Scenario s = wall_at(0.6, MountKind::Walking);
    s.fps = 10;
    SimulatedRobot robot(s, {64, 48}, 1);
    robot.next_frame();
    for (int i = 0; i < 10; ++i) robot.next_frame();  // 1 s
    EXPECT_NEAR(robot.camera_pose().position.x(), s.gait.stride_m * s.gait.step_frequency_hz, 0.03);
    for (int i = 0; i < 80; ++i) robot.next_frame();  // long enough to reach the wall
    EXPECT_FALSE(robot.walking());
    EXPECT_LT(robot.camera_pose().position.x(), 0.6 - 0.05);  // bumped, did not walk through
    EXPECT_GT(robot.camera_pose().position.x(), 0.35);
    // It says so in its telemetry, until it is told to move again.
    EXPECT_TRUE(robot.bumped());
    EXPECT_TRUE(robot.telemetry_now().blocked);
    EXPECT_EQ(robot.bumps(), 1u);
    robot.command({MotionCommand::Kind::Stop, 0.0});
    robot.next_frame();
    EXPECT_FALSE(robot.telemetry_now().blocked);
    EXPECT_EQ(robot.bumps(), 1u);  // the count stays for whoever scores the run
}

TEST(SimulatedRobot, CommandsTurnStopAndClimb) {
    Scenario s = bare_floor(MountKind::Walking);
    Stairs st;
    st.start = {0.3, 0.0};
    st.steps = 3;
    st.riser_m = 0.05;
    st.tread_m = 0.12;
    s.scene.stairs.push_back(st);
    s.fps = 10;
    SimulatedRobot robot(s, {64, 48}, 1);
    robot.next_frame();
    for (int i = 0; i < 40; ++i) robot.next_frame();
    EXPECT_FALSE(robot.walking());  // stopped at the first riser: it was not told to climb
    robot.command({MotionCommand::Kind::ClimbStairs, 0.0});
    for (int i = 0; i < 60; ++i) robot.next_frame();
    EXPECT_NEAR(robot.camera_pose().position.z(), s.mount.height_m + 3 * 0.05, 0.03);  // on the landing
    robot.emergency_stop();
    robot.next_frame();
    const double x = robot.camera_pose().position.x();
    for (int i = 0; i < 10; ++i) robot.next_frame();
    EXPECT_FALSE(robot.walking());
    EXPECT_NEAR(robot.camera_pose().position.x(), x, 0.01);

    Scenario open = bare_floor(MountKind::Walking);
    SimulatedRobot turner(open, {64, 48}, 1);
    turner.next_frame();
    turner.command({MotionCommand::Kind::AvoidLeft, 0.0});
    for (int i = 0; i < 90; ++i) turner.next_frame();      // 3 s at 30 fps
    EXPECT_NEAR(turner.camera_pose().yaw, M_PI / 4, 0.1);  // turned away by 45 degrees, then walked on
    EXPECT_TRUE(turner.walking());
    EXPECT_GT(turner.camera_pose().position.y(), 0.05);
}

TEST(SimulatedRobot, TelemetryComesAtItsRateWithGyroRates) {
    SimulatedRobot robot(bare_floor(MountKind::Walking), {64, 48}, 2);
    for (int i = 0; i < 31; ++i) robot.next_frame();  // t = 1 s
    const auto samples = robot.telemetry_until(robot.time());
    ASSERT_EQ(samples.size(), 21u);  // 0, 0.05, ..., 1.0 s at 20 Hz
    EXPECT_NEAR(samples[1].t - samples[0].t, 0.05, 1e-12);
    double rate = 0;
    for (const auto& s : samples) rate = std::max(rate, std::abs(s.gyro_true_rad_s[0]));
    EXPECT_GT(rate, 0.02);                                     // the walking camera rolls
    EXPECT_TRUE(robot.telemetry_until(robot.time()).empty());  // consumed
}
