#pragma once
// The Manual override panel (issue 7; overrides enter the decision of paper 2.3.4 and always win):
// autonomous / manual mode, walk / stop / turn / climb / avoid buttons for manual driving, and a forced
// verdict for autonomous mode. The emergency stop is EmergencyStopButton (always visible in the tool bar).
//   connect(panel, &OverridePanel::manualActionRequested, session, &ConsoleSession::manualAction);

#include <QWidget>
#include <optional>

#include "fusion/decision.hpp"

class QButtonGroup;
class QComboBox;
class QPushButton;
class QRadioButton;

namespace ers::ui {

/// What the operator asks the robot to do in manual mode.
enum class ManualAction { Walk, Stop, TurnLeft, TurnRight, ClimbStairs, ClimbSlope, AvoidLeft, AvoidRight };
const char* to_string(ManualAction a);  // "walk", "stop", "turn_left", ...

class OverridePanel : public QWidget {
    Q_OBJECT
  public:
    explicit OverridePanel(QWidget* parent = nullptr);

    bool manual() const;
    void setManual(bool manual);  // without emitting
    /// nullopt = no forced verdict (the recogniser decides).
    std::optional<fusion::ObstacleClass> forcedClass() const;

    QPushButton* actionButton(ManualAction a) const;

  signals:
    void manualModeToggled(bool manual);
    void manualActionRequested(ers::ui::ManualAction action);
    void forcedClassChanged(std::optional<ers::fusion::ObstacleClass> cls);

  private:
    QRadioButton* autonomous_ = nullptr;
    QRadioButton* manual_ = nullptr;
    QComboBox* force_ = nullptr;
    QPushButton* buttons_[8] = {};
};

/// The always-visible emergency stop: a big red button (shortcut Space, installed by MainWindow) and a
/// smaller release button beside it. Pressing it again while latched does not release.
class EmergencyStopButton : public QWidget {
    Q_OBJECT
  public:
    explicit EmergencyStopButton(QWidget* parent = nullptr);
    void setLatched(bool latched);
    bool latched() const { return latched_; }
    QPushButton* stopButton() const { return stop_; }
    QPushButton* releaseButton() const { return release_; }

  signals:
    void emergencyStopRequested();
    void releaseRequested();

  private:
    QPushButton* stop_ = nullptr;
    QPushButton* release_ = nullptr;
    bool latched_ = false;
};

}  // namespace ers::ui
