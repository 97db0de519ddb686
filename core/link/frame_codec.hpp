#pragma once
// Frames around the messages of messages.hpp, MAVLink v1 style (docs/protocol.md, section "Frame"):
//   [0] start 0xEB  [1] payload length  [2] protocol version  [3] message id  [4] sequence
//   [5 .. 5+len) payload (little-endian)  then CRC-16/MCRF4XX low byte, high byte
// The CRC covers bytes 1 .. 4+len and then the message's CRC_EXTRA seed byte.
//   FrameEncoder enc;  auto bytes = enc.encode(Heartbeat{});  port.write(bytes);

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "link/messages.hpp"

namespace ers::link {

constexpr std::uint8_t kStartByte = 0xEB;
constexpr std::uint8_t kProtocolVersion = 1;
constexpr std::size_t kHeaderSize = 5;    // start, length, version, id, sequence
constexpr std::size_t kChecksumSize = 2;  // CRC-16, little-endian
constexpr std::size_t kMaxPayloadSize = 64;
constexpr std::size_t kMaxFrameSize = kHeaderSize + kMaxPayloadSize + kChecksumSize;  // 71 bytes

/// The CRC of a frame whose first kHeaderSize + payload bytes are `frame` (start byte included, not
/// hashed), seeded with `extra`.
std::uint16_t frame_crc(std::span<const std::uint8_t> header_and_payload, std::uint8_t extra);

/// One complete frame for `message` with sequence number `sequence`.
std::vector<std::uint8_t> encode_frame(const Message& message, std::uint8_t sequence);

/// Numbers frames 0, 1, ..., 255, 0, ... so the receiver can count lost frames (sequence gaps).
/// Not thread-safe: one encoder per sending thread, or a lock around it.
class FrameEncoder {
  public:
    std::vector<std::uint8_t> encode(const Message& message) { return encode_frame(message, next_++); }
    /// Appends the frame to `out` (no allocation once `out` has capacity).
    void encode_into(const Message& message, std::vector<std::uint8_t>& out);
    std::uint8_t next_sequence() const { return next_; }

  private:
    std::uint8_t next_ = 0;
};

}  // namespace ers::link
