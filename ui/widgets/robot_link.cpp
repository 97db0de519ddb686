#include "robot_link.h"

#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>
#include <QSerialPort>
#include <QSerialPortInfo>
#include <QTcpSocket>
#include <cmath>

#if ERS_HAVE_ROBOT_SERVICE
#include "robot_service.hpp"
#endif

namespace ers::ui {

namespace {
constexpr int kTickMs = 20;            // supervisor tick (>= 20 Hz required; 50 Hz here)
constexpr int kStatusEveryTicks = 10;  // status to the panel at 5 Hz
constexpr int kRetryMs = 1000;         // auto-reconnect period
constexpr double kVerdictDistanceStep_m = 0.05;
constexpr std::chrono::milliseconds kVerdictMinPeriod{200};

float zero_if_nan(double v) {
    return std::isfinite(v) ? static_cast<float>(v) : 0.0f;
}

QString robot_state_text(link::RobotState s) {
    switch (s) {
        case link::RobotState::Idle:
            return QObject::tr("idle");
        case link::RobotState::Walking:
            return QObject::tr("walking");
        case link::RobotState::Turning:
            return QObject::tr("turning");
        case link::RobotState::Climbing:
            return QObject::tr("climbing");
        case link::RobotState::Stopped:
            return QObject::tr("stopped");
        case link::RobotState::EmergencyStopped:
            return QObject::tr("EMERGENCY STOP");
        case link::RobotState::FailSafe:
            return QObject::tr("fail-safe stop");
    }
    return {};
}
}  // namespace

link::Command to_link_command(const fusion::Command& c) {
    link::Command m;
    switch (c.action) {
        case fusion::Action::Walk:
            m.kind = link::CommandKind::Walk;
            break;
        case fusion::Action::Stop:
            m.kind = link::CommandKind::Stop;
            break;
        case fusion::Action::AvoidLeft:
            m.kind = link::CommandKind::AvoidLeft;
            break;
        case fusion::Action::AvoidRight:
            m.kind = link::CommandKind::AvoidRight;
            break;
        case fusion::Action::ClimbStairs:
            m.kind = link::CommandKind::ClimbStairs;
            m.stair_height_m = zero_if_nan(c.riser_m);
            m.stair_depth_m = zero_if_nan(c.tread_m);
            m.stair_count = static_cast<std::uint8_t>(std::clamp(c.steps, 0, 255));
            break;
        case fusion::Action::ClimbSlope:
            m.kind = link::CommandKind::ClimbSlope;
            m.slope_deg = zero_if_nan(c.slope_deg);
            break;
    }
    return m;
}

RobotLink::RobotLink(QObject* parent) : QObject(parent) {
    qRegisterMetaType<ers::Telemetry>();
    qRegisterMetaType<ers::ui::LinkStatus>();
    tick_ = new QTimer(this);
    tick_->setInterval(kTickMs);
    connect(tick_, &QTimer::timeout, this, &RobotLink::onTick);
    retry_ = new QTimer(this);
    retry_->setInterval(kRetryMs);
    connect(retry_, &QTimer::timeout, this, [this] {
        if (!wanted_ || device_ || !auto_reconnect_) return;
        openDevice();
    });
}

RobotLink::~RobotLink() {
    close();
}

QStringList RobotLink::availablePorts() {
    QStringList ports;
    for (const auto& info : QSerialPortInfo::availablePorts()) ports << info.systemLocation();
    for (const auto& f : QDir("/dev").entryInfoList({"rfcomm*", "ttyUSB*", "ttyACM*"}, QDir::System))
        if (!ports.contains(f.absoluteFilePath())) ports << f.absoluteFilePath();
    ports.sort();
    return ports;
}

bool RobotLink::open(const LinkSettings& settings) {
    close();
    settings_ = settings;
    wanted_ = true;
    if (settings.kind == LinkSettings::Kind::SimulatedRobot) {
#if ERS_HAVE_ROBOT_SERVICE
        robot_sim::RobotServiceParams rp;
        rp.scenario = settings.scenario.toStdString();
        rp.seed = settings.seed;
        auto svc = robot_sim::RobotService::create(rp, robot_sim::ChannelSpec{});
        if (!svc) {
            wanted_ = false;
            emit message(
                tr("Cannot start the simulated robot: %1").arg(QString::fromStdString(svc.error().what())),
                true);
            return false;
        }
        robot_ = std::move(*svc);
        robot_->start();
        emit message(tr("Simulated robot (%1) on pseudo-terminal %2")
                         .arg(settings.scenario, QString::fromStdString(robot_->endpoint())),
                     false);
#else
        wanted_ = false;
        emit message(tr("This build has no simulated robot (app/robot_sim)"), true);
        return false;
#endif
    }
    const bool ok = openDevice();
    retry_->start();
    return ok;
}

bool RobotLink::openDevice() {
    supervisor_ = std::make_unique<link::LinkSupervisor>(link::SupervisorParams{.role = link::Role::Host});
    supervisor_->set_local_status(manual_ ? link::OperatingMode::Manual : link::OperatingMode::Autonomous,
                                  link::RobotState::Idle);
    link::LinkSupervisor::Handlers h;
    h.on_message = [this](const link::DecodedFrame& f) {
        if (const auto* t = std::get_if<link::Telemetry>(&f.message))
            emit telemetryReceived(link::from_message(*t));
    };
    h.on_heartbeat = [this](const link::Heartbeat& hb) { robot_state_ = robot_state_text(hb.state); };
    h.on_state = [this](link::LinkState s) {
        emit message(tr("Link %1").arg(QString::fromLatin1(link::to_string(s))), s == link::LinkState::Lost);
    };
    h.on_outcome = [this](const link::CommandOutcome& o) {
        if (o.kind != link::CommandOutcome::Kind::Acked)
            emit message(
                tr("%1 #%2 %3 (%4)")
                    .arg(QString::fromLatin1(link::message_name(o.message)))
                    .arg(o.command_id)
                    .arg(o.kind == link::CommandOutcome::Kind::Nacked ? tr("refused") : tr("timed out"))
                    .arg(QString::fromLatin1(link::to_string(o.result))),
                true);
    };
    supervisor_->set_handlers(std::move(h));

    QIODevice* dev = nullptr;
    if (settings_.kind == LinkSettings::Kind::Tcp) {
        auto* sock = new QTcpSocket(this);
        connect(sock, &QTcpSocket::errorOccurred, this, [this, sock] { onDeviceError(sock->errorString()); });
        connect(sock, &QTcpSocket::disconnected, this,
                [this] { onDeviceError(tr("the robot closed the connection")); });
        sock->connectToHost(settings_.host, static_cast<quint16>(settings_.tcp_port));
        endpoint_ = QStringLiteral("%1:%2").arg(settings_.host).arg(settings_.tcp_port);
        dev = sock;
    } else {
        QString name = settings_.port;
#if ERS_HAVE_ROBOT_SERVICE
        if (settings_.kind == LinkSettings::Kind::SimulatedRobot && robot_)
            name = QString::fromStdString(robot_->endpoint());
#endif
        if (settings_.kind == LinkSettings::Kind::Serial && !QFileInfo::exists(name) &&
            !name.startsWith("/dev/")) {
            if (QFileInfo::exists("/dev/" + name)) name = "/dev/" + name;
        }
        if (settings_.kind == LinkSettings::Kind::Serial && !QFileInfo::exists(name) && auto_reconnect_) {
            // A Bluetooth / USB adapter that came back under a new name of the same family.
            const QString family = QFileInfo(name).fileName().remove(QRegularExpression("[0-9]+$"));
            for (const auto& p : availablePorts())
                if (!family.isEmpty() && QFileInfo(p).fileName().startsWith(family)) {
                    emit message(tr("%1 is gone; trying %2").arg(name, p), false);
                    name = p;
                    break;
                }
        }
        auto* port = new QSerialPort(this);
        port->setPortName(name);
        port->setBaudRate(settings_.baud);
        port->setDataBits(QSerialPort::Data8);
        port->setParity(QSerialPort::NoParity);
        port->setStopBits(QSerialPort::OneStop);
        port->setFlowControl(QSerialPort::NoFlowControl);
        if (!port->open(QIODevice::ReadWrite)) {
            const QString err = port->errorString();
            delete port;
            emit message(tr("Cannot open %1: %2").arg(name, err), true);
            endpoint_ = name;
            emit statusChanged(status());
            return false;
        }
        connect(port, &QSerialPort::errorOccurred, this, [this, port](QSerialPort::SerialPortError e) {
            if (e == QSerialPort::ResourceError || e == QSerialPort::PermissionError)
                onDeviceError(port->errorString());
        });
        endpoint_ = name;
        dev = port;
    }
    device_ = dev;
    connect(dev, &QIODevice::readyRead, this, &RobotLink::onReadyRead);
    tick_->start();
    emit message(tr("Link opened: %1").arg(endpoint_), false);
    emit statusChanged(status());
    return true;
}

void RobotLink::closeDevice(const QString& why) {
    tick_->stop();
    if (device_) {
        QIODevice* d = device_;
        device_ = nullptr;
        d->disconnect(this);
        d->close();
        d->deleteLater();
        if (!why.isEmpty()) emit message(why, true);
    }
    emit statusChanged(status());
}

void RobotLink::close() {
    wanted_ = false;
    retry_->stop();
    closeDevice({});
#if ERS_HAVE_ROBOT_SERVICE
    if (robot_) robot_->stop();
#endif
    robot_.reset();
    supervisor_.reset();
    have_last_action_ = false;
    robot_state_.clear();
    emit statusChanged(status());
}

bool RobotLink::isOpen() const {
    return device_ != nullptr;
}

void RobotLink::onDeviceError(const QString& error) {
    if (!device_) return;
    closeDevice(tr("Link to %1 failed: %2%3")
                    .arg(endpoint_, error, auto_reconnect_ ? tr(" (retrying every second)") : QString()));
}

void RobotLink::onReadyRead() {
    if (!device_ || !supervisor_) return;
    const QByteArray bytes = device_->readAll();
    supervisor_->receive(std::span<const std::uint8_t>(
        reinterpret_cast<const std::uint8_t*>(bytes.constData()), static_cast<std::size_t>(bytes.size())));
    flushOutgoing();
}

void RobotLink::flushOutgoing() {
    if (!device_ || !supervisor_ || !supervisor_->has_outgoing()) return;
    auto* sock = qobject_cast<QTcpSocket*>(device_.data());
    if (sock && sock->state() != QAbstractSocket::ConnectedState) return;  // keep it until connected
    const auto out = supervisor_->take_outgoing();
    device_->write(reinterpret_cast<const char*>(out.data()), static_cast<qint64>(out.size()));
}

void RobotLink::onTick() {
    if (!supervisor_) return;
    supervisor_->tick();
    flushOutgoing();
    if (++status_divider_ >= kStatusEveryTicks) {
        status_divider_ = 0;
        emit statusChanged(status());
    }
}

LinkStatus RobotLink::status() const {
    LinkStatus s;
    s.open = device_ != nullptr;
    s.endpoint = endpoint_;
    if (!s.open) {
        s.state = wanted_ ? QStringLiteral("lost") : QStringLiteral("closed");
    }
    if (supervisor_) {
        const auto c = supervisor_->counters();
        if (s.open) s.state = QString::fromLatin1(link::to_string(c.state)).toLower();
        s.received = c.rx.frames;
        s.lost = c.rx.lost_frames;
        s.crc_errors = c.rx.crc_errors;
        s.sent = c.frames_sent;
        s.commands_acked = c.commands_acked;
        s.commands_nacked = c.commands_nacked;
        s.heartbeat_age_s = c.heartbeat_age_s;
        s.rx_bytes_per_s = c.rx_bytes_per_s;
    }
    s.robot_state = robot_state_;
    return s;
}

void RobotLink::submit(const link::Message& m) {
    if (!supervisor_) return;
    emit sent(QString::fromStdString(link::describe(m)));
    flushOutgoing();
}

void RobotLink::sendCommand(const fusion::Command& command) {
    if (!supervisor_) return;
    link::Command m = to_link_command(command);
    m.command_id = supervisor_->send_command(m);
    submit(m);
}

void RobotLink::sendManual(ManualAction action) {
    if (!supervisor_) return;
    link::Command m;
    switch (action) {
        case ManualAction::Walk:
            m.kind = link::CommandKind::Walk;
            break;
        case ManualAction::Stop:
            m.kind = link::CommandKind::Stop;
            break;
        case ManualAction::TurnLeft:
            m.kind = link::CommandKind::Turn;
            m.turn_rate_rad_s = 0.5f;
            break;
        case ManualAction::TurnRight:
            m.kind = link::CommandKind::Turn;
            m.turn_rate_rad_s = -0.5f;
            break;
        case ManualAction::ClimbStairs:
            m.kind = link::CommandKind::ClimbStairs;
            break;
        case ManualAction::ClimbSlope:
            m.kind = link::CommandKind::ClimbSlope;
            break;
        case ManualAction::AvoidLeft:
            m.kind = link::CommandKind::AvoidLeft;
            break;
        case ManualAction::AvoidRight:
            m.kind = link::CommandKind::AvoidRight;
            break;
    }
    if (action == ManualAction::ClimbStairs) {
        // The last verdict's geometry when there is one, else a typical step.
        m.stair_height_m =
            std::isfinite(last_verdict_.geometry.riser_m) ? last_verdict_.geometry.riser_m : 0.15f;
        m.stair_depth_m =
            std::isfinite(last_verdict_.geometry.tread_m) ? last_verdict_.geometry.tread_m : 0.28f;
        m.stair_count =
            static_cast<std::uint8_t>(last_verdict_.geometry.steps > 0 ? last_verdict_.geometry.steps : 3);
    }
    if (action == ManualAction::ClimbSlope)
        m.slope_deg =
            std::isfinite(last_verdict_.geometry.slope_deg) ? last_verdict_.geometry.slope_deg : 10.0f;
    m.command_id = supervisor_->send_command(m);
    submit(m);
}

void RobotLink::sendMode(bool manual) {
    manual_ = manual;
    have_last_action_ = false;  // back in autonomous mode the current command is sent again
    if (!supervisor_) return;
    const auto mode = manual ? link::OperatingMode::Manual : link::OperatingMode::Autonomous;
    supervisor_->set_local_status(mode, link::RobotState::Idle);
    const auto id = supervisor_->send_mode(mode);
    submit(link::Mode{.command_id = id, .mode = mode});
}

void RobotLink::sendEmergencyStop(bool release) {
    have_last_action_ = false;
    if (!supervisor_) {
        emit message(tr("Emergency stop: no robot link open (the pipeline is stopped)"), true);
        return;
    }
    const auto id = supervisor_->send_emergency_stop(release);
    submit(link::EmergencyStop{.command_id = id, .release = release});
}

void RobotLink::forward(const pipeline::FrameResult& r) {
    if (!supervisor_ || !device_) return;
    if (!manual_ && (!have_last_action_ || r.command.action != last_action_)) {
        last_action_ = r.command.action;
        have_last_action_ = true;
        if (!r.command.manual) sendCommand(r.command);
    }
    const auto& v = r.verdict;
    const auto now = std::chrono::steady_clock::now();
    const bool class_changed = v.cls != last_verdict_.cls;
    const bool moved =
        v.distance.valid &&
        (!last_verdict_.distance.valid ||
         std::abs(v.distance.distance_m - last_verdict_.distance.distance_m) > kVerdictDistanceStep_m);
    if ((class_changed || moved) && now - last_verdict_sent_ >= kVerdictMinPeriod) {
        link::Verdict m;
        m.cls = static_cast<link::VerdictClass>(static_cast<int>(v.cls));
        m.climbable = v.climbable;
        m.distance_m = zero_if_nan(v.distance.distance_m);
        m.distance_sigma_m = zero_if_nan(v.distance.sd_m);
        m.height_m = zero_if_nan(v.geometry.height_m);
        m.stair_height_m = zero_if_nan(v.geometry.riser_m);
        m.stair_depth_m = zero_if_nan(v.geometry.tread_m);
        m.stair_count = static_cast<std::uint8_t>(std::clamp(v.geometry.steps, 0, 255));
        m.slope_deg = zero_if_nan(v.geometry.slope_deg);
        supervisor_->send(m);
        flushOutgoing();
        last_verdict_ = v;
        last_verdict_sent_ = now;
    }
}

}  // namespace ers::ui
