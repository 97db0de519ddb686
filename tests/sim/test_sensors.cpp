// Sensors: the Sharp GP2Y0A21 curve, the ultrasonic first echo (sim/sensors.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "sim/renderer.hpp"
#include "sim/sensors.hpp"

using namespace ers::sim;

TEST(InfraredCurve, FollowsTheDatasheet) {
    EXPECT_NEAR(infrared_voltage_at(0.10), 2.30, 0.01);
    EXPECT_NEAR(infrared_voltage_at(0.20), 1.30, 0.01);
    EXPECT_NEAR(infrared_voltage_at(0.80), 0.40, 0.01);
    // Monotonically falling inside the range.
    for (double d = 0.10; d < 0.79; d += 0.01)
        EXPECT_GT(infrared_voltage_at(d), infrared_voltage_at(d + 0.01));
}

TEST(InfraredCurve, InverseRoundTripsInsideTheRange) {
    for (double d = 0.10; d <= 0.80; d += 0.037)
        EXPECT_NEAR(infrared_distance_from_voltage(infrared_voltage_at(d)), d, 1e-9);
}

TEST(InfraredCurve, BlindOutsideTheRange) {
    EXPECT_TRUE(std::isnan(infrared_distance_from_voltage(infrared_voltage_at(0.05))));
    EXPECT_TRUE(std::isnan(infrared_distance_from_voltage(infrared_voltage_at(1.5))));
    EXPECT_TRUE(std::isnan(infrared_distance_from_voltage(0.1)));
    EXPECT_TRUE(std::isnan(infrared_distance_from_voltage(3.0)));
}

TEST(Ultrasonic, FirstEchoOfAWallAhead) {
    Scene scene;
    Wall w;
    w.centre = {1.2 + 0.05, 0.0};  // face at x = 1.2
    w.thickness_m = 0.1;
    w.width_m = 3.0;
    scene.walls.push_back(w);
    SensorParams p;
    SensorPose pose;
    pose.origin = {0.0, 0.0, 0.25};
    EXPECT_NEAR(ultrasonic_first_echo(scene, 0.0, pose, p), 1.2, 0.01);
    // Nothing within range but the floor: the cone's lower edge meets it at h / tan(half-angle).
    Scene empty;
    const double floor_echo = 0.25 / std::sin(7.5 * M_PI / 180);
    EXPECT_NEAR(ultrasonic_first_echo(empty, 0.0, pose, p), floor_echo, 0.05);
}

TEST(Infrared, BeamSeesANearWall) {
    Scene scene;
    Wall w;
    w.centre = {0.45 + 0.05, 0.0};
    scene.walls.push_back(w);
    SensorParams p;
    SensorPose pose;
    pose.origin = {0.0, 0.0, 0.2};
    EXPECT_NEAR(infrared_beam(scene, 0.0, pose, p), 0.45, 1e-3);
    ers::Telemetry t;
    measure_ranges(scene, 0.0, pose, pose, p, 7, 0, t);
    EXPECT_NEAR(t.infrared_true_m, 0.45, 1e-3);
    EXPECT_NEAR(t.infrared_m, 0.45, 0.05);
}
