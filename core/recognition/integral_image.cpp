#include "recognition/integral_image.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace ers::recognition {

WindowSample make_window_sample(const cv::Mat& window_grey) {
    CV_Assert(window_grey.type() == CV_8UC1);
    WindowSample s;
    cv::Mat sq;
    cv::integral(window_grey, s.sum, sq, CV_32S, CV_64F);
    const cv::Rect nr = norm_rect(window_grey.size());
    const int* p = s.sum.ptr<int>();
    const int step = static_cast<int>(s.sum.step1());
    const int sum = rect_sum(p, step, nr);
    const double* q = sq.ptr<double>();
    const int qs = static_cast<int>(sq.step1());
    const double sqsum = q[nr.y * qs + nr.x] - q[nr.y * qs + nr.x + nr.width] -
                         q[(nr.y + nr.height) * qs + nr.x] + q[(nr.y + nr.height) * qs + nr.x + nr.width];
    s.norm_factor = window_norm_factor(sum, static_cast<unsigned>(sqsum), nr.area(), &s.valid);
    return s;
}

std::vector<PyramidLevel> build_pyramid(const cv::Mat& grey, cv::Size window, double scale_factor,
                                        cv::Size min_size, cv::Size max_size) {
    std::vector<PyramidLevel> levels;
    CV_Assert(grey.type() == CV_8UC1 && scale_factor > 1.0);
    const cv::Size img = grey.size();
    if (max_size.width == 0 || max_size.height == 0) max_size = img;
    if (img.width < window.width || img.height < window.height) return levels;
    for (double factor = 1;; factor *= scale_factor) {
        // As detectMultiScaleNoGrouping: scales are floats, window sizes rounded.
        const float f = static_cast<float>(factor);
        cv::Size ws(cvRound(window.width * f), cvRound(window.height * f));
        if (ws.width > img.width || ws.height > img.height) break;
        if (ws.width > max_size.width || ws.height > max_size.height) break;
        if (ws.width < min_size.width || ws.height < min_size.height) continue;
        PyramidLevel l;
        l.scale = f;
        // FeatureEvaluator::updateScaleData: sz = (round(w / scale), round(h / scale)).
        cv::Size sz(cvRound(img.width / f), cvRound(img.height / f));
        if (sz == img) {
            l.image = grey;
        } else {
            cv::resize(grey, l.image, sz, 1. / f, 1. / f, cv::INTER_LINEAR_EXACT);
        }
        cv::integral(l.image, l.sum, l.sqsum, CV_32S, CV_64F);
        l.ystep = f >= 2.f ? 1 : 2;
        levels.push_back(std::move(l));
    }
    return levels;
}

}  // namespace ers::recognition
