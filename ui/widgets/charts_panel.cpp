#include "charts_panel.h"

#include <QChart>
#include <QChartView>
#include <QLineSeries>
#include <QTimer>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>
#include <cmath>
#include <vector>

namespace ers::ui {

namespace {
QChart* make_chart(const QString& title, std::array<QLineSeries*, 4>& series, const QStringList& names,
                   const std::array<QColor, 4>& colours, QValueAxis*& x, QValueAxis*& y,
                   const QString& y_title) {
    auto* chart = new QChart;
    chart->setTitle(title);
    chart->legend()->setAlignment(Qt::AlignBottom);
    chart->setMargins(QMargins(2, 2, 2, 2));
    x = new QValueAxis;
    x->setTitleText(QObject::tr("t (s)"));
    x->setLabelFormat("%.0f");
    y = new QValueAxis;
    y->setTitleText(y_title);
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    for (int i = 0; i < 4; ++i) {
        series[i] = new QLineSeries;
        series[i]->setName(names[i]);
        series[i]->setPen(QPen(colours[i], 1.6));
        chart->addSeries(series[i]);
        series[i]->attachAxis(x);
        series[i]->attachAxis(y);
    }
    return chart;
}
}  // namespace

ChartsPanel::ChartsPanel(QWidget* parent) : QWidget(parent) {
    setObjectName("ChartsPanel");
    timing_ =
        make_chart(tr("Per-stage time"), stage_, {tr("track"), tr("recognise"), tr("fuse"), tr("frame step")},
                   {QColor(30, 136, 229), QColor(229, 57, 53), QColor(67, 160, 71), QColor(90, 90, 90)},
                   timing_x_, timing_y_, tr("ms"));
    distance_ =
        make_chart(tr("Distance to the obstacle"), distances_,
                   {tr("ultrasonic"), tr("infrared"), tr("camera"), tr("fused")},
                   {QColor(251, 140, 0), QColor(142, 36, 170), QColor(0, 137, 123), QColor(20, 20, 20)},
                   distance_x_, distance_y_, tr("m"));
    distance_y_->setRange(0, 3);
    auto* tv = new QChartView(timing_, this);
    auto* dv = new QChartView(distance_, this);
    tv->setRenderHint(QPainter::Antialiasing);
    // With the recogniser on its own thread (the default) its line can lie above the frame step's: it runs
    // beside the step, not inside it. Said here because the lines alone read as a contradiction.
    tv->setToolTip(
        tr("track, fuse, frame step: the camera thread's time per frame (frame step: from the "
           "frame read to its result)\nrecognise: the recogniser's time for the answer that came with "
           "the frame; on its own thread (the default) it runs beside the frame step, not in it"));
    dv->setRenderHint(QPainter::Antialiasing);
    tv->setMinimumHeight(170);
    dv->setMinimumHeight(170);
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(tv);
    layout->addWidget(dv);
    redraw_timer_ = new QTimer(this);
    redraw_timer_->setInterval(200);
    connect(redraw_timer_, &QTimer::timeout, this, &ChartsPanel::redraw);
    redraw_timer_->start();
}

void ChartsPanel::trim(QLineSeries* s, double t_min) {
    int n = 0;
    while (n < s->count() && s->at(n).x() < t_min) ++n;
    if (n > 0) s->removePoints(0, n);
}

void ChartsPanel::addFrame(const pipeline::FrameResult& r) {
    const double t = r.t;
    if (t + 1.0 < last_t_) clear();  // a new source started again at 0
    last_t_ = t;
    stage_[0]->append(t, r.ms.track_ms);
    stage_[1]->append(t, r.ms.recognize_ms);
    stage_[2]->append(t, r.ms.fuse_ms);
    stage_[3]->append(t, r.ms.total_ms);
    for (const auto& m : r.measurements)
        if (m.source == fusion::DistanceSource::Camera && std::isfinite(m.distance_m))
            distances_[2]->append(t, m.distance_m);
    if (r.verdict.distance.valid && std::isfinite(r.verdict.distance.distance_m))
        distances_[3]->append(t, r.verdict.distance.distance_m);
    if (r.has_telemetry) addTelemetry(r.telemetry);
    dirty_ = true;
}

void ChartsPanel::addTelemetry(const Telemetry& tel) {
    // Telemetry is plotted against the frames' clock: its own time when it comes from the source, else "now".
    const double t = last_t_;
    if (std::isfinite(tel.ultrasonic_m)) distances_[0]->append(t, tel.ultrasonic_m);
    if (std::isfinite(tel.infrared_m)) distances_[1]->append(t, tel.infrared_m);
    dirty_ = true;
}

void ChartsPanel::clear() {
    for (auto* s : stage_) s->clear();
    for (auto* s : distances_) s->clear();
    last_t_ = 0.0;
}

int ChartsPanel::stagePoints() const {
    return static_cast<int>(stage_[3]->count());
}

void ChartsPanel::redraw() {
    if (!dirty_) return;
    dirty_ = false;
    const double t_min = last_t_ - window_s_;
    for (auto* s : stage_) trim(s, t_min);
    for (auto* s : distances_) trim(s, t_min);
    timing_x_->setRange(std::max(0.0, t_min), std::max(window_s_, last_t_));
    distance_x_->setRange(std::max(0.0, t_min), std::max(window_s_, last_t_));

    // The time axis follows the bulk of the window's frames, not one spike (the first frame loads the
    // models, a page-fault burst): with the spike on the scale a 223 ms first frame flattened 10 ms
    // frames onto the axis. Its top is the 95th percentile of each frame's largest stage time plus a
    // quarter, at least 5 ms; a peak above that runs off the top and the title names it.
    int n = stage_[0]->count();
    for (auto* s : stage_) n = std::min(n, static_cast<int>(s->count()));
    std::vector<double> per_frame;
    per_frame.reserve(static_cast<std::size_t>(std::max(0, n)));
    double peak = 0.0, peak_t = 0.0;
    for (int i = 0; i < n; ++i) {
        double ms = 0.0;
        for (auto* s : stage_) ms = std::max(ms, s->at(i).y());
        per_frame.push_back(ms);
        if (ms > peak) {
            peak = ms;
            peak_t = stage_[0]->at(i).x();
        }
    }
    double top = 5.0;
    if (!per_frame.empty()) {
        const auto k =
            per_frame.begin() + static_cast<long>(0.95 * static_cast<double>(per_frame.size() - 1));
        std::nth_element(per_frame.begin(), k, per_frame.end());
        top = std::max(top, 1.25 * *k);
    }
    timing_y_->setRange(0, top);
    timing_y_->applyNiceNumbers();
    timing_top_ = timing_y_->max();
    timing_->setTitle(peak > timing_top_ ? tr("Per-stage time (peak %1 ms at %2 s, off the scale)")
                                               .arg(peak, 0, 'f', 0)
                                               .arg(peak_t, 0, 'f', 1)
                                         : tr("Per-stage time"));
}

double ChartsPanel::timingAxisTop() const {
    return timing_top_;
}

QString ChartsPanel::timingTitle() const {
    return timing_->title();
}

}  // namespace ers::ui
