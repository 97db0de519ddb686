#include "pipeline/sim_camera_view.hpp"

#include "fusion/camera_distance.hpp"

namespace ers::pipeline {

recognition::CameraView SimCameraView::at(double t) {
    for (const Telemetry& tm : robot_.telemetry_until(t)) {
        newest_ = tm;
        has_newest_ = true;
    }
    return {robot_.intrinsics(),
            fusion::camera_pose(robot_.scenario().mount, has_newest_ ? &newest_ : nullptr, t)};
}

}  // namespace ers::pipeline
