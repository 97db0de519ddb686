#pragma once
// Training a whole obstacle-recogniser bundle from labelled frames (paper 2.3 and 3.2.1): context squares
// around the obstacles (augmented) train the Haar cascade against windows bootstrapped from obstacle-free
// frames; the trained cascade is then run on the training frames and its detections (plus jittered
// ground-truth squares) train the PCA and the hierarchical SVM, so the classifier learns from ROIs as the
// detector really finds them. Writes cascade.xml, pca.yml, svm-wall.yml, svm-stairs.yml and manifest.json.
// Uses OpenCV only; `ers train` gathers the frames (from the simulator or a dataset directory).
//   auto report = train_obstacle_bundle(frames, params, "models/", [](const std::string& l) { log(l); });

#include <cstdint>
#include <functional>
#include <opencv2/core.hpp>
#include <opencv2/objdetect.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common/json.hpp"
#include "common/result.hpp"
#include "recognition/haar_cascade_trainer.hpp"
#include "recognition/hierarchical_svm.hpp"
#include "recognition/obstacle_class.hpp"
#include "recognition/obstacle_pca.hpp"
#include "recognition/obstacle_recognizer.hpp"
#include "recognition/training_samples.hpp"

namespace ers::recognition {

/// A frame with its truth: the obstacle's class and image box (class None and empty box for a frame that
/// shows no obstacle).
struct LabelledFrame {
    cv::Mat image;  // CV_8UC3 BGR or CV_8UC1
    ObstacleClass cls = ObstacleClass::None;
    cv::Rect roi;
};

struct ObstacleTrainingParams {
    int window = 25;                 // cascade window (25 or 30)
    int components = 25;             // PCA components (25 or 50)
    int roi_side = 0;                // PCA input side in pixels; 0: 25 for 25 components, 50 for 50
    bool canonical_polarity = true;  // pixel ROI vectors polarity-normalised (roi_vector)
    /// What the ROI vector is (roi_features.hpp). Gradients (the default since session 3): on held-out
    /// streams' true ROIs they were right 97.7-100 % per class where grey values were 57-84 %
    /// (docs/recognition.md, `ers eval classifier`).
    RoiVectorKind vector_kind = RoiVectorKind::Gradients;
    int gradient_cell = 0;  // gradients: cell side, pixels of the resized ROI (0: the divisor of the side
                            // nearest side / 5: 5 x 5 cells for 25 and 50)
    int gradient_cell_rows = 0;   // gradients: cell height, pixels of the resized ROI (0: gradient_cell)
    int gradient_bins = 9;        // gradients: orientation bins over 0..180 deg
    RoiVectorShape vector_shape;  // band of the ROI, shape descriptor (roi_features.hpp; default: none)
    bool whiten = false;          // PCA components scaled to unit variance
    SvmKernel kernel = SvmKernel::Rbf;
    int positives_per_frame = 3;  // augmented context squares per obstacle frame for the cascade
    int classifier_samples_per_frame =
        5;  // jittered ROIs per obstacle frame for PCA / SVM (+ the detection);
            // all but the first are also photometrically varied and flipped
    int classifier_detections_per_frame = 2;  // cascade detections overlapping the truth, per obstacle frame,
                                              // added to the classifier's ROIs (0: jittered squares only)
    /// Jittered copies (scale, shift, photometric, flip as the jittered squares) of each detection taken
    /// above: the cascade's boxes are 0.55-0.7 x the context square's side (held-out streams, session 6),
    /// a scale the jittered context squares (1.1 x +-15 %) never show the classifier.
    int classifier_detection_jitter = 0;
    double validation_fraction = 0.2;  // frames held out to measure the bundle's accuracy (manifest)
    /// The PCA and SVMs learn from the held-out frames too (the cascade never does): the manifest's
    /// validation then scores the classifier on frames it saw. The classifier's accuracy on held-out
    /// streams moves with which frames it gets (docs/recognition.md, "The shipped bundle").
    bool classifier_all_frames = false;
    CascadeTrainerParams cascade;  // window and seed are set from this struct
    HierarchicalSvmParams svm;     // kernel is set from this struct
    AugmentParams augment;
    RecognizerParams detection;  // detectMultiScale settings used for the classifier's ROIs
    /// When set: the run-time detection (e.g. the frame searched at reference height 120), used instead of
    /// `detection` for the classifier's ROIs, the held-out accuracy and manifest "detection", so the PCA and
    /// SVM learn from the boxes the recogniser will give them; the cascade still trains with `detection`.
    std::optional<RecognizerParams> run_detection;
    /// Non-empty: step 1 is skipped and this existing cascade.xml is copied into the bundle (the PCA and
    /// SVM are trained on the same split as usual; `ers train --reuse-cascade DIR`).
    std::string reuse_cascade;
    /// When set: the manifest's "detection" (e.g. a shipped bundle's run-time block, votes included), used
    /// for the held-out validation and for mining; the classifier's ROIs still come from `run_detection` /
    /// `detection` (`ers train --detection-from DIR`).
    std::optional<RecognizerParams> manifest_detection;
    /// Hard-example mining for the classifier head (session 8; the cascade's bootstrapping idea applied to
    /// the classes): after the head is trained, `mine_pool(round)` gives fresh labelled frames (training
    /// seeds, never the evaluation's); the bundle so far recognises each obstacle frame as at run time
    /// (manifest detection) and classifies its true context square; frames where either is wrong, and a
    /// `mine_keep_right` share of the others, join the head's frames and the head is trained again.
    int mine_rounds = 0;
    double mine_keep_right = 0.25;
    std::function<std::vector<LabelledFrame>(int round)> mine_pool;
    /// C and gamma of both SVM stages by FRAME-disjoint cross-validation (session 9): trainAuto's folds split
    /// ROIs, so a frame's jittered copies sit in training and test folds alike. Here every ROI of a frame
    /// (its detections, jittered squares) falls in one fold; one (C, gamma) for both stages, the one with
    /// the lowest mean per-class error of the whole hierarchy (svm.k_fold folds). Only the final head is
    /// cross-validated (mining rounds train with svm's C / gamma). Overrides svm.cross_validate.
    bool cv_by_frame = false;
    std::vector<double> cv_C{1.0, 10.0, 100.0};
    std::vector<double> cv_gamma{0.1, 0.3, 1.0, 3.0};
    /// Session 10: stage 2 (stairs versus slope) also reads a native-resolution row-profile block of each
    /// ROI (roi_features.hpp StairsProfileSpec; rows 0: none), scaled to `stairs_profile_weight` x the PCA
    /// features' variance (`ers train --stairs-profile ROWS[,SPECTRUM[,WEIGHT]]`).
    StairsProfileSpec stairs_profile;
    double stairs_profile_weight = 1.0;
    bool stairs_profile_by_group = false;  // ObstaclePca::set_stairs_profile's by_group
    /// Session 13: the side / band values' share (stairs_profile.side_out / side_in > 0, .bands;
    /// ObstaclePca::set_stairs_side; `ers train --stairs-side OUT,IN[,WEIGHT]`, `--stairs-bands WEIGHT`).
    double stairs_side_weight = 0.25;
    /// Non-empty: a bundle directory whose pca.yml and svm-wall.yml are kept bit for bit; only stage 2 is
    /// trained (on those PCA features, plus the block) (`ers train --stage2-from DIR`).
    std::string stage2_from;
    /// Session 20, with stage2_from: the final head's stage 1 is trained again on this run's rows (its
    /// svm-wall.yml is then a stage-1 member, svm-wall-N.yml, for the kept bundle). The mining rounds still
    /// run with the kept stage 1, so stage 2 comes out as without it (`ers train --stage1-member`).
    bool stage1_member = false;
    std::uint64_t seed = 1;
    int threads = 0;        // 0: hardware concurrency
    Json data_description;  // what the frames were (recorded in manifest.json as "data")
};

/// What one mining round found: pool obstacle frames, those recognised wrong (whole frame as at run
/// time) or classified wrong on the true context square, and how many frames joined the head's set.
struct MiningRound {
    int pool = 0, wrong_frame = 0, wrong_square = 0, added = 0;
    int wrong_by_class[4] = {0, 0, 0, 0};
    int pool_by_class[4] = {0, 0, 0, 0};
    double seconds = 0;
    Json to_json() const;
};
/// The pool frames a bundle gets wrong (MiningRound's rules), plus a seeded `keep_right` share of the
/// right ones; obstacle frames only.
std::vector<LabelledFrame> mine_hard_frames(const ObstacleRecognizer& recognizer,
                                            std::vector<LabelledFrame> pool, double keep_right,
                                            std::uint64_t seed, int threads, MiningRound& round);

/// Per-class accuracy of a recogniser on labelled frames: the share of frames of each class recognised as
/// that class (None: no ROI found), and the mean time per frame.
struct ClassAccuracy {
    int frames[4] = {0, 0, 0, 0};  // indexed by ObstacleClass
    int correct[4] = {0, 0, 0, 0};
    int confusion[4][4] = {};  // [truth][predicted]
    double total_ms = 0;
    double accuracy(ObstacleClass c) const;
    double mean_ms() const;
    Json to_json() const;
};
ClassAccuracy measure_accuracy(const ObstacleRecognizer& recognizer,
                               const std::vector<LabelledFrame>& frames);

struct ObstacleTrainingReport {
    CascadeTrainingResult cascade;
    int train_frames = 0, validation_frames = 0;
    int classifier_samples = 0;
    ClassAccuracy validation;
    double seconds_cascade = 0, seconds_classifier = 0, seconds_total = 0;
    std::vector<MiningRound> mining;
    Json manifest;
};

/// The cascade's positives (augmented context squares of the obstacle frames, window x window grey) and
/// its background frames (obstacle-free frames and a varied mirrored copy of each).
std::vector<cv::Mat> cascade_positives(const std::vector<LabelledFrame>& frames,
                                       const ObstacleTrainingParams& params);
std::vector<cv::Mat> cascade_background(const std::vector<LabelledFrame>& frames,
                                        const ObstacleTrainingParams& params);

/// Step 1: the ROI cascade from the obstacle frames' augmented context squares (positives) and the
/// obstacle-free frames (background for bootstrapped negatives).
Result<CascadeTrainingResult> train_roi_cascade(const std::vector<LabelledFrame>& frames,
                                                const ObstacleTrainingParams& params,
                                                const std::function<void(const std::string&)>& log = {});

/// An ROI for the classifier: the frame it is cut from, the box, and the frame's class.
struct ClassifierSample {
    int frame = 0;
    cv::Rect roi;
    ObstacleClass cls = ObstacleClass::None;
    std::uint64_t augment_seed = 0;  // != 0: the ROI's pixels are varied (AugmentParams, no rotation)
};
/// Step 2: the ROIs the classifier learns from, for every obstacle frame: the cascade's detections that
/// overlap the truth (at most two) and classifier_samples_per_frame jittered context squares.
/// `from` > 0: only frames from that index on (their samples keep their indices into `frames`).
std::vector<ClassifierSample> classifier_samples(const std::vector<LabelledFrame>& frames,
                                                 cv::CascadeClassifier& cascade,
                                                 const ObstacleTrainingParams& params, int from = 0);
/// The ROI vector the classifier head of `params` uses (kind, side from roi_side / components, polarity,
/// gradient cell and bins).
RoiVectorSpec classifier_vector_spec(const ObstacleTrainingParams& params);
/// One training ROI's vector: the ROI as cut from the frame, or, when augment_seed != 0, its pixels varied
/// by `augment` without rotation (the jittered square already moved; a rotation would pull in the outside).
/// The classifier head and the verifier train on exactly these vectors.
cv::Mat training_roi_vector(const cv::Mat& image, const cv::Rect& roi, std::uint64_t augment_seed,
                            const RoiVectorSpec& spec, const AugmentParams& augment);
/// The raw stage-2 block (stairs_profile) of one training ROI, its pixels varied as training_roi_vector
/// varies them (same seed; the box itself, not the vector's widened region).
cv::Mat training_stairs_profile(const cv::Mat& image, const cv::Rect& roi, std::uint64_t augment_seed,
                                const StairsProfileSpec& spec, const AugmentParams& augment);
/// Frame-disjoint cross-validation of one (C, gamma) for both stages of the hierarchical SVM: rows of one
/// group (frame) are all in one of `folds` folds (seeded); error = mean over wall / stairs / slope of the
/// held-out rows' per-class error of HierarchicalSvm::predict. `base` gives kernel and poly settings.
struct GroupedCvCell {
    double C = 0, gamma = 0, error = 1;
    double class_error[4] = {0, 0, 0, 0};  // indexed by ObstacleClass
};
struct GroupedCvResult {
    double C = 0, gamma = 0, error = 1;
    std::vector<GroupedCvCell> cells;
    Json to_json() const;
};
Result<GroupedCvResult> grouped_cv_hierarchical(
    const cv::Mat& features, const std::vector<ObstacleClass>& classes, const std::vector<int>& groups,
    const HierarchicalSvmParams& base, const std::vector<double>& Cs, const std::vector<double>& gammas,
    int folds, std::uint64_t seed, int threads);
/// Fold of each row: groups shuffled (seeded), dealt round-robin into `folds` folds.
std::vector<int> group_folds(const std::vector<int>& groups, int folds, std::uint64_t seed);

/// Step 3: PCA and the hierarchical SVM on those ROIs.
struct ClassifierHead {
    ObstaclePca pca;
    HierarchicalSvm svm;
};
/// `cv_out`: with params.cv_by_frame, the grid and the choice.
Result<ClassifierHead> train_classifier_head(const std::vector<LabelledFrame>& frames,
                                             const std::vector<ClassifierSample>& samples,
                                             const ObstacleTrainingParams& params,
                                             GroupedCvResult* cv_out = nullptr);

/// Splits frames into training and held-out sets, stratified by class (seeded).
void split_frames(const std::vector<LabelledFrame>& frames, double held_out_fraction, std::uint64_t seed,
                  std::vector<LabelledFrame>& train, std::vector<LabelledFrame>& held_out);

/// All three steps; writes the bundle into `out_dir` (created). `log` receives one line per step and stage.
Result<ObstacleTrainingReport> train_obstacle_bundle(const std::vector<LabelledFrame>& frames,
                                                     const ObstacleTrainingParams& params,
                                                     const std::string& out_dir,
                                                     const std::function<void(const std::string&)>& log = {});

}  // namespace ers::recognition
