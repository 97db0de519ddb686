#pragma once
// The robot's distance and attitude sensors (paper 2.1): an ultrasonic ranger (wide cone, first echo),
// a Sharp GP2Y0A21-type infrared ranger (narrow beam, nonlinear voltage curve) and a 3-axis gyro.
// Each reading carries the true value beside the measured one so fusion can be scored.

#include <Eigen/Core>
#include <cstdint>

#include "common/telemetry.hpp"
#include "sim/scene.hpp"

namespace ers::sim {

struct SensorParams {
    double telemetry_hz = 20.0;
    // Ultrasonic, mounted on the body at `ultrasonic_height_m`, looking along the heading.
    double ultrasonic_cone_deg = 15.0;  // full cone angle
    double ultrasonic_min_m = 0.03;
    double ultrasonic_max_m = 3.0;
    double ultrasonic_noise_m = 0.01;  // standard deviation, plus 1% of the range
    double ultrasonic_height_m = 0.25;
    // Infrared, narrow beam at `infrared_height_m`, slightly tilted down by `infrared_tilt_deg`.
    double infrared_min_m = 0.10;
    double infrared_max_m = 0.80;
    double infrared_noise_v = 0.02;  // voltage noise standard deviation
    double infrared_height_m = 0.20;
    double infrared_tilt_deg = 0.0;
    // Gyro: rates in rad/s with a constant bias and white noise.
    double gyro_bias_rad_s = 0.01;
    double gyro_noise_rad_s = 0.005;
};

using ers::Telemetry;

/// The Sharp GP2Y0A21 output voltage at distance d metres (the datasheet's curve, ~0.4 V at 0.8 m, ~2.3 V at
/// 0.1 m), and its inverse. Outside 0.1-0.8 m the sensor is blind (the inverse returns NaN).
double infrared_voltage_at(double distance_m);
double infrared_distance_from_voltage(double voltage);

/// Where a body-mounted ranger sits and where it looks (world frame): origin in metres, yaw about +z
/// (0 = along +x), pitch positive = tilted DOWN (CameraPose's convention).
struct SensorPose {
    Eigen::Vector3d origin{0, 0, 0.25};
    double yaw = 0.0;
    double pitch = 0.0;
};

/// True distance of the first echo within the ultrasonic cone (rays over the cone, nearest hit; the floor
/// answers when the cone reaches it), or NaN when nothing lies within ultrasonic_min_m..ultrasonic_max_m.
double ultrasonic_first_echo(const Scene& scene, double t, const SensorPose& pose,
                             const SensorParams& params);
/// True distance along the infrared beam (tilted down by infrared_tilt_deg), +inf when nothing within 5 m.
double infrared_beam(const Scene& scene, double t, const SensorPose& pose, const SensorParams& params);

/// Fills the range fields of `out` (ultrasonic_m/_true_m, infrared_m/_true_m/_voltage) for telemetry sample
/// number `sample`; the noise is a pure function of (seed, sample). Measured values are NaN when blind.
void measure_ranges(const Scene& scene, double t, const SensorPose& ultrasonic_pose,
                    const SensorPose& infrared_pose, const SensorParams& params, std::uint64_t seed,
                    std::uint64_t sample, Telemetry& out);
/// Fills gyro_rad_s / gyro_true_rad_s from the true roll, pitch, yaw rates (rad/s): bias + white noise.
void measure_gyro(const double true_rates[3], const SensorParams& params, std::uint64_t seed,
                  std::uint64_t sample, Telemetry& out);
/// The constant bias of gyro axis 0..2 (roll, pitch, yaw) for a run with this seed (rad/s).
double gyro_bias(const SensorParams& params, std::uint64_t seed, int axis);

}  // namespace ers::sim
