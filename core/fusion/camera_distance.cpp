#include "fusion/camera_distance.hpp"

#include <algorithm>
#include <cmath>

namespace ers::fusion {

CameraPose camera_pose(const CameraMount& mount, const Telemetry* attitude) {
    CameraPose pose;
    pose.position = Eigen::Vector3d(0.0, 0.0, mount.height_m);
    pose.pitch = mount.pitch_deg * M_PI / 180.0;
    pose.roll = 0.0;
    pose.yaw = 0.0;
    if (attitude && std::isfinite(attitude->pitch) && std::isfinite(attitude->roll)) {
        pose.pitch = attitude->pitch;  // the head's own estimate already includes the mount's pitch
        pose.roll = attitude->roll;
    }
    return pose;
}

CameraPose camera_pose(const CameraMount& mount, const Telemetry* attitude, double t,
                       double max_extrapolation_s) {
    CameraPose pose = camera_pose(mount, attitude);
    if (!attitude || !std::isfinite(attitude->pitch) || !std::isfinite(attitude->roll) || !std::isfinite(t))
        return pose;
    const double dt = std::clamp(t - attitude->t, 0.0, max_extrapolation_s);
    if (std::isfinite(attitude->gyro_rad_s[0])) pose.roll += attitude->gyro_rad_s[0] * dt;
    if (std::isfinite(attitude->gyro_rad_s[1])) pose.pitch += attitude->gyro_rad_s[1] * dt;
    return pose;
}

namespace {
/// Horizontal distance along +x where the ray through (u, v) meets the plane z = h_plane; NaN if it does not.
double floor_hit(const CameraIntrinsics& K, const CameraPose& pose, double u, double v,
                 double h_plane = 0.0) {
    const Eigen::Vector3d dir = pose.world_from_camera() * K.ray(u, v);
    const double dz = h_plane - pose.position.z();
    if (dir.z() * dz <= 1e-12) return NAN;  // pointing away from (or along) the plane
    const double s = dz / dir.z();
    return s * dir.x();
}
}  // namespace

DistanceMeasurement ground_plane_distance(const CameraIntrinsics& K, const CameraPose& pose, double u,
                                          double v, const GroundPlaneParams& params) {
    DistanceMeasurement m;
    m.source = DistanceSource::Camera;
    const double d = floor_hit(K, pose, u, v);
    if (!std::isfinite(d) || d <= 0.0 || d > params.max_distance_m) return m;
    // Numeric partial derivatives for the error propagation.
    const double dv = 0.5;
    const double d_row = floor_hit(K, pose, u, v + dv);
    CameraPose tipped = pose;
    tipped.pitch += 1e-3;
    const double d_pitch = floor_hit(K, tipped, u, v);
    CameraPose raised = pose;
    raised.position.z() += 1e-3;
    const double d_height = floor_hit(K, raised, u, v);
    double var = 0.0;
    if (std::isfinite(d_row))
        var += std::pow((d_row - d) / dv * params.row_sd_px, 2);
    else
        var += std::pow(d, 2);
    if (std::isfinite(d_pitch)) var += std::pow((d_pitch - d) / 1e-3 * params.attitude_sd_rad, 2);
    if (std::isfinite(d_height)) var += std::pow((d_height - d) / 1e-3 * params.height_sd_m, 2);
    m.distance_m = d;
    m.sd_m = std::sqrt(var);
    return m;
}

std::optional<Eigen::Vector3d> point_on_vertical_plane(const CameraIntrinsics& K, const CameraPose& pose,
                                                       double u, double v, double distance_m) {
    const Eigen::Vector3d dir = pose.world_from_camera() * K.ray(u, v);
    if (dir.x() <= 1e-9) return std::nullopt;
    const double s = (distance_m - pose.position.x()) / dir.x();
    if (s <= 0) return std::nullopt;
    return Eigen::Vector3d(pose.position + s * dir);
}

std::optional<Eigen::Vector3d> point_on_horizontal_plane(const CameraIntrinsics& K, const CameraPose& pose,
                                                         double u, double v, double height_m) {
    const Eigen::Vector3d dir = pose.world_from_camera() * K.ray(u, v);
    const double dz = height_m - pose.position.z();
    if (dir.z() * dz <= 1e-12) return std::nullopt;
    return Eigen::Vector3d(pose.position + dz / dir.z() * dir);
}

double image_row_of(const CameraIntrinsics& K, const CameraPose& pose, const Eigen::Vector3d& p,
                    double* column) {
    const Eigen::Vector3d c = pose.world_to_camera(p);
    if (c.z() <= 1e-9) return NAN;
    const cv::Point2d px = K.project(c);
    if (column) *column = px.x;
    return px.y;
}

}  // namespace ers::fusion
