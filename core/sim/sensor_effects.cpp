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
    thread_local cv::Mat src;
    image.copyTo(src);
    const std::uint8_t* base = src.ptr<std::uint8_t>(0);
    const std::size_t stride = src.step[0];
    constexpr int kMaxSamples = 10;
    for (int y = 0; y < H; ++y) {
        const float* drow = depth.ptr<float>(y);
        std::uint8_t* out = image.ptr<std::uint8_t>(y);
        Eigen::Vector3f ray = mm.r0 + static_cast<float>(y) * mm.ry;
        for (int x = 0; x < W; ++x, ray += mm.rx) {
            const cv::Point2f prev = mm.previous_pixel(ray, drow[x]);
            // Blur from where the point was (one exposure ago) to where it is now.
            float dx = (prev.x - (x + 0.5f)) * strength, dy = (prev.y - (y + 0.5f)) * strength;
            const float len2 = dx * dx + dy * dy;
            if (!(len2 >= 0.5625f)) continue;  // under 0.75 px
            const float len = std::sqrt(len2);
            if (len > 40.0f) dx *= 40.0f / len, dy *= 40.0f / len;
            const int n = std::min(kMaxSamples, static_cast<int>(len) + 2);
            // Fixed-point walk along the segment (16.16), clamped to the image once at its ends.
            const float ex = std::clamp(x + 0.5f + dx, 0.0f, W - 0.001f),
                        ey = std::clamp(y + 0.5f + dy, 0.0f, H - 0.001f);
            const float sx0 = x + 0.5f, sy0 = y + 0.5f;
            int px = static_cast<int>(sx0 * 65536.0f), py = static_cast<int>(sy0 * 65536.0f);
            const int step_x = static_cast<int>((ex - sx0) * 65536.0f / (n - 1));
            const int step_y = static_cast<int>((ey - sy0) * 65536.0f / (n - 1));
            int sum0 = 0, sum1 = 0, sum2 = 0;
            for (int s = 0; s < n; ++s, px += step_x, py += step_y) {
                const std::uint8_t* c = base + static_cast<std::size_t>(py >> 16) * stride + 3 * (px >> 16);
                sum0 += c[0], sum1 += c[1], sum2 += c[2];
            }
            const int half = n / 2;
            out[3 * x] = static_cast<std::uint8_t>((sum0 + half) / n);
            out[3 * x + 1] = static_cast<std::uint8_t>((sum1 + half) / n);
            out[3 * x + 2] = static_cast<std::uint8_t>((sum2 + half) / n);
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
        // Gaussian noise approximated by the sum of four uniform bytes (Irwin-Hall: a normal's spread,
        // tails cut at 3.5 sigma); one 64-bit xorshift* word gives two samples. Each row's stream is seeded
        // from (seed, row), so any row is reproducible on its own.
        const std::uint64_t noise_stream = splitmix64(noise_seed + 0x632be59bd9b4e019ull);
        const float noise_scale = sigma / std::sqrt(4.0f * (256.0f * 256.0f - 1.0f) / 12.0f);
        // Vignetting: gain falls off with the squared distance from the centre, by `vignetting` at the
        // corners.
        const float inv_r2 = 1.0f / (0.25f * (static_cast<float>(W) * W + static_cast<float>(H) * H));
        thread_local std::vector<float> gains;
        gains.resize(static_cast<std::size_t>(3 * W + 1));
        for (int y = 0; y < H; ++y) {
            std::uint8_t* row = image.ptr<std::uint8_t>(y);
            const float dy = y + 0.5f - 0.5f * H;
            for (int x = 0; x < W; ++x) {
                const float dx = x + 0.5f - 0.5f * W;
                gains[3 * x] = gains[3 * x + 1] = gains[3 * x + 2] =
                    gain * (1.0f - vignetting * (dx * dx + dy * dy) * inv_r2);
            }
            std::uint64_t state = splitmix64(noise_stream + static_cast<std::uint64_t>(y)) | 1u;
            for (int i = 0; i < 3 * W; i += 2) {
                float noise[2] = {0.0f, 0.0f};
                if (sigma > 0.0f) {
                    state ^= state >> 12, state ^= state << 25, state ^= state >> 27;
                    const std::uint64_t r = state * 0x2545f4914f6cdd1dull;
                    const std::uint64_t lanes =
                        (r & 0x00ff00ff00ff00ffull) + ((r >> 8) & 0x00ff00ff00ff00ffull);
                    const int a = static_cast<int>((lanes & 0xffff) + ((lanes >> 16) & 0xffff));
                    const int b = static_cast<int>(((lanes >> 32) & 0xffff) + (lanes >> 48));
                    noise[0] = static_cast<float>(a - 510) * noise_scale;
                    noise[1] = static_cast<float>(b - 510) * noise_scale;
                }
                for (int c = 0; c < 2 && i + c < 3 * W; ++c) {
                    const float v = row[i + c] * gains[i + c] + 0.5f + noise[c];
                    row[i + c] = static_cast<std::uint8_t>(v <= 0.0f ? 0.0f : (v >= 255.0f ? 255.0f : v));
                }
            }
        }
    }
    if (e.jpeg_quality > 0) {
        thread_local std::vector<std::uint8_t> buffer;
        const std::vector<int> params{cv::IMWRITE_JPEG_QUALITY, std::clamp(e.jpeg_quality, 1, 100)};
        if (cv::imencode(".jpg", image, buffer, params)) {
            cv::Mat decoded = cv::imdecode(buffer, cv::IMREAD_COLOR);
            if (!decoded.empty()) image = decoded;
        }
    }
}

}  // namespace ers::sim::detail
