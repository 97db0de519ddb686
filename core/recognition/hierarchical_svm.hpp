#pragma once
// The hierarchical SVM of paper 2.3.4 (Fig. 11): stage 1 tells a wall (not climbable: avoid) from a
// climbable obstacle; only a climbable one goes on to stage 2, stairs versus slope. Both stages are
// cv::ml::SVM (C-SVC) with a linear, polynomial or RBF kernel, C and gamma chosen by k-fold
// cross-validation (cv::ml::SVM::trainAuto) on the PCA features.
//   auto svm = HierarchicalSvm::train(features, classes, {.kernel = SvmKernel::Rbf});
//   HierarchicalSvm::Decision d = svm->predict(features.row(0));   // d.cls, d.reached_stage2

#include <functional>
#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>
#include <string>
#include <vector>

#include "common/result.hpp"
#include "recognition/obstacle_class.hpp"
#include "recognition/svm_kernels.hpp"

namespace ers::recognition {

enum class SvmKernel { Linear, Poly, Rbf };
/// "linear", "poly", "rbf".
const char* to_string(SvmKernel k);
/// Accepts "linear", "poly" / "polynomial", "rbf" / "RBF".
Result<SvmKernel> svm_kernel_from_string(const std::string& s);

struct HierarchicalSvmParams {
    SvmKernel kernel = SvmKernel::Rbf;
    int k_fold = 3;              // cross-validation folds for C and gamma (>= 2)
    double grid_step = 10.0;     // geometric step of the C grid (0.01..1000) and gamma grid (1e-4..2)
    bool cross_validate = true;  // false: train once with C and gamma below
    double C = 1.0;              // used when cross_validate is false
    double gamma = 0.02;         // RBF / poly kernel scale, when cross_validate is false
    int poly_degree = 2;         // polynomial kernel (gamma * <x, y> + coef0)^degree
    double poly_coef0 = 1.0;
};

/// cv::ml::SVM::predict(row, cv::noArray(), cv::ml::StatModel::RAW_OUTPUT) of one feature row for a
/// two-class RBF C-SVC, faster; any other SVM is handed to predict().
/// SvmPath::Exact: bit for bit OpenCV's (SVMKernelImpl::calc_rbf: per support vector a double sum of float
/// differences squared, in pairs, in the same order; then cv::exp on the floats, the same clamp, and the
/// decision sum over the support vectors in order), vectorised across the support vectors (AVX-512 or
/// AVX2 where the CPU has it, never fused multiply-adds).
/// Otherwise (session 11, svm_kernels.hpp): RbfDotKernel, ||x||^2 + ||sv||^2 - 2 x.sv in float, a
/// vectorised exp: not bit for bit (within 1.3e-4 on the shipped SVMs); per row 1.3-1.7x faster from L3, 2-4x
/// from L2, and margins() of 4 rows ~4x less per row (ers bench --svm-kernels). Either is checked
/// against predict() at construction (the exact one bit for bit, the fast one within 2e-3 (1 + |m|)); a
/// fast kernel that fails falls back to the exact one, an exact one that fails to predict().
class SvmMargin {
  public:
    SvmMargin() = default;
    explicit SvmMargin(const cv::Ptr<cv::ml::SVM>& svm, SvmPath path = default_svm_path());
    /// The raw two-class decision value (OpenCV's float) of a 1 x var_count CV_32F row.
    float operator()(const cv::Mat& row) const;
    /// Session 11: rows values at once (x[i]: var_count floats; out[i] = (*this)(row i), the same floats):
    /// the fast kernel reads each support vector once per 8 rows; the exact one loops.
    void margins(const float* const* x, int rows, float* out) const;
    /// The same for rows given as Mats (out[i] = (*this)(rows[i]); a row that is not a continuous 1 x
    /// var_count CV_32F row goes alone through operator()).
    void margins(const std::vector<cv::Mat>& rows, float* out) const;
    /// True when a vectorised path is used (two-class RBF C-SVC).
    bool vectorised() const { return n_ > 0 || !fast_.empty(); }
    /// The path taken: Exact, or the fast kernel's Avx512 / Avx2 / Scalar (Exact also for predict()).
    SvmPath path() const { return fast_.empty() ? SvmPath::Exact : fast_.path(); }
    bool empty() const { return svm_.empty(); }

  private:
    cv::Ptr<cv::ml::SVM> svm_;
    RbfDotKernel fast_;   // session 11: the fast path (empty: exact or predict())
    int n_ = 0, d_ = 0;   // support vectors, variables
    double gamma_ = 0.0;  // -gamma, as calc_rbf multiplies
    double rho_ = 0.0;
    std::vector<float> svt_;  // d_ x n_: the support vectors, dimension-major
    std::vector<float> svb_;  // with AVX-512: blocks of 32 support vectors, d_ x 32 each (zero-padded)
    std::vector<double> alpha_;
    std::vector<int> index_;
};

/// One cv::ml::SVM file (errors name it).
Result<cv::Ptr<cv::ml::SVM>> load_svm_file(const std::string& path);

class HierarchicalSvm {
  public:
    /// What the two stages said about one feature row.
    struct Decision {
        ObstacleClass cls = ObstacleClass::None;
        bool reached_stage2 = false;  // false for a wall: stage 2 is never asked
        double wall_margin = 0.0;     // stage-1 decision value, > 0 towards "wall" (|.| = confidence)
        double stairs_margin = 0.0;   // stage-2 decision value, > 0 towards "stairs"; 0 when not reached
        /// Confidence of the last stage used: |margin|.
        double score() const;
    };

    HierarchicalSvm() = default;

    /// features: N x D CV_32F (PCA coefficients); classes: N labels among Wall, Stairs, Slope (None rows
    /// are ignored). Needs at least 2 rows of each of wall, climbable, stairs and slope.
    /// stage2_extra (session 10): N x E CV_32F values appended to the features of stage 2's rows only
    /// (the stairs-versus-slope block, ObstaclePca::stairs_features); empty: none.
    static Result<HierarchicalSvm> train(const cv::Mat& features, const std::vector<ObstacleClass>& classes,
                                         const HierarchicalSvmParams& params = {},
                                         const cv::Mat& stage2_extra = cv::Mat());
    /// Trains stage 2 again (stage 1 kept bit for bit) on these rows (walls ignored), with stage2_extra as
    /// in train().
    Status retrain_stairs(const cv::Mat& features, const std::vector<ObstacleClass>& classes,
                          const HierarchicalSvmParams& params, const cv::Mat& stage2_extra = cv::Mat());
    /// Session 20: trains stage 1 again (stage 2 and the members kept) on these rows (wall against
    /// stairs + slope), e.g. on another data seed's rows, to make a stage-1 member of another bundle.
    Status retrain_wall(const cv::Mat& features, const std::vector<ObstacleClass>& classes,
                        const HierarchicalSvmParams& params);

    /// One feature row (1 x D CV_32F). Thread-safe (cv::ml::SVM::predict is const). With a stage-2 block
    /// (stage2_extra() > 0) its values are taken as zeros (the training mean); use the overload below.
    Decision predict(const cv::Mat& row) const;
    /// The same; stage 2's block (1 x stage2_extra()) is asked for only when stage 2 is reached.
    template <class ExtraFn>
    Decision predict(const cv::Mat& row, ExtraFn&& stage2_block) const {
        return predict_impl(row, [&]() -> cv::Mat { return stage2_block(); });
    }
    /// Session 11: several rows at once, each decided exactly as predict(rows[i], [&] { return
    /// stage2_block(i); }) decides it (the same margins): each SVM's support vectors are read once per 8 rows
    /// instead of once per row. stage2_block(i) is asked for only for rows that reach stage 2 (null: zeros).
    std::vector<Decision> predict_batch(const std::vector<cv::Mat>& rows,
                                        const std::function<cv::Mat(int)>& stage2_block) const;
    /// Session 23: stage 1's decision value alone (predict(row).wall_margin, bit for bit; stage 2 not asked).
    double wall_margin(const cv::Mat& row) const;
    /// Session 21 (diagnostics): stage 2's decision value for a row whatever stage 1 says (the mean over
    /// its SVMs, as predict_batch makes it; block as there).
    double stage2_margin(const cv::Mat& row, const cv::Mat& stage2_block) const;
    /// Values stage 2 reads after the PCA features (0: none): the most any of its SVMs reads (a view
    /// member: its offset plus its inputs).
    int stage2_extra() const;
    /// Session 10: another stage-2 SVM (reading the PCA features, or them and the block); stage 2 then
    /// decides on the mean decision value of svm-stairs.yml's SVM and these. Errors: fewer inputs than
    /// stage 1's.
    Status add_stairs_member(const cv::Ptr<cv::ml::SVM>& svm);
    /// Session 21: a stage-2 SVM that reads only the block's values [offset, offset + its inputs) (the
    /// aligned view's components after the row profile), not the PCA features: it joins the mean as the
    /// members do. Errors: no stage 1, an untrained SVM, a negative offset.
    Status add_stairs_view_member(const cv::Ptr<cv::ml::SVM>& svm, int offset);
    int stairs_view_members() const { return static_cast<int>(view_members_.size()); }
    /// Stage 2's SVMs: svm-stairs.yml's first, then the members (view members included).
    int stairs_members() const {
        return stairs_ ? 1 + static_cast<int>(members_.size() + view_members_.size()) : 0;
    }
    /// Session 20: another stage-1 SVM on the same PCA features (stage 2's ensemble, for wall against
    /// climbable: members trained on other data seeds); stage 1 then decides on the mean decision value of
    /// svm-wall.yml's SVM and these. Without members stage 1 is svm-wall.yml's margin, bit for bit.
    /// Errors: another input size than stage 1's.
    Status add_wall_member(const cv::Ptr<cv::ml::SVM>& svm);
    /// Stage 1's SVMs: svm-wall.yml's first, then the members.
    int wall_members() const { return wall_ ? 1 + static_cast<int>(wall_members_.size()) : 0; }
    /// Values each stage-2 SVM reads after the PCA features.
    std::vector<int> stage2_extras() const;

    bool empty() const { return wall_.empty() || stairs_.empty(); }
    int feature_size() const { return wall_ ? wall_->getVarCount() : 0; }
    const cv::Ptr<cv::ml::SVM>& wall_stage() const { return wall_; }
    const cv::Ptr<cv::ml::SVM>& stairs_stage() const { return stairs_; }
    /// Session 11: the kernel path of every stage's SvmMargin (rebuilt); by default default_svm_path().
    void set_svm_path(SvmPath path);
    SvmPath svm_path() const { return path_; }

    /// A short text of each stage's kernel and chosen C / gamma, for manifests and logs.
    std::string describe_wall_stage() const;
    std::string describe_stairs_stage() const;

    /// svm-wall.yml and svm-stairs.yml (cv::ml::SVM's own format).
    Status save(const std::string& wall_path, const std::string& stairs_path) const;
    /// Errors name the file at fault.
    static Result<HierarchicalSvm> load(const std::string& wall_path, const std::string& stairs_path);

  private:
    Decision predict_impl(const cv::Mat& row, const std::function<cv::Mat()>& stage2_block) const;
    /// Stage 1 of predict_batch: the rows as CV_32F (r, the rows the SVMs read) and their stage-1 margins.
    void stage1_margins(const std::vector<cv::Mat>& rows, std::vector<cv::Mat>& r,
                        std::vector<double>& wm) const;
    void make_margins();
    /// Stage 2's mean margin over svm-stairs.yml and every member for k rows of d1 features + block.
    void stage2_means(const float* const* x, int k, int d1, double* mean) const;
    cv::Ptr<cv::ml::SVM> wall_;                  // label 0 = wall, 1 = climbable
    cv::Ptr<cv::ml::SVM> stairs_;                // label 0 = stairs, 1 = slope
    SvmMargin wall_margin_, stairs_margin_;      // their predict(RAW_OUTPUT), bit for bit
    std::vector<cv::Ptr<cv::ml::SVM>> members_;  // more stage-2 SVMs (session 10)
    std::vector<SvmMargin> member_margins_;
    std::vector<cv::Ptr<cv::ml::SVM>> view_members_;  // stage-2 SVMs on a slice of the block (session 21)
    std::vector<SvmMargin> view_member_margins_;
    std::vector<int> view_offsets_;
    std::vector<cv::Ptr<cv::ml::SVM>> wall_members_;  // more stage-1 SVMs (session 20)
    std::vector<SvmMargin> wall_member_margins_;
    SvmPath path_ = default_svm_path();
};

}  // namespace ers::recognition
