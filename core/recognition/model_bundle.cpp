#include "recognition/model_bundle.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/opencv_error.hpp"
#include "recognition/training_samples.hpp"

namespace ers::recognition {

cv::Mat ModelBundle::stage2_block(const cv::Mat& image, const cv::Rect& box) const {
    if (pca.has_stairs_view() && svm.stage2_extra() <= pca.stairs_profile_spec().size())
        return pca.stairs_profile_features(image, box);
    return pca.stairs_features(image, box);
}

std::string bundle_path(const std::string& dir, const std::string& file) {
    return (std::filesystem::path(dir) / file).string();
}

Result<ModelBundle> ModelBundle::load(const std::string& dir) {
    if (!std::filesystem::is_directory(dir)) return Error{"model bundle directory not found", dir};
    ModelBundle b;
    b.dir = dir;
    const std::string cascade_path = bundle_path(dir, bundle_file::kCascade);
    if (!std::ifstream(cascade_path).good()) return Error{"missing or unreadable cascade", cascade_path};
    try {
        if (!b.cascade.load(cascade_path) || b.cascade.empty())
            return Error{"malformed cascade (cv::CascadeClassifier cannot load it)", cascade_path};
        b.window = b.cascade.getOriginalWindowSize();
    } catch (const cv::Exception& e) {
        return Error{"malformed cascade: " + opencv_error_text(e), cascade_path};
    }
    auto pca = ObstaclePca::load(bundle_path(dir, bundle_file::kPca));
    if (!pca) return pca.error();
    b.pca = std::move(*pca);
    auto svm = HierarchicalSvm::load(bundle_path(dir, bundle_file::kSvmWall),
                                     bundle_path(dir, bundle_file::kSvmStairs));
    if (!svm) return svm.error();
    b.svm = std::move(*svm);
    if (b.svm.feature_size() != b.pca.components())
        return Error{"SVM expects " + std::to_string(b.svm.feature_size()) + " features but pca.yml gives " +
                         std::to_string(b.pca.components()),
                     bundle_path(dir, bundle_file::kSvmWall)};
    // A stage's further members, PREFIX1.yml, PREFIX2.yml, ... up to the first missing number.
    auto load_members = [&](const std::string& prefix, auto add) -> Status {
        for (int k = 1;; ++k) {
            const std::string mp = bundle_path(dir, prefix + std::to_string(k) + ".yml");
            if (!std::filesystem::exists(mp)) return {};
            auto member = load_svm_file(mp);
            if (!member) return member.error();
            if (auto st = add(*member); !st) return Error{st.error().message, mp};
        }
    };
    // session 10: more stage-2 SVMs; session 20: more stage-1 SVMs
    if (auto st = load_members(bundle_file::kSvmStairsMemberPrefix,
                               [&](const cv::Ptr<cv::ml::SVM>& m) { return b.svm.add_stairs_member(m); });
        !st)
        return st.error();
    if (auto st = load_members(bundle_file::kSvmWallMemberPrefix,
                               [&](const cv::Ptr<cv::ml::SVM>& m) { return b.svm.add_wall_member(m); });
        !st)
        return st.error();
    const std::string manifest_path = bundle_path(dir, bundle_file::kManifest);
    std::ifstream in(manifest_path);
    if (!in) return Error{"missing or unreadable manifest", manifest_path};
    std::stringstream text;
    text << in.rdbuf();
    auto manifest = Json::parse(text.str());
    if (!manifest) return Error{"malformed manifest: " + manifest.error().what(), manifest_path};
    if (!manifest->is_object()) return Error{"malformed manifest: not a JSON object", manifest_path};
    if (const Json& c = manifest->at("detection").at("contrast");
        !c.is_null() && !(c.is_string() && is_contrast_mode(c.as_string())))
        return Error{
            "malformed manifest: detection.contrast must be \"none\", \"equalize\", \"clahe\" or \"stretch\"",
            manifest_path};
    b.manifest = std::move(*manifest);
    if (const std::string vp = bundle_path(dir, bundle_file::kSvmStairsView); std::filesystem::exists(vp)) {
        auto view = load_svm_file(vp);  // session 21
        if (!view) return view.error();
        if (!b.pca.has_stairs_view() || (*view)->getVarCount() != b.pca.stairs_view_components())
            return Error{"the view SVM reads " + std::to_string((*view)->getVarCount()) +
                             " values but pca.yml's aligned view gives " +
                             std::to_string(b.pca.stairs_view_components()),
                         vp};
        if (b.manifest.at("detection").at("view_weight").as_number(0.0) > 0) {
            b.view_decider = *view;  // session 22: decides beside the mean, not in it
        } else if (auto st = b.svm.add_stairs_view_member(*view, b.pca.stairs_profile_spec().size()); !st) {
            return Error{st.error().message, vp};
        }
    }
    {  // session 10's stage-2 block: each stage-2 SVM reads none of it or all of it
        const std::vector<int> extras = b.svm.stage2_extras();
        for (std::size_t k = 0; k < extras.size(); ++k)
            if (extras[k] != 0 && extras[k] != b.pca.stairs_profile_spec().size() &&
                extras[k] !=
                    b.pca.stairs_profile_spec().base_size() &&  // session 13: without its newer values
                extras[k] != b.pca.stairs_features_size())      // session 21: with the view
                return Error{
                    "stairs SVM reads " + std::to_string(extras[k]) +
                        " values after the PCA features but pca.yml's stairs profile gives " +
                        std::to_string(b.pca.stairs_profile_spec().size()) +
                        (b.pca.has_stairs_view()
                             ? " (" + std::to_string(b.pca.stairs_features_size()) + " with its view)"
                             : std::string()),
                    k == 0
                        ? bundle_path(dir, bundle_file::kSvmStairs)
                        : bundle_path(dir, bundle_file::kSvmStairsMemberPrefix + std::to_string(k) + ".yml")};
    }
    if (const std::string vp = bundle_path(dir, bundle_file::kPcaObject); std::filesystem::exists(vp)) {
        auto vpca = ObstaclePca::load(vp);
        if (!vpca) return vpca.error();
        b.verifier_pca = std::move(*vpca);
    }
    auto verifier = load_verifier(bundle_path(dir, bundle_file::kSvmObject), b.object_pca().components());
    if (!verifier) return verifier.error();
    b.verifier = std::move(*verifier);
    return b;
}

Result<cv::Ptr<cv::ml::SVM>> load_verifier(const std::string& path, int features) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) return cv::Ptr<cv::ml::SVM>();
    if (!std::ifstream(path).good()) return Error{"unreadable verifier SVM", path};
    cv::Ptr<cv::ml::SVM> svm;
    try {
        svm = cv::Algorithm::load<cv::ml::SVM>(path);
    } catch (const cv::Exception& e) {
        return Error{"malformed verifier SVM: " + opencv_error_text(e), path};
    }
    if (!svm || !svm->isTrained() || svm->getSupportVectors().empty())
        return Error{"malformed verifier SVM (no trained opencv_ml_svm found)", path};
    if (svm->getVarCount() != features)
        return Error{"verifier SVM expects " + std::to_string(svm->getVarCount()) +
                         " features but pca.yml gives " + std::to_string(features),
                     path};
    return svm;
}

Status save_bundle_parts(const std::string& dir, const ObstaclePca& pca, const HierarchicalSvm& svm,
                         const Json& manifest) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) return Error{"cannot create directory: " + ec.message(), dir};
    if (auto st = pca.save(bundle_path(dir, bundle_file::kPca)); !st) return st;
    if (auto st =
            svm.save(bundle_path(dir, bundle_file::kSvmWall), bundle_path(dir, bundle_file::kSvmStairs));
        !st)
        return st;
    const std::string manifest_path = bundle_path(dir, bundle_file::kManifest);
    std::ofstream out(manifest_path);
    if (!out) return Error{"cannot write", manifest_path};
    out << manifest.dump() << "\n";
    if (!out) return Error{"cannot write", manifest_path};
    return {};
}

}  // namespace ers::recognition
