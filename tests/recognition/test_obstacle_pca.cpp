// PCA features of ROIs: reconstruction error falls as components are added; save / load round trip;
// patch normalisation removes brightness and contrast; bad files fail naming the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "recognition/obstacle_pca.hpp"
#include "recognition_test_util.hpp"

namespace ers::recognition {
namespace {

cv::Mat structured_samples(int n, int side, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    cv::Mat rows;
    for (int i = 0; i < n; ++i) {
        cv::Mat img(60, 60, CV_8UC1);
        const double fx = 1 + 4 * u(rng), fy = 1 + 4 * u(rng), ph = 6.28 * u(rng);
        for (int y = 0; y < img.rows; ++y)
            for (int x = 0; x < img.cols; ++x)
                img.at<uchar>(y, x) = cv::saturate_cast<uchar>(
                    128 + 60 * std::sin(fx * x / 10.0 + ph) * std::cos(fy * y / 10.0) + 10 * u(rng));
        rows.push_back(roi_vector(img, cv::Rect(0, 0, 60, 60), side));
    }
    return rows;
}

TEST(ObstaclePca, ReconstructionErrorFallsWithComponents) {
    const cv::Mat samples = structured_samples(200, 25, 1);
    double previous = 1e9;
    for (int k : {2, 5, 10, 25, 50}) {
        auto pca = ObstaclePca::fit(samples, k);
        ASSERT_TRUE(pca.ok());
        EXPECT_EQ(pca->components(), k);
        EXPECT_EQ(pca->side(), 25);
        const double err = pca->reconstruction_error(samples);
        EXPECT_LT(err, previous) << k << " components";
        previous = err;
    }
}

TEST(ObstaclePca, PatchVectorIgnoresBrightnessAndContrast) {
    std::mt19937_64 rng(2);
    cv::Mat a = testing::noise_image({40, 40}, rng, 120, 40);
    cv::Mat b;
    a.convertTo(b, CV_8U, 0.5, 40);  // darker, flatter copy
    const cv::Mat va = patch_vector(a, 25), vb = patch_vector(b, 25);
    EXPECT_LT(cv::norm(va, vb, cv::NORM_INF), 0.25);  // rounding of the halved copy
    EXPECT_NEAR(cv::mean(va)[0], 0.0, 1e-4);
    EXPECT_EQ(cv::countNonZero(patch_vector(cv::Mat(30, 30, CV_8UC1, cv::Scalar(77)), 25)), 0);
    // An ROI outside the frame is an all-zero row of the right size.
    const cv::Mat outside = roi_vector(a, cv::Rect(100, 100, 10, 10), 25);
    EXPECT_EQ(outside.cols, 625);
    EXPECT_EQ(cv::countNonZero(outside), 0);
}

TEST(ObstaclePca, CanonicalPolarityMakesDarkAndBrightObstaclesAlike) {
    // A dark square on a light ground and a light square on a dark ground: opposite raw vectors, the same
    // polarity-normalised vector (centre brighter than the whole).
    cv::Mat dark(40, 40, CV_8UC1, cv::Scalar(200)), light(40, 40, CV_8UC1, cv::Scalar(50));
    dark(cv::Rect(12, 12, 16, 16)).setTo(60);
    light(cv::Rect(12, 12, 16, 16)).setTo(190);
    const cv::Mat rd = patch_vector(dark, 25), rl = patch_vector(light, 25);
    EXPECT_GT(cv::norm(rd, rl, cv::NORM_INF), 1.0);
    const cv::Mat cd = patch_vector(dark, 25, true), cl = patch_vector(light, 25, true);
    EXPECT_LT(cv::norm(cd, cl, cv::NORM_INF), 0.05);
    EXPECT_GT(cd.at<float>(0, 12 * 25 + 12), 0.0f);  // the centre is the bright side
    // The flag travels in pca.yml.
    const cv::Mat samples = structured_samples(30, 25, 5);
    auto pca = ObstaclePca::fit(samples, 5);
    ASSERT_TRUE(pca.ok());
    pca->set_canonical_polarity(true);
    const std::string path = (std::filesystem::temp_directory_path() / "ers_test_pca_polarity.yml").string();
    ASSERT_TRUE(pca->save(path).ok());
    auto back = ObstaclePca::load(path);
    ASSERT_TRUE(back.ok()) << back.error().what();
    EXPECT_TRUE(back->canonical_polarity());
    std::filesystem::remove(path);
}

TEST(ObstaclePca, SaveLoadRoundTripAndBadFiles) {
    const cv::Mat samples = structured_samples(60, 25, 3);
    auto pca = ObstaclePca::fit(samples, 25);
    ASSERT_TRUE(pca.ok());
    const std::string path = (std::filesystem::temp_directory_path() / "ers_test_pca.yml").string();
    ASSERT_TRUE(pca->save(path).ok());
    auto back = ObstaclePca::load(path);
    ASSERT_TRUE(back.ok()) << back.error().what();
    EXPECT_EQ(back->components(), 25);
    EXPECT_LT(cv::norm(pca->project(samples), back->project(samples), cv::NORM_INF), 1e-4);

    auto missing = ObstaclePca::load(path + ".nope");
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error().where, path + ".nope");
    std::ofstream(path) << "%YAML:1.0\nside: 25\nmean: 3\n";
    auto bad = ObstaclePca::load(path);
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().where, path);
    std::ofstream(path) << "this is { not yaml";
    auto garbage = ObstaclePca::load(path);
    ASSERT_FALSE(garbage.ok());
    EXPECT_EQ(garbage.error().where, path);
    std::filesystem::remove(path);
}

}  // namespace
}  // namespace ers::recognition
