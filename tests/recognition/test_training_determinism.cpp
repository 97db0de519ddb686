// A bundle is a function of its command: the same seed gives the same training samples whatever the thread
// count and whatever drew random numbers before. Until session 9 the augmentation's noise came from
// cv::theRNG(), OpenCV's per-thread generator, so `ers train --threads 2` made another cascade than
// `--threads 1` (and the default bundle's 2-core training could not reproduce the 1-core one).
#include <gtest/gtest.h>

#include <thread>

#include "recognition/obstacle_training.hpp"
#include "recognition/training_samples.hpp"
#include "recognition_test_util.hpp"

namespace ers::recognition {
namespace {

using testing::draw_dark_square;
using testing::noise_image;

bool same(const cv::Mat& a, const cv::Mat& b) {
    return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

TEST(TrainingDeterminism, AugmentedFrameDependsOnlyOnItsSeed) {
    std::mt19937_64 img_rng(5);
    const cv::Mat grey = noise_image({80, 60}, img_rng);
    AugmentParams p;
    p.noise_sigma = 12;  // always noisy (sigma drawn in [0, 12])
    std::mt19937_64 a(42);
    const AugmentedFrame first = augment_frame(grey, {20, 15, 30, 20}, p, a);

    // OpenCV's own generator moved on, and the same seed on another thread.
    cv::Mat scratch(50, 50, CV_32F);
    cv::randn(scratch, 0.0, 1.0);
    std::mt19937_64 b(42);
    const AugmentedFrame again = augment_frame(grey, {20, 15, 30, 20}, p, b);
    AugmentedFrame other_thread;
    std::thread([&] {
        cv::randu(scratch, 0.0, 1.0);
        std::mt19937_64 c(42);
        other_thread = augment_frame(grey, {20, 15, 30, 20}, p, c);
    }).join();

    EXPECT_TRUE(same(first.grey, again.grey));
    EXPECT_TRUE(same(first.grey, other_thread.grey));
    EXPECT_EQ(first.roi, other_thread.roi);
    std::mt19937_64 d(43);
    EXPECT_FALSE(same(first.grey, augment_frame(grey, {20, 15, 30, 20}, p, d).grey)) << "the seed matters";
}

TEST(TrainingDeterminism, CascadePositivesAreTheSameOnOneAndOnTwoThreads) {
    std::mt19937_64 rng(9);
    std::vector<LabelledFrame> frames;
    for (int i = 0; i < 12; ++i) {
        LabelledFrame f;
        f.image = noise_image({160, 120}, rng);
        f.roi = {40 + 3 * i, 40, 50, 36};
        draw_dark_square(f.image, cv::Rect(f.roi.x, f.roi.y, 36, 36), rng);
        f.cls = i % 2 ? ObstacleClass::Wall : ObstacleClass::Stairs;
        frames.push_back(f);
    }
    ObstacleTrainingParams p;
    p.detection.min_size_px = 24;
    p.positives_per_frame = 4;
    p.threads = 1;
    const std::vector<cv::Mat> one = cascade_positives(frames, p);
    p.threads = 2;
    const std::vector<cv::Mat> two = cascade_positives(frames, p);
    ASSERT_EQ(one.size(), two.size());
    ASSERT_GT(one.size(), 12u);
    for (std::size_t i = 0; i < one.size(); ++i) EXPECT_TRUE(same(one[i], two[i])) << "crop " << i;
}

}  // namespace
}  // namespace ers::recognition
