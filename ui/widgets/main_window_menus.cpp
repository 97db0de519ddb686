// MainWindow's menus and dialogs: sources (scenarios, video file, V4L2 camera, replay), the robot (simulated,
// serial, TCP), recording, screenshots, view (docks, reset to defaults) and About.
#include <QActionGroup>
#include <QApplication>
#include <QCheckBox>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QInputDialog>
#include <QKeySequence>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QScreen>
#include <QStandardPaths>

#include "camera_view.h"
#include "link_panel.h"
#include "main_window.h"
#include "recognition_panel.h"
#include "sim/scenario.hpp"
#include "tracking_panel.h"

namespace ers::ui {

void MainWindow::buildMenus() {
    // --- Source ---
    QMenu* source = menuBar()->addMenu(tr("&Source"));
    scenario_menu_ = source->addMenu(tr("Simulated robot &scenario"));
    auto* group = new QActionGroup(this);
    for (const auto& name : sim::builtin_scenarios()) {
        const QString n = QString::fromStdString(name);
        QAction* a = scenario_menu_->addAction(n, this, [this, n] { openScenario(n); });
        a->setCheckable(true);
        a->setChecked(n == scenario_);
        group->addAction(a);
    }
    source->addAction(tr("Open &video file..."), QKeySequence::Open, this, &MainWindow::openVideoDialog);
    source->addAction(tr("V4L2 &camera..."), this, &MainWindow::openCameraDialog);
    source->addAction(tr("&Replay a recording..."), this, &MainWindow::openReplayDialog);
    source->addSeparator();
    source->addAction(tr("S&top the source"), this, [this] {
        session_.controller().stop();
        log(tr("Source stopped"), false);
    });
    source->addSeparator();
    source->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

    // --- Robot ---
    QMenu* robot = menuBar()->addMenu(tr("&Robot"));
    robot->addAction(tr("Connect the &simulated robot (pty)"), this, [this] {
        LinkSettings s = link_panel_->settings();
        s.kind = LinkSettings::Kind::SimulatedRobot;
        s.scenario = scenario_;
        s.seed = seed_;
        link_panel_->setSettings(s);
        session_.link().open(s);
    });
    robot->addAction(tr("Serial &device..."), this, &MainWindow::openSerialDialog);
    robot->addAction(tr("&TCP robot..."), this, &MainWindow::openTcpDialog);
    robot->addAction(tr("&Disconnect"), this, [this] { session_.link().close(); });
    robot->addSeparator();
    robot
        ->addAction(tr("&Emergency stop"), QKeySequence(Qt::Key_Space), &session_,
                    &ConsoleSession::emergencyStop)
        ->setShortcutContext(Qt::WidgetShortcut);  // Space itself is caught by the event filter
    robot->addAction(tr("&Release emergency stop"), &session_, &ConsoleSession::releaseEmergencyStop);

    // --- Record ---
    QMenu* record = menuBar()->addMenu(tr("R&ecord"));
    record_action_ = record->addAction(tr("&Start recording"), QKeySequence(tr("Ctrl+R")), this,
                                       &MainWindow::toggleRecording);
    record->addAction(tr("Take a &screenshot..."), QKeySequence(tr("F12")), this,
                      &MainWindow::screenshotDialog);
    record->addAction(tr("Save the camera &frame with overlays..."), this, [this] {
        const QString path =
            QFileDialog::getSaveFileName(this, tr("Save frame"), "frame.png", tr("PNG (*.png)"));
        if (path.isEmpty()) return;
        const QImage img = view_->renderedFrame();
        if (img.isNull() || !img.save(path))
            log(tr("Cannot save the frame to %1").arg(path), true);
        else
            log(tr("Frame saved: %1").arg(path), false);
    });

    // --- View ---
    QMenu* view = menuBar()->addMenu(tr("&View"));
    for (auto* d : docks_) view->addAction(d->toggleViewAction());
    view->addSeparator();
    auto* t = view->addAction(tr("Toggle &tracking"), QKeySequence(tr("Ctrl+T")), this,
                              [this] { tracking_->trackingButton()->toggle(); });
    t->setShortcutContext(Qt::ApplicationShortcut);
    view->addAction(tr("Toggle r&ecognition"), QKeySequence(tr("Ctrl+E")), this,
                    [this] { recognition_->recognitionButton()->toggle(); });
    view->addAction(tr("Toggle show &distance"), QKeySequence(tr("Ctrl+D")), this,
                    [this] { tracking_->showDistanceBox()->toggle(); });
    view->addSeparator();
    view->addAction(tr("&Reset layout and settings to defaults"), this, &MainWindow::resetToDefaults);

    // --- Help ---
    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About ERS console"), this, &MainWindow::about);
    help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

void MainWindow::openScenario(const QString& scenario) {
    scenario_ = scenario;
    const bool sim_link = link_panel_->settings().kind == LinkSettings::Kind::SimulatedRobot;
    session_.openScenario(scenario, seed_, sim_link && link_panel_->autoConnect());
    for (auto* a : scenario_menu_->actions()) a->setChecked(a->text() == scenario);
}

void MainWindow::openVideoDialog() {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open video"), last_video_, tr("Videos (*.avi *.mp4 *.mkv *.mov *.webm);;All files (*)"));
    if (path.isEmpty()) return;
    last_video_ = path;
    session_.openSource(path);
}

void MainWindow::openCameraDialog() {
    bool ok = false;
    const int index =
        QInputDialog::getInt(this, tr("V4L2 camera"), tr("Camera index (/dev/videoN):"), 0, 0, 63, 1, &ok);
    if (ok) session_.openSource(QStringLiteral("cam:%1").arg(index));
}

void MainWindow::openReplayDialog() {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Replay a recording"), record_dir_);
    if (!dir.isEmpty()) session_.openRecording(dir);
}

void MainWindow::openSerialDialog() {
    const QStringList ports = RobotLink::availablePorts();
    bool ok = false;
    const QString port =
        QInputDialog::getItem(this, tr("Serial device"), tr("Port (8N1):"),
                              ports.isEmpty() ? QStringList{"/dev/rfcomm0"} : ports, 0, true, &ok);
    if (!ok || port.isEmpty()) return;
    LinkSettings s = link_panel_->settings();
    s.kind = LinkSettings::Kind::Serial;
    s.port = port;
    link_panel_->setSettings(s);
    session_.link().open(s);
}

void MainWindow::openTcpDialog() {
    bool ok = false;
    const QString text = QInputDialog::getText(this, tr("TCP robot"), tr("host:port"), QLineEdit::Normal,
                                               "127.0.0.1:5760", &ok);
    if (!ok) return;
    const int colon = text.lastIndexOf(':');
    LinkSettings s = link_panel_->settings();
    s.kind = LinkSettings::Kind::Tcp;
    s.host = colon > 0 ? text.left(colon) : text;
    s.tcp_port = colon > 0 ? text.mid(colon + 1).toInt() : 5760;
    if (s.tcp_port <= 0 || s.tcp_port > 65535) {
        log(tr("Bad TCP address: %1").arg(text), true);
        return;
    }
    link_panel_->setSettings(s);
    session_.link().open(s);
}

void MainWindow::toggleRecording() {
    auto& c = session_.controller();
    if (c.recording()) {
        c.stopRecording();
        record_action_->setText(tr("&Start recording"));
        return;
    }
    QString base = record_dir_;
    if (base.isEmpty()) base = QStandardPaths::writableLocation(QStandardPaths::MoviesLocation) + "/ers";
    const QString dir = base + "/rec-" + QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss");
    if (c.startRecording(dir)) record_action_->setText(tr("&Stop recording"));
}

bool MainWindow::saveScreenshot(const QString& path) {
    const QPixmap shot = grab();
    if (shot.isNull() || !shot.save(path)) {
        log(tr("Cannot save the screenshot to %1").arg(path), true);
        return false;
    }
    log(tr("Screenshot saved: %1").arg(path), false);
    return true;
}

void MainWindow::screenshotDialog() {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Screenshot"),
        "ers-console-" + QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss") + ".png",
        tr("PNG (*.png)"));
    if (!path.isEmpty()) saveScreenshot(path);
}

void MainWindow::about() {
    QMessageBox::about(
        this, tr("About ERS console"),
        tr("<h3>ERS console 0.1.0</h3>"
           "<p>The operator console of the Environment Recognition System for biped walking "
           "robots: moving-object tracking (modified optical flow), obstacle recognition "
           "(cascade ROI, PCA, hierarchical SVM), sensor fusion and the walking decision, over "
           "a framed, heartbeat-supervised serial link to the robot.</p>"
           "<p>Space: emergency stop. Ctrl+T / Ctrl+E: tracking / recognition. Ctrl+R: record. "
           "F12: screenshot.</p>"));
}

}  // namespace ers::ui
