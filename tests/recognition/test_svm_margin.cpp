// SvmMargin: the vectorised two-class RBF decision value is cv::ml::SVM::predict(RAW_OUTPUT)'s, bit for bit
// (the recogniser's votes rely on it: same margins, same labels), on trained toy SVMs and the shipped bundle.
#include <gtest/gtest.h>

#include <string>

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

// Rows around and between the support vectors and plain Gaussian ones; every margin compared bit for bit.
int expect_predicts_bits(const cv::Ptr<cv::ml::SVM>& svm, std::uint64_t seed, int rows) {
    const SvmMargin margin(svm);
    const cv::Mat sv = svm->getSupportVectors();
    std::mt19937_64 rng(seed);
    std::normal_distribution<float> g(0.f, 1.f);
    std::uniform_int_distribution<int> pick(0, sv.rows - 1);
    int differ = 0;
    for (int i = 0; i < rows; ++i) {
        cv::Mat row(1, sv.cols, CV_32F);
        const cv::Mat a = sv.row(pick(rng)), b = sv.row(pick(rng));
        const float t = static_cast<float>(i % 7) / 6.0f;
        for (int k = 0; k < sv.cols; ++k)
            row.at<float>(k) =
                i % 3 == 0 ? g(rng) : a.at<float>(k) * (1 - t) + b.at<float>(k) * t + 0.1f * g(rng);
        const float want = svm->predict(row, cv::noArray(), cv::ml::StatModel::RAW_OUTPUT);
        if (!same_bits(want, margin(row))) ++differ;
    }
    EXPECT_EQ(differ, 0);
    return differ;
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
        EXPECT_TRUE(SvmMargin(svm).vectorised()) << dims;
        expect_predicts_bits(svm, 100 + dims, 400);
    }
}

TEST(SvmMargin, OtherKernelsGoThroughPredict) {
    auto svm = train(cv::ml::SVM::LINEAR, 6, 3);
    EXPECT_FALSE(SvmMargin(svm).vectorised());
    expect_predicts_bits(svm, 4, 100);
    EXPECT_TRUE(SvmMargin().empty());
}

TEST(SvmMargin, ShippedBundlesSvmsBitForBit) {
    auto b = ModelBundle::load(resource_path("models/obstacles"));
    if (!b) GTEST_SKIP() << b.error().what();
    for (const auto& svm : {b->svm.wall_stage(), b->svm.stairs_stage(), b->verifier}) {
        if (svm.empty()) continue;
        EXPECT_TRUE(SvmMargin(svm).vectorised());
        expect_predicts_bits(svm, 7, 2000);
    }
    // Session 10's stage-2 ensemble members (two of them on 117 values: the AVX-512 blocks' tails).
    for (const char* name : {"svm-stairs-1.yml", "svm-stairs-2.yml", "svm-stairs-3.yml"}) {
        auto svm = load_svm_file(resource_path(std::string("models/obstacles/") + name));
        if (!svm) continue;
        EXPECT_TRUE(SvmMargin(*svm).vectorised()) << name;
        expect_predicts_bits(*svm, 11, 1000);
    }
}

}  // namespace
}  // namespace ers::recognition
