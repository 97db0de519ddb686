#pragma once
// Fusion of the obstacle distance from the camera, the ultrasonic and the infrared sensor (paper 2.1: "the
// final decision is made with other data such as distance to the obstacle from ultrasonic and infrared
// sensors") with a constant-velocity Kalman filter over time (Eigen). Every measurement is checked against
// its sensor's range first (out of range or NaN: ignored) and then gated by its Mahalanobis distance to the
// prediction (an outlier, such as an ultrasonic echo off the floor or a side wall, is rejected).
//   DistanceFilter f(DistanceFilterParams{});
//   FusedDistance d = f.update(t, {camera_measurement(...), ultrasonic(tm.ultrasonic_m), infrared(...)});

#include <Eigen/Core>
#include <vector>

#include "fusion/verdict.hpp"

namespace ers::fusion {

/// One distance reading, metres along the robot's heading from the camera, with its standard deviation.
struct DistanceMeasurement {
    DistanceSource source = DistanceSource::Camera;
    double distance_m = kNaN;  // NaN: no reading (no echo, blind)
    double sd_m = kNaN;        // NaN: use the source's noise model (DistanceFilterParams)
};

/// A range sensor's noise model: sd = fixed + relative * d (+ quadratic * d^2), valid in [min_m, max_m].
struct RangeSensorModel {
    double min_m = 0.0;
    double max_m = 1e9;
    double sd_fixed_m = 0.01;
    double sd_relative = 0.01;
    double sd_quadratic_per_m = 0.0;
    double offset_m = 0.0;  // added to a reading to make it a distance from the camera (sensor mount)
    double sd(double d) const { return sd_fixed_m + sd_relative * d + sd_quadratic_per_m * d * d; }
    bool in_range(double d) const { return d >= min_m && d <= max_m; }
};

struct DistanceFilterParams {
    /// Ultrasonic: 0.03-3 m, 1 cm + 1% (the simulated SRF-style ranger), widened for echo jitter; it sits
    /// 5 cm ahead of the camera on the body (offset_m), as in the simulated robot.
    RangeSensorModel ultrasonic{0.03, 3.0, 0.015, 0.015, 0.0, 0.05};
    /// Infrared (Sharp GP2Y0A21): blind outside 0.1-0.8 m; its voltage noise grows ~ d^2 in distance.
    RangeSensorModel infrared{0.10, 0.80, 0.004, 0.0, 0.07, 0.05};
    /// Camera ground-plane distance: its sd comes with each measurement; this is the fallback model.
    RangeSensorModel camera{0.05, 6.0, 0.01, 0.03, 0.0, 0.0};
    double accel_sd_m_s2 = 0.3;        // process noise: how fast the closing speed may change (m/s^2)
    double initial_rate_sd_m_s = 0.3;  // closing-speed uncertainty at initialisation (m/s)
    double gate_chi2 = 9.0;            // innovation gate (chi-square, 1 dof): 9 = 3 sigma
    int reset_after_rejections = 4;  // this many updates in a row with every reading rejected: re-initialise
    double max_gap_s = 4.0;          // no accepted reading for this long: re-initialise on the next one
                                     // (without readings the track coasts on its speed, its sd growing)
};

class DistanceFilter {
  public:
    explicit DistanceFilter(DistanceFilterParams params = {});

    /// Predicts to time t (seconds, non-decreasing) and applies the measurements, most precise first.
    /// Returns the estimate after the update (valid == false until a first reading was accepted).
    FusedDistance update(double t, const std::vector<DistanceMeasurement>& measurements);
    /// Predicts to time t without a measurement (the estimate's sd grows).
    FusedDistance predict(double t);

    /// Predicts to time t and applies a direct reading of the closing speed (m/s, with its sd): the robot's
    /// own knowledge that it stands still (rate 0) when its gait has stopped. No-op before initialisation.
    void observe_rate(double t, double rate_m_s, double sd_m_s);

    /// Forgets the obstacle (a new one will start afresh).
    void reset();
    bool initialised() const { return initialised_; }
    /// How many times the track was started (a first reading, or a restart after its readings disagreed).
    int starts() const { return starts_; }
    const FusedDistance& estimate() const { return estimate_; }
    const DistanceFilterParams& params() const { return params_; }
    /// The noise model of a source.
    const RangeSensorModel& model(DistanceSource s) const;

  private:
    void predict_to(double t);
    void initialise(double t, double d, double sd);
    FusedDistance snapshot() const;

    DistanceFilterParams params_;
    bool initialised_ = false;
    double t_ = 0.0;
    double last_accept_t_ = 0.0;
    int rejection_streak_ = 0;
    int starts_ = 0;
    Eigen::Vector2d x_{0, 0};  // distance (m), rate (m/s)
    Eigen::Matrix2d P_ = Eigen::Matrix2d::Identity();
    FusedDistance estimate_;
};

}  // namespace ers::fusion
