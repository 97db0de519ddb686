#pragma once
// The messages robot and host exchange over the paper's Bluetooth RS-232C link (paper 2.1), as plain structs.
// Wire layout of every field is in docs/protocol.md; the frame around them is in frame_codec.hpp.
//   ers::link::Message m = ers::link::Command{.kind = ers::link::CommandKind::Walk};
//   auto bytes = ers::link::FrameEncoder{}.encode(m);

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "common/telemetry.hpp"

namespace ers::link {

/// Message ids on the wire (frame byte 3). 0-15 robot to host (Heartbeat both ways), 16-31 host to robot.
enum class MessageId : std::uint8_t {
    Heartbeat = 0,
    Telemetry = 1,
    Ack = 2,
    Command = 16,
    Verdict = 17,
    Mode = 18,
    EmergencyStop = 19,
};

/// Who sent a heartbeat.
enum class Role : std::uint8_t { Robot = 0, Host = 1 };
/// Who decides the robot's motion: the robot itself from verdicts, or the operator's commands.
enum class OperatingMode : std::uint8_t { Autonomous = 0, Manual = 1 };
/// The robot's own summary of what it is doing (robot heartbeats; host heartbeats send Idle).
enum class RobotState : std::uint8_t {
    Idle = 0,
    Walking = 1,
    Turning = 2,
    Climbing = 3,
    Stopped = 4,
    EmergencyStopped = 5,
    FailSafe = 6
};

/// 5 Hz, both directions. The link is judged alive from these alone (link_supervisor.hpp).
struct Heartbeat {
    Role role = Role::Host;
    OperatingMode mode = OperatingMode::Autonomous;
    RobotState state = RobotState::Idle;
    std::uint32_t uptime_ms = 0;  // sender's time since it started, milliseconds
    bool operator==(const Heartbeat&) const = default;
};

/// Telemetry status flag bits (Telemetry::status_flags).
namespace status {
constexpr std::uint16_t kWalking = 1u << 0;
constexpr std::uint16_t kClimbing = 1u << 1;
constexpr std::uint16_t kEmergencyStop = 1u << 2;  // latched until released by EmergencyStop{release}
constexpr std::uint16_t kFailSafe = 1u << 3;       // stopped because the host's heartbeat was lost
constexpr std::uint16_t kManualMode = 1u << 4;
constexpr std::uint16_t kHostLinkUp = 1u << 5;  // the robot hears the host's heartbeat
constexpr std::uint16_t kBatteryLow = 1u << 6;  // below 6.8 V
constexpr std::uint16_t kBlocked = 1u << 7;  // stopped against something in its way (ers::Telemetry::blocked)
}  // namespace status

/// 20 Hz robot to host: the sensors of paper 2.1. Distances NaN = no echo / out of range.
struct Telemetry {
    std::uint32_t time_ms = 0;                       // robot time of the sample, milliseconds since start
    float ultrasonic_m = 0;                          // metres along the sensor axis
    float infrared_m = 0;                            // metres along the beam
    float infrared_voltage = 0;                      // volts, the raw Sharp sensor output
    float gyro_rad_s[3] = {0, 0, 0};                 // roll, pitch, yaw rates, rad/s
    float roll_rad = 0, pitch_rad = 0, yaw_rad = 0;  // attitude estimate, radians (camera.hpp conventions)
    float gait_phase = 0;                            // [0, 1), 0 = left heel strike
    std::uint32_t step_count = 0;
    std::uint16_t battery_mv = 0;               // millivolts
    std::uint16_t status_flags = 0;             // status::k*
    bool operator==(const Telemetry& o) const;  // bitwise on floats (NaN == NaN)
};

/// Why a robot refused a command (Ack::result).
enum class AckResult : std::uint8_t {
    Accepted = 0,
    RejectedEmergencyStop = 1,  // e-stop latched: release it first
    RejectedInvalid = 2,        // a parameter out of range (unknown kind, negative count, NaN)
    RejectedMode = 3,           // motion command while autonomous and the robot refuses overrides
    RejectedBusy = 4,           // a climb in progress
};
const char* to_string(AckResult r);

/// Robot to host: the answer to one acknowledged message (Command, Mode, EmergencyStop), matched by
/// `command_id`. Accepted is the Ack, anything else the Nack.
struct Ack {
    MessageId acked_id = MessageId::Command;
    std::uint16_t command_id = 0;
    AckResult result = AckResult::Accepted;
    bool accepted() const { return result == AckResult::Accepted; }
    bool operator==(const Ack&) const = default;
};

enum class CommandKind : std::uint8_t {
    Walk = 0,
    Stop = 1,
    Turn = 2,
    SideStep = 3,
    ClimbStairs = 4,
    ClimbSlope = 5,
    AvoidLeft = 6,
    AvoidRight = 7
};
const char* to_string(CommandKind k);

/// Host to robot: a motion command. Only the fields of its kind are read; the others are sent as 0.
/// `command_id` is set by the sender (LinkSupervisor numbers them); retries repeat it so the robot runs a
/// command once however often it arrives.
struct Command {
    std::uint16_t command_id = 0;
    CommandKind kind = CommandKind::Walk;
    float speed_scale = 0;         // Walk: multiple of the gait's speed, 0 = default (1)
    float turn_rate_rad_s = 0;     // Turn: rad/s, + = left
    float side_step_m = 0;         // SideStep: metres, + = left
    float stair_height_m = 0;      // ClimbStairs: riser height, metres
    float stair_depth_m = 0;       // ClimbStairs: tread depth, metres
    std::uint8_t stair_count = 0;  // ClimbStairs: number of steps
    float slope_deg = 0;           // ClimbSlope: inclination, degrees
    bool operator==(const Command&) const = default;
};

enum class VerdictClass : std::uint8_t { None = 0, Wall = 1, Stairs = 2, Slope = 3 };
const char* to_string(VerdictClass c);

/// Host to robot: what the recognition system decided (paper 2.3: class, climbable, distance, geometry),
/// sent when it changes and at most at the camera rate. Not acknowledged. NaN where it does not apply.
struct Verdict {
    VerdictClass cls = VerdictClass::None;
    bool climbable = false;
    float distance_m = 0;        // fused distance to the obstacle's near edge, metres
    float distance_sigma_m = 0;  // its one-sigma uncertainty, metres
    float height_m = 0;          // wall height / total rise, metres
    float stair_height_m = 0;    // riser, metres
    float stair_depth_m = 0;     // tread, metres
    std::uint8_t stair_count = 0;
    float slope_deg = 0;                      // degrees
    bool operator==(const Verdict& o) const;  // bitwise on floats
};

/// Host to robot: switch between autonomous and manual operation. Acknowledged.
struct Mode {
    std::uint16_t command_id = 0;
    OperatingMode mode = OperatingMode::Autonomous;
    bool operator==(const Mode&) const = default;
};

/// Host to robot: stop now and latch (release = false), or clear the latch (release = true). Acknowledged.
struct EmergencyStop {
    std::uint16_t command_id = 0;
    bool release = false;
    bool operator==(const EmergencyStop&) const = default;
};

using Message = std::variant<Heartbeat, Telemetry, Ack, Command, Verdict, Mode, EmergencyStop>;

MessageId message_id(const Message& m);
const char* message_name(MessageId id);
/// Payload length of a known id (every message has a fixed size), nullopt for an unknown id.
std::optional<std::size_t> payload_size(std::uint8_t id);
/// The CRC_EXTRA seed of a known id (a hash of its field list, so peers built from different definitions
/// reject each other's frames), nullopt for an unknown id.
std::optional<std::uint8_t> crc_extra(std::uint8_t id);
/// The field list `crc_extra` hashes, e.g. "TELEMETRY uint32 time_ms float ultrasonic_m ...".
const char* message_definition(MessageId id);
bool is_acknowledged(MessageId id);  // Command, Mode, EmergencyStop

/// Little-endian payload bytes of `m` (exactly payload_size(message_id(m)) bytes).
std::vector<std::uint8_t> encode_payload(const Message& m);
/// Message from a payload. nullopt when the id is unknown, the size is wrong or an enum is out of range.
std::optional<Message> decode_payload(std::uint8_t id, std::span<const std::uint8_t> payload);

/// One line for logs: "Command{id=3 kind=walk speed=1}".
std::string describe(const Message& m);

/// Between the simulator's telemetry and the wire form (floats, millivolts, flags).
Telemetry to_message(const ers::Telemetry& t, std::uint16_t status_flags);
ers::Telemetry from_message(const Telemetry& m);

}  // namespace ers::link
