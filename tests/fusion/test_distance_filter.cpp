// Kalman distance fusion: the fused variance beats every sensor, outliers and out-of-range readings are
// ignored, and a changed obstacle re-initialises the track.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fusion/distance_filter.hpp"

using namespace ers::fusion;

namespace {
std::vector<DistanceMeasurement> readings(double truth, std::mt19937& rng, double camera_sd, double us_sd) {
    std::normal_distribution<double> n(0.0, 1.0);
    return {
        {DistanceSource::Camera, truth + camera_sd * n(rng), camera_sd},
        {DistanceSource::Ultrasonic, truth - 0.05 + us_sd * n(rng), us_sd}};  // ultrasonic sits 5 cm ahead
}
}  // namespace

TEST(DistanceFilter, FusedVarianceBelowEachSensors) {
    DistanceFilter f;
    std::mt19937 rng(7);
    const double camera_sd = 0.04, us_sd = 0.03;
    FusedDistance d;
    for (int i = 0; i < 30; ++i) d = f.update(i / 30.0, readings(1.2, rng, camera_sd, us_sd));
    ASSERT_TRUE(d.valid);
    EXPECT_LT(d.sd_m, camera_sd);
    EXPECT_LT(d.sd_m, us_sd);
    EXPECT_NEAR(d.distance_m, 1.2, 3 * d.sd_m + 0.01);
    EXPECT_TRUE(d.uses(DistanceSource::Camera));
    EXPECT_TRUE(d.uses(DistanceSource::Ultrasonic));
}

TEST(DistanceFilter, FusionBeatsTheBestSingleSensorOverARun) {
    // Empirical check of the same claim: the fused error's spread is below each sensor's on its own.
    std::mt19937 rng(11);
    std::normal_distribution<double> n(0.0, 1.0);
    DistanceFilter fused, camera_only;
    double se_fused = 0, se_camera = 0, se_us = 0;
    int count = 0;
    for (int i = 0; i < 300; ++i) {
        const double t = i / 30.0, truth = 2.0 - 0.1 * t;  // walking towards it at 0.1 m/s
        const double cam = truth + 0.05 * n(rng), us = truth - 0.05 + 0.04 * n(rng);
        const auto a =
            fused.update(t, {{DistanceSource::Camera, cam, 0.05}, {DistanceSource::Ultrasonic, us, 0.04}});
        camera_only.update(t, {{DistanceSource::Camera, cam, 0.05}});
        if (i < 30) continue;
        se_fused += std::pow(a.distance_m - truth, 2);
        se_camera += std::pow(cam - truth, 2);
        se_us += std::pow(us + 0.05 - truth, 2);
        ++count;
    }
    EXPECT_LT(std::sqrt(se_fused / count), std::sqrt(se_camera / count));
    EXPECT_LT(std::sqrt(se_fused / count), std::sqrt(se_us / count));
}

TEST(DistanceFilter, OutlierIsRejected) {
    DistanceFilter f;
    for (int i = 0; i < 20; ++i)
        f.update(i / 30.0, {{DistanceSource::Camera, 1.0, 0.02}, {DistanceSource::Ultrasonic, 0.95, 0.02}});
    // A floor echo: the ultrasonic suddenly reads 1.9 m.
    const auto d =
        f.update(20 / 30.0, {{DistanceSource::Camera, 1.0, 0.02}, {DistanceSource::Ultrasonic, 1.85, 0.02}});
    EXPECT_TRUE(d.uses(DistanceSource::Camera));
    EXPECT_FALSE(d.uses(DistanceSource::Ultrasonic));
    EXPECT_NE(d.rejected & static_cast<std::uint8_t>(DistanceSource::Ultrasonic), 0);
    EXPECT_NEAR(d.distance_m, 1.0, 0.02);
}

TEST(DistanceFilter, SensorOutOfRangeIsIgnored) {
    DistanceFilter f;
    // Infrared is blind beyond 0.8 m: its reading of 1.5 m and a NaN ultrasonic must not count.
    const auto d = f.update(0.0, {{DistanceSource::Camera, 1.5, 0.05},
                                  {DistanceSource::Infrared, 1.5, 0.01},
                                  {DistanceSource::Ultrasonic, NAN, 0.01}});
    ASSERT_TRUE(d.valid);
    EXPECT_TRUE(d.uses(DistanceSource::Camera));
    EXPECT_FALSE(d.uses(DistanceSource::Infrared));
    EXPECT_NE(d.out_of_range & static_cast<std::uint8_t>(DistanceSource::Infrared), 0);
    EXPECT_NE(d.out_of_range & static_cast<std::uint8_t>(DistanceSource::Ultrasonic), 0);
    EXPECT_NEAR(d.sd_m, 0.05, 1e-9);  // only the camera's uncertainty
}

TEST(DistanceFilter, InfraredInRangeIsUsed) {
    DistanceFilter f;
    const auto d =
        f.update(0.0, {{DistanceSource::Camera, 0.40, 0.03}, {DistanceSource::Infrared, 0.36, NAN}});
    EXPECT_TRUE(d.uses(DistanceSource::Infrared));  // 0.36 + 5 cm mount offset agrees with the camera
}

TEST(DistanceFilter, NewObstacleReinitialisesAfterPersistentDisagreement) {
    DistanceFilter f;
    for (int i = 0; i < 10; ++i) f.update(i / 30.0, {{DistanceSource::Camera, 2.0, 0.02}});
    FusedDistance d;
    for (int i = 10; i < 20; ++i) d = f.update(i / 30.0, {{DistanceSource::Camera, 0.8, 0.02}});
    EXPECT_NEAR(d.distance_m, 0.8, 0.05);
}

// Fusion clears the geometry's window when the track restarts (ObstacleFusionParams::
// clear_geometry_on_restart): the filter counts its starts, the first reading's and a re-initialisation's.
TEST(DistanceFilter, CountsItsStarts) {
    DistanceFilter f;
    EXPECT_EQ(f.starts(), 0);
    for (int i = 0; i < 10; ++i) f.update(i / 30.0, {{DistanceSource::Camera, 2.0, 0.02}});
    EXPECT_EQ(f.starts(), 1);
    for (int i = 10; i < 20; ++i) f.update(i / 30.0, {{DistanceSource::Camera, 0.8, 0.02}});
    EXPECT_EQ(f.starts(), 2);
}

TEST(DistanceFilter, PredictionGrowsUncertainty) {
    DistanceFilter f;
    const auto a = f.update(0.0, {{DistanceSource::Camera, 1.0, 0.02}});
    const auto b = f.predict(0.5);
    EXPECT_GT(b.sd_m, a.sd_m);
}
