// Projection of the head camera (common/camera.hpp): known 3-D points land where the intrinsics say, for the
// robot's default mount (0.45 m high, pitched down), on the floor and on a wall.
#include <gtest/gtest.h>

#include <cmath>

#include "common/camera.hpp"

namespace {

using ers::CameraIntrinsics;
using ers::CameraPose;

constexpr double kPitch = 12.0 * M_PI / 180.0;

CameraPose head_pose() {
    CameraPose p;
    p.position = {0.0, 0.0, 0.45};
    p.pitch = kPitch;
    return p;
}

TEST(Camera, FromHfovGivesFocalLengthOfTheFieldOfView) {
    const auto k = CameraIntrinsics::from_hfov(320, 240, 56.0);
    EXPECT_NEAR(k.fx, 160.0 / std::tan(28.0 * M_PI / 180.0), 1e-9);
    EXPECT_DOUBLE_EQ(k.fx, k.fy);
    EXPECT_DOUBLE_EQ(k.cx, 160.0);
    EXPECT_DOUBLE_EQ(k.cy, 120.0);
}

TEST(Camera, RayAndProjectAreInverse) {
    const auto k = CameraIntrinsics::from_hfov(320, 240);
    for (double u : {0.5, 100.25, 319.5})
        for (double v : {0.5, 77.0, 239.5}) {
            const cv::Point2d px = k.project(k.ray(u, v) * 2.7);
            EXPECT_NEAR(px.x, u, 1e-9);
            EXPECT_NEAR(px.y, v, 1e-9);
        }
}

TEST(Camera, WorldAndCameraFramesRoundTrip) {
    CameraPose p = head_pose();
    p.roll = 0.1, p.yaw = -0.4, p.position = {0.3, -0.2, 0.5};
    const Eigen::Vector3d x(1.7, 0.4, 0.1);
    EXPECT_LT((p.camera_to_world(p.world_to_camera(x)) - x).norm(), 1e-12);
    const Eigen::Matrix3d r = p.world_from_camera();
    EXPECT_LT((r * r.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
}

TEST(Camera, LevelCameraLooksAlongWorldX) {
    CameraPose p;
    p.position = {0, 0, 0.45};
    const Eigen::Vector3d ahead = p.world_to_camera({2.0, 0.0, 0.45});
    EXPECT_NEAR(ahead.x(), 0.0, 1e-12);
    EXPECT_NEAR(ahead.y(), 0.0, 1e-12);
    EXPECT_NEAR(ahead.z(), 2.0, 1e-12);
    // World +y (left) is camera -x, world +z (up) is camera -y.
    EXPECT_LT(p.world_to_camera({2.0, 0.5, 0.45}).x(), 0.0);
    EXPECT_LT(p.world_to_camera({2.0, 0.0, 0.9}).y(), 0.0);
}

TEST(Camera, FloorPointsLandWhereThePitchPutsThem) {
    const auto k = CameraIntrinsics::from_hfov(320, 240, 56.0);
    const CameraPose p = head_pose();
    for (double d : {0.8, 1.5, 3.0}) {
        const cv::Point2d px = k.project(p.world_to_camera({d, 0.0, 0.0}));
        // The point is atan(h / d) below the horizon; the optical axis is kPitch below it.
        const double expected_v = k.cy + k.fy * std::tan(std::atan(0.45 / d) - kPitch);
        EXPECT_NEAR(px.x, k.cx, 1e-9);
        EXPECT_NEAR(px.y, expected_v, 1e-9) << "floor point at " << d << " m";
    }
    // A floor point to the left appears left of the centre column.
    EXPECT_LT(k.project(p.world_to_camera({1.5, 0.3, 0.0})).x, k.cx - 10);
}

TEST(Camera, WallPointsAtHeightLandWhereTheGeometrySays) {
    const auto k = CameraIntrinsics::from_hfov(320, 240, 56.0);
    const CameraPose p = head_pose();
    const double x = 1.5;
    for (double z : {0.0, 0.2, 0.45, 0.8}) {
        const Eigen::Vector3d c = p.world_to_camera({x, 0.0, z});
        const cv::Point2d px = k.project(c);
        EXPECT_NEAR(px.y, k.cy + k.fy * std::tan(std::atan((0.45 - z) / x) - kPitch), 1e-9) << "z = " << z;
        // Depth along the optical axis of a point straight ahead.
        EXPECT_NEAR(c.z(), std::hypot(x, 0.45 - z) * std::cos(std::atan((0.45 - z) / x) - kPitch), 1e-9);
    }
}

}  // namespace
