#include "console_controller.h"

#include <QDebug>
#include <QMetaObject>

namespace ers::ui {

namespace {
constexpr std::chrono::milliseconds kHousekeepingPeriod{250};
}

ConsoleController::ConsoleController(QObject* parent) : QObject(parent) {
    qRegisterMetaType<ers::pipeline::FrameResult>();
    qRegisterMetaType<ers::ui::RunStats>();
    housekeeping_ = new QTimer(this);
    housekeeping_->setInterval(kHousekeepingPeriod);
    connect(housekeeping_, &QTimer::timeout, this, &ConsoleController::housekeeping);
    housekeeping_->start();
}

ConsoleController::~ConsoleController() {
    stop();
    stopRecording();
}

pipeline::PipelineParams ConsoleController::pipelineParams() const {
    pipeline::PipelineParams p;
    p.tracker_method = method_;
    p.tracker.features = features_;
    p.tracking_enabled = tracking_;
    p.recognition_enabled = recognition_;
    p.models_dir = params_.models_dir;
    p.recognize_every = params_.recognize_every;
    p.recognize_async = params_.recognize_async;
    p.require_models = false;  // missing models: recognition off with a message, never a failed start
    p.pace_fps = params_.pace_fps;
    p.max_frames = params_.max_frames;
    p.drive_simulated_robot = params_.drive_simulated_robot;
    return p;
}

bool ConsoleController::openSource(const QString& spec) {
    stop();
    auto p = pipeline::Pipeline::open(spec.toStdString(), pipelineParams());
    if (!p) {
        emit message(tr("Cannot open source %1: %2").arg(spec, QString::fromStdString(p.error().what())),
                     true);
        return false;
    }
    pipeline_ = std::move(*p);
    spec_ = spec;
    ended_reported_ = false;
    recent_.clear();
    pipeline_->set_override(override_);
    if (!pipeline_->recognition_available())
        emit message(tr("Recognition disabled: %1").arg(recognitionError()), true);
    notify_pending_ = false;
    // The consumer runs on the worker thread: it only schedules drain() on the GUI thread, once per batch,
    // so a busy GUI never queues up stale frames (the pipeline's slot keeps the newest, counts the rest).
    pipeline_->start([this](const pipeline::FrameResult& r) {
        {
            std::lock_guard<std::mutex> lock(recorder_mutex_);
            if (recorder_) recorder_->add_frame(r);
        }
        gui_slot_.put(r);
        if (!notify_pending_.exchange(true))
            QMetaObject::invokeMethod(this, &ConsoleController::drain, Qt::QueuedConnection);
    });
    emit sourceOpened(spec);
    emit message(tr("Source %1 (%2x%3, %4 fps)")
                     .arg(spec)
                     .arg(pipeline_->source().size().width)
                     .arg(pipeline_->source().size().height)
                     .arg(pipeline_->source().fps(), 0, 'f', 1),
                 false);
    return true;
}

void ConsoleController::stop() {
    if (pipeline_) pipeline_->stop();
    gui_slot_.take();  // a result of the stopped source is never shown after it
}

bool ConsoleController::running() const {
    return pipeline_ && pipeline_->running();
}

bool ConsoleController::sourceIsSimulation() const {
    return pipeline_ && pipeline_->source().kind() == pipeline::SourceKind::Simulation;
}

bool ConsoleController::recognitionAvailable() const {
    return pipeline_ && pipeline_->recognition_available();
}

QString ConsoleController::recognitionError() const {
    return pipeline_ ? QString::fromStdString(pipeline_->recognition_error()) : QString();
}

void ConsoleController::drain() {
    notify_pending_ = false;
    if (!pipeline_) return;
    auto r = gui_slot_.take();
    if (!r) return;
    const auto now = std::chrono::steady_clock::now();
    recent_.emplace_back(now, r->ms.total_ms);
    while (!recent_.empty() && now - recent_.front().first > std::chrono::seconds(1)) recent_.pop_front();
    stats_.latency_ms = std::chrono::duration<double, std::milli>(now - r->captured).count();
    emit frameReady(*r);
}

void ConsoleController::housekeeping() {
    {
        std::lock_guard<std::mutex> lock(recorder_mutex_);
        if (recorder_) recorder_->maybe_flush();
    }
    if (!pipeline_) return;
    const auto now = std::chrono::steady_clock::now();
    while (!recent_.empty() && now - recent_.front().first > std::chrono::seconds(1)) recent_.pop_front();
    double sum = 0;
    for (const auto& [t, ms] : recent_) sum += ms;
    stats_.fps = static_cast<double>(recent_.size());
    stats_.ms_per_frame = recent_.empty() ? 0.0 : sum / static_cast<double>(recent_.size());
    stats_.frames = pipeline_->frames_processed();
    stats_.dropped = gui_slot_.dropped();
    emit statsChanged(stats_);
    if (!ended_reported_ && pipeline_->finished()) {
        ended_reported_ = true;
        drain();  // the very last result
        emit message(tr("Source %1 ended after %2 frames").arg(spec_).arg(stats_.frames), false);
        emit sourceEnded(spec_);
    }
}

void ConsoleController::setTrackingEnabled(bool on) {
    tracking_ = on;
    if (pipeline_) pipeline_->set_tracking_enabled(on);
    Json j = Json::object();
    j["action"] = on ? "tracking_on" : "tracking_off";
    recordEvent("operator", j);
}

void ConsoleController::setRecognitionEnabled(bool on) {
    recognition_ = on;
    if (pipeline_) pipeline_->set_recognition_enabled(on);
    Json j = Json::object();
    j["action"] = on ? "recognition_on" : "recognition_off";
    recordEvent("operator", j);
}

void ConsoleController::setTracker(tracking::Method method, int features) {
    method_ = method;
    features_ = features;
    if (!pipeline_) return;
    tracking::TrackerParams tp = pipeline_->params().tracker;
    tp.features = features;
    if (auto st = pipeline_->set_tracker(method, tp); !st)
        emit message(tr("Tracker not changed: %1").arg(QString::fromStdString(st.error().what())), true);
}

void ConsoleController::setOverride(const fusion::OperatorOverride& o) {
    override_ = o;
    if (pipeline_) pipeline_->set_override(o);
}

void ConsoleController::setEmergencyStop(bool on) {
    override_.emergency_stop = on;
    if (pipeline_) pipeline_->emergency_stop(on);
}

void ConsoleController::pushTelemetry(const Telemetry& telemetry) {
    if (pipeline_ && !sourceIsSimulation()) pipeline_->push_telemetry(telemetry);
    std::lock_guard<std::mutex> lock(recorder_mutex_);
    if (recorder_) recorder_->add_telemetry(telemetry, "link");
}

bool ConsoleController::startRecording(const QString& dir) {
    stopRecording();
    pipeline::RecordingHeader h;
    h.source = spec_.toStdString();
    if (pipeline_) {
        h.fps = pipeline_->source().fps() > 0 ? pipeline_->source().fps() : 30.0;
        h.size = pipeline_->source().size();
    }
    auto w = pipeline::RecordingWriter::create(dir.toStdString(), h);
    if (!w) {
        emit message(tr("Cannot record: %1").arg(QString::fromStdString(w.error().what())), true);
        return false;
    }
    std::lock_guard<std::mutex> lock(recorder_mutex_);
    recorder_ = std::shared_ptr<pipeline::RecordingWriter>(std::move(*w));
    emit message(tr("Recording to %1").arg(dir), false);
    return true;
}

void ConsoleController::stopRecording() {
    std::shared_ptr<pipeline::RecordingWriter> r;
    {
        std::lock_guard<std::mutex> lock(recorder_mutex_);
        r = std::move(recorder_);
        recorder_.reset();
    }
    if (r) {
        r->close();
        emit message(
            tr("Recording saved: %1 (%2 frames)").arg(QString::fromStdString(r->dir())).arg(r->frames()),
            false);
    }
}

bool ConsoleController::recording() const {
    std::lock_guard<std::mutex> lock(recorder_mutex_);
    return recorder_ != nullptr;
}

QString ConsoleController::recordingDir() const {
    std::lock_guard<std::mutex> lock(recorder_mutex_);
    return recorder_ ? QString::fromStdString(recorder_->dir()) : QString();
}

void ConsoleController::recordEvent(const QString& type, const Json& members) {
    std::lock_guard<std::mutex> lock(recorder_mutex_);
    if (recorder_) recorder_->add_event(type.toStdString(), members);
}

}  // namespace ers::ui
