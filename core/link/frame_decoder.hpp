#pragma once
// Streaming frame decoder: bytes in whatever pieces the port delivers, complete checked messages out.
// It hunts for the start byte, checks version, length and CRC-16/MCRF4XX with the message's CRC_EXTRA,
// resynchronises one byte after the start of anything that fails, and counts what went wrong
// (docs/protocol.md, section "Receiving").
//   FrameDecoder dec;
//   for (auto& f : dec.feed(bytes, now_s)) handle(f.message);

#include <cstddef>
#include <cstdint>
#include <deque>
#include <span>
#include <utility>
#include <vector>

#include "link/frame_codec.hpp"
#include "link/messages.hpp"

namespace ers::link {

struct DecodedFrame {
    std::uint8_t sequence = 0;
    Message message;
};

/// Counters since construction (reset() keeps them).
struct DecoderStats {
    std::uint64_t bytes = 0;             // every byte fed
    std::uint64_t frames = 0;            // frames accepted (CRC good, known id, valid payload)
    std::uint64_t crc_errors = 0;        // well-formed header, CRC mismatch
    std::uint64_t length_errors = 0;     // known id with the wrong payload length
    std::uint64_t invalid_payloads = 0;  // CRC good but a field out of range (an enum, a bool)
    std::uint64_t unknown_ids = 0;       // frames with an id this build does not know, skipped whole
    std::uint64_t lost_frames = 0;       // sequence gaps: frames the peer sent that never arrived intact
    std::uint64_t garbage_bytes = 0;     // bytes discarded while hunting for a frame
};

/// Not thread-safe: feed it from one thread (the one reading the port).
class FrameDecoder {
  public:
    /// Decodes what `bytes` completes. `now_s` (any monotonic clock, seconds) only feeds the byte rate.
    std::vector<DecodedFrame> feed(std::span<const std::uint8_t> bytes, double now_s = 0.0);
    /// Same, one frame at a time into `out` (cleared first); returns out.size().
    std::size_t feed(std::span<const std::uint8_t> bytes, double now_s, std::vector<DecodedFrame>& out);

    /// Drops a partial frame and forgets the last sequence number (after a reconnection). Counters stay.
    void reset();

    const DecoderStats& stats() const { return stats_; }
    /// Bytes fed during the second before `now_s` (same clock as feed()).
    double bytes_per_second(double now_s) const;

  private:
    void note_sequence(std::uint8_t sequence);
    void trim_rate_window(double now_s) const;

    std::vector<std::uint8_t> buffer_;  // unconsumed bytes from buffer_[head_]
    std::size_t head_ = 0;
    bool have_sequence_ = false;
    std::uint8_t last_sequence_ = 0;
    DecoderStats stats_;
    mutable std::deque<std::pair<double, std::size_t>> rate_window_;  // (time, bytes) of recent feeds
    mutable std::size_t rate_window_bytes_ = 0;
};

}  // namespace ers::link
