#pragma once
// The console's pipeline owner (issue 7, "work off the GUI thread"): opens a source spec into an
// ers::pipeline::Pipeline, runs it on the pipeline's own worker thread, and hands each result to the GUI
// thread through a queued call where the latest frame wins (a result the GUI had no time for is dropped and
// counted). Run-time switches, operator overrides, telemetry and recording pass through it. No widgets: the
// headless console and the benchmark use it as it is.
//   ConsoleController c;  connect(&c, &ConsoleController::frameReady, view, &CameraView::showResult);
//   if (!c.openSource("sim:stairs-ahead")) ...;   // the error went out through message()
//
// Thread-safety: a QObject of the GUI thread; call its members from that thread only.

#include <QObject>
#include <QString>
#include <QTimer>
#include <atomic>
#include <deque>
#include <memory>
#include <mutex>

#include "console_types.h"
#include "fusion/decision.hpp"
#include "pipeline/latest_slot.hpp"
#include "pipeline/pipeline.hpp"
#include "pipeline/recording.hpp"

namespace ers::ui {

/// How sources are opened (kept between sources).
struct ControllerParams {
    double pace_fps = -1.0;  // < 0: the source's own rate (sim 30 fps); 0: as fast as possible
    int max_frames = 0;      // stop after this many frames (0 = until the source ends)
    std::string models_dir;  // empty: the shipped resources/models/obstacles
    int recognize_every = 1;
    bool recognize_async = true;        // the recogniser on its own thread: the view keeps the camera's rate
    bool drive_simulated_robot = true;  // sim: the pipeline's commands move the camera's robot
};

class ConsoleController : public QObject {
    Q_OBJECT
  public:
    explicit ConsoleController(QObject* parent = nullptr);
    ~ConsoleController() override;

    void setParams(const ControllerParams& params) { params_ = params; }
    const ControllerParams& params() const { return params_; }

    /// Stops the current source and opens `spec` (FrameSource specs: sim:..., a video path, cam:N, image
    /// sequence). On failure the error goes out through message() and the previous source stays stopped.
    bool openSource(const QString& spec);
    void stop();
    bool running() const;
    QString sourceSpec() const { return spec_; }
    bool sourceIsSimulation() const;
    bool recognitionAvailable() const;
    QString recognitionError() const;

    // Run-time switches (remembered for the next source too).
    void setTrackingEnabled(bool on);
    void setRecognitionEnabled(bool on);
    bool trackingEnabled() const { return tracking_; }
    bool recognitionEnabled() const { return recognition_; }
    void setTracker(tracking::Method method, int features);
    void setOverride(const fusion::OperatorOverride& o);
    fusion::OperatorOverride overrideState() const { return override_; }
    void setEmergencyStop(bool on);
    /// Telemetry from the robot link. Simulated sources use their own robot's telemetry (it matches the
    /// frames exactly); other sources feed fusion with this.
    void pushTelemetry(const Telemetry& telemetry);

    // Recording (video + JSON lines; core/pipeline/recording.hpp).
    bool startRecording(const QString& dir);
    void stopRecording();
    bool recording() const;
    QString recordingDir() const;
    /// An event into the recording (operator actions, link commands); ignored when not recording.
    void recordEvent(const QString& type, const Json& members);

    RunStats stats() const { return stats_; }

  signals:
    /// A result for the GUI (the newest one; older ones not yet shown were dropped).
    void frameReady(const ers::pipeline::FrameResult& result);
    void sourceOpened(const QString& spec);
    void sourceEnded(const QString& spec);
    void statsChanged(const ers::ui::RunStats& stats);
    /// Something for the operator and the log. `error` marks bad input.
    void message(const QString& text, bool error);

  private:
    void drain();
    void housekeeping();
    pipeline::PipelineParams pipelineParams() const;

    ControllerParams params_;
    std::unique_ptr<pipeline::Pipeline> pipeline_;
    QString spec_;
    bool tracking_ = true;
    bool recognition_ = true;
    tracking::Method method_ = tracking::Method::EgoMotion;
    int features_ = 300;
    fusion::OperatorOverride override_;
    std::atomic<bool> notify_pending_{false};
    // The GUI's own latest-wins hand-off (the pipeline calls its consumer before filling its own slot).
    pipeline::LatestSlot<pipeline::FrameResult> gui_slot_;
    bool ended_reported_ = false;
    mutable std::mutex recorder_mutex_;
    std::shared_ptr<pipeline::RecordingWriter> recorder_;  // the worker adds frames under recorder_mutex_
    QTimer* housekeeping_ = nullptr;
    std::deque<std::pair<std::chrono::steady_clock::time_point, double>> recent_;  // shown: time, total_ms
    RunStats stats_;
};

}  // namespace ers::ui
