// Link supervisor: heartbeats both ways, loss judged from heartbeats, commands acked / retried / timed out,
// duplicates answered once. Two supervisors wired back to back with a hand-driven clock.
#include <gtest/gtest.h>

#include <cmath>

#include "link/link_supervisor.hpp"

namespace ers::link {
namespace {

struct Pair {
    double now = 100.0;
    LinkSupervisor host{{.role = Role::Host}, [this] { return now; }};
    LinkSupervisor robot{{.role = Role::Robot}, [this] { return now; }};
    bool host_to_robot = true;  // wires; false = that direction is cut
    bool robot_to_host = true;

    // Advance time in 10 ms ticks, shuttling bytes both ways.
    void run(double seconds) {
        for (int i = 0; i < static_cast<int>(std::lround(seconds / 0.01)); ++i) {
            now += 0.01;
            host.tick();
            robot.tick();
            auto a = host.take_outgoing();
            auto b = robot.take_outgoing();
            if (host_to_robot) robot.receive(a);
            if (robot_to_host) host.receive(b);
        }
    }
};

TEST(LinkSupervisor, HeartbeatsAtFiveHertzBringTheLinkUp) {
    Pair p;
    std::vector<LinkState> states;
    p.host.set_handlers({.on_state = [&](LinkState s) { states.push_back(s); }});
    EXPECT_EQ(p.host.state(), LinkState::Waiting);
    p.run(2.0);
    EXPECT_EQ(p.host.state(), LinkState::Up);
    EXPECT_EQ(p.robot.state(), LinkState::Up);
    auto c = p.host.counters();
    EXPECT_NEAR(static_cast<double>(c.heartbeats_sent), 10.0, 1.0);
    EXPECT_NEAR(static_cast<double>(c.heartbeats_received), 10.0, 1.0);
    EXPECT_LT(c.heartbeat_age_s, 0.25);
    EXPECT_EQ(states, std::vector<LinkState>{LinkState::Up});
}

TEST(LinkSupervisor, LinkLostAfterOneSecondWithoutHeartbeatAndRecovers) {
    Pair p;
    p.run(1.0);
    p.robot_to_host = false;
    double lost_at = -1;
    const double cut = p.now;
    p.host.set_handlers({.on_state = [&](LinkState s) {
        if (s == LinkState::Lost) lost_at = p.now;
    }});
    p.run(2.0);
    ASSERT_GT(lost_at, 0);
    // The last heartbeat came at most 0.2 s before the cut; loss is declared 1 s after it.
    EXPECT_GE(lost_at - cut, 0.79);
    EXPECT_LE(lost_at - cut, 1.02);
    EXPECT_EQ(p.host.state(), LinkState::Lost);
    EXPECT_EQ(p.robot.state(), LinkState::Up);  // the robot still hears the host
    p.robot_to_host = true;
    p.run(0.3);
    EXPECT_EQ(p.host.state(), LinkState::Up);
    EXPECT_EQ(p.host.counters().link_losses, 1u);
}

TEST(LinkSupervisor, CommandIsDeliveredOnceAndAcknowledged) {
    Pair p;
    std::vector<Command> got;
    std::vector<CommandOutcome> outcomes;
    p.robot.set_handlers({.on_message = [&](const DecodedFrame& f) {
        if (auto* c = std::get_if<Command>(&f.message)) {
            got.push_back(*c);
            p.robot.acknowledge(MessageId::Command, c->command_id, AckResult::Accepted);
        }
    }});
    p.host.set_handlers({.on_outcome = [&](const CommandOutcome& o) { outcomes.push_back(o); }});
    p.run(0.5);
    auto id =
        p.host.send_command({.kind = CommandKind::ClimbStairs, .stair_height_m = 0.05f, .stair_count = 3});
    p.run(0.5);
    ASSERT_EQ(got.size(), 1u);
    EXPECT_EQ(got[0].command_id, id);
    EXPECT_EQ(got[0].stair_count, 3);
    ASSERT_EQ(outcomes.size(), 1u);
    EXPECT_EQ(outcomes[0].kind, CommandOutcome::Kind::Acked);
    EXPECT_EQ(outcomes[0].attempts, 1);
    EXPECT_EQ(p.host.pending_count(), 0u);
}

TEST(LinkSupervisor, LostAckIsRetriedAndTheRetryIsNotExecutedTwice) {
    Pair p;
    int executed = 0;
    std::vector<CommandOutcome> outcomes;
    p.robot.set_handlers({.on_message = [&](const DecodedFrame& f) {
        if (auto* c = std::get_if<Command>(&f.message)) {
            ++executed;
            p.robot.acknowledge(MessageId::Command, c->command_id, AckResult::Accepted);
        }
    }});
    p.host.set_handlers({.on_outcome = [&](const CommandOutcome& o) { outcomes.push_back(o); }});
    p.run(0.5);
    p.robot_to_host = false;  // the ack is lost
    p.host.send_command({.kind = CommandKind::Walk});
    p.run(0.15);
    p.robot_to_host = true;
    p.run(0.5);
    EXPECT_EQ(executed, 1);
    ASSERT_EQ(outcomes.size(), 1u);
    EXPECT_EQ(outcomes[0].kind, CommandOutcome::Kind::Acked);
    EXPECT_EQ(outcomes[0].attempts, 2);
    EXPECT_GE(p.robot.counters().duplicates, 1u);
}

TEST(LinkSupervisor, UnansweredCommandTimesOutAfterMaxAttempts) {
    Pair p;
    std::vector<CommandOutcome> outcomes;
    p.host.set_handlers({.on_outcome = [&](const CommandOutcome& o) { outcomes.push_back(o); }});
    p.host_to_robot = false;
    p.host.send_command({.kind = CommandKind::Stop});
    p.run(2.0);
    ASSERT_EQ(outcomes.size(), 1u);
    EXPECT_EQ(outcomes[0].kind, CommandOutcome::Kind::TimedOut);
    EXPECT_EQ(outcomes[0].attempts, 4);
    EXPECT_EQ(p.host.counters().retries, 3u);
}

TEST(LinkSupervisor, NackIsReported) {
    Pair p;
    std::vector<CommandOutcome> outcomes;
    p.robot.set_handlers({.on_message = [&](const DecodedFrame& f) {
        if (auto* m = std::get_if<Mode>(&f.message)) {
            p.robot.acknowledge(MessageId::Mode, m->command_id, AckResult::RejectedEmergencyStop);
        }
    }});
    p.host.set_handlers({.on_outcome = [&](const CommandOutcome& o) { outcomes.push_back(o); }});
    p.host.send_mode(OperatingMode::Manual);
    p.run(0.2);
    ASSERT_EQ(outcomes.size(), 1u);
    EXPECT_EQ(outcomes[0].kind, CommandOutcome::Kind::Nacked);
    EXPECT_EQ(outcomes[0].result, AckResult::RejectedEmergencyStop);
}

TEST(LinkSupervisor, EchoedOwnHeartbeatsDoNotCountAsAPeer) {
    double now = 0;
    LinkSupervisor host({.role = Role::Host}, [&] { return now; });
    for (int i = 0; i < 20; ++i) {
        now += 0.1;
        host.tick();
        host.receive(host.take_outgoing());  // a line that echoes everything back
    }
    EXPECT_EQ(host.state(), LinkState::Waiting);
    EXPECT_GT(host.counters().own_echoes, 5u);
}

TEST(LinkSupervisor, CountsBytesAndRates) {
    Pair p;
    p.run(3.0);
    auto c = p.host.counters();
    EXPECT_GT(c.bytes_sent, 0u);
    EXPECT_EQ(c.rx.crc_errors, 0u);
    EXPECT_EQ(c.rx.lost_frames, 0u);
    EXPECT_NEAR(c.rx_bytes_per_s, 5 * 14.0, 14.0);  // 5 heartbeats of 14 bytes
}

}  // namespace
}  // namespace ers::link
