#include "camera_view.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "recognition_panel.h"  // climb_in_force
#include "tracking_panel.h"     // mover_text

namespace ers::ui {

namespace {
constexpr int kTrailLength = 12;  // centres kept per object
const QColor kBackgroundFlow(120, 150, 200, 170);

QString class_text(const pipeline::FrameResult& r) {
    const auto cls = r.verdict.cls != fusion::ObstacleClass::None ? r.verdict.cls : r.recognition.cls;
    return QString::fromLatin1(fusion::to_string(cls));
}
}  // namespace

QString roi_label(const pipeline::FrameResult& r, bool with_distance) {
    QString label = class_text(r);
    if (with_distance && r.verdict.distance.valid)
        label += QStringLiteral(" %1 m").arg(r.verdict.distance.distance_m, 0, 'f', 2);
    // The recogniser's own thread may lag: say so when its ROI is from a visibly older frame.
    if (r.recognition.age_frames >= 3)
        label += QStringLiteral(" (%1 frames old)").arg(r.recognition.age_frames);
    const auto climbed = climb_in_force(r.command);
    const auto seen = r.verdict.cls != fusion::ObstacleClass::None ? r.verdict.cls : r.recognition.cls;
    if (climbed != fusion::ObstacleClass::None && climbed != seen && !r.verdict.forced)
        label += QObject::tr(", climbing %1").arg(QString::fromLatin1(fusion::to_string(climbed)));
    return label;
}

QColor object_colour(int index) {
    static const QColor palette[] = {QColor(255, 80, 60),  QColor(255, 200, 40), QColor(80, 220, 120),
                                     QColor(220, 90, 255), QColor(60, 220, 230), QColor(255, 140, 200)};
    return palette[(index < 0 ? 0 : index) % 6];
}

QRectF place_label(std::vector<QRectF>& taken, QRectF plate, const QRectF& bounds) {
    if (!bounds.isEmpty()) {
        // Inside the frame first: a box at its right edge would push its id off the picture.
        if (plate.right() > bounds.right()) plate.moveRight(bounds.right());
        if (plate.left() < bounds.left()) plate.moveLeft(bounds.left());
    }
    for (int tries = 0; tries < 8; ++tries) {
        const bool clear =
            std::none_of(taken.begin(), taken.end(), [&](const QRectF& q) { return q.intersects(plate); });
        if (clear) break;
        plate.translate(0, plate.height());
    }
    taken.push_back(plate);
    return plate;
}

CameraView::CameraView(QWidget* parent) : QWidget(parent) {
    setAttribute(Qt::WA_OpaquePaintEvent);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    message_ = tr("No source");
}

void CameraView::showResult(const pipeline::FrameResult& result) {
    result_ = result;
    message_.clear();
    if (!result.image.empty()) {
        cv::Mat rgb;
        cv::cvtColor(result.image, rgb,
                     result.image.channels() == 1 ? cv::COLOR_GRAY2RGB : cv::COLOR_BGR2RGB);
        image_ =
            QImage(rgb.data, rgb.cols, rgb.rows, static_cast<int>(rgb.step), QImage::Format_RGB888).copy();
    }
    // Trails follow ids across frames; objects not seen this frame keep their trail a little, then go.
    QHash<int, QVector<QPointF>> next;
    if (result.tracking_ran)
        for (const auto& o : result.tracking.objects) {
            auto trail = trails_.value(o.id);
            trail.push_back(QPointF(o.centre.x, o.centre.y));
            if (trail.size() > kTrailLength) trail.remove(0, trail.size() - kTrailLength);
            next.insert(o.id, trail);
        }
    trails_ = std::move(next);
    countOverlays();
    painted_ = false;
    update();
}

void CameraView::showMessage(const QString& text) {
    message_ = text;
    update();
}

void CameraView::setOverlays(const OverlayOptions& options) {
    options_ = options;
    countOverlays();
    update();
}

void CameraView::countOverlays() {
    drawn_flow_ =
        (options_.flow && result_.tracking_ran) ? static_cast<int>(result_.tracking.flow.size()) : 0;
    drawn_objects_ =
        (options_.objects && result_.tracking_ran) ? static_cast<int>(result_.tracking.objects.size()) : 0;
    drawn_roi_ = options_.roi && result_.recognition.available && result_.recognition.detected;
}

void CameraView::drawOverlays(QPainter& p, const QRectF& keep_clear) const {
    const auto& r = result_;
    const double s = std::max(1.0, image_.width() / 320.0);  // line widths scale with the frame
    // Labels sit above their boxes on a dark plate, clear of each other and of the frame counter.
    std::vector<QRectF> plates;
    if (!keep_clear.isEmpty()) plates.push_back(keep_clear);
    const QRectF frame(0, 0, image_.width(), image_.height());
    const auto place = [&plates, &frame](const QRectF& plate) { return place_label(plates, plate, frame); };
    if (options_.flow && r.tracking_ran) {
        for (const auto& v : r.tracking.flow) {
            const QColor c = v.object ? object_colour(v.cluster) : kBackgroundFlow;
            p.setPen(QPen(c, 1.0 * s));
            p.drawLine(QPointF(v.from.x, v.from.y), QPointF(v.to.x, v.to.y));
            p.drawEllipse(QPointF(v.to.x, v.to.y), 1.0 * s, 1.0 * s);
        }
    }
    if (options_.objects && r.tracking_ran) {
        const QFontMetricsF fm(p.font());
        for (std::size_t i = 0; i < r.tracking.objects.size(); ++i) {
            const auto& o = r.tracking.objects[i];
            const QColor c = object_colour(static_cast<int>(i));
            const auto trail = trails_.value(o.id);
            if (trail.size() > 1) {
                QPainterPath path(trail.front());
                for (int k = 1; k < trail.size(); ++k) path.lineTo(trail[k]);
                p.setPen(QPen(c, 2.0 * s, Qt::DotLine));
                p.setBrush(Qt::NoBrush);
                p.drawPath(path);
            }
            p.setPen(QPen(c, 1.5 * s));
            p.drawRect(QRectF(o.bbox.x, o.bbox.y, o.bbox.width, o.bbox.height));
            // The centre as the paper's Fig. 13-14 mark it: a coloured circle (with a cross at its middle).
            const QPointF ctr(o.centre.x, o.centre.y);
            p.drawEllipse(ctr, 4 * s, 4 * s);
            p.drawLine(ctr - QPointF(5 * s, 0), ctr + QPointF(5 * s, 0));
            p.drawLine(ctr - QPointF(0, 5 * s), ctr + QPointF(0, 5 * s));
            const QString id = mover_text(r, i, options_.distance);
            const QRectF plate = place(QRectF(o.bbox.x, std::max(0.0, o.bbox.y - fm.height() - 2),
                                              fm.horizontalAdvance(id) + 4, fm.height() + 2));
            p.fillRect(plate, QColor(0, 0, 0, 140));
            p.setPen(c);
            p.drawText(plate, Qt::AlignCenter, id);
        }
    }
    if (options_.roi && r.recognition.available && r.recognition.detected) {
        const QRectF roi(r.recognition.roi.x, r.recognition.roi.y, r.recognition.roi.width,
                         r.recognition.roi.height);
        const QColor c =
            r.verdict.climbable || r.recognition.climbable ? QColor(60, 220, 90) : QColor(240, 70, 50);
        p.setPen(QPen(c, 2.0 * s));
        p.setBrush(Qt::NoBrush);
        p.drawRect(roi);
        const QString label = roi_label(r, options_.distance);
        const QFontMetricsF fm(p.font());
        const QRectF box = place(QRectF(roi.left(), std::max(0.0, roi.top() - fm.height() - 2),
                                        fm.horizontalAdvance(label) + 6, fm.height() + 2));
        p.fillRect(box, QColor(0, 0, 0, 160));
        p.setPen(c);
        p.drawText(box, Qt::AlignCenter, label);
    }
}

QImage CameraView::renderedFrame() const {
    if (image_.isNull()) return {};
    QImage out = image_.convertToFormat(QImage::Format_RGB32);
    QPainter p(&out);
    p.setRenderHint(QPainter::Antialiasing);
    QFont f = p.font();
    f.setPixelSize(std::max(9, out.height() / 22));
    p.setFont(f);
    drawOverlays(p);
    return out;
}

void CameraView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.fillRect(rect(), QColor(18, 18, 22));
    if (!image_.isNull()) {
        const QSizeF scaled = QSizeF(image_.size()).scaled(QSizeF(size()), Qt::KeepAspectRatio);
        const QRectF target((width() - scaled.width()) / 2, (height() - scaled.height()) / 2, scaled.width(),
                            scaled.height());
        p.setRenderHint(QPainter::SmoothPixmapTransform);
        p.drawImage(target, image_);
        // Frame index and source time, small, top left (drawn last, in widget coordinates; the labels keep
        // clear of it).
        const QString counter =
            QStringLiteral("frame %1  t=%2 s").arg(result_.frame).arg(result_.t, 0, 'f', 2);
        const QFontMetricsF counter_fm(p.font());
        const double to_image = image_.width() / target.width();  // the same both ways: aspect kept
        const QRectF counter_in_image(6 * to_image, 4 * to_image,
                                      counter_fm.horizontalAdvance(counter) * to_image,
                                      counter_fm.height() * to_image);
        p.save();
        p.translate(target.topLeft());
        p.scale(target.width() / image_.width(), target.height() / image_.height());
        p.setRenderHint(QPainter::Antialiasing);
        QFont f = p.font();
        f.setPixelSize(std::max(9, image_.height() / 22));
        p.setFont(f);
        drawOverlays(p, counter_in_image);
        p.restore();
        // On a dark plate, as the labels: light grey text alone vanished against a pale wall or sky.
        const QRectF counter_box(target.left() + 4, target.top() + 3,
                                 counter_fm.horizontalAdvance(counter) + 4, counter_fm.height() + 2);
        p.fillRect(counter_box, QColor(0, 0, 0, 140));
        p.setPen(QColor(230, 230, 230));
        p.drawText(target.adjusted(6, 4, 0, 0), Qt::AlignLeft | Qt::AlignTop, counter);
    }
    if (!message_.isEmpty()) {
        QFont f = font();
        f.setPointSizeF(f.pointSizeF() * 1.3);
        p.setFont(f);
        const QRect box = rect().adjusted(20, 20, -20, -20);
        p.setPen(QColor(255, 190, 90));
        p.drawText(box, Qt::AlignCenter | Qt::TextWordWrap, message_);
    }
    if (!painted_) {
        painted_ = true;
        emit framePainted(result_.frame, result_.captured);
    }
}

}  // namespace ers::ui
