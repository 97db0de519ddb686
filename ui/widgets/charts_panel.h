#pragma once
// The Charts panel (issue 7, Qt Charts): per-stage milliseconds over time (track, recognise, fuse, total)
// and the distances over time (ultrasonic, infrared, camera and fused), over a sliding window. Fed values by
// MainWindow; draws them at most at 5 Hz so a 30 fps stream costs the GUI little.
//   charts->addFrame(result);  charts->addTelemetry(telemetry);

#include <QWidget>
#include <array>

#include "common/telemetry.hpp"
#include "pipeline/pipeline.hpp"

class QChart;
class QChartView;
class QLineSeries;
class QValueAxis;
class QTimer;

namespace ers::ui {

class ChartsPanel : public QWidget {
    Q_OBJECT
  public:
    explicit ChartsPanel(QWidget* parent = nullptr);
    void addFrame(const pipeline::FrameResult& result);
    void addTelemetry(const Telemetry& telemetry);
    void clear();
    /// Window length in seconds of source time.
    void setWindow(double seconds) { window_s_ = seconds; }
    int stagePoints() const;  // tests
    /// The per-stage time axis's top (ms) and the chart's title, as last drawn (tests).
    double timingAxisTop() const;
    QString timingTitle() const;

  private:
    void redraw();
    static void trim(QLineSeries* s, double t_min);

    QChart* timing_ = nullptr;
    QChart* distance_ = nullptr;
    std::array<QLineSeries*, 4> stage_{};      // track, recognize, fuse, total
    std::array<QLineSeries*, 4> distances_{};  // ultrasonic, infrared, camera, fused
    QValueAxis* timing_x_ = nullptr;
    QValueAxis* timing_y_ = nullptr;
    QValueAxis* distance_x_ = nullptr;
    QValueAxis* distance_y_ = nullptr;
    QTimer* redraw_timer_ = nullptr;
    double window_s_ = 20.0;
    double last_t_ = 0.0;
    double timing_top_ = 0.0;
    bool dirty_ = false;
};

}  // namespace ers::ui
