#pragma once
// The console's centre: the camera frame with the pipeline's overlays drawn on the very frame that produced
// them (issue 7): flow vectors coloured by cluster (background grey-blue, objects in their object's colour),
// object markers with ids and short trails, the obstacle ROI with its class and distance.
//   view->showResult(result);   // a FrameResult from ConsoleController::frameReady
// Paints only; it owns no device and runs nothing.

#include <QHash>
#include <QImage>
#include <QPointF>
#include <QRectF>
#include <QVector>
#include <QWidget>
#include <chrono>
#include <vector>

#include "pipeline/pipeline.hpp"

namespace ers::ui {

/// Which overlays are drawn (the Tracking / Recognition panels' switches).
struct OverlayOptions {
    bool flow = true;      // flow vectors (tracking)
    bool objects = true;   // moving-object markers with ids and trails (tracking)
    bool roi = true;       // the obstacle ROI with class (recognition)
    bool distance = true;  // the fused distance beside the ROI / objects ("Show distance")
};

class CameraView : public QWidget {
    Q_OBJECT
  public:
    explicit CameraView(QWidget* parent = nullptr);

    void showResult(const pipeline::FrameResult& result);
    /// A message over a dark frame (no source, bad input).
    void showMessage(const QString& text);
    void setOverlays(const OverlayOptions& options);
    const OverlayOptions& overlays() const { return options_; }

    /// The frame as shown, overlays included, at the frame's own resolution (screenshots, tests).
    QImage renderedFrame() const;
    /// What the last painted frame showed (tests check the toggles reach the picture).
    int drawnFlowVectors() const { return drawn_flow_; }
    int drawnObjects() const { return drawn_objects_; }
    bool drawnRoi() const { return drawn_roi_; }
    int frameIndex() const { return result_.frame; }

    QSize sizeHint() const override { return {640, 480}; }
    QSize minimumSizeHint() const override { return {320, 240}; }

  signals:
    /// After a frame was painted on screen: its index and capture time (frame-to-overlay latency).
    void framePainted(int frame, std::chrono::steady_clock::time_point captured);

  protected:
    void paintEvent(QPaintEvent* event) override;

  private:
    /// `keep_clear` (image coordinates): where the labels must not go, such as the frame counter on top.
    void drawOverlays(QPainter& p, const QRectF& keep_clear = {}) const;
    void countOverlays();

    pipeline::FrameResult result_;
    QImage image_;
    QString message_;
    OverlayOptions options_;
    QHash<int, QVector<QPointF>> trails_;  // object id -> recent centres (image pixels)
    int drawn_flow_ = 0;
    int drawn_objects_ = 0;
    bool drawn_roi_ = false;
    bool painted_ = true;
};

/// The text on the obstacle ROI's plate: what the camera sees ("wall"), the fused distance when asked, the
/// recogniser's lag, and, while a climb is in force and the camera sees something else, what is climbed
/// ("wall 1.25 m, climbing stairs": on the flight the camera looks at the landing's far wall, and a red
/// "wall" alone reads as an alarm).
QString roi_label(const pipeline::FrameResult& r, bool with_distance);

/// The colour of object `index` (and of its flow vectors); background vectors use a grey-blue.
QColor object_colour(int index);

/// Where a label's plate goes: `plate`, shifted sideways into `bounds` (the frame; empty: no bounds), then
/// moved down by its own height (at most 8 times) until it covers none of `taken`, then added to `taken`.
/// Keeps every id readable when boxes are close (a person reported in parts), reach the top of the frame
/// (under the frame counter) or its right edge.
QRectF place_label(std::vector<QRectF>& taken, QRectF plate, const QRectF& bounds = {});

}  // namespace ers::ui
