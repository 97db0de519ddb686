#include "link_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>
#include <cmath>

#include "lamp.h"

namespace ers::ui {

namespace {
QString metres(double v) {
    return std::isfinite(v) ? QStringLiteral("%1 m").arg(v, 0, 'f', 3) : QStringLiteral("no echo");
}
}  // namespace

LinkPanel::LinkPanel(QWidget* parent) : QWidget(parent) {
    setObjectName("LinkPanel");
    kind_ = new QComboBox(this);
    kind_->addItem(tr("Simulated robot (pty)"), static_cast<int>(LinkSettings::Kind::SimulatedRobot));
    kind_->addItem(tr("Serial port"), static_cast<int>(LinkSettings::Kind::Serial));
    kind_->addItem(tr("TCP robot"), static_cast<int>(LinkSettings::Kind::Tcp));
    port_ = new QComboBox(this);
    port_->setEditable(true);
    port_->setObjectName("portCombo");
    refresh_ = new QPushButton(tr("Refresh"), this);
    baud_ = new QComboBox(this);
    for (int b : {9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600})
        baud_->addItem(QString::number(b), b);
    baud_->setCurrentText("115200");
    host_ = new QLineEdit("127.0.0.1", this);
    tcp_port_ = new QSpinBox(this);
    tcp_port_->setRange(1, 65535);
    tcp_port_->setValue(5760);
    connect_ = new QPushButton(tr("Connect"), this);
    connect_->setObjectName("connectButton");
    auto_ = new QCheckBox(tr("Auto-connect"), this);
    auto_->setChecked(true);
    auto_->setToolTip(tr("Connect at start and reconnect when the port comes back"));
    lamp_ = new Lamp(tr("closed"), QColor(60, 200, 80), this);
    lamp_->setObjectName("linkLamp");
    endpoint_ = new QLabel("-", this);
    endpoint_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    counts_ = new QLabel("-", this);
    heartbeat_ = new QLabel("-", this);
    robot_state_ = new QLabel("-", this);
    ultrasonic_ = new QLabel("-", this);
    ultrasonic_->setObjectName("ultrasonicLabel");
    infrared_ = new QLabel("-", this);
    gyro_ = new QLabel("-", this);
    gait_ = new QLabel("-", this);
    battery_ = new QLabel("-", this);

    auto* port_row = new QHBoxLayout;
    port_row->addWidget(port_, 1);
    port_row->addWidget(refresh_);
    auto* tcp_row = new QHBoxLayout;
    tcp_row->addWidget(host_, 1);
    tcp_row->addWidget(tcp_port_);
    auto* connect_row = new QHBoxLayout;
    connect_row->addWidget(connect_);
    connect_row->addWidget(auto_);
    auto* form = new QFormLayout;
    form->addRow(tr("Robot"), kind_);
    form->addRow(tr("Port"), port_row);
    form->addRow(tr("Baud"), baud_);
    form->addRow(tr("TCP"), tcp_row);
    form->addRow(connect_row);
    form->addRow(tr("State"), lamp_);
    form->addRow(tr("Endpoint"), endpoint_);
    form->addRow(tr("Rx / lost / CRC"), counts_);
    form->addRow(tr("Heartbeat age"), heartbeat_);
    form->addRow(tr("Robot"), robot_state_);
    form->addRow(tr("Ultrasonic"), ultrasonic_);
    form->addRow(tr("Infrared"), infrared_);
    form->addRow(tr("Gyro (r,p,y)"), gyro_);
    form->addRow(tr("Gait phase"), gait_);
    form->addRow(tr("Battery"), battery_);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addStretch(1);

    connect(kind_, &QComboBox::currentIndexChanged, this, &LinkPanel::updateKindWidgets);
    connect(refresh_, &QPushButton::clicked, this, &LinkPanel::refreshRequested);
    connect(auto_, &QCheckBox::toggled, this, &LinkPanel::autoConnectToggled);
    connect(connect_, &QPushButton::clicked, this, [this] {
        if (open_)
            emit disconnectRequested();
        else
            emit connectRequested(settings());
    });
    updateKindWidgets();
}

void LinkPanel::updateKindWidgets() {
    const auto kind = static_cast<LinkSettings::Kind>(kind_->currentData().toInt());
    port_->setEnabled(kind == LinkSettings::Kind::Serial);
    refresh_->setEnabled(kind == LinkSettings::Kind::Serial);
    baud_->setEnabled(kind == LinkSettings::Kind::Serial);
    host_->setEnabled(kind == LinkSettings::Kind::Tcp);
    tcp_port_->setEnabled(kind == LinkSettings::Kind::Tcp);
}

LinkSettings LinkPanel::settings() const {
    LinkSettings s;
    s.kind = static_cast<LinkSettings::Kind>(kind_->currentData().toInt());
    s.port = port_->currentText().trimmed();
    s.baud = baud_->currentData().toInt();
    s.host = host_->text().trimmed();
    s.tcp_port = tcp_port_->value();
    s.scenario = scenario_;
    s.seed = seed_;
    return s;
}

void LinkPanel::setSettings(const LinkSettings& s) {
    QSignalBlocker b1(kind_), b2(port_), b3(baud_);
    kind_->setCurrentIndex(kind_->findData(static_cast<int>(s.kind)));
    port_->setCurrentText(s.port);
    const int bi = baud_->findData(s.baud);
    if (bi >= 0) baud_->setCurrentIndex(bi);
    host_->setText(s.host);
    tcp_port_->setValue(s.tcp_port);
    scenario_ = s.scenario;
    seed_ = s.seed;
    updateKindWidgets();
}

void LinkPanel::setPorts(const QStringList& ports) {
    const QString current = port_->currentText();
    QSignalBlocker b(port_);
    port_->clear();
    port_->addItems(ports);
    port_->setCurrentText(current.isEmpty() && !ports.isEmpty() ? ports.front() : current);
}

bool LinkPanel::autoConnect() const {
    return auto_->isChecked();
}
void LinkPanel::setAutoConnect(bool on) {
    QSignalBlocker b(auto_);
    auto_->setChecked(on);
}

void LinkPanel::showStatus(const LinkStatus& s) {
    open_ = s.open;
    connect_->setText(s.open ? tr("Disconnect") : tr("Connect"));
    kind_->setEnabled(!s.open);
    if (s.state == "up")
        lamp_->setColour(QColor(60, 200, 80));
    else if (s.state == "waiting")
        lamp_->setColour(QColor(240, 180, 40));
    else if (s.state == "lost")
        lamp_->setColour(QColor(230, 50, 40));
    else
        lamp_->setOn(false);
    lamp_->setCaption(s.state);
    endpoint_->setText(s.endpoint.isEmpty() ? QStringLiteral("-") : s.endpoint);
    counts_->setText(QStringLiteral("%1 / %2 / %3").arg(s.received).arg(s.lost).arg(s.crc_errors));
    heartbeat_->setText(std::isfinite(s.heartbeat_age_s)
                            ? QStringLiteral("%1 s").arg(s.heartbeat_age_s, 0, 'f', 2)
                            : QStringLiteral("-"));
    robot_state_->setText(s.robot_state.isEmpty() ? QStringLiteral("-") : s.robot_state);
    state_ = s.state;
}

void LinkPanel::showTelemetry(const Telemetry& t) {
    ultrasonic_->setText(metres(t.ultrasonic_m));
    infrared_->setText(metres(t.infrared_m) + QStringLiteral(" (%1 V)").arg(t.infrared_voltage, 0, 'f', 2));
    gyro_->setText(QStringLiteral("%1, %2, %3 rad/s")
                       .arg(t.gyro_rad_s[0], 0, 'f', 2)
                       .arg(t.gyro_rad_s[1], 0, 'f', 2)
                       .arg(t.gyro_rad_s[2], 0, 'f', 2));
    gait_->setText(QStringLiteral("%1  (step %2)").arg(t.gait_phase, 0, 'f', 2).arg(t.step_count));
    battery_->setText(QStringLiteral("%1 V").arg(t.battery_v, 0, 'f', 2));
}

QString LinkPanel::telemetryText() const {
    return ultrasonic_->text();
}
QString LinkPanel::stateText() const {
    return state_;
}
QString LinkPanel::robotStateText() const {
    return robot_state_->text();
}

}  // namespace ers::ui
