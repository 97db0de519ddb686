// The classifier's ROI vectors: lengths, gradient channels that ignore lighting and polarity and tell
// horizontal edges (steps) from vertical ones, and pca.yml recording which vector it was fitted on (old
// files without it load as grey values; an unknown kind fails naming the file).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "recognition/obstacle_pca.hpp"
#include "recognition/obstacle_training.hpp"
#include "recognition/roi_features.hpp"
#include "recognition_test_util.hpp"

namespace ers::recognition {
namespace {

RoiVectorSpec gradients(int side) {
    RoiVectorSpec s;
    s.kind = RoiVectorKind::Gradients;
    s.side = side;
    return s;
}

// Horizontal stripes (edges along x: steps) or vertical ones, period `period` pixels.
cv::Mat stripes(bool horizontal, int period, std::mt19937_64& rng) {
    cv::Mat m = testing::noise_image({80, 80}, rng, 120, 6);
    for (int y = 0; y < m.rows; ++y)
        for (int x = 0; x < m.cols; ++x)
            if (((horizontal ? y : x) / period) % 2 == 0) m.at<uchar>(y, x) += 60;
    return m;
}

// Sum of each orientation bin over all cells.
std::vector<float> orientation_energy(const cv::Mat& row, int bins) {
    std::vector<float> e(static_cast<std::size_t>(bins), 0.0f);
    for (int i = 0; i < row.cols; ++i) e[static_cast<std::size_t>(i % bins)] += row.at<float>(0, i);
    return e;
}

TEST(RoiFeatures, LengthsAndKinds) {
    EXPECT_EQ(RoiVectorSpec{}.size(), 625);
    EXPECT_EQ(gradients(50).size(), 10 * 10 * 9);
    EXPECT_EQ(gradients(25).size(), 5 * 5 * 9);
    RoiVectorSpec bad = gradients(25);
    bad.cell = 4;  // does not divide 25
    EXPECT_FALSE(bad.check().empty());
    EXPECT_TRUE(roi_vector_kind_from_string("gradients").ok());
    EXPECT_FALSE(roi_vector_kind_from_string("sift").ok());
    std::mt19937_64 rng(1);
    const cv::Mat img = testing::noise_image({60, 60}, rng);
    EXPECT_EQ(roi_vector(img, cv::Rect(5, 5, 40, 40), gradients(50)).cols, 900);
    // Flat or outside the frame: zeros of the right length.
    EXPECT_EQ(cv::countNonZero(patch_vector(cv::Mat(30, 30, CV_8UC1, cv::Scalar(90)), gradients(50))), 0);
    const cv::Mat outside = roi_vector(img, cv::Rect(100, 100, 10, 10), gradients(25));
    EXPECT_EQ(outside.cols, 225);
    EXPECT_EQ(cv::countNonZero(outside), 0);
}

TEST(RoiFeatures, GradientsIgnoreGainOffsetAndPolarity) {
    std::mt19937_64 rng(2);
    const cv::Mat a = stripes(true, 7, rng);
    cv::Mat dim, inverted;
    a.convertTo(dim, CV_8U, 0.5, 30);
    inverted = 255 - a;
    const cv::Mat va = patch_vector(a, gradients(50));
    EXPECT_GT(cv::norm(va, cv::NORM_L2), 1.0);
    EXPECT_LT(cv::norm(va, patch_vector(dim, gradients(50)), cv::NORM_L2), 0.05 * cv::norm(va, cv::NORM_L2));
    // (the 8-bit resize rounds the inverted copy differently by a grey level here and there)
    EXPECT_LT(cv::norm(va, patch_vector(inverted, gradients(50)), cv::NORM_L2), 0.03 * cv::norm(va));
}

TEST(RoiFeatures, GradientsTellStepEdgesFromVerticalEdges) {
    // Orientation of the gradient: horizontal stripes have vertical gradients (90 deg, bin 4 of 9), vertical
    // stripes horizontal ones (0 / 180 deg, bins 0 and 8).
    std::mt19937_64 rng(3);
    const auto h = orientation_energy(patch_vector(stripes(true, 6, rng), gradients(50)), 9);
    const auto v = orientation_energy(patch_vector(stripes(false, 6, rng), gradients(50)), 9);
    EXPECT_GT(h[4], 5 * (h[0] + h[8]));
    EXPECT_GT(v[0] + v[8], 5 * v[4]);
}

// Shorter cells (cell_rows): 10 px wide, 5 px tall cells of a 50x50 ROI are 5 across and 10 down; square
// cells given as cell_rows == cell are the old vector exactly; pca.yml keeps the cell height.
TEST(RoiFeatures, RectangularCellsResolveRows) {
    RoiVectorSpec rect = gradients(50);
    rect.cell = 10;
    rect.cell_rows = 5;
    EXPECT_TRUE(rect.check().empty());
    EXPECT_EQ(rect.size(), 5 * 10 * 9);
    RoiVectorSpec bad = rect;
    bad.cell_rows = 7;  // does not divide 50
    EXPECT_FALSE(bad.check().empty());
    std::mt19937_64 rng(5);
    const cv::Mat img = stripes(true, 6, rng);
    RoiVectorSpec square = gradients(50), same = gradients(50);
    square.cell = same.cell = 10;
    same.cell_rows = 10;
    EXPECT_EQ(cv::norm(patch_vector(img, square), patch_vector(img, same), cv::NORM_INF), 0.0);
    const cv::Mat v = patch_vector(img, rect);
    ASSERT_EQ(v.cols, 450);
    const auto e = orientation_energy(v, 9);
    EXPECT_GT(e[4], 5 * (e[0] + e[8]));  // still the steps' orientation

    cv::Mat rows;
    for (int i = 0; i < 30; ++i) rows.push_back(patch_vector(stripes(i % 2 == 0, 4 + i % 5, rng), rect));
    auto pca = ObstaclePca::fit(rows, 8, rect);
    ASSERT_TRUE(pca.ok()) << pca.error().what();
    const std::string path = (std::filesystem::temp_directory_path() / "ers_test_pca_rows.yml").string();
    ASSERT_TRUE(pca->save(path).ok());
    auto back = ObstaclePca::load(path);
    ASSERT_TRUE(back.ok()) << back.error().what();
    EXPECT_EQ(back->spec().cell, 10);
    EXPECT_EQ(back->spec().cell_rows, 5);
    EXPECT_EQ(back->spec().size(), 450);
    std::filesystem::remove(path);
}

// Session 8's vector shape: a band of the ROI's rows is the vector of those rows cut out by hand; the shape
// descriptor appends 2 x lags + 1 values that see a step pattern's period wherever it sits (periodic
// horizontal edges correlate at the period, a smooth ramp does not); pca.yml keeps the keys and a file
// without them is the whole ROI, no descriptor.
TEST(RoiFeatures, BandAndProfileShape) {
    std::mt19937_64 rng(8);
    const cv::Mat img = stripes(true, 5, rng);
    RoiVectorSpec spec = gradients(50);
    EXPECT_TRUE(spec.shape.is_default());
    RoiVectorSpec band = spec;
    band.shape.band_top = 0.25;
    band.shape.band_bottom = 0.75;
    ASSERT_TRUE(band.check().empty());
    EXPECT_EQ(band.size(), spec.size());
    EXPECT_EQ(cv::norm(roi_vector(img, cv::Rect(0, 0, 80, 80), band),
                       patch_vector(img(cv::Rect(0, 20, 80, 40)), spec), cv::NORM_INF),
              0.0);
    RoiVectorSpec bad = band;
    bad.shape.band_bottom = 0.3;
    EXPECT_FALSE(bad.check().empty());
    // widen: the box grown horizontally about its centre (clipped to the frame), then the band.
    RoiVectorSpec wide = band;
    wide.shape.widen = 1.5;
    ASSERT_TRUE(wide.check().empty());
    EXPECT_EQ(wide.shape.region_of(cv::Rect(20, 0, 40, 80), img.size()), cv::Rect(10, 20, 60, 40));
    EXPECT_EQ(wide.shape.region_of(cv::Rect(0, 0, 40, 80), img.size()), cv::Rect(0, 20, 50, 40));
    EXPECT_EQ(cv::norm(roi_vector(img, cv::Rect(20, 0, 40, 80), wide),
                       patch_vector(img(cv::Rect(10, 20, 60, 40)), spec), cv::NORM_INF),
              0.0);

    RoiVectorSpec prof = spec;
    prof.shape.profile_lags = 12;
    ASSERT_TRUE(prof.check().empty());
    EXPECT_EQ(prof.size(), spec.size() + 25);
    const cv::Mat v = patch_vector(img, prof);
    ASSERT_EQ(v.cols, spec.size() + 25);
    EXPECT_EQ(cv::norm(v.colRange(0, spec.size()), patch_vector(img, spec), cv::NORM_INF), 0.0);
    // Stripes of period 10 in the 80-px patch: 6.25 rows of the 50-row patch; edge energy repeats every
    // half period (3.1 rows): lag 3 correlates, lag 1 (an edge next to a flat row) less.
    const float* d = v.ptr<float>(0) + spec.size();
    EXPECT_GT(d[2], d[0]);
    EXPECT_GT(d[24], 0.8f);  // almost all gradient energy is vertical (horizontal edges)
    cv::Mat ramp(80, 80, CV_8U);
    for (int y = 0; y < 80; ++y) ramp.row(y).setTo(40 + 2 * y);
    const cv::Mat r = patch_vector(ramp, prof);
    EXPECT_LT(r.at<float>(0, spec.size() + 2), d[2]);

    cv::Mat rows;
    prof.shape.band_top = 0.1;
    prof.shape.profile_weight = 0.5;
    prof.shape.widen = 1.25;
    for (int i = 0; i < 30; ++i) rows.push_back(patch_vector(stripes(i % 2 == 0, 4 + i % 5, rng), prof));
    auto pca = ObstaclePca::fit(rows, 8, prof);
    ASSERT_TRUE(pca.ok()) << pca.error().what();
    const std::string path = (std::filesystem::temp_directory_path() / "ers_test_pca_shape.yml").string();
    ASSERT_TRUE(pca->save(path).ok());
    auto back = ObstaclePca::load(path);
    ASSERT_TRUE(back.ok()) << back.error().what();
    EXPECT_EQ(back->spec().shape.profile_lags, 12);
    EXPECT_DOUBLE_EQ(back->spec().shape.profile_weight, 0.5);
    EXPECT_DOUBLE_EQ(back->spec().shape.band_top, 0.1);
    EXPECT_DOUBLE_EQ(back->spec().shape.band_bottom, 1.0);
    EXPECT_DOUBLE_EQ(back->spec().shape.widen, 1.25);
    auto plain = ObstaclePca::fit(rows.colRange(0, spec.size()).clone(), 8, spec);
    ASSERT_TRUE(plain.ok());
    ASSERT_TRUE(plain->save(path).ok());
    std::ifstream in(path);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text.find("band_top"), std::string::npos);
    EXPECT_EQ(text.find("profile_lags"), std::string::npos);
    EXPECT_EQ(text.find("widen"), std::string::npos);
    auto plain_back = ObstaclePca::load(path);
    ASSERT_TRUE(plain_back.ok());
    EXPECT_TRUE(plain_back->spec().shape.is_default());
    std::filesystem::remove(path);
}

// Session 9's vector keys: signed orientation tells a bright-above-dark edge from its reverse (unsigned
// does not), the fine grid appends its own cells after the coarse ones (which stay the plain vector), and
// pca.yml keeps both keys (absent in a plain file).
TEST(RoiFeatures, SignedOrientationAndFineGrid) {
    std::mt19937_64 rng(9);
    cv::Mat up = testing::noise_image({80, 80}, rng, 100, 2);
    up.rowRange(0, 40) += 80;  // bright above dark
    cv::Mat down;
    cv::flip(up, down, 0);  // dark above bright
    RoiVectorSpec plain = gradients(50);
    plain.cell = 10;  // as ers train's: 5 x 5 cells of 10 px
    // Unsigned: the edge and its reverse fill the same (90 deg) bin alike.
    const float pu = orientation_energy(patch_vector(up, plain), 9)[4];
    const float pd = orientation_energy(patch_vector(down, plain), 9)[4];
    EXPECT_NEAR(pu, pd, 0.1 * pu);
    RoiVectorSpec sgn = plain;
    sgn.bins = 18;
    sgn.shape.signed_orientation = true;
    ASSERT_TRUE(sgn.check().empty());
    EXPECT_FALSE(sgn.shape.is_default());
    EXPECT_EQ(sgn.size(), 5 * 5 * 18);
    const auto eu = orientation_energy(patch_vector(up, sgn), 18);
    const auto ed = orientation_energy(patch_vector(down, sgn), 18);
    // bright above dark: dI/dy < 0 (rows grow downwards), angle 270 deg, bin 13 of 20-deg bins; the
    // flipped edge: 90 deg, bin 4.
    EXPECT_GT(eu[13], 3 * eu[4]);
    EXPECT_GT(ed[4], 3 * ed[13]);

    RoiVectorSpec fine = plain;
    fine.shape.fine_cell = 5;
    ASSERT_TRUE(fine.check().empty());
    EXPECT_EQ(fine.size(), (25 + 100) * 9);
    const cv::Mat img = stripes(true, 5, rng);
    const cv::Mat v = patch_vector(img, fine);
    EXPECT_EQ(cv::norm(v.colRange(0, plain.size()), patch_vector(img, plain), cv::NORM_INF), 0.0);
    RoiVectorSpec as_coarse = plain;
    as_coarse.cell = 5;  // the fine part is the vector of 5-px cells alone
    EXPECT_EQ(cv::norm(v.colRange(plain.size(), fine.size()), patch_vector(img, as_coarse), cv::NORM_INF),
              0.0);
    fine.shape.fine_cell_rows = 5;
    fine.shape.fine_cell = 10;
    EXPECT_EQ(fine.size(), (25 + 50) * 9);
    RoiVectorSpec bad = plain;
    bad.shape.fine_cell = 7;
    EXPECT_FALSE(bad.check().empty());

    fine.shape.signed_orientation = true;
    fine.bins = 18;
    cv::Mat rows;
    for (int i = 0; i < 30; ++i) rows.push_back(patch_vector(stripes(i % 2 == 0, 4 + i % 5, rng), fine));
    auto pca = ObstaclePca::fit(rows, 8, fine);
    ASSERT_TRUE(pca.ok()) << pca.error().what();
    const std::string path = (std::filesystem::temp_directory_path() / "ers_test_pca_signed.yml").string();
    ASSERT_TRUE(pca->save(path).ok());
    auto back = ObstaclePca::load(path);
    ASSERT_TRUE(back.ok()) << back.error().what();
    EXPECT_TRUE(back->spec().shape.signed_orientation);
    EXPECT_EQ(back->spec().shape.fine_cell, 10);
    EXPECT_EQ(back->spec().shape.fine_cell_rows, 5);
    EXPECT_EQ(back->spec().bins, 18);
    EXPECT_EQ(back->spec().size(), fine.size());
    auto p2 = ObstaclePca::fit(rows.colRange(0, 25 * 18).clone(), 8, [&] {
        RoiVectorSpec s = plain;
        s.bins = 18;
        return s;
    }());
    ASSERT_TRUE(p2.ok()) << p2.error().what();
    ASSERT_TRUE(p2->save(path).ok());
    std::ifstream in(path);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text.find("signed"), std::string::npos);
    EXPECT_EQ(text.find("fine_cell"), std::string::npos);
    std::filesystem::remove(path);
}

TEST(RoiFeatures, PcaRecordsItsVectorAndOldFilesLoadAsPixels) {
    std::mt19937_64 rng(4);
    const RoiVectorSpec spec = gradients(25);
    cv::Mat rows;
    for (int i = 0; i < 40; ++i) rows.push_back(patch_vector(stripes(i % 2 == 0, 4 + i % 5, rng), spec));
    auto pca = ObstaclePca::fit(rows, 10, spec, /*whiten=*/true);
    ASSERT_TRUE(pca.ok()) << pca.error().what();
    // Whitened components have unit variance over the training rows.
    const cv::Mat p = pca->project(rows);
    cv::Scalar mean, sd;
    cv::meanStdDev(p.col(0), mean, sd);
    EXPECT_NEAR(sd[0] * std::sqrt(40.0 / 39.0), 1.0, 0.05);
    // A PCA refuses vectors of another length.
    EXPECT_FALSE(ObstaclePca::fit(rows, 10, RoiVectorSpec{}).ok());

    const std::string path = (std::filesystem::temp_directory_path() / "ers_test_pca_vector.yml").string();
    ASSERT_TRUE(pca->save(path).ok());
    auto back = ObstaclePca::load(path);
    ASSERT_TRUE(back.ok()) << back.error().what();
    EXPECT_EQ(back->spec().kind, RoiVectorKind::Gradients);
    EXPECT_EQ(back->spec().cell, 5);
    EXPECT_TRUE(back->whitened());
    const cv::Mat probe = patch_vector(stripes(true, 5, rng), spec);
    EXPECT_LT(cv::norm(pca->project(probe), back->project(probe), cv::NORM_INF), 1e-4);

    // An unknown vector kind fails naming the file.
    {
        std::ifstream in(path);
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        text.replace(text.find("gradients"), 9, "wavelets");
        std::ofstream(path) << text;
    }
    auto unknown = ObstaclePca::load(path);
    ASSERT_FALSE(unknown.ok());
    EXPECT_EQ(unknown.error().where, path);
    EXPECT_NE(unknown.error().message.find("wavelets"), std::string::npos);

    // A file from before the "vector" field (grey values) still loads as pixels.
    cv::Mat grey_rows;
    for (int i = 0; i < 20; ++i) grey_rows.push_back(patch_vector(stripes(i % 2 == 0, 5, rng), 25));
    auto old = ObstaclePca::fit(grey_rows, 5);
    ASSERT_TRUE(old.ok());
    ASSERT_TRUE(old->save(path).ok());
    {
        std::ifstream in(path);
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const auto at = text.find("vector:");
        ASSERT_NE(at, std::string::npos);
        text.erase(at, text.find('\n', at) - at + 1);
        std::ofstream(path) << text;
    }
    auto loaded = ObstaclePca::load(path);
    ASSERT_TRUE(loaded.ok()) << loaded.error().what();
    EXPECT_EQ(loaded->spec().kind, RoiVectorKind::Pixels);
    EXPECT_FALSE(loaded->whitened());
    std::filesystem::remove(path);
}

}  // namespace
}  // namespace ers::recognition

namespace ers::recognition {
namespace {

// The classifier's ROIs are cut from the training frames after the cascade's positives were made from
// them: making the augmented positives must leave the frames' pixels alone (it used to rotate and flip
// them in place, away from their truth boxes).
TEST(RoiFeatures, CascadePositivesLeaveTheTrainingFramesAlone) {
    std::mt19937 rng(5);
    std::uniform_int_distribution<int> u(0, 255);
    std::vector<LabelledFrame> frames;
    for (int k = 0; k < 6; ++k) {
        LabelledFrame f;
        f.image = cv::Mat(240, 320, CV_8UC1);
        for (int y = 0; y < f.image.rows; ++y)
            for (int x = 0; x < f.image.cols; ++x)
                f.image.at<unsigned char>(y, x) = static_cast<unsigned char>(u(rng));
        f.cls = ObstacleClass::Stairs;
        f.roi = cv::Rect(100, 90, 120, 100);
        frames.push_back(f);
    }
    std::vector<cv::Mat> before;
    for (const auto& f : frames) before.push_back(f.image.clone());
    ObstacleTrainingParams p;
    p.positives_per_frame = 3;
    p.detection.min_size_px = 40;
    p.threads = 1;
    const auto positives = cascade_positives(frames, p);
    EXPECT_EQ(positives.size(), 18u);
    for (std::size_t k = 0; k < frames.size(); ++k)
        EXPECT_EQ(cv::norm(frames[k].image, before[k], cv::NORM_INF), 0.0) << "frame " << k;
    const auto background = cascade_background(frames, p);  // (obstacle frames: nothing taken)
    EXPECT_TRUE(background.empty());
}

}  // namespace
}  // namespace ers::recognition

namespace ers::recognition {
namespace {

// Session 11: resize_area_exact is cv::resize(INTER_AREA) bit for bit on every size it takes (grey noise,
// smooth ramps, saturated patches; views into a larger frame), and declines what it does not take.
TEST(RoiFeatures, ResizeAreaExactIsOpenCVsBitForBit) {
    std::mt19937_64 rng(11);
    std::uniform_int_distribution<int> side(2, 330), pick(0, 3), dst_side(1, 60);
    cv::Mat frame(480, 640, CV_8UC1);
    int taken = 0, declined = 0, differ = 0;
    for (int i = 0; i < 3000; ++i) {
        switch (pick(rng)) {
            case 0:
                cv::randu(frame, 0, 256);
                break;
            case 1:
                for (int y = 0; y < frame.rows; ++y)
                    for (int x = 0; x < frame.cols; ++x)
                        frame.at<uchar>(y, x) = static_cast<uchar>((x * 7 + y * 3) % 256);
                break;
            case 2:
                frame.setTo(255);
                break;
            default:
                cv::randu(frame, 100, 140);
                break;
        }
        const int w = side(rng), h = std::min(side(rng), 240);
        const cv::Mat src = frame(cv::Rect(i % 300, i % 240, w, h));
        const cv::Size dsize = i % 2 ? cv::Size(50, 50) : cv::Size(dst_side(rng), dst_side(rng));
        cv::Mat want, got;
        cv::resize(src, want, dsize, 0, 0, cv::INTER_AREA);
        if (!resize_area_exact(src, dsize, got)) {
            ++declined;
            continue;
        }
        ++taken;
        if (cv::norm(want, got, cv::NORM_INF) != 0 || want.size() != got.size()) ++differ;
    }
    EXPECT_EQ(differ, 0);
    EXPECT_GT(taken, 2000);
    EXPECT_GT(declined, 0);
    cv::Mat out;
    EXPECT_FALSE(resize_area_exact(cv::Mat(100, 100, CV_8UC1, cv::Scalar(3)), {50, 50}, out));  // factor 2
    EXPECT_FALSE(resize_area_exact(cv::Mat(40, 100, CV_8UC1, cv::Scalar(3)), {50, 50}, out));   // upsampling
    EXPECT_FALSE(resize_area_exact(cv::Mat(90, 90, CV_32F, cv::Scalar(3)), {50, 50}, out));     // type
}

}  // namespace
}  // namespace ers::recognition
