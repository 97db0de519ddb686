#pragma once
// Trains a cascade of boosted Haar-feature stumps (paper 2.3.2, Fig. 7: Viola & Jones 2001) for the
// obstacle ROI. Gentle AdaBoost by default (real-valued stump leaves, OpenCV traincascade's default;
// Discrete AdaBoost, the paper's Fig. 7, on request). Each stage adds stumps until, on HELD-OUT samples,
// a threshold keeping min_hit_rate of the positives lets at most max_false_alarm of the negatives through;
// between stages the negatives are bootstrapped afresh: windows of obstacle-free frames that the cascade
// so far still accepts. Features are evaluated with exactly OpenCV's window normalisation (see
// integral_image.hpp), so the exported cascade (cascade_xml.hpp) decides as the trained one.
// Multithreaded (std::thread); one progress report per stage.
//   HaarCascadeTrainer trainer({.window = 25});
//   auto cascade = trainer.train(positive_crops, background_frames, [](const StageReport& r) { ... });

#include <cstdint>
#include <functional>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "common/result.hpp"
#include "recognition/haar_cascade.hpp"
#include "recognition/haar_feature.hpp"

namespace ers::recognition {

enum class BoostType { Gentle, Discrete };

struct CascadeTrainerParams {
    int window = 25;               // detection window side, pixels (the paper: 25 or 30)
    int max_stages = 14;           // the paper's cascade had 14 stages
    int max_weak_per_stage = 40;   // stumps per stage at most (the paper: 140 in all)
    double min_hit_rate = 0.995;   // per stage, on held-out positives
    double max_false_alarm = 0.5;  // per stage, on held-out bootstrapped negatives
    BoostType boost = BoostType::Gentle;
    double validation_fraction = 0.25;  // share of positives and negatives held out to set thresholds
    int negatives_per_stage = 0;  // bootstrapped negatives per stage (train + held out); 0: 1.5 x positives
    int feature_pool = 8000;      // features drawn at random (per stage) from all positions and scales
    HaarFeatureParams features;   // which kinds enter the pool
    double scan_scale_factor = 1.15;  // pyramid step when scanning background frames for negatives
    int min_window_px = 0;            // smallest background window scanned, frame pixels (0: the window);
                                      // match RecognizerParams::min_size_px
    int min_centre_row_px = 0;        // background windows whose centre row is above this (frame pixels)
                                      // are not scanned; match RecognizerParams::min_centre_row_px
    /// Background windows that the run-time base-row gate drops for every camera pose are not scanned:
    /// those whose base row (y + gate_box_fraction x side, frame pixels) is above gate_row_px (the highest
    /// the gate row gets: the 3.5 m floor row with the head pitched furthest down). 0: scan all.
    int gate_row_px = 0;
    double gate_box_fraction = 1.0;
    /// > 0: positives are squares anchored on the obstacle's base at this fraction of the side
    /// (context_square's base_fraction; the caller cuts them); 0: squares centred on the obstacle.
    double positive_base_fraction = 0.0;
    int first_stage_weak = 0;  // > 0: stage k has at most min(max_weak_per_stage, first_stage_weak x (k+1))
                               // stumps, so the first stages are cheap (most windows stop there)
    int max_hits_per_frame = 24;   // negatives taken from one background frame per stage, at most
    double min_acceptance = 2e-6;  // stop when the cascade accepts fewer background windows than this
    int threads = 0;               // 0: hardware concurrency
    std::uint64_t seed = 1;
};

/// What one stage achieved (printed as the progress line).
struct StageReport {
    int stage = 0;                     // 0-based
    int weak = 0;                      // stumps in this stage
    double hit_rate = 0;               // held-out positives passing this stage (of those reaching it)
    double false_alarm = 0;            // held-out negatives passing this stage
    double train_hit_rate = 0;         // training positives passing this stage
    double background_acceptance = 0;  // share of scanned background windows the cascade BEFORE this stage
                                       // accepted (its overall false-alarm rate on background)
    int positives = 0, negatives = 0;  // training + held-out samples used
    double seconds = 0;                // wall-clock time of the stage, bootstrapping included
    std::string line() const;          // "stage 3: 7 weak, hit 0.997, false alarm 0.46, ..."
};

struct CascadeTrainingResult {
    HaarCascade cascade;
    std::vector<StageReport> stages;
    int positives_used = 0;      // positives with window std dev > 10 (OpenCV evaluates no others)
    int positives_rejected = 0;  // flat positives dropped
    std::string stop_reason;
};

class HaarCascadeTrainer {
  public:
    explicit HaarCascadeTrainer(CascadeTrainerParams params = {});

    /// positives: grey (CV_8UC1) crops exactly window x window. background: grey frames of any size that
    /// contain no obstacle (negatives are cut from them). extra_negatives: optional window crops used as
    /// negatives at stage 0 beside the bootstrapped ones.
    Result<CascadeTrainingResult> train(const std::vector<cv::Mat>& positives,
                                        const std::vector<cv::Mat>& background,
                                        const std::function<void(const StageReport&)>& progress = {},
                                        const std::vector<cv::Mat>& extra_negatives = {}) const;

    const CascadeTrainerParams& params() const { return params_; }

  private:
    CascadeTrainerParams params_;
};

/// Runs fn(begin, end) over [0, n) split into contiguous chunks on `threads` std::threads (0: hardware).
void parallel_chunks(int n, int threads, const std::function<void(int, int)>& fn);

}  // namespace ers::recognition
