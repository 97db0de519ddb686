#include "transport/robot_link.hpp"

#include <QMetaType>

#include "transport/port_discovery.hpp"

Q_DECLARE_METATYPE(ers::Telemetry)
Q_DECLARE_METATYPE(ers::link::Telemetry)
Q_DECLARE_METATYPE(ers::link::Heartbeat)
Q_DECLARE_METATYPE(ers::link::Verdict)
Q_DECLARE_METATYPE(ers::link::Command)
Q_DECLARE_METATYPE(ers::link::LinkState)
Q_DECLARE_METATYPE(ers::link::OperatingMode)
Q_DECLARE_METATYPE(ers::link::CommandOutcome)
Q_DECLARE_METATYPE(ers::link::LinkCounters)
Q_DECLARE_METATYPE(ers::transport::SerialSettings)
Q_DECLARE_METATYPE(ers::transport::TcpSettings)

namespace ers::transport {

void registerLinkMetaTypes() {
    qRegisterMetaType<ers::Telemetry>("ers::Telemetry");
    qRegisterMetaType<ers::link::Telemetry>("ers::link::Telemetry");
    qRegisterMetaType<ers::link::Heartbeat>("ers::link::Heartbeat");
    qRegisterMetaType<ers::link::Verdict>("ers::link::Verdict");
    qRegisterMetaType<ers::link::Command>("ers::link::Command");
    qRegisterMetaType<ers::link::LinkState>("ers::link::LinkState");
    qRegisterMetaType<ers::link::OperatingMode>("ers::link::OperatingMode");
    qRegisterMetaType<ers::link::CommandOutcome>("ers::link::CommandOutcome");
    qRegisterMetaType<ers::link::LinkCounters>("ers::link::LinkCounters");
    qRegisterMetaType<ers::transport::SerialSettings>("ers::transport::SerialSettings");
    qRegisterMetaType<ers::transport::TcpSettings>("ers::transport::TcpSettings");
}

RobotLink::RobotLink(QObject* parent, link::SupervisorParams params) : QObject(parent) {
    registerLinkMetaTypes();
    params.role = link::Role::Host;
    supervisor_ = std::make_unique<link::LinkSupervisor>(params);
    supervisor_->set_handlers({
        .on_message =
            [this](const link::DecodedFrame& f) {
                if (auto* t = std::get_if<link::Telemetry>(&f.message)) {
                    last_telemetry_ = link::from_message(*t);
                    emit telemetryReceived(last_telemetry_, *t);
                } else if (auto* v = std::get_if<link::Verdict>(&f.message)) {
                    emit verdictEchoed(*v);
                }
            },
        .on_state =
            [this](link::LinkState s) {
                if (s == link::LinkState::Lost) lost_since_.start();
                emit linkStateChanged(s);
            },
        .on_outcome = [this](const link::CommandOutcome& o) { emit commandOutcome(o); },
        .on_heartbeat =
            [this](const link::Heartbeat& hb) {
                last_heartbeat_ = hb;
                emit heartbeatReceived(hb);
            },
    });
    tick_timer_.setInterval(kTickInterval);
    tick_timer_.setTimerType(Qt::PreciseTimer);
    connect(&tick_timer_, &QTimer::timeout, this, &RobotLink::onTick);
    counters_timer_.setInterval(kCountersInterval);
    connect(&counters_timer_, &QTimer::timeout, this,
            [this] { emit countersUpdated(supervisor_->counters()); });
    tick_timer_.start();
    counters_timer_.start();
}

RobotLink::~RobotLink() {
    if (transport_) {
        transport_->disconnect(this);
        transport_->close();
    }
}

QStringList RobotLink::availablePorts() {
    return ers::transport::availablePorts();
}

SerialSettings RobotLink::serialSettings() const {
    if (auto* serial = dynamic_cast<SerialTransport*>(transport_.get())) return serial->settings();
    return {};
}

void RobotLink::attach(std::unique_ptr<Transport> transport) {
    disconnectLink();
    transport_ = std::move(transport);
    connect(transport_.get(), &Transport::bytesReceived, this, &RobotLink::onBytes);
    connect(transport_.get(), &Transport::opened, this, [this](const QString& endpoint) {
        supervisor_->reset_input();
        emit transportOpened(endpoint);
    });
    connect(transport_.get(), &Transport::closed, this, &RobotLink::transportClosed);
    connect(transport_.get(), &Transport::errorOccurred, this, &RobotLink::errorOccurred);
}

bool RobotLink::connectSerial(const SerialSettings& settings) {
    attach(std::make_unique<SerialTransport>(settings));
    return transport_->open();
}

bool RobotLink::connectTcp(const TcpSettings& settings) {
    attach(std::make_unique<TcpTransport>(settings));
    return transport_->open();
}

void RobotLink::disconnectLink() {
    if (!transport_) return;
    transport_->close();
    transport_->disconnect(this);
    transport_.reset();
}

quint16 RobotLink::sendCommand(const link::Command& command) {
    auto id = supervisor_->send_command(command);
    flush();
    return id;
}

quint16 RobotLink::setMode(link::OperatingMode mode) {
    supervisor_->set_local_status(mode, link::RobotState::Idle);  // our heartbeats carry the mode too
    auto id = supervisor_->send_mode(mode);
    flush();
    return id;
}

quint16 RobotLink::emergencyStop() {
    auto id = supervisor_->send_emergency_stop(false);
    flush();
    return id;
}

quint16 RobotLink::releaseEmergencyStop() {
    auto id = supervisor_->send_emergency_stop(true);
    flush();
    return id;
}

void RobotLink::sendVerdict(const link::Verdict& verdict) {
    supervisor_->send(verdict);
    flush();
}

bool RobotLink::setRawLog(const QString& path) {
    if (path.isEmpty()) {
        raw_log_.close();
        return true;
    }
    auto status = raw_log_.open(path.toStdString());
    if (!status) emit errorOccurred(QString::fromStdString(status.error().what()));
    return status.ok();
}

void RobotLink::onBytes(const QByteArray& bytes) {
    std::span<const std::uint8_t> span(reinterpret_cast<const std::uint8_t*>(bytes.constData()),
                                       static_cast<std::size_t>(bytes.size()));
    raw_log_.write(supervisor_->now(), link::Direction::Rx, span);
    supervisor_->receive(span);
    flush();  // acks and anything the handlers queued go out at once
}

void RobotLink::flush() {
    auto out = supervisor_->take_outgoing();
    if (out.empty() || transmit_paused_) return;
    raw_log_.write(supervisor_->now(), link::Direction::Tx, out);
    if (transport_) {
        transport_->write(
            QByteArray(reinterpret_cast<const char*>(out.data()), static_cast<qsizetype>(out.size())));
    }
}

void RobotLink::onTick() {
    supervisor_->tick();
    flush();
    // Heartbeats gone though the port looks open (a pty whose robot restarted behind a symlink, a Bluetooth
    // link the OS still calls up): cycle the port now and then.
    if (transport_ && supervisor_->state() == link::LinkState::Lost && lost_since_.isValid() &&
        lost_since_.elapsed() >= kReopenAfterLoss.count()) {
        transport_->reopen();
        lost_since_.start();
    }
}

}  // namespace ers::transport
