#pragma once
// What the console remembers between runs (issue 7: "layout and choices persist (QSettings) with a reset
// to defaults"): the operator's choices as a plain value struct with in-class defaults, loaded from and
// saved to QSettings. The window geometry and dock layout are stored beside it by MainWindow.
//   ConsoleSettings s = ConsoleSettings::load(settings);  ...;  s.save(settings);

#include <QByteArray>
#include <QSettings>
#include <QString>

#include "console_types.h"
#include "tracking/tracker.hpp"

namespace ers::ui {

struct ConsoleSettings {
    QString scenario = "stairs-ahead";  // the default simulated scenario
    std::uint64_t seed = 1;
    bool tracking = true;
    bool recognition = true;
    bool show_distance = true;
    tracking::Method method = tracking::Method::EgoMotion;
    int features = 300;
    LinkSettings link;  // robot link choice (kind, port, baud, TCP)
    bool auto_connect = true;
    QString last_video;       // last video file opened
    QString record_dir;       // where recordings go
    QByteArray geometry;      // QMainWindow::saveGeometry
    QByteArray window_state;  // QMainWindow::saveState (docks)

    static ConsoleSettings load(QSettings& settings);
    void save(QSettings& settings) const;
    /// Removes every stored key (the next load() gives the defaults).
    static void reset(QSettings& settings);
};

}  // namespace ers::ui
