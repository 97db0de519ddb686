#include "recognition_panel.h"

#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <cmath>

#include "lamp.h"

namespace ers::ui {

namespace {
void style_toggle(QPushButton* b, bool on) {
    b->setText(on ? QObject::tr("Recognition On") : QObject::tr("Recognition Off"));
    b->setStyleSheet(on ? "QPushButton{background:#2e7d32;color:white;font-weight:bold;padding:4px}"
                        : "QPushButton{background:#555;color:#ddd;padding:4px}");
}
bool finite(double v) {
    return std::isfinite(v);
}
QString source_names(std::uint8_t bits) {  // DistanceSource bits -> "camera, ultrasonic"
    QStringList out;
    for (auto s : {fusion::DistanceSource::Camera, fusion::DistanceSource::Ultrasonic,
                   fusion::DistanceSource::Infrared})
        if (bits & static_cast<std::uint8_t>(s)) out << QString::fromLatin1(fusion::to_string(s));
    return out.join(", ");
}
}  // namespace

QString distance_text(const fusion::FusedDistance& d) {
    if (!d.valid || !finite(d.distance_m)) return QStringLiteral("-");
    return QStringLiteral("%1 \u00b1 %2 m").arg(d.distance_m, 0, 'f', 2).arg(d.sd_m, 0, 'f', 2);
}

QString sources_text(const fusion::FusedDistance& d) {
    if (!d.valid) return QStringLiteral("-");
    QStringList parts;
    parts << (d.used ? source_names(d.used) : QObject::tr("prediction"));
    if (d.rejected) parts << QObject::tr("rejected: %1").arg(source_names(d.rejected));
    return parts.join(QStringLiteral("; "));
}

QString geometry_text(const fusion::Verdict& v) {
    const auto& g = v.geometry;
    switch (v.cls) {
        case fusion::ObstacleClass::Stairs: {
            QStringList parts;
            // Centimetres: shorter than metres with three decimals, and what a flight is measured in.
            if (finite(g.riser_m)) parts << QObject::tr("riser %1 cm").arg(100.0 * g.riser_m, 0, 'f', 1);
            if (finite(g.tread_m)) parts << QObject::tr("tread %1 cm").arg(100.0 * g.tread_m, 0, 'f', 1);
            if (g.steps > 0)
                parts << (g.steps == 1 ? QObject::tr("1 step") : QObject::tr("%1 steps").arg(g.steps));
            return parts.isEmpty() ? QObject::tr("stairs (geometry not measured)") : parts.join(", ");
        }
        case fusion::ObstacleClass::Slope:
            return finite(g.slope_deg) ? QObject::tr("slope %1\u00b0").arg(g.slope_deg, 0, 'f', 1)
                                       : QObject::tr("slope (angle not measured)");
        case fusion::ObstacleClass::Wall:
            return finite(g.height_m) ? QObject::tr("wall height %1 m").arg(g.height_m, 0, 'f', 2)
                                      : QObject::tr("wall (top not visible)");
        case fusion::ObstacleClass::None:
            break;
    }
    return QStringLiteral("-");
}

QString command_text(const fusion::Command& c) {
    QString text = QString::fromLatin1(fusion::to_string(c.action));
    if (c.action == fusion::Action::ClimbStairs && c.steps > 0)
        text += QStringLiteral(" (%1 x %2/%3 m)")
                    .arg(c.steps)
                    .arg(c.riser_m, 0, 'f', 2)
                    .arg(c.tread_m, 0, 'f', 2);
    if (c.action == fusion::Action::ClimbSlope && finite(c.slope_deg))
        text += QStringLiteral(" (%1\u00b0)").arg(c.slope_deg, 0, 'f', 1);
    if (c.manual) text += QObject::tr(" [manual]");
    if (!c.reason.empty()) text += QStringLiteral(" \u2014 ") + QString::fromStdString(c.reason);
    return text;
}

RecognitionPanel::RecognitionPanel(QWidget* parent) : QWidget(parent) {
    setObjectName("RecognitionPanel");
    recognition_ = new QPushButton(this);
    recognition_->setObjectName("recognitionButton");
    recognition_->setCheckable(true);
    recognition_->setChecked(true);
    recognition_->setToolTip(tr("Switch the obstacle recogniser on or off (R)"));
    style_toggle(recognition_, true);
    detected_ = new Lamp(tr("Obstacle Detected"), QColor(235, 70, 50), this);
    detected_->setObjectName("obstacleDetectedLamp");
    movable_ = new Lamp(tr("Movable"), QColor(60, 200, 90), this);
    movable_->setObjectName("movableLamp");
    movable_->setToolTip(tr("The obstacle can be climbed (stairs or slope)"));
    class_ = new QLabel("-", this);
    class_->setObjectName("classLabel");
    QFont big = class_->font();
    big.setBold(true);
    big.setPointSizeF(big.pointSizeF() * 1.25);
    class_->setFont(big);
    distance_ = new QLabel("-", this);
    distance_->setObjectName("distanceLabel");
    sources_ = new QLabel("-", this);
    sources_->setObjectName("sourcesLabel");
    sources_->setWordWrap(true);
    sources_->setMinimumHeight(2 * sources_->fontMetrics().lineSpacing() + 2);  // as geometry_, below
    geometry_ = new QLabel("-", this);
    geometry_->setObjectName("geometryLabel");
    geometry_->setWordWrap(true);
    // Two lines' room: a narrow dock wraps "riser .. cm, tread .. cm, n steps", and QFormLayout gives a
    // word-wrapped label only one line's height, so the next row covered the second.
    geometry_->setMinimumHeight(2 * geometry_->fontMetrics().lineSpacing() + 2);
    command_ = new QLabel("-", this);
    command_->setObjectName("commandLabel");
    command_->setWordWrap(true);
    unavailable_ = new QLabel(this);
    unavailable_->setWordWrap(true);
    unavailable_->setStyleSheet("color:#e65100");
    unavailable_->hide();

    auto* lamps = new QHBoxLayout;
    lamps->addWidget(detected_);
    lamps->addWidget(movable_);
    auto* form = new QFormLayout;
    form->addRow(tr("Class"), class_);
    form->addRow(tr("Distance"), distance_);
    form->addRow(tr("Sources"), sources_);
    form->addRow(tr("Geometry"), geometry_);
    form->addRow(tr("Command sent"), command_);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(recognition_);
    layout->addWidget(unavailable_);
    layout->addLayout(lamps);
    layout->addLayout(form);
    layout->addStretch(1);

    connect(recognition_, &QPushButton::toggled, this, [this](bool on) {
        style_toggle(recognition_, on);
        emit recognitionToggled(on);
    });
}

void RecognitionPanel::setRecognition(bool on) {
    QSignalBlocker b(recognition_);
    recognition_->setChecked(on);
    style_toggle(recognition_, on);
}
bool RecognitionPanel::recognition() const {
    return recognition_->isChecked();
}

void RecognitionPanel::setAvailable(bool available, const QString& why) {
    recognition_->setEnabled(available);
    unavailable_->setVisible(!available);
    unavailable_->setText(tr("Recognition unavailable: %1").arg(why));
}

fusion::ObstacleClass climb_in_force(const fusion::Command& c) {
    return c.manual                                  ? fusion::ObstacleClass::None
           : c.action == fusion::Action::ClimbStairs ? fusion::ObstacleClass::Stairs
           : c.action == fusion::Action::ClimbSlope  ? fusion::ObstacleClass::Slope
                                                     : fusion::ObstacleClass::None;
}

fusion::Verdict shown_verdict(const pipeline::FrameResult& r, QString* note) {
    const fusion::Command& c = r.command;
    const auto climbed = climb_in_force(c);
    fusion::Verdict v = r.verdict;
    QString n = v.forced ? QObject::tr(" (forced)") : v.remembered ? QObject::tr(" (remembered)") : QString();
    if (climbed != fusion::ObstacleClass::None && !v.forced) {
        const auto seen = v.cls != fusion::ObstacleClass::None ? v.cls : r.recognition.cls;
        n = seen == climbed ? QObject::tr(" (climbing)")
                            : QObject::tr(" (climbing; camera sees %1)")
                                  .arg(QString::fromLatin1(fusion::to_string(seen)));
        if (v.cls != climbed) {
            v.cls = climbed;
            v.climbable = true;
            v.geometry.riser_m = c.riser_m;
            v.geometry.tread_m = c.tread_m;
            v.geometry.steps = c.steps;
            v.geometry.slope_deg = c.slope_deg;
        }
    }
    if (note) *note = n;
    return v;
}

void RecognitionPanel::showResult(const pipeline::FrameResult& r) {
    QString note;
    const fusion::Verdict v = shown_verdict(r, &note);
    const bool detected =
        v.cls != fusion::ObstacleClass::None || (r.recognition.available && r.recognition.detected);
    detected_->setOn(detected);
    movable_->setOn(detected && (v.climbable || r.recognition.climbable));
    const auto cls = v.cls != fusion::ObstacleClass::None ? v.cls : r.recognition.cls;
    class_->setText(QString::fromLatin1(fusion::to_string(cls)) + note);
    distance_->setText(distance_text(v.distance));
    sources_->setText(sources_text(v.distance));
    sources_->setToolTip(v.distance.out_of_range
                             ? tr("Out of range this frame: %1").arg(source_names(v.distance.out_of_range))
                             : QString());
    geometry_->setText(geometry_text(v));
    command_->setText(command_text(r.command));
}

bool RecognitionPanel::obstacleDetected() const {
    return detected_->isOn();
}
bool RecognitionPanel::movable() const {
    return movable_->isOn();
}
QString RecognitionPanel::className() const {
    return class_->text();
}
QString RecognitionPanel::distanceText() const {
    return distance_->text();
}
QString RecognitionPanel::sourcesText() const {
    return sources_->text();
}
QString RecognitionPanel::geometryText() const {
    return geometry_->text();
}
QString RecognitionPanel::commandText() const {
    return command_->text();
}

}  // namespace ers::ui
