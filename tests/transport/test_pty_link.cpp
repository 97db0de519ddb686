// The whole link through a REAL pseudo-terminal: RobotLink (QSerialPort on the pty slave, LinkSupervisor)
// against `ers-robot-sim --pty`. Telemetry flows, commands are executed and acknowledged, a killed robot
// is seen as link loss within 1 s, a restarted one reconnects, a silent host makes the robot stop.
#include <gtest/gtest.h>

#include <QTemporaryDir>
#include <csignal>

#include "qt_test_support.hpp"
#include "transport/robot_link.hpp"

namespace ers::transport {
namespace {

using namespace ers::link;
using testing::wait_until;

class PtyLink : public ::testing::Test {
  protected:
    void SetUp() override {
        testing::app();
        ASSERT_TRUE(dir_.isValid());
        link_path_ = dir_.filePath("robot-tty");
        start_robot();
        QObject::connect(&link_, &RobotLink::telemetryReceived,
                         [this](const ers::Telemetry& t, const link::Telemetry& wire) {
                             last_ = t;
                             last_flags_ = wire.status_flags;
                             ++telemetry_count_;
                         });
        QObject::connect(&link_, &RobotLink::commandOutcome,
                         [this](const CommandOutcome& o) { outcomes_.push_back(o); });
        QObject::connect(&link_, &RobotLink::linkStateChanged, [this](LinkState s) {
            states_.push_back(s);
            if (s == LinkState::Lost) lost_timer_ms_ = clock_.elapsed();
        });
        clock_.start();
        ASSERT_TRUE(link_.connectSerial({.device = link_path_, .baud = 115200}));
        ASSERT_TRUE(wait_until([&] { return link_.state() == LinkState::Up && telemetry_count_ > 3; }, 5000))
            << "no link to the robot simulator";
    }
    void TearDown() override {
        link_.disconnectLink();
        if (robot_.state() != QProcess::NotRunning) {
            robot_.terminate();
            robot_.waitForFinished(3000);
        }
    }
    void start_robot() {
        QString endpoint =
            testing::start_robot_sim(robot_, {"--pty", "--pty-link", link_path_, "--scenario", "open-floor",
                                              "--log", dir_.filePath("robot.jsonl")});
        ASSERT_TRUE(endpoint.startsWith("/dev/pts/")) << endpoint.toStdString();
    }
    bool wait_ack(quint16 id, int timeout_ms) {
        return wait_until(
            [&] {
                for (auto& o : outcomes_) {
                    if (o.command_id == id) return true;
                }
                return false;
            },
            timeout_ms);
    }
    CommandOutcome outcome(quint16 id) const {
        for (auto& o : outcomes_) {
            if (o.command_id == id) return o;
        }
        return {};
    }

    QTemporaryDir dir_;
    QString link_path_;
    QProcess robot_;
    QCoreApplication* app_ = testing::app();  // before link_: its timers need the application
    RobotLink link_;
    ers::Telemetry last_;
    std::uint16_t last_flags_ = 0;
    int telemetry_count_ = 0;
    std::vector<CommandOutcome> outcomes_;
    std::vector<LinkState> states_;
    QElapsedTimer clock_;
    qint64 lost_timer_ms_ = -1;
};

TEST_F(PtyLink, TelemetryFlowsAtTwentyHertzWithoutErrors) {
    const QString raw = dir_.filePath("host.rawlog");
    ASSERT_TRUE(link_.setRawLog(raw));
    std::vector<std::uint32_t> stamps;
    auto c1 = QObject::connect(
        &link_, &RobotLink::telemetryReceived,
        [&](const ers::Telemetry&, const link::Telemetry& w) { stamps.push_back(w.time_ms); });
    QElapsedTimer wall;
    wall.start();
    testing::spin(1500);
    QObject::disconnect(c1);
    ASSERT_GE(stamps.size(), 10u);
    // The robot samples every 50 ms (20 Hz) and none of its samples is lost on the way.
    for (std::size_t i = 1; i < stamps.size(); ++i)
        EXPECT_EQ(stamps[i] - stamps[i - 1], 50u) << "sample " << i;
    std::printf("telemetry: %zu samples in %.2f s of wall time\n", stamps.size(), wall.elapsed() / 1000.0);
    auto c = link_.counters();
    EXPECT_EQ(c.rx.crc_errors, 0u);
    EXPECT_EQ(c.rx.lost_frames, 0u);
    EXPECT_LT(c.heartbeat_age_s, 1.0);
    EXPECT_GT(c.rx_bytes_per_s, 0.0);
    std::printf("rx %.0f bytes/s, tx %.0f bytes/s\n", c.rx_bytes_per_s, c.tx_bytes_per_s);
    EXPECT_TRUE(last_flags_ & status::kHostLinkUp);
    // The raw byte log replays through the same decoder: the telemetry seen live, and our own heartbeats.
    link_.setRawLog({});
    auto rx = link::replay_raw_log(raw.toStdString(), link::Direction::Rx);
    ASSERT_TRUE(rx.ok()) << rx.error().what();
    std::size_t replayed_telemetry = 0;
    for (const auto& f : rx->frames) replayed_telemetry += std::holds_alternative<link::Telemetry>(f.message);
    EXPECT_GE(replayed_telemetry, stamps.size());
    EXPECT_EQ(rx->stats.crc_errors, 0u);
    auto tx = link::replay_raw_log(raw.toStdString(), link::Direction::Tx);
    ASSERT_TRUE(tx.ok());
    EXPECT_GE(tx->frames.size(), 7u);  // 1.5 s of 5 Hz heartbeats
}

TEST_F(PtyLink, CommandIsExecutedAndAcknowledged) {
    auto stop = link_.sendCommand({.kind = CommandKind::Stop});
    ASSERT_TRUE(wait_ack(stop, 2000));
    EXPECT_EQ(outcome(stop).kind, CommandOutcome::Kind::Acked);
    ASSERT_TRUE(wait_until([&] { return !last_.walking; }, 2000)) << "robot still walking after Stop";
    auto walk = link_.sendCommand({.kind = CommandKind::Walk, .speed_scale = 1.0f});
    ASSERT_TRUE(wait_ack(walk, 2000));
    EXPECT_EQ(outcome(walk).kind, CommandOutcome::Kind::Acked);
    EXPECT_LT(outcome(walk).round_trip_s, 0.5);
    ASSERT_TRUE(wait_until([&] { return last_.walking; }, 2000)) << "robot not walking after Walk";
    // An invalid command is refused with a Nack.
    auto bad =
        link_.sendCommand({.kind = CommandKind::ClimbStairs, .stair_height_m = -1.0f, .stair_count = 2});
    ASSERT_TRUE(wait_ack(bad, 2000));
    EXPECT_EQ(outcome(bad).kind, CommandOutcome::Kind::Nacked);
    EXPECT_EQ(outcome(bad).result, AckResult::RejectedInvalid);
}

TEST_F(PtyLink, EmergencyStopStopsAtOnceAndLatches) {
    auto walk = link_.sendCommand({.kind = CommandKind::Walk});
    ASSERT_TRUE(wait_ack(walk, 2000));
    ASSERT_TRUE(wait_until([&] { return last_.walking; }, 2000));
    auto e = link_.emergencyStop();
    ASSERT_TRUE(wait_ack(e, 1000));
    ASSERT_TRUE(wait_until([&] { return !last_.walking && (last_flags_ & status::kEmergencyStop); }, 500));
    auto refused = link_.sendCommand({.kind = CommandKind::Walk});
    ASSERT_TRUE(wait_ack(refused, 2000));
    EXPECT_EQ(outcome(refused).result, AckResult::RejectedEmergencyStop);
    auto release = link_.releaseEmergencyStop();
    ASSERT_TRUE(wait_ack(release, 2000));
    auto again = link_.sendCommand({.kind = CommandKind::Walk});
    ASSERT_TRUE(wait_ack(again, 2000));
    EXPECT_EQ(outcome(again).kind, CommandOutcome::Kind::Acked);
}

TEST_F(PtyLink, KilledRobotIsLinkLossWithinOneSecondAndRestartReconnects) {
    ASSERT_EQ(link_.state(), LinkState::Up);
    testing::LoopLatency latency;
    const qint64 killed_ms = clock_.elapsed();
    robot_.kill();  // SIGKILL: no goodbye
    ASSERT_TRUE(wait_until([&] { return link_.state() == LinkState::Lost; }, 4000));
    const double loss_after_s = (lost_timer_ms_ - killed_ms) / 1000.0;
    std::printf("link loss seen %.3f s after the kill (event loop late by up to %.3f s)\n", loss_after_s,
                latency.max_gap_s());
    EXPECT_LE(loss_after_s, 1.05 + latency.max_gap_s());
    EXPECT_GE(loss_after_s, 0.7);
    // Restart under the same symlink: the link comes back by itself.
    const int before = telemetry_count_;
    const qint64 restarted_ms = clock_.elapsed();
    start_robot();
    ASSERT_TRUE(
        wait_until([&] { return link_.state() == LinkState::Up && telemetry_count_ > before + 3; }, 8000))
        << "no reconnection after the robot restarted";
    std::printf("reconnected %.3f s after the restart\n", (clock_.elapsed() - restarted_ms) / 1000.0);
}

TEST_F(PtyLink, SilentHostMakesTheRobotStop) {
    auto walk = link_.sendCommand({.kind = CommandKind::Walk});
    ASSERT_TRUE(wait_ack(walk, 2000));
    ASSERT_TRUE(wait_until([&] { return last_.walking; }, 2000));
    testing::LoopLatency latency;
    const qint64 silenced_ms = clock_.elapsed();
    link_.setTransmitPaused(true);  // the host stops talking; it still listens
    ASSERT_TRUE(wait_until([&] { return !last_.walking && (last_flags_ & status::kFailSafe); }, 3000))
        << "robot kept walking without the host";
    const double stop_after_s = (clock_.elapsed() - silenced_ms) / 1000.0;
    std::printf("robot stopped %.3f s after the host fell silent (event loop late by up to %.3f s)\n",
                stop_after_s, latency.max_gap_s());
    EXPECT_LE(stop_after_s, 1.0 + latency.max_gap_s());
    link_.setTransmitPaused(false);
    ASSERT_TRUE(wait_until([&] { return !(last_flags_ & status::kFailSafe); }, 2000));
    EXPECT_FALSE(last_.walking);  // back, but it waits for a command
}

}  // namespace
}  // namespace ers::transport
