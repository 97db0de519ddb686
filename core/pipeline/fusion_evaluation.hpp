#pragma once
// `ers eval fusion`: the fusion stage scored against the simulator's exact ground truth (issue 5 targets at
// 0.3-2 m: distance within 5%, riser within 1 cm, tread within 2 cm, slope within 2 degrees). The simulated
// robot walks towards a wall, stairs or a slope; each frame's camera, ultrasonic, infrared and fused
// distances and the geometry are compared with the truth; the table gives median and 90th percentile of the
// absolute error per quantity and source. By default the recogniser is replaced by the truth's class and ROI
// (an oracle), so the table measures fusion alone; `use_recognizer` runs the real one instead.
//   FusionEvaluation e = evaluate_fusion(FusionEvaluationParams{});   std::cout << to_markdown(e);

#include <cstdint>
#include <string>
#include <vector>

#include "common/json.hpp"
#include "common/result.hpp"
#include "fusion/obstacle_fusion.hpp"

namespace ers::pipeline {

struct FusionEvaluationParams {
    std::vector<std::string> scenarios{"wall-ahead", "stairs-ahead", "slope-ahead"};
    int seeds = 4;                   // seeds first_seed..first_seed+seeds-1 per scenario
    int first_seed = 1;              // e.g. 9 with seeds 8: seeds 9-16, never looked at while tuning
    int frames = 300;                // frames per run (30 fps: 10 s of walking)
    cv::Size size{320, 240};         // image pixels
    std::string camera = "walking";  // camera mount: fixed or walking
    double min_distance_m = 0.3;     // frames are scored when the truth distance lies in [min, max]
    double max_distance_m = 2.0;
    bool use_recognizer = false;  // false: the truth's class and ROI stand in for the recogniser
    std::string models_dir;       // with use_recognizer: bundle directory (empty: shipped)
    std::string dump_jsonl;       // non-empty: one JSON line per scored frame (truth, per-frame estimates,
                                  // pose error, gait phase) to this file, for finding the worst cases
    bool truth_pose = false;      // diagnostics: fusion is given the simulator's true camera pose (height,
                                  // roll, pitch) instead of the one from the telemetry
    bool by_distance = false;     // to_markdown() adds the stairs' signed / absolute errors per 0.25 m bin
    bool odometry = true;  // fusion knows the simulated robot's stride (its gait), so the telemetry's step
                           // counter gives the closing speed (ObstacleFusionParams::stride_m)
    fusion::ObstacleFusionParams fusion;
};

/// One row of the error table.
struct FusionErrorRow {
    std::string quantity;  // "distance", "riser", "tread", "slope", "wall height"
    std::string obstacle;  // "wall", "stairs", "slope", "all"
    std::string source;    // "camera", "ultrasonic", "infrared", "fused", "vision"
    std::string unit;      // "%" (relative), "cm", "deg"
    int n = 0;             // frames scored
    double median = 0, p90 = 0;
    double target = 0;         // the tolerance in `unit` (0: none)
    int frames_estimated = 0;  // frames in range where an estimate existed (coverage = n / frames_in_range)
    int frames_in_range = 0;
};

/// Per seed: the p90 of each stairs / slope quantity on that seed's run (finding which scenes fail).
struct FusionSeedRow {
    std::string scenario;
    int seed = 0;
    double distance_p90 = 0;                  // fused distance, % (frames with an estimate)
    double riser_p90 = fusion::kNaN;          // cm (stairs)
    double tread_p90 = fusion::kNaN;          // cm (stairs)
    double slope_p90 = fusion::kNaN;          // deg (slope)
    double geometry_coverage = fusion::kNaN;  // share of the frames in range with a riser / tread (stairs)
                                              // or an angle (slope), %: the rest said "no estimate"
    double truth_riser_m = fusion::kNaN;      // the scene's riser and tread (stairs), slope angle (slope)
    double truth_tread_m = fusion::kNaN;
    double truth_slope_deg = fusion::kNaN;
};

/// Stairs errors of one quantity in one band of true distance (--by-distance): a bias shows as a signed
/// median away from 0.
struct FusionDistanceBin {
    std::string quantity;  // "tread", "riser" (the verdict's, cm), "tread (fit)" (that frame's own stair
                           // fit, cm), "distance" (fused, %)
    double from_m = 0, to_m = 0;
    int n = 0;
    double signed_median = 0, abs_median = 0, p90 = 0;  // estimate - truth
};

struct FusionEvaluation {
    FusionEvaluationParams params;
    std::vector<FusionErrorRow> rows;
    std::vector<FusionSeedRow> per_seed;
    std::vector<FusionDistanceBin> by_distance;  // stairs, 0.25 m bands
    struct StageTime {
        std::string scenario;
        int frames = 0;
        double mean_ms = 0, median_ms = 0, p90_ms = 0, max_ms = 0;  // thread CPU of ObstacleFusion::update
        int fit_frames = 0;  // frames on which the stair fit ran, and the stage's CPU on those alone
        double fit_mean_ms = 0, fit_median_ms = 0, fit_p90_ms = 0;
    };
    std::vector<StageTime> fusion_cpu;  // per scenario
    /// Whether the fused distance's stated sd means what it says: the share of the frames (fused estimate
    /// of the right class, in range) whose error is within 1 and 2 of that sd; a calibrated Gaussian
    /// gives 68 and 95 %.
    struct SdCalibration {
        std::string obstacle;  // "wall", "stairs", "slope", "all"
        int frames = 0;
        double within_1sd = 0, within_2sd = 0;  // %
        double median_sd_m = 0, median_error_m = 0;
    };
    std::vector<SdCalibration> sd_calibration;
    int frames_total = 0;
    double seconds = 0;
};

/// Runs every scenario and seed; an Error names a scenario that does not load or a bad bundle.
Result<FusionEvaluation> evaluate_fusion(const FusionEvaluationParams& params);

/// The error table; with `per_seed` also one row per scenario and seed.
std::string to_markdown(const FusionEvaluation& e, bool per_seed = false);
std::string to_csv(const FusionEvaluation& e);
Json to_json(const FusionEvaluation& e);

/// Median and 90th percentile (linear interpolation) of `values` (reordered); 0 when empty.
void median_p90(std::vector<double>& values, double& median, double& p90);

}  // namespace ers::pipeline
