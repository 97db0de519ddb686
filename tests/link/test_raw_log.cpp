// Raw byte log: what was written reads back byte for byte and replays through the decoder.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "link/frame_codec.hpp"
#include "link/raw_log.hpp"
#include "link_test_messages.hpp"

namespace ers::link {
namespace {

std::string temp_path(const char* name) {
    return ::testing::TempDir() + name;
}

TEST(RawLog, WritesAndReplaysBothDirections) {
    const std::string path = temp_path("ers_raw_log_test.rawlog");
    const auto messages = testing::every_message();
    {
        RawLogWriter log;
        ASSERT_TRUE(log.open(path).ok());
        FrameEncoder enc;
        double t = 0.0;
        for (const auto& m : messages) {
            auto f = enc.encode(m);
            // Split each frame in two chunks as a port might deliver it.
            log.write(t, Direction::Rx, std::span(f).first(3));
            log.write(t + 0.001, Direction::Rx, std::span(f).subspan(3));
            log.write(t, Direction::Tx, encode_frame(Heartbeat{}, 0));
            t += 0.05;
        }
    }
    auto rx = replay_raw_log(path, Direction::Rx);
    ASSERT_TRUE(rx.ok()) << rx.error().what();
    ASSERT_EQ(rx->frames.size(), messages.size());
    for (std::size_t i = 0; i < messages.size(); ++i) EXPECT_EQ(rx->frames[i].message, messages[i]);
    EXPECT_NEAR(rx->frame_times_s[1], 0.051, 1e-9);
    EXPECT_EQ(rx->stats.lost_frames, 0u);
    auto tx = replay_raw_log(path, Direction::Tx);
    ASSERT_TRUE(tx.ok());
    EXPECT_EQ(tx->frames.size(), messages.size());
    std::remove(path.c_str());
}

TEST(RawLog, LineFormatIsDocumented) {
    RawLogRecord r{12.5, Direction::Tx, {0xEB, 0x00, 0x0F}};
    EXPECT_EQ(format_raw_log_line(r), "12.500000 tx eb000f");
    auto back = parse_raw_log_line("12.500000 tx eb000f");
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(back->bytes, r.bytes);
    EXPECT_EQ(back->direction, Direction::Tx);
}

TEST(RawLog, BadLinesNameFileAndLine) {
    const std::string path = temp_path("ers_raw_log_bad.rawlog");
    {
        std::ofstream out(path);
        out << "# header\n0.1 rx eb00\n0.2 sideways eb\n";
    }
    auto r = read_raw_log(path);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().where.find(":3"), std::string::npos) << r.error().what();
    EXPECT_NE(r.error().message.find("sideways"), std::string::npos);
    EXPECT_FALSE(parse_raw_log_line("0.1 rx e").ok());
    EXPECT_FALSE(parse_raw_log_line("0.1 rx zz").ok());
    EXPECT_FALSE(parse_raw_log_line("x rx 00").ok());
    auto missing = read_raw_log("/nonexistent/dir/x.rawlog");
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error().where, "/nonexistent/dir/x.rawlog");
    std::remove(path.c_str());
}

}  // namespace
}  // namespace ers::link
