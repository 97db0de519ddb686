#include "tracking_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>
#include <cmath>

namespace ers::ui {

namespace {
void style_toggle(QPushButton* b, bool on, const QString& what) {
    b->setText(on ? what + QObject::tr(" On") : what + QObject::tr(" Off"));
    b->setStyleSheet(on ? "QPushButton{background:#2e7d32;color:white;font-weight:bold;padding:4px}"
                        : "QPushButton{background:#555;color:#ddd;padding:4px}");
}
}  // namespace

TrackingPanel::TrackingPanel(QWidget* parent) : QWidget(parent) {
    setObjectName("TrackingPanel");
    tracking_ = new QPushButton(this);
    tracking_->setObjectName("trackingButton");
    tracking_->setCheckable(true);
    tracking_->setChecked(true);
    tracking_->setToolTip(tr("Switch the moving-object tracker on or off (T)"));
    style_toggle(tracking_, true, tr("Tracking"));
    show_distance_ = new QCheckBox(tr("Show distance"), this);
    show_distance_->setObjectName("showDistance");
    show_distance_->setChecked(true);
    method_ = new QComboBox(this);
    method_->addItem(tr("Ego-motion (homography + Kalman)"), static_cast<int>(tracking::Method::EgoMotion));
    method_->addItem(tr("Paper 2.2 (polar K-means)"), static_cast<int>(tracking::Method::Paper));
    features_ = new QSpinBox(this);
    features_->setRange(20, 2000);
    features_->setSingleStep(50);
    features_->setValue(300);
    features_->setSuffix(tr(" features"));
    objects_ = new QLabel("-", this);
    objects_->setObjectName("movingObjects");
    objects_->setWordWrap(true);
    vectors_ = new QLabel("-", this);
    ms_ = new QLabel("-", this);
    rotation_ = new QLabel("-", this);
    rotation_->setObjectName("cameraRotation");
    rotation_->setToolTip(
        tr("Where the ego-motion tracker takes the camera's rotation between frames from: the robot's gyro "
           "(when its samples cover the frame) or the image alone"));

    auto* form = new QFormLayout;
    form->addRow(tr("Method"), method_);
    form->addRow(tr("Features"), features_);
    form->addRow(tr("Moving objects"), objects_);
    form->addRow(tr("Flow vectors"), vectors_);
    form->addRow(tr("Tracking time"), ms_);
    form->addRow(tr("Camera rotation"), rotation_);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(tracking_);
    layout->addWidget(show_distance_);
    layout->addLayout(form);
    layout->addStretch(1);

    connect(tracking_, &QPushButton::toggled, this, [this](bool on) {
        style_toggle(tracking_, on, tr("Tracking"));
        emit trackingToggled(on);
    });
    connect(show_distance_, &QCheckBox::toggled, this, &TrackingPanel::showDistanceToggled);
    connect(method_, &QComboBox::currentIndexChanged, this,
            [this] { emit trackerChanged(method(), features()); });
    connect(features_, &QSpinBox::editingFinished, this,
            [this] { emit trackerChanged(method(), features()); });
}

void TrackingPanel::setTracking(bool on) {
    QSignalBlocker b(tracking_);
    tracking_->setChecked(on);
    style_toggle(tracking_, on, tr("Tracking"));
}
void TrackingPanel::setShowDistance(bool on) {
    QSignalBlocker b(show_distance_);
    show_distance_->setChecked(on);
}
void TrackingPanel::setMethod(tracking::Method m) {
    QSignalBlocker b(method_);
    method_->setCurrentIndex(method_->findData(static_cast<int>(m)));
}
void TrackingPanel::setFeatures(int n) {
    QSignalBlocker b(features_);
    features_->setValue(n);
}
bool TrackingPanel::tracking() const {
    return tracking_->isChecked();
}
bool TrackingPanel::showDistance() const {
    return show_distance_->isChecked();
}
tracking::Method TrackingPanel::method() const {
    return static_cast<tracking::Method>(method_->currentData().toInt());
}
int TrackingPanel::features() const {
    return features_->value();
}
QString TrackingPanel::rotationText() const {
    return rotation_->text();
}

void TrackingPanel::showResult(const pipeline::FrameResult& r) {
    if (!r.tracking_ran) {
        objects_->setText(tr("(off)"));
        vectors_->setText(tr("(off)"));
        ms_->setText("-");
        rotation_->setText("-");
        return;
    }
    QStringList ids;
    for (std::size_t i = 0; i < r.tracking.objects.size(); ++i) ids << mover_text(r, i);
    objects_->setText(ids.isEmpty() ? tr("none")
                                    : QStringLiteral("%1  (%2)").arg(ids.size()).arg(ids.join(", ")));
    vectors_->setText(QString::number(r.tracking.flow.size()));
    ms_->setText(QStringLiteral("%1 ms").arg(r.ms.track_ms, 0, 'f', 1));
    if (method() == tracking::Method::Paper)
        rotation_->setText(tr("not used (paper method)"));
    else
        rotation_->setText(r.gyro_prior ? tr("gyro") : tr("image only (no gyro samples)"));
}

QString mover_text(const pipeline::FrameResult& r, std::size_t i, bool with_distance) {
    QString text = QStringLiteral("#%1").arg(r.tracking.objects[i].id);
    if (i >= r.movers.size()) return text;
    const fusion::MoverOnFloor& m = r.movers[i];
    if (with_distance && std::isfinite(m.distance_m))
        text += QStringLiteral(" %1%2 m")
                    .arg(m.cut_off ? QStringLiteral("\u2264 ") : QString())
                    .arg(m.distance_m, 0, 'f', 2);
    if (m.in_path) text += QObject::tr(" in path");
    return text;
}

}  // namespace ers::ui
