#include "sim/materials.hpp"

#include <algorithm>
#include <cmath>

namespace ers::sim {

namespace {
// Palettes as RGB in [0, 1] (converted to BGR below): what such surfaces look like indoors.
const std::vector<cv::Vec3f> kBrick{{0.55f, 0.25f, 0.18f}, {0.62f, 0.34f, 0.24f}, {0.45f, 0.22f, 0.17f},
                                    {0.70f, 0.55f, 0.42f}, {0.50f, 0.48f, 0.45f}, {0.75f, 0.65f, 0.50f}};
const std::vector<cv::Vec3f> kPaint{{0.92f, 0.90f, 0.85f}, {0.85f, 0.82f, 0.70f}, {0.70f, 0.78f, 0.85f},
                                    {0.80f, 0.88f, 0.78f}, {0.95f, 0.85f, 0.75f}, {0.60f, 0.62f, 0.65f},
                                    {0.88f, 0.70f, 0.60f}, {0.55f, 0.65f, 0.55f}, {0.95f, 0.95f, 0.92f}};
const std::vector<cv::Vec3f> kConcrete{
    {0.55f, 0.55f, 0.53f}, {0.65f, 0.63f, 0.60f}, {0.45f, 0.46f, 0.47f}, {0.72f, 0.70f, 0.66f}};
const std::vector<cv::Vec3f> kWood{{0.55f, 0.38f, 0.22f},
                                   {0.72f, 0.55f, 0.35f},
                                   {0.40f, 0.26f, 0.16f},
                                   {0.82f, 0.68f, 0.48f},
                                   {0.60f, 0.45f, 0.30f}};
const std::vector<cv::Vec3f> kCarpet{{0.35f, 0.30f, 0.45f}, {0.55f, 0.20f, 0.20f}, {0.30f, 0.40f, 0.30f},
                                     {0.45f, 0.45f, 0.50f}, {0.65f, 0.55f, 0.45f}, {0.25f, 0.30f, 0.45f}};
const std::vector<cv::Vec3f> kTile{{0.90f, 0.90f, 0.88f}, {0.75f, 0.72f, 0.65f}, {0.55f, 0.55f, 0.58f},
                                   {0.85f, 0.80f, 0.70f}, {0.40f, 0.42f, 0.45f}, {0.65f, 0.50f, 0.40f}};
const std::vector<cv::Vec3f> kBright{{0.85f, 0.15f, 0.15f}, {0.15f, 0.35f, 0.80f}, {0.95f, 0.80f, 0.10f},
                                     {0.20f, 0.65f, 0.25f}, {0.95f, 0.50f, 0.10f}, {0.60f, 0.20f, 0.65f},
                                     {0.15f, 0.15f, 0.18f}, {0.90f, 0.90f, 0.90f}};
const std::vector<cv::Vec3f> kSkin{
    {0.95f, 0.80f, 0.68f}, {0.80f, 0.60f, 0.45f}, {0.55f, 0.38f, 0.26f}, {0.35f, 0.24f, 0.17f}};

cv::Vec3f bgr(const cv::Vec3f& rgb) {
    return {rgb[2], rgb[1], rgb[0]};
}

cv::Vec3f jitter(Rng& rng, const cv::Vec3f& rgb, double amount) {
    const float bright = static_cast<float>(rng.uniform(1.0 - amount, 1.0 + amount));
    cv::Vec3f c;
    for (int i = 0; i < 3; ++i)
        c[i] =
            std::clamp(rgb[i] * bright + static_cast<float>(rng.uniform(-amount, amount) * 0.3), 0.02f, 1.0f);
    return c;
}

Material make(Rng& rng, TextureKind kind, const std::vector<cv::Vec3f>& palette, double scale_lo,
              double scale_hi, double contrast_lo, double contrast_hi) {
    Material m;
    m.texture = kind;
    const cv::Vec3f base = jitter(rng, rng.pick(palette), 0.15);
    m.colour = bgr(base);
    // The second colour: mortar / grout lighter or darker, grain darker, noise a shade off.
    cv::Vec3f second;
    switch (kind) {
        case TextureKind::Bricks:
            second = jitter(
                rng, rng.chance(0.7) ? cv::Vec3f{0.75f, 0.73f, 0.68f} : cv::Vec3f{0.3f, 0.3f, 0.3f}, 0.1);
            break;
        case TextureKind::Tiles:
            second = jitter(rng, rng.chance(0.5) ? base * 0.6f : cv::Vec3f{0.85f, 0.85f, 0.82f}, 0.1);
            break;
        default:
            second = jitter(rng, base * static_cast<float>(rng.uniform(0.5, 0.85)), 0.1);
    }
    m.second_colour = bgr(second);
    m.scale_m = static_cast<float>(rng.uniform(scale_lo, scale_hi));
    m.contrast = static_cast<float>(rng.uniform(contrast_lo, contrast_hi));
    m.seed = static_cast<std::uint32_t>(rng.next());
    return m;
}

Material wall_like(Rng& rng) {
    switch (rng.integer(0, 6)) {
        case 0:
        case 1:
            return make(rng, TextureKind::Bricks, kBrick, 0.18, 0.35, 0.4, 0.9);
        case 2:
            return make(rng, TextureKind::Plaster, kPaint, 0.2, 0.8, 0.1, 0.5);
        case 3:
            return make(rng, TextureKind::Concrete, kConcrete, 0.2, 0.8, 0.2, 0.7);
        case 4:
            return make(rng, TextureKind::Wood, kWood, 0.1, 0.3, 0.3, 0.8);
        case 5:
            return make(rng, TextureKind::Tiles, kTile, 0.1, 0.3, 0.3, 0.7);
        default:
            return make(rng, TextureKind::Noise, kPaint, 0.05, 0.4, 0.2, 0.6);
    }
}

Material floor_like(Rng& rng) {
    switch (rng.integer(0, 5)) {
        case 0:
            return make(rng, TextureKind::Tiles, kTile, 0.2, 0.5, 0.2, 0.6);
        case 1:
            return make(rng, TextureKind::Wood, kWood, 0.15, 0.4, 0.3, 0.7);
        case 2:
            return make(rng, TextureKind::Carpet, kCarpet, 0.05, 0.3, 0.2, 0.6);
        case 3:
            return make(rng, TextureKind::Concrete, kConcrete, 0.3, 1.0, 0.2, 0.6);
        case 4:
            return make(rng, TextureKind::Noise, kConcrete, 0.05, 0.3, 0.2, 0.5);
        default:
            return make(rng, TextureKind::Plaster, kTile, 0.3, 1.0, 0.1, 0.4);
    }
}
}  // namespace

Material random_material(Rng& rng, SurfaceUse use) {
    switch (use) {
        case SurfaceUse::Floor:
            return floor_like(rng);
        case SurfaceUse::Wall:
            return wall_like(rng);
        case SurfaceUse::StairsTread:
            return rng.chance(0.5) ? floor_like(rng)
                                   : make(rng, TextureKind::Wood, kWood, 0.1, 0.3, 0.3, 0.8);
        case SurfaceUse::StairsRiser:
        case SurfaceUse::Slope:
            return rng.chance(0.6) ? wall_like(rng) : floor_like(rng);
        case SurfaceUse::Box:
            return rng.chance(0.5) ? make(rng, TextureKind::Flat, kBright, 0.2, 0.4, 0.0, 0.2)
                                   : make(rng, TextureKind::Wood, kWood, 0.05, 0.2, 0.3, 0.7);
        case SurfaceUse::Clothes:
            return make(rng, rng.chance(0.7) ? TextureKind::Flat : TextureKind::Noise, kBright, 0.05, 0.2,
                        0.0, 0.4);
        case SurfaceUse::Skin:
            return make(rng, TextureKind::Flat, kSkin, 0.1, 0.2, 0.0, 0.1);
        case SurfaceUse::Ball:
            return make(rng, TextureKind::Flat, kBright, 0.1, 0.2, 0.0, 0.2);
    }
    return {};
}

Material lined_material(Rng& rng) {
    return rng.chance(0.5) ? make(rng, TextureKind::Wood, kWood, 0.1, 0.4, 0.3, 0.8)
                           : make(rng, TextureKind::Bricks, kBrick, 0.18, 0.35, 0.4, 0.9);
}

bool line_slopes(Scene& scene, Rng& rng, double share) {
    if (share <= 0 || !rng.chance(share)) return false;
    for (Slope& sl : scene.slopes) sl.material = lined_material(rng);
    return true;
}

Light random_light(Rng& rng, double shadow_probability) {
    Light l;
    // Mostly from behind the camera (x < 0 side), so surfaces facing the robot are usually lit.
    const double azimuth = rng.chance(0.8) ? M_PI + rng.uniform(-1.75, 1.75) : rng.uniform(-M_PI, M_PI);
    const double elevation = rng.uniform(25.0, 80.0) * M_PI / 180.0;
    l.direction = {-std::cos(elevation) * std::cos(azimuth), -std::cos(elevation) * std::sin(azimuth),
                   -std::sin(elevation)};
    l.directional = rng.uniform(0.35, 0.95);
    l.ambient = rng.uniform(0.25, 0.6);
    l.shadows = rng.chance(shadow_probability);
    return l;
}

cv::Vec3f random_sky(Rng& rng) {
    return bgr(jitter(rng, rng.pick(kPaint), 0.2));
}

}  // namespace ers::sim
