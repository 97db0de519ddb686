#pragma once
// The obstacle recogniser's data from the simulator and its Table 2 harness (paper 3.2): labelled frames
// for training (`ers train` without --data), and the evaluation grid window 25/30 x components 25/50 x
// kernel linear/poly/RBF on HELD-OUT simulated streams (the paper: 10 streams of 10 s at 30 fps per
// category; seeds never used for training), per-class accuracy and milliseconds per frame.
//   auto frames = simulated_training_frames({.per_class = 500});
//   auto rows = run_recognition_evaluation(params, log);  std::cout << table2_markdown(*rows);

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/result.hpp"
#include "recognition/obstacle_training.hpp"
#include "sim/dataset.hpp"

namespace ers::pipeline {

struct SimulatedFramesParams {
    int per_class = 500;  // frames per obstacle class (wall, stairs, slope)
    int background = 0;   // obstacle-free frames (open-floor, people-crossing); 0: 2 x per_class; < 0: none
    /// Scenarios the obstacle-free frames come from, in turn (frames whose truth is none: for corridor or
    /// mixed-walk, the far walls and stairs beyond the 3 m range).
    std::vector<std::string> background_scenarios{"open-floor", "people-crossing"};
    std::uint64_t seed = 1;   // scenario draws use seeds seed * 1e6 + k (never the evaluation's)
    int frames_per_draw = 2;  // frames taken from one scenario draw (its walk, frame_step apart)
    int frame_step = 4;       // frames between takes (30 fps)
    /// > 0: each draw's takes start at a random frame in [0, N) of its walk (the gait phase, the distance
    /// walked), drawn from the draw's seed; 0: at the walk's first frame (as before).
    int walk_offset_frames = 0;
    /// > 0: each take is at its own random frame in [0, N) of the draw's walk (the takes sorted; frames
    /// between skipped without rendering, SimulatedRobot::advance_to), replacing frame_step and
    /// walk_offset_frames: several gait phases and distances per walk at the cost of one frame each.
    int phase_frames = 0;
    /// Scenario draws use seeds seed * 1e6 + draw_offset + k (a mining pool: an offset no training set of
    /// the same seed reaches; the evaluation's seeds, 9e8 + ..., stay out of reach).
    std::uint64_t draw_offset = 0;
    /// Share of slope-ahead draws whose ramp is wood planks or bricks (sim::lined_material), drawn from the
    /// draw's seed apart from the scenario's generator (training only; the evaluation never reads it).
    /// 0: as before, bit for bit.
    double slope_lined = 0.0;
    cv::Size size{320, 240};
    bool vary_camera =
        true;          // camera height (x0.8-1.25), pitch (+-6 deg) and field of view (50-64 deg) per draw
    bool grey = true;  // keep CV_8UC1 frames (a quarter of the memory); false: BGR
    int threads = 0;   // 0: hardware concurrency
};

/// Frames of the built-in scenarios wall-ahead, stairs-ahead, slope-ahead (kept where the truth is that
/// class) and open-floor / people-crossing (obstacle-free), with their truth.
std::vector<recognition::LabelledFrame> simulated_training_frames(const SimulatedFramesParams& params);
/// The full frames of an `ers dataset` data set (sim::generate_dataset / read_dataset).
std::vector<recognition::LabelledFrame> frames_from_dataset(const sim::Dataset& dataset, bool grey = true);

struct RecognitionEvalParams {
    int streams_per_class = 10;   // held-out streams per category (wall, slope, stairs)
    int frames_per_stream = 300;  // 10 s at 30 fps
    std::uint64_t seed = 1;       // streams use seeds 900000000 + seed * 1000 + i
    std::vector<int> windows{25, 30};
    std::vector<int> components{25, 50};
    std::vector<recognition::SvmKernel> kernels{recognition::SvmKernel::Linear, recognition::SvmKernel::Poly,
                                                recognition::SvmKernel::Rbf};
    recognition::ObstacleTrainingParams training;             // base settings for every configuration
    std::vector<recognition::LabelledFrame> training_frames;  // what every configuration is trained on
    std::string work_dir;  // one bundle per configuration is written under it
    int threads = 0;
    /// Obstacle-free held-out streams (open-floor and people-crossing, alternating) for the none column.
    int none_streams = 0;
    /// When set: no training; only this bundle is scored (with its own detection settings).
    std::string bundle_dir;
    /// Also classify every obstacle frame's TRUE ROI (its context square), which separates the SVM's
    /// errors from the cascade's (RecognitionEvalRow::oracle).
    bool oracle_roi = false;
};

/// One line of Table 2: a configuration and what it achieved on the held-out streams.
struct RecognitionEvalRow {
    int window = 25;
    int components = 25;
    recognition::SvmKernel kernel = recognition::SvmKernel::Rbf;
    recognition::ClassAccuracy accuracy;  // per truth class over all stream frames
    recognition::ClassAccuracy oracle;    // classifier alone on the true ROIs (oracle_roi), obstacle frames
    int missed = 0;                       // obstacle frames with no detection at all
    double ms_per_frame = 0;              // mean recognise() time, one thread
    double train_seconds = 0;             // PCA + SVM (the cascade is shared by a window size)
};

/// Trains every configuration (one cascade per window size), then runs all of them on every frame of the
/// held-out streams (rendered once). Frames whose truth is "none" count in the none column.
Result<std::vector<RecognitionEvalRow>> run_recognition_evaluation(
    const RecognitionEvalParams& params, const std::function<void(const std::string&)>& log = {});

/// Markdown shaped like the paper's Table 2 (window, PCs, kernel, wall, slope, stairs, ms) plus an average
/// row; extra columns: none (even surface correctly left alone) and frames.
std::string table2_markdown(const std::vector<RecognitionEvalRow>& rows);
std::string table2_csv(const std::vector<RecognitionEvalRow>& rows);

}  // namespace ers::pipeline
