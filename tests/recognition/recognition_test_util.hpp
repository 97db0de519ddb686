#pragma once
// Tiny synthetic problems for the recognition tests: a dark square on noise, and textured stripes.
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <utility>
#include <vector>

namespace ers::recognition::testing {

/// Uniform noise around `mean` (+- spread) grey levels.
inline cv::Mat noise_image(cv::Size size, std::mt19937_64& rng, int mean = 150, int spread = 40) {
    cv::Mat m(size, CV_8UC1);
    std::uniform_int_distribution<int> d(mean - spread, mean + spread);
    for (int y = 0; y < m.rows; ++y)
        for (int x = 0; x < m.cols; ++x) m.at<uchar>(y, x) = static_cast<uchar>(std::clamp(d(rng), 0, 255));
    return m;
}

/// Draws a dark square (side s at (x, y)) with a little noise of its own.
inline void draw_dark_square(cv::Mat& img, cv::Rect r, std::mt19937_64& rng) {
    std::uniform_int_distribution<int> d(20, 45);
    cv::Mat roi = img(r & cv::Rect(0, 0, img.cols, img.rows));
    for (int y = 0; y < roi.rows; ++y)
        for (int x = 0; x < roi.cols; ++x) roi.at<uchar>(y, x) = static_cast<uchar>(d(rng));
}

/// A window x window crop: noise with a dark square filling the middle ~55% (jittered by a pixel or two).
inline cv::Mat square_window(int window, std::mt19937_64& rng) {
    cv::Mat w = noise_image({window, window}, rng);
    std::uniform_int_distribution<int> jitter(-1, 1);
    const int side = window * 11 / 20 + jitter(rng);
    const int off = (window - side) / 2;
    draw_dark_square(w, cv::Rect(off + jitter(rng), off + jitter(rng), side, side), rng);
    return w;
}

/// A dark ramp outline with straight slanted ends (rows 58-118, 0.4 px wider a row on each side) and the same
/// outline as a 6-step staircase (each 10-row step 4 px wider on each side than the one above), on light
/// noise (240 x 200): what the end cues (side_jaggedness, side_steps) must tell apart.
inline std::pair<cv::Mat, cv::Mat> ramp_and_flight(std::mt19937_64& rng) {
    cv::Mat ramp = noise_image({240, 200}, rng, 170, 4);
    const std::vector<cv::Point> poly{{66, 58}, {134, 58}, {158, 118}, {42, 118}};
    cv::fillConvexPoly(ramp, poly, cv::Scalar(80), cv::LINE_AA);
    cv::Mat flight = noise_image({240, 200}, rng, 170, 4);
    for (int i = 0; i < 6; ++i)
        cv::rectangle(flight, cv::Rect(62 - 4 * i, 58 + 10 * i, 76 + 8 * i, 10), cv::Scalar(80), cv::FILLED);
    return {ramp, flight};
}

}  // namespace ers::recognition::testing

#include "recognition/obstacle_pca.hpp"
#include "recognition/obstacle_training.hpp"

namespace ers::recognition::testing {

/// A small synthetic obstacle world: 120x90 noise frames, with (cls != None) a square patch whose texture
/// tells the class: wall = dark flat, stairs = horizontal bars, slope = a diagonal ramp of grey.
inline LabelledFrame synthetic_frame(ObstacleClass cls, std::mt19937_64& rng) {
    LabelledFrame f;
    f.cls = cls;
    f.image = noise_image({120, 90}, rng, 150, 30);
    if (cls == ObstacleClass::None) return f;
    std::uniform_int_distribution<int> side_d(34, 46);
    const int side = side_d(rng);
    std::uniform_int_distribution<int> xd(2, 120 - side - 2), yd(2, 90 - side - 2);
    const cv::Rect r(xd(rng), yd(rng), side, side);
    cv::Mat roi = f.image(r);
    std::uniform_int_distribution<int> n(-8, 8);
    for (int y = 0; y < roi.rows; ++y)
        for (int x = 0; x < roi.cols; ++x) {
            int v = 0;
            if (cls == ObstacleClass::Wall) v = 40;
            if (cls == ObstacleClass::Stairs) v = (y / 5) % 2 ? 30 : 230;
            if (cls == ObstacleClass::Slope) v = 20 + 220 * (x + y) / (2 * side);
            roi.at<uchar>(y, x) = cv::saturate_cast<uchar>(v + n(rng));
        }
    f.roi = r;
    return f;
}

inline std::vector<LabelledFrame> synthetic_frames(int per_class, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::vector<LabelledFrame> out;
    for (ObstacleClass c :
         {ObstacleClass::Wall, ObstacleClass::Stairs, ObstacleClass::Slope, ObstacleClass::None})
        for (int i = 0; i < per_class; ++i) out.push_back(synthetic_frame(c, rng));
    return out;
}

/// Training settings small enough for a unit test (a few seconds).
inline ObstacleTrainingParams tiny_training_params() {
    ObstacleTrainingParams p;
    p.window = 20;
    p.components = 10;
    p.roi_side = 16;
    p.positives_per_frame = 2;
    p.classifier_samples_per_frame = 2;
    p.cascade.max_stages = 5;
    p.cascade.feature_pool = 1500;
    p.cascade.max_weak_per_stage = 20;
    p.svm.k_fold = 3;
    p.detection.min_size_px = 24;
    p.detection.min_neighbors = 2;
    p.threads = 2;
    p.seed = 4;
    return p;
}

/// A PCA fitted to 40 random rows of 9 orientation bins x 25 cells (5 components), and those rows: the model
/// the stage-2 block tests extend, which need its feature scale, not its meaning.
inline std::pair<cv::Mat, Result<ObstaclePca>> random_gradient_pca() {
    cv::Mat rows(40, 9 * 25, CV_32F);
    cv::randu(rows, 0.0f, 1.0f);
    RoiVectorSpec vs;
    vs.kind = RoiVectorKind::Gradients;
    vs.side = 25;
    return {rows, ObstaclePca::fit(rows, 5, vs)};
}

}  // namespace ers::recognition::testing
