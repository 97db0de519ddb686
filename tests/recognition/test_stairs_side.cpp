// Session 13: the stage-2 block's newer values. Side values (StairsProfileSpec side_out / side_in,
// stairs_side_values): a flight's stepped end outline leaves a sawtooth about a fitted line, a ramp's
// straight slanted end does not; the two ends are mirror images of each other. Band values
// (stairs_band_values): a step between flat bands, a thin seam and smooth grain give different step ratios.
// stairs_profile is the session-10 block followed by them (so a member trained without them reads its
// prefix); pca.yml keeps them and set_stairs_side keeps the session-10 part's standardisation bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "recognition/obstacle_pca.hpp"
#include "recognition/roi_features.hpp"
#include "recognition_test_util.hpp"

namespace ers::recognition {
namespace {

const cv::Rect kBox(60, 40, 120, 100);

// A bright obstacle on a noisy floor, rows 50..130, whose left end runs from x = 60 at the top outwards by
// 0.3 px a row: straight (a ramp's slant) or in steps of `step` rows (a flight's outline); the right end
// mirrors it about the box's centre.
cv::Mat end_scene(bool stepped, std::mt19937_64& rng, int step = 16) {
    cv::Mat m = testing::noise_image({240, 200}, rng, 90, 8);
    const int top = 50, bottom = 130;
    const int cx2 = 2 * kBox.x + kBox.width;  // x_left + x_right
    for (int y = top; y < bottom; ++y) {
        const int yy = stepped ? (y - top) / step * step + step / 2 : (y - top);
        const int xl = 60 - static_cast<int>(std::lround(0.3 * yy));
        for (int x = xl; x < cx2 - xl; ++x)
            m.at<uchar>(y, x) = cv::saturate_cast<uchar>(m.at<uchar>(y, x) + 90);
    }
    return m;
}

StairsProfileSpec side_spec() {
    StairsProfileSpec s;
    s.rows = 16;
    s.spectrum = 16;
    s.side_out = 0.35;
    s.side_in = 0.25;
    return s;
}

TEST(StairsSide, SizesAndPrefix) {
    StairsProfileSpec s = side_spec();
    EXPECT_TRUE(s.has_side());
    EXPECT_EQ(s.base_size(), 2 * 16 + 2 * 16 + 3);
    EXPECT_EQ(s.size(), s.base_size() + StairsProfileSpec::kSideValues);
    EXPECT_TRUE(s.check().empty());
    StairsProfileSpec bad = s;
    bad.side_in = 0.7;
    EXPECT_FALSE(bad.check().empty());
    std::mt19937_64 rng(5);
    const cv::Mat img = end_scene(true, rng);
    StairsProfileSpec base = s;
    base.side_out = base.side_in = 0.0;
    const cv::Mat full = stairs_profile(img, kBox, s), head = stairs_profile(img, kBox, base);
    ASSERT_EQ(full.cols, s.size());
    EXPECT_EQ(cv::norm(full.colRange(0, s.base_size()), head), 0.0);
    EXPECT_EQ(cv::norm(full.colRange(s.base_size(), s.size()), stairs_side_values(img, kBox, s)), 0.0);
    // The region training cuts its patch from gives the same values in the patch's coordinates.
    const cv::Rect r = stairs_side_region(kBox, img.size(), s);
    EXPECT_EQ(
        cv::norm(stairs_side_values(img(r).clone(), kBox - r.tl(), s), stairs_side_values(img, kBox, s)),
        0.0);
    EXPECT_EQ(cv::countNonZero(stairs_side_values(cv::Mat(240, 200, CV_8UC1, cv::Scalar(128)), kBox, s)), 0);
}

TEST(StairsSide, StepsLeaveASawtoothAStraightSlantDoesNot) {
    const StairsProfileSpec s = side_spec();
    double res_steps = 0, res_ramp = 0, per_steps = 0, per_ramp = 0, jump_steps = 0, jump_ramp = 0;
    for (int i = 0; i < 6; ++i) {
        std::mt19937_64 rng(100 + i);
        const cv::Mat a = stairs_side_values(end_scene(true, rng, 12 + 2 * i), kBox, s);
        const cv::Mat b = stairs_side_values(end_scene(false, rng), kBox, s);
        for (int side = 0; side < 2; ++side) {
            const int o = 6 * side;
            // Both ends slant outwards going down (x runs inwards: negative slope), alike for both shapes.
            EXPECT_LT(a.at<float>(0, o + 0), -0.1f);
            EXPECT_LT(b.at<float>(0, o + 0), -0.1f);
            res_steps += a.at<float>(0, o + 1);
            res_ramp += b.at<float>(0, o + 1);
            per_steps += a.at<float>(0, o + 3);
            per_ramp += b.at<float>(0, o + 3);
            jump_steps += a.at<float>(0, o + 4);
            jump_ramp += b.at<float>(0, o + 4);
        }
    }
    EXPECT_GT(res_steps, 2.0 * res_ramp);
    EXPECT_GT(per_steps, per_ramp);
    EXPECT_GT(jump_steps, 1.5 * jump_ramp);
}

TEST(StairsSide, TheEndsAreMirrorImages) {
    const StairsProfileSpec s = side_spec();
    std::mt19937_64 rng(9);
    const cv::Mat img = end_scene(true, rng);
    cv::Mat flipped;
    cv::flip(img, flipped, 1);
    const cv::Rect fbox(img.cols - kBox.x - kBox.width, kBox.y, kBox.width, kBox.height);
    const cv::Mat a = stairs_side_values(img, kBox, s), b = stairs_side_values(flipped, fbox, s);
    for (int v = 0; v < 6; ++v) {
        EXPECT_NEAR(a.at<float>(0, v), b.at<float>(0, 6 + v), 1e-5) << v;
        EXPECT_NEAR(a.at<float>(0, 6 + v), b.at<float>(0, v), 1e-5) << v;
    }
}

// Rows 50..130 of a noisy frame: flat bands of two shades with sharp steps between them (a flight: bands of
// 6 and 12 rows), thin dark seams every 16 rows on one shade (a planked ramp), or a smooth sinusoid of period
// 16 (wood grain).
cv::Mat band_scene(int kind, std::mt19937_64& rng) {
    cv::Mat m = testing::noise_image({240, 200}, rng, 100, 6);
    for (int y = 50; y < 130; ++y) {
        const int k = (y - 50) % 18, j = (y - 50) % 16;
        const double add = kind == 0   ? (k < 6 ? 50.0 : 0.0)
                           : kind == 1 ? (j < 2 ? -50.0 : 0.0)
                                       : 25.0 * std::sin(2.0 * M_PI * (y - 50) / 16.0);
        for (int x = 0; x < m.cols; ++x)
            m.at<uchar>(y, x) = cv::saturate_cast<uchar>(m.at<uchar>(y, x) + add);
    }
    return m;
}

TEST(StairsSide, BandValuesTellStepsFromSeamsAndGrain) {
    StairsProfileSpec s = side_spec();
    s.side_out = s.side_in = 0.0;
    s.bands = true;
    EXPECT_EQ(s.size(), s.base_size() + StairsProfileSpec::kBandValues);
    std::mt19937_64 rng(21);
    const cv::Mat steps = stairs_band_values(band_scene(0, rng), kBox, s);
    const cv::Mat seams = stairs_band_values(band_scene(1, rng), kBox, s);
    const cv::Mat grain = stairs_band_values(band_scene(2, rng), kBox, s);
    // (3) step against seam against smooth band.
    EXPECT_NEAR(steps.at<float>(0, 2), 1.0f, 0.35f);
    EXPECT_LT(seams.at<float>(0, 2), 0.5f);
    EXPECT_GT(grain.at<float>(0, 2), 2.0f);
    // (1) sharp edges are sparse, a sinusoid's derivative is not.
    EXPECT_GT(steps.at<float>(0, 0), grain.at<float>(0, 0) + 1.0f);
    // (4) bands of 6 and 12 rows: unequal gaps; seams: pairs of edges 2 rows apart then 14.
    EXPECT_GT(steps.at<float>(0, 3), 0.3f);
    EXPECT_LT(grain.at<float>(0, 3), 0.2f);
    // stairs_profile appends them after the session-10 part.
    const cv::Mat img = band_scene(0, rng);
    const cv::Mat full = stairs_profile(img, kBox, s);
    ASSERT_EQ(full.cols, s.size());
    EXPECT_EQ(cv::norm(full.colRange(s.base_size(), s.size()), stairs_band_values(img, kBox, s)), 0.0);
    EXPECT_EQ(cv::norm(full.colRange(0, s.base_size()), stairs_profile(img, kBox, s.base())), 0.0);
}

TEST(StairsSide, PcaYmlKeepsTheStripAndTheSessionTenStandardisation) {
    std::mt19937_64 rng(3);
    auto [rows, pca] = testing::random_gradient_pca();
    ASSERT_TRUE(pca);
    StairsProfileSpec base = side_spec();
    base.side_out = base.side_in = 0.0;
    cv::Mat raw_base, raw;
    for (int i = 0; i < 12; ++i) {
        const cv::Mat img = end_scene(i % 2 == 0, rng);
        raw_base.push_back(stairs_profile(img, kBox, base));
        raw.push_back(stairs_profile(img, kBox, side_spec()));
    }
    const cv::Mat feats = pca->project(rows);
    pca->set_stairs_profile(base, 0.3, raw_base, feats, true);
    const cv::Mat img = end_scene(true, rng);
    const cv::Mat before = pca->stairs_features(img, kBox);
    ObstaclePca extended = *pca;
    ASSERT_TRUE(extended.set_stairs_side(side_spec(), 0.25, raw, feats));
    const cv::Mat after = extended.stairs_features(img, kBox);
    ASSERT_EQ(after.cols, side_spec().size());
    EXPECT_EQ(cv::norm(after.colRange(0, base.size()), before), 0.0);
    EXPECT_GT(cv::norm(after.colRange(base.size(), after.cols)), 0.0);
    StairsProfileSpec other = side_spec();
    other.rows = 8;
    EXPECT_FALSE(pca->set_stairs_side(other, 0.25, raw, feats));

    const auto dir = std::filesystem::temp_directory_path() / "ers_test_stairs_side";
    std::filesystem::create_directories(dir);
    ASSERT_TRUE(extended.save((dir / "side.yml").string()));
    auto back = ObstaclePca::load((dir / "side.yml").string());
    ASSERT_TRUE(back) << back.error().what();
    EXPECT_TRUE(back->stairs_profile_spec().has_side());
    EXPECT_DOUBLE_EQ(back->stairs_profile_spec().side_out, 0.35);
    EXPECT_DOUBLE_EQ(back->stairs_side_weight(), 0.25);
    EXPECT_EQ(cv::norm(back->stairs_features(img, kBox), after), 0.0);
    ASSERT_TRUE(pca->save((dir / "base.yml").string()));
    auto old = ObstaclePca::load((dir / "base.yml").string());
    ASSERT_TRUE(old);
    EXPECT_FALSE(old->stairs_profile_spec().has_side());
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ers::recognition
