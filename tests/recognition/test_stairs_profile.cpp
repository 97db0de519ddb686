// Session 10: stage 2's native-resolution row-profile block (StairsProfileSpec, stairs_profile): a flight's
// shaded step bands and a planked ramp's thin seams on one shade give different blocks wherever they sit in
// the box; stage 2 trained with the block tells them apart where its PCA features cannot; pca.yml keeps the
// block's spec and standardisation (absent keys: no block).
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "recognition/hierarchical_svm.hpp"
#include "recognition/obstacle_pca.hpp"
#include "recognition/roi_features.hpp"
#include "recognition_test_util.hpp"

namespace ers::recognition {
namespace {

const cv::Rect kBox(20, 20, 200, 160);

// A frame whose box holds, in rows ~0.25..0.75, a flight (alternating tread / riser bands of one period,
// shaded as by a light from above) or a ramp (one shade crossed by 1-2 px seams of the same period).
cv::Mat scene(bool flight, std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    cv::Mat m = testing::noise_image({240, 200}, rng, 110 + static_cast<int>(30 * u(rng)), 6);
    const int top = kBox.y + static_cast<int>(kBox.height * (0.2 + 0.1 * u(rng)));
    const int bottom = kBox.y + static_cast<int>(kBox.height * (0.7 + 0.1 * u(rng)));
    const int period = 10 + static_cast<int>(14 * u(rng));  // one step (tread + riser) or one plank
    const int shade = static_cast<int>(25 + 20 * u(rng));
    const int phase = static_cast<int>(period * u(rng));
    for (int y = top; y < bottom; ++y) {
        const int k = (y - top + phase) % period;
        const int add = flight ? (k < period / 2 ? shade : -shade / 2) : (k < 2 ? -shade : shade / 4);
        for (int x = 0; x < m.cols; ++x)
            m.at<uchar>(y, x) = cv::saturate_cast<uchar>(m.at<uchar>(y, x) + add);
    }
    return m;
}

StairsProfileSpec spec() {
    StairsProfileSpec s;
    s.rows = 16;
    s.spectrum = 16;
    return s;
}

TEST(StairsProfile, SizeChecksAndFlatBoxes) {
    StairsProfileSpec none;
    EXPECT_FALSE(none.enabled());
    EXPECT_EQ(none.size(), 0);
    EXPECT_EQ(spec().size(), 2 * 16 + 2 * 16 + 3);
    EXPECT_TRUE(spec().check().empty());
    StairsProfileSpec bad = spec();
    bad.spectrum = 40;
    EXPECT_FALSE(bad.check().empty());
    const cv::Mat flat(240, 200, CV_8UC1, cv::Scalar(128));
    const cv::Mat row = stairs_profile(flat, kBox, spec());
    ASSERT_EQ(row.cols, spec().size());
    EXPECT_EQ(cv::countNonZero(row), 0);
    EXPECT_EQ(cv::countNonZero(stairs_profile(flat, cv::Rect(500, 500, 10, 10), spec())), 0);
}

TEST(StairsProfile, StepBandsAndSeamsDifferWhereverTheySit) {
    // The brightness profile's kurtosis (value 2 x 16 + 2 x 16 + 1): a square wave of bands is about -2,
    // thin dark seams on one shade are heavy-tailed (> 0).
    std::mt19937_64 rng(7);
    const int at = 2 * 16 + 2 * 16 + 1;
    for (int i = 0; i < 20; ++i) {
        const cv::Mat f = stairs_profile(scene(true, rng), kBox, spec());
        const cv::Mat r = stairs_profile(scene(false, rng), kBox, spec());
        EXPECT_LT(f.at<float>(0, at), r.at<float>(0, at)) << i;
    }
    // The spectra are shift-invariant: the same flight moved down by a few pixels in the box keeps its
    // spectrum (the position-dependent rows move).
    cv::Mat a(240, 200, CV_8UC1, cv::Scalar(120)), b = a.clone();
    for (int y = 60; y < 140; ++y) {
        a.row(y).setTo(((y - 60) / 8) % 2 ? 90 : 160);
        b.row(y + 6).setTo(((y - 60) / 8) % 2 ? 90 : 160);
    }
    const cv::Mat pa = stairs_profile(a, kBox, spec()), pb = stairs_profile(b, kBox, spec());
    const cv::Rect spectra(32, 0, 32, 1);
    EXPECT_LT(cv::norm(pa(spectra), pb(spectra)), 0.25);
}

// Stage-2 rows whose PCA features carry nothing of the class (the same noise for both): the block alone
// decides. Without it stage 2 is near chance; with it, right.
TEST(StairsProfile, StageTwoReadsTheBlockThePcaFeaturesLack) {
    std::mt19937_64 rng(11);
    std::normal_distribution<float> n01(0.0f, 1.0f);
    auto data = [&](int per_class, cv::Mat& features, cv::Mat& raw, std::vector<ObstacleClass>& cls) {
        for (int i = 0; i < 3 * per_class; ++i) {
            const ObstacleClass c = i % 3 == 0   ? ObstacleClass::Wall
                                    : i % 3 == 1 ? ObstacleClass::Stairs
                                                 : ObstacleClass::Slope;
            cv::Mat f(1, 8, CV_32F);
            for (int k = 0; k < 8; ++k)
                f.at<float>(0, k) = n01(rng) + (c == ObstacleClass::Wall ? 4.0f : 0.0f);
            features.push_back(f);
            raw.push_back(c == ObstacleClass::Wall
                              ? cv::Mat::zeros(1, spec().size(), CV_32F)
                              : stairs_profile(scene(c == ObstacleClass::Stairs, rng), kBox, spec()));
            cls.push_back(c);
        }
    };
    cv::Mat f_train, raw_train, f_test, raw_test;
    std::vector<ObstacleClass> c_train, c_test;
    data(60, f_train, raw_train, c_train);
    data(30, f_test, raw_test, c_test);
    ObstaclePca pca;  // only the block's standardisation is used here
    pca.set_stairs_profile(spec(), 1.0, raw_train, f_train);
    const cv::Mat block_train = pca.scale_stairs_profile(raw_train);
    const cv::Mat block_test = pca.scale_stairs_profile(raw_test);
    HierarchicalSvmParams p;
    p.cross_validate = false;
    p.C = 10;
    p.gamma = 1.0 / 16;
    auto with = HierarchicalSvm::train(f_train, c_train, p, block_train);
    auto without = HierarchicalSvm::train(f_train, c_train, p);
    ASSERT_TRUE(with) << with.error().what();
    ASSERT_TRUE(without) << without.error().what();
    EXPECT_EQ(with->stage2_extra(), spec().size());
    EXPECT_EQ(without->stage2_extra(), 0);
    int right_with = 0, right_without = 0, n = 0;
    for (int i = 0; i < f_test.rows; ++i) {
        if (c_test[static_cast<std::size_t>(i)] == ObstacleClass::Wall) continue;
        ++n;
        const cv::Mat block = block_test.row(i);
        right_with +=
            with->predict(f_test.row(i), [&]() { return block; }).cls == c_test[static_cast<std::size_t>(i)];
        right_without += without->predict(f_test.row(i)).cls == c_test[static_cast<std::size_t>(i)];
    }
    EXPECT_GE(right_with, n * 9 / 10) << right_with << " of " << n;
    EXPECT_LE(right_without, n * 3 / 4) << right_without << " of " << n;

    // An ensemble (session 10): stage 2 of `without` plus `with`'s stage 2 as a member decides on the mean
    // of the two decision values; the member reads the block, the first SVM does not.
    HierarchicalSvm both = *without;
    ASSERT_TRUE(both.add_stairs_member(with->stairs_stage()));
    EXPECT_EQ(both.stairs_members(), 2);
    EXPECT_EQ(both.stage2_extras(), (std::vector<int>{0, spec().size()}));
    for (int i = 0; i < f_test.rows; ++i) {
        const cv::Mat block = block_test.row(i);
        const auto a = without->predict(f_test.row(i));
        if (!a.reached_stage2) continue;
        const auto b = with->predict(f_test.row(i), [&]() { return block; });
        const auto m = both.predict(f_test.row(i), [&]() { return block; });
        EXPECT_NEAR(m.stairs_margin, 0.5 * (a.stairs_margin + b.stairs_margin), 1e-6);
    }

    // retrain_stairs keeps stage 1 bit for bit.
    HierarchicalSvm kept = *without;
    ASSERT_TRUE(kept.retrain_stairs(f_train, c_train, p, block_train));
    EXPECT_EQ(kept.stage2_extra(), spec().size());
    for (int i = 0; i < f_test.rows; ++i) {
        const cv::Mat block = block_test.row(i);
        EXPECT_EQ(kept.predict(f_test.row(i), [&]() { return block; }).wall_margin,
                  without->predict(f_test.row(i)).wall_margin);
    }
}

TEST(StairsProfile, PcaYmlKeepsTheBlockAndOldFilesHaveNone) {
    std::mt19937_64 rng(3);
    auto [rows, pca] = testing::random_gradient_pca();
    ASSERT_TRUE(pca);
    const auto dir = std::filesystem::temp_directory_path() / "ers_test_stairs_profile";
    std::filesystem::create_directories(dir);
    ASSERT_TRUE(pca->save((dir / "old.yml").string()));
    auto old = ObstaclePca::load((dir / "old.yml").string());
    ASSERT_TRUE(old);
    EXPECT_FALSE(old->has_stairs_profile());
    EXPECT_TRUE(old->stairs_features(scene(true, rng), kBox).empty());

    cv::Mat raw;
    for (int i = 0; i < 10; ++i) raw.push_back(stairs_profile(scene(i % 2 == 0, rng), kBox, spec()));
    pca->set_stairs_profile(spec(), 0.5, raw, pca->project(rows));
    ASSERT_TRUE(pca->save((dir / "new.yml").string()));
    auto back = ObstaclePca::load((dir / "new.yml").string());
    ASSERT_TRUE(back) << back.error().what();
    ASSERT_TRUE(back->has_stairs_profile());
    EXPECT_EQ(back->stairs_profile_spec().size(), spec().size());
    EXPECT_DOUBLE_EQ(back->stairs_profile_weight(), 0.5);
    const cv::Mat img = scene(true, rng);
    EXPECT_EQ(cv::norm(back->stairs_features(img, kBox), pca->stairs_features(img, kBox)), 0.0);
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ers::recognition
