// Messages: every one survives encode -> frame -> decode unchanged; sizes and CRC seeds are as documented.
#include <gtest/gtest.h>

#include <set>

#include "link/crc16.hpp"
#include "link/frame_codec.hpp"
#include "link/frame_decoder.hpp"
#include "link_test_messages.hpp"

namespace ers::link {
namespace {

TEST(Crc16, McRf4xxCheckValue) {
    const std::uint8_t digits[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
    EXPECT_EQ(crc16_mcrf4xx(std::span<const std::uint8_t>(digits)), 0x6F91);
}

TEST(Messages, EveryMessageRoundTripsThroughAFrame) {
    std::uint8_t seq = 250;
    for (const Message& m : testing::every_message()) {
        auto frame = encode_frame(m, seq);
        ASSERT_LE(frame.size(), kMaxFrameSize);
        EXPECT_EQ(frame[0], kStartByte);
        EXPECT_EQ(frame[1], *payload_size(static_cast<std::uint8_t>(message_id(m))));
        EXPECT_EQ(frame[2], kProtocolVersion);
        EXPECT_EQ(frame[3], static_cast<std::uint8_t>(message_id(m)));
        EXPECT_EQ(frame[4], seq);
        FrameDecoder dec;
        auto out = dec.feed(frame);
        ASSERT_EQ(out.size(), 1u) << describe(m);
        EXPECT_EQ(out[0].sequence, seq);
        EXPECT_EQ(out[0].message, m) << describe(m) << " became " << describe(out[0].message);
        ++seq;
    }
}

TEST(Messages, PayloadSizesMatchEncoding) {
    for (const Message& m : testing::every_message()) {
        EXPECT_EQ(encode_payload(m).size(), *payload_size(static_cast<std::uint8_t>(message_id(m))));
    }
    EXPECT_FALSE(payload_size(3).has_value());
    EXPECT_FALSE(crc_extra(200).has_value());
}

TEST(Messages, CrcExtraSeedsDifferPerMessage) {
    std::set<std::uint8_t> extras;
    for (auto id : {MessageId::Heartbeat, MessageId::Telemetry, MessageId::Ack, MessageId::Command,
                    MessageId::Verdict, MessageId::Mode, MessageId::EmergencyStop}) {
        extras.insert(*crc_extra(static_cast<std::uint8_t>(id)));
    }
    EXPECT_EQ(extras.size(), 7u);
}

TEST(Messages, DocumentedCrcExtraValues) {
    // docs/protocol.md lists these; a changed field list must change the document too.
    EXPECT_EQ(*crc_extra(0), 0xB1);
    EXPECT_EQ(*crc_extra(1), 0x06);
    EXPECT_EQ(*crc_extra(2), 0x71);
    EXPECT_EQ(*crc_extra(16), 0xC9);
    EXPECT_EQ(*crc_extra(17), 0xE9);
    EXPECT_EQ(*crc_extra(18), 0xD8);
    EXPECT_EQ(*crc_extra(19), 0xCD);
}

TEST(Messages, TheDocumentedExampleFramesAreTheBytesOnTheWire) {
    // docs/protocol.md, "Examples": a peer written from the document alone must see these bytes.
    using Bytes = std::vector<std::uint8_t>;
    EXPECT_EQ(encode_frame(Heartbeat{Role::Robot, OperatingMode::Autonomous, RobotState::Walking, 1000}, 0),
              (Bytes{0xEB, 0x07, 0x01, 0x00, 0x00, 0x00, 0x00, 0x01, 0xE8, 0x03, 0x00, 0x00, 0x0A, 0xBC}));
    EXPECT_EQ(encode_frame(EmergencyStop{.command_id = 42, .release = false}, 7),
              (Bytes{0xEB, 0x03, 0x01, 0x13, 0x07, 0x2A, 0x00, 0x00, 0x8C, 0x59}));
    EXPECT_EQ(encode_frame(Ack{MessageId::EmergencyStop, 42, AckResult::Accepted}, 9),
              (Bytes{0xEB, 0x04, 0x01, 0x02, 0x09, 0x13, 0x2A, 0x00, 0x00, 0xF5, 0x7A}));
}

TEST(Messages, OutOfRangeEnumsAreRejected) {
    auto payload = encode_payload(Command{.command_id = 1, .kind = CommandKind::Walk});
    payload[2] = 8;  // kind past AvoidRight
    EXPECT_FALSE(decode_payload(16, payload).has_value());
    auto v = encode_payload(Verdict{});
    v[1] = 2;  // climbable must be 0 or 1
    EXPECT_FALSE(decode_payload(17, v).has_value());
    auto hb = encode_payload(Heartbeat{});
    EXPECT_FALSE(decode_payload(0, std::span(hb).first(6)).has_value());
}

TEST(Messages, TelemetryConversionKeepsTheSensors) {
    ers::Telemetry t;
    t.t = 1.5;
    t.ultrasonic_m = 0.75;
    t.infrared_m = 0.3;
    t.gyro_rad_s[2] = 0.25;
    t.gait_phase = 0.5;
    t.step_count = 12;
    t.battery_v = 7.2;
    t.walking = true;
    auto m = to_message(t, status::kManualMode);
    EXPECT_EQ(m.time_ms, 1500u);
    EXPECT_EQ(m.battery_mv, 7200);
    EXPECT_TRUE(m.status_flags & status::kWalking);
    EXPECT_TRUE(m.status_flags & status::kManualMode);
    auto back = from_message(m);
    EXPECT_DOUBLE_EQ(back.t, 1.5);
    EXPECT_FLOAT_EQ(static_cast<float>(back.ultrasonic_m), 0.75f);
    EXPECT_EQ(back.step_count, 12u);
    EXPECT_TRUE(back.walking);
    EXPECT_FALSE(back.blocked);
    EXPECT_FALSE(m.status_flags & status::kBlocked);
}

// A bump travels as status bit 7, beside the other flags, and comes back as Telemetry::blocked.
TEST(Messages, ABlockedRobotSaysSoInItsStatusFlags) {
    ers::Telemetry t;
    t.blocked = true;
    const auto m = to_message(t, status::kHostLinkUp);
    EXPECT_EQ(m.status_flags, status::kBlocked | status::kHostLinkUp);
    EXPECT_EQ(status::kBlocked, 0x80);
    const auto back = from_message(m);
    EXPECT_TRUE(back.blocked);
    EXPECT_FALSE(back.walking);
}

}  // namespace
}  // namespace ers::link
