#include "console_options.h"

#include <QCommandLineParser>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace ers::console {

bool no_display() {
    auto set = [](const char* name) {
        const char* v = std::getenv(name);
        return v != nullptr && *v != '\0';
    };
    return !set("DISPLAY") && !set("WAYLAND_DISPLAY") && !set("QT_QPA_PLATFORM");
}

bool wants_headless(int argc, char** argv) {
    for (int i = 1; i < argc; ++i)
        if (std::strcmp(argv[i], "--headless") == 0) return true;
    return false;
}

int parse_console_options(QCoreApplication& app, ConsoleOptions& o) {
    QCommandLineParser p;
    p.setApplicationDescription(
        "ERS operator console: the camera with tracking and recognition overlays, the robot link, manual "
        "override and emergency stop, charts, recording and replay. Without a display it runs headless.");
    p.addHelpOption();
    p.addVersionOption();
    const QCommandLineOption scenario("scenario",
                                      "simulated robot scenario (open-floor, people-crossing, "
                                      "wall-ahead, stairs-ahead, slope-ahead, ...)",
                                      "NAME");
    const QCommandLineOption seed("seed", "scenario seed", "S");
    const QCommandLineOption source("source", "another source: a video file, cam:N, frames/%06d.png, sim:...",
                                    "SPEC");
    const QCommandLineOption replay("replay", "replay a recording directory", "DIR");
    const QCommandLineOption no_robot("no-robot",
                                      "do not connect the simulated robot over a pseudo-terminal");
    const QCommandLineOption serial("serial", "connect to the robot on this serial device", "DEVICE");
    const QCommandLineOption baud("baud", "serial baud rate (9600-921600)", "B", "115200");
    const QCommandLineOption tcp("tcp", "connect to a TCP robot", "HOST:PORT");
    const QCommandLineOption models("models", "obstacle model bundle directory", "DIR");
    const QCommandLineOption every("recognize-every", "run the recogniser on every k-th frame", "K", "1");
    const QCommandLineOption sync_rec(
        "recognize-sync", "run the recogniser inside each frame's step (default: its own thread)");
    const QCommandLineOption frames("frames", "headless: frames to show before the summary", "N", "300");
    const QCommandLineOption bench("bench",
                                   "benchmark for SECONDS: fps, dropped frames, frame-to-overlay "
                                   "latency median/p90/max",
                                   "SECONDS");
    const QCommandLineOption bench_log("bench-log", "benchmark: write per-frame timestamps (CSV)", "FILE");
    const QCommandLineOption record("record", "record from the start into DIR", "DIR");
    const QCommandLineOption shot("screenshot", "save a window screenshot to FILE and quit", "FILE");
    const QCommandLineOption shot_after("screenshot-after", "seconds before the screenshot", "SECONDS", "4");
    const QCommandLineOption quit_after("quit-after", "quit after SECONDS", "SECONDS");
    const QCommandLineOption settings("settings", "use this INI file for settings", "FILE");
    const QCommandLineOption reset("reset-settings", "start from the default settings and layout");
    const QCommandLineOption headless("headless", "no window even when a display is there");
    p.addOptions({scenario, seed,   source,     replay,     no_robot, serial, baud,
                  tcp,      models, every,      sync_rec,   frames,   bench,  bench_log,
                  record,   shot,   shot_after, quit_after, settings, reset,  headless});
    if (!p.parse(app.arguments())) {
        std::fprintf(stderr, "ers-console: %s\n", qPrintable(p.errorText()));
        return 2;
    }
    if (p.isSet("help")) {
        std::printf("%s", qPrintable(p.helpText()));
        return 0;
    }
    if (p.isSet("version")) {
        std::printf("ers-console %s\n", qPrintable(app.applicationVersion()));
        return 0;
    }
    bool ok = true;
    auto number = [&](const QCommandLineOption& opt, double lo, double hi) {
        bool good = false;
        const double v = p.value(opt).toDouble(&good);
        if (!good || v < lo || v > hi) {
            std::fprintf(stderr, "ers-console: --%s: '%s' is not a number in [%g, %g]\n",
                         qPrintable(opt.names().front()), qPrintable(p.value(opt)), lo, hi);
            ok = false;
        }
        return v;
    };
    o.scenario = p.value(scenario);
    if (p.isSet(seed)) o.seed = static_cast<int>(number(seed, 0, 1e9));
    o.source = p.value(source);
    o.replay = p.value(replay);
    o.no_robot = p.isSet(no_robot);
    o.serial = p.value(serial);
    o.baud = static_cast<int>(number(baud, 9600, 921600));
    o.tcp = p.value(tcp);
    o.models = p.value(models);
    o.recognize_every = static_cast<int>(number(every, 1, 1000));
    o.recognize_sync = p.isSet(sync_rec);
    o.frames = static_cast<int>(number(frames, 1, 1e9));
    if (p.isSet(bench)) o.bench_s = number(bench, 0.5, 86400);
    o.bench_log = p.value(bench_log);
    o.record = p.value(record);
    o.screenshot = p.value(shot);
    o.screenshot_after_s = number(shot_after, 0, 3600);
    if (p.isSet(quit_after)) o.quit_after_s = number(quit_after, 0.1, 86400);
    o.settings_file = p.value(settings);
    o.reset_settings = p.isSet(reset);
    o.headless = p.isSet(headless) || o.headless;
    if (!p.positionalArguments().isEmpty()) {
        std::fprintf(stderr, "ers-console: unexpected argument '%s' (use --source SPEC)\n",
                     qPrintable(p.positionalArguments().front()));
        ok = false;
    }
    return ok ? -1 : 2;
}

}  // namespace ers::console
