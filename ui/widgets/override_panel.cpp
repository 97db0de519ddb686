#include "override_panel.h"

#include <QButtonGroup>
#include <QComboBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QRadioButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

namespace ers::ui {

const char* to_string(ManualAction a) {
    switch (a) {
        case ManualAction::Walk:
            return "walk";
        case ManualAction::Stop:
            return "stop";
        case ManualAction::TurnLeft:
            return "turn_left";
        case ManualAction::TurnRight:
            return "turn_right";
        case ManualAction::ClimbStairs:
            return "climb_stairs";
        case ManualAction::ClimbSlope:
            return "climb_slope";
        case ManualAction::AvoidLeft:
            return "avoid_left";
        case ManualAction::AvoidRight:
            return "avoid_right";
    }
    return "stop";
}

OverridePanel::OverridePanel(QWidget* parent) : QWidget(parent) {
    setObjectName("OverridePanel");
    autonomous_ = new QRadioButton(tr("Autonomous"), this);
    manual_ = new QRadioButton(tr("Manual"), this);
    manual_->setObjectName("manualRadio");
    autonomous_->setChecked(true);
    auto* group = new QButtonGroup(this);
    group->addButton(autonomous_);
    group->addButton(manual_);

    const struct {
        ManualAction action;
        const char* text;
        const char* key;
    } specs[] = {{ManualAction::Walk, QT_TR_NOOP("Walk"), "W"},
                 {ManualAction::Stop, QT_TR_NOOP("Stop"), "S"},
                 {ManualAction::TurnLeft, QT_TR_NOOP("Turn left"), "A"},
                 {ManualAction::TurnRight, QT_TR_NOOP("Turn right"), "D"},
                 {ManualAction::ClimbStairs, QT_TR_NOOP("Climb stairs"), "C"},
                 {ManualAction::ClimbSlope, QT_TR_NOOP("Climb slope"), "L"},
                 {ManualAction::AvoidLeft, QT_TR_NOOP("Avoid left"), "Q"},
                 {ManualAction::AvoidRight, QT_TR_NOOP("Avoid right"), "E"}};
    auto* grid = new QGridLayout;
    for (int i = 0; i < 8; ++i) {
        auto* b = new QPushButton(tr(specs[i].text), this);
        b->setShortcut(QKeySequence(QString::fromLatin1(specs[i].key)));
        b->setToolTip(tr("%1 (%2), manual mode").arg(tr(specs[i].text), QString::fromLatin1(specs[i].key)));
        b->setEnabled(false);
        buttons_[i] = b;
        grid->addWidget(b, i / 2, i % 2);
        const ManualAction a = specs[i].action;
        connect(b, &QPushButton::clicked, this, [this, a] { emit manualActionRequested(a); });
    }
    force_ = new QComboBox(this);
    force_->setObjectName("forceCombo");
    force_->addItem(tr("(recogniser decides)"), -1);
    for (auto c : {fusion::ObstacleClass::None, fusion::ObstacleClass::Wall, fusion::ObstacleClass::Stairs,
                   fusion::ObstacleClass::Slope})
        force_->addItem(tr("force: %1").arg(QString::fromLatin1(fusion::to_string(c))), static_cast<int>(c));

    auto* modes = new QHBoxLayout;
    modes->addWidget(autonomous_);
    modes->addWidget(manual_);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(modes);
    layout->addLayout(grid);
    auto* form = new QFormLayout;
    form->addRow(tr("Verdict"), force_);
    layout->addLayout(form);
    layout->addStretch(1);

    connect(manual_, &QRadioButton::toggled, this, [this](bool on) {
        for (auto* b : buttons_) b->setEnabled(on);
        force_->setEnabled(!on);
        emit manualModeToggled(on);
    });
    connect(force_, &QComboBox::currentIndexChanged, this,
            [this] { emit forcedClassChanged(forcedClass()); });
}

bool OverridePanel::manual() const {
    return manual_->isChecked();
}
void OverridePanel::setManual(bool manual) {
    QSignalBlocker b1(manual_), b2(autonomous_);
    (manual ? manual_ : autonomous_)->setChecked(true);
    for (auto* b : buttons_) b->setEnabled(manual);
    force_->setEnabled(!manual);
}

std::optional<fusion::ObstacleClass> OverridePanel::forcedClass() const {
    const int v = force_->currentData().toInt();
    if (v < 0) return std::nullopt;
    return static_cast<fusion::ObstacleClass>(v);
}

QPushButton* OverridePanel::actionButton(ManualAction a) const {
    return buttons_[static_cast<int>(a)];
}

EmergencyStopButton::EmergencyStopButton(QWidget* parent) : QWidget(parent) {
    stop_ = new QPushButton(tr("EMERGENCY STOP  [Space]"), this);
    stop_->setObjectName("emergencyStopButton");
    stop_->setMinimumHeight(38);
    stop_->setFocusPolicy(Qt::NoFocus);
    stop_->setStyleSheet(
        "QPushButton{background:#c62828;color:white;font-weight:bold;font-size:14px;border:2px solid #7f0000;"
        "border-radius:6px;padding:4px 16px}QPushButton:pressed{background:#8e0000}");
    release_ = new QPushButton(tr("Release"), this);
    release_->setObjectName("releaseButton");
    release_->setEnabled(false);
    release_->setFocusPolicy(Qt::NoFocus);
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(4, 2, 4, 2);
    layout->addWidget(stop_);
    layout->addWidget(release_);
    connect(stop_, &QPushButton::clicked, this, &EmergencyStopButton::emergencyStopRequested);
    connect(release_, &QPushButton::clicked, this, &EmergencyStopButton::releaseRequested);
}

void EmergencyStopButton::setLatched(bool latched) {
    latched_ = latched;
    release_->setEnabled(latched);
    stop_->setText(latched ? tr("E-STOP LATCHED") : tr("EMERGENCY STOP  [Space]"));
}

}  // namespace ers::ui
