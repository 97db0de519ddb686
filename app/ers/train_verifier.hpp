#pragma once
// `ers train --verifier-only --models DIR`: trains only the verifier (svm-object.yml, stage 0: obstacle vs
// background) into an existing bundle, on that bundle's training split (same data, seed and split as the
// bundle), with its cascade, PCA and detection settings; adds "verifier" to its manifest.json.

#include <functional>
#include <string>
#include <vector>

#include "recognition/obstacle_training.hpp"

namespace ers::cli_train {

/// The bundle's cascade window and recorded training data (manifest "window", "data"): simulator per-class
/// frames, seed, source, background scenarios, or a dataset path. Fields the manifest lacks are left as they
/// are (`walk_offset`, when given: data "walk_offset_frames"). false with a message in `error` when the
/// bundle or its manifest cannot be read.
bool data_options_from_bundle(const std::string& dir, int& window, int& per_class, int& seed,
                              std::string& source, std::string& background_scenarios, std::string& data_path,
                              std::string& error, int* walk_offset = nullptr);

struct VerifierCliOptions {
    bool cross_validate = false;  // C and gamma by 3-fold cross-validation (else the wall stage's)
    bool cv_by_frame = false;     // C and gamma by frame-disjoint 3-fold cross-validation over the grids
    std::vector<double> cv_C{1.0, 10.0, 100.0}, cv_gamma{0.1, 0.3, 1.0, 3.0};
    int max_samples = 4000;  // positives and negatives each at most
    int threads = 0;
    bool all_frames = false;      // train on the bundle's held-out 20 % too (as --classifier-all-frames)
    int jittered_positives = 2;   // jittered true context squares per obstacle frame
    int positive_detections = 2;  // detections on the truth per obstacle frame
    int negative_detections = 4;  // detections per obstacle-free frame
    /// Verifier mining (session 9, recognition::verifier_hard_frames): rounds of a fresh pool recognised by
    /// the bundle with the verifier so far; the frames it is to blame for join the verifier's samples.
    double obstacle_weight = 1.0;  // C x this for the obstacle class
    int mine_rounds = 0;
    double mine_keep_right = 0.25;
    std::function<std::vector<recognition::LabelledFrame>(int round)> mine_pool;
};

/// Trains svm-object.yml into `dir` from `frames` (split as the bundle was with tp.validation_fraction and
/// tp.seed); prints progress and the held-out verifier figures. Returns the process exit code.
int train_verifier_into(const std::vector<recognition::LabelledFrame>& frames,
                        const recognition::ObstacleTrainingParams& tp, const std::string& dir,
                        const VerifierCliOptions& opts);

}  // namespace ers::cli_train
