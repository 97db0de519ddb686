#pragma once
// One example of every message, with awkward values (NaN, negatives, extremes), for the link tests.

#include <cmath>
#include <limits>
#include <vector>

#include "link/messages.hpp"

namespace ers::link::testing {

inline std::vector<Message> every_message() {
    Telemetry t;
    t.time_ms = 123456;
    t.ultrasonic_m = 1.25f;
    t.infrared_m = std::numeric_limits<float>::quiet_NaN();
    t.infrared_voltage = 0.41f;
    t.gyro_rad_s[0] = -0.01f;
    t.gyro_rad_s[1] = 0.5f;
    t.gyro_rad_s[2] = -3.25f;
    t.roll_rad = 0.02f;
    t.pitch_rad = -0.2f;
    t.yaw_rad = 3.1f;
    t.gait_phase = 0.75f;
    t.step_count = 4000000000u;
    t.battery_mv = 7400;
    t.status_flags = status::kWalking | status::kHostLinkUp;
    Command walk{.command_id = 7, .kind = CommandKind::Walk, .speed_scale = 1.5f};
    Command stairs{.command_id = 65535,
                   .kind = CommandKind::ClimbStairs,
                   .stair_height_m = 0.05f,
                   .stair_depth_m = 0.2f,
                   .stair_count = 3};
    Command slope{.command_id = 9, .kind = CommandKind::ClimbSlope, .slope_deg = 12.5f};
    Command turn{.command_id = 10, .kind = CommandKind::Turn, .turn_rate_rad_s = -0.4f};
    Command side{.command_id = 11, .kind = CommandKind::SideStep, .side_step_m = 0.1f};
    Verdict v{.cls = VerdictClass::Stairs,
              .climbable = true,
              .distance_m = 0.8f,
              .distance_sigma_m = 0.05f,
              .height_m = 0.15f,
              .stair_height_m = 0.05f,
              .stair_depth_m = 0.2f,
              .stair_count = 3,
              .slope_deg = std::numeric_limits<float>::quiet_NaN()};
    return {Heartbeat{Role::Robot, OperatingMode::Manual, RobotState::Climbing, 99999},
            Heartbeat{Role::Host, OperatingMode::Autonomous, RobotState::Idle, 0},
            t,
            Ack{MessageId::Command, 7, AckResult::Accepted},
            Ack{MessageId::EmergencyStop, 8, AckResult::RejectedInvalid},
            walk,
            stairs,
            slope,
            turn,
            side,
            Command{.command_id = 12, .kind = CommandKind::AvoidLeft},
            Command{.command_id = 13, .kind = CommandKind::AvoidRight},
            Command{.command_id = 14, .kind = CommandKind::Stop},
            v,
            Verdict{.cls = VerdictClass::Wall, .distance_m = 0.4f},
            Mode{5, OperatingMode::Manual},
            EmergencyStop{6, false},
            EmergencyStop{7, true}};
}

}  // namespace ers::link::testing
