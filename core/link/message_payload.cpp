// Little-endian payload encoding and checked decoding of every message (docs/protocol.md, "Messages").
//
// Each message's wire layout is written once, as a `fields(io, m)` list that both directions walk: the Writer
// appends each field, the Reader fills it in and flags values out of range. So encoding and decoding cannot
// drift apart; docs/protocol.md's tables and message_definition() (the CRC_EXTRA hash) must follow the lists.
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
    void boolean(bool v) { u8(v ? 1 : 0); }
    template <typename E>
    void enumeration(E v, std::uint8_t /*max_value*/) {
        u8(static_cast<std::uint8_t>(v));
    }
    std::vector<std::uint8_t> take() { return std::move(out_); }

  private:
    std::vector<std::uint8_t> out_;
};

/// Reads fields in order; a short payload, a bool other than 0 / 1 or an enum past its last value makes ok()
/// false (the fields read after that hold zeros or the stray value, and are thrown away with the message).
class Reader {
  public:
    explicit Reader(std::span<const std::uint8_t> in) : in_(in) {}
    void u8(std::uint8_t& v) { v = pos_ < in_.size() ? in_[pos_++] : (ok_ = false, 0); }
    void u16(std::uint16_t& v) {
        std::uint8_t lo, hi;
        u8(lo);
        u8(hi);
        v = static_cast<std::uint16_t>(lo | (hi << 8));
    }
    void u32(std::uint32_t& v) {
        v = 0;
        for (int i = 0; i < 4; ++i) {
            std::uint8_t b;
            u8(b);
            v |= static_cast<std::uint32_t>(b) << (8 * i);
        }
    }
    void f32(float& v) {
        std::uint32_t bits;
        u32(bits);
        std::memcpy(&v, &bits, 4);
    }
    void boolean(bool& v) {
        std::uint8_t b;
        u8(b);
        if (b > 1) ok_ = false;
        v = b == 1;
    }
    template <typename E>
    void enumeration(E& v, std::uint8_t max_value) {
        std::uint8_t b;
        u8(b);
        if (b > max_value) ok_ = false;
        v = static_cast<E>(b);
    }
    /// Every byte read, none left over, nothing out of range.
    bool ok() const { return ok_ && pos_ == in_.size(); }

  private:
    std::span<const std::uint8_t> in_;
    std::size_t pos_ = 0;
    bool ok_ = true;
};

template <typename Io>
void fields(Io& io, Heartbeat& m) {
    io.enumeration(m.role, 1);
    io.enumeration(m.mode, 1);
    io.enumeration(m.state, 6);
    io.u32(m.uptime_ms);
}

template <typename Io>
void fields(Io& io, Telemetry& m) {
    io.u32(m.time_ms);
    io.f32(m.ultrasonic_m);
    io.f32(m.infrared_m);
    io.f32(m.infrared_voltage);
    for (float& g : m.gyro_rad_s) io.f32(g);
    io.f32(m.roll_rad);
    io.f32(m.pitch_rad);
    io.f32(m.yaw_rad);
    io.f32(m.gait_phase);
    io.u32(m.step_count);
    io.u16(m.battery_mv);
    io.u16(m.status_flags);
}

template <typename Io>
void fields(Io& io, Ack& m) {
    io.enumeration(m.acked_id, 255);  // the ids are not contiguous: valid() checks it
    io.u16(m.command_id);
    io.enumeration(m.result, 4);
}

template <typename Io>
void fields(Io& io, Command& m) {
    io.u16(m.command_id);
    io.enumeration(m.kind, 7);
    io.f32(m.speed_scale);
    io.f32(m.turn_rate_rad_s);
    io.f32(m.side_step_m);
    io.f32(m.stair_height_m);
    io.f32(m.stair_depth_m);
    io.u8(m.stair_count);
    io.f32(m.slope_deg);
}

template <typename Io>
void fields(Io& io, Verdict& m) {
    io.enumeration(m.cls, 3);
    io.boolean(m.climbable);
    io.f32(m.distance_m);
    io.f32(m.distance_sigma_m);
    io.f32(m.height_m);
    io.f32(m.stair_height_m);
    io.f32(m.stair_depth_m);
    io.u8(m.stair_count);
    io.f32(m.slope_deg);
}

template <typename Io>
void fields(Io& io, Mode& m) {
    io.u16(m.command_id);
    io.enumeration(m.mode, 1);
}

template <typename Io>
void fields(Io& io, EmergencyStop& m) {
    io.u16(m.command_id);
    io.boolean(m.release);
}

/// What a field's own range cannot say.
template <typename M>
bool valid(const M&) {
    return true;
}
bool valid(const Ack& m) {
    return is_acknowledged(m.acked_id);
}

template <typename M>
std::optional<Message> read(std::span<const std::uint8_t> payload) {
    Reader r(payload);
    M m;
    fields(r, m);
    if (!r.ok() || !valid(m)) return std::nullopt;
    return m;
}

}  // namespace

std::vector<std::uint8_t> encode_payload(const Message& message) {
    Writer w;
    // By value: fields() takes the message mutably so that one list serves both directions.
    std::visit([&w](auto m) { fields(w, m); }, message);
    return w.take();
}

std::optional<Message> decode_payload(std::uint8_t id, std::span<const std::uint8_t> payload) {
    auto size = payload_size(id);
    if (!size || payload.size() != *size) return std::nullopt;
    switch (static_cast<MessageId>(id)) {
        case MessageId::Heartbeat:
            return read<Heartbeat>(payload);
        case MessageId::Telemetry:
            return read<Telemetry>(payload);
        case MessageId::Ack:
            return read<Ack>(payload);
        case MessageId::Command:
            return read<Command>(payload);
        case MessageId::Verdict:
            return read<Verdict>(payload);
        case MessageId::Mode:
            return read<Mode>(payload);
        case MessageId::EmergencyStop:
            return read<EmergencyStop>(payload);
    }
    return std::nullopt;
}

}  // namespace ers::link
