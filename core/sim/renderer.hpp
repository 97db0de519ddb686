#pragma once
// Ray casting of the analytic scene, one ray per pixel: colour, exact depth and a per-pixel label come
// from the same hit. Then the camera's sensor effects. This is the simulated robot's head camera.
//   Renderer r(scene, CameraIntrinsics::from_hfov(320, 240));
//   RenderedFrame f = r.render(pose, t, SensorEffects::all(), &previous_pose, rng_seed);

#include <cstdint>
#include <limits>
#include <opencv2/core.hpp>

#include "common/camera.hpp"
#include "sim/scene.hpp"

namespace ers::sim {

using ers::CameraIntrinsics;
using ers::CameraPose;

/// Per-pixel label values: what each pixel shows.
namespace label {
constexpr std::uint16_t kNothing = 0;  // sky / backdrop
constexpr std::uint16_t kFloor = 1;
constexpr std::uint16_t kMoverBase = 100;  // mover with id k: kMoverBase + k (ids 1..899)
constexpr std::uint16_t kWallBase = 1000;  // wall i: kWallBase + i
constexpr std::uint16_t kStairsBase = 2000;
constexpr std::uint16_t kSlopeBase = 3000;
constexpr std::uint16_t kBoxBase = 4000;
}  // namespace label

/// Strength of each sensor effect; 0 turns it off. `none()` is the clean render, `all()` ERS's defaults.
struct SensorEffects {
    double noise_sigma = 0.0;      // Gaussian pixel noise, grey levels (of 255)
    double motion_blur = 0.0;      // multiplier on the true image motion within the exposure
    double exposure_s = 1.0 / 60;  // exposure time for the motion blur
    double exposure_jitter = 0.0;  // relative brightness jitter per frame (0.05 = +-5%)
    double vignetting = 0.0;       // brightness loss at the corners (0.3 = 30%)
    int jpeg_quality = 0;          // 0 = off, otherwise JPEG round trip at this quality (1-100)

    static SensorEffects none() { return {}; }
    static SensorEffects all() { return {2.0, 1.0, 1.0 / 60, 0.04, 0.25, 80}; }
};

struct RenderedFrame {
    cv::Mat image;   // CV_8UC3, BGR
    cv::Mat depth;   // CV_32FC1, metres along the optical axis (z in the camera frame); +inf for nothing
    cv::Mat labels;  // CV_16UC1, see namespace label
};

class Renderer {
  public:
    Renderer(const Scene& scene, CameraIntrinsics intrinsics);

    /// Renders the scene at time t (movers are where their paths put them at t). `previous` is the camera
    /// pose one exposure earlier, for the motion blur (nullptr: no blur). `noise_seed` makes the noise of
    /// a frame reproducible on its own.
    RenderedFrame render(const CameraPose& pose, double t, const SensorEffects& effects,
                         const CameraPose* previous = nullptr, std::uint64_t noise_seed = 0) const;

    const CameraIntrinsics& intrinsics() const { return intrinsics_; }
    const Scene& scene() const { return scene_; }

  private:
    const Scene& scene_;
    CameraIntrinsics intrinsics_;
};

/// The first surface a ray meets, for sensors (ultrasonic cone, infrared beam) and the ground truth.
struct RayHit {
    double distance_m = std::numeric_limits<double>::infinity();  // along the (unit) direction; inf = none
    std::uint16_t label = label::kNothing;
    Eigen::Vector3d point{0, 0, 0};
    Eigen::Vector3d normal{0, 0, 1};
};

/// Casts one ray through the scene at time t (world frame, `direction` need not be unit length).
RayHit cast_ray(const Scene& scene, double t, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                double max_distance_m = 50.0);

/// Where mover `m` stands at time t (world xy) and its heading, following its path and speed.
Eigen::Vector2d mover_position(const Mover& m, double t, double* heading = nullptr);

}  // namespace ers::sim
