#pragma once
// Surface textures of the simulated world (issue 2 "Textures"): procedural bricks, tiles, wood, carpet,
// concrete, painted plaster and noise, or an image file, each precomputed once as a seamless tile of
// kSize x kSize texels covering Material::scale_m square metres, with a mip pyramid, so that texturing a
// pixel is one lookup at the level matching the pixel's footprint on the surface (no shimmering far away).
//   auto tile = detail::texture_for(material);            // cached, process-wide
//   std::uint32_t bgr = tile->sample(u_m, v_m, footprint_m);   // packed B | G << 8 | R << 16

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "sim/scene.hpp"

namespace ers::sim::detail {

class TextureTile {
  public:
    static constexpr int kSize = 128;  // texels along each side of level 0

    /// Builds the tile of `m`. Image textures that fail to load fall back to the flat colour (loaded()
    /// false).
    explicit TextureTile(const Material& m);

    /// Colour at surface coordinates (u, v) in metres; `footprint_m` is the size of one image pixel on the
    /// surface (metres), choosing the mip level. Tiles repeat every scale_m metres.
    /// The colour is packed 8-bit B | G << 8 | R << 16.
    std::uint32_t sample(float u_m, float v_m, float footprint_m) const {
        const float texels = footprint_m * texels_per_m_;
        int level = 0;
        if (texels > 1.0f) {
            std::uint32_t bits;
            std::memcpy(&bits, &texels, sizeof bits);
            level = std::min(levels_ - 1, static_cast<int>((bits >> 23) & 0xffu) - 126);  // floor(log2) + 1
        }
        const int size = kSize >> level;
        const float k = texels_per_m_ / static_cast<float>(1 << level);
        const float fu = u_m * k, fv = v_m * k;
        int iu = static_cast<int>(fu), iv = static_cast<int>(fv);
        iu -= fu < static_cast<float>(iu);
        iv -= fv < static_cast<float>(iv);
        return texels_[offsets_[level] + (iv & (size - 1)) * size + (iu & (size - 1))];
    }

    /// Mean colour (the coarsest level), packed like sample().
    std::uint32_t mean() const { return texels_.back(); }
    /// False when an image texture could not be read (the tile is then the flat colour).
    bool loaded() const { return loaded_; }

  private:
    std::vector<std::uint32_t> texels_;  // all levels, level 0 first, packed 8-bit BGR
    int offsets_[16] = {};
    int levels_ = 1;
    float texels_per_m_ = 1.0f;
    bool loaded_ = true;
};

/// The tile for a material, built on first use and cached process-wide by the material's content
/// (thread-safe; the cache is bounded).
std::shared_ptr<const TextureTile> texture_for(const Material& m);

/// Level-0 texels of a material's tile as a BGR 8-bit image (for docs and tests).
cv::Mat texture_preview(const Material& m);

}  // namespace ers::sim::detail
