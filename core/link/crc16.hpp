#pragma once
// CRC-16/MCRF4XX (the X.25 polynomial 0x1021 reflected, initial 0xFFFF, no final xor), the checksum
// MAVLink uses. Every ERS frame ends with it (docs/protocol.md). Check value: "123456789" -> 0x6F91.
//   std::uint16_t crc = ers::link::crc16_mcrf4xx(bytes);

#include <cstdint>
#include <span>
#include <string_view>

namespace ers::link {

constexpr std::uint16_t kCrcInit = 0xFFFF;

/// Adds one byte to a running CRC (MAVLink's crc_accumulate).
constexpr std::uint16_t crc16_accumulate(std::uint8_t byte, std::uint16_t crc) {
    std::uint8_t tmp = static_cast<std::uint8_t>(byte ^ static_cast<std::uint8_t>(crc & 0xFF));
    tmp = static_cast<std::uint8_t>(tmp ^ static_cast<std::uint8_t>(tmp << 4));
    return static_cast<std::uint16_t>((crc >> 8) ^ (static_cast<std::uint16_t>(tmp) << 8) ^
                                      (static_cast<std::uint16_t>(tmp) << 3) ^ (tmp >> 4));
}

constexpr std::uint16_t crc16_mcrf4xx(std::span<const std::uint8_t> bytes, std::uint16_t crc = kCrcInit) {
    for (std::uint8_t b : bytes) crc = crc16_accumulate(b, crc);
    return crc;
}

constexpr std::uint16_t crc16_mcrf4xx(std::string_view text, std::uint16_t crc = kCrcInit) {
    for (char c : text) crc = crc16_accumulate(static_cast<std::uint8_t>(c), crc);
    return crc;
}

static_assert(crc16_mcrf4xx(std::string_view("123456789")) == 0x6F91, "CRC-16/MCRF4XX check value");

}  // namespace ers::link
