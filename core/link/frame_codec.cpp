#include "link/frame_codec.hpp"

#include "link/crc16.hpp"

namespace ers::link {

std::uint16_t frame_crc(std::span<const std::uint8_t> header_and_payload, std::uint8_t extra) {
    std::uint16_t crc = crc16_mcrf4xx(header_and_payload.subspan(1));
    return crc16_accumulate(extra, crc);
}

void FrameEncoder::encode_into(const Message& message, std::vector<std::uint8_t>& out) {
    auto frame = encode_frame(message, next_++);
    out.insert(out.end(), frame.begin(), frame.end());
}

std::vector<std::uint8_t> encode_frame(const Message& message, std::uint8_t sequence) {
    const std::uint8_t id = static_cast<std::uint8_t>(message_id(message));
    std::vector<std::uint8_t> payload = encode_payload(message);
    std::vector<std::uint8_t> frame;
    frame.reserve(kHeaderSize + payload.size() + kChecksumSize);
    frame.push_back(kStartByte);
    frame.push_back(static_cast<std::uint8_t>(payload.size()));
    frame.push_back(kProtocolVersion);
    frame.push_back(id);
    frame.push_back(sequence);
    frame.insert(frame.end(), payload.begin(), payload.end());
    std::uint16_t crc = frame_crc(frame, *crc_extra(id));
    frame.push_back(static_cast<std::uint8_t>(crc & 0xFF));
    frame.push_back(static_cast<std::uint8_t>(crc >> 8));
    return frame;
}

}  // namespace ers::link
