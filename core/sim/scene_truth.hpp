#pragma once
// Ground truth from the scene and a rendered frame's label image: which moving objects show and where
// (their visible pixels), and the obstacle ahead of the robot (the nearest wall, stairs or slope whose
// footprint crosses the walking corridor). Feeds FrameTruth (sim/ground_truth.hpp) and the data sets.
//   truth.objects = objects_in_view(scene, t, K, pose, frame.labels);
//   truth.obstacle = obstacle_ahead(scene, base_xy, heading, pose, frame.labels);

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "common/camera.hpp"
#include "sim/ground_truth.hpp"
#include "sim/scene.hpp"

namespace ers::sim {

/// The robot's walking corridor: a strip `width_m` wide along the heading, `range_m` long.
struct CorridorParams {
    double width_m = 0.4;  // the robot's width with some margin
    double range_m = 3.0;  // obstacles further than this are not "ahead"
};

/// A primitive's footprint on the floor: the four corners (world xy, metres), counter-clockwise.
std::vector<Eigen::Vector2d> footprint(const Wall& w);
std::vector<Eigen::Vector2d> footprint(const Stairs& s);
std::vector<Eigen::Vector2d> footprint(const Slope& s);
std::vector<Eigen::Vector2d> footprint(const Box& b);

/// Moving objects with at least `min_pixels` visible pixels in `labels` (CV_16U). visible_fraction is
/// visible pixels / pixels the object covers when rendered alone on an unbounded image plane (estimated
/// by casting rays against the object alone on a grid), so both occlusion and the image border count.
std::vector<ObjectTruth> objects_in_view(const Scene& scene, double t, const CameraIntrinsics& intrinsics,
                                         const CameraPose& camera, const cv::Mat& labels, int min_pixels = 1);

/// The nearest wall, stairs or slope crossing the corridor from the camera's xy along `heading` (rad), with
/// its ROI from the labels image and distance_m measured from the camera to its near edge along heading.
/// cls = None when nothing crosses the corridor within range.
ObstacleTruth obstacle_ahead(const Scene& scene, const CameraPose& camera, double heading,
                             const cv::Mat& labels, const CorridorParams& corridor = {});

/// Describes one given obstacle (cls Wall/Stairs/Slope, `index` into the scene's list) as seen from the
/// camera: dimensions, ROI and visible share from `labels`, distance to its near edge along `heading`
/// (within the corridor when it crosses it, else to the nearest point of its footprint ahead).
ObstacleTruth describe_obstacle(const Scene& scene, ObstacleClass cls, int index, const CameraPose& camera,
                                double heading, const cv::Mat& labels, const CorridorParams& corridor = {});

/// Bounding box [x, y, w, h] and count of the pixels of `labels` equal to `value`.
std::array<int, 4> label_box(const cv::Mat& labels, std::uint16_t value, int* count = nullptr);

}  // namespace ers::sim
