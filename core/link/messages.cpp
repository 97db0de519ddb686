#include "link/messages.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "link/crc16.hpp"

namespace ers::link {
namespace {

// Field lists, in wire order. crc_extra hashes these, so changing a field changes the seed.
constexpr const char* kHeartbeatDef = "HEARTBEAT uint8 role uint8 mode uint8 state uint32 uptime_ms";
constexpr const char* kTelemetryDef =
    "TELEMETRY uint32 time_ms float ultrasonic_m float infrared_m float infrared_voltage float[3] gyro_rad_s "
    "float roll_rad float pitch_rad float yaw_rad float gait_phase uint32 step_count uint16 battery_mv "
    "uint16 status_flags";
constexpr const char* kAckDef = "ACK uint8 acked_id uint16 command_id uint8 result";
constexpr const char* kCommandDef =
    "COMMAND uint16 command_id uint8 kind float speed_scale float turn_rate_rad_s float side_step_m "
    "float stair_height_m float stair_depth_m uint8 stair_count float slope_deg";
constexpr const char* kVerdictDef =
    "VERDICT uint8 cls uint8 climbable float distance_m float distance_sigma_m float height_m "
    "float stair_height_m float stair_depth_m uint8 stair_count float slope_deg";
constexpr const char* kModeDef = "MODE uint16 command_id uint8 mode";
constexpr const char* kEmergencyStopDef = "EMERGENCY_STOP uint16 command_id uint8 release";

constexpr std::uint8_t extra_of(const char* def) {
    std::uint16_t crc = crc16_mcrf4xx(std::string_view(def));
    return static_cast<std::uint8_t>((crc & 0xFF) ^ (crc >> 8));
}

bool same_bits(float a, float b) {
    return std::memcmp(&a, &b, sizeof(float)) == 0;
}

}  // namespace

bool Telemetry::operator==(const Telemetry& o) const {
    return time_ms == o.time_ms && same_bits(ultrasonic_m, o.ultrasonic_m) &&
           same_bits(infrared_m, o.infrared_m) && same_bits(infrared_voltage, o.infrared_voltage) &&
           same_bits(gyro_rad_s[0], o.gyro_rad_s[0]) && same_bits(gyro_rad_s[1], o.gyro_rad_s[1]) &&
           same_bits(gyro_rad_s[2], o.gyro_rad_s[2]) && same_bits(roll_rad, o.roll_rad) &&
           same_bits(pitch_rad, o.pitch_rad) && same_bits(yaw_rad, o.yaw_rad) &&
           same_bits(gait_phase, o.gait_phase) && step_count == o.step_count && battery_mv == o.battery_mv &&
           status_flags == o.status_flags;
}

bool Verdict::operator==(const Verdict& o) const {
    return cls == o.cls && climbable == o.climbable && same_bits(distance_m, o.distance_m) &&
           same_bits(distance_sigma_m, o.distance_sigma_m) && same_bits(height_m, o.height_m) &&
           same_bits(stair_height_m, o.stair_height_m) && same_bits(stair_depth_m, o.stair_depth_m) &&
           stair_count == o.stair_count && same_bits(slope_deg, o.slope_deg);
}

const char* to_string(AckResult r) {
    switch (r) {
        case AckResult::Accepted:
            return "accepted";
        case AckResult::RejectedEmergencyStop:
            return "rejected: emergency stop latched";
        case AckResult::RejectedInvalid:
            return "rejected: invalid parameter";
        case AckResult::RejectedMode:
            return "rejected: wrong mode";
        case AckResult::RejectedBusy:
            return "rejected: busy";
    }
    return "unknown";
}

const char* to_string(CommandKind k) {
    switch (k) {
        case CommandKind::Walk:
            return "walk";
        case CommandKind::Stop:
            return "stop";
        case CommandKind::Turn:
            return "turn";
        case CommandKind::SideStep:
            return "side-step";
        case CommandKind::ClimbStairs:
            return "climb-stairs";
        case CommandKind::ClimbSlope:
            return "climb-slope";
        case CommandKind::AvoidLeft:
            return "avoid-left";
        case CommandKind::AvoidRight:
            return "avoid-right";
    }
    return "unknown";
}

const char* to_string(VerdictClass c) {
    switch (c) {
        case VerdictClass::None:
            return "none";
        case VerdictClass::Wall:
            return "wall";
        case VerdictClass::Stairs:
            return "stairs";
        case VerdictClass::Slope:
            return "slope";
    }
    return "unknown";
}

MessageId message_id(const Message& m) {
    static constexpr std::array<MessageId, 7> ids = {
        MessageId::Heartbeat, MessageId::Telemetry, MessageId::Ack,          MessageId::Command,
        MessageId::Verdict,   MessageId::Mode,      MessageId::EmergencyStop};
    return ids[m.index()];
}

const char* message_name(MessageId id) {
    switch (id) {
        case MessageId::Heartbeat:
            return "Heartbeat";
        case MessageId::Telemetry:
            return "Telemetry";
        case MessageId::Ack:
            return "Ack";
        case MessageId::Command:
            return "Command";
        case MessageId::Verdict:
            return "Verdict";
        case MessageId::Mode:
            return "Mode";
        case MessageId::EmergencyStop:
            return "EmergencyStop";
    }
    return "Unknown";
}

const char* message_definition(MessageId id) {
    switch (id) {
        case MessageId::Heartbeat:
            return kHeartbeatDef;
        case MessageId::Telemetry:
            return kTelemetryDef;
        case MessageId::Ack:
            return kAckDef;
        case MessageId::Command:
            return kCommandDef;
        case MessageId::Verdict:
            return kVerdictDef;
        case MessageId::Mode:
            return kModeDef;
        case MessageId::EmergencyStop:
            return kEmergencyStopDef;
    }
    return "";
}

std::optional<std::size_t> payload_size(std::uint8_t id) {
    switch (static_cast<MessageId>(id)) {
        case MessageId::Heartbeat:
            return 7;
        case MessageId::Telemetry:
            return 52;
        case MessageId::Ack:
            return 4;
        case MessageId::Command:
            return 28;
        case MessageId::Verdict:
            return 27;
        case MessageId::Mode:
            return 3;
        case MessageId::EmergencyStop:
            return 3;
    }
    return std::nullopt;
}

std::optional<std::uint8_t> crc_extra(std::uint8_t id) {
    static constexpr std::array<std::uint8_t, 7> extras = {
        extra_of(kHeartbeatDef), extra_of(kTelemetryDef), extra_of(kAckDef),          extra_of(kCommandDef),
        extra_of(kVerdictDef),   extra_of(kModeDef),      extra_of(kEmergencyStopDef)};
    switch (static_cast<MessageId>(id)) {
        case MessageId::Heartbeat:
            return extras[0];
        case MessageId::Telemetry:
            return extras[1];
        case MessageId::Ack:
            return extras[2];
        case MessageId::Command:
            return extras[3];
        case MessageId::Verdict:
            return extras[4];
        case MessageId::Mode:
            return extras[5];
        case MessageId::EmergencyStop:
            return extras[6];
    }
    return std::nullopt;
}

bool is_acknowledged(MessageId id) {
    return id == MessageId::Command || id == MessageId::Mode || id == MessageId::EmergencyStop;
}

std::string describe(const Message& message) {
    std::ostringstream s;
    s.precision(4);
    struct Visitor {
        std::ostringstream& s;
        void operator()(const Heartbeat& m) {
            s << "Heartbeat{role=" << (m.role == Role::Robot ? "robot" : "host")
              << " mode=" << (m.mode == OperatingMode::Manual ? "manual" : "autonomous")
              << " state=" << static_cast<int>(m.state) << " uptime_ms=" << m.uptime_ms << "}";
        }
        void operator()(const Telemetry& m) {
            s << "Telemetry{t_ms=" << m.time_ms << " us=" << m.ultrasonic_m << " ir=" << m.infrared_m
              << " phase=" << m.gait_phase << " steps=" << m.step_count << " battery_mv=" << m.battery_mv
              << " flags=0x" << std::hex << m.status_flags << std::dec << "}";
        }
        void operator()(const Ack& m) {
            s << "Ack{for=" << message_name(m.acked_id) << " id=" << m.command_id
              << " result=" << to_string(m.result) << "}";
        }
        void operator()(const Command& m) {
            s << "Command{id=" << m.command_id << " kind=" << to_string(m.kind);
            switch (m.kind) {
                case CommandKind::Walk:
                    s << " speed=" << m.speed_scale;
                    break;
                case CommandKind::Turn:
                    s << " rate=" << m.turn_rate_rad_s;
                    break;
                case CommandKind::SideStep:
                    s << " side=" << m.side_step_m;
                    break;
                case CommandKind::ClimbStairs:
                    s << " height=" << m.stair_height_m << " depth=" << m.stair_depth_m
                      << " count=" << int(m.stair_count);
                    break;
                case CommandKind::ClimbSlope:
                    s << " slope_deg=" << m.slope_deg;
                    break;
                default:
                    break;
            }
            s << "}";
        }
        void operator()(const Verdict& m) {
            s << "Verdict{class=" << to_string(m.cls) << " climbable=" << m.climbable
              << " distance=" << m.distance_m << "+-" << m.distance_sigma_m << "}";
        }
        void operator()(const Mode& m) {
            s << "Mode{id=" << m.command_id
              << " mode=" << (m.mode == OperatingMode::Manual ? "manual" : "autonomous") << "}";
        }
        void operator()(const EmergencyStop& m) {
            s << "EmergencyStop{id=" << m.command_id << (m.release ? " release" : " engage") << "}";
        }
    };
    std::visit(Visitor{s}, message);
    return s.str();
}

Telemetry to_message(const ers::Telemetry& t, std::uint16_t status_flags) {
    Telemetry m;
    m.time_ms = t.t <= 0 ? 0u : static_cast<std::uint32_t>(std::llround(t.t * 1000.0));
    m.ultrasonic_m = static_cast<float>(t.ultrasonic_m);
    m.infrared_m = static_cast<float>(t.infrared_m);
    m.infrared_voltage = static_cast<float>(t.infrared_voltage);
    for (int i = 0; i < 3; ++i) m.gyro_rad_s[i] = static_cast<float>(t.gyro_rad_s[i]);
    m.roll_rad = static_cast<float>(t.roll);
    m.pitch_rad = static_cast<float>(t.pitch);
    m.yaw_rad = static_cast<float>(t.yaw);
    m.gait_phase = static_cast<float>(t.gait_phase);
    m.step_count = t.step_count;
    double mv = std::isfinite(t.battery_v) ? std::clamp(t.battery_v * 1000.0, 0.0, 65535.0) : 0.0;
    m.battery_mv = static_cast<std::uint16_t>(std::lround(mv));
    m.status_flags = status_flags;
    if (t.walking) m.status_flags |= status::kWalking;
    if (t.battery_v < 6.8) m.status_flags |= status::kBatteryLow;
    if (t.blocked) m.status_flags |= status::kBlocked;
    return m;
}

ers::Telemetry from_message(const Telemetry& m) {
    ers::Telemetry t;
    t.t = m.time_ms / 1000.0;
    t.ultrasonic_m = m.ultrasonic_m;
    t.infrared_m = m.infrared_m;
    t.infrared_voltage = m.infrared_voltage;
    for (int i = 0; i < 3; ++i) t.gyro_rad_s[i] = m.gyro_rad_s[i];
    t.roll = m.roll_rad;
    t.pitch = m.pitch_rad;
    t.yaw = m.yaw_rad;
    t.gait_phase = m.gait_phase;
    t.step_count = m.step_count;
    t.battery_v = m.battery_mv / 1000.0;
    t.walking = (m.status_flags & status::kWalking) != 0;
    t.blocked = (m.status_flags & status::kBlocked) != 0;
    // True values are unknown on the host side: NaN, not a copy of the measurement.
    t.ultrasonic_true_m = t.infrared_true_m = std::numeric_limits<double>::quiet_NaN();
    for (double& g : t.gyro_true_rad_s) g = std::numeric_limits<double>::quiet_NaN();
    return t;
}

}  // namespace ers::link
