#pragma once
// ers-console's command line: which source and robot to start with, and the headless / benchmark /
// screenshot modes. Parsed after the (GUI or core) application exists; errors are printed and exit 2.
//   ConsoleOptions o;  if (int rc = parse_console_options(app, o); rc >= 0) return rc;

#include <QCoreApplication>
#include <QString>

namespace ers::console {

struct ConsoleOptions {
    QString scenario;       // sim scenario (default: the remembered one, first run stairs-ahead)
    int seed = -1;          // -1: remembered
    QString source;         // another source spec (video path, cam:N, image sequence, sim:...)
    QString replay;         // a recording directory to replay
    bool no_robot = false;  // do not connect the simulated robot over a pty
    QString serial;         // connect to this serial device instead
    int baud = 115200;
    QString tcp;     // connect to host:port instead
    QString models;  // model bundle directory
    int recognize_every = 1;
    bool recognize_sync = false;  // --recognize-sync
    int frames = 300;             // headless: stop after this many shown frames
    double bench_s = 0.0;         // > 0: benchmark for this many seconds, print figures, quit
    QString bench_log;            // benchmark: CSV of frame, captured, shown, latency
    QString record;               // record into this directory from the start
    QString screenshot;           // window: save a screenshot here after `screenshot_after_s`, then quit
    double screenshot_after_s = 4.0;
    double quit_after_s = 0.0;  // window: quit after this long (0 = never)
    QString settings_file;      // an INI file instead of the user's settings (tests, clean runs)
    bool headless = false;      // forced by --headless or by the absence of a display
    bool reset_settings = false;
};

/// True when no display is reachable: no DISPLAY, no WAYLAND_DISPLAY and no QT_QPA_PLATFORM.
bool no_display();
/// True when argv holds --headless (checked before any application object exists).
bool wants_headless(int argc, char** argv);
/// Parses the arguments of `app`. Returns -1 to go on, 0 after --help/--version, 2 on an error.
int parse_console_options(QCoreApplication& app, ConsoleOptions& options);

}  // namespace ers::console
