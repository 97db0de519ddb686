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
/// Wood planks or bricks, half and half: the lined looks a flight's treads often have (training only:
/// `ers train --slope-lined` gives training ramps these, so stage 2 does not learn "lines = stairs").
Material lined_material(Rng& rng);
/// With probability `share` (one draw of `rng`; share <= 0 draws nothing), every slope of `scene` gets its
/// own lined_material. True when it did.
bool line_slopes(Scene& scene, Rng& rng, double share);
/// A random light: sun direction from a wide range of elevations and azimuths, directional and ambient
/// strengths, shadows on with probability `shadow_probability`.
Light random_light(Rng& rng, double shadow_probability = 0.7);
/// A random backdrop colour (BGR, [0, 1]).
cv::Vec3f random_sky(Rng& rng);

}  // namespace ers::sim
