#pragma once
// Distance by ground-plane geometry (paper 2.1: the camera is the robot's third range sensor): the ray
// through the image row of an obstacle's base meets the floor at a point whose horizontal distance follows
// from the camera's height and attitude (mount pitch plus the gyro-integrated sway of the walking head).
//   CameraPose pose = camera_pose(mount, telemetry_attitude);
//   DistanceMeasurement m = ground_plane_distance(K, pose, u, v_base, {});

#include <optional>

#include "common/camera.hpp"
#include "common/telemetry.hpp"
#include "fusion/distance_filter.hpp"

namespace ers::fusion {

struct GroundPlaneParams {
    double row_sd_px = 1.0;          // uncertainty of the base row (image pixels)
    double attitude_sd_rad = 0.006;  // uncertainty of the camera pitch after gyro compensation (radians)
    double height_sd_m = 0.005;      // uncertainty of the camera height (walking bob), metres
    double max_distance_m = 6.0;     // rays meeting the floor farther than this give no reading
};

/// The camera's pose relative to the robot's heading frame at the floor below it (x forward, z up, yaw 0):
/// height from the mount; pitch from the mount, or, when telemetry is given, the head's absolute roll and
/// pitch from its attitude estimate (Telemetry::roll/pitch include the mount's pitch; radians, CameraPose's
/// signs: pitch + looks down, roll + right side down).
CameraPose camera_pose(const CameraMount& mount, const Telemetry* attitude = nullptr);

/// The same at time t (seconds): the sample's attitude carried forward by its gyro rates over t - attitude->t
/// (at most max_extrapolation_s). Telemetry comes at 20 Hz and frames at 30 Hz, so the newest sample is up to
/// 50 ms old, and the walking head pitches by up to ~1 degree in that time (gait sway, heel strikes).
CameraPose camera_pose(const CameraMount& mount, const Telemetry* attitude, double t,
                       double max_extrapolation_s = 0.1);

/// The floor point seen at pixel (u, v): its horizontal distance along the heading (metres) with a standard
/// deviation from the row, attitude and height uncertainties. NaN distance when the ray does not meet the
/// floor in front of the camera (at or above the horizon) or meets it beyond max_distance_m.
DistanceMeasurement ground_plane_distance(const CameraIntrinsics& K, const CameraPose& pose, double u,
                                          double v, const GroundPlaneParams& params = {});

/// The point (camera heading frame: x forward, y left, z up from the floor; metres) at pixel (u, v) on the
/// vertical plane x = distance_m in front of the camera. Used to lift stair edges and wall tops to heights.
/// nullopt when the ray runs parallel to or away from the plane.
std::optional<Eigen::Vector3d> point_on_vertical_plane(const CameraIntrinsics& K, const CameraPose& pose,
                                                       double u, double v, double distance_m);

/// The point at pixel (u, v) on the horizontal plane z = height_m (metres above the floor).
std::optional<Eigen::Vector3d> point_on_horizontal_plane(const CameraIntrinsics& K, const CameraPose& pose,
                                                         double u, double v, double height_m);

/// The image row (pixels) where the heading-frame point p projects; NaN when it is behind the camera.
double image_row_of(const CameraIntrinsics& K, const CameraPose& pose, const Eigen::Vector3d& p,
                    double* column = nullptr);

}  // namespace ers::fusion
