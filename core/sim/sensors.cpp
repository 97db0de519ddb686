#include "sim/sensors.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "sim/random.hpp"
#include "sim/renderer.hpp"

namespace ers::sim {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDeg = M_PI / 180.0;

// Sharp GP2Y0A21YK datasheet, typical output voltage against distance to a white reflector (90%).
// Interpolated linearly in 1/d, where the curve is nearly straight.
constexpr std::array<double, 9> kIrDistance{0.10, 0.15, 0.20, 0.30, 0.40, 0.50, 0.60, 0.70, 0.80};
constexpr std::array<double, 9> kIrVoltage{2.30, 1.65, 1.30, 0.92, 0.75, 0.60, 0.50, 0.45, 0.40};
// Closer than 10 cm the output folds back; ERS's model reports it as saturated (blind): above kIrVoltage[0].
constexpr double kIrSaturated = 2.75;
// Far away (or nothing) the output settles near this.
constexpr double kIrFloor = 0.25;
}  // namespace

double infrared_voltage_at(double d) {
    if (!std::isfinite(d) || d > 5.0) return kIrFloor;
    if (d < kIrDistance.front()) return kIrSaturated;
    if (d >= kIrDistance.back()) {
        // Continue the last segment's 1/d slope, approaching the floor voltage.
        const std::size_t n = kIrDistance.size();
        const double slope =
            (kIrVoltage[n - 1] - kIrVoltage[n - 2]) / (1 / kIrDistance[n - 1] - 1 / kIrDistance[n - 2]);
        return std::max(kIrFloor, kIrVoltage[n - 1] + slope * (1 / d - 1 / kIrDistance[n - 1]));
    }
    for (std::size_t i = 1; i < kIrDistance.size(); ++i) {
        if (d <= kIrDistance[i]) {
            const double a = 1 / kIrDistance[i - 1], b = 1 / kIrDistance[i];
            const double w = (1 / d - a) / (b - a);
            return kIrVoltage[i - 1] + w * (kIrVoltage[i] - kIrVoltage[i - 1]);
        }
    }
    return kIrVoltage.back();
}

double infrared_distance_from_voltage(double v) {
    if (!std::isfinite(v) || v > kIrVoltage.front() || v < kIrVoltage.back()) return kNaN;
    for (std::size_t i = 1; i < kIrVoltage.size(); ++i) {
        if (v >= kIrVoltage[i]) {
            const double a = 1 / kIrDistance[i - 1], b = 1 / kIrDistance[i];
            const double w = (v - kIrVoltage[i - 1]) / (kIrVoltage[i] - kIrVoltage[i - 1]);
            return 1.0 / (a + w * (b - a));
        }
    }
    return kIrDistance.back();
}

double ultrasonic_first_echo(const Scene& scene, double t, const SensorPose& pose, const SensorParams& p) {
    // Rays over the cone: the axis, then two rings (half and full half-angle). The nearest hit is the first
    // echo; when the cone reaches the floor, the floor answers (a real failure mode of such rangers).
    const double half = 0.5 * p.ultrasonic_cone_deg * kDeg;
    const Eigen::Vector3d forward(std::cos(pose.pitch) * std::cos(pose.yaw),
                                  std::cos(pose.pitch) * std::sin(pose.yaw), -std::sin(pose.pitch));
    const Eigen::Vector3d left(-std::sin(pose.yaw), std::cos(pose.yaw), 0.0);
    const Eigen::Vector3d up = forward.cross(left).normalized();
    double nearest = std::numeric_limits<double>::infinity();
    auto probe = [&](const Eigen::Vector3d& dir) {
        const RayHit hit = cast_ray(scene, t, pose.origin, dir, p.ultrasonic_max_m + 0.5);
        if (hit.distance_m < nearest) nearest = hit.distance_m;
    };
    probe(forward);
    for (int ring = 1; ring <= 2; ++ring) {
        const double a = half * ring / 2.0;
        const int n = ring == 1 ? 6 : 12;
        for (int k = 0; k < n; ++k) {
            const double phi = 2.0 * M_PI * k / n;
            const Eigen::Vector3d dir =
                std::cos(a) * forward + std::sin(a) * (std::cos(phi) * left + std::sin(phi) * up);
            probe(dir);
        }
    }
    if (nearest < p.ultrasonic_min_m || nearest > p.ultrasonic_max_m) return kNaN;
    return nearest;
}

double infrared_beam(const Scene& scene, double t, const SensorPose& pose, const SensorParams& p) {
    const double pitch = pose.pitch + p.infrared_tilt_deg * kDeg;
    const Eigen::Vector3d dir(std::cos(pitch) * std::cos(pose.yaw), std::cos(pitch) * std::sin(pose.yaw),
                              -std::sin(pitch));
    const RayHit hit = cast_ray(scene, t, pose.origin, dir, 5.0);
    return hit.distance_m;
}

void measure_ranges(const Scene& scene, double t, const SensorPose& ultrasonic_pose,
                    const SensorPose& infrared_pose, const SensorParams& p, std::uint64_t seed,
                    std::uint64_t sample, Telemetry& out) {
    out.ultrasonic_true_m = ultrasonic_first_echo(scene, t, ultrasonic_pose, p);
    if (std::isfinite(out.ultrasonic_true_m)) {
        const double sigma = p.ultrasonic_noise_m + 0.01 * out.ultrasonic_true_m;
        const double m = out.ultrasonic_true_m + sigma * hash_gauss(seed, streams::kUltrasonic, sample);
        out.ultrasonic_m = std::clamp(m, p.ultrasonic_min_m, p.ultrasonic_max_m);
    } else {
        out.ultrasonic_m = kNaN;
    }
    const double ir = infrared_beam(scene, t, infrared_pose, p);
    out.infrared_true_m = (ir >= p.infrared_min_m && ir <= p.infrared_max_m) ? ir : kNaN;
    out.infrared_voltage =
        infrared_voltage_at(ir) + p.infrared_noise_v * hash_gauss(seed, streams::kInfrared, sample);
    out.infrared_m = infrared_distance_from_voltage(out.infrared_voltage);
    if (std::isfinite(out.infrared_m) &&
        (out.infrared_m < p.infrared_min_m || out.infrared_m > p.infrared_max_m))
        out.infrared_m = kNaN;
}

void measure_gyro(const double true_rates[3], const SensorParams& p, std::uint64_t seed, std::uint64_t sample,
                  Telemetry& out) {
    for (int axis = 0; axis < 3; ++axis) {
        const double bias = gyro_bias(p, seed, axis);
        out.gyro_true_rad_s[axis] = true_rates[axis];
        out.gyro_rad_s[axis] = true_rates[axis] + bias +
                               p.gyro_noise_rad_s * hash_gauss(seed, streams::kGyro, sample * 3 + axis);
    }
}

double gyro_bias(const SensorParams& p, std::uint64_t seed, int axis) {
    // A constant per run and axis: magnitude 0.5..1.5 x gyro_bias_rad_s, random sign.
    const double u = hash_uniform(seed, streams::kGyroBias, static_cast<std::uint64_t>(axis));
    const double sign = u < 0.5 ? -1.0 : 1.0;
    return sign * p.gyro_bias_rad_s * (0.5 + 2.0 * std::abs(u - 0.5));
}

}  // namespace ers::sim
