#pragma once
// What fusion concludes about the obstacle ahead (paper 2.1, 2.3.4): its class, the fused distance with its
// uncertainty and the sources that made it, and the geometry the robot needs to plan its steps (stair riser,
// tread, count and width; slope angle; wall height). NaN marks a quantity that does not apply or was not
// seen.
//   Verdict v;  v.cls = ObstacleClass::Stairs;  v.distance = filter.update(...);  v.geometry = stairs(...);

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include "common/obstacle_class.hpp"

namespace ers::fusion {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The obstacle classes of the paper's hierarchical SVM (Fig. 11).
using ers::is_climbable;
using ers::obstacle_class_from_string;
using ers::ObstacleClass;  // one type across ground truth, recognition and fusion (common/obstacle_class.hpp)
using ers::to_string;

/// A distance source. Bit flags so a FusedDistance can say which of them it used.
enum class DistanceSource : std::uint8_t { Camera = 1, Ultrasonic = 2, Infrared = 4 };
const char* to_string(DistanceSource s);  // "camera", "ultrasonic", "infrared"

/// The Kalman filter's estimate of the horizontal distance from the camera to the obstacle's near edge.
struct FusedDistance {
    bool valid = false;             // false until a first measurement was accepted
    double distance_m = kNaN;       // metres, horizontal, along the robot's heading
    double sd_m = kNaN;             // one standard deviation of distance_m (metres)
    double rate_m_s = 0.0;          // rate of change (negative while walking towards it)
    std::uint8_t used = 0;          // DistanceSource bits accepted in this update
    std::uint8_t rejected = 0;      // bits offered but gated out as outliers in this update
    std::uint8_t out_of_range = 0;  // bits offered but outside the sensor's range (or NaN)
    bool uses(DistanceSource s) const { return (used & static_cast<std::uint8_t>(s)) != 0; }
};

/// Obstacle geometry in metres / degrees; NaN (0 for steps) where it does not apply or was not measured.
struct ObstacleGeometry {
    double riser_m = kNaN;      // stairs: height of one step
    double tread_m = kNaN;      // stairs: depth of one step
    int steps = 0;              // stairs: visible steps
    double width_m = kNaN;      // stairs / slope / wall: width across the heading
    double slope_deg = kNaN;    // slope: inclination
    double height_m = kNaN;     // wall: height where its top is visible; stairs: total rise; slope: rise
    double base_row_px = kNaN;  // image row of the obstacle's foot the geometry used (pixels)
};

/// The fused verdict on the obstacle ahead.
struct Verdict {
    ObstacleClass cls = ObstacleClass::None;
    bool climbable = false;   // stairs or slope
    bool forced = false;      // the operator forced this class
    bool remembered = false;  // not seen by the recogniser this frame: an established track carried on
    FusedDistance distance;
    ObstacleGeometry geometry;
};

}  // namespace ers::fusion
