#pragma once
// Slope (ramp) inclination (paper 2.3.4: "the inclining degree of a slope"). The camera gives the ramp's foot
// (ground-plane distance of its base row); the ultrasonic ranger's cone meets the rising surface nearer than
// the floor would answer, and that first echo, with the sensor's height and cone, fixes the angle: tan(a) =
// z_hit / (x_hit - x_foot) for the cone's lower edge ray. A camera-only fallback uses the ramp's far (crest)
// edge and its width in pixels.
//   SlopeEstimate s = estimate_slope(foot_distance_m, tm.ultrasonic_m, {});

#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "common/camera.hpp"

namespace ers::fusion {

struct SlopeGeometryParams {
    double ultrasonic_height_m = 0.25;  // ultrasonic ranger height above the floor (metres)
    double ultrasonic_cone_deg = 15.0;  // its full cone angle (degrees)
    double ultrasonic_offset_m = 0.05;  // sensor x minus camera x along the heading (metres)
    double infrared_height_m = 0.20;    // infrared beam height (metres)
    double infrared_tilt_deg = 0.0;     // infrared tilt down (degrees)
    double infrared_offset_m = 0.05;
    double min_angle_deg = 2.0, max_angle_deg = 40.0;  // plausible ramps
    double fit_window_s = 4.0;  // fit_slope(): echo points of the last this-many seconds (several steps)
    int fit_min_points = 8;     // fit_slope(): fewest points to fit
    double fit_min_mean_height_m = 0.05;  // fit_slope(): no angle until the echoes reach this high on the
                                          // ramp on average (nearer its foot one sway of the sensor is
                                          // a large share of the height: 8 deg median error at 2-3 cm)
};

/// A range sensor's echo point on the ramp, relative to the ramp's foot: run along the heading beyond the
/// foot and height above the floor (metres).
struct SlopePoint {
    double t = 0;  // seconds (the telemetry sample's time)
    double run_m = 0;
    double height_m = 0;
};

struct SlopeEstimate {
    bool ok = false;
    double angle_deg = 0;
    double sd_deg = 0;
    /// fit_slope(): RMS of the points' heights off the fitted line (metres). A ramp's echoes lie on it
    /// within the sensor's sway; a flight's cluster on its riser faces, off any line through the foot.
    double height_rms_m = 0;
    const char* source = "";  // "ultrasonic", "infrared"
};

/// Angle from one range reading along a ray leaving (0, height) at `depression_rad` below the horizontal:
/// the ramp rises from x = foot_m with tan(angle). NaN when the reading does not land on the ramp.
double slope_angle_from_range(double foot_m, double range_m, double height_m, double depression_rad,
                              double sensor_offset_m = 0.0);

/// The echo point of a range reading along a ray leaving (sensor_offset_m, height_m) at depression_rad below
/// the horizontal, relative to the foot at foot_m; nullopt when it lies on the floor or before the foot.
std::optional<SlopePoint> slope_hit_point(double foot_m, double range_m, double height_m,
                                          double depression_rad, double sensor_offset_m);

/// The ramp's angle from the echo points gathered over the last seconds of walking towards it: the line
/// through the foot, tan(angle) = sum(height) / sum(run). One reading's angle swings by several degrees
/// with the sensor's pitch and height sway over each step; over several steps these average out.
SlopeEstimate fit_slope(const std::vector<SlopePoint>& points, const SlopeGeometryParams& params = {});

/// Combines the ultrasonic and infrared readings (metres along their axes, NaN when blind) with the camera
/// foot distance; the more precise of the valid angles wins.
SlopeEstimate estimate_slope(double foot_distance_m, double ultrasonic_m, double infrared_m,
                             const SlopeGeometryParams& params = {});

}  // namespace ers::fusion
