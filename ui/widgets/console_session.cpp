#include "console_session.h"

#include "pipeline/recording.hpp"

namespace ers::ui {

QString scenario_spec(const QString& scenario, std::uint64_t seed) {
    return QStringLiteral("sim:%1,seed=%2").arg(scenario).arg(seed);
}

ConsoleSession::ConsoleSession(QObject* parent) : QObject(parent) {
    connect(&link_, &RobotLink::telemetryReceived, &controller_, &ConsoleController::pushTelemetry);
    connect(&controller_, &ConsoleController::frameReady, &link_, &RobotLink::forward);
    connect(&link_, &RobotLink::sent, this, [this](const QString& description) {
        Json j = Json::object();
        j["sent"] = description.toStdString();
        controller_.recordEvent("command", j);
    });
    connect(&controller_, &ConsoleController::message, this, &ConsoleSession::message);
    connect(&link_, &RobotLink::message, this, &ConsoleSession::message);
}

bool ConsoleSession::openScenario(const QString& scenario, std::uint64_t seed, bool connect_robot) {
    const bool ok = controller_.openSource(scenario_spec(scenario, seed));
    if (ok && connect_robot) {
        LinkSettings s = link_.settings();
        if (s.kind == LinkSettings::Kind::SimulatedRobot || !link_.isOpen()) {
            s.kind = LinkSettings::Kind::SimulatedRobot;
            s.scenario = scenario;
            s.seed = seed;
            link_.open(s);
        }
    }
    if (ok && estop_) controller_.setEmergencyStop(true);
    return ok;
}

bool ConsoleSession::openSource(const QString& spec) {
    const bool ok = controller_.openSource(spec);
    if (ok && estop_) controller_.setEmergencyStop(true);
    return ok;
}

bool ConsoleSession::openRecording(const QString& dir) {
    auto rec = pipeline::load_recording(dir.toStdString());
    if (!rec) {
        emit message(tr("Cannot replay: %1").arg(QString::fromStdString(rec.error().what())), true);
        return false;
    }
    QStringList counts;
    for (const auto& [type, n] : rec->counts)
        counts << QStringLiteral("%1 %2").arg(n).arg(QString::fromStdString(type));
    emit message(tr("Replaying %1 (recorded from %2, %3 s%4): %5")
                     .arg(dir, QString::fromStdString(rec->header.source))
                     .arg(rec->duration_s, 0, 'f', 1)
                     .arg(rec->complete ? QString() : tr(", not closed cleanly"))
                     .arg(counts.join(", ")),
                 false);
    for (const auto& e : rec->events) {
        const auto type = e.at("type").as_string();
        if (type == "operator" || type == "command")
            emit message(tr("  recorded at %1 s: %2")
                             .arg(e.at("t").as_number(), 0, 'f', 2)
                             .arg(QString::fromStdString(e.dump())),
                         false);
    }
    return controller_.openSource(QString::fromStdString(rec->video_path));
}

void ConsoleSession::recordOperator(const QString& action, const Json& extra) {
    Json j = extra.is_object() ? extra : Json::object();
    j["action"] = action.toStdString();
    controller_.recordEvent("operator", j);
}

void ConsoleSession::emergencyStop() {
    estop_ = true;
    controller_.setEmergencyStop(true);
    link_.sendEmergencyStop(false);
    recordOperator("emergency_stop");
    emit message(tr("EMERGENCY STOP"), true);
    emit emergencyStopChanged(true);
}

void ConsoleSession::releaseEmergencyStop() {
    estop_ = false;
    controller_.setEmergencyStop(false);
    link_.sendEmergencyStop(true);
    recordOperator("emergency_stop_release");
    emit message(tr("Emergency stop released"), false);
    emit emergencyStopChanged(false);
}

void ConsoleSession::setManual(bool manual) {
    auto o = controller_.overrideState();
    o.manual = manual;
    o.manual_action = fusion::Action::Stop;
    controller_.setOverride(o);
    link_.sendMode(manual);
    if (manual) link_.sendManual(ManualAction::Stop);
    recordOperator(manual ? "manual_mode" : "autonomous_mode");
}

void ConsoleSession::manualAction(ManualAction action) {
    auto o = controller_.overrideState();
    if (!o.manual) {
        emit message(tr("Switch to manual mode first"), true);
        return;
    }
    switch (action) {
        case ManualAction::Walk:
            o.manual_action = fusion::Action::Walk;
            break;
        case ManualAction::Stop:
        case ManualAction::TurnLeft:
        case ManualAction::TurnRight:
            o.manual_action = fusion::Action::Stop;
            break;  // turning on the spot
        case ManualAction::ClimbStairs:
            o.manual_action = fusion::Action::ClimbStairs;
            break;
        case ManualAction::ClimbSlope:
            o.manual_action = fusion::Action::ClimbSlope;
            break;
        case ManualAction::AvoidLeft:
            o.manual_action = fusion::Action::AvoidLeft;
            break;
        case ManualAction::AvoidRight:
            o.manual_action = fusion::Action::AvoidRight;
            break;
    }
    controller_.setOverride(o);
    link_.sendManual(action);
    recordOperator(QStringLiteral("manual_") + QString::fromLatin1(to_string(action)));
}

void ConsoleSession::forceClass(std::optional<fusion::ObstacleClass> cls) {
    auto o = controller_.overrideState();
    o.forced_class = cls;
    controller_.setOverride(o);
    Json j = Json::object();
    j["class"] = cls ? fusion::to_string(*cls) : "recogniser";
    recordOperator("force_verdict", j);
}

}  // namespace ers::ui
