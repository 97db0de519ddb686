#pragma once
// Exact ground truth of one simulated frame, and its gt.jsonl form (docs/ground-truth.md).
//   out << to_json(truth).dump() << "\n";

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "common/camera.hpp"
#include "common/json.hpp"
#include "common/obstacle_class.hpp"
#include "sim/sensors.hpp"

namespace ers::sim {

using ers::CameraPose;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A moving object in the image: centre of its visible pixels, their bounding box, and how much of it shows.
struct ObjectTruth {
    int id = 0;
    std::string kind;                     // "human", "ball", "cart"
    double x = 0, y = 0;                  // image pixels
    std::array<int, 4> bbox{0, 0, 0, 0};  // x, y, w, h in pixels
    double visible_fraction = 0.0;        // visible pixels / pixels it would cover unoccluded
    double distance_m = 0.0;
};

using ers::is_climbable;
using ers::obstacle_class_from_string;
using ers::ObstacleClass;  // one type across ground truth, recognition and fusion (common/obstacle_class.hpp)
using ers::to_string;

/// The obstacle ahead of the robot (the nearest wall, stairs or slope whose footprint crosses the robot's
/// walking corridor within 3 m). NaN where a quantity does not apply (written as null).
struct ObstacleTruth {
    ObstacleClass cls = ObstacleClass::None;
    std::array<int, 4> roi{0, 0, 0, 0};  // image box of its visible pixels
    double distance_m = kNaN;  // horizontal distance from the camera to its near edge, along heading
    double height_m = kNaN;    // wall height, total stairs rise, slope rise
    double riser_m = kNaN;
    double tread_m = kNaN;
    int steps = 0;
    double width_m = kNaN;
    double slope_deg = kNaN;
    double visible_fraction = 0.0;  // share of the image it covers
};

struct FrameTruth {
    int frame = 0;
    double t = 0.0;
    CameraPose camera;
    std::vector<ObjectTruth> objects;  // only objects with visible pixels
    ObstacleTruth obstacle;
    Telemetry sensors;  // the telemetry sample nearest this frame
};

Json to_json(const FrameTruth& truth);
Json to_json(const ObstacleTruth& obstacle);  // the "obstacle" object of a gt.jsonl line
Json to_json(const Telemetry& sample);        // the "sensors" object of a gt.jsonl line
Result<ObstacleTruth> obstacle_truth_from_json(const Json& j);
Telemetry telemetry_from_json(const Json& j);  // missing numbers read as NaN
/// Reads one gt.jsonl line back (for evaluations and tests).
Result<FrameTruth> frame_truth_from_json(const Json& j);

}  // namespace ers::sim
