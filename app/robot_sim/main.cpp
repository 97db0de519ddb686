// ers-robot-sim: plays the robot end of the link (robot_service.hpp) on a pty, a serial device or TCP.
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "robot_channel.hpp"
#include "robot_service.hpp"

namespace {

std::atomic<bool> g_stop{false};
void on_signal(int) {
    g_stop = true;
}

constexpr const char* kUsage =
    "usage: ers-robot-sim [--pty [--pty-link PATH] | --device PATH [--baud B] | --tcp PORT]\n"
    "                     [--scenario NAME] [--seed S] [--log FILE] [--raw-log FILE]\n"
    "                     [--failsafe SECONDS] [--no-wait] [--duration SECONDS] [--quiet]\n"
    "Plays the simulated biped robot at the far end of the ERS link (docs/protocol.md):\n"
    "  --pty            open a pseudo-terminal pair and print the device to connect to (default)\n"
    "  --pty-link PATH  also make PATH a symlink to it (stable name across restarts)\n"
    "  --device PATH    use an existing serial device, 8N1 at --baud (9600-921600, default 115200)\n"
    "  --tcp PORT       listen on 127.0.0.1:PORT (0 = any free port)\n"
    "  --scenario NAME  built-in scenario or scenario file (default open-floor)\n"
    "  --seed S         scenario seed (default 1)\n"
    "  --log FILE       JSON lines of every received message and event\n"
    "  --raw-log FILE   every raw byte in and out, timestamped\n"
    "  --failsafe S     stop walking after S seconds without a host heartbeat (default 0.6)\n"
    "  --no-wait        walk as scripted at once, without waiting for the host's first heartbeat\n"
    "  --duration S     exit after S seconds (default: until SIGINT/SIGTERM)\n"
    "  --quiet          do not print events and received commands on stderr\n";

int usage_error(const std::string& message) {
    std::cerr << "ers-robot-sim: " << message << "\n" << kUsage;
    return 2;
}

bool parse_number(const std::string& text, double& out) {
    char* end = nullptr;
    out = std::strtod(text.c_str(), &end);
    return end != text.c_str() && *end == '\0';
}

}  // namespace

int main(int argc, char** argv) {
    using ers::robot_sim::ChannelSpec;
    std::vector<std::string> args(argv + 1, argv + argc);
    ChannelSpec channel;
    ers::robot_sim::RobotServiceParams params;
    params.log_to_stderr = true;
    double duration_s = -1;
    int kinds = 0;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&](std::string& out) {
            if (i + 1 >= args.size()) return false;
            out = args[++i];
            return true;
        };
        std::string v;
        double number = 0;
        if (a == "-h" || a == "--help") {
            std::cout << kUsage;
            return 0;
        } else if (a == "--pty") {
            channel.kind = ChannelSpec::Kind::Pty;
            ++kinds;
        } else if (a == "--pty-link") {
            if (!value(channel.pty_link)) return usage_error("--pty-link needs a path");
        } else if (a == "--device") {
            if (!value(channel.device)) return usage_error("--device needs a path");
            channel.kind = ChannelSpec::Kind::Device;
            ++kinds;
        } else if (a == "--baud") {
            if (!value(v) || !parse_number(v, number)) return usage_error("--baud needs a number");
            channel.baud = static_cast<int>(number);
            if (!ers::robot_sim::is_supported_baud(channel.baud)) {
                return usage_error("--baud " + v +
                                   ": use 9600, 19200, 38400, 57600, 115200, 230400, 460800 or 921600");
            }
        } else if (a == "--tcp") {
            if (!value(v) || !parse_number(v, number) || number < 0 || number > 65535) {
                return usage_error("--tcp needs a port 0-65535");
            }
            channel.kind = ChannelSpec::Kind::Tcp;
            channel.tcp_port = static_cast<int>(number);
            ++kinds;
        } else if (a == "--scenario") {
            if (!value(params.scenario)) return usage_error("--scenario needs a name");
        } else if (a == "--seed") {
            if (!value(v) || !parse_number(v, number) || number < 0)
                return usage_error("--seed needs a number >= 0");
            params.seed = static_cast<std::uint64_t>(number);
        } else if (a == "--log") {
            if (!value(params.log_path)) return usage_error("--log needs a file");
        } else if (a == "--raw-log") {
            if (!value(params.raw_log_path)) return usage_error("--raw-log needs a file");
        } else if (a == "--failsafe") {
            if (!value(v) || !parse_number(v, number) || number <= 0)
                return usage_error("--failsafe needs seconds > 0");
            params.failsafe_timeout_s = number;
        } else if (a == "--quiet") {
            params.log_to_stderr = false;
        } else if (a == "--no-wait") {
            params.wait_for_host = false;
        } else if (a == "--duration") {
            if (!value(v) || !parse_number(v, number) || number <= 0)
                return usage_error("--duration needs seconds > 0");
            duration_s = number;
        } else {
            return usage_error("unknown option '" + a + "'");
        }
    }
    if (kinds > 1) return usage_error("choose one of --pty, --device, --tcp");

    auto service = ers::robot_sim::RobotService::create(params, channel);
    if (!service) {
        std::cerr << "ers-robot-sim: " << service.error().what() << "\n";
        return 2;
    }
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    std::signal(SIGPIPE, SIG_IGN);
    const char* kind = channel.kind == ChannelSpec::Kind::Pty      ? "pty"
                       : channel.kind == ChannelSpec::Kind::Device ? "device"
                                                                   : "tcp";
    std::cout << "ers-robot-sim: " << kind << " " << (*service)->endpoint() << std::endl;
    if (duration_s > 0) {
        std::thread timer([duration_s] {
            auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(duration_s);
            while (!g_stop && std::chrono::steady_clock::now() < until) {
                std::this_thread::sleep_for(std::chrono::milliseconds(20));
            }
            g_stop = true;
        });
        (*service)->run(g_stop);
        timer.join();
    } else {
        (*service)->run(g_stop);
    }
    auto s = (*service)->status();
    std::cerr << "ers-robot-sim: stopped after " << s.time_s << " s, " << s.commands_executed << " commands, "
              << s.telemetry_sent << " telemetry samples\n";
    return 0;
}
