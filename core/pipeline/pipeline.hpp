#pragma once
// The headless ERS pipeline (paper Fig. 1 and 2): frame source -> moving-object tracker and obstacle
// recogniser (each switchable at run time; the recogniser may run every k-th frame, as paper 3.2.2 notes it
// only has to) -> fusion of the obstacle distance with the latest telemetry, obstacle geometry -> verdict and
// walking command. Per-stage timings for every frame. Qt-free: the console (issue 7) and `ers run` drive it.
//   auto p = Pipeline::open("sim:stairs-ahead,seed=3", PipelineParams{});
//   if (!p) { std::cerr << p.error().what() << "\n"; return 2; }
//   while (auto r = (*p)->step()) std::cout << to_json(*r).dump() << "\n";      // synchronous (CLI)
//   (*p)->start([](const FrameResult& r) { ... });  auto latest = (*p)->take_latest();  // worker thread

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common/camera.hpp"
#include "common/json.hpp"
#include "common/result.hpp"
#include "common/telemetry.hpp"
#include "fusion/camera_distance.hpp"
#include "fusion/decision.hpp"
#include "fusion/distance_filter.hpp"
#include "fusion/mover_on_floor.hpp"
#include "fusion/obstacle_fusion.hpp"
#include "fusion/verdict.hpp"
#include "pipeline/frame_source.hpp"
#include "pipeline/latest_slot.hpp"
#include "sim/ground_truth.hpp"
#include "tracking/tracker.hpp"

namespace ers::pipeline {

struct PipelineParams {
    // --- Tracking (paper 2.2) ---
    tracking::Method tracker_method = tracking::Method::EgoMotion;
    tracking::TrackerParams tracker;  // features, clusters, ...
    bool tracking_enabled = true;
    /// Give the egomotion tracker the camera's rotation between frames from the telemetry's gyro
    /// (tracking::gyro_rotation, Tracker::set_rotation_prior), on frames whose interval the samples cover:
    /// where movers crowd the image its own background fit takes their motion for the head's yaw (docs/
    /// tracking.md, session 9). Without telemetry, or with samples on another clock, nothing changes.
    bool gyro_prior = true;
    // --- Recognition (paper 2.3) ---
    std::string models_dir;   // model bundle directory; empty: the shipped resources/models/obstacles
    int recognize_every = 1;  // run the recogniser on every k-th frame (>= 1); between runs the last
                              // result is reused (RecognitionOutput::age_frames says how old)
    bool recognition_enabled = true;
    /// Run the recogniser on a thread of its own, on the newest frame whenever it is free, instead of inside
    /// the frame's step: the frame rate then follows the tracker, and each frame carries the newest finished
    /// answer (RecognitionOutput::age_frames says how many frames old its image is). For the console on a
    /// multi-core machine; off for `ers run`, whose output must not depend on timing.
    bool recognize_async = false;
    bool require_models = true;  // true: a missing / bad bundle fails open(); false: recognition is off
    /// Give the recogniser the camera's view (intrinsics, the mount's height and the head's attitude from the
    /// newest telemetry) so that detections whose base lies above the floor row at the bundle's gate distance
    /// (beyond the 3 m range: mostly the floor meeting the far background) are dropped. Only with telemetry:
    /// without an attitude the pitch of a hand-held or unknown camera is a guess, and no gate is used.
    bool recognition_gate = true;
    // --- Fusion and decision (paper 2.1, 2.3.4) ---
    bool fusion_enabled = true;
    fusion::DistanceFilterParams distance;
    fusion::GroundPlaneParams ground;
    fusion::DecisionParams decision;
    /// The obstacle track's memory (ObstacleFusionParams::track_class_window / persist_frames); false: the
    /// verdict follows the recogniser frame by frame and a lost obstacle is forgotten after 6 frames.
    bool track_memory = true;
    /// fusion::ObstacleFusionParams switches by name, "NAME=on,NAME=off" (fusion::set_fusion_switches; empty:
    /// the defaults). open() fails on a name it does not know.
    std::string fusion_switches;
    CameraMount mount;  // camera height / pitch / hfov for non-simulated sources (sim: the scenario's own)
    bool use_source_telemetry = true;    // sim: the simulated robot's telemetry feeds fusion
    bool drive_simulated_robot = false;  // sim: send each command to the robot (closed loop; the frames then
                                         // differ from `ers simulate`'s)
    // --- Worker thread ---
    double pace_fps =
        0.0;             // worker: 0 = as fast as possible, > 0 = at most this rate, < 0 = the source's fps
    int max_frames = 0;  // stop after this many frames (0 = until the source ends)
};

/// The recogniser's answer for a frame (paper 2.3: cascade ROI, PCA, hierarchical SVM).
struct RecognitionOutput {
    bool ran = false;        // the recogniser ran on this very frame
    bool available = false;  // a model bundle is loaded
    bool detected = false;   // an obstacle ROI was found
    cv::Rect roi;            // image pixels
    fusion::ObstacleClass cls = fusion::ObstacleClass::None;
    bool climbable = false;
    double score = 0.0;
    int age_frames = 0;     // frames since this answer was computed (0 when ran)
    int source_frame = -1;  // the frame the answer was computed on
};

/// Milliseconds spent per stage on this frame (wall clock, steady_clock).
struct StageTimes {
    double track_ms = 0.0;
    double recognize_ms = 0.0;  // recognize_async: the answer that arrived with this frame (run in parallel,
                                // not part of total_ms)
    double fuse_ms = 0.0;       // distance filter, geometry and decision
    double total_ms = 0.0;      // from the frame read to the result, all stages (and the read itself)
};

/// Everything the pipeline made of one frame. `image` is the very frame the overlays belong to (a shared
/// cv::Mat the pipeline never writes again).
struct FrameResult {
    int frame = -1;  // 0-based index in the source
    double t = 0.0;  // source time in seconds (sim time; index / fps for files and cameras)
    cv::Mat image;   // CV_8UC3 BGR
    std::chrono::steady_clock::time_point captured;  // when the frame was read (latency measurement)
    std::chrono::steady_clock::time_point finished;  // when the result was complete
    bool tracking_ran = false;
    tracking::TrackResult tracking;  // flow vectors with cluster labels, objects with ids
    bool gyro_prior =
        false;  // the tracker had the gyro's rotation for this frame (PipelineParams::gyro_prior)
    RecognitionOutput recognition;
    std::vector<fusion::DistanceMeasurement> measurements;  // readings offered to the filter this frame
    fusion::Verdict verdict;                   // class, fused distance with sd and sources, geometry
    fusion::Command command;                   // what the robot is told
    std::vector<fusion::MoverOnFloor> movers;  // where each of tracking.objects stands, same order
    // Diagnostics (ers eval mission --dump): the track's slope fit and what its stair fits say.
    fusion::SlopeEstimate slope_fit;
    fusion::FlightWindow flight;
    bool slope_over_stairs = false;  // fusion::ObstacleFusionOutput::slope_over_stairs
    bool stairs_over_slope = false;  // ... and stairs_over_slope
    bool has_telemetry = false;
    Telemetry telemetry;  // the newest sample fusion used
    StageTimes ms;
    std::optional<sim::FrameTruth> truth;  // sim sources: the frame's exact ground truth
};

/// One `ers run` JSON line: {"frame", "ms": {track, recognize, fuse, total}, "objects": [...as ers track,
/// plus "distance_m" (null: not on the floor ahead), "lateral_m", "cut_off", "in_path":
/// fusion::MoverOnFloor...], "gyro_prior": bool, "verdict": {class, distance_m, distance_sd_m, riser_m,
/// tread_m, steps, slope_deg, height_m, ...}, "command": {"action", ...}}.
Json to_json(const FrameResult& result);
Json to_json(const fusion::Command& command);

/// Thread-safety: open()/create(), step(), start() and stop() belong to one controlling thread, and step()
/// must not be called while the worker runs. Every other member (the set_* switches, push_telemetry,
/// set_override / emergency_stop, take_latest / wait_latest, the counters) may be called from any thread at
/// any time; switches take effect from the next frame. The consumer callback runs on the worker thread.
class Pipeline {
  public:
    using Consumer = std::function<void(const FrameResult&)>;

    /// Opens the source spec (see FrameSource::open: video, image sequence, cam:N, sim:...) and the stages.
    /// Errors name the input or the model file at fault.
    static Result<std::unique_ptr<Pipeline>> open(const std::string& source_spec, PipelineParams params = {});
    /// Builds the pipeline around an already open source (it takes ownership).
    static Result<std::unique_ptr<Pipeline>> create(std::unique_ptr<FrameSource> source,
                                                    PipelineParams params = {});
    ~Pipeline();  // stops the worker
    Pipeline(const Pipeline&) = delete;
    Pipeline& operator=(const Pipeline&) = delete;

    // --- Synchronous use (CLI, tests, benchmarks) ---
    /// Reads and processes the next frame; nullopt at the end of the stream (or after max_frames).
    std::optional<FrameResult> step();
    /// Processes a frame from outside (no source read); `t` in seconds. For benchmarks and tests.
    FrameResult process(const cv::Mat& frame, double t, const std::optional<sim::FrameTruth>& truth = {});

    // --- Worker thread ---
    /// Runs step() on a worker thread until the source ends or stop(). Every result goes to `consumer`
    /// (if any, on the worker thread) and to the latest-wins slot.
    void start(Consumer consumer = {});
    void stop();                                                                // joins the worker
    bool running() const;                                                       // the worker is alive
    bool finished() const;                                                      // the source has ended
    std::optional<FrameResult> take_latest();                                   // newest result not yet taken
    std::optional<FrameResult> wait_latest(std::chrono::milliseconds timeout);  // waits for one
    std::uint64_t dropped_frames() const;  // results overwritten in the slot before they were taken
    std::uint64_t frames_processed() const;

    // --- Run-time switches (any thread) ---
    void set_tracking_enabled(bool on);
    bool tracking_enabled() const;
    void set_recognition_enabled(bool on);
    bool recognition_enabled() const;
    void set_fusion_enabled(bool on);
    bool fusion_enabled() const;
    void set_recognize_every(int k);  // clamped to >= 1
    int recognize_every() const;
    /// Replaces the tracker (method and parameters) before the next frame; an Error for bad parameters.
    Status set_tracker(tracking::Method method, const tracking::TrackerParams& params);

    // --- Telemetry and the operator (any thread) ---
    /// The newest telemetry from the link (or any robot); fusion uses the latest sample. With a sim source
    /// and use_source_telemetry, the simulated robot's own samples are used instead unless this is called.
    void push_telemetry(const Telemetry& telemetry);
    void set_override(const fusion::OperatorOverride& o);
    fusion::OperatorOverride override_state() const;
    void emergency_stop(bool on);  // latched until emergency_stop(false)

    // --- What it runs on ---
    const FrameSource& source() const;
    /// The simulated robot's source (nullptr for other inputs). Only touch it from the controlling thread
    /// while the worker is stopped.
    SimFrameSource* sim_source();
    const CameraIntrinsics& intrinsics() const;
    const CameraMount& mount() const;
    bool recognition_available() const;
    /// Why recognition is unavailable (bundle missing or malformed); empty when it is available.
    std::string recognition_error() const;
    const PipelineParams& params() const;

    struct Impl;

  private:
    explicit Pipeline(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace ers::pipeline
