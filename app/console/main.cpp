// ers-console: the ERS operator console (issue 7). With a display: the window of the paper's Fig. 2 on the
// simulated robot (camera in process, robot over a real pseudo-terminal). Without one: the same session
// headless, with a summary on stdout. See docs/console.md.
#include <QApplication>
#include <QCoreApplication>
#include <cstdio>
#include <memory>

#include "console_options.h"
#include "console_runs.h"
#include "console_session.h"

int main(int argc, char** argv) {
    using namespace ers::console;
    const bool headless = no_display() || wants_headless(argc, argv);
    std::unique_ptr<QCoreApplication> app;
    if (headless)
        app = std::make_unique<QCoreApplication>(argc, argv);
    else
        app = std::make_unique<QApplication>(argc, argv);
    QCoreApplication::setOrganizationName("ERS");
    QCoreApplication::setApplicationName("ers-console");
    QCoreApplication::setApplicationVersion("0.1.0");

    ConsoleOptions options;
    options.headless = headless;
    if (int rc = parse_console_options(*app, options); rc >= 0) return rc;
    if (headless) {
        std::printf("ers-console: %s: running headless (no window), %s\n",
                    no_display() ? "no display (DISPLAY, WAYLAND_DISPLAY and QT_QPA_PLATFORM are unset)"
                                 : "--headless given",
                    options.bench_s > 0 ? "benchmark mode" : "summary after --frames frames");
        std::fflush(stdout);
    }

    ers::ui::ConsoleSession session;
    ers::ui::ControllerParams params;
    params.models_dir = options.models.toStdString();
    params.recognize_every = options.recognize_every;
    params.recognize_async = !options.recognize_sync;
    session.controller().setParams(params);
    return headless ? run_headless(session, options) : run_window(session, options);
}
