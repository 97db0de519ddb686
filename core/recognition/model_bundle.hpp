#pragma once
// A trained obstacle-recogniser bundle: one directory holding the ROI cascade (cascade.xml, OpenCV's
// cascade format), the PCA (pca.yml), the two SVM stages (svm-wall.yml, svm-stairs.yml) and manifest.json
// (window, components, kernels, seeds, training data, measured accuracies). `ers train` writes one;
// resources/models/obstacles/ is the shipped default.
//   auto bundle = ModelBundle::load(ers::resource_path("models/obstacles"));
//   if (!bundle) { std::cerr << bundle.error().what() << "\n"; return 2; }   // names the bad file

#include <opencv2/objdetect.hpp>
#include <string>

#include "common/json.hpp"
#include "common/result.hpp"
#include "recognition/hierarchical_svm.hpp"
#include "recognition/obstacle_pca.hpp"

namespace ers::recognition {

namespace bundle_file {
inline constexpr const char* kCascade = "cascade.xml";
inline constexpr const char* kPca = "pca.yml";
inline constexpr const char* kSvmWall = "svm-wall.yml";
inline constexpr const char* kSvmStairs = "svm-stairs.yml";
inline constexpr const char* kManifest = "manifest.json";
inline constexpr const char* kSvmObject = "svm-object.yml";  // optional verifier (stage 0)
/// Optional (session 10): more stage-2 SVMs, svm-stairs-1.yml, svm-stairs-2.yml, ... (the first missing
/// number ends the list); stage 2 decides on the mean of all their decision values and svm-stairs.yml's.
inline constexpr const char* kSvmStairsMemberPrefix = "svm-stairs-";
/// Optional (session 20): more stage-1 SVMs, svm-wall-1.yml, svm-wall-2.yml, ... (the same numbering); stage
/// 1 decides on the mean of their decision values and svm-wall.yml's. None: svm-wall.yml alone, as before.
inline constexpr const char* kSvmWallMemberPrefix = "svm-wall-";
/// Optional (session 21): a stage-2 SVM on the aligned view's components alone (pca.yml's stairs_view_*
/// block, after the row profile); it joins stage 2's mean. Needs the view in pca.yml. Session 22: with
/// manifest "detection" "view_weight" > 0 it does not join the mean but decides beside it
/// (ModelBundle::view_decider, RecognizerParams::view_weight).
inline constexpr const char* kSvmStairsView = "svm-stairs-view.yml";
inline constexpr const char* kPcaObject = "pca-object.yml";  // optional: the verifier's own PCA (session 8)
}  // namespace bundle_file

struct ModelBundle {
    std::string dir;
    cv::CascadeClassifier cascade;  // loaded from cascade.xml; NOT safe to run concurrently (see recogniser)
    cv::Size window;                // the cascade's detection window (pixels)
    ObstaclePca pca;
    HierarchicalSvm svm;
    Json manifest;  // manifest.json as read
    /// Optional stage 0 (svm-object.yml, `ers train --verifier-only`): C-SVC on the same PCA features,
    /// label 0 = obstacle, 1 = background (a cascade detection with no obstacle in it). Empty when the
    /// bundle has no svm-object.yml: the recogniser then takes the strongest detection as before.
    cv::Ptr<cv::ml::SVM> verifier;
    /// Optional pca-object.yml: the verifier's own vector and PCA (e.g. a bundle's previous pca.yml, whose
    /// svm-object.yml it was trained on, kept when a new classifier head changes the vector). Empty: the
    /// verifier reads pca.yml's features, as in every earlier bundle.
    ObstaclePca verifier_pca;
    /// The PCA the verifier reads (verifier_pca when present, else pca).
    const ObstaclePca& object_pca() const { return verifier_pca.empty() ? pca : verifier_pca; }
    /// Session 22: svm-stairs-view.yml when the manifest's "detection" has "view_weight" > 0: the aligned
    /// view's SVM kept out of stage 2's mean (a fifth voice among four confidently wrong members is outvoted)
    /// and asked once per frame, on the class box, by the recogniser's view rule. Empty otherwise.
    cv::Ptr<cv::ml::SVM> view_decider;
    /// Stage 2's block for `box` as its SVMs read it: pca.stairs_features(), without the view's components
    /// when no stage-2 SVM reads them (a view decider: no HOG for every box that reaches stage 2).
    cv::Mat stage2_block(const cv::Mat& image, const cv::Rect& box) const;

    /// Loads every file; a missing or malformed one gives an error whose `where` is that file's path
    /// (svm-object.yml may be missing; present but malformed, or of another feature size, it is an error).
    static Result<ModelBundle> load(const std::string& dir);
};

/// Path of `file` inside bundle directory `dir`.
std::string bundle_path(const std::string& dir, const std::string& file);

/// Loads an optional svm-object.yml: nullptr when `path` does not exist; an error naming it when it is
/// malformed or expects other than `features` inputs.
Result<cv::Ptr<cv::ml::SVM>> load_verifier(const std::string& path, int features);

/// Writes pca.yml, svm-wall.yml, svm-stairs.yml and manifest.json into `dir` (created when missing);
/// cascade.xml is written beside them by the caller (write_cascade_xml).
Status save_bundle_parts(const std::string& dir, const ObstaclePca& pca, const HierarchicalSvm& svm,
                         const Json& manifest);

}  // namespace ers::recognition
