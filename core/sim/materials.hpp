#pragma once
// Random but plausible surface looks for the simulator's scenarios and data sets: brick walls, painted
// plaster, concrete, wood, carpet, tiles, with colours drawn from palettes of real indoor surfaces.
// The recogniser is judged on real photographs, so variety here matters (paper 3.2.1).
//   Material m = random_material(rng, SurfaceUse::Wall);

#include "sim/random.hpp"
#include "sim/scene.hpp"

namespace ers::sim {

/// Where a surface is used: each use has its own likely textures and colours.
enum class SurfaceUse { Floor, Wall, StairsTread, StairsRiser, Slope, Box, Clothes, Skin, Ball };

Material random_material(Rng& rng, SurfaceUse use);
/// A random light: sun direction from a wide range of elevations and azimuths, directional and ambient
/// strengths, shadows on with probability `shadow_probability`.
Light random_light(Rng& rng, double shadow_probability = 0.7);
/// A random backdrop colour (BGR, [0, 1]).
cv::Vec3f random_sky(Rng& rng);

}  // namespace ers::sim
