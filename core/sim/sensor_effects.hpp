#pragma once
// The head camera's sensor effects applied after ray casting (issue 2 "sensor effects"): motion blur along
// the true image motion of the camera within the exposure, exposure jitter, vignetting, Gaussian noise and a
// JPEG round trip, each with a strength in SensorEffects (0 = off). Deterministic from the noise seed alone.
//   detail::apply_sensor_effects(frame, intrinsics, pose, &previous_pose, SensorEffects::all(), seed);

#include <cstdint>

#include "sim/renderer.hpp"

namespace ers::sim::detail {

/// Modifies frame.image in place (depth and labels stay exact). `previous` is the camera pose one exposure
/// earlier (nullptr: no motion blur); frame.depth gives each pixel's 3-D point for the image motion.
void apply_sensor_effects(RenderedFrame& frame, const CameraIntrinsics& intrinsics, const CameraPose& pose,
                          const CameraPose* previous, const SensorEffects& effects, std::uint64_t noise_seed);

/// Image motion (pixels, current minus previous position) of pixel (x, y) whose depth is z (+inf: a point
/// at infinity), between camera poses `previous` and `pose`.
cv::Point2f image_motion(const CameraIntrinsics& intrinsics, const CameraPose& pose,
                         const CameraPose& previous, int x, int y, float z);

}  // namespace ers::sim::detail
