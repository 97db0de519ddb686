#pragma once
// Integral images (summed-area tables) of a detection window and the window normalisation of OpenCV's
// HaarEvaluator (cascadedetect.cpp, HaarEvaluator::setWindow), which training must reproduce exactly:
// every Haar feature is divided by the grey-level spread sqrt(area * sqsum - sum^2) of the window shrunk by
// one pixel on each side, and a window whose standard deviation is 10 grey levels or less is rejected.
// Paper 2.3.2 (Viola & Jones 2001; Lienhart & Maydt 2002).
//   WindowSample s = make_window_sample(crop25);   // s.valid false for a flat window
//   float v = feature.evaluate(s.sum_ptr(), s.step()) * s.norm_factor;

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace ers::recognition {

/// Sum of the rectangle r of an integral image with row step `step` (in ints), as OpenCV's CALC_SUM_OFS.
inline int rect_sum(const int* sum, int step, const cv::Rect& r) {
    const int* p0 = sum + r.y * step + r.x;
    const int* p2 = p0 + r.height * step;
    return p0[0] - p0[r.width] - p2[0] + p2[r.width];
}

/// The normalisation rectangle of a window: the window shrunk by one pixel on each side.
inline cv::Rect norm_rect(cv::Size window) {
    return {1, 1, window.width - 2, window.height - 2};
}

/// OpenCV's window normalisation from the sum and the sum of squares over norm_rect (area pixels):
/// returns 1 / sqrt(area * sqsum - sum^2) as float, and sets *accepted as OpenCV does
/// (area * factor < 0.1, i.e. standard deviation > 10 grey levels).
inline float window_norm_factor(int sum, unsigned sqsum, double area, bool* accepted) {
    double nf = area * static_cast<double>(sqsum) - static_cast<double>(sum) * sum;
    if (nf > 0.0) {
        nf = std::sqrt(nf);
        const float factor = static_cast<float>(1.0 / nf);
        *accepted = area * factor < 1e-1;
        return factor;
    }
    *accepted = false;
    return 1.0f;
}

/// One training window: its integral image ((w+1) x (h+1) CV_32S, as cv::integral) and normalisation.
struct WindowSample {
    cv::Mat sum;              // CV_32S integral image of the window
    float norm_factor = 1.f;  // 1 / sqrt(area * sqsum - sum^2) over norm_rect
    bool valid = false;       // OpenCV would evaluate this window (std dev > 10 grey levels)

    const int* sum_ptr() const { return sum.ptr<int>(); }
    int step() const { return static_cast<int>(sum.step1()); }
};

/// A grey window (CV_8UC1, exactly the cascade's window size) to its training sample.
WindowSample make_window_sample(const cv::Mat& window_grey);

/// The image pyramid of cv::CascadeClassifier::detectMultiScale (scale factors 1, f, f^2, ... while the
/// scaled window still fits), with each level resized exactly as OpenCV does (INTER_LINEAR_EXACT to
/// round(size / scale)), so a window taken from a level is the window OpenCV's detector evaluates.
struct PyramidLevel {
    double scale = 1.0;  // level pixel = scale image pixels
    cv::Mat image;       // CV_8UC1 resized frame
    cv::Mat sum;         // CV_32S integral
    cv::Mat sqsum;       // CV_64F integral of squares (exact for any size)
    int ystep = 2;       // OpenCV's scan step at this scale (1 when scale >= 2)
};
std::vector<PyramidLevel> build_pyramid(const cv::Mat& grey, cv::Size window, double scale_factor,
                                        cv::Size min_size = {}, cv::Size max_size = {});

}  // namespace ers::recognition
