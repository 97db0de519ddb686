// The hierarchical SVM: routing (a wall never reaches stage 2), every kernel separates clusters, the
// cross-validated C / gamma save and load, and bad model files fail naming the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "recognition/hierarchical_svm.hpp"

namespace ers::recognition {
namespace {

// Three Gaussian clusters in 6-D: wall around +3 e0, stairs around +3 e1, slope around -3 e1.
void clusters(int n, std::uint64_t seed, cv::Mat& x, std::vector<ObstacleClass>& y) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<float> g(0.f, 0.7f);
    const ObstacleClass cls[] = {ObstacleClass::Wall, ObstacleClass::Stairs, ObstacleClass::Slope};
    x = cv::Mat(0, 6, CV_32F);
    y.clear();
    for (int i = 0; i < n; ++i) {
        const int c = i % 3;
        cv::Mat row(1, 6, CV_32F);
        for (int d = 0; d < 6; ++d) row.at<float>(d) = g(rng);
        if (c == 0) row.at<float>(0) += 3.f;
        if (c == 1) row.at<float>(1) += 3.f;
        if (c == 2) row.at<float>(1) -= 3.f;
        x.push_back(row);
        y.push_back(cls[c]);
    }
}

class HierarchicalSvmKernels : public ::testing::TestWithParam<SvmKernel> {};

TEST_P(HierarchicalSvmKernels, SeparatesClustersAndRoutesWallsAwayFromStageTwo) {
    cv::Mat x, xt;
    std::vector<ObstacleClass> y, yt;
    clusters(150, 1, x, y);
    clusters(90, 2, xt, yt);
    HierarchicalSvmParams p;
    p.kernel = GetParam();
    p.k_fold = 3;
    auto svm = HierarchicalSvm::train(x, y, p);
    ASSERT_TRUE(svm.ok()) << svm.error().what();
    int correct = 0;
    for (int i = 0; i < xt.rows; ++i) {
        const auto d = svm->predict(xt.row(i));
        correct += d.cls == yt[static_cast<std::size_t>(i)];
        if (d.cls == ObstacleClass::Wall) {
            EXPECT_FALSE(d.reached_stage2);
            EXPECT_EQ(d.stairs_margin, 0.0);
            EXPECT_GT(d.wall_margin, 0.0);
        } else {
            EXPECT_TRUE(d.reached_stage2);
            EXPECT_LE(d.wall_margin, 0.0);
            EXPECT_EQ(d.stairs_margin > 0.0, d.cls == ObstacleClass::Stairs);
        }
        EXPECT_GE(d.score(), 0.0);
    }
    EXPECT_GE(correct, xt.rows * 95 / 100);
}

// predict() reads each stage's label off its decision value (one kernel sum per stage): it must be the
// label cv::ml::SVM::predict gives, also for rows near the boundaries (blends of the clusters).
TEST_P(HierarchicalSvmKernels, TheLabelFromTheMarginIsOpenCvsLabel) {
    cv::Mat x, xt;
    std::vector<ObstacleClass> y, yt;
    clusters(150, 1, x, y);
    clusters(60, 5, xt, yt);
    HierarchicalSvmParams p;
    p.kernel = GetParam();
    p.cross_validate = false;
    auto svm = HierarchicalSvm::train(x, y, p);
    ASSERT_TRUE(svm.ok()) << svm.error().what();
    int checked = 0;
    for (int i = 0; i + 1 < xt.rows; ++i)
        for (float t : {0.0f, 0.3f, 0.45f, 0.5f, 0.55f, 0.7f}) {
            const cv::Mat row = xt.row(i) * (1.0f - t) + xt.row(i + 1) * t;
            const auto d = svm->predict(row);
            const bool wall = svm->wall_stage()->predict(row) < 0.5f;
            EXPECT_EQ(d.cls == ObstacleClass::Wall, wall);
            if (!wall) {
                const bool stairs = svm->stairs_stage()->predict(row) < 0.5f;
                EXPECT_EQ(d.cls == ObstacleClass::Stairs, stairs);
            }
            ++checked;
        }
    EXPECT_GT(checked, 300);
}

INSTANTIATE_TEST_SUITE_P(AllKernels, HierarchicalSvmKernels,
                         ::testing::Values(SvmKernel::Linear, SvmKernel::Poly, SvmKernel::Rbf));

TEST(HierarchicalSvm, AWallNeverReachesStageTwoEvenWhenStageTwoWouldFire) {
    // Stage 2 is trained on climbable samples only; points deep in wall territory must stop at stage 1
    // however stage 2 would have labelled them.
    cv::Mat x;
    std::vector<ObstacleClass> y;
    clusters(120, 3, x, y);
    HierarchicalSvmParams p;
    p.cross_validate = false;
    p.kernel = SvmKernel::Linear;
    auto svm = HierarchicalSvm::train(x, y, p);
    ASSERT_TRUE(svm.ok());
    for (float s : {3.f, 5.f, 10.f}) {
        cv::Mat wall = cv::Mat::zeros(1, 6, CV_32F);
        wall.at<float>(0) = s;
        wall.at<float>(1) = s / 3;  // stage 2 alone would call this "stairs"
        const auto d = svm->predict(wall);
        EXPECT_EQ(d.cls, ObstacleClass::Wall);
        EXPECT_FALSE(d.reached_stage2);
    }
}

TEST(HierarchicalSvm, SaveLoadSameDecisionsAndBadFilesNamed) {
    cv::Mat x;
    std::vector<ObstacleClass> y;
    clusters(90, 4, x, y);
    HierarchicalSvmParams p;
    p.k_fold = 3;
    auto svm = HierarchicalSvm::train(x, y, p);
    ASSERT_TRUE(svm.ok());
    const auto dir = std::filesystem::temp_directory_path();
    const std::string w = (dir / "ers_test_svm-wall.yml").string(),
                      s = (dir / "ers_test_svm-stairs.yml").string();
    ASSERT_TRUE(svm->save(w, s).ok());
    auto back = HierarchicalSvm::load(w, s);
    ASSERT_TRUE(back.ok()) << back.error().what();
    for (int i = 0; i < x.rows; ++i) {
        EXPECT_EQ(back->predict(x.row(i)).cls, svm->predict(x.row(i)).cls);
        EXPECT_NEAR(back->predict(x.row(i)).wall_margin, svm->predict(x.row(i)).wall_margin, 1e-4);
    }
    std::ofstream(s) << "%YAML:1.0\nopencv_ml_svm:\n  format: 3\n";
    auto bad = HierarchicalSvm::load(w, s);
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().where, s);
    std::filesystem::remove(w);
    auto missing = HierarchicalSvm::load(w, s);
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error().where, w);
    std::filesystem::remove(s);
}

// Session 20: stage-1 members. Without one stage 1 is svm-wall.yml's margin; with members it is the mean of
// every stage-1 margin, and a row goes to stage 2 exactly when that mean is <= 0.
TEST(HierarchicalSvm, StageOneMembersDecideOnTheMeanMargin) {
    cv::Mat x, x2, xt;
    std::vector<ObstacleClass> y, y2, yt;
    clusters(120, 5, x, y);
    clusters(120, 6, x2, y2);
    clusters(300, 7, xt, yt);
    HierarchicalSvmParams p;
    p.cross_validate = false;
    p.C = 1.0;
    p.gamma = 0.5;
    auto base = HierarchicalSvm::train(x, y, p);
    ASSERT_TRUE(base.ok());
    HierarchicalSvm other = *base;
    ASSERT_TRUE(other.retrain_wall(x2, y2, p).ok());
    HierarchicalSvm both = *base;
    EXPECT_EQ(both.wall_members(), 1);
    ASSERT_TRUE(both.add_wall_member(other.wall_stage()).ok());
    EXPECT_EQ(both.wall_members(), 2);
    for (int i = 0; i < xt.rows; ++i) {
        // Rows near the wall / climbable border, where the two stage-1 SVMs may disagree.
        cv::Mat row = xt.row(i).clone();
        row.at<float>(0) *= 0.5f;
        const auto a = base->predict(row), b = other.predict(row), d = both.predict(row);
        EXPECT_NEAR(d.wall_margin, (a.wall_margin + b.wall_margin) / 2, 1e-6);
        EXPECT_EQ(d.cls == ObstacleClass::Wall, d.wall_margin > 0);
        EXPECT_EQ(d.reached_stage2, d.wall_margin <= 0);
        if (d.reached_stage2 && a.reached_stage2) {
            EXPECT_EQ(d.stairs_margin, a.stairs_margin);
        }
    }
    cv::Mat wrong = cv::Mat::zeros(30, 4, CV_32F);
    std::vector<ObstacleClass> wy(30);
    for (int i = 0; i < 30; ++i) {
        wrong.at<float>(i, i % 4) = 1.f + static_cast<float>(i);
        wy[static_cast<std::size_t>(i)] = i % 3 == 0   ? ObstacleClass::Wall
                                          : i % 3 == 1 ? ObstacleClass::Stairs
                                                       : ObstacleClass::Slope;
    }
    auto small = HierarchicalSvm::train(wrong, wy, p);
    ASSERT_TRUE(small.ok());
    EXPECT_FALSE(both.add_wall_member(small->wall_stage()).ok());  // 4 features, not 6
}

// retrain_wall replaces stage 1 only: stage 2's margins are the same floats.
TEST(HierarchicalSvm, RetrainWallKeepsStageTwo) {
    cv::Mat x, x2;
    std::vector<ObstacleClass> y, y2;
    clusters(90, 8, x, y);
    clusters(90, 9, x2, y2);
    HierarchicalSvmParams p;
    p.cross_validate = false;
    auto svm = HierarchicalSvm::train(x, y, p);
    ASSERT_TRUE(svm.ok());
    HierarchicalSvm re = *svm;
    ASSERT_TRUE(re.retrain_wall(x2, y2, p).ok());
    EXPECT_NE(re.wall_stage()->getSupportVectors().rows, 0);
    EXPECT_NE(re.wall_stage().get(), svm->wall_stage().get());
    int compared = 0;
    for (int i = 0; i < x.rows; ++i) {
        const auto a = svm->predict(x.row(i)), b = re.predict(x.row(i));
        if (!a.reached_stage2 || !b.reached_stage2) continue;
        EXPECT_EQ(a.stairs_margin, b.stairs_margin);
        ++compared;
    }
    EXPECT_GT(compared, 0);
    EXPECT_FALSE(re.retrain_wall(cv::Mat::zeros(3, 6, CV_32F),
                                 {ObstacleClass::Wall, ObstacleClass::Wall, ObstacleClass::Stairs}, p)
                     .ok());
}

TEST(HierarchicalSvm, RejectsTooFewSamplesAndUnknownKernels) {
    cv::Mat x = cv::Mat::zeros(3, 4, CV_32F);
    std::vector<ObstacleClass> y{ObstacleClass::Wall, ObstacleClass::Stairs, ObstacleClass::Slope};
    EXPECT_FALSE(HierarchicalSvm::train(x, y).ok());
    EXPECT_FALSE(svm_kernel_from_string("sigmoid").ok());
    EXPECT_EQ(*svm_kernel_from_string("polynomial"), SvmKernel::Poly);
}

}  // namespace
}  // namespace ers::recognition
