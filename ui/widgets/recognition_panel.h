#pragma once
// The Obstacle Recognition panel of the paper's Fig. 2 (right of the bottom window): Recognition On/Off, the
// lamps "Obstacle Detected" and "Movable" (climbable: stairs or slope), the class, the fused distance with
// its uncertainty and sources, the geometry (stair riser / tread / steps, or slope angle, or wall height) and
// the command sent to the robot. Shows a FrameResult; emits the switch; knows nothing of the pipeline.
//   panel->showResult(result);  connect(panel, &RecognitionPanel::recognitionToggled, ...);

#include <QWidget>

#include "pipeline/pipeline.hpp"

class QLabel;
class QPushButton;

namespace ers::ui {

class Lamp;

class RecognitionPanel : public QWidget {
    Q_OBJECT
  public:
    explicit RecognitionPanel(QWidget* parent = nullptr);

    void setRecognition(bool on);  // without emitting
    bool recognition() const;
    /// The recogniser is unavailable (no model bundle): the switch is disabled and `why` is shown.
    void setAvailable(bool available, const QString& why = {});
    void showResult(const pipeline::FrameResult& result);

    // For tests and the status bar.
    bool obstacleDetected() const;
    bool movable() const;
    QString className() const;
    QString distanceText() const;
    QString sourcesText() const;
    QString geometryText() const;
    QString commandText() const;
    QPushButton* recognitionButton() const { return recognition_; }

  signals:
    void recognitionToggled(bool on);

  private:
    QPushButton* recognition_ = nullptr;
    Lamp* detected_ = nullptr;
    Lamp* movable_ = nullptr;
    QLabel* class_ = nullptr;
    QLabel* distance_ = nullptr;
    QLabel* sources_ = nullptr;
    QLabel* geometry_ = nullptr;
    QLabel* command_ = nullptr;
    QLabel* unavailable_ = nullptr;
};

/// "0.84 +- 0.03 m" (or "-" when invalid); "stairs: riser 0.15 m, tread 0.28 m, 3 steps" etc.
QString distance_text(const fusion::FusedDistance& d);
/// The sensors this frame's distance update accepted ("camera, ultrasonic"). With none accepted the
/// distance is the filter's prediction (dead reckoning): "prediction", and the sources that were offered
/// but gated out follow, so the operator can tell a blind sensor (the link panel's "no echo") from a
/// disagreeing one.
QString sources_text(const fusion::FusedDistance& d);
QString geometry_text(const fusion::Verdict& v);
/// The verdict as the operator reads it, and the note after its class (" (forced)", " (remembered)"). While
/// a climb is in force the robot is on the flight or the ramp and the camera looks past it (a landing's far
/// wall reads "wall"): the class is the one climbed, with the geometry sent, and the note says "(climbing)"
/// or "(climbing; camera sees wall)".
fusion::Verdict shown_verdict(const pipeline::FrameResult& r, QString* note);
/// The class being climbed by the command in force (stairs or slope), or None: no climb, or the operator
/// drives (a manual command claims nothing about a climb).
fusion::ObstacleClass climb_in_force(const fusion::Command& c);
QString command_text(const fusion::Command& c);

}  // namespace ers::ui
