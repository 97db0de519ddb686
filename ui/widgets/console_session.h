#pragma once
// One console session: the pipeline (ConsoleController) and the robot link (RobotLink) wired together, with
// the operator's actions routed to both (issue 7). Link telemetry feeds fusion; the pipeline's commands and
// verdicts go to the robot in autonomous mode; manual commands, mode changes and the emergency stop go to
// both the decision (core/fusion/decision.hpp: overrides always win) and the robot; everything is recorded
// while a recording runs. No widgets: the window and the headless console share it.
//   ConsoleSession s;  s.openScenario("stairs-ahead");  s.emergencyStop();
//
// Thread-safety: GUI thread only.

#include <QObject>
#include <optional>

#include "console_controller.h"
#include "override_panel.h"
#include "robot_link.h"

namespace ers::ui {

class ConsoleSession : public QObject {
    Q_OBJECT
  public:
    explicit ConsoleSession(QObject* parent = nullptr);

    ConsoleController& controller() { return controller_; }
    RobotLink& link() { return link_; }

    /// The default source: the simulated robot in `scenario` (camera in process, frames from
    /// `sim:SCENARIO,seed=S`) and, when `connect_robot`, the same robot over a real pty link.
    bool openScenario(const QString& scenario, std::uint64_t seed = 1, bool connect_robot = true);
    /// Any other source spec (video, cam:N, image sequence, sim:...). The link is left as it is.
    bool openSource(const QString& spec);
    /// Replay a recording: its video through the pipeline (recorded events are listed in the log).
    bool openRecording(const QString& dir);

    // The operator.
    void emergencyStop();
    void releaseEmergencyStop();
    void setManual(bool manual);
    void manualAction(ManualAction action);
    void forceClass(std::optional<fusion::ObstacleClass> cls);
    bool emergencyStopped() const { return estop_; }

  signals:
    void emergencyStopChanged(bool latched);
    void message(const QString& text, bool error);

  private:
    void recordOperator(const QString& action, const Json& extra = Json::object());

    ConsoleController controller_;
    RobotLink link_;
    bool estop_ = false;
};

/// The FrameSource spec for a scenario ("sim:stairs-ahead,seed=1").
QString scenario_spec(const QString& scenario, std::uint64_t seed);

}  // namespace ers::ui
