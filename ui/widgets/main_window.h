#pragma once
// The operator console's window (issue 7; the paper's Fig. 2): the camera view in the centre, the Tracking,
// Obstacle Recognition, Robot link, Manual override, Charts and Log panels as dock widgets, the emergency
// stop always visible in the tool bar (Space), a status bar (fps, ms per frame, dropped frames, link state),
// menus for sources, the robot, recording, screenshots and About. It only wires: the ConsoleSession runs
// the pipeline and the link; the panels show and ask. Layout and choices persist in QSettings.
//   ConsoleSession session;  MainWindow w(session, settings);  w.show();  w.start();

#include <QMainWindow>
#include <memory>

#include "console_session.h"
#include "console_settings.h"

class QAction;
class QDockWidget;
class QLabel;
class QMenu;
class QSettings;

namespace ers::ui {

class CameraView;
class ChartsPanel;
class EmergencyStopButton;
class LinkPanel;
class LogPanel;
class OverridePanel;
class RecognitionPanel;
class TrackingPanel;

class MainWindow : public QMainWindow {
    Q_OBJECT
  public:
    /// `settings` outlives the window (QSettings of the application, or a test file).
    MainWindow(ConsoleSession& session, QSettings& settings, QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Opens the default source: the remembered scenario with the simulated robot over a pty (or the
    /// remembered link when auto-connect is on and it is not the simulated robot).
    void start();

    /// The current choices of the panels (what closeEvent saves).
    ConsoleSettings currentSettings() const;
    void applySettings(const ConsoleSettings& s);
    void saveSettings();
    /// Clears QSettings and puts every choice and the layout back to the defaults.
    void resetToDefaults();
    /// Saves a PNG of the whole window; returns false (and logs) on failure.
    bool saveScreenshot(const QString& path);

    // For tests.
    CameraView* cameraView() const { return view_; }
    TrackingPanel* trackingPanel() const { return tracking_; }
    RecognitionPanel* recognitionPanel() const { return recognition_; }
    LinkPanel* linkPanel() const { return link_panel_; }
    OverridePanel* overridePanel() const { return override_; }
    EmergencyStopButton* emergencyStopButton() const { return estop_; }
    ChartsPanel* chartsPanel() const { return charts_; }
    LogPanel* logPanel() const { return log_; }
    QLabel* statusLinkLabel() const { return status_link_; }

  protected:
    void closeEvent(QCloseEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    void buildPanels();
    void buildMenus();  // main_window_menus.cpp
    void wire();
    void onFrame(const pipeline::FrameResult& result);
    void updateOverlays();
    void log(const QString& text, bool error);
    void openScenario(const QString& scenario);
    void openVideoDialog();
    void openCameraDialog();
    void openReplayDialog();
    void openTcpDialog();
    void openSerialDialog();
    void toggleRecording();
    void screenshotDialog();
    void about();

    ConsoleSession& session_;
    QSettings& settings_;
    CameraView* view_ = nullptr;
    TrackingPanel* tracking_ = nullptr;
    RecognitionPanel* recognition_ = nullptr;
    LinkPanel* link_panel_ = nullptr;
    OverridePanel* override_ = nullptr;
    EmergencyStopButton* estop_ = nullptr;
    ChartsPanel* charts_ = nullptr;
    LogPanel* log_ = nullptr;
    QList<QDockWidget*> docks_;
    QLabel* status_fps_ = nullptr;
    QLabel* status_ms_ = nullptr;
    QLabel* status_dropped_ = nullptr;
    QLabel* status_link_ = nullptr;
    QLabel* status_source_ = nullptr;
    QLabel* status_rec_ = nullptr;
    QAction* record_action_ = nullptr;
    QMenu* scenario_menu_ = nullptr;
    QByteArray default_state_;
    QString scenario_ = "stairs-ahead";
    std::uint64_t seed_ = 1;
    QString last_video_;
    QString record_dir_;
};

}  // namespace ers::ui
