// SvmMargin: the exact path's two-class RBF decision value is cv::ml::SVM::predict(RAW_OUTPUT)'s, bit for
// bit, on trained toy SVMs and the shipped bundle; the fast paths (session 11: ||x||^2 + ||sv||^2 - 2 x.sv in
// float, a vectorised exp; AVX-512, AVX2, scalar) within kFastTolerance of it, with the same sign wherever
// the exact margin is farther than that from 0, on the same rows; rows in batches give the single rows'
// floats.
#include <gtest/gtest.h>

#include <string>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>

#include "common/resources.hpp"
#include "recognition/hierarchical_svm.hpp"
#include "recognition/model_bundle.hpp"

namespace ers::recognition {
namespace {

bool same_bits(float a, float b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

// Rows around and between the support vectors and plain Gaussian ones.
std::vector<cv::Mat> test_rows(const cv::Ptr<cv::ml::SVM>& svm, std::uint64_t seed, int rows) {
    const cv::Mat sv = svm->getSupportVectors();
    std::mt19937_64 rng(seed);
    std::normal_distribution<float> g(0.f, 1.f);
    std::uniform_int_distribution<int> pick(0, sv.rows - 1);
    std::vector<cv::Mat> out;
    for (int i = 0; i < rows; ++i) {
        cv::Mat row(1, sv.cols, CV_32F);
        const cv::Mat a = sv.row(pick(rng)), b = sv.row(pick(rng));
        const float t = static_cast<float>(i % 7) / 6.0f;
        for (int k = 0; k < sv.cols; ++k)
            row.at<float>(k) =
                i % 3 == 0 ? g(rng) : a.at<float>(k) * (1 - t) + b.at<float>(k) * t + 0.1f * g(rng);
        out.push_back(row);
    }
    return out;
}

// Every margin of the exact path compared bit for bit.
int expect_predicts_bits(const cv::Ptr<cv::ml::SVM>& svm, std::uint64_t seed, int rows) {
    const SvmMargin margin(svm, SvmPath::Exact);
    int differ = 0;
    for (const cv::Mat& row : test_rows(svm, seed, rows)) {
        const float want = svm->predict(row, cv::noArray(), cv::ml::StatModel::RAW_OUTPUT);
        if (!same_bits(want, margin(row))) ++differ;
    }
    EXPECT_EQ(differ, 0);
    return differ;
}

// The fast paths' bound on |margin - predict(RAW_OUTPUT)| (measured on the shipped SVMs, 600 rows each:
// <= 1.3e-4).
constexpr double kFastTolerance = 5e-4;

// The paths this CPU runs (Scalar always).
std::vector<SvmPath> fast_paths() {
    std::vector<SvmPath> out;
    for (SvmPath p : {SvmPath::Avx512, SvmPath::Avx2, SvmPath::Scalar})
        if (resolve_svm_path(p) == p) out.push_back(p);
    return out;
}

// The fast path p within kFastTolerance of predict() on every row, the same sign where the exact margin is
// farther from 0 than that, and a batch of rows giving each row's floats. Returns the largest difference.
double expect_fast_close(const cv::Ptr<cv::ml::SVM>& svm, SvmPath p, std::uint64_t seed, int rows) {
    const SvmMargin margin(svm, p);
    EXPECT_EQ(margin.path(), p) << to_string(p);
    const std::vector<cv::Mat> r = test_rows(svm, seed, rows);
    double worst = 0.0;
    int far = 0, flips = 0;
    std::vector<float> single;
    for (const cv::Mat& row : r) {
        const float want = svm->predict(row, cv::noArray(), cv::ml::StatModel::RAW_OUTPUT);
        const float got = margin(row);
        single.push_back(got);
        const double diff = std::abs(static_cast<double>(got) - want);
        worst = std::max(worst, diff);
        if (diff > kFastTolerance) ++far;
        if (std::abs(want) > kFastTolerance && (got > 0) != (want > 0)) ++flips;
    }
    EXPECT_EQ(far, 0) << to_string(p) << ": worst " << worst;
    EXPECT_EQ(flips, 0) << to_string(p);
    // Batches of 1..11 rows (the AVX-512 path takes up to 8 at once) give the same floats.
    std::vector<const float*> x;
    for (const cv::Mat& row : r) x.push_back(row.ptr<float>(0));
    int differ = 0;
    for (std::size_t at = 0, len = 1; at < x.size(); at += len, len = len % 11 + 1) {
        const std::size_t n = std::min(len, x.size() - at);
        std::vector<float> out(n);
        margin.margins(x.data() + at, static_cast<int>(n), out.data());
        for (std::size_t i = 0; i < n; ++i)
            if (!same_bits(out[i], single[at + i])) ++differ;
    }
    EXPECT_EQ(differ, 0) << to_string(p);
    // Rows as Mats, one of them a row view of a larger matrix.
    std::vector<cv::Mat> mats(r.begin(), r.begin() + std::min<std::size_t>(r.size(), 10));
    cv::Mat big;
    cv::vconcat(mats, big);
    mats.push_back(big.row(3));
    std::vector<float> out(mats.size());
    margin.margins(mats, out.data());
    for (std::size_t i = 0; i < mats.size(); ++i) EXPECT_TRUE(same_bits(out[i], margin(mats[i]))) << i;
    return worst;
}

cv::Ptr<cv::ml::SVM> train(int kernel, int dims, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<float> g(0.f, 1.f);
    cv::Mat x(300, dims, CV_32F), y(300, 1, CV_32S);
    for (int i = 0; i < x.rows; ++i) {
        for (int k = 0; k < dims; ++k) x.at<float>(i, k) = g(rng) + (k < 2 && i % 2 ? 1.0f : 0.0f);
        y.at<int>(i) = i % 2;
    }
    auto svm = cv::ml::SVM::create();
    svm->setType(cv::ml::SVM::C_SVC);
    svm->setKernel(kernel);
    svm->setC(3.0);
    svm->setGamma(0.7 / dims);
    svm->train(cv::ml::TrainData::create(x, cv::ml::ROW_SAMPLE, y));
    return svm;
}

TEST(SvmMargin, RbfIsPredictsRawOutputBitForBit) {
    for (int dims : {1, 3, 4, 6, 25, 50}) {
        auto svm = train(cv::ml::SVM::RBF, dims, 10 + dims);
        EXPECT_TRUE(SvmMargin(svm, SvmPath::Exact).vectorised()) << dims;
        expect_predicts_bits(svm, 100 + dims, 400);
    }
}

TEST(SvmMargin, FastPathsAreCloseOnToySvms) {
    for (SvmPath p : fast_paths())
        for (int dims : {1, 3, 4, 6, 25, 50}) {
            auto svm = train(cv::ml::SVM::RBF, dims, 10 + dims);
            expect_fast_close(svm, p, 100 + dims, 400);
        }
}

// The tolerance is tight enough to catch a wrong kernel: the same support vectors with gamma 2 % off, or
// without the ||sv||^2 term, miss it.
TEST(SvmMargin, FastToleranceCatchesAWrongKernel) {
    auto svm = train(cv::ml::SVM::RBF, 25, 35);
    cv::Mat alpha, index;
    const double rho = svm->getDecisionFunction(0, alpha, index);
    const cv::Mat sv = svm->getSupportVectors();
    std::vector<double> a(static_cast<std::size_t>(sv.rows), 0.0);
    for (int i = 0; i < static_cast<int>(index.total()); ++i)
        a[static_cast<std::size_t>(index.at<int>(i))] += alpha.at<double>(i);
    const std::vector<cv::Mat> rows = test_rows(svm, 36, 200);
    auto worst = [&](const RbfDotKernel& k) {
        double w = 0.0;
        for (const cv::Mat& row : rows)
            w = std::max(w, std::abs(static_cast<double>(k(row.ptr<float>(0))) -
                                     svm->predict(row, cv::noArray(), cv::ml::StatModel::RAW_OUTPUT)));
        return w;
    };
    for (SvmPath p : fast_paths()) {
        EXPECT_LT(worst(RbfDotKernel(sv, a, svm->getGamma(), rho, p)), kFastTolerance) << to_string(p);
        EXPECT_GT(worst(RbfDotKernel(sv, a, svm->getGamma() * 1.02, rho, p)), kFastTolerance) << to_string(p);
        cv::Mat shifted = sv.clone();  // every support vector moved by 0.05 in one variable
        shifted.col(0) += 0.05f;
        EXPECT_GT(worst(RbfDotKernel(shifted, a, svm->getGamma(), rho, p)), kFastTolerance) << to_string(p);
    }
}

TEST(SvmMargin, PathNames) {
    for (SvmPath p : {SvmPath::Exact, SvmPath::Fast, SvmPath::Avx512, SvmPath::Avx2, SvmPath::Scalar})
        EXPECT_EQ(*svm_path_from_string(to_string(p)), p);
    EXPECT_FALSE(svm_path_from_string("avx"));
    EXPECT_EQ(resolve_svm_path(SvmPath::Exact), SvmPath::Exact);
    EXPECT_NE(resolve_svm_path(SvmPath::Fast), SvmPath::Fast);
}

TEST(SvmMargin, OtherKernelsGoThroughPredict) {
    auto svm = train(cv::ml::SVM::LINEAR, 6, 3);
    EXPECT_FALSE(SvmMargin(svm, SvmPath::Exact).vectorised());
    EXPECT_FALSE(SvmMargin(svm, SvmPath::Fast).vectorised());
    expect_predicts_bits(svm, 4, 100);
    EXPECT_TRUE(SvmMargin().empty());
}

TEST(SvmMargin, ShippedBundlesSvmsBitForBit) {
    auto b = ModelBundle::load(resource_path("models/obstacles"));
    if (!b) GTEST_SKIP() << b.error().what();
    for (const auto& svm : {b->svm.wall_stage(), b->svm.stairs_stage(), b->verifier}) {
        if (svm.empty()) continue;
        EXPECT_TRUE(SvmMargin(svm, SvmPath::Exact).vectorised());
        expect_predicts_bits(svm, 7, 2000);
    }
    // Session 10's stage-2 ensemble members (two of them on 117 values: the AVX-512 blocks' tails).
    for (const char* name : {"svm-stairs-1.yml", "svm-stairs-2.yml", "svm-stairs-3.yml"}) {
        auto svm = load_svm_file(resource_path(std::string("models/obstacles/") + name));
        if (!svm) continue;
        EXPECT_TRUE(SvmMargin(*svm, SvmPath::Exact).vectorised()) << name;
        expect_predicts_bits(*svm, 11, 1000);
    }
}

// Session 11: every fast path on every shipped SVM (stage 1, the four stage-2 members, the verifier).
TEST(SvmMargin, ShippedBundlesSvmsFastPathsClose) {
    const std::string dir = resource_path("models/obstacles");
    std::vector<cv::Ptr<cv::ml::SVM>> svms;
    for (const char* name : {"svm-wall.yml", "svm-stairs.yml", "svm-stairs-1.yml", "svm-stairs-2.yml",
                             "svm-stairs-3.yml", "svm-object.yml"})
        if (auto svm = load_svm_file(dir + "/" + name)) svms.push_back(*svm);
    if (svms.empty()) GTEST_SKIP() << "no shipped bundle";
    for (SvmPath p : fast_paths())
        for (std::size_t i = 0; i < svms.size(); ++i) {
            const double worst = expect_fast_close(svms[i], p, 20 + i, 600);
            std::printf("  %s, SVM %zu (%d x %d): max |fast - exact| %.3g\n", to_string(p), i,
                        svms[i]->getSupportVectors().rows, svms[i]->getVarCount(), worst);
            EXPECT_LT(worst, kFastTolerance) << to_string(p) << " svm " << i;
        }
}

// predict_batch decides each row as predict() does (the same margins), on either path, with the block.
TEST(HierarchicalSvmBatch, SameAsPredictOnTheShippedBundle) {
    auto b = ModelBundle::load(resource_path("models/obstacles"));
    if (!b) GTEST_SKIP() << b.error().what();
    std::mt19937_64 rng(5);
    std::normal_distribution<float> g(0.f, 1.f);
    const int d = b->svm.feature_size(), e = b->svm.stage2_extra();
    std::vector<cv::Mat> rows, blocks;
    const cv::Mat sv = b->svm.wall_stage()->getSupportVectors();
    for (int i = 0; i < 37; ++i) {
        cv::Mat r = sv.row(i * 13 % sv.rows).clone();
        for (int k = 0; k < d; ++k) r.at<float>(k) += 0.2f * g(rng);
        rows.push_back(r);
        cv::Mat bl(1, std::max(e, 1), CV_32F);
        for (int k = 0; k < bl.cols; ++k) bl.at<float>(k) = 0.5f * g(rng);
        blocks.push_back(bl);
    }
    for (SvmPath p : {SvmPath::Exact, SvmPath::Fast}) {
        b->svm.set_svm_path(p);
        std::vector<int> asked;
        const auto batch = b->svm.predict_batch(rows, [&](int i) {
            asked.push_back(i);
            return blocks[static_cast<std::size_t>(i)];
        });
        ASSERT_EQ(batch.size(), rows.size());
        int stage2 = 0;
        for (std::size_t i = 0; i < rows.size(); ++i) {
            const auto one = b->svm.predict(rows[i], [&] { return blocks[i]; });
            EXPECT_EQ(batch[i].cls, one.cls) << i;
            EXPECT_EQ(batch[i].reached_stage2, one.reached_stage2) << i;
            EXPECT_EQ(batch[i].wall_margin, one.wall_margin) << i;
            EXPECT_EQ(batch[i].stairs_margin, one.stairs_margin) << i;
            stage2 += one.reached_stage2;
        }
        EXPECT_EQ(static_cast<int>(asked.size()), e > 0 ? stage2 : 0);
        EXPECT_GT(stage2, 0);
    }
}

}  // namespace
}  // namespace ers::recognition
