#pragma once
// Synthetic frames for the tracker tests: a large random texture seen through a camera that translates or
// rotates (a homography warp), with optional textured patches moving on their own. Deterministic per seed.

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace ers::tracking::testing {

/// Blurred uniform noise: many good corners at every scale the LK pyramid uses.
inline cv::Mat texture(cv::Size size, unsigned seed, double blur_sigma = 1.5) {
    cv::Mat noise(size, CV_8UC1);
    cv::RNG rng(seed);
    rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
    cv::Mat out;
    cv::GaussianBlur(noise, out, cv::Size(0, 0), blur_sigma);
    cv::normalize(out, out, 0, 255, cv::NORM_MINMAX);
    return out;
}

/// A flat grey floor with 12 small textured anchors along its top and bottom edges: few static corners,
/// so the movers' groups dominate while the background model still has points to fit.
inline cv::Mat anchored_flat_background() {
    cv::Mat bg(240, 320, CV_8UC1, cv::Scalar(128));
    for (int k = 0; k < 12; ++k) {
        const cv::Rect r(10 + (k % 6) * 52, 10 + (k / 6) * 200, 12, 12);
        texture(r.size(), 60u + k, 1.2).copyTo(bg(r));
    }
    return bg;
}

/// A moving patch: its own texture, top-left corner at `origin + velocity * frame` (pixels).
struct Patch {
    cv::Mat texture;  // CV_8UC1
    cv::Point2f origin;
    cv::Point2f velocity;  // pixels per frame
    cv::Rect2f box(int frame) const {
        return {origin + velocity * static_cast<float>(frame), cv::Size2f(texture.size())};
    }
    cv::Point2f centre(int frame) const {
        return origin + velocity * static_cast<float>(frame) +
               cv::Point2f(texture.cols / 2.0f, texture.rows / 2.0f);
    }
};

/// Frame `i` of a scene 320x240 (by default): the background texture warped by `camera(i)` (a 3x3
/// homography from background to image), then the patches pasted (integer-rounded positions use
/// sub-pixel warpAffine so motion is smooth). `occluder` (if non-empty) is drawn last, in flat grey.
template <typename CameraFn>
cv::Mat render(const cv::Mat& background, CameraFn camera, const std::vector<Patch>& patches, int i,
               cv::Size size = {320, 240}, cv::Rect occluder = {}) {
    cv::Mat frame;
    cv::warpPerspective(background, frame, cv::Mat(camera(i)), size, cv::INTER_LINEAR, cv::BORDER_REFLECT);
    for (const auto& p : patches) {
        const cv::Point2f tl = p.origin + p.velocity * static_cast<float>(i);
        cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, tl.x, 0, 1, tl.y);
        cv::Mat mask(p.texture.size(), CV_8UC1, cv::Scalar(255)), warped, warped_mask;
        cv::warpAffine(p.texture, warped, m, size, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
        cv::warpAffine(mask, warped_mask, m, size, cv::INTER_NEAREST, cv::BORDER_CONSTANT);
        warped.copyTo(frame, warped_mask);
    }
    if (occluder.area() > 0) frame(occluder & cv::Rect(cv::Point(0, 0), size)).setTo(cv::Scalar(128));
    return frame;
}

inline cv::Matx33d translation(double dx, double dy) {
    return {1, 0, dx, 0, 1, dy, 0, 0, 1};
}

/// K R K^-1 for a camera turning by yaw and pitch (radians) about its centre: a pure rotation.
inline cv::Matx33d rotation(double yaw, double pitch, double roll, double f = 300, double cx = 160,
                            double cy = 120) {
    cv::Matx33d K(f, 0, cx, 0, f, cy, 0, 0, 1);
    cv::Matx33d Ry(std::cos(yaw), 0, std::sin(yaw), 0, 1, 0, -std::sin(yaw), 0, std::cos(yaw));
    cv::Matx33d Rx(1, 0, 0, 0, std::cos(pitch), -std::sin(pitch), 0, std::sin(pitch), std::cos(pitch));
    cv::Matx33d Rz(std::cos(roll), -std::sin(roll), 0, std::sin(roll), std::cos(roll), 0, 0, 0, 1);
    return K * Rz * Rx * Ry * K.inv();
}

}  // namespace ers::tracking::testing
