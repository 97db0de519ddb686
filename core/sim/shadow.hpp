#pragma once
// Hard shadows of the directional light (issue 2 "Light: ... optional hard shadows"): a shadow ray from a
// surface point towards the light, tested only against the primitives whose footprint in the light's view
// covers the point (a grid over the plane perpendicular to the light), so most floor pixels cost one lookup.
//   detail::ShadowCaster shadows(geometry, light_direction);
//   bool dark = shadows.occluded(point_world);

#include <array>
#include <vector>

#include "sim/raycast.hpp"

namespace ers::sim::detail {

class ShadowCaster {
  public:
    /// `light_direction`: the direction the light travels (world frame, any length). g must outlive this.
    ShadowCaster(const Geometry& g, const Vec3& light_direction);

    /// True when some primitive lies between world point x and the light. `hint` (optional, start at -1)
    /// remembers the last occluder and is tried first: neighbouring pixels usually share it.
    bool occluded(const Vec3& x, int* hint = nullptr) const;

  private:
    static constexpr int kCells = 64;
    const Geometry& g_;
    Vec3 to_light_, e1_, e2_;
    float min1_ = 0, min2_ = 0, inv_cell1_ = 0, inv_cell2_ = 0;
    struct Rect {
        float lo1, hi1, lo2, hi2;
    };
    std::vector<Rect> rects_;  // per primitive, light-view footprint
    struct Slab {
        std::array<float, 6> inv_den{};  // Convex: 1 / (normal_k . to_light)
        std::array<int, 6> sign{};
    };
    std::vector<Slab> slabs_;
    bool blocks(int prim, const Vec3& x) const;
    std::vector<int> cell_start_;  // kCells*kCells + 1 offsets into cell_prims_
    std::vector<int> cell_prims_;
};

}  // namespace ers::sim::detail
