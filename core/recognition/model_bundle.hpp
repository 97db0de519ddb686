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
}  // namespace bundle_file

struct ModelBundle {
    std::string dir;
    cv::CascadeClassifier cascade;  // loaded from cascade.xml; NOT safe to run concurrently (see recogniser)
    cv::Size window;                // the cascade's detection window (pixels)
    ObstaclePca pca;
    HierarchicalSvm svm;
    Json manifest;  // manifest.json as read

    /// Loads every file; a missing or malformed one gives an error whose `where` is that file's path.
    static Result<ModelBundle> load(const std::string& dir);
};

/// Path of `file` inside bundle directory `dir`.
std::string bundle_path(const std::string& dir, const std::string& file);

/// Writes pca.yml, svm-wall.yml, svm-stairs.yml and manifest.json into `dir` (created when missing);
/// cascade.xml is written beside them by the caller (write_cascade_xml).
Status save_bundle_parts(const std::string& dir, const ObstaclePca& pca, const HierarchicalSvm& svm,
                         const Json& manifest);

}  // namespace ers::recognition
