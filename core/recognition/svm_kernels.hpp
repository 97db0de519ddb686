#pragma once
// Session 11: a fast two-class RBF decision value for SvmMargin (hierarchical_svm.hpp), not bit for bit
// OpenCV's: the squared distances as ||x||^2 + ||sv||^2 - 2 x.sv (a float matrix-vector product over the
// support vectors, FMA), a vectorised float exp, the decision sum in double. On the shipped SVMs its margins
// are within 1.3e-4 of predict(RAW_OUTPUT) (tests/recognition/test_svm_margin.cpp states the bound).
// Three code paths, chosen at run time: AVX-512 (avx512f + fma), AVX2 (avx2 + fma), scalar.
//   RbfDotKernel k(svm->getSupportVectors(), alpha_per_sv, svm->getGamma(), rho, SvmPath::Fast);
//   float margin = k(row.ptr<float>(0));
//
// Which path SvmMargin takes by default: the ERS_SVM_PATH environment variable (exact | fast | avx512 |
// avx2 | scalar), read once; without it kDefaultSvmPath; set_default_svm_path() overrides both.

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "common/result.hpp"

namespace ers::recognition {

/// Exact: OpenCV's floats bit for bit (SvmMargin's session-6/10 path). Fast: the best of Avx512, Avx2,
/// Scalar that this CPU runs. Avx512 / Avx2 / Scalar: that path (a path the CPU lacks falls to the next).
enum class SvmPath { Exact, Fast, Avx512, Avx2, Scalar };

const char* to_string(SvmPath p);
/// "exact", "fast", "avx512", "avx2", "scalar".
Result<SvmPath> svm_path_from_string(const std::string& s);

/// The path when none is named (kDefaultSvmPath unless ERS_SVM_PATH or set_default_svm_path say otherwise).
/// Fast by default since session 11: `ers eval recognition --oracle-roi --threads 1 --streams 10 --seed S`
/// gives the session-10 figures on seeds 1-4 and `ers recognize sim:S,seed=1` the same classes, ROIs and
/// detections as the exact path on four scenarios (docs/recognition.md, "Session 11: the SVMs' cost").
inline constexpr SvmPath kDefaultSvmPath = SvmPath::Fast;
SvmPath default_svm_path();
/// For SvmMargins constructed after the call (HierarchicalSvm::set_svm_path rebuilds a loaded one's).
void set_default_svm_path(SvmPath p);
/// The path p runs as on this CPU (Exact stays Exact; Fast becomes Avx512, Avx2 or Scalar).
SvmPath resolve_svm_path(SvmPath p);

class RbfDotKernel {
  public:
    RbfDotKernel() = default;
    /// sv: n x d CV_32F; alpha: n coefficients, one per support vector (index already applied);
    /// value = sum_j alpha_j exp(-gamma ||x - sv_j||^2) - rho. path: Avx512, Avx2 or Scalar (or Fast).
    RbfDotKernel(const cv::Mat& sv, const std::vector<double>& alpha, double gamma, double rho, SvmPath path);
    /// x: d floats.
    float operator()(const float* x) const;
    /// rows values at once (x[i]: d floats each; out[i] = (*this)(x[i]), the same floats): each support
    /// vector is read once for up to 8 rows (AVX-512), as the sums are memory-bound.
    void margins(const float* const* x, int rows, float* out) const;
    bool empty() const { return n_ == 0; }
    int dims() const { return d_; }
    SvmPath path() const { return path_; }

    static constexpr int kGroup = 32;  // support vectors per group: d x 32 floats each, zero-padded

  private:
    int n_ = 0, d_ = 0, groups_ = 0;
    float neg_gamma_ = 0.0f;
    double rho_ = 0.0;
    SvmPath path_ = SvmPath::Scalar;
    // groups_ x d_ x 32, shared by copies; 2-MB aligned and madvise(MADV_HUGEPAGE) when >= 1 MB (the
    // sums stream it from L3: 4-KB pages cost ~15 % there, measured).
    std::shared_ptr<float> svg_;
    std::vector<float> norms_;   // ||sv||^2 per (padded) support vector
    std::vector<double> alpha_;  // per (padded) support vector, 0 on padding
};

}  // namespace ers::recognition
