#pragma once
// The robot's head camera: pinhole intrinsics and its pose in the world (shared by the simulator, fusion and
// the console; world frame: x forward, y left, z up, metres). Camera frame is OpenCV's: x right, y down, z
// forward (optical axis). Units: metres, radians, image pixels.
//   auto K = CameraIntrinsics::from_hfov(320, 240, 56.0);
//   cv::Point2d px = K.project(pose.world_to_camera(point_world));

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

namespace ers {

struct CameraIntrinsics {
    int width = 320;
    int height = 240;
    double fx = 0, fy = 0, cx = 0, cy = 0;

    /// Square pixels, principal point at the image centre, horizontal field of view in degrees.
    static CameraIntrinsics from_hfov(int width, int height, double hfov_deg = 56.0);
    /// Camera-frame point (z > 0) to pixel coordinates (x right, y down; pixel centres at integers + 0.5).
    cv::Point2d project(const Eigen::Vector3d& p_camera) const;
    /// Unit-less ray direction in the camera frame through pixel (u, v).
    Eigen::Vector3d ray(double u, double v) const;
    cv::Matx33d matrix() const;
};

/// Where the camera is and how it is turned. roll/pitch/yaw are the head's attitude in the world:
/// yaw about +z (0 = looking along +x), pitch positive = looking DOWN, roll positive = right side down.
struct CameraPose {
    Eigen::Vector3d position{0.0, 0.0, 0.45};
    double roll = 0.0;
    double pitch = 0.0;
    double yaw = 0.0;

    /// Rotation taking camera-frame vectors into the world frame.
    Eigen::Matrix3d world_from_camera() const;
    Eigen::Vector3d world_to_camera(const Eigen::Vector3d& p_world) const;
    Eigen::Vector3d camera_to_world(const Eigen::Vector3d& p_camera) const;
};

/// The camera's mounting on the robot's head: height above the floor and downward pitch.
struct CameraMount {
    double height_m = 0.45;
    double pitch_deg = 12.0;  // downward
    double hfov_deg = 56.0;
};

}  // namespace ers
