// The streaming decoder: resync after garbage, nothing corrupt ever accepted, chunking never matters.
#include <gtest/gtest.h>

#include <random>

#include "link/frame_codec.hpp"
#include "link/frame_decoder.hpp"
#include "link_test_messages.hpp"

namespace ers::link {
namespace {

std::vector<std::uint8_t> stream_of(const std::vector<Message>& messages, std::uint8_t first_seq = 0) {
    std::vector<std::uint8_t> bytes;
    std::uint8_t seq = first_seq;
    for (const auto& m : messages) {
        auto f = encode_frame(m, seq++);
        bytes.insert(bytes.end(), f.begin(), f.end());
    }
    return bytes;
}

TEST(FrameDecoder, RandomBytesNeverProduceAFrame) {
    std::mt19937 rng(42);
    std::vector<std::uint8_t> noise(1 << 20);
    for (auto& b : noise) b = static_cast<std::uint8_t>(rng());
    FrameDecoder dec;
    std::size_t accepted = 0;
    for (std::size_t i = 0; i < noise.size(); i += 4096) {
        accepted += dec.feed(std::span(noise).subspan(i, 4096)).size();
    }
    EXPECT_EQ(accepted, 0u);
    EXPECT_EQ(dec.stats().bytes, noise.size());
}

TEST(FrameDecoder, RandomBytesWithStartBytesAndVersionNeverProduceAFrame) {
    // Harder noise: every 8th byte is a plausible header start (0xEB, length, version 1, known id).
    std::mt19937 rng(7);
    std::vector<std::uint8_t> noise;
    const std::uint8_t ids[] = {0, 1, 2, 16, 17, 18, 19};
    for (int i = 0; i < 200000; ++i) {
        std::uint8_t id = ids[rng() % 7];
        noise.insert(noise.end(),
                     {kStartByte, static_cast<std::uint8_t>(*payload_size(id)), kProtocolVersion, id});
        for (int k = 0; k < 4; ++k) noise.push_back(static_cast<std::uint8_t>(rng()));
    }
    FrameDecoder dec;
    EXPECT_EQ(dec.feed(noise).size(), 0u);
    EXPECT_GT(dec.stats().crc_errors, 100000u);
}

TEST(FrameDecoder, EverySingleBitFlipIsRejectedAndTheRestSurvive) {
    const auto messages = testing::every_message();
    const auto clean = stream_of(messages);
    // Byte ranges of each frame.
    std::vector<std::size_t> starts;
    std::size_t pos = 0;
    for (const auto& m : messages) {
        starts.push_back(pos);
        pos += encode_frame(m, 0).size();
    }
    starts.push_back(pos);
    for (std::size_t bit = 0; bit < clean.size() * 8; ++bit) {
        auto corrupt = clean;
        corrupt[bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
        std::size_t hit = 0;
        while (starts[hit + 1] <= bit / 8) ++hit;
        FrameDecoder dec;
        auto out = dec.feed(corrupt);
        // Nothing accepted that was not sent intact, and every untouched frame still arrives.
        ASSERT_EQ(out.size(), messages.size() - 1) << "bit " << bit;
        std::size_t k = 0;
        for (std::size_t i = 0; i < messages.size(); ++i) {
            if (i == hit) continue;
            ASSERT_EQ(out[k].message, messages[i]) << "bit " << bit << " frame " << i;
            ASSERT_EQ(out[k].sequence, i) << "bit " << bit;
            ++k;
        }
        const std::uint64_t gap = (hit == 0 || hit + 1 == messages.size()) ? 0u : 1u;  // ends show no gap
        EXPECT_EQ(dec.stats().lost_frames, gap) << "bit " << bit;
    }
}

TEST(FrameDecoder, ByteByByteEqualsOnePiece) {
    std::vector<Message> messages;
    for (int r = 0; r < 20; ++r) {
        for (const auto& m : testing::every_message()) messages.push_back(m);
    }
    auto bytes = stream_of(messages);
    // Garbage between frames too.
    std::mt19937 rng(3);
    std::vector<std::uint8_t> noisy;
    for (std::size_t i = 0; i < bytes.size(); ++i) {
        if (rng() % 50 == 0) noisy.push_back(kStartByte);
        if (rng() % 50 == 0) noisy.push_back(static_cast<std::uint8_t>(rng()));
        noisy.push_back(bytes[i]);
    }
    FrameDecoder whole, single, chunks;
    auto a = whole.feed(noisy);
    std::vector<DecodedFrame> b, c, tmp;
    for (std::uint8_t byte : noisy) {
        single.feed(std::span(&byte, 1), 0.0, tmp);
        b.insert(b.end(), tmp.begin(), tmp.end());
    }
    for (std::size_t i = 0; i < noisy.size();) {
        std::size_t n = std::min<std::size_t>(1 + rng() % 97, noisy.size() - i);
        chunks.feed(std::span(noisy).subspan(i, n), 0.0, tmp);
        c.insert(c.end(), tmp.begin(), tmp.end());
        i += n;
    }
    ASSERT_EQ(a.size(), b.size());
    ASSERT_EQ(a.size(), c.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].message, b[i].message);
        EXPECT_EQ(a[i].message, c[i].message);
        EXPECT_EQ(a[i].sequence, b[i].sequence);
    }
    EXPECT_EQ(whole.stats().crc_errors, single.stats().crc_errors);
    EXPECT_EQ(whole.stats().frames, single.stats().frames);
    // Inserted bytes inside a frame break it; most frames survive.
    EXPECT_GT(a.size(), messages.size() / 3);
}

TEST(FrameDecoder, ResynchronisesAfterGarbage) {
    std::vector<std::uint8_t> bytes = {0x00, 0xEB, 0xEB, 0x12, 0xFF, kStartByte, 7, kProtocolVersion};
    auto good = encode_frame(Heartbeat{}, 5);
    bytes.insert(bytes.end(), good.begin(), good.end());
    FrameDecoder dec;
    auto out = dec.feed(bytes);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].message, Message(Heartbeat{}));
}

TEST(FrameDecoder, TruncatedFrameDoesNotSwallowTheNext) {
    auto a = encode_frame(testing::every_message()[2], 0);  // telemetry
    auto b = encode_frame(Heartbeat{}, 1);
    std::vector<std::uint8_t> bytes(a.begin(), a.begin() + 20);  // lost the rest of a
    bytes.insert(bytes.end(), b.begin(), b.end());
    bytes.insert(bytes.end(), a.begin(), a.end());  // the decoder waits on a's length, then resyncs
    FrameDecoder dec;
    auto out = dec.feed(bytes);
    ASSERT_EQ(out.size(), 2u);
    EXPECT_EQ(out[0].message, Message(Heartbeat{}));
    EXPECT_EQ(dec.stats().crc_errors, 1u);
}

TEST(FrameDecoder, CountsUnknownIdsAndSkipsThemWhole) {
    std::vector<std::uint8_t> unknown = {kStartByte, 4,   kProtocolVersion, 99, 0, kStartByte, 1, 2, 3,
                                         0xAA,       0xBB};
    auto good = encode_frame(Heartbeat{}, 1);
    unknown.insert(unknown.end(), good.begin(), good.end());
    FrameDecoder dec;
    auto out = dec.feed(unknown);
    EXPECT_EQ(out.size(), 1u);
    EXPECT_EQ(dec.stats().unknown_ids, 1u);
    EXPECT_EQ(dec.stats().lost_frames, 0u);
}

TEST(FrameDecoder, CountsSequenceGapsWithWraparound) {
    std::vector<std::uint8_t> bytes;
    for (int seq : {253, 254, 255, 0, 3, 4}) {  // 1, 2 lost
        auto f = encode_frame(Heartbeat{}, static_cast<std::uint8_t>(seq));
        bytes.insert(bytes.end(), f.begin(), f.end());
    }
    FrameDecoder dec;
    EXPECT_EQ(dec.feed(bytes).size(), 6u);
    EXPECT_EQ(dec.stats().lost_frames, 2u);
    dec.reset();  // a reconnection: the next sequence is not a gap
    auto f = encode_frame(Heartbeat{}, 100);
    dec.feed(f);
    EXPECT_EQ(dec.stats().lost_frames, 2u);
}

TEST(FrameDecoder, MeasuresBytesPerSecondOverTheLastSecond) {
    FrameDecoder dec;
    auto f = encode_frame(Heartbeat{}, 0);                     // 14 bytes
    for (int i = 0; i < 20; ++i) dec.feed(f, 10.0 + i * 0.1);  // 2 s at 10 frames/s
    EXPECT_NEAR(dec.bytes_per_second(11.95), 10 * f.size(), 1e-9);
    EXPECT_EQ(dec.bytes_per_second(20.0), 0.0);
}

}  // namespace
}  // namespace ers::link
