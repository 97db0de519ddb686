#include "recognition/model_bundle.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace ers::recognition {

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
        return Error{std::string("malformed cascade: ") + e.what(), cascade_path};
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
    const std::string manifest_path = bundle_path(dir, bundle_file::kManifest);
    std::ifstream in(manifest_path);
    if (!in) return Error{"missing or unreadable manifest", manifest_path};
    std::stringstream text;
    text << in.rdbuf();
    auto manifest = Json::parse(text.str());
    if (!manifest) return Error{"malformed manifest: " + manifest.error().what(), manifest_path};
    if (!manifest->is_object()) return Error{"malformed manifest: not a JSON object", manifest_path};
    b.manifest = std::move(*manifest);
    return b;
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
