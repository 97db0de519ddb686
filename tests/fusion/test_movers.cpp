// Moving objects on the floor (ObstacleFusionOutput::movers): a mover's box bottom is its foot, placed on
// the floor by the camera's pose; one in the walking corridor within the stop distance stops the robot, and
// the command says why and how near.
#include <gtest/gtest.h>

#include <cmath>

#include "fusion/obstacle_fusion.hpp"

using namespace ers;
using namespace ers::fusion;

namespace {
constexpr double kDeg = M_PI / 180.0;

struct Scene {
    CameraIntrinsics K = CameraIntrinsics::from_hfov(320, 240, 56.0);
    CameraPose pose;
    Scene() { pose.pitch = 12.0 * kDeg; }

    /// A 30-px wide box standing on the floor point (ahead, left) metres, `height_px` tall.
    cv::Rect box_at(double ahead_m, double left_m, int height_px = 60) const {
        double u = 0.0;
        const double v = image_row_of(K, pose, {ahead_m, left_m, 0.0}, &u);
        return {static_cast<int>(std::lround(u)) - 15, static_cast<int>(std::lround(v)) - height_px, 30,
                height_px};
    }
    ObstacleFusionInput input(const std::vector<cv::Rect>& movers, int frame) const {
        ObstacleFusionInput in;
        in.frame = cv::Mat(240, 320, CV_8UC3, cv::Scalar(90, 100, 110));
        in.t = frame / 30.0;
        in.intrinsics = K;
        in.pose_override = &pose;
        in.movers = movers;
        return in;
    }
};
}  // namespace

TEST(MoversOnFloor, ABoxOnTheFloorIsPlacedWhereItStands) {
    const Scene scene;
    ObstacleFusion fusion;
    const auto out = fusion.update(scene.input({scene.box_at(2.0, 0.5), scene.box_at(1.2, -0.3)}, 0));
    ASSERT_EQ(out.movers.size(), 2u);
    // Rounding the box to whole pixels moves the foot by at most half a pixel: ~2 cm at 2 m here.
    EXPECT_NEAR(out.movers[0].distance_m, 2.0, 0.05);
    EXPECT_NEAR(out.movers[0].lateral_m, 0.5, 0.03);
    EXPECT_NEAR(out.movers[1].distance_m, 1.2, 0.03);
    EXPECT_NEAR(out.movers[1].lateral_m, -0.3, 0.03);
    EXPECT_FALSE(out.movers[0].in_path);  // beside the corridor and beyond the stop distance
    EXPECT_FALSE(out.movers[1].in_path);
    EXPECT_FALSE(out.movers[0].cut_off);
    EXPECT_FALSE(out.mover_in_path);
}

TEST(MoversOnFloor, AMoverInTheCorridorStopsTheRobotAndTheCommandSaysSo) {
    const Scene scene;
    ObstacleFusion fusion;
    Command c;
    for (int i = 0; i < 10; ++i) {
        const auto out = fusion.update(scene.input({scene.box_at(0.8, 0.05)}, i));
        ASSERT_EQ(out.movers.size(), 1u);
        EXPECT_TRUE(out.movers[0].in_path);
        EXPECT_TRUE(out.mover_in_path);
        c = out.command;
    }
    EXPECT_EQ(c.action, Action::Stop);
    EXPECT_EQ(c.reason, "moving object in the path at 0.80 m");

    // The same mover beyond the stop distance (1 m) is shown but not stopped for.
    ObstacleFusion far;
    for (int i = 0; i < 10; ++i) c = far.update(scene.input({scene.box_at(1.5, 0.05)}, i)).command;
    EXPECT_EQ(c.action, Action::Walk);
}

TEST(MoversOnFloor, AFootOutOfViewOrAboveTheHorizonIsSaidSo) {
    const Scene scene;
    ObstacleFusion fusion;
    const cv::Rect cut(150, 140, 40, 100);  // reaches the frame's bottom row
    const cv::Rect high(150, 10, 40, 20);   // ends above the horizon: not standing on the floor ahead
    const auto out = fusion.update(scene.input({cut, high}, 0));
    ASSERT_EQ(out.movers.size(), 2u);
    EXPECT_TRUE(out.movers[0].cut_off);
    EXPECT_TRUE(std::isfinite(out.movers[0].distance_m));
    EXPECT_FALSE(out.movers[1].cut_off);
    EXPECT_TRUE(std::isnan(out.movers[1].distance_m));
    EXPECT_FALSE(out.movers[1].in_path);
}
