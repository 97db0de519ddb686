#include "sim/shadow.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace ers::sim::detail {

ShadowCaster::ShadowCaster(const Geometry& g, const Vec3& light_direction) : g_(g) {
    to_light_ = -light_direction.normalized();
    e1_ = to_light_.unitOrthogonal();
    e2_ = to_light_.cross(e1_);
    const int n = static_cast<int>(g.prims.size());
    rects_.resize(n);
    slabs_.resize(n);
    for (int i = 0; i < n; ++i)
        for (int k = 0; k < g.prims[i].face_count; ++k) {
            const float den = g.prims[i].faces[k].normal.dot(to_light_);
            slabs_[i].sign[k] = den > 0.0f ? 1 : (den < 0.0f ? -1 : 0);
            slabs_[i].inv_den[k] = den != 0.0f ? 1.0f / den : 0.0f;
        }
    float lo1 = 1e30f, hi1 = -1e30f, lo2 = 1e30f, hi2 = -1e30f;
    for (int i = 0; i < n; ++i) {
        Rect r{1e30f, -1e30f, 1e30f, -1e30f};
        for (const Vec3& c : g.prims[i].corners) {
            const float a = c.dot(e1_), b = c.dot(e2_);
            r.lo1 = std::min(r.lo1, a), r.hi1 = std::max(r.hi1, a);
            r.lo2 = std::min(r.lo2, b), r.hi2 = std::max(r.hi2, b);
        }
        rects_[i] = r;
        lo1 = std::min(lo1, r.lo1), hi1 = std::max(hi1, r.hi1);
        lo2 = std::min(lo2, r.lo2), hi2 = std::max(hi2, r.hi2);
    }
    cell_start_.assign(kCells * kCells + 1, 0);
    if (n == 0) return;
    min1_ = lo1, min2_ = lo2;
    inv_cell1_ = kCells / std::max(1e-6f, hi1 - lo1) * 0.9999f;
    inv_cell2_ = kCells / std::max(1e-6f, hi2 - lo2) * 0.9999f;
    auto cell_range = [&](const Rect& r, int& x0, int& x1, int& y0, int& y1) {
        x0 = std::clamp(static_cast<int>((r.lo1 - min1_) * inv_cell1_), 0, kCells - 1);
        x1 = std::clamp(static_cast<int>((r.hi1 - min1_) * inv_cell1_), 0, kCells - 1);
        y0 = std::clamp(static_cast<int>((r.lo2 - min2_) * inv_cell2_), 0, kCells - 1);
        y1 = std::clamp(static_cast<int>((r.hi2 - min2_) * inv_cell2_), 0, kCells - 1);
    };
    std::vector<int> counts(kCells * kCells, 0);
    for (int i = 0; i < n; ++i) {
        int x0, x1, y0, y1;
        cell_range(rects_[i], x0, x1, y0, y1);
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) ++counts[y * kCells + x];
    }
    for (int c = 0; c < kCells * kCells; ++c) cell_start_[c + 1] = cell_start_[c] + counts[c];
    cell_prims_.resize(cell_start_.back());
    std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (int i = 0; i < n; ++i) {
        int x0, x1, y0, y1;
        cell_range(rects_[i], x0, x1, y0, y1);
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) cell_prims_[fill[y * kCells + x]++] = i;
    }
}

bool ShadowCaster::blocks(int i, const Vec3& x) const {
    const Primitive& p = g_.prims[i];
    if (p.kind != PrimKind::Convex) {
        Hit h;
        return intersect(p, x, to_light_, 1e4f, h);
    }
    // Slab test along the fixed light direction: the reciprocals are per primitive, no division here.
    const Slab& s = slabs_[i];
    float t_near = 0.0f, t_far = 1e30f;
    for (int k = 0; k < p.face_count; ++k) {
        const float num = p.faces[k].offset - p.faces[k].normal.dot(x);
        if (s.sign[k] > 0) {
            t_far = std::min(t_far, num * s.inv_den[k]);
        } else if (s.sign[k] < 0) {
            t_near = std::max(t_near, num * s.inv_den[k]);
        } else if (num < 0.0f) {
            return false;
        }
        if (t_near >= t_far) return false;
    }
    return true;
}

bool ShadowCaster::occluded(const Vec3& x, int* hint) const {
    if (g_.prims.empty()) return false;
    const float a = x.dot(e1_), b = x.dot(e2_);
    if (hint && *hint >= 0) {
        const Rect& r = rects_[*hint];
        if (a >= r.lo1 && a <= r.hi1 && b >= r.lo2 && b <= r.hi2 && blocks(*hint, x)) return true;
    }
    const int cx = static_cast<int>((a - min1_) * inv_cell1_),
              cy = static_cast<int>((b - min2_) * inv_cell2_);
    if (a < min1_ || b < min2_ || cx >= kCells || cy >= kCells) return false;
    const int cell = cy * kCells + cx;
    for (int k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
        const int i = cell_prims_[k];
        const Rect& r = rects_[i];
        if (a < r.lo1 || a > r.hi1 || b < r.lo2 || b > r.hi2) continue;
        if ((!hint || i != *hint) && blocks(i, x)) {
            if (hint) *hint = i;
            return true;
        }
    }
    return false;
}

}  // namespace ers::sim::detail
