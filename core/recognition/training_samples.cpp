#include "recognition/training_samples.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace ers::recognition {

bool is_contrast_mode(const std::string& mode) {
    return mode == "none" || mode == "equalize" || mode == "clahe" || mode == "stretch";
}

cv::Mat normalise_contrast(const cv::Mat& grey, const std::string& mode) {
    if (grey.empty() || grey.type() != CV_8UC1 || mode == "none" || mode.empty()) return grey;
    cv::Mat out;
    if (mode == "equalize") {
        cv::equalizeHist(grey, out);
    } else if (mode == "clahe") {
        thread_local cv::Ptr<cv::CLAHE> clahe = cv::createCLAHE(2.0, cv::Size(4, 4));
        clahe->apply(grey, out);
    } else if (mode == "stretch") {
        // A linear gain about the frame's mean, only up: the Haar features are divided by the window's
        // deviation, so a gain k changes no decision of the cascade except OpenCV's flat-window gate,
        // which it moves from std dev 10 to 10 / k (and what clipping at 0 / 255 cuts).
        cv::Scalar mean, dev;
        cv::meanStdDev(grey, mean, dev);
        const double k = std::clamp(kStretchTargetStd / std::max(dev[0], 1e-3), 1.0, kStretchMaxGain);
        if (k <= 1.0) return grey;
        grey.convertTo(out, CV_8U, k, mean[0] * (1.0 - k));
    } else {
        return grey;
    }
    return out;
}

cv::Rect context_square(const cv::Rect& roi, cv::Size frame, double scale, double base_fraction) {
    const int limit = std::min(frame.width, frame.height);
    int side = static_cast<int>(std::lround(std::max(roi.width, roi.height) * scale));
    side = std::clamp(side, 1, limit);
    const cv::Point2d c(roi.x + roi.width * 0.5, roi.y + roi.height * 0.5);
    int x = static_cast<int>(std::lround(c.x - side * 0.5));
    int y = static_cast<int>(
        std::lround(base_fraction > 0 ? roi.y + roi.height - base_fraction * side : c.y - side * 0.5));
    x = std::clamp(x, 0, frame.width - side);
    y = std::clamp(y, 0, frame.height - side);
    return {x, y, side, side};
}

cv::Mat detector_window(const cv::Mat& grey, const cv::Rect& square, int window) {
    const float scale = static_cast<float>(square.width) / static_cast<float>(window);
    if (scale <= 1.0f) {
        cv::Mat out;
        cv::resize(grey(square & cv::Rect(0, 0, grey.cols, grey.rows)), out, cv::Size(window, window), 0, 0,
                   cv::INTER_LINEAR_EXACT);
        return out;
    }
    const cv::Size sz(cvRound(grey.cols / scale), cvRound(grey.rows / scale));
    cv::Mat level;
    cv::resize(grey, level, sz, 1. / scale, 1. / scale, cv::INTER_LINEAR_EXACT);
    int x = cvRound(square.x / scale), y = cvRound(square.y / scale);
    x = std::clamp(x, 0, std::max(0, level.cols - window));
    y = std::clamp(y, 0, std::max(0, level.rows - window));
    cv::Rect r(x, y, std::min(window, level.cols), std::min(window, level.rows));
    cv::Mat out = level(r).clone();
    if (out.size() != cv::Size(window, window)) cv::resize(out, out, cv::Size(window, window));
    return out;
}

AugmentedFrame augment_frame(const cv::Mat& grey, const cv::Rect& roi, const AugmentParams& p,
                             std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    AugmentedFrame out;
    out.roi = roi;
    // Geometry: a small rotation about the ROI centre (border replicated), then a flip; always into a new
    // buffer (warpAffine into `grey` itself rotated, and the flip then mirrored, the caller's frame).
    cv::Mat img;
    const double angle = p.rotation_deg * u(rng);
    if (std::abs(angle) > 0.2) {
        const cv::Point2f c(roi.x + roi.width * 0.5f, roi.y + roi.height * 0.5f);
        cv::Mat rot = cv::getRotationMatrix2D(c, angle, 1.0);
        cv::warpAffine(grey, img, rot, grey.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
    } else {
        img = grey.clone();
    }
    if (p.flip && u01(rng) < 0.5) {
        cv::flip(img, img, 1);
        out.roi.x = img.cols - roi.x - roi.width;
    }
    // Photometry: gain, offset, gamma, blur, noise.
    cv::Mat f;
    img.convertTo(f, CV_32F, 1.0 / 255.0);
    const double g = 1.0 + p.gamma * u(rng);
    cv::pow(f, g, f);
    const double gain = 1.0 + p.contrast * u(rng);
    const double offset = p.brightness * u(rng) / 255.0;
    f = f * gain + offset;
    if (p.blur_sigma > 0 && u01(rng) < 0.5) {
        const double s = p.blur_sigma * u01(rng);
        if (s > 0.2) cv::GaussianBlur(f, f, cv::Size(0, 0), s);
    }
    if (p.noise_sigma > 0) {
        // From a generator seeded by the caller's, not cv::randn's cv::theRNG(): that one is OpenCV's
        // per-thread state, so a crop's noise depended on which worker made it and what it drew before,
        // and a bundle on the thread count.
        const double sigma = p.noise_sigma * u01(rng) / 255.0;
        cv::RNG noise_rng(rng());
        cv::Mat n(f.size(), CV_32F);
        noise_rng.fill(n, cv::RNG::NORMAL, 0.0, sigma);
        f += n;
    }
    f.convertTo(out.grey, CV_8U, 255.0);
    return out;
}

cv::Rect jittered_square(const cv::Rect& roi, cv::Size frame, const AugmentParams& p, std::mt19937_64& rng,
                         double context_scale, double base_fraction) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double s = context_scale * (1.0 + p.scale * u(rng));
    cv::Rect sq = context_square(roi, frame, s, base_fraction);
    const int dx = static_cast<int>(std::lround(p.shift * sq.width * u(rng)));
    // Anchored on the base, the base's place in the square is what the gate reads: half the shift.
    const double vertical = base_fraction > 0 ? 0.5 * p.shift : p.shift;
    const int dy = static_cast<int>(std::lround(vertical * sq.height * u(rng)));
    sq.x = std::clamp(sq.x + dx, 0, frame.width - sq.width);
    sq.y = std::clamp(sq.y + dy, 0, frame.height - sq.height);
    return sq;
}

std::vector<cv::Rect> vote_boxes(const cv::Rect& box, cv::Size frame, int n) {
    static const double kVariants[8][3] = {{0.1, 0, 1},  {-0.1, 0, 1}, {0, 0.1, 1},   {0, -0.1, 1},
                                           {0, 0, 0.85}, {0, 0, 1.15}, {0.1, 0.1, 1}, {-0.1, -0.1, 1}};
    std::vector<cv::Rect> out;
    if (box.area() <= 0 || frame.width <= 0 || frame.height <= 0) return out;
    for (int v = 0; v < std::min(8, n); ++v) {
        const int side = std::max(1, std::min(static_cast<int>(std::lround(box.width * kVariants[v][2])),
                                              std::min(frame.width, frame.height)));
        const int cx = box.x + box.width / 2 + static_cast<int>(std::lround(kVariants[v][0] * box.width));
        const int cy = box.y + box.height / 2 + static_cast<int>(std::lround(kVariants[v][1] * box.height));
        out.emplace_back(std::clamp(cx - side / 2, 0, frame.width - side),
                         std::clamp(cy - side / 2, 0, frame.height - side), side, side);
    }
    return out;
}

int majority_class(int first, const std::vector<int>& classes) {
    int votes[4] = {};
    if (first >= 0 && first < 4) votes[first] += 2;  // ties go to the box's own class
    for (int c : classes)
        if (c >= 0 && c < 4) votes[c] += 2;
    int best = first >= 0 && first < 4 ? first : 0;
    for (int k = 0; k < 4; ++k)
        if (votes[k] > votes[best]) best = k;
    return best;
}

int centre_row_gate(const std::vector<cv::Rect>& rois, const std::vector<cv::Size>& frames,
                    int reference_height, double quantile, double margin) {
    std::vector<double> rows;
    for (std::size_t i = 0; i < rois.size() && i < frames.size(); ++i) {
        if (rois[i].area() <= 0 || frames[i].height <= 0) continue;
        const cv::Rect sq = context_square(rois[i], frames[i]);
        rows.push_back((sq.y + 0.5 * sq.height) * reference_height / frames[i].height);
    }
    if (rows.empty()) return 0;
    std::sort(rows.begin(), rows.end());
    const auto k = static_cast<std::size_t>(std::clamp(quantile, 0.0, 1.0) * (rows.size() - 1));
    return std::max(0, static_cast<int>(std::floor(rows[k] - margin * reference_height)));
}

}  // namespace ers::recognition

namespace ers::recognition {

cv::Rect scaled_box(const cv::Rect& box, cv::Size frame, double scale) {
    if (scale == 1.0 || frame.width <= 0 || frame.height <= 0)
        return box & cv::Rect(0, 0, frame.width, frame.height);
    const int side = std::max(
        1, std::min(static_cast<int>(std::lround(box.width * scale)), std::min(frame.width, frame.height)));
    return {std::clamp(box.x + box.width / 2 - side / 2, 0, frame.width - side),
            std::clamp(box.y + box.height / 2 - side / 2, 0, frame.height - side), side, side};
}

}  // namespace ers::recognition
