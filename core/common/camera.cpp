#include "common/camera.hpp"

#include <cmath>

namespace ers {

CameraIntrinsics CameraIntrinsics::from_hfov(int width, int height, double hfov_deg) {
    CameraIntrinsics k;
    k.width = width;
    k.height = height;
    k.fx = (width / 2.0) / std::tan(hfov_deg * M_PI / 360.0);
    k.fy = k.fx;
    k.cx = width / 2.0;
    k.cy = height / 2.0;
    return k;
}

cv::Point2d CameraIntrinsics::project(const Eigen::Vector3d& p) const {
    return {fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy};
}

Eigen::Vector3d CameraIntrinsics::ray(double u, double v) const {
    return {(u - cx) / fx, (v - cy) / fy, 1.0};
}

cv::Matx33d CameraIntrinsics::matrix() const {
    return {fx, 0, cx, 0, fy, cy, 0, 0, 1};
}

Eigen::Matrix3d CameraPose::world_from_camera() const {
    // At zero attitude the optical axis (camera z) looks along world +x, camera x (right) is world -y and
    // camera y (down) is world -z. Attitude then applies yaw about z, pitch about y (+ tips the view down),
    // roll about x (+ puts the right side down).
    Eigen::Matrix3d base;
    base << 0, 0, 1,  //
        -1, 0, 0,     //
        0, -1, 0;
    const Eigen::Matrix3d attitude = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                      Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                      Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                         .toRotationMatrix();
    return attitude * base;
}

Eigen::Vector3d CameraPose::world_to_camera(const Eigen::Vector3d& p_world) const {
    return world_from_camera().transpose() * (p_world - position);
}

Eigen::Vector3d CameraPose::camera_to_world(const Eigen::Vector3d& p_camera) const {
    return world_from_camera() * p_camera + position;
}

}  // namespace ers
