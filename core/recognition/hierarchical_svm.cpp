#include "recognition/hierarchical_svm.hpp"

#include <immintrin.h>
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "common/opencv_error.hpp"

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

// OpenCV's calc_rbf for n support vectors at once (svt: d x n, dimension-major): for each one the double
// sum of its float differences to x squared, two at a time (s += t0*t0 + t1*t1) in steps of 4 variables,
// the rest one at a time, times -gamma, as a float. Each lane does calc_rbf's operations in calc_rbf's
// order (no reassociation, no FMA: neither target enables it), so the floats are calc_rbf's.
__attribute__((target_clones("avx2", "default"))) void rbf_exponents(int n, int d, const float* svt,
                                                                     const float* x, double neg_gamma,
                                                                     double* s, float* out) {
    for (int j = 0; j < n; ++j) s[j] = 0.0;
    int k = 0;
    for (; k <= d - 4; k += 4) {
        const float* a0 = svt + static_cast<std::size_t>(k) * n;
        const float* a1 = a0 + n;
        const float* a2 = a1 + n;
        const float* a3 = a2 + n;
        const float x0 = x[k], x1 = x[k + 1], x2 = x[k + 2], x3 = x[k + 3];
        for (int j = 0; j < n; ++j) {
            double t0 = a0[j] - x0;
            double t1 = a1[j] - x1;
            s[j] += t0 * t0 + t1 * t1;
            t0 = a2[j] - x2;
            t1 = a3[j] - x3;
            s[j] += t0 * t0 + t1 * t1;
        }
    }
    for (; k < d; ++k) {
        const float* a = svt + static_cast<std::size_t>(k) * n;
        const float xk = x[k];
        for (int j = 0; j < n; ++j) {
            const double t0 = a[j] - xk;
            s[j] += t0 * t0;
        }
    }
    for (int j = 0; j < n; ++j) out[j] = static_cast<float>(s[j] * neg_gamma);
}

// The same floats with AVX-512 (session 10), on the support vectors in blocks of 32 (svb: per block d rows
// of 32 floats, the last block padded with zeros): the 32 sums stay in four registers over all d variables
// instead of going through memory every 4 variables. Each lane still does calc_rbf's operations in its
// order: the float difference, its square and the pair sum in double, s += pair, no FMA (fp-contract off).
// GCC 12 warns on its own headers' _mm512_undefined_* placeholders here (a known false positive).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#define ERS_LO(v) _mm512_cvtps_pd(_mm512_castps512_ps256(v))
#define ERS_HI(v) _mm512_cvtps_pd(_mm256_castpd_ps(_mm512_extractf64x4_pd(_mm512_castps_pd(v), 1)))
// s += t0*t0 + t1*t1 of the float differences da, db (converted to double).
#define ERS_SQ2(s, da, db)                                                                     \
    do {                                                                                       \
        const __m512d t0_ = (da), t1_ = (db);                                                  \
        s = _mm512_add_pd(s, _mm512_add_pd(_mm512_mul_pd(t0_, t0_), _mm512_mul_pd(t1_, t1_))); \
    } while (0)
#define ERS_SQ1(s, da)                                 \
    do {                                               \
        const __m512d t0_ = (da);                      \
        s = _mm512_add_pd(s, _mm512_mul_pd(t0_, t0_)); \
    } while (0)
// One block of 32 support vectors (blk: d rows of 32) against x: 32 floats to out.
__attribute__((target("avx512f"), optimize("fp-contract=off"))) void rbf_block_512(int d, const float* blk,
                                                                                   const float* x,
                                                                                   double neg_gamma,
                                                                                   float* out) {
    const __m512d g = _mm512_set1_pd(neg_gamma);
    {
        __m512d s0 = _mm512_setzero_pd(), s1 = s0, s2 = s0, s3 = s0;
        int k = 0;
        for (; k <= d - 4; k += 4) {
            const float* a = blk + static_cast<std::size_t>(k) * 32;
            for (int h = 0; h < 2; ++h) {  // variables (k, k + 1), then (k + 2, k + 3)
                const float* p = a + 64 * h;
                const __m512 va = _mm512_set1_ps(x[k + 2 * h]), vb = _mm512_set1_ps(x[k + 2 * h + 1]);
                const __m512 a0 = _mm512_sub_ps(_mm512_loadu_ps(p), va);
                const __m512 a1 = _mm512_sub_ps(_mm512_loadu_ps(p + 16), va);
                const __m512 b0 = _mm512_sub_ps(_mm512_loadu_ps(p + 32), vb);
                const __m512 b1 = _mm512_sub_ps(_mm512_loadu_ps(p + 48), vb);
                ERS_SQ2(s0, ERS_LO(a0), ERS_LO(b0));
                ERS_SQ2(s1, ERS_HI(a0), ERS_HI(b0));
                ERS_SQ2(s2, ERS_LO(a1), ERS_LO(b1));
                ERS_SQ2(s3, ERS_HI(a1), ERS_HI(b1));
            }
        }
        for (; k < d; ++k) {
            const float* a = blk + static_cast<std::size_t>(k) * 32;
            const __m512 va = _mm512_set1_ps(x[k]);
            const __m512 a0 = _mm512_sub_ps(_mm512_loadu_ps(a), va);
            const __m512 a1 = _mm512_sub_ps(_mm512_loadu_ps(a + 16), va);
            ERS_SQ1(s0, ERS_LO(a0));
            ERS_SQ1(s1, ERS_HI(a0));
            ERS_SQ1(s2, ERS_LO(a1));
            ERS_SQ1(s3, ERS_HI(a1));
        }
        float* o = out;
        _mm256_storeu_ps(o, _mm512_cvtpd_ps(_mm512_mul_pd(s0, g)));
        _mm256_storeu_ps(o + 8, _mm512_cvtpd_ps(_mm512_mul_pd(s1, g)));
        _mm256_storeu_ps(o + 16, _mm512_cvtpd_ps(_mm512_mul_pd(s2, g)));
        _mm256_storeu_ps(o + 24, _mm512_cvtpd_ps(_mm512_mul_pd(s3, g)));
    }
}
__attribute__((target("avx512f"), optimize("fp-contract=off"))) void rbf_exponents_512(
    int blocks, int d, const float* svb, const float* x, double neg_gamma, float* out) {
    for (int b = 0; b < blocks; ++b)
        rbf_block_512(d, svb + static_cast<std::size_t>(b) * d * 32, x, neg_gamma,
                      out + static_cast<std::size_t>(b) * 32);
}
#undef ERS_LO
#undef ERS_HI
#undef ERS_SQ2
#undef ERS_SQ1
#pragma GCC diagnostic pop

}  // namespace

SvmMargin::SvmMargin(const cv::Ptr<cv::ml::SVM>& svm, SvmPath path) : svm_(svm) {
    if (!svm || !svm->isTrained() || svm->getType() != cv::ml::SVM::C_SVC ||
        svm->getKernelType() != cv::ml::SVM::RBF)
        return;
    const cv::Mat sv = svm->getSupportVectors();
    if (sv.empty() || sv.type() != CV_32F || !sv.isContinuous()) return;
    cv::Mat alpha, index;
    try {
        rho_ = svm->getDecisionFunction(0, alpha, index);
    } catch (const cv::Exception&) {
        return;
    }
    // Two classes: one decision function (a second one means more classes: predict() then).
    if (alpha.empty() || alpha.type() != CV_64F || index.type() != CV_32S || alpha.total() != index.total())
        return;
    {
        cv::Mat a2, i2;
        bool more = true;
        try {
            svm->getDecisionFunction(1, a2, i2);
        } catch (const cv::Exception&) {
            more = false;
        }
        if (more) return;
    }
    const int n = sv.rows, d = sv.cols;
    if (d != svm->getVarCount()) return;
    for (int i = 0; i < static_cast<int>(index.total()); ++i)
        if (index.at<int>(i) < 0 || index.at<int>(i) >= n) return;
    // Rows to check a path against predict() on: support vectors and their mean.
    cv::Mat mean;
    cv::reduce(sv, mean, 0, cv::REDUCE_AVG, CV_32F);
    const cv::Mat checks[] = {sv.row(0).clone(), sv.row(n - 1).clone(), mean};
    if (path != SvmPath::Exact) {  // session 11: the fast kernel, one coefficient per support vector
        std::vector<double> a(static_cast<std::size_t>(n), 0.0);
        for (int i = 0; i < static_cast<int>(index.total()); ++i)
            a[static_cast<std::size_t>(index.at<int>(i))] += alpha.at<double>(i);
        fast_ = RbfDotKernel(sv, a, svm->getGamma(), rho_, path);
        bool ok = !fast_.empty();
        for (const cv::Mat& r : checks) {
            if (!ok) break;
            const float want = svm->predict(r, cv::noArray(), cv::ml::StatModel::RAW_OUTPUT);
            const float got = fast_(r.ptr<float>(0));
            ok = std::abs(got - want) <= 2e-3f * (1.0f + std::abs(want));
        }
        if (ok) {
            d_ = d;
            return;
        }
        fast_ = RbfDotKernel();  // a kernel that does not agree: the exact path below
    }
    svt_.resize(static_cast<std::size_t>(n) * d);
    for (int j = 0; j < n; ++j)
        for (int k = 0; k < d; ++k) svt_[static_cast<std::size_t>(k) * n + j] = sv.at<float>(j, k);
    if (__builtin_cpu_supports("avx512f")) {  // rbf_exponents_512's blocks of 32
        const int blocks = (n + 31) / 32;
        svb_.assign(static_cast<std::size_t>(blocks) * d * 32, 0.0f);
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < d; ++k)
                svb_[(static_cast<std::size_t>(j / 32) * d + k) * 32 + j % 32] = sv.at<float>(j, k);
    }
    alpha_.assign(alpha.ptr<double>(), alpha.ptr<double>() + alpha.total());
    index_.assign(index.ptr<int>(), index.ptr<int>() + index.total());
    gamma_ = -svm->getGamma();
    n_ = n;
    d_ = d;
    // A check against predict() on a few rows (support vectors and their mean): any difference (an OpenCV
    // whose predict() differs from the one this mirrors) turns the vectorised path off.
    for (const cv::Mat& r : checks) {
        const float want = svm->predict(r, cv::noArray(), cv::ml::StatModel::RAW_OUTPUT);
        const float got = (*this)(r);
        if (std::memcmp(&want, &got, sizeof want) != 0) {
            n_ = 0;
            return;
        }
    }
}

float SvmMargin::operator()(const cv::Mat& row) const {
    if (svm_.empty()) return 0.0f;
    if (!fast_.empty() && row.type() == CV_32F && row.rows == 1 && row.cols == d_ && row.isContinuous())
        return fast_(row.ptr<float>(0));
    if (n_ <= 0 || row.type() != CV_32F || row.rows != 1 || row.cols != d_ || !row.isContinuous())
        return svm_->predict(row, cv::noArray(), cv::ml::StatModel::RAW_OUTPUT);
    thread_local std::vector<double> s;
    thread_local std::vector<float> k;
    if (!svb_.empty()) {
        const int blocks = (n_ + 31) / 32;
        k.resize(static_cast<std::size_t>(blocks) * 32);
        rbf_exponents_512(blocks, d_, svb_.data(), row.ptr<float>(0), gamma_, k.data());
    } else {
        s.resize(static_cast<std::size_t>(n_));
        k.resize(static_cast<std::size_t>(n_));
        rbf_exponents(n_, d_, svt_.data(), row.ptr<float>(0), gamma_, s.data(), k.data());
    }
    cv::Mat K(1, n_, CV_32F, k.data());
    cv::exp(K, K);
    const float max_val = static_cast<float>(FLT_MAX * 1e-3);  // SVMKernelImpl::calc's clamp
    for (int j = 0; j < n_; ++j)
        if (k[static_cast<std::size_t>(j)] > max_val) k[static_cast<std::size_t>(j)] = max_val;
    double sum = -rho_;
    for (std::size_t i = 0; i < alpha_.size(); ++i) sum += alpha_[i] * k[static_cast<std::size_t>(index_[i])];
    return static_cast<float>(sum);
}

void SvmMargin::margins(const float* const* x, int rows, float* out) const {
    if (!fast_.empty()) {
        fast_.margins(x, rows, out);
        return;
    }
    const int d = n_ > 0 ? d_ : (svm_ ? svm_->getVarCount() : 0);
    for (int i = 0; i < rows; ++i) out[i] = (*this)(cv::Mat(1, d, CV_32F, const_cast<float*>(x[i])));
}

void SvmMargin::margins(const std::vector<cv::Mat>& rows, float* out) const {
    const int d = n_ > 0 || !fast_.empty() ? d_ : -1;
    std::vector<const float*> x;
    std::vector<int> at;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const cv::Mat& r = rows[i];
        if (d > 0 && r.type() == CV_32F && r.rows == 1 && r.cols == d && r.isContinuous()) {
            x.push_back(r.ptr<float>(0));
            at.push_back(static_cast<int>(i));
        } else {
            out[i] = (*this)(r);
        }
    }
    std::vector<float> m(x.size());
    margins(x.data(), static_cast<int>(x.size()), m.data());
    for (std::size_t j = 0; j < at.size(); ++j) out[at[j]] = m[j];
}

namespace {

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

// Stage 2's training row i: the features, with the stage-2 block's row appended when there is one.
cv::Mat stage2_row(const cv::Mat& features, const cv::Mat& stage2_extra, int i) {
    if (stage2_extra.empty()) return features.row(i);
    cv::Mat r;
    cv::hconcat(features.row(i), stage2_extra.row(i), r);
    return r;
}

}  // namespace

Result<HierarchicalSvm> HierarchicalSvm::train(const cv::Mat& features,
                                               const std::vector<ObstacleClass>& classes,
                                               const HierarchicalSvmParams& params,
                                               const cv::Mat& stage2_extra) {
    if (features.type() != CV_32F || features.rows != static_cast<int>(classes.size()))
        return Error{"features must be N x D CV_32F with one class per row", "svm"};
    if (!stage2_extra.empty() && (stage2_extra.type() != CV_32F || stage2_extra.rows != features.rows))
        return Error{"stage-2 block must be N x E CV_32F, one row per feature row", "svm"};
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
        x2.push_back(stage2_row(features, stage2_extra, i));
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
        out.make_margins();
    } catch (const cv::Exception& e) {
        return Error{std::string("SVM training failed: ") + e.what(), "svm"};
    }
    return out;
}

Status HierarchicalSvm::retrain_stairs(const cv::Mat& features, const std::vector<ObstacleClass>& classes,
                                       const HierarchicalSvmParams& params, const cv::Mat& stage2_extra) {
    if (!wall_) return Error{"no stage 1 to keep", "svm"};
    if (features.type() != CV_32F || features.rows != static_cast<int>(classes.size()) ||
        features.cols != wall_->getVarCount())
        return Error{"features must be N x (stage 1's size) CV_32F with one class per row", "svm"};
    if (!stage2_extra.empty() && (stage2_extra.type() != CV_32F || stage2_extra.rows != features.rows))
        return Error{"stage-2 block must be N x E CV_32F, one row per feature row", "svm"};
    cv::Mat x2, y2;
    int stairs = 0, slopes = 0;
    for (int i = 0; i < features.rows; ++i) {
        const ObstacleClass c = classes[static_cast<std::size_t>(i)];
        if (c != ObstacleClass::Stairs && c != ObstacleClass::Slope) continue;
        x2.push_back(stage2_row(features, stage2_extra, i));
        y2.push_back(c == ObstacleClass::Stairs ? 0 : 1);
        (c == ObstacleClass::Stairs ? stairs : slopes)++;
    }
    if (stairs < 2 || slopes < 2) return Error{"need at least 2 samples of each of stairs and slope", "svm"};
    try {
        stairs_ = train_stage(x2, y2, params);
        make_margins();
    } catch (const cv::Exception& e) {
        return Error{std::string("SVM training failed: ") + e.what(), "svm"};
    }
    return {};
}

Status HierarchicalSvm::retrain_wall(const cv::Mat& features, const std::vector<ObstacleClass>& classes,
                                     const HierarchicalSvmParams& params) {
    if (!wall_) return Error{"no stage 1 to replace", "svm"};
    if (features.type() != CV_32F || features.rows != static_cast<int>(classes.size()) ||
        features.cols != wall_->getVarCount())
        return Error{"features must be N x (stage 1's size) CV_32F with one class per row", "svm"};
    cv::Mat x1, y1;
    int walls = 0, climbable = 0;
    for (int i = 0; i < features.rows; ++i) {
        const ObstacleClass c = classes[static_cast<std::size_t>(i)];
        if (c == ObstacleClass::None) continue;
        x1.push_back(features.row(i));
        y1.push_back(c == ObstacleClass::Wall ? 0 : 1);
        (c == ObstacleClass::Wall ? walls : climbable)++;
    }
    if (walls < 2 || climbable < 2)
        return Error{"need at least 2 samples of each of wall and climbable", "svm"};
    try {
        wall_ = train_stage(x1, y1, params);
        make_margins();
    } catch (const cv::Exception& e) {
        return Error{std::string("SVM training failed: ") + e.what(), "svm"};
    }
    return {};
}

namespace {
// Stage 2's row: the first d1 features and the stage-2 block (zeros when none is given or it has the wrong
// shape; a longer block, a bundle's view that no plain member reads, gives its prefix).
cv::Mat stage2_row(const cv::Mat& features, int d1, cv::Mat block, int extra) {
    if (block.rows == 1 && block.cols > extra && block.type() == CV_32F) block = block.colRange(0, extra);
    if (block.empty() || block.cols != extra || block.type() != CV_32F)
        block = cv::Mat::zeros(1, extra, CV_32F);
    cv::Mat r;
    cv::hconcat(features.reshape(1, 1).colRange(0, d1), block, r);
    return r;
}
}  // namespace

HierarchicalSvm::Decision HierarchicalSvm::predict(const cv::Mat& row) const {
    return predict_impl(row, {});
}

HierarchicalSvm::Decision HierarchicalSvm::predict_impl(const cv::Mat& row,
                                                        const std::function<cv::Mat()>& stage2_block) const {
    if (empty()) return Decision{};
    std::function<cv::Mat(int)> block;
    if (stage2_block) block = [&](int) { return stage2_block(); };
    return predict_batch({row}, block).front();
}

void HierarchicalSvm::stage1_margins(const std::vector<cv::Mat>& rows, std::vector<cv::Mat>& r,
                                     std::vector<double>& wm) const {
    const int n = static_cast<int>(rows.size());
    const int d1 = wall_->getVarCount();
    r.assign(rows.size(), cv::Mat());
    std::vector<const float*> x(rows.size());
    for (int i = 0; i < n; ++i) {
        const cv::Mat& row = rows[static_cast<std::size_t>(i)];
        cv::Mat& ri = r[static_cast<std::size_t>(i)];
        if (row.type() == CV_32F && row.isContinuous()) {
            ri = row;
        } else {
            row.convertTo(ri, CV_32F);
            if (!ri.isContinuous()) ri = ri.clone();
        }
        if (static_cast<int>(ri.total()) != d1) {
            (void)wall_->predict(ri);  // a row of the wrong size: predict()'s own error, as before
            cv::Mat z = cv::Mat::zeros(1, d1, CV_32F);
            const int c = std::min(d1, static_cast<int>(ri.total()));
            ri.reshape(1, 1).colRange(0, c).copyTo(z.colRange(0, c));
            ri = z;
        }
        x[static_cast<std::size_t>(i)] = ri.ptr<float>(0);
    }
    std::vector<float> m(rows.size());
    wall_margin_.margins(x.data(), n, m.data());
    std::vector<double> wsum;  // session 20: stage 1's members, the mean of every margin (none: m as is)
    if (!wall_members_.empty()) {
        wsum.assign(m.begin(), m.end());
        std::vector<float> mw(rows.size());
        for (const SvmMargin& mg : wall_member_margins_) {
            mg.margins(x.data(), n, mw.data());
            for (int i = 0; i < n; ++i) wsum[static_cast<std::size_t>(i)] += mw[static_cast<std::size_t>(i)];
        }
        for (double& w : wsum) w /= static_cast<double>(wall_members_.size() + 1);
    }
    wm.resize(rows.size());
    for (int i = 0; i < n; ++i)
        wm[static_cast<std::size_t>(i)] =
            wsum.empty() ? m[static_cast<std::size_t>(i)] : wsum[static_cast<std::size_t>(i)];
}

double HierarchicalSvm::wall_margin(const cv::Mat& row) const {
    if (empty()) return 0.0;
    std::vector<cv::Mat> r;
    std::vector<double> wm;
    stage1_margins({row}, r, wm);
    return wm.front();
}

std::vector<HierarchicalSvm::Decision> HierarchicalSvm::predict_batch(
    const std::vector<cv::Mat>& rows, const std::function<cv::Mat(int)>& stage2_block) const {
    const int n = static_cast<int>(rows.size());
    std::vector<Decision> out(rows.size());
    if (empty() || n == 0) return out;
    // One kernel evaluation per stage: OpenCV's two-class label is the smaller one (0) exactly when the
    // decision value is > 0 (SVMImpl::predict votes `sum > 0 ? i : j`), so the label is read off the
    // margin instead of a second predict() over every support vector (tests/recognition/
    // test_hierarchical_svm.cpp checks that they agree).
    const int d1 = wall_->getVarCount();
    std::vector<cv::Mat> r(rows.size());
    std::vector<double> wm;
    stage1_margins(rows, r, wm);
    std::vector<int> climb;  // the rows stage 2 is asked about
    for (int i = 0; i < n; ++i) {
        Decision& d = out[static_cast<std::size_t>(i)];
        d.wall_margin = wm[static_cast<std::size_t>(i)];
        if (d.wall_margin > 0) {
            d.cls = ObstacleClass::Wall;
        } else {
            d.reached_stage2 = true;
            climb.push_back(i);
        }
    }
    if (climb.empty()) return out;
    const int k = static_cast<int>(climb.size());
    // Stage 2's rows: the features, and with a stage-2 block (session 10) the block appended (zeros when
    // none is given or it has the wrong shape); a member reading fewer values reads the row's prefix.
    const int extra = stage2_extra();
    std::vector<cv::Mat> r2(climb.size());
    std::vector<const float*> x2(climb.size());
    for (int j = 0; j < k; ++j) {
        const int i = climb[static_cast<std::size_t>(j)];
        const cv::Mat& ri = r[static_cast<std::size_t>(i)];
        cv::Mat& rj = r2[static_cast<std::size_t>(j)];
        rj = extra > 0 ? stage2_row(ri, d1, stage2_block ? stage2_block(i) : cv::Mat(), extra) : ri;
        x2[static_cast<std::size_t>(j)] = rj.ptr<float>(0);
    }
    std::vector<double> mean(climb.size(), 0.0);
    stage2_means(x2.data(), k, d1, mean.data());
    for (int j = 0; j < k; ++j) {
        Decision& d = out[static_cast<std::size_t>(climb[static_cast<std::size_t>(j)])];
        d.stairs_margin = mean[static_cast<std::size_t>(j)];
        d.cls = d.stairs_margin > 0 ? ObstacleClass::Stairs : ObstacleClass::Slope;
    }
    return out;
}

void HierarchicalSvm::stage2_means(const float* const* x, int k, int d1, double* mean) const {
    std::vector<float> mm(static_cast<std::size_t>(k));
    std::fill(mean, mean + k, 0.0);
    auto add = [&](const SvmMargin& margin, const float* const* rows) {
        margin.margins(rows, k, mm.data());
        for (int j = 0; j < k; ++j) mean[j] += mm[static_cast<std::size_t>(j)];
    };
    add(stairs_margin_, x);
    for (const SvmMargin& mg : member_margins_) add(mg, x);
    if (!view_members_.empty()) {  // session 21: each reads its slice of the block
        std::vector<const float*> xv(static_cast<std::size_t>(k));
        for (std::size_t v = 0; v < view_members_.size(); ++v) {
            for (int j = 0; j < k; ++j) xv[static_cast<std::size_t>(j)] = x[j] + d1 + view_offsets_[v];
            add(view_member_margins_[v], xv.data());
        }
    }
    const std::size_t others = members_.size() + view_members_.size();
    if (others > 0)
        for (int j = 0; j < k; ++j) mean[j] /= static_cast<double>(others + 1);
}

double HierarchicalSvm::stage2_margin(const cv::Mat& row, const cv::Mat& stage2_block) const {
    if (empty()) return 0.0;
    const int d1 = wall_->getVarCount(), extra = stage2_extra();
    const cv::Mat r = extra > 0 ? stage2_row(row, d1, stage2_block, extra) : row.reshape(1, 1);
    const float* x = r.ptr<float>(0);
    double mean = 0.0;
    stage2_means(&x, 1, d1, &mean);
    return mean;
}

void HierarchicalSvm::make_margins() {
    wall_margin_ = SvmMargin(wall_, path_);
    stairs_margin_ = SvmMargin(stairs_, path_);
    member_margins_.clear();
    for (const auto& m : members_) member_margins_.emplace_back(m, path_);
    view_member_margins_.clear();
    for (const auto& m : view_members_) view_member_margins_.emplace_back(m, path_);
    wall_member_margins_.clear();
    for (const auto& m : wall_members_) wall_member_margins_.emplace_back(m, path_);
}

void HierarchicalSvm::set_svm_path(SvmPath path) {
    path_ = path;
    if (wall_ && stairs_) make_margins();
}

int HierarchicalSvm::stage2_extra() const {
    int e = 0;
    for (int x : stage2_extras()) e = std::max(e, x);
    for (std::size_t v = 0; v < view_members_.size(); ++v)
        e = std::max(e, view_offsets_[v] + view_members_[v]->getVarCount());
    return e;
}

Status HierarchicalSvm::add_stairs_view_member(const cv::Ptr<cv::ml::SVM>& svm, int offset) {
    if (!wall_ || !svm || !svm->isTrained() || offset < 0)
        return Error{"no stage 1, an untrained SVM or a negative offset", "svm"};
    view_members_.push_back(svm);
    view_offsets_.push_back(offset);
    make_margins();
    return {};
}

std::vector<int> HierarchicalSvm::stage2_extras() const {
    std::vector<int> out;
    if (!wall_ || !stairs_) return out;
    out.push_back(stairs_->getVarCount() - wall_->getVarCount());
    for (const auto& m : members_) out.push_back(m->getVarCount() - wall_->getVarCount());
    return out;
}

Status HierarchicalSvm::add_stairs_member(const cv::Ptr<cv::ml::SVM>& svm) {
    if (!wall_ || !svm || !svm->isTrained()) return Error{"no stage 1, or an untrained SVM", "svm"};
    if (svm->getVarCount() < wall_->getVarCount())
        return Error{"stage-2 member reads fewer features than stage 1", "svm"};
    members_.push_back(svm);
    make_margins();
    return {};
}

Status HierarchicalSvm::add_wall_member(const cv::Ptr<cv::ml::SVM>& svm) {
    if (!wall_ || !svm || !svm->isTrained()) return Error{"no stage 1, or an untrained SVM", "svm"};
    if (svm->getVarCount() != wall_->getVarCount())
        return Error{"stage-1 member reads another number of features than stage 1", "svm"};
    wall_members_.push_back(svm);
    make_margins();
    return {};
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
        return Error{"malformed SVM model: " + opencv_error_text(e), path};
    }
    if (!svm || !svm->isTrained() || svm->getSupportVectors().empty())
        return Error{"malformed SVM model (no trained opencv_ml_svm found)", path};
    return svm;
}
}  // namespace

Result<cv::Ptr<cv::ml::SVM>> load_svm_file(const std::string& path) {
    return load_stage(path);
}

Result<HierarchicalSvm> HierarchicalSvm::load(const std::string& wall_path, const std::string& stairs_path) {
    auto w = load_stage(wall_path);
    if (!w) return w.error();
    auto s = load_stage(stairs_path);
    if (!s) return s.error();
    if ((*w)->getVarCount() > (*s)->getVarCount())  // stage 2 may read a block after them (session 10)
        return Error{"feature size differs from svm-wall.yml's (" + std::to_string((*w)->getVarCount()) + ")",
                     stairs_path};
    HierarchicalSvm out;
    out.wall_ = *w;
    out.stairs_ = *s;
    out.make_margins();
    return out;
}

}  // namespace ers::recognition
