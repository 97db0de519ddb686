// RobotService in-process (as the console runs it) on a real pty, with a host made of the core
// LinkSupervisor reading and writing the pty slave directly (no Qt).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "link/link_supervisor.hpp"
#include "robot_service.hpp"

namespace ers::robot_sim {
namespace {

using namespace ers::link;

struct RawHost {
    int fd = -1;
    LinkSupervisor sup{{.role = Role::Host}};
    int telemetry = 0;
    link::Telemetry last;
    std::vector<CommandOutcome> outcomes;

    explicit RawHost(const std::string& path) {
        fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
        if (fd >= 0) {
            termios tio{};
            ::tcgetattr(fd, &tio);
            ::cfmakeraw(&tio);
            ::tcsetattr(fd, TCSANOW, &tio);
        }
        sup.set_handlers({.on_message =
                              [this](const DecodedFrame& f) {
                                  if (auto* t = std::get_if<link::Telemetry>(&f.message)) {
                                      last = *t;
                                      ++telemetry;
                                  }
                              },
                          .on_outcome = [this](const CommandOutcome& o) { outcomes.push_back(o); }});
    }
    ~RawHost() {
        if (fd >= 0) ::close(fd);
    }
    void run_for(double seconds) {
        auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
        std::uint8_t buf[1024];
        while (std::chrono::steady_clock::now() < until) {
            pollfd p{fd, POLLIN, 0};
            ::poll(&p, 1, 10);
            ssize_t n;
            while ((n = ::read(fd, buf, sizeof buf)) > 0)
                sup.receive(std::span(buf, static_cast<std::size_t>(n)));
            sup.tick();
            auto out = sup.take_outgoing();
            if (!out.empty()) (void)!::write(fd, out.data(), out.size());
        }
    }
};

TEST(RobotService, RunsInProcessOverARealPty) {
    auto service = RobotService::create({.scenario = "open-floor", .seed = 3}, ChannelSpec{});
    ASSERT_TRUE(service.ok()) << service.error().what();
    const std::string path = (*service)->endpoint();
    ASSERT_EQ(path.rfind("/dev/pts/", 0), 0u) << path;
    (*service)->start();
    RawHost host(path);
    ASSERT_GE(host.fd, 0);
    host.run_for(1.0);
    EXPECT_EQ(host.sup.state(), LinkState::Up);
    EXPECT_GE(host.telemetry, 15);
    EXPECT_TRUE((*service)->status().host_link_up);
    EXPECT_TRUE((*service)->status().walking);  // open-floor walks once the host is heard

    host.sup.send_emergency_stop();
    host.run_for(0.3);
    ASSERT_EQ(host.outcomes.size(), 1u);
    EXPECT_EQ(host.outcomes[0].kind, CommandOutcome::Kind::Acked);
    auto s = (*service)->status();
    EXPECT_TRUE(s.emergency_stopped);
    EXPECT_FALSE(s.walking);
    EXPECT_EQ(s.emergency_stops, 1u);
    EXPECT_TRUE(host.last.status_flags & status::kEmergencyStop);
    (*service)->stop();
}

TEST(RobotService, FailSafeStopsTheRobotWhenTheHostFallsSilent) {
    auto service = RobotService::create({.scenario = "open-floor"}, ChannelSpec{});
    ASSERT_TRUE(service.ok());
    (*service)->start();
    {
        RawHost host((*service)->endpoint());
        host.run_for(0.8);
        ASSERT_TRUE((*service)->status().walking);
    }  // the host closes the port: no more heartbeats
    auto t0 = std::chrono::steady_clock::now();
    while ((*service)->status().walking && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(3)) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    double stopped_after = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_FALSE((*service)->status().walking);
    EXPECT_TRUE((*service)->status().fail_safe);
    EXPECT_LE(stopped_after, 1.0);
}

TEST(RobotService, ModeIsAcknowledgedAndVerdictsDriveTheAutonomousRobot) {
    auto service = RobotService::create({.scenario = "open-floor", .autonomous_hold_s = 0.1}, ChannelSpec{});
    ASSERT_TRUE(service.ok());
    (*service)->start();
    RawHost host((*service)->endpoint());
    host.run_for(0.8);
    ASSERT_TRUE((*service)->status().walking);
    // Autonomous (the default): a wall 0.3 m ahead makes the robot avoid it by itself.
    host.sup.send(Verdict{.cls = VerdictClass::Wall, .distance_m = 0.3f, .distance_sigma_m = 0.02f});
    host.run_for(0.2);
    EXPECT_EQ((*service)->status().verdicts, 1u);
    EXPECT_EQ((*service)->status().last_command, CommandKind::AvoidLeft);
    // Manual: acknowledged, reported in telemetry, and verdicts no longer move the robot.
    host.sup.send_mode(OperatingMode::Manual);
    host.run_for(0.3);
    ASSERT_EQ(host.outcomes.size(), 1u);
    EXPECT_EQ(host.outcomes[0].message, MessageId::Mode);
    EXPECT_EQ(host.outcomes[0].kind, CommandOutcome::Kind::Acked);
    EXPECT_EQ((*service)->status().mode, OperatingMode::Manual);
    EXPECT_TRUE(host.last.status_flags & status::kManualMode);
    host.sup.send_command({.kind = CommandKind::Walk});
    host.run_for(0.2);
    host.sup.send(Verdict{.cls = VerdictClass::Stairs,
                          .climbable = true,
                          .distance_m = 0.2f,
                          .stair_height_m = 0.05f,
                          .stair_depth_m = 0.2f,
                          .stair_count = 3});
    host.run_for(0.2);
    EXPECT_EQ((*service)->status().last_command, CommandKind::Walk);
    (*service)->stop();
}

TEST(RobotService, UnknownScenarioAndMissingDeviceAreClearErrors) {
    auto bad = RobotService::create({.scenario = "no-such-scenario"}, ChannelSpec{});
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().what().find("no-such-scenario"), std::string::npos);
    auto missing =
        RobotService::create({}, {.kind = ChannelSpec::Kind::Device, .device = "/dev/ttyERS_none"});
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error().where, "/dev/ttyERS_none");
}

}  // namespace
}  // namespace ers::robot_sim
