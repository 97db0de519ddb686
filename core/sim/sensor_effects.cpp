#include "sim/sensor_effects.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <vector>

namespace ers::sim::detail {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

/// Camera-frame geometry shared by the per-pixel motion: q_prev = z * (M * ray(x, y)) + b.
struct MotionModel {
    Eigen::Matrix3f M;
    Eigen::Vector3f b;
    Eigen::Vector3f r0, rx, ry;  // M * ray(x, y) = r0 + x rx + y ry
    float fx, fy, cx, cy;

    MotionModel(const CameraIntrinsics& k, const CameraPose& pose, const CameraPose& previous) {
        const Eigen::Matrix3d Rp_t = previous.world_from_camera().transpose();
        M = (Rp_t * pose.world_from_camera()).cast<float>();
        b = (Rp_t * (pose.position - previous.position)).cast<float>();
        fx = static_cast<float>(k.fx), fy = static_cast<float>(k.fy);
        cx = static_cast<float>(k.cx), cy = static_cast<float>(k.cy);
        r0 = M * Eigen::Vector3f((0.5f - cx) / fx, (0.5f - cy) / fy, 1.0f);
        rx = M.col(0) / fx;
        ry = M.col(1) / fy;
    }
    /// Previous pixel position of pixel (x, y) at depth z.
    cv::Point2f previous_pixel(const Eigen::Vector3f& ray_prev, float z) const {
        const Eigen::Vector3f q = std::isfinite(z) ? Eigen::Vector3f(z * ray_prev + b) : ray_prev;
        if (q.z() <= 1e-4f) return {-1e6f, -1e6f};
        return {fx * q.x() / q.z() + cx, fy * q.y() / q.z() + cy};
    }
};

void motion_blur(cv::Mat& image, const cv::Mat& depth, const MotionModel& mm, float strength) {
    const int W = image.cols, H = image.rows;
    const cv::Mat src = image.clone();
    constexpr int kMaxSamples = 12;
    for (int y = 0; y < H; ++y) {
        const float* drow = depth.ptr<float>(y);
        cv::Vec3b* out = image.ptr<cv::Vec3b>(y);
        Eigen::Vector3f ray = mm.r0 + static_cast<float>(y) * mm.ry;
        for (int x = 0; x < W; ++x, ray += mm.rx) {
            const cv::Point2f prev = mm.previous_pixel(ray, drow[x]);
            // Blur from where the point was (one exposure ago) to where it is now.
            float dx = (prev.x - (x + 0.5f)) * strength, dy = (prev.y - (y + 0.5f)) * strength;
            const float len = std::sqrt(dx * dx + dy * dy);
            if (!(len >= 0.75f)) continue;
            if (len > 40.0f) dx *= 40.0f / len, dy *= 40.0f / len;
            const int n = std::min(kMaxSamples, static_cast<int>(len) + 2);
            int sum0 = 0, sum1 = 0, sum2 = 0;
            for (int s = 0; s < n; ++s) {
                const float f = static_cast<float>(s) / (n - 1);
                const int sx = std::clamp(static_cast<int>(x + 0.5f + f * dx), 0, W - 1);
                const int sy = std::clamp(static_cast<int>(y + 0.5f + f * dy), 0, H - 1);
                const cv::Vec3b& c = src.at<cv::Vec3b>(sy, sx);
                sum0 += c[0], sum1 += c[1], sum2 += c[2];
            }
            out[x] = cv::Vec3b(static_cast<uchar>((sum0 + n / 2) / n), static_cast<uchar>((sum1 + n / 2) / n),
                               static_cast<uchar>((sum2 + n / 2) / n));
        }
    }
}

}  // namespace

cv::Point2f image_motion(const CameraIntrinsics& intrinsics, const CameraPose& pose,
                         const CameraPose& previous, int x, int y, float z) {
    const MotionModel mm(intrinsics, pose, previous);
    const cv::Point2f prev =
        mm.previous_pixel(mm.r0 + static_cast<float>(x) * mm.rx + static_cast<float>(y) * mm.ry, z);
    return {x + 0.5f - prev.x, y + 0.5f - prev.y};
}

void apply_sensor_effects(RenderedFrame& frame, const CameraIntrinsics& intrinsics, const CameraPose& pose,
                          const CameraPose* previous, const SensorEffects& e, std::uint64_t noise_seed) {
    cv::Mat& image = frame.image;
    const int W = image.cols, H = image.rows;
    if (previous && e.motion_blur > 0.0)
        motion_blur(image, frame.depth, MotionModel(intrinsics, pose, *previous),
                    static_cast<float>(e.motion_blur));

    cv::RNG rng(splitmix64(noise_seed ^ 0x5851f42d4c957f2dull));
    const float gain =
        e.exposure_jitter > 0.0 ? static_cast<float>(1.0 + e.exposure_jitter * rng.uniform(-1.0, 1.0)) : 1.0f;
    const float vignetting = static_cast<float>(std::clamp(e.vignetting, 0.0, 1.0));
    const float sigma = static_cast<float>(std::max(0.0, e.noise_sigma));
    if (gain != 1.0f || vignetting > 0.0f || sigma > 0.0f) {
        cv::Mat noise;
        if (sigma > 0.0f) {
            noise.create(H, W * 3, CV_32F);
            rng.fill(noise, cv::RNG::NORMAL, 0.0, sigma);
        }
        // Vignetting: gain falls off with the squared distance from the centre, by `vignetting` at the
        // corners.
        const float inv_r2 = 1.0f / (0.25f * (static_cast<float>(W) * W + static_cast<float>(H) * H));
        for (int y = 0; y < H; ++y) {
            std::uint8_t* row = image.ptr<std::uint8_t>(y);
            const float* nrow = sigma > 0.0f ? noise.ptr<float>(y) : nullptr;
            const float dy = y + 0.5f - 0.5f * H;
            for (int x = 0; x < W; ++x) {
                const float dx = x + 0.5f - 0.5f * W;
                const float gx = gain * (1.0f - vignetting * (dx * dx + dy * dy) * inv_r2);
                for (int c = 0; c < 3; ++c) {
                    float v = row[3 * x + c] * gx + 0.5f;
                    if (nrow) v += nrow[3 * x + c];
                    row[3 * x + c] = static_cast<std::uint8_t>(v <= 0.0f ? 0.0f : (v >= 255.0f ? 255.0f : v));
                }
            }
        }
    }
    if (e.jpeg_quality > 0) {
        std::vector<std::uint8_t> buffer;
        const std::vector<int> params{cv::IMWRITE_JPEG_QUALITY, std::clamp(e.jpeg_quality, 1, 100)};
        if (cv::imencode(".jpg", image, buffer, params)) {
            cv::Mat decoded = cv::imdecode(buffer, cv::IMREAD_COLOR);
            if (!decoded.empty()) image = decoded;
        }
    }
}

}  // namespace ers::sim::detail
