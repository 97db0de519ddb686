#pragma once
// Tiny synthetic problems for the recognition tests: a dark square on noise, and textured stripes.
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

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

}  // namespace ers::recognition::testing
