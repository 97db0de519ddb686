#pragma once
// The ray caster's analytic primitives: every scene element (walls, stair steps, ramps, boxes, the parts of
// moving objects) becomes a convex polyhedron (up to 6 planes), a sphere or a capsule in the world frame at
// time t. The renderer and cast_ray (sensors, ground truth) share these intersection routines (issue 2).
//   detail::Geometry g = detail::build_geometry(scene, t);
//   detail::Hit h; if (detail::intersect(g.prims[i], o, d, t_max, h)) ...

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "sim/scene.hpp"

namespace ers::sim::detail {

using Vec3 = Eigen::Vector3f;

/// One bounding plane of a convex primitive: inside is normal . x <= offset (world frame, metres).
/// Texture coordinates on the face are (x . u_axis, x . v_axis) in metres.
struct Face {
    Vec3 normal{0, 0, 1};
    float offset = 0;
    Vec3 u_axis{1, 0, 0};
    Vec3 v_axis{0, 1, 0};
    int material = 0;  // index into Geometry::materials
};

enum class PrimKind : std::uint8_t { Convex, Sphere, Capsule };

struct Primitive {
    PrimKind kind = PrimKind::Convex;
    std::uint16_t label = 0;
    int face_count = 0;                                           // Convex
    std::array<Face, 6> faces;                                    // Convex
    Vec3 a{0, 0, 0};                                              // Sphere centre / capsule segment start
    Vec3 b{0, 0, 0};                                              // capsule segment end
    float radius = 0;                                             // Sphere, Capsule
    int material = 0;                                             // Sphere, Capsule
    Eigen::Matrix3f texture_frame = Eigen::Matrix3f::Identity();  // Sphere: world -> ball frame (rolling)
    std::array<Vec3, 8> corners;  // a bounding box (any 8 points whose convex hull holds the primitive)
};

/// Everything the ray caster draws at one instant. The floor (z = 0) is analytic and not in `prims`.
struct Geometry {
    std::vector<Primitive> prims;
    std::vector<Material> materials;  // materials[0] is the floor's
};

/// The scene at time t as primitives (movers placed by mover_position).
Geometry build_geometry(const Scene& scene, double t);

/// An oriented box: `centre` (world), columns of `axes` are its unit local axes, `half` its half extents.
/// `materials` per face in the order +x, -x, +y, -y, +z, -z (local axes).
Primitive make_box(const Vec3& centre, const Eigen::Matrix3f& axes, const Vec3& half,
                   const std::array<int, 6>& materials, std::uint16_t label);
Primitive make_sphere(const Vec3& centre, float radius, int material, std::uint16_t label);
Primitive make_capsule(const Vec3& a, const Vec3& b, float radius, int material, std::uint16_t label);

/// A hit along origin + t * direction (t in units of |direction|; the direction need not be unit length).
struct Hit {
    float t = 0;
    int face = -1;  // Convex: index of the entry face
};

/// Convex primitive with the origin terms precomputed: num[k] = offset_k - normal_k . origin.
/// Finds the entry point with t in (0, t_max); false when the ray misses or starts inside.
inline bool intersect_convex(const Primitive& p, const float* num, const Vec3& d, float t_max, Hit& hit) {
    float t_near = 0.0f, t_far = t_max;
    int face = -1;
    for (int k = 0; k < p.face_count; ++k) {
        const float den = p.faces[k].normal.dot(d);
        if (den > 0.0f) {
            const float tk = num[k] / den;
            if (tk < t_far) t_far = tk;
        } else if (den < 0.0f) {
            const float tk = num[k] / den;
            if (tk > t_near) {
                t_near = tk;
                face = k;
            }
        } else if (num[k] < 0.0f) {
            return false;
        }
        if (t_near >= t_far) return false;
    }
    if (face < 0) return false;
    hit.t = t_near;
    hit.face = face;
    return true;
}

/// Convex primitive with both terms precomputed per pixel: num[k] as above, den[k] = normal_k . direction.
inline bool intersect_convex(int face_count, const float* num, const float* den, float t_max, Hit& hit) {
    float t_near = 0.0f, t_far = t_max;
    int face = -1;
    for (int k = 0; k < face_count; ++k) {
        if (den[k] > 0.0f) {
            const float tk = num[k] / den[k];
            if (tk < t_far) t_far = tk;
        } else if (den[k] < 0.0f) {
            const float tk = num[k] / den[k];
            if (tk > t_near) {
                t_near = tk;
                face = k;
            }
        } else if (num[k] < 0.0f) {
            return false;
        }
    }
    if (face < 0 || t_near >= t_far) return false;
    hit.t = t_near;
    hit.face = face;
    return true;
}

/// Any primitive, origin and direction in the world frame.
bool intersect(const Primitive& p, const Vec3& origin, const Vec3& d, float t_max, Hit& hit);

/// Outward unit normal of primitive p at the world point x of hit h.
Vec3 surface_normal(const Primitive& p, const Hit& h, const Vec3& x);

/// Texture coordinates (metres) and material of primitive p at the world point x of hit h.
void surface_uv(const Primitive& p, const Hit& h, const Vec3& x, float& u, float& v, int& material);

}  // namespace ers::sim::detail
