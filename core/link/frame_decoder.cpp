#include "link/frame_decoder.hpp"

#include <algorithm>

namespace ers::link {

std::vector<DecodedFrame> FrameDecoder::feed(std::span<const std::uint8_t> bytes, double now_s) {
    std::vector<DecodedFrame> out;
    feed(bytes, now_s, out);
    return out;
}

void FrameDecoder::reset() {
    buffer_.clear();
    head_ = 0;
    have_sequence_ = false;
}

void FrameDecoder::note_sequence(std::uint8_t sequence) {
    if (have_sequence_) {
        auto gap = static_cast<std::uint8_t>(sequence - last_sequence_ - 1);
        stats_.lost_frames += gap;
    }
    have_sequence_ = true;
    last_sequence_ = sequence;
}

void FrameDecoder::trim_rate_window(double now_s) const {
    while (!rate_window_.empty() && rate_window_.front().first <= now_s - 1.0) {
        rate_window_bytes_ -= rate_window_.front().second;
        rate_window_.pop_front();
    }
}

double FrameDecoder::bytes_per_second(double now_s) const {
    trim_rate_window(now_s);
    return static_cast<double>(rate_window_bytes_);
}

std::size_t FrameDecoder::feed(std::span<const std::uint8_t> bytes, double now_s,
                               std::vector<DecodedFrame>& out) {
    out.clear();
    stats_.bytes += bytes.size();
    if (!bytes.empty()) {
        trim_rate_window(now_s);
        if (!rate_window_.empty() && rate_window_.back().first == now_s) {
            rate_window_.back().second += bytes.size();
        } else {
            rate_window_.emplace_back(now_s, bytes.size());
            if (rate_window_.size() > 4096) {  // bounded however often feed() is called
                rate_window_bytes_ -= rate_window_.front().second;
                rate_window_.pop_front();
            }
        }
        rate_window_bytes_ += bytes.size();
    }
    buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());

    while (head_ < buffer_.size()) {
        // Hunt for the start byte.
        auto begin = buffer_.begin() + static_cast<std::ptrdiff_t>(head_);
        auto start = std::find(begin, buffer_.end(), kStartByte);
        stats_.garbage_bytes += static_cast<std::size_t>(start - begin);
        head_ = static_cast<std::size_t>(start - buffer_.begin());
        if (head_ >= buffer_.size()) break;

        const std::size_t available = buffer_.size() - head_;
        const std::uint8_t* f = buffer_.data() + head_;
        // Check what of the header has arrived, one field at a time, so a bad field resyncs at once.
        if (available >= 3 && f[2] != kProtocolVersion) {
            ++stats_.garbage_bytes;
            ++head_;
            continue;
        }
        if (available >= 2 && f[1] > kMaxPayloadSize) {
            ++stats_.garbage_bytes;
            ++head_;
            continue;
        }
        if (available < kHeaderSize) break;
        const std::size_t length = f[1];
        const std::uint8_t id = f[3];
        auto expected = payload_size(id);
        if (expected && *expected != length) {
            ++stats_.length_errors;
            ++stats_.garbage_bytes;
            ++head_;
            continue;
        }
        const std::size_t total = kHeaderSize + length + kChecksumSize;
        if (available < total) break;
        if (!expected) {
            // Unknown id: its CRC cannot be checked (no CRC_EXTRA). It is taken for a frame, skipped whole
            // and counted, only when another frame header starts right where it ends; otherwise it is
            // garbage that happened to hold a start byte, and the hunt resumes one byte on (so a
            // truncated header never swallows the good frame after it).
            if (available < total + 3) break;
            if (f[total] == kStartByte && f[total + 2] == kProtocolVersion) {
                ++stats_.unknown_ids;
                head_ += total;
            } else {
                ++stats_.garbage_bytes;
                ++head_;
            }
            continue;
        }
        const std::uint16_t crc = frame_crc({f, kHeaderSize + length}, *crc_extra(id));
        const std::uint16_t got =
            static_cast<std::uint16_t>(f[kHeaderSize + length] | (f[kHeaderSize + length + 1] << 8));
        if (crc != got) {
            ++stats_.crc_errors;
            ++stats_.garbage_bytes;
            ++head_;
            continue;
        }
        auto message = decode_payload(id, {f + kHeaderSize, length});
        if (!message) {
            ++stats_.invalid_payloads;
            head_ += total;
            continue;
        }
        note_sequence(f[4]);
        ++stats_.frames;
        out.push_back({f[4], std::move(*message)});
        head_ += total;
    }
    // Compact: keep only the unconsumed tail (at most one partial frame).
    if (head_ > 0) {
        buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(head_));
        head_ = 0;
    }
    return out.size();
}

}  // namespace ers::link
