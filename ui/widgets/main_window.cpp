#include "main_window.h"

#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QKeyEvent>
#include <QLabel>
#include <QStatusBar>
#include <QToolBar>
#include <cmath>

#include "camera_view.h"
#include "charts_panel.h"
#include "link_panel.h"
#include "log_panel.h"
#include "override_panel.h"
#include "recognition_panel.h"
#include "tracking_panel.h"

namespace ers::ui {

MainWindow::MainWindow(ConsoleSession& session, QSettings& settings, QWidget* parent)
    : QMainWindow(parent), session_(session), settings_(settings) {
    setObjectName("ErsConsoleMainWindow");
    setWindowTitle(tr("ERS console \u2014 Environment Recognition System"));
    setWindowIcon(QIcon(":/ers/icons/ers-console.svg"));
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks |
                   QMainWindow::AllowNestedDocks);
    buildPanels();
    buildMenus();
    wire();
    resize(1500, 940);
    default_state_ = saveState();
    applySettings(ConsoleSettings::load(settings_));
    qApp->installEventFilter(this);  // Space = emergency stop, whatever has the focus
}

MainWindow::~MainWindow() {
    qApp->removeEventFilter(this);
}

void MainWindow::buildPanels() {
    view_ = new CameraView(this);
    setCentralWidget(view_);
    tracking_ = new TrackingPanel(this);
    recognition_ = new RecognitionPanel(this);
    link_panel_ = new LinkPanel(this);
    link_panel_->setPorts(RobotLink::availablePorts());
    override_ = new OverridePanel(this);
    charts_ = new ChartsPanel(this);
    log_ = new LogPanel(this);

    auto dock = [this](QWidget* w, const QString& title, const QString& name, Qt::DockWidgetArea area) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(name);
        d->setWidget(w);
        addDockWidget(area, d);
        docks_ << d;
        return d;
    };
    dock(tracking_, tr("Tracking"), "dockTracking", Qt::LeftDockWidgetArea);
    dock(override_, tr("Manual override"), "dockOverride", Qt::LeftDockWidgetArea);
    dock(recognition_, tr("Obstacle Recognition"), "dockRecognition", Qt::RightDockWidgetArea);
    dock(link_panel_, tr("Robot link"), "dockLink", Qt::RightDockWidgetArea);
    auto* charts = dock(charts_, tr("Charts"), "dockCharts", Qt::BottomDockWidgetArea);
    auto* logd = dock(log_, tr("Log"), "dockLog", Qt::BottomDockWidgetArea);
    splitDockWidget(charts, logd, Qt::Horizontal);
    resizeDocks({charts, logd}, {1000, 450}, Qt::Horizontal);
    resizeDocks({charts}, {230}, Qt::Vertical);

    // The emergency stop: a tool bar that cannot be moved, closed or hidden from the context menu.
    auto* bar = new QToolBar(tr("Emergency stop"), this);
    bar->setObjectName("toolbarEmergency");
    bar->setMovable(false);
    bar->setFloatable(false);
    bar->toggleViewAction()->setEnabled(false);
    bar->setContextMenuPolicy(Qt::PreventContextMenu);
    estop_ = new EmergencyStopButton(bar);
    bar->addWidget(estop_);
    addToolBar(Qt::TopToolBarArea, bar);

    status_source_ = new QLabel(this);
    status_fps_ = new QLabel(this);
    status_ms_ = new QLabel(this);
    status_dropped_ = new QLabel(this);
    status_link_ = new QLabel(tr("link: closed"), this);
    status_link_->setObjectName("statusLink");
    status_rec_ = new QLabel(this);
    statusBar()->addWidget(status_source_, 1);
    for (auto* l : {status_rec_, status_fps_, status_ms_, status_dropped_, status_link_})
        statusBar()->addPermanentWidget(l);
}

void MainWindow::wire() {
    auto& c = session_.controller();
    auto& link = session_.link();
    connect(&c, &ConsoleController::frameReady, this, &MainWindow::onFrame);
    connect(&session_, &ConsoleSession::message, this, &MainWindow::log);
    connect(&c, &ConsoleController::statsChanged, this, [this](const RunStats& s) {
        status_fps_->setText(tr("%1 fps").arg(s.fps, 0, 'f', 1));
        status_ms_->setText(tr("%1 ms/frame").arg(s.ms_per_frame, 0, 'f', 1));
        status_dropped_->setText(tr("dropped %1").arg(s.dropped));
        status_rec_->setText(session_.controller().recording() ? tr("\u25cf REC") : QString());
        status_rec_->setStyleSheet("color:#d32f2f;font-weight:bold");
    });
    connect(&c, &ConsoleController::sourceOpened, this, [this](const QString& spec) {
        status_source_->setText(spec);
        charts_->clear();
        const bool available = session_.controller().recognitionAvailable();
        recognition_->setAvailable(available, session_.controller().recognitionError());
    });
    connect(&c, &ConsoleController::sourceEnded, this,
            [this](const QString& spec) { view_->showMessage(tr("%1 ended").arg(spec)); });
    connect(&c, &ConsoleController::message, this, [this](const QString& text, bool error) {
        if (error && !session_.controller().running()) view_->showMessage(text);
    });

    connect(tracking_, &TrackingPanel::trackingToggled, &c, &ConsoleController::setTrackingEnabled);
    connect(tracking_, &TrackingPanel::trackingToggled, this, &MainWindow::updateOverlays);
    connect(tracking_, &TrackingPanel::showDistanceToggled, this, &MainWindow::updateOverlays);
    connect(tracking_, &TrackingPanel::trackerChanged, &c, &ConsoleController::setTracker);
    connect(recognition_, &RecognitionPanel::recognitionToggled, &c,
            &ConsoleController::setRecognitionEnabled);
    connect(recognition_, &RecognitionPanel::recognitionToggled, this, &MainWindow::updateOverlays);

    connect(link_panel_, &LinkPanel::connectRequested, &link, &RobotLink::open);
    connect(link_panel_, &LinkPanel::disconnectRequested, &link, &RobotLink::close);
    connect(link_panel_, &LinkPanel::refreshRequested, this,
            [this] { link_panel_->setPorts(RobotLink::availablePorts()); });
    connect(link_panel_, &LinkPanel::autoConnectToggled, &link, &RobotLink::setAutoReconnect);
    connect(&link, &RobotLink::statusChanged, link_panel_, &LinkPanel::showStatus);
    connect(&link, &RobotLink::statusChanged, this, [this](const LinkStatus& s) {
        status_link_->setText(tr("link: %1").arg(s.state));
        const char* colour = s.state == "up" ? "#2e7d32" : s.state == "lost" ? "#d32f2f" : "#f57c00";
        status_link_->setStyleSheet(QStringLiteral("color:%1;font-weight:bold").arg(colour));
    });
    connect(&link, &RobotLink::telemetryReceived, link_panel_, &LinkPanel::showTelemetry);
    connect(&link, &RobotLink::telemetryReceived, charts_, [this](const Telemetry& t) {
        if (!session_.controller().sourceIsSimulation()) charts_->addTelemetry(t);
    });

    connect(override_, &OverridePanel::manualModeToggled, &session_, &ConsoleSession::setManual);
    connect(override_, &OverridePanel::manualActionRequested, &session_, &ConsoleSession::manualAction);
    connect(override_, &OverridePanel::forcedClassChanged, &session_, &ConsoleSession::forceClass);
    connect(estop_, &EmergencyStopButton::emergencyStopRequested, &session_, &ConsoleSession::emergencyStop);
    connect(estop_, &EmergencyStopButton::releaseRequested, &session_, &ConsoleSession::releaseEmergencyStop);
    connect(&session_, &ConsoleSession::emergencyStopChanged, estop_, &EmergencyStopButton::setLatched);
}

void MainWindow::start() {
    const auto s = currentSettings();
    if (s.auto_connect && s.link.kind != LinkSettings::Kind::SimulatedRobot) {
        session_.openScenario(scenario_, seed_, /*connect_robot=*/false);
        session_.link().open(s.link);
    } else {
        session_.openScenario(scenario_, seed_, /*connect_robot=*/s.auto_connect);
    }
}

void MainWindow::onFrame(const pipeline::FrameResult& r) {
    view_->showResult(r);
    tracking_->showResult(r);
    recognition_->showResult(r);
    charts_->addFrame(r);
}

void MainWindow::updateOverlays() {
    OverlayOptions o;
    o.flow = tracking_->tracking();
    o.objects = tracking_->tracking();
    o.roi = recognition_->recognition();
    o.distance = tracking_->showDistance();
    view_->setOverlays(o);
}

void MainWindow::log(const QString& text, bool error) {
    log_->append(text, error);
    if (error) statusBar()->showMessage(text, 8000);
}

ConsoleSettings MainWindow::currentSettings() const {
    ConsoleSettings s;
    s.scenario = scenario_;
    s.seed = seed_;
    s.tracking = tracking_->tracking();
    s.recognition = recognition_->recognition();
    s.show_distance = tracking_->showDistance();
    s.method = tracking_->method();
    s.features = tracking_->features();
    s.link = link_panel_->settings();
    s.auto_connect = link_panel_->autoConnect();
    s.last_video = last_video_;
    s.record_dir = record_dir_;
    return s;
}

void MainWindow::applySettings(const ConsoleSettings& s) {
    scenario_ = s.scenario;
    seed_ = s.seed;
    last_video_ = s.last_video;
    record_dir_ = s.record_dir;
    tracking_->setTracking(s.tracking);
    tracking_->setShowDistance(s.show_distance);
    tracking_->setMethod(s.method);
    tracking_->setFeatures(s.features);
    recognition_->setRecognition(s.recognition);
    link_panel_->setSettings(s.link);
    link_panel_->setAutoConnect(s.auto_connect);
    session_.link().setAutoReconnect(s.auto_connect);
    auto& c = session_.controller();
    c.setTrackingEnabled(s.tracking);
    c.setRecognitionEnabled(s.recognition);
    c.setTracker(s.method, s.features);
    if (!s.geometry.isEmpty()) restoreGeometry(s.geometry);
    if (!s.window_state.isEmpty()) restoreState(s.window_state);
    updateOverlays();
}

void MainWindow::saveSettings() {
    ConsoleSettings s = currentSettings();
    s.geometry = saveGeometry();
    s.window_state = saveState();
    s.save(settings_);
}

void MainWindow::resetToDefaults() {
    ConsoleSettings::reset(settings_);
    ConsoleSettings d;
    d.geometry.clear();
    d.window_state = default_state_;
    applySettings(d);
    for (auto* dock : docks_) dock->show();
    log(tr("Settings and layout reset to defaults"), false);
}

void MainWindow::closeEvent(QCloseEvent* event) {
    saveSettings();
    session_.controller().stopRecording();
    session_.controller().stop();
    session_.link().close();
    event->accept();
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() == QEvent::KeyPress || event->type() == QEvent::ShortcutOverride) {
        auto* k = static_cast<QKeyEvent*>(event);
        if (k->key() == Qt::Key_Space && k->modifiers() == Qt::NoModifier && isActiveWindow()) {
            if (event->type() == QEvent::KeyPress && !k->isAutoRepeat()) session_.emergencyStop();
            event->accept();
            return true;
        }
    }
    return QMainWindow::eventFilter(watched, event);
}

}  // namespace ers::ui
