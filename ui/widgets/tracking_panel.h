#pragma once
// The Tracking panel of the paper's Fig. 2 (left of the bottom window): Tracking On/Off, Show distance,
// the method (paper 2.2's modified optical flow or the ego-motion tracker) and the feature count, plus what
// the tracker found on the last frame. Emits the operator's choices; knows nothing of the pipeline.
//   connect(panel, &TrackingPanel::trackingToggled, controller, &ConsoleController::setTrackingEnabled);

#include <QWidget>

#include "pipeline/pipeline.hpp"

class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace ers::ui {

class TrackingPanel : public QWidget {
    Q_OBJECT
  public:
    explicit TrackingPanel(QWidget* parent = nullptr);

    void setTracking(bool on);           // without emitting
    void setShowDistance(bool on);       // without emitting
    void setMethod(tracking::Method m);  // without emitting
    void setFeatures(int n);             // without emitting
    bool tracking() const;
    bool showDistance() const;
    tracking::Method method() const;
    int features() const;
    /// The last frame's tracking output (objects, vectors, ms, where the camera's rotation came from).
    void showResult(const pipeline::FrameResult& result);
    QString rotationText() const;

    QPushButton* trackingButton() const { return tracking_; }
    QCheckBox* showDistanceBox() const { return show_distance_; }

  signals:
    void trackingToggled(bool on);
    void showDistanceToggled(bool on);
    /// The method or the feature count changed.
    void trackerChanged(ers::tracking::Method method, int features);

  private:
    QPushButton* tracking_ = nullptr;
    QCheckBox* show_distance_ = nullptr;
    QComboBox* method_ = nullptr;
    QSpinBox* features_ = nullptr;
    QLabel* objects_ = nullptr;
    QLabel* vectors_ = nullptr;
    QLabel* ms_ = nullptr;
    QLabel* rotation_ = nullptr;  // where the background's rotation comes from: the gyro or the image
};

/// A tracked object as the operator reads it: "#3", with its foot's distance on the floor "#3 1.83 m"
/// (fusion's MoverOnFloor; "<= 0.90 m" when its foot is below the frame, so it is nearer), and " in path"
/// when the robot stops for it. `i` indexes r.tracking.objects.
QString mover_text(const pipeline::FrameResult& r, std::size_t i, bool with_distance = true);

}  // namespace ers::ui
