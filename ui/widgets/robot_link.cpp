#include "robot_link.h"

#include <QFileInfo>
#include <cmath>

#if ERS_HAVE_ROBOT_SERVICE
#include "robot_service.hpp"
#endif

namespace ers::ui {

namespace {
constexpr std::chrono::milliseconds kStatusInterval{200};  // status to the panel at 5 Hz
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

RobotLink::RobotLink(QObject* parent) : QObject(parent), link_(this) {
    qRegisterMetaType<ers::Telemetry>();
    qRegisterMetaType<ers::ui::LinkStatus>();
    connect(&link_, &transport::RobotLink::telemetryReceived, this,
            [this](const ers::Telemetry& t, const link::Telemetry&) {
                // A bump is news for the operator: once per bump, not on every sample that repeats it.
                if (t.blocked && !blocked_)
                    emit message(tr("Robot blocked: it stopped against something in its way"), true);
                blocked_ = t.blocked;
                emit telemetryReceived(t);
            });
    connect(&link_, &transport::RobotLink::heartbeatReceived, this,
            [this](const link::Heartbeat& hb) { robot_state_ = robot_state_text(hb.state); });
    connect(&link_, &transport::RobotLink::linkStateChanged, this, [this](link::LinkState s) {
        emit message(tr("Link %1").arg(QString::fromLatin1(link::to_string(s))), s == link::LinkState::Lost);
        emit statusChanged(status());
    });
    connect(&link_, &transport::RobotLink::commandOutcome, this, [this](const link::CommandOutcome& o) {
        if (o.kind == link::CommandOutcome::Kind::Acked) return;
        emit message(tr("%1 #%2 %3 (%4)")
                         .arg(QString::fromLatin1(link::message_name(o.message)))
                         .arg(o.command_id)
                         .arg(o.kind == link::CommandOutcome::Kind::Nacked ? tr("refused") : tr("timed out"))
                         .arg(QString::fromLatin1(link::to_string(o.result))),
                     true);
    });
    connect(&link_, &transport::RobotLink::transportOpened, this, [this](const QString& endpoint) {
        endpoint_ = endpoint;
        emit message(tr("Link opened: %1").arg(endpoint), false);
        emit statusChanged(status());
    });
    connect(&link_, &transport::RobotLink::transportClosed, this, [this](const QString& why) {
        if (!wanted_) return;
        emit message(tr("Link to %1 closed: %2%3")
                         .arg(endpoint_, why, auto_reconnect_ ? tr(" (retrying every second)") : QString()),
                     true);
        emit statusChanged(status());
    });
    connect(&link_, &transport::RobotLink::errorOccurred, this,
            [this](const QString& error) { emit message(error, true); });
    status_timer_.setInterval(kStatusInterval);
    connect(&status_timer_, &QTimer::timeout, this, [this] { emit statusChanged(status()); });
}

RobotLink::~RobotLink() {
    close();
}

QStringList RobotLink::availablePorts() {
    return transport::RobotLink::availablePorts();
}

bool RobotLink::open(const LinkSettings& settings) {
    close();
    settings_ = settings;
    wanted_ = true;
    bool ok = false;
    if (settings.kind == LinkSettings::Kind::Tcp) {
        endpoint_ = QStringLiteral("%1:%2").arg(settings.host).arg(settings.tcp_port);
        ok = link_.connectTcp(
            {.host = settings.host, .port = settings.tcp_port, .auto_reconnect = auto_reconnect_});
    } else {
        QString device = settings.port;
        if (settings.kind == LinkSettings::Kind::SimulatedRobot) {
#if ERS_HAVE_ROBOT_SERVICE
            robot_sim::RobotServiceParams rp;
            rp.scenario = settings.scenario.toStdString();
            rp.seed = settings.seed;
            auto svc = robot_sim::RobotService::create(rp, robot_sim::ChannelSpec{});
            if (!svc) {
                wanted_ = false;
                emit message(tr("Cannot start the simulated robot: %1")
                                 .arg(QString::fromStdString(svc.error().what())),
                             true);
                return false;
            }
            robot_ = std::move(*svc);
            robot_->start();
            device = QString::fromStdString(robot_->endpoint());
            emit message(tr("Simulated robot (%1) on pseudo-terminal %2").arg(settings.scenario, device),
                         false);
#else
            wanted_ = false;
            emit message(tr("This build has no simulated robot (app/robot_sim)"), true);
            return false;
#endif
        } else if (!QFileInfo::exists(device) && !device.startsWith('/') &&
                   QFileInfo::exists("/dev/" + device)) {
            device = "/dev/" + device;  // "ttyUSB0" as the operator typed it
        }
        endpoint_ = device;
        ok = link_.connectSerial({.device = device,
                                  .baud = settings.baud,
                                  .auto_reconnect = auto_reconnect_,
                                  .follow_renamed_device = auto_reconnect_});
    }
    status_timer_.start();
    emit statusChanged(status());
    return ok;
}

void RobotLink::close() {
    const bool was_wanted = wanted_;
    wanted_ = false;
    link_.disconnectLink();
    status_timer_.stop();
#if ERS_HAVE_ROBOT_SERVICE
    if (robot_) robot_->stop();
#endif
    robot_.reset();
    have_last_action_ = false;
    robot_state_.clear();
    blocked_ = false;
    if (was_wanted) emit statusChanged(status());
}

bool RobotLink::isOpen() const {
    return link_.transportOpen();
}

LinkStatus RobotLink::status() const {
    LinkStatus s;
    s.open = link_.transportOpen();
    s.endpoint = link_.endpoint().isEmpty() ? endpoint_ : link_.endpoint();
    const auto c = link_.counters();
    if (s.open)
        s.state = QString::fromLatin1(link::to_string(c.state)).toLower();
    else
        s.state = wanted_ ? QStringLiteral("lost") : QStringLiteral("closed");
    if (wanted_) {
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
    if (blocked_ && !s.robot_state.isEmpty()) s.robot_state += tr(" (blocked)");
    return s;
}

void RobotLink::submit(const link::Message& m) {
    emit sent(QString::fromStdString(link::describe(m)));
}

quint16 RobotLink::send(const link::Command& command) {
    link::Command m = command;
    m.command_id = link_.sendCommand(command);
    submit(m);
    return m.command_id;
}

void RobotLink::sendCommand(const fusion::Command& command) {
    if (!wanted_) return;
    send(to_link_command(command));
}

void RobotLink::sendManual(ManualAction action) {
    if (!wanted_) return;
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
    send(m);
}

void RobotLink::sendMode(bool manual) {
    manual_ = manual;
    have_last_action_ = false;  // back in autonomous mode the current command is sent again
    if (!wanted_) return;
    const auto mode = manual ? link::OperatingMode::Manual : link::OperatingMode::Autonomous;
    const auto id = link_.setMode(mode);
    submit(link::Mode{.command_id = id, .mode = mode});
}

void RobotLink::sendEmergencyStop(bool release) {
    have_last_action_ = false;
    if (!wanted_) {
        emit message(tr("Emergency stop: no robot link open (the pipeline is stopped)"), true);
        return;
    }
    const auto id = release ? link_.releaseEmergencyStop() : link_.emergencyStop();
    submit(link::EmergencyStop{.command_id = id, .release = release});
}

void RobotLink::forward(const pipeline::FrameResult& r) {
    if (!wanted_ || !link_.transportOpen()) return;
    if (!manual_ &&
        (!have_last_action_ || r.command.action != last_action_ || r.command.renewal != last_renewal_)) {
        last_action_ = r.command.action;
        last_renewal_ = r.command.renewal;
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
        link_.sendVerdict(m);
        last_verdict_ = v;
        last_verdict_sent_ = now;
    }
}

}  // namespace ers::ui
