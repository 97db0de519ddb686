#pragma once
// Table 1 of the paper (3.1), reproduced and extended on simulated streams with exact ground truth: per
// camera mount (fixed, walking), feature count (200, 300, 400) and tracking method (paper, egomotion), the
// processing time per frame, the paper's accuracy, recall and mean centre error.
//   auto rows = evaluate_tracking(TrackingEvalParams{});
//   std::cout << tracking_markdown(*rows);
//
// Scoring (issue 3): frame 0 of each stream has no flow and is not scored. A true mover is a moving
// object of the ground truth that is moving (world speed > 0.05 m/s), shows at least `min_visible` of itself
// and covers at least `min_area_px` pixels of box. A frame with a true mover is correct when at least one
// centre is reported and every reported centre lies inside the box of a visible moving object (any
// visibility); a frame with no visible moving object at all is correct when nothing is reported; a frame
// whose only movers are below the thresholds (barely visible, or standing) is not scored for accuracy.
// Recall: the share of true movers whose box holds a reported centre. Centre error: for each recalled mover,
// the distance from its true centre to the nearest reported centre inside its box (pixels).

#include <cstdint>
#include <string>
#include <vector>

#include "common/result.hpp"
#include "sim/ground_truth.hpp"
#include "sim/scenario.hpp"
#include "tracking/tracker.hpp"

namespace ers::pipeline {

/// One evaluation stream: which built-in scenario it starts from and what it holds.
struct TrackingStream {
    int index = 0;
    std::string recipe;  // "empty", "one-near", "one-far", "two-crossing", ... (see tracking_stream())
    sim::Scenario scenario;
};

/// Stream `index` (cycling over ten recipes: no mover, one person near, one far, two crossing, rolling
/// objects, a person walking towards the camera, a person passing behind a pillar, several movers, the
/// mixed walk, a wall ahead with nobody), with its randomness from `seed`, for `camera`.
Result<TrackingStream> tracking_stream(int index, sim::MountKind camera, std::uint64_t seed);

struct TrackingEvalParams {
    int streams = 10;         // per camera mount (paper: 10)
    int frames = 100;         // per stream (paper: 100)
    cv::Size size{320, 240};  // the paper's frame size
    std::vector<int> features{200, 300, 400};
    std::vector<tracking::Method> methods{tracking::Method::Paper, tracking::Method::EgoMotion};
    std::vector<sim::MountKind> mounts{sim::MountKind::Fixed, sim::MountKind::Walking};
    std::uint64_t seed = 1;           // stream i uses seed + i
    tracking::TrackerParams tracker;  // everything but `features` (set per row)
    double min_visible = 0.25;        // true-mover visibility threshold (share of the object)
    int min_area_px = 80;             // true-mover box area threshold (pixels)
    bool single_thread = true;        // cv::setNumThreads(1) for the timing (the paper's one core)
    std::string dump_dir;             // when set: every wrongly scored frame as a PNG (2x), flow, objects,
                                      // truth boxes (green: true mover, yellow: other visible mover)
    bool oracle_background = false;   // diagnostics: egomotion's background model is the floor model fitted
                                      // to the true ego-motion (simulator depth and camera poses) of a grid
                                      // of static pixels, not to the tracks
    bool gyro = false;                // egomotion: each frame's rotation prior from the simulated gyro as
                                      // the robot reports it (bias and noise; tracking::gyro_rotation over
                                      // the telemetry samples due by the frame's time)
    std::string diag_file;            // when set: one JSON line per scored frame (reported objects with
                                      // what their features lie on, true objects with their flow counts;
                                      // egomotion also: per true object its corners' window sums and
                                      // what became of its movers, per frame the mover thresholds and
                                      // the static corners' residuals; session 9: the true ego-motion
                                      // from the simulator's depth and poses, the model's error against
                                      // it, each true mover's own motion), for the per-class breakdown
                                      // of misses and false alarms (docs/tracking.md, sessions 8 and 9)
};

/// Counts for one (method, mount, features) configuration; ratios computed on demand.
struct TrackingScore {
    int frames = 0;        // frames scored for accuracy
    int mover_frames = 0;  // of which with a true mover
    int correct = 0;
    int correct_mover_frames = 0;
    int correct_empty_frames = 0;
    int true_movers = 0;  // (mover, frame) pairs
    int recalled = 0;
    double centre_error_sum = 0;
    int false_alarm_frames = 0;  // scored frames with a reported centre outside every visible mover's box
    int missed_frames = 0;       // frames with a true mover and nothing reported
    int processed = 0;           // frames processed (for the time)
    double ms_sum = 0;

    double accuracy() const { return frames ? 100.0 * correct / frames : 0.0; }
    double recall() const { return true_movers ? 100.0 * recalled / true_movers : 0.0; }
    double mean_centre_error() const { return recalled ? centre_error_sum / recalled : 0.0; }
    double ms_per_frame() const { return processed ? ms_sum / processed : 0.0; }
    double empty_accuracy() const {
        const int n = frames - mover_frames;
        return n ? 100.0 * correct_empty_frames / n : 0.0;
    }
    double mover_accuracy() const { return mover_frames ? 100.0 * correct_mover_frames / mover_frames : 0.0; }
};

/// Adds the counts of `s` to `total`.
void add_score(TrackingScore& total, const TrackingScore& s);

struct TrackingEvalRow {
    tracking::Method method = tracking::Method::Paper;
    sim::MountKind camera = sim::MountKind::Fixed;
    int features = 300;
    bool gyro = false;  // the egomotion rows of a run with TrackingEvalParams::gyro (the paper's never)
    TrackingScore score;
};

/// Scores one tracked frame against its truth (see the header comment). `movers` are the scenario's
/// movers (for their speed at the frame's time), `fps` the stream's frame rate.
void score_frame(const tracking::TrackResult& result, const sim::FrameTruth& truth,
                 const std::vector<sim::Mover>& movers, double fps, const TrackingEvalParams& params,
                 TrackingScore& score);

/// CPU time of the calling thread in milliseconds (the evaluation's clock: on a shared machine wall time
/// measures the neighbours; with cv::setNumThreads(1) the thread's CPU time is the whole cost).
double thread_cpu_ms();
/// CPU time of the whole process in milliseconds (counts work OpenCV hands to its own threads).
double process_cpu_ms();

/// Makes glibc's malloc keep freed memory in the process (no mmap per large buffer, no trimming of the
/// heap), for timing. Measured: on this machine's VM a page fault is expensive, and OpenCV allocates its
/// work images on every call (goodFeaturesToTrack's eigenvalue image, LK's derivative buffers), so by
/// default the same gftt + LK costs 1.3 ms or 7 ms per frame depending on the heap's history (which
/// buffers happened to be mmap'ed); that was the 5x disagreement between `ers bench tracking` and
/// bench_tracking. Every timing command calls this first, so both sides of a ratio run under it.
void keep_freed_memory();

/// Renders every stream once and runs every configuration on the same frames. `progress` (may be null)
/// receives one line per stream.
Result<std::vector<TrackingEvalRow>> evaluate_tracking(const TrackingEvalParams& params,
                                                       std::ostream* progress = nullptr);

/// Table 1's shape (camera, features, ms/frame, accuracy) plus recall, centre error and the split of
/// accuracy over frames with and without a mover; one table per method.
std::string tracking_markdown(const std::vector<TrackingEvalRow>& rows);
/// method,camera,features,ms_per_frame,accuracy,recall,centre_error_px,frames,mover_frames,...,gyro (the
/// last column: 1 when the row's tracker had the gyro prior).
std::string tracking_csv(const std::vector<TrackingEvalRow>& rows);

}  // namespace ers::pipeline
