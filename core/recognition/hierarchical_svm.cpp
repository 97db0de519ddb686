#include "recognition/hierarchical_svm.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace ers::recognition {

const char* to_string(SvmKernel k) {
    switch (k) {
        case SvmKernel::Linear:
            return "linear";
        case SvmKernel::Poly:
            return "poly";
        case SvmKernel::Rbf:
            break;
    }
    return "rbf";
}

Result<SvmKernel> svm_kernel_from_string(const std::string& s) {
    if (s == "linear") return SvmKernel::Linear;
    if (s == "poly" || s == "polynomial") return SvmKernel::Poly;
    if (s == "rbf" || s == "RBF") return SvmKernel::Rbf;
    return Error{"unknown SVM kernel '" + s + "' (linear, poly or rbf)", "kernel"};
}

double HierarchicalSvm::Decision::score() const {
    return reached_stage2 ? std::abs(stairs_margin) : std::abs(wall_margin);
}

namespace {

cv::Ptr<cv::ml::SVM> make_svm(const HierarchicalSvmParams& p, double C, double gamma) {
    auto svm = cv::ml::SVM::create();
    svm->setType(cv::ml::SVM::C_SVC);
    switch (p.kernel) {
        case SvmKernel::Linear:
            svm->setKernel(cv::ml::SVM::LINEAR);
            break;
        case SvmKernel::Poly:
            svm->setKernel(cv::ml::SVM::POLY);
            svm->setDegree(p.poly_degree);
            svm->setCoef0(p.poly_coef0);
            break;
        case SvmKernel::Rbf:
            svm->setKernel(cv::ml::SVM::RBF);
            break;
    }
    svm->setC(C);
    svm->setGamma(gamma);
    svm->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 20000, 1e-4));
    return svm;
}

cv::Ptr<cv::ml::SVM> train_stage(const cv::Mat& x, const cv::Mat& labels, const HierarchicalSvmParams& p) {
    auto svm = make_svm(p, p.C, p.gamma);
    auto data = cv::ml::TrainData::create(x, cv::ml::ROW_SAMPLE, labels);
    if (p.cross_validate) {
        // Grids of C and gamma (geometric); the polynomial degree and coef0 stay fixed (a grid over them
        // multiplies the work for little gain). A grid with min == max holds a parameter fixed.
        const double step = std::max(1.1, p.grid_step);
        cv::ml::ParamGrid c_grid(0.01, 1000.0, step);
        cv::ml::ParamGrid gamma_grid =
            p.kernel == SvmKernel::Linear ? cv::ml::ParamGrid(1, 1, 2) : cv::ml::ParamGrid(1e-4, 2.0, step);
        auto fixed = [](double v) { return cv::ml::ParamGrid(v, v, 2.0); };
        svm->trainAuto(data, std::max(2, p.k_fold), c_grid, gamma_grid, fixed(0.1) /*p*/, fixed(0.1) /*nu*/,
                       fixed(p.poly_coef0 > 0 ? p.poly_coef0 : 1.0), fixed(std::max(1, p.poly_degree)),
                       /*balanced=*/true);
    } else {
        svm->train(data);
    }
    return svm;
}

double raw_margin(const cv::Ptr<cv::ml::SVM>& svm, const cv::Mat& row) {
    // OpenCV's two-class decision value is positive towards the smaller label (0 here).
    return svm->predict(row, cv::noArray(), cv::ml::StatModel::RAW_OUTPUT);
}

std::string describe(const cv::Ptr<cv::ml::SVM>& svm) {
    if (!svm) return "untrained";
    std::ostringstream o;
    const char* k = svm->getKernelType() == cv::ml::SVM::LINEAR ? "linear"
                    : svm->getKernelType() == cv::ml::SVM::POLY ? "poly"
                                                                : "rbf";
    o << k << " C=" << svm->getC();
    if (svm->getKernelType() != cv::ml::SVM::LINEAR) o << " gamma=" << svm->getGamma();
    if (svm->getKernelType() == cv::ml::SVM::POLY) o << " degree=" << svm->getDegree();
    o << " support_vectors=" << svm->getSupportVectors().rows;
    return o.str();
}

}  // namespace

Result<HierarchicalSvm> HierarchicalSvm::train(const cv::Mat& features,
                                               const std::vector<ObstacleClass>& classes,
                                               const HierarchicalSvmParams& params) {
    if (features.type() != CV_32F || features.rows != static_cast<int>(classes.size()))
        return Error{"features must be N x D CV_32F with one class per row", "svm"};
    cv::Mat x1, y1, x2, y2;
    int walls = 0, stairs = 0, slopes = 0;
    for (int i = 0; i < features.rows; ++i) {
        ObstacleClass c = classes[static_cast<std::size_t>(i)];
        if (c == ObstacleClass::None) continue;
        x1.push_back(features.row(i));
        y1.push_back(c == ObstacleClass::Wall ? 0 : 1);
        if (c == ObstacleClass::Wall) {
            ++walls;
            continue;
        }
        x2.push_back(features.row(i));
        y2.push_back(c == ObstacleClass::Stairs ? 0 : 1);
        (c == ObstacleClass::Stairs ? stairs : slopes)++;
    }
    if (walls < 2 || stairs < 2 || slopes < 2)
        return Error{"need at least 2 samples of each of wall, stairs and slope (have " +
                         std::to_string(walls) + ", " + std::to_string(stairs) + ", " +
                         std::to_string(slopes) + ")",
                     "svm"};
    HierarchicalSvm out;
    try {
        out.wall_ = train_stage(x1, y1, params);
        out.stairs_ = train_stage(x2, y2, params);
    } catch (const cv::Exception& e) {
        return Error{std::string("SVM training failed: ") + e.what(), "svm"};
    }
    return out;
}

HierarchicalSvm::Decision HierarchicalSvm::predict(const cv::Mat& row) const {
    Decision d;
    if (empty()) return d;
    cv::Mat r = row.type() == CV_32F ? row : cv::Mat();
    if (r.empty()) row.convertTo(r, CV_32F);
    // One kernel evaluation per stage: OpenCV's two-class label is the smaller one (0) exactly when the
    // decision value is > 0 (SVMImpl::predict votes `sum > 0 ? i : j`), so the label is read off the
    // margin instead of a second predict() over every support vector (tests/recognition/
    // test_hierarchical_svm.cpp checks that they agree).
    d.wall_margin = raw_margin(wall_, r);
    if (d.wall_margin > 0) {
        d.cls = ObstacleClass::Wall;
        return d;
    }
    d.reached_stage2 = true;
    d.stairs_margin = raw_margin(stairs_, r);
    d.cls = d.stairs_margin > 0 ? ObstacleClass::Stairs : ObstacleClass::Slope;
    return d;
}

std::string HierarchicalSvm::describe_wall_stage() const {
    return describe(wall_);
}
std::string HierarchicalSvm::describe_stairs_stage() const {
    return describe(stairs_);
}

Status HierarchicalSvm::save(const std::string& wall_path, const std::string& stairs_path) const {
    if (empty()) return Error{"SVM not trained", wall_path};
    try {
        wall_->save(wall_path);
        stairs_->save(stairs_path);
    } catch (const cv::Exception& e) {
        return Error{std::string("cannot write SVM: ") + e.what(), wall_path};
    }
    return {};
}

namespace {
Result<cv::Ptr<cv::ml::SVM>> load_stage(const std::string& path) {
    if (!std::ifstream(path).good()) return Error{"missing or unreadable SVM model", path};
    cv::Ptr<cv::ml::SVM> svm;
    try {
        svm = cv::Algorithm::load<cv::ml::SVM>(path);
    } catch (const cv::Exception& e) {
        return Error{std::string("malformed SVM model: ") + e.what(), path};
    }
    if (!svm || !svm->isTrained() || svm->getSupportVectors().empty())
        return Error{"malformed SVM model (no trained opencv_ml_svm found)", path};
    return svm;
}
}  // namespace

Result<HierarchicalSvm> HierarchicalSvm::load(const std::string& wall_path, const std::string& stairs_path) {
    auto w = load_stage(wall_path);
    if (!w) return w.error();
    auto s = load_stage(stairs_path);
    if (!s) return s.error();
    if ((*w)->getVarCount() != (*s)->getVarCount())
        return Error{"feature size differs from svm-wall.yml's (" + std::to_string((*w)->getVarCount()) + ")",
                     stairs_path};
    HierarchicalSvm out;
    out.wall_ = *w;
    out.stairs_ = *s;
    return out;
}

}  // namespace ers::recognition
