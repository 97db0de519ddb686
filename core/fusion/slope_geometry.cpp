#include "fusion/slope_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace ers::fusion {

double slope_angle_from_range(double foot_m, double range_m, double height_m, double depression_rad,
                              double sensor_offset_m) {
    if (!std::isfinite(foot_m) || !std::isfinite(range_m) || range_m <= 0) return NAN;
    const double x = sensor_offset_m + range_m * std::cos(depression_rad);
    const double z = height_m - range_m * std::sin(depression_rad);
    if (z <= 0.005 || x <= foot_m + 0.01) return NAN;  // on the floor, or before the ramp's foot
    return std::atan2(z, x - foot_m) * 180.0 / M_PI;
}

std::optional<SlopePoint> slope_hit_point(double foot_m, double range_m, double height_m,
                                          double depression_rad, double sensor_offset_m) {
    if (!std::isfinite(foot_m) || !std::isfinite(range_m) || range_m <= 0) return std::nullopt;
    const double x = sensor_offset_m + range_m * std::cos(depression_rad);
    const double z = height_m - range_m * std::sin(depression_rad);
    if (z <= 0.005 || x <= foot_m + 0.01) return std::nullopt;
    return SlopePoint{0.0, x - foot_m, z};
}

SlopeEstimate fit_slope(const std::vector<SlopePoint>& points, const SlopeGeometryParams& p) {
    SlopeEstimate out;
    const auto n = static_cast<double>(points.size());
    if (static_cast<int>(points.size()) < std::max(2, p.fit_min_points)) return out;
    // The ramp through its foot: run = height / tan(angle). Each point's height is off by the range times
    // the sensor's pitch sway and its run by the range noise and the foot's error; both swing with the
    // gait around zero, so the ratio of the sums (not a least-squares slope, which the height errors would
    // bias) over several steps averages them out.
    double su = 0, sz = 0;
    for (const auto& q : points) su += q.run_m, sz += q.height_m;
    if (sz <= 1e-9 || su <= 1e-9 || sz / n < p.fit_min_mean_height_m) return out;
    const double cot = su / sz;
    double spread = 0;
    for (const auto& q : points) spread += std::pow(q.run_m - cot * q.height_m, 2);
    const double cot_sd = std::sqrt(spread / std::max(1.0, n - 1)) / sz * std::sqrt(n);
    const double angle = std::atan2(1.0, cot) * 180.0 / M_PI;
    out.sd_deg = cot_sd / (1.0 + cot * cot) * 180.0 / M_PI;
    double off = 0;
    for (const auto& q : points) off += std::pow(q.height_m - q.run_m / cot, 2);
    out.height_rms_m = std::sqrt(off / n);
    out.source = "ultrasonic fit";
    if (!std::isfinite(angle) || angle < p.min_angle_deg || angle > p.max_angle_deg) return out;
    out.ok = true;
    out.angle_deg = angle;
    return out;
}

SlopeEstimate estimate_slope(double foot_m, double ultrasonic_m, double infrared_m,
                             const SlopeGeometryParams& p) {
    SlopeEstimate best;
    // The cone's lowest ray is the one nearest a ramp facing the robot: its first echo comes from there.
    const double us_depression = 0.5 * p.ultrasonic_cone_deg * M_PI / 180.0;
    const double ir_depression = p.infrared_tilt_deg * M_PI / 180.0;
    struct Candidate {
        double angle, sd;
        const char* source;
    };
    Candidate cands[2] = {
        {slope_angle_from_range(foot_m, ultrasonic_m, p.ultrasonic_height_m, us_depression,
                                p.ultrasonic_offset_m),
         0.0, "ultrasonic"},
        {slope_angle_from_range(foot_m, infrared_m, p.infrared_height_m, ir_depression, p.infrared_offset_m),
         0.0, "infrared"}};
    // Sensitivity of the angle to a 2 cm error in (range - foot): sd grows as the hit gets farther.
    for (auto& c : cands) {
        if (!std::isfinite(c.angle)) continue;
        const double a = c.angle * M_PI / 180.0;
        const double run = (c.source[0] == 'u' ? p.ultrasonic_height_m : p.infrared_height_m) / std::tan(a);
        c.sd = std::abs(std::sin(a) * std::cos(a) / std::max(run, 1e-3)) * 0.02 * 180.0 / M_PI;
    }
    for (const auto& c : cands) {
        if (!std::isfinite(c.angle) || c.angle < p.min_angle_deg || c.angle > p.max_angle_deg) continue;
        if (!best.ok || c.sd < best.sd_deg) {
            best.ok = true;
            best.angle_deg = c.angle;
            best.sd_deg = c.sd;
            best.source = c.source;
        }
    }
    return best;
}

}  // namespace ers::fusion
