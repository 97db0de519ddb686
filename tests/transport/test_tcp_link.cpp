// RobotLink over TCP (QTcpSocket) against `ers-robot-sim --tcp 0` on 127.0.0.1: the same bytes as serial.
#include <gtest/gtest.h>

#include "qt_test_support.hpp"
#include "transport/robot_link.hpp"

namespace ers::transport {
namespace {

using namespace ers::link;

TEST(TcpLink, TelemetryFlowsAndCommandsAreAcknowledged) {
    QProcess robot;
    const QString endpoint = testing::start_robot_sim(robot, {"--tcp", "0", "--scenario", "wall-ahead"});
    ASSERT_TRUE(endpoint.startsWith("127.0.0.1:")) << endpoint.toStdString();
    const int port = endpoint.section(':', 1).toInt();
    RobotLink link;
    int telemetry = 0;
    std::vector<CommandOutcome> outcomes;
    QObject::connect(&link, &RobotLink::telemetryReceived,
                     [&](const ers::Telemetry&, const link::Telemetry&) { ++telemetry; });
    QObject::connect(&link, &RobotLink::commandOutcome,
                     [&](const CommandOutcome& o) { outcomes.push_back(o); });
    ASSERT_TRUE(link.connectTcp({.host = "127.0.0.1", .port = port}));
    ASSERT_TRUE(testing::wait_until([&] { return link.state() == LinkState::Up && telemetry > 5; }, 5000));
    auto id = link.sendCommand({.kind = CommandKind::Turn, .turn_rate_rad_s = 0.3f});
    ASSERT_TRUE(testing::wait_until([&] { return !outcomes.empty(); }, 2000));
    EXPECT_EQ(outcomes[0].command_id, id);
    EXPECT_EQ(outcomes[0].kind, CommandOutcome::Kind::Acked);
    EXPECT_EQ(link.counters().rx.crc_errors, 0u);
    link.disconnectLink();
    robot.terminate();
    robot.waitForFinished(3000);
}

TEST(TcpLink, ReconnectsWhenTheRobotComesBack) {
    QProcess robot;
    QString endpoint = testing::start_robot_sim(robot, {"--tcp", "0"});
    ASSERT_FALSE(endpoint.isEmpty());
    const int port = endpoint.section(':', 1).toInt();
    RobotLink link;
    ASSERT_TRUE(link.connectTcp({.host = "127.0.0.1", .port = port}));
    ASSERT_TRUE(testing::wait_until([&] { return link.state() == LinkState::Up; }, 5000));
    robot.kill();
    robot.waitForFinished(2000);
    ASSERT_TRUE(testing::wait_until([&] { return link.state() == LinkState::Lost; }, 3000));
    QProcess again;
    endpoint = testing::start_robot_sim(again, {"--tcp", QString::number(port)});
    ASSERT_EQ(endpoint, QString("127.0.0.1:%1").arg(port));
    EXPECT_TRUE(testing::wait_until([&] { return link.state() == LinkState::Up; }, 5000));
    link.disconnectLink();
    again.terminate();
    again.waitForFinished(3000);
}

}  // namespace
}  // namespace ers::transport
