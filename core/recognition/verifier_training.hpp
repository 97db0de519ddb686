#pragma once
// The verifier, stage 0 of the hierarchical SVM (session 3): obstacle versus background on the same ROI
// vector and PCA as stages 1 and 2, so the recogniser can drop cascade detections with no obstacle in them
// (mostly the floor meeting the far background). Trained on the training frames' cascade detections:
// positives are detections overlapping the truth and jittered true context squares, negatives are
// detections on obstacle-free frames and detections away from the truth. Written as svm-object.yml into an
// existing bundle (`ers train --verifier-only --models DIR`); ObstacleRecognizer uses it when present.
//   auto v = train_verifier(train_frames, bundle.cascade, bundle.pca, params);
//   v->svm->save(bundle_path(dir, bundle_file::kSvmObject));

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "common/json.hpp"
#include "common/result.hpp"
#include "recognition/obstacle_pca.hpp"
#include "recognition/obstacle_recognizer.hpp"
#include "recognition/obstacle_training.hpp"
#include "recognition/training_samples.hpp"

namespace ers::recognition {

struct VerifierTrainingParams {
    RecognizerParams detection;     // the bundle's run-time detection settings (manifest "detection")
    int positive_detections = 2;    // detections overlapping the truth, per obstacle frame
    int jittered_positives = 2;     // jittered true context squares per obstacle frame
    int negative_detections = 4;    // detections per obstacle-free frame (strongest first)
    double positive_overlap = 0.5;  // intersection / smaller box: at least this is a positive
    double negative_overlap = 0.1;  // below this (on an obstacle frame) is a negative
    int max_samples = 4000;         // each of positives / negatives subsampled (seeded) to at most this
    bool cross_validate = false;    // false: C and gamma below (e.g. the bundle's wall stage's)
    double C = 10.0;
    double gamma = 0.01;
    int k_fold = 3;
    double grid_step = 10.0;
    /// C and gamma by frame-disjoint folds (session 9; every ROI of a frame in one fold, k_fold folds) over
    /// this grid, the pair with the lowest mean of the obstacle and background error; overrides
    /// cross_validate.
    bool cv_by_frame = false;
    std::vector<double> cv_C{1.0, 10.0, 100.0};
    std::vector<double> cv_gamma{0.1, 0.3, 1.0, 3.0};
    /// C x this for the obstacle class (cv::ml::SVM class weights; 1: unweighted, as before).
    double obstacle_weight = 1.0;
    AugmentParams augment;
    std::uint64_t seed = 1;
    int threads = 0;  // 0: hardware concurrency
};

/// Share of held-out verifier samples called right.
struct VerifierScore {
    int positives = 0, negatives = 0;
    int positives_kept = 0, negatives_rejected = 0;
    Json to_json() const;
};

struct VerifierTrainingResult {
    cv::Ptr<cv::ml::SVM> svm;  // label 0 = obstacle, 1 = background
    int positives = 0, negatives = 0;
    std::string describe;  // kernel, C, gamma, support vectors
    std::string cv_note;   // cv_by_frame: the grid's held-out errors and the choice
};

/// An ROI sample for the verifier: frame index, box, obstacle or not, augmentation seed (0: none).
struct VerifierSample {
    int frame = 0;
    cv::Rect roi;
    bool obstacle = false;
    std::uint64_t augment_seed = 0;
};
/// The samples of `frames` with the cascade at `cascade_path` (one classifier loaded per thread).
Result<std::vector<VerifierSample>> verifier_samples(const std::vector<LabelledFrame>& frames,
                                                     const std::string& cascade_path,
                                                     const VerifierTrainingParams& params, bool with_jitter);
/// The PCA feature rows of `samples` (N x components, CV_32F).
cv::Mat verifier_features(const std::vector<LabelledFrame>& frames,
                          const std::vector<VerifierSample>& samples, const ObstaclePca& pca,
                          const VerifierTrainingParams& params);

Result<VerifierTrainingResult> train_verifier(const std::vector<LabelledFrame>& frames,
                                              const std::string& cascade_path, const ObstaclePca& pca,
                                              const VerifierTrainingParams& params);
/// The samples of train_verifier, split into obstacle (pos) and background (neg) and each subsampled to
/// params.max_samples (seeded), as train_verifier takes them.
Status verifier_training_samples(const std::vector<LabelledFrame>& frames, const std::string& cascade_path,
                                 const VerifierTrainingParams& params, std::vector<VerifierSample>& pos,
                                 std::vector<VerifierSample>& neg);
/// The SVM of train_verifier on given samples (indices into `frames`); train_verifier is
/// verifier_training_samples then this.
Result<VerifierTrainingResult> train_verifier_on(const std::vector<LabelledFrame>& frames,
                                                 const std::vector<VerifierSample>& pos,
                                                 const std::vector<VerifierSample>& neg,
                                                 const ObstaclePca& pca,
                                                 const VerifierTrainingParams& params);

/// Bootstrapping the verifier with the whole recogniser in the loop (session 9): a fresh pool of labelled
/// frames (training seeds) is recognised as at run time (verifier, votes and class included); the frames
/// the verifier is to blame for are kept: an obstacle-free frame that fires, an obstacle frame called none
/// (every box rejected, or no box), an obstacle frame whose accepted box misses the truth (overlap of the
/// smaller box < positive_overlap); plus a seeded `keep_right` share of the others. Their detections (and
/// jittered true squares) then join the verifier's samples.
struct VerifierMiningRound {
    int pool_none = 0, fired_none = 0;                        // obstacle-free frames, those that fired
    int pool_obstacle = 0, lost_obstacle = 0, wrong_box = 0;  // obstacle frames: none, box off the truth
    int added_frames = 0, added_positives = 0, added_negatives = 0;
    double seconds = 0;
    Json to_json() const;
};
/// The indices of the pool frames mined (MiningRound's rules above), in pool order.
std::vector<int> verifier_hard_frames(const ObstacleRecognizer& recognizer,
                                      const std::vector<LabelledFrame>& pool, double positive_overlap,
                                      double keep_right, std::uint64_t seed, int threads,
                                      VerifierMiningRound& round);
/// The verifier's calls on the detections of `frames` (no jittered squares).
Result<VerifierScore> score_verifier(const cv::Ptr<cv::ml::SVM>& svm,
                                     const std::vector<LabelledFrame>& frames,
                                     const std::string& cascade_path, const ObstaclePca& pca,
                                     const VerifierTrainingParams& params);

}  // namespace ers::recognition
