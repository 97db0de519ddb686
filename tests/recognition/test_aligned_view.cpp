// Session 21: stage 2's obstacle-aligned view. obstacle_band finds the rows of an obstacle that differs from
// the floor under it and from what lies above it, wherever it sits in the box; a box of one look falls back
// to its middle rows. aligned_view_vector is the HOG of that band resampled to the spec's aspect: the same
// for the obstacle wherever it sits in the box, different for stepped and smooth bands. pca.yml keeps the
// view after the row-profile block, and every earlier member reads its prefix: the shipped bundle decides bit
// for bit as before with the longer block.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "common/resources.hpp"
#include "recognition/aligned_view.hpp"
#include "recognition/model_bundle.hpp"
#include "recognition/obstacle_pca.hpp"
#include "recognition_test_util.hpp"

namespace ers::recognition {
namespace {

const cv::Rect kBox(40, 20, 140, 140);

// Floor (grey 90, noise) with a brighter band of rows [top, top + h) across the box's width: stepped
// (alternating tread / riser shades every `step` rows) or smooth (one shade).
cv::Mat band_scene(int top, int h, bool stepped, std::mt19937_64& rng, int step = 8) {
    cv::Mat m = testing::noise_image({240, 200}, rng, 90, 8);
    for (int y = top; y < top + h; ++y)
        for (int x = kBox.x + 10; x < kBox.x + kBox.width - 10; ++x) {
            const int add = stepped ? ((y - top) / step % 2 == 0 ? 90 : 50) : 70;
            m.at<uchar>(y, x) = cv::saturate_cast<uchar>(m.at<uchar>(y, x) + add);
        }
    return m;
}

TEST(AlignedView, BandFindsTheObstacleRowsWhereverTheySit) {
    std::mt19937_64 rng(3);
    for (int top : {50, 70, 95}) {
        const cv::Mat img = band_scene(top, 40, true, rng);
        const cv::Rect b = obstacle_band(img, kBox);
        EXPECT_NEAR(b.y, top, 3) << top;
        EXPECT_NEAR(b.y + b.height, top + 40, 3) << top;
        EXPECT_EQ(b.x, kBox.x);
        EXPECT_EQ(b.width, kBox.width);
    }
}

TEST(AlignedView, ColumnsFindTheObstacleSpanInsideTheBand) {
    std::mt19937_64 rng(9);
    cv::Mat img = testing::noise_image({240, 200}, rng, 90, 8);
    for (int y = 70; y < 110; ++y)
        for (int x = 80; x < 150; ++x)
            img.at<uchar>(y, x) =
                cv::saturate_cast<uchar>(img.at<uchar>(y, x) + ((y - 70) / 8 % 2 ? 50 : 90));
    const cv::Rect band = obstacle_band(img, kBox);
    const cv::Rect cols = obstacle_columns(img, kBox, band);
    const int pad = 7;  // 5 % of the box width
    EXPECT_NEAR(cols.x, 80 - pad, 3);
    EXPECT_NEAR(cols.x + cols.width, 150 + pad, 3);
    EXPECT_EQ(cols.y, band.y);
    EXPECT_EQ(cols.height, band.height);
    // A band of the floor's look: the band itself.
    const cv::Mat flat = testing::noise_image({240, 200}, rng, 90, 0);
    EXPECT_EQ(obstacle_columns(flat, kBox, band), band);
}

// Session 23 (rec25): a flight of the floor's look scores only at its shaded end, 30 px of floor-like
// treads away from its middle; the default search cuts that end off, a bridging one keeps it, and the default
// ColumnSearch is obstacle_columns' own.
TEST(AlignedView, ABridgingColumnSearchKeepsAFlightsNotchedEnd) {
    std::mt19937_64 rng(9);
    cv::Mat img = testing::noise_image({240, 200}, rng, 90, 8);
    for (int y = 70; y < 110; ++y) {
        for (int x = 70; x < 125; ++x)
            img.at<uchar>(y, x) =
                cv::saturate_cast<uchar>(img.at<uchar>(y, x) + ((y - 70) / 8 % 2 ? 50 : 90));
        for (int x = 155; x < 168; ++x)
            img.at<uchar>(y, x) = cv::saturate_cast<uchar>(img.at<uchar>(y, x) - 60);
    }
    const cv::Rect band = obstacle_band(img, kBox);
    const cv::Rect cols0 = obstacle_columns(img, kBox, band);
    EXPECT_EQ(obstacle_columns(img, kBox, band, ColumnSearch{}), cols0);
    EXPECT_EQ(view_rectangle(img, kBox, 0.15, true, ColumnSearch{}), view_rectangle(img, kBox, 0.15, true));
    EXPECT_LT(cols0.x + cols0.width, 145);  // the end is cut off
    ColumnSearch bridging;
    bridging.bridge = 0.35;
    EXPECT_FALSE(bridging.is_default());
    const cv::Rect cols1 = obstacle_columns(img, kBox, band, bridging);
    EXPECT_NEAR(cols1.x, cols0.x, 2);
    EXPECT_NEAR(cols1.x + cols1.width, 168 + 7, 3);  // the end and the 5 % pad
    EXPECT_EQ(obstacle_column_scores(img, kBox, band).size(), static_cast<std::size_t>(band.width));
}

TEST(AlignedView, FlatBoxFallsBackToItsMiddleRows) {
    std::mt19937_64 rng(4);
    const cv::Mat img = testing::noise_image({240, 200}, rng, 90, 0);
    const cv::Rect b = obstacle_band(img, kBox);
    EXPECT_EQ(b.y, kBox.y + 42);
    EXPECT_EQ(b.height, 56);
}

TEST(AlignedView, VectorIsAlignedOnTheObstacleAndTellsStepsFromASmoothBand) {
    AlignedViewSpec spec;
    ASSERT_TRUE(spec.check().empty());
    ASSERT_GT(spec.size(), 0);
    std::mt19937_64 rng(5);
    const cv::Mat hi = aligned_view_vector(band_scene(50, 40, true, rng), kBox, spec);
    const cv::Mat lo = aligned_view_vector(band_scene(90, 40, true, rng), kBox, spec);
    const cv::Mat smooth = aligned_view_vector(band_scene(50, 40, false, rng), kBox, spec);
    ASSERT_EQ(hi.cols, spec.size());
    ASSERT_EQ(hi.type(), CV_32F);
    // The same flight higher or lower in the box: nearly the same vector; a smooth band: far from it.
    EXPECT_LT(cv::norm(hi, lo), 0.5 * cv::norm(hi, smooth));
    // Too small a box: zeros.
    EXPECT_EQ(cv::countNonZero(aligned_view_vector(band_scene(50, 40, true, rng), {0, 0, 6, 6}, spec)), 0);
    spec.cell_w = 7;
    EXPECT_FALSE(spec.check().empty());
    EXPECT_EQ(spec.size(), 0);
}

// Session 23: the view and outline rules share one band / column search; the HOG of the rectangle found is
// the vector itself, bit for bit.
TEST(AlignedView, TheVectorOfTheRectangleFoundIsTheVector) {
    std::mt19937_64 rng(6);
    for (const bool align : {false, true}) {
        AlignedViewSpec spec;
        spec.width = 64, spec.height = 24, spec.align_columns = align;
        for (const bool stepped : {true, false}) {
            const cv::Mat grey = band_scene(60, 36, stepped, rng);
            const cv::Rect r = view_rectangle(grey, kBox, spec.pad, spec.align_columns);
            ASSERT_GT(r.area(), 0);
            const cv::Mat want = aligned_view_vector(grey, kBox, spec);
            const cv::Mat got = aligned_view_of_rectangle(grey, r, spec);
            ASSERT_EQ(got.size(), want.size());
            EXPECT_EQ(cv::norm(got, want, cv::NORM_INF), 0.0);
            EXPECT_GT(cv::countNonZero(got), 0);
        }
    }
    // An empty rectangle: zeros, as a box too small for the search.
    EXPECT_EQ(
        cv::countNonZero(aligned_view_of_rectangle(band_scene(60, 36, true, rng), {}, AlignedViewSpec{})), 0);
}

// A PCA of the view over band scenes (stepped and smooth, several heights).
cv::PCA view_pca(const AlignedViewSpec& spec, std::mt19937_64& rng) {
    cv::Mat rows;
    for (int i = 0; i < 12; ++i)
        rows.push_back(aligned_view_vector(band_scene(45 + 4 * i, 30 + i, i % 2 == 0, rng), kBox, spec));
    return cv::PCA(rows, cv::Mat(), cv::PCA::DATA_AS_ROW, 6);
}

TEST(AlignedView, PcaYmlKeepsTheViewAfterTheBlockAndOldFilesHaveNone) {
    std::mt19937_64 rng(6);
    auto [rows, pca] = testing::random_gradient_pca();
    ASSERT_TRUE(pca);
    StairsProfileSpec ps;
    ps.rows = 8;
    ps.spectrum = 4;
    cv::Mat raw;
    for (int i = 0; i < 10; ++i) raw.push_back(stairs_profile(band_scene(60, 40, i % 2 == 0, rng), kBox, ps));
    pca->set_stairs_profile(ps, 0.5, raw, pca->project(rows));
    const cv::Mat img = band_scene(70, 36, true, rng);
    const cv::Mat before = pca->stairs_features(img, kBox);
    EXPECT_FALSE(pca->has_stairs_view());
    EXPECT_EQ(pca->stairs_features_size(), ps.size());

    AlignedViewSpec spec;
    spec.signed_orientation = true;
    spec.bins = 18;
    ASSERT_TRUE(pca->set_stairs_view(spec, view_pca(spec, rng), 0.7));
    const auto dir = std::filesystem::temp_directory_path() / "ers_test_aligned_view";
    std::filesystem::create_directories(dir);
    ASSERT_TRUE(pca->save((dir / "view.yml").string()));
    auto back = ObstaclePca::load((dir / "view.yml").string());
    ASSERT_TRUE(back) << back.error().what();
    ASSERT_TRUE(back->has_stairs_view());
    EXPECT_EQ(back->stairs_view_components(), 6);
    EXPECT_TRUE(back->stairs_view_spec().signed_orientation);
    EXPECT_EQ(back->stairs_features_size(), ps.size() + 6);
    const cv::Mat after = back->stairs_features(img, kBox);
    ASSERT_EQ(after.cols, ps.size() + 6);
    // The block's values bit for bit, then the view's components (scaled).
    EXPECT_EQ(cv::norm(after.colRange(0, ps.size()), before), 0.0);
    EXPECT_EQ(cv::norm(after.colRange(ps.size(), after.cols), pca->stairs_view_features(img, kBox)), 0.0);
    EXPECT_GT(cv::norm(after.colRange(ps.size(), after.cols)), 0.0);
    // A bad view is refused naming the field.
    AlignedViewSpec bad = spec;
    bad.cell_w = 7;
    EXPECT_FALSE(pca->set_stairs_view(bad, view_pca(spec, rng), 1.0));
    std::filesystem::remove_all(dir);
}

TEST(AlignedView, TheShippedMembersReadALongerBlocksPrefixBitForBit) {
    auto b = ModelBundle::load(resource_path("models/obstacles"));
    if (!b) GTEST_SKIP() << b.error().what();
    // Since session 23 the shipped view decides beside the mean (view rule), not in it.
    EXPECT_EQ(b->svm.stairs_view_members(), 0);
    const int e = b->svm.stage2_extra();
    ASSERT_GT(e, 0);
    std::mt19937_64 rng(7);
    std::normal_distribution<float> g(0.f, 1.f);
    const cv::Mat sv = b->svm.wall_stage()->getSupportVectors();
    std::vector<cv::Mat> rows, blocks, longer;
    for (int i = 0; i < 29; ++i) {
        cv::Mat r = sv.row(i * 17 % sv.rows).clone();
        for (int k = 0; k < r.cols; ++k) r.at<float>(k) += 0.2f * g(rng);
        rows.push_back(r);
        cv::Mat bl(1, e + 50, CV_32F);
        for (int k = 0; k < bl.cols; ++k) bl.at<float>(k) = 0.5f * g(rng);
        longer.push_back(bl);
        blocks.push_back(bl.colRange(0, e).clone());
    }
    const auto want = b->svm.predict_batch(rows, [&](int i) { return blocks[static_cast<std::size_t>(i)]; });
    const auto got = b->svm.predict_batch(rows, [&](int i) { return longer[static_cast<std::size_t>(i)]; });
    int stage2 = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        EXPECT_EQ(got[i].cls, want[i].cls) << i;
        EXPECT_EQ(got[i].stairs_margin, want[i].stairs_margin) << i;
        stage2 += want[i].reached_stage2;
    }
    EXPECT_GT(stage2, 0);
}

// A view member reads only its slice of the block and joins stage 2's mean: (sum of the others + its margin)
// / (members + 1); the others read the prefix as before.
TEST(AlignedView, AViewMemberJoinsStageTwoOnItsSliceOfTheBlock) {
    auto b = ModelBundle::load(resource_path("models/obstacles"));
    if (!b) GTEST_SKIP() << b.error().what();
    const int e = b->svm.stage2_extra(), n = b->svm.stairs_members(), k = 6;
    std::mt19937_64 rng(8);
    std::normal_distribution<float> g(0.f, 1.f);
    cv::Mat x(60, k, CV_32F), y(60, 1, CV_32S);
    for (int i = 0; i < x.rows; ++i) {
        y.at<int>(i) = i % 2;
        for (int c = 0; c < k; ++c) x.at<float>(i, c) = g(rng) + (i % 2 == 0 ? 1.f : -1.f);
    }
    auto view = cv::ml::SVM::create();
    view->setKernel(cv::ml::SVM::RBF);
    view->setC(1.0);
    view->setGamma(0.5);
    view->train(x, cv::ml::ROW_SAMPLE, y);
    HierarchicalSvm with = b->svm;
    ASSERT_TRUE(with.add_stairs_view_member(view, e));
    EXPECT_EQ(with.stairs_members(), n + 1);
    EXPECT_EQ(with.stage2_extra(), e + k);
    EXPECT_FALSE(with.add_stairs_view_member(view, -1));
    const cv::Mat sv = b->svm.wall_stage()->getSupportVectors();
    std::vector<cv::Mat> rows, blocks;
    for (int i = 0; i < 23; ++i) {
        cv::Mat r = sv.row(i * 29 % sv.rows).clone();
        rows.push_back(r);
        cv::Mat bl(1, e + k, CV_32F);
        for (int c = 0; c < bl.cols; ++c) bl.at<float>(c) = 0.5f * g(rng);
        blocks.push_back(bl);
    }
    const SvmMargin vm(view);
    const auto got = with.predict_batch(rows, [&](int i) { return blocks[static_cast<std::size_t>(i)]; });
    int stage2 = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const double before = b->svm.stage2_margin(rows[i], blocks[i].colRange(0, e).clone());
        const double v = vm(blocks[i].colRange(e, e + k).clone());
        const double want = (before * n + v) / (n + 1);
        EXPECT_DOUBLE_EQ(with.stage2_margin(rows[i], blocks[i]), want) << i;
        if (got[i].reached_stage2) {
            ++stage2;
            EXPECT_DOUBLE_EQ(got[i].stairs_margin, want) << i;
        }
    }
    EXPECT_GT(stage2, 0);
}

// Session 22 (rec21): side_jaggedness, the cue that told the low flights from the ramps at the frame's
// resolution: a trapezoid with straight slanted ends is near 0; the same outline as a staircase (each
// 10-row step 4 px wider on each side than the one above) is about a quarter of a step's offset or more.
TEST(AlignedView, SideJaggednessTellsAStaircaseOutlineFromStraightEnds) {
    std::mt19937_64 rng(5);
    const cv::Rect r(30, 50, 140, 70);
    auto [ramp, flight] = testing::ramp_and_flight(rng);
    const double straight = side_jaggedness(ramp, r), stepped = side_jaggedness(flight, r);
    EXPECT_GE(straight, 0.0);
    EXPECT_LT(straight, 0.3);
    EXPECT_GT(stepped, 0.6);
    EXPECT_EQ(side_jaggedness(ramp, cv::Rect(30, 50, 12, 8)), 0.0);  // too small to measure
}

// Session 23 (rec25): a rectangle that reaches above the obstacle over far floor of strong texture (every
// row's strongest step somewhere else): the consensus fit still finds each end's line and tells the flight's
// stepped ends from the ramp's straight ones; on the clean rectangle it agrees with the least-squares fit.
TEST(AlignedView, ConsensusFitKeepsTheEndsLineWhenRowsOfFarFloorJoinTheRectangle) {
    std::mt19937_64 rng(5);
    const cv::Rect tall(30, 14, 140, 106);
    auto [ramp, flight] = testing::ramp_and_flight(rng);
    std::uniform_int_distribution<int> grain(130, 210);
    for (cv::Mat* m : {&ramp, &flight})
        for (int y = 14; y < 56; ++y)
            for (int x = 0; x < m->cols; x += 3) {
                const int v = grain(rng);
                for (int k = 0; k < 3 && x + k < m->cols; ++k) m->at<uchar>(y, x + k) = static_cast<uchar>(v);
            }
    const double straight = side_jaggedness(ramp, tall, SideFit::Consensus);
    const double stepped = side_jaggedness(flight, tall, SideFit::Consensus);
    EXPECT_GE(straight, 0.0);
    EXPECT_LT(straight, 0.3);
    EXPECT_GT(stepped, 0.5);
    const cv::Rect r(30, 50, 140, 70);  // the obstacle's own rows
    EXPECT_LT(side_jaggedness(ramp, r, SideFit::Consensus), 0.3);
    EXPECT_GT(side_jaggedness(flight, r, SideFit::Consensus), 0.6);
    EXPECT_EQ(side_jaggedness(ramp, r), side_jaggedness(ramp, r, SideFit::LeastSquares));
    EXPECT_GT(side_jaggedness(ramp, tall), 0.5);  // the least-squares fit takes the ramp for a flight
}

}  // namespace
}  // namespace ers::recognition
