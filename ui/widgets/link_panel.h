#pragma once
// The Robot link panel (issue 7): where the robot is (the in-process simulated robot over a pty, a serial
// port from the list with refresh and baud, or TCP), connect / disconnect, auto-connect, a state lamp, the
// received / lost / CRC-error counts, the heartbeat age and the live telemetry (ultrasonic, infrared, gyro,
// gait phase, battery). Like Qt's terminal example it returns a LinkSettings value and never touches a port.
//   connect(panel, &LinkPanel::connectRequested, link, &RobotLink::open);

#include <QStringList>
#include <QWidget>

#include "common/telemetry.hpp"
#include "console_types.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;

namespace ers::ui {

class Lamp;

class LinkPanel : public QWidget {
    Q_OBJECT
  public:
    explicit LinkPanel(QWidget* parent = nullptr);

    LinkSettings settings() const;
    void setSettings(const LinkSettings& s);  // without emitting
    void setPorts(const QStringList& ports);
    bool autoConnect() const;
    void setAutoConnect(bool on);

    void showStatus(const LinkStatus& status);
    void showTelemetry(const Telemetry& telemetry);

    // For tests.
    QString telemetryText() const;
    QString stateText() const;
    QString robotStateText() const;  // the robot's own state ("walking", "stopped (blocked)")
    QPushButton* connectButton() const { return connect_; }

  signals:
    void connectRequested(const ers::ui::LinkSettings& settings);
    void disconnectRequested();
    void refreshRequested();
    void autoConnectToggled(bool on);

  private:
    void updateKindWidgets();

    QComboBox* kind_ = nullptr;
    QComboBox* port_ = nullptr;
    QPushButton* refresh_ = nullptr;
    QComboBox* baud_ = nullptr;
    QLineEdit* host_ = nullptr;
    QSpinBox* tcp_port_ = nullptr;
    QPushButton* connect_ = nullptr;
    QCheckBox* auto_ = nullptr;
    Lamp* lamp_ = nullptr;
    QLabel* endpoint_ = nullptr;
    QLabel* counts_ = nullptr;
    QLabel* heartbeat_ = nullptr;
    QLabel* robot_state_ = nullptr;
    QLabel* ultrasonic_ = nullptr;
    QLabel* infrared_ = nullptr;
    QLabel* gyro_ = nullptr;
    QLabel* gait_ = nullptr;
    QLabel* battery_ = nullptr;
    bool open_ = false;
    QString state_ = "closed";
    QString scenario_ = "open-floor";
    std::uint64_t seed_ = 1;
};

}  // namespace ers::ui
