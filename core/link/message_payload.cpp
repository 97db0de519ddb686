// Little-endian payload encoding and checked decoding of every message (docs/protocol.md, "Messages").
#include <cstring>

#include "link/messages.hpp"

namespace ers::link {
namespace {

class Writer {
  public:
    void u8(std::uint8_t v) { out_.push_back(v); }
    void u16(std::uint16_t v) {
        u8(static_cast<std::uint8_t>(v & 0xFF));
        u8(static_cast<std::uint8_t>(v >> 8));
    }
    void u32(std::uint32_t v) {
        for (int i = 0; i < 4; ++i) u8(static_cast<std::uint8_t>((v >> (8 * i)) & 0xFF));
    }
    void f32(float v) {
        std::uint32_t bits;
        std::memcpy(&bits, &v, 4);
        u32(bits);
    }
    std::vector<std::uint8_t> take() { return std::move(out_); }

  private:
    std::vector<std::uint8_t> out_;
};

class Reader {
  public:
    explicit Reader(std::span<const std::uint8_t> in) : in_(in) {}
    std::uint8_t u8() { return pos_ < in_.size() ? in_[pos_++] : (ok_ = false, 0); }
    std::uint16_t u16() {
        std::uint16_t lo = u8();
        std::uint16_t hi = u8();
        return static_cast<std::uint16_t>(lo | (hi << 8));
    }
    std::uint32_t u32() {
        std::uint32_t v = 0;
        for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(u8()) << (8 * i);
        return v;
    }
    float f32() {
        std::uint32_t bits = u32();
        float v;
        std::memcpy(&v, &bits, 4);
        return v;
    }
    bool boolean() {
        std::uint8_t b = u8();
        if (b > 1) ok_ = false;
        return b == 1;
    }
    template <typename E>
    E enumeration(std::uint8_t max_value) {
        std::uint8_t v = u8();
        if (v > max_value) ok_ = false;
        return static_cast<E>(v);
    }
    bool ok() const { return ok_ && pos_ == in_.size(); }

  private:
    std::span<const std::uint8_t> in_;
    std::size_t pos_ = 0;
    bool ok_ = true;
};

}  // namespace

std::vector<std::uint8_t> encode_payload(const Message& message) {
    Writer w;
    struct Visitor {
        Writer& w;
        void operator()(const Heartbeat& m) {
            w.u8(static_cast<std::uint8_t>(m.role));
            w.u8(static_cast<std::uint8_t>(m.mode));
            w.u8(static_cast<std::uint8_t>(m.state));
            w.u32(m.uptime_ms);
        }
        void operator()(const Telemetry& m) {
            w.u32(m.time_ms);
            w.f32(m.ultrasonic_m);
            w.f32(m.infrared_m);
            w.f32(m.infrared_voltage);
            for (float g : m.gyro_rad_s) w.f32(g);
            w.f32(m.roll_rad);
            w.f32(m.pitch_rad);
            w.f32(m.yaw_rad);
            w.f32(m.gait_phase);
            w.u32(m.step_count);
            w.u16(m.battery_mv);
            w.u16(m.status_flags);
        }
        void operator()(const Ack& m) {
            w.u8(static_cast<std::uint8_t>(m.acked_id));
            w.u16(m.command_id);
            w.u8(static_cast<std::uint8_t>(m.result));
        }
        void operator()(const Command& m) {
            w.u16(m.command_id);
            w.u8(static_cast<std::uint8_t>(m.kind));
            w.f32(m.speed_scale);
            w.f32(m.turn_rate_rad_s);
            w.f32(m.side_step_m);
            w.f32(m.stair_height_m);
            w.f32(m.stair_depth_m);
            w.u8(m.stair_count);
            w.f32(m.slope_deg);
        }
        void operator()(const Verdict& m) {
            w.u8(static_cast<std::uint8_t>(m.cls));
            w.u8(m.climbable ? 1 : 0);
            w.f32(m.distance_m);
            w.f32(m.distance_sigma_m);
            w.f32(m.height_m);
            w.f32(m.stair_height_m);
            w.f32(m.stair_depth_m);
            w.u8(m.stair_count);
            w.f32(m.slope_deg);
        }
        void operator()(const Mode& m) {
            w.u16(m.command_id);
            w.u8(static_cast<std::uint8_t>(m.mode));
        }
        void operator()(const EmergencyStop& m) {
            w.u16(m.command_id);
            w.u8(m.release ? 1 : 0);
        }
    };
    std::visit(Visitor{w}, message);
    return w.take();
}

std::optional<Message> decode_payload(std::uint8_t id, std::span<const std::uint8_t> payload) {
    auto size = payload_size(id);
    if (!size || payload.size() != *size) return std::nullopt;
    Reader r(payload);
    Message out;
    switch (static_cast<MessageId>(id)) {
        case MessageId::Heartbeat: {
            Heartbeat m;
            m.role = r.enumeration<Role>(1);
            m.mode = r.enumeration<OperatingMode>(1);
            m.state = r.enumeration<RobotState>(6);
            m.uptime_ms = r.u32();
            out = m;
            break;
        }
        case MessageId::Telemetry: {
            Telemetry m;
            m.time_ms = r.u32();
            m.ultrasonic_m = r.f32();
            m.infrared_m = r.f32();
            m.infrared_voltage = r.f32();
            for (float& g : m.gyro_rad_s) g = r.f32();
            m.roll_rad = r.f32();
            m.pitch_rad = r.f32();
            m.yaw_rad = r.f32();
            m.gait_phase = r.f32();
            m.step_count = r.u32();
            m.battery_mv = r.u16();
            m.status_flags = r.u16();
            out = m;
            break;
        }
        case MessageId::Ack: {
            Ack m;
            std::uint8_t acked = r.u8();
            if (!is_acknowledged(static_cast<MessageId>(acked))) return std::nullopt;
            m.acked_id = static_cast<MessageId>(acked);
            m.command_id = r.u16();
            m.result = r.enumeration<AckResult>(4);
            out = m;
            break;
        }
        case MessageId::Command: {
            Command m;
            m.command_id = r.u16();
            m.kind = r.enumeration<CommandKind>(7);
            m.speed_scale = r.f32();
            m.turn_rate_rad_s = r.f32();
            m.side_step_m = r.f32();
            m.stair_height_m = r.f32();
            m.stair_depth_m = r.f32();
            m.stair_count = r.u8();
            m.slope_deg = r.f32();
            out = m;
            break;
        }
        case MessageId::Verdict: {
            Verdict m;
            m.cls = r.enumeration<VerdictClass>(3);
            m.climbable = r.boolean();
            m.distance_m = r.f32();
            m.distance_sigma_m = r.f32();
            m.height_m = r.f32();
            m.stair_height_m = r.f32();
            m.stair_depth_m = r.f32();
            m.stair_count = r.u8();
            m.slope_deg = r.f32();
            out = m;
            break;
        }
        case MessageId::Mode: {
            Mode m;
            m.command_id = r.u16();
            m.mode = r.enumeration<OperatingMode>(1);
            out = m;
            break;
        }
        case MessageId::EmergencyStop: {
            EmergencyStop m;
            m.command_id = r.u16();
            m.release = r.boolean();
            out = m;
            break;
        }
        default:
            return std::nullopt;
    }
    if (!r.ok()) return std::nullopt;
    return out;
}

}  // namespace ers::link
