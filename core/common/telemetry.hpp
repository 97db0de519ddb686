#pragma once
// One sample of the robot's telemetry (paper 2.1: ultrasonic and infrared distance, gyro), as the simulator
// produces it, the link carries it and fusion consumes it. True values ride along where known (simulation).

#include <cstdint>

namespace ers {

/// One telemetry sample. Distances are metres along the sensor's axis; NaN = no echo / out of range.
struct Telemetry {
    double t = 0.0;  // seconds since the run began
    double ultrasonic_m = 0.0;
    double ultrasonic_true_m = 0.0;
    double infrared_m = 0.0;
    double infrared_true_m = 0.0;
    double infrared_voltage = 0.0;
    double gyro_rad_s[3] = {0, 0, 0};       // roll, pitch, yaw rates (camera attitude rates), measured
    double gyro_true_rad_s[3] = {0, 0, 0};  // the same without bias and noise
    double roll = 0, pitch = 0, yaw = 0;    // attitude (radians), the robot's own estimate
    double gait_phase = 0.0;                // [0, 1)
    std::uint32_t step_count = 0;
    double battery_v = 7.4;
    bool walking = false;
    /// The robot stopped against something in its way (a bump): the motion it was told cannot be carried
    /// out. Cleared by its next motion command.
    bool blocked = false;
};

}  // namespace ers
