#include "sim/texture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "common/resources.hpp"

namespace ers::sim::detail {
namespace {

constexpr int N = TextureTile::kSize;

std::uint32_t hash3(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
    std::uint32_t h = x * 0x8da6b343u ^ y * 0xd8163841u ^ z * 0xcb1ab31fu;
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    return h;
}

float unit(std::uint32_t h) {
    return static_cast<float>(h >> 8) * (1.0f / 16777216.0f);
}

/// Value noise with `cells` lattice cells across the tile, periodic over the tile. x, y in texels. [0, 1).
float value_noise(float x, float y, int cells, std::uint32_t seed) {
    const float s = static_cast<float>(cells) / N;
    const float fx = x * s, fy = y * s;
    const int ix = static_cast<int>(std::floor(fx)), iy = static_cast<int>(std::floor(fy));
    float tx = fx - ix, ty = fy - iy;
    tx = tx * tx * (3 - 2 * tx);
    ty = ty * ty * (3 - 2 * ty);
    auto at = [&](int i, int j) {
        return unit(hash3(static_cast<std::uint32_t>((i % cells + cells) % cells),
                          static_cast<std::uint32_t>((j % cells + cells) % cells), seed));
    };
    const float a = at(ix, iy), b = at(ix + 1, iy), c = at(ix, iy + 1), d = at(ix + 1, iy + 1);
    return (a + (b - a) * tx) * (1 - ty) + (c + (d - c) * tx) * ty;
}

/// Fractal sum of periodic noise from `cells` upwards, `octaves` octaves; about [0, 1].
float fbm(float x, float y, int cells, int octaves, std::uint32_t seed) {
    float sum = 0, amp = 0.5f, norm = 0;
    for (int o = 0; o < octaves && cells <= N; ++o, cells *= 2, amp *= 0.5f) {
        sum += amp * value_noise(x, y, cells, seed + 977u * o);
        norm += amp;
    }
    return sum / norm;
}

cv::Vec3f mix(const cv::Vec3f& a, const cv::Vec3f& b, float w) {
    return a + (b - a) * w;
}

/// Full-contrast procedural texel at (x, y) texels of the tile.
cv::Vec3f procedural(const Material& m, float x, float y) {
    const std::uint32_t seed = m.seed * 2654435761u + static_cast<std::uint32_t>(m.texture) * 40503u;
    const cv::Vec3f& c1 = m.colour;
    const cv::Vec3f& c2 = m.second_colour;
    switch (m.texture) {
        case TextureKind::Bricks: {
            // 4 courses of 2 bricks per tile, alternate courses offset by half a brick.
            const float course_h = N / 4.0f, brick_w = N / 2.0f, mortar = N * 0.022f;
            const int row = static_cast<int>(y / course_h);
            const float xs = x + (row % 2) * brick_w * 0.5f;
            const int col = static_cast<int>(xs / brick_w);
            const float bx = std::fmod(xs, brick_w), by = y - row * course_h;
            if (bx < mortar || by < mortar) return mix(c2, c2 * 0.8f, fbm(x, y, 32, 2, seed + 5));
            const float brick_var = unit(hash3(static_cast<std::uint32_t>(col % 2), row, seed)) - 0.5f;
            const float grain = fbm(x, y, 16, 4, seed + 1) - 0.5f;
            return c1 * (1.0f + 0.35f * brick_var + 0.5f * grain);
        }
        case TextureKind::Tiles: {
            // 2 x 2 square tiles with grout lines, each tile a slightly different shade.
            const float tile = N / 2.0f, grout = N * 0.025f;
            const int tx = static_cast<int>(x / tile), ty = static_cast<int>(y / tile);
            const float lx = x - tx * tile, ly = y - ty * tile;
            if (lx < grout || ly < grout) return c2;
            const float var = unit(hash3(tx, ty, seed)) - 0.5f;
            return c1 * (1.0f + 0.15f * var + 0.15f * (fbm(x, y, 8, 3, seed + 2) - 0.5f));
        }
        case TextureKind::Wood: {
            // 4 planks along u, grain rings distorted by noise, seams between planks.
            const float plank = N / 4.0f;
            const int p = static_cast<int>(y / plank);
            const float ly = y - p * plank;
            if (ly < N * 0.012f) return c2 * 0.7f;
            const float warp = fbm(x, y, 4, 3, seed + static_cast<std::uint32_t>(p)) * 6.0f;
            const float rings = 0.5f + 0.5f * std::sin((ly * 0.35f + warp) * 2.0f);
            const float shade = 1.0f + 0.25f * (unit(hash3(p, 0, seed)) - 0.5f);
            return mix(c1, c2, rings * 0.8f) * shade;
        }
        case TextureKind::Carpet: {
            const float fine = value_noise(x, y, 64, seed) * 0.6f + value_noise(x, y, 128, seed + 1) * 0.4f;
            const float blotch = fbm(x, y, 4, 2, seed + 3);
            return mix(c1, c2, std::clamp(0.7f * fine + 0.6f * (blotch - 0.5f), 0.0f, 1.0f));
        }
        case TextureKind::Concrete: {
            const float n = fbm(x, y, 8, 5, seed);
            const float speck = unit(hash3(static_cast<int>(x), static_cast<int>(y), seed + 9));
            cv::Vec3f c = mix(c1, c2, std::clamp((n - 0.5f) * 2.0f + 0.5f, 0.0f, 1.0f));
            if (speck > 0.97f) c *= 0.7f;
            return c;
        }
        case TextureKind::Plaster: {
            const float n = fbm(x, y, 4, 3, seed);
            const float strokes = value_noise(x * 0.25f, y, 16, seed + 4);
            return c1 * (1.0f + 0.18f * (n - 0.5f) + 0.06f * (strokes - 0.5f)) + (c2 - c1) * 0.1f * n;
        }
        case TextureKind::Noise:
            return mix(c1, c2, fbm(x, y, 4, 5, seed));
        case TextureKind::Flat:
        case TextureKind::Image:
            return c1;
    }
    return c1;
}

std::mutex g_image_mutex;
std::map<std::string, cv::Mat> g_images;  // path -> kSize x kSize CV_32FC3 (empty: failed to load)

cv::Mat load_image_tile(const std::string& path) {
    std::lock_guard<std::mutex> lock(g_image_mutex);
    auto it = g_images.find(path);
    if (it != g_images.end()) return it->second;
    cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
    if (img.empty()) img = cv::imread(ers::resource_path(path), cv::IMREAD_COLOR);
    cv::Mat tile;
    if (!img.empty()) {
        cv::resize(img, tile, cv::Size(N, N), 0, 0, cv::INTER_AREA);
        tile.convertTo(tile, CV_32FC3, 1.0 / 255.0);
    }
    g_images[path] = tile;
    return tile;
}

std::string key_of(const Material& m) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "%d|%.4f,%.4f,%.4f|%.4f,%.4f,%.4f|%.5f|%.4f|%u|",
                  static_cast<int>(m.texture), m.colour[0], m.colour[1], m.colour[2], m.second_colour[0],
                  m.second_colour[1], m.second_colour[2], m.scale_m, m.contrast, m.seed);
    return std::string(buf) + (m.texture == TextureKind::Image ? m.image_path : std::string());
}

}  // namespace

TextureTile::TextureTile(const Material& m) {
    const float scale = m.scale_m > 1e-4f ? m.scale_m : 0.25f;
    texels_per_m_ = N / scale;
    cv::Mat level0(N, N, CV_32FC3);
    const float contrast = std::clamp(m.contrast, 0.0f, 1.0f);
    cv::Mat image;
    if (m.texture == TextureKind::Image) {
        image = load_image_tile(m.image_path);
        loaded_ = !image.empty();
    }
    for (int y = 0; y < N; ++y) {
        for (int x = 0; x < N; ++x) {
            cv::Vec3f full;
            if (m.texture == TextureKind::Image)
                full = image.empty() ? m.colour : image.at<cv::Vec3f>(N - 1 - y, x);
            else
                full = procedural(m, x + 0.5f, y + 0.5f);
            cv::Vec3f c = m.texture == TextureKind::Image ? full : m.colour + (full - m.colour) * contrast;
            for (int k = 0; k < 3; ++k) c[k] = std::clamp(c[k], 0.0f, 1.0f);
            level0.at<cv::Vec3f>(y, x) = c;
        }
    }
    // Mip pyramid by 2x2 box filtering (exact for a periodic tile).
    levels_ = 0;
    for (int size = N; size >= 1; size /= 2) ++levels_;
    texels_.reserve(static_cast<std::size_t>(N * N * 4 / 3 + 4));
    cv::Mat cur = level0;
    for (int l = 0; l < levels_; ++l) {
        offsets_[l] = static_cast<int>(texels_.size());
        for (int y = 0; y < cur.rows; ++y)
            for (int x = 0; x < cur.cols; ++x) {
                const cv::Vec3f& c = cur.at<cv::Vec3f>(y, x);
                auto byte = [](float f) {
                    return static_cast<std::uint32_t>(std::clamp(f * 255.0f + 0.5f, 0.0f, 255.0f));
                };
                texels_.push_back(byte(c[0]) | byte(c[1]) << 8 | byte(c[2]) << 16);
            }
        if (cur.rows > 1) {
            cv::Mat next(cur.rows / 2, cur.cols / 2, CV_32FC3);
            for (int y = 0; y < next.rows; ++y)
                for (int x = 0; x < next.cols; ++x)
                    next.at<cv::Vec3f>(y, x) =
                        0.25f *
                        (cur.at<cv::Vec3f>(2 * y, 2 * x) + cur.at<cv::Vec3f>(2 * y, 2 * x + 1) +
                         cur.at<cv::Vec3f>(2 * y + 1, 2 * x) + cur.at<cv::Vec3f>(2 * y + 1, 2 * x + 1));
            cur = next;
        }
    }
}

std::shared_ptr<const TextureTile> texture_for(const Material& m) {
    static std::mutex mutex;
    static std::map<std::string, std::shared_ptr<const TextureTile>> cache;
    const std::string key = key_of(m);
    {
        std::lock_guard<std::mutex> lock(mutex);
        auto it = cache.find(key);
        if (it != cache.end()) return it->second;
    }
    auto tile = std::make_shared<const TextureTile>(m);  // built outside the lock
    std::lock_guard<std::mutex> lock(mutex);
    if (cache.size() >= 512) cache.clear();  // bounded: datasets draw many random materials
    cache.emplace(key, tile);
    return tile;
}

cv::Mat texture_preview(const Material& m) {
    const TextureTile tile(m);
    const float step = (m.scale_m > 1e-4f ? m.scale_m : 0.25f) / TextureTile::kSize;
    cv::Mat out(TextureTile::kSize, TextureTile::kSize, CV_8UC3);
    for (int y = 0; y < out.rows; ++y)
        for (int x = 0; x < out.cols; ++x) {
            const std::uint32_t c = tile.sample((x + 0.5f) * step, (out.rows - 1 - y + 0.5f) * step, 0.0f);
            out.at<cv::Vec3b>(y, x) = cv::Vec3b(c & 0xff, (c >> 8) & 0xff, (c >> 16) & 0xff);
        }
    return out;
}

}  // namespace ers::sim::detail
