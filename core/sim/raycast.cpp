#include "sim/raycast.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "sim/human_figure.hpp"
#include "sim/renderer.hpp"

namespace ers::sim::detail {
namespace {

/// Local axes of something standing on the floor turned by `yaw`: forward, left, up.
Eigen::Matrix3f yaw_axes(double yaw) {
    Eigen::Matrix3f axes;
    const float c = static_cast<float>(std::cos(yaw)), s = static_cast<float>(std::sin(yaw));
    axes << c, -s, 0, s, c, 0, 0, 0, 1;
    return axes;
}

Vec3 v3(const Eigen::Vector2d& xy, double z) {
    return {static_cast<float>(xy.x()), static_cast<float>(xy.y()), static_cast<float>(z)};
}

/// Texture axes for a face: vertical-ish faces get v = the face's most upward tangent, horizontal ones the
/// given horizontal axes.
void set_face_axes(Face& f, const Vec3& first_tangent, const Vec3& second_tangent) {
    if (std::abs(f.normal.z()) > 0.7f) {
        f.u_axis = first_tangent;
        f.v_axis = second_tangent;
    } else if (std::abs(first_tangent.z()) > std::abs(second_tangent.z())) {
        f.u_axis = second_tangent;
        f.v_axis = first_tangent.z() < 0 ? Vec3(-first_tangent) : first_tangent;
    } else {
        f.u_axis = first_tangent;
        f.v_axis = second_tangent.z() < 0 ? Vec3(-second_tangent) : second_tangent;
    }
}

void add_face(Primitive& p, const Vec3& normal, const Vec3& point, const Vec3& t1, const Vec3& t2,
              int material) {
    Face& f = p.faces[p.face_count++];
    f.normal = normal.normalized();
    f.offset = f.normal.dot(point);
    f.material = material;
    set_face_axes(f, t1, t2);
}

void box_corners(Primitive& p, const Vec3& centre, const Eigen::Matrix3f& axes, const Vec3& half) {
    for (int i = 0; i < 8; ++i) {
        const Vec3 s((i & 1) ? 1.f : -1.f, (i & 2) ? 1.f : -1.f, (i & 4) ? 1.f : -1.f);
        p.corners[i] = centre + axes * s.cwiseProduct(half);
    }
}

/// A ramp: foot line at `start`, incline rising along the heading by `angle` over `length`, flat top of
/// `top` (cross-section: a convex quadrilateral), `width` across.
Primitive make_ramp(const Slope& s, int material, std::uint16_t label) {
    Primitive p;
    p.kind = PrimKind::Convex;
    p.label = label;
    const Eigen::Matrix3f axes = yaw_axes(s.yaw);
    const Vec3 f = axes.col(0), l = axes.col(1), up = axes.col(2);
    const float angle = static_cast<float>(s.angle_deg * M_PI / 180.0);
    const float length = static_cast<float>(s.length_m), top = static_cast<float>(std::max(0.0, s.top_m));
    const float rise = length * std::tan(angle), hw = static_cast<float>(s.width_m / 2);
    const Vec3 foot = v3(s.start, 0.0);
    const Vec3 incline_up = (std::cos(angle) * f + std::sin(angle) * up).normalized();
    const Vec3 incline_normal = (-std::sin(angle) * f + std::cos(angle) * up).normalized();
    add_face(p, incline_normal, foot, l, incline_up, material);
    add_face(p, up, foot + rise * up, f, l, material);
    add_face(p, f, foot + (length + top) * f, l, up, material);
    add_face(p, l, foot + hw * l, f, up, material);
    add_face(p, -l, foot - hw * l, f, up, material);
    add_face(p, -up, foot, f, l, material);
    const Vec3 centre = foot + 0.5f * (length + top) * f + 0.5f * rise * up;
    box_corners(p, centre, axes, Vec3(0.5f * (length + top), hw, 0.5f * rise));
    return p;
}

int add_material(Geometry& g, const Material& m) {
    g.materials.push_back(m);
    return static_cast<int>(g.materials.size()) - 1;
}

}  // namespace

Primitive make_box(const Vec3& centre, const Eigen::Matrix3f& axes, const Vec3& half,
                   const std::array<int, 6>& materials, std::uint16_t label) {
    Primitive p;
    p.kind = PrimKind::Convex;
    p.label = label;
    for (int k = 0; k < 3; ++k) {
        const Vec3 n = axes.col(k);
        const Vec3 t1 = axes.col((k + 1) % 3), t2 = axes.col((k + 2) % 3);
        // Horizontal faces keep (local x, local y) as texture axes.
        const Vec3 h1 = k == 2 ? Vec3(axes.col(0)) : t1, h2 = k == 2 ? Vec3(axes.col(1)) : t2;
        add_face(p, n, centre + half[k] * n, h1, h2, materials[2 * k]);
        add_face(p, -n, centre - half[k] * n, h1, h2, materials[2 * k + 1]);
    }
    box_corners(p, centre, axes, half);
    return p;
}

Primitive make_sphere(const Vec3& centre, float radius, int material, std::uint16_t label) {
    Primitive p;
    p.kind = PrimKind::Sphere;
    p.label = label;
    p.a = centre;
    p.radius = radius;
    p.material = material;
    box_corners(p, centre, Eigen::Matrix3f::Identity(), Vec3(radius, radius, radius));
    return p;
}

Primitive make_capsule(const Vec3& a, const Vec3& b, float radius, int material, std::uint16_t label) {
    Primitive p;
    p.kind = PrimKind::Capsule;
    p.label = label;
    p.a = a;
    p.b = b;
    p.radius = radius;
    p.material = material;
    const Vec3 lo = a.cwiseMin(b) - Vec3::Constant(radius), hi = a.cwiseMax(b) + Vec3::Constant(radius);
    box_corners(p, 0.5f * (lo + hi), Eigen::Matrix3f::Identity(), 0.5f * (hi - lo));
    return p;
}

Geometry build_geometry(const Scene& scene, double t) {
    Geometry g;
    g.materials.reserve(8 + scene.walls.size() + 2 * scene.stairs.size() + scene.slopes.size() +
                        scene.boxes.size() + 3 * scene.movers.size());
    g.prims.reserve(scene.walls.size() + scene.slopes.size() + scene.boxes.size() + 10 * scene.movers.size() +
                    16 * scene.stairs.size());
    add_material(g, scene.floor);

    for (std::size_t i = 0; i < scene.walls.size(); ++i) {
        const Wall& w = scene.walls[i];
        const int m = add_material(g, w.material);
        const Eigen::Matrix3f axes = yaw_axes(w.yaw);
        const Vec3 half(static_cast<float>(w.thickness_m / 2), static_cast<float>(w.width_m / 2),
                        static_cast<float>(w.height_m / 2));
        g.prims.push_back(make_box(v3(w.centre, w.height_m / 2), axes, half, {m, m, m, m, m, m},
                                   static_cast<std::uint16_t>(label::kWallBase + i)));
    }
    for (std::size_t i = 0; i < scene.stairs.size(); ++i) {
        const Stairs& s = scene.stairs[i];
        const int tread = add_material(g, s.tread_material);
        const int riser = add_material(g, s.riser_material);
        const Eigen::Matrix3f axes = yaw_axes(s.yaw);
        const Vec3 f = axes.col(0);
        const auto lab = static_cast<std::uint16_t>(label::kStairsBase + i);
        for (int k = 0; k < std::max(0, s.steps); ++k) {
            const double from = k * s.tread_m;
            const double to = (k + 1) * s.tread_m + (k + 1 == s.steps ? std::max(0.0, s.landing_m) : 0.0);
            const double h = (k + 1) * s.riser_m;
            const Vec3 centre = v3(s.start, h / 2) + static_cast<float>((from + to) / 2) * f;
            const Vec3 half(static_cast<float>((to - from) / 2), static_cast<float>(s.width_m / 2),
                            static_cast<float>(h / 2));
            g.prims.push_back(make_box(centre, axes, half, {riser, riser, riser, riser, tread, riser}, lab));
        }
    }
    for (std::size_t i = 0; i < scene.slopes.size(); ++i) {
        const Slope& s = scene.slopes[i];
        if (s.angle_deg <= 0.0 || s.length_m <= 0.0) continue;
        g.prims.push_back(
            make_ramp(s, add_material(g, s.material), static_cast<std::uint16_t>(label::kSlopeBase + i)));
    }
    for (std::size_t i = 0; i < scene.boxes.size(); ++i) {
        const Box& b = scene.boxes[i];
        const int m = add_material(g, b.material);
        const Vec3 half = (b.size_m / 2).cast<float>();
        g.prims.push_back(make_box(v3(b.centre, b.size_m.z() / 2), yaw_axes(b.yaw), half, {m, m, m, m, m, m},
                                   static_cast<std::uint16_t>(label::kBoxBase + i)));
    }
    for (const Mover& m : scene.movers) add_mover(m, t, g);
    return g;
}

bool intersect(const Primitive& p, const Vec3& o, const Vec3& d, float t_max, Hit& hit) {
    switch (p.kind) {
        case PrimKind::Convex: {
            float num[6];
            for (int k = 0; k < p.face_count; ++k) num[k] = p.faces[k].offset - p.faces[k].normal.dot(o);
            return intersect_convex(p, num, d, t_max, hit);
        }
        case PrimKind::Sphere: {
            const Vec3 oc = o - p.a;
            const float a = d.squaredNorm(), b = d.dot(oc), c = oc.squaredNorm() - p.radius * p.radius;
            const float disc = b * b - a * c;
            if (disc < 0.0f || c < 0.0f) return false;
            const float t = (-b - std::sqrt(disc)) / a;
            if (t <= 0.0f || t >= t_max) return false;
            hit.t = t;
            hit.face = 0;
            return true;
        }
        case PrimKind::Capsule: {
            // Inigo Quilez's ray-capsule intersection, for a direction of any length.
            const Vec3 ba = p.b - p.a, oa = o - p.a;
            const float baba = ba.dot(ba), bard = ba.dot(d), baoa = ba.dot(oa);
            const float dd = d.dot(d), doa = d.dot(oa), oaoa = oa.dot(oa), r2 = p.radius * p.radius;
            const float qa = baba * dd - bard * bard, qb = baba * doa - baoa * bard;
            const float qc = baba * oaoa - baoa * baoa - r2 * baba;
            float h = qb * qb - qa * qc;
            if (h < 0.0f) return false;
            float t = qa > 1e-12f ? (-qb - std::sqrt(h)) / qa : -1.0f;
            const float y = baoa + t * bard;
            if (!(qa > 1e-12f && y > 0.0f && y < baba)) {
                const Vec3 oc = y <= 0.0f ? oa : Vec3(o - p.b);
                const float b2 = d.dot(oc), c2 = oc.dot(oc) - r2;
                h = b2 * b2 - dd * c2;
                if (h <= 0.0f) return false;
                t = (-b2 - std::sqrt(h)) / dd;
            }
            if (t <= 0.0f || t >= t_max) return false;
            hit.t = t;
            hit.face = 0;
            return true;
        }
    }
    return false;
}

Vec3 surface_normal(const Primitive& p, const Hit& h, const Vec3& x) {
    switch (p.kind) {
        case PrimKind::Convex:
            return p.faces[h.face].normal;
        case PrimKind::Sphere:
            return (x - p.a) / p.radius;
        case PrimKind::Capsule: {
            const Vec3 ba = p.b - p.a;
            const float s = std::clamp((x - p.a).dot(ba) / std::max(ba.squaredNorm(), 1e-12f), 0.0f, 1.0f);
            return (x - (p.a + s * ba)).normalized();
        }
    }
    return {0, 0, 1};
}

void surface_uv(const Primitive& p, const Hit& h, const Vec3& x, float& u, float& v, int& material) {
    switch (p.kind) {
        case PrimKind::Convex: {
            const Face& f = p.faces[h.face];
            u = x.dot(f.u_axis);
            v = x.dot(f.v_axis);
            material = f.material;
            return;
        }
        case PrimKind::Sphere: {
            const Vec3 q = p.texture_frame * ((x - p.a) / p.radius);
            u = std::atan2(q.y(), q.x()) * p.radius;
            v = std::acos(std::clamp(q.z(), -1.0f, 1.0f)) * p.radius;
            material = p.material;
            return;
        }
        case PrimKind::Capsule: {
            const Vec3 ba = p.b - p.a;
            const float along = (x - p.a).dot(ba) / std::max(ba.norm(), 1e-6f);
            const Vec3 n = surface_normal(p, h, x);
            u = std::atan2(n.y(), n.x()) * p.radius;
            v = along;
            material = p.material;
            return;
        }
    }
}

}  // namespace ers::sim::detail

namespace ers::sim {

RayHit cast_ray(const Scene& scene, double t, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                double max_distance_m) {
    RayHit result;
    const double len = direction.norm();
    if (!(len > 0.0) || !std::isfinite(len)) return result;
    const Eigen::Vector3d dir = direction / len;
    const detail::Geometry g = detail::build_geometry(scene, t);
    const detail::Vec3 o = origin.cast<float>(), d = dir.cast<float>();
    float best = static_cast<float>(max_distance_m);
    int best_prim = -2;
    detail::Hit best_hit;
    if (origin.z() > 0.0 && dir.z() < 0.0) {
        const double tf = -origin.z() / dir.z();
        if (tf < best) {
            best = static_cast<float>(tf);
            best_prim = -1;
        }
    }
    for (std::size_t i = 0; i < g.prims.size(); ++i) {
        detail::Hit h;
        if (detail::intersect(g.prims[i], o, d, best, h)) {
            best = h.t;
            best_hit = h;
            best_prim = static_cast<int>(i);
        }
    }
    if (best_prim == -2) return result;
    result.distance_m = best;
    result.point = origin + dir * static_cast<double>(best);
    if (best_prim == -1) {
        result.label = label::kFloor;
        result.normal = {0, 0, 1};
        result.point.z() = 0.0;
    } else {
        const detail::Primitive& p = g.prims[best_prim];
        result.label = p.label;
        result.normal = detail::surface_normal(p, best_hit, result.point.cast<float>()).cast<double>();
    }
    return result;
}

}  // namespace ers::sim
