#include "sim/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "sim/raycast.hpp"
#include "sim/sensor_effects.hpp"
#include "sim/shadow.hpp"
#include "sim/texture.hpp"

namespace ers::sim {

using detail::Hit;
using detail::Primitive;
using detail::PrimKind;
using detail::Vec3;

namespace {

constexpr float kNear = 1e-3f;                           // metres in front of the camera
constexpr std::uint16_t kHitNothing = 0, kHitFloor = 1;  // otherwise 2 + primitive index

/// A primitive seen from this frame's camera: its screen rectangle (inclusive pixel bounds), a lower bound
/// on its depth, and the origin-dependent terms of its intersection.
struct ScreenPrim {
    int index = 0;
    int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
    float min_depth = 0;
    float num[6] = {};  // Convex: offset - normal . origin
    Vec3 oc{0, 0, 0};   // Sphere: origin - centre
    float c = 0;        // Sphere: |oc|^2 - r^2
};

/// Projects the primitive's bounding corners (clipped at the near plane) to a pixel rectangle.
bool screen_rect(const Primitive& p, const Eigen::Matrix3f& camera_from_world, const Vec3& origin,
                 const CameraIntrinsics& k, ScreenPrim& sp) {
    Vec3 cam[8];
    for (int i = 0; i < 8; ++i) cam[i] = camera_from_world * (p.corners[i] - origin);
    float u0 = 1e30f, u1 = -1e30f, v0 = 1e30f, v1 = -1e30f, zmin = 1e30f;
    bool any = false;
    auto add = [&](const Vec3& q) {
        const float z = std::max(q.z(), kNear);
        const float u = static_cast<float>(k.fx) * q.x() / z + static_cast<float>(k.cx);
        const float v = static_cast<float>(k.fy) * q.y() / z + static_cast<float>(k.cy);
        u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
        zmin = std::min(zmin, z);
        any = true;
    };
    for (int i = 0; i < 8; ++i) {
        if (cam[i].z() >= kNear) add(cam[i]);
        for (int bit = 1; bit < 8; bit <<= 1) {
            const int j = i | bit;
            if (j == i) continue;
            const float zi = cam[i].z() - kNear, zj = cam[j].z() - kNear;
            if ((zi < 0) != (zj < 0)) add(cam[i] + (cam[j] - cam[i]) * (zi / (zi - zj)));
        }
    }
    if (!any) return false;
    const float w = static_cast<float>(k.width), h = static_cast<float>(k.height);
    if (u1 < 0 || v1 < 0 || u0 > w || v0 > h) return false;
    sp.x0 = static_cast<int>(std::floor(std::max(u0, 0.0f)));
    sp.x1 = std::min(k.width - 1, static_cast<int>(std::floor(std::min(u1, w))));
    sp.y0 = static_cast<int>(std::floor(std::max(v0, 0.0f)));
    sp.y1 = std::min(k.height - 1, static_cast<int>(std::floor(std::min(v1, h))));
    sp.min_depth = zmin * 0.999f;
    return sp.x0 <= sp.x1 && sp.y0 <= sp.y1;
}

/// An 8-bit channel times a fixed-point (x 256) shade, saturated.
inline std::uint8_t shade_byte(std::uint32_t channel, int shade) {
    return static_cast<std::uint8_t>(std::min(255, (static_cast<int>(channel) * shade + 128) >> 8));
}

/// `m` when the caller has released it (only this cache holds it), else a fresh matrix: frame after frame the
/// output buffers are reused instead of faulting in new pages.
cv::Mat reuse_or_create(cv::Mat& cache, int rows, int cols, int type) {
    if (cache.empty() || !cache.u || cache.u->refcount != 1 || cache.rows != rows || cache.cols != cols ||
        cache.type() != type) {
        cache.release();  // create() alone would keep a same-sized buffer the caller still holds
        cache.create(rows, cols, type);
    }
    return cache;
}

}  // namespace

Renderer::Renderer(const Scene& scene, CameraIntrinsics intrinsics)
    : scene_(scene), intrinsics_(intrinsics) {}

RenderedFrame Renderer::render(const CameraPose& pose, double t, const SensorEffects& effects,
                               const CameraPose* previous, std::uint64_t noise_seed) const {
    const int W = std::max(1, intrinsics_.width), H = std::max(1, intrinsics_.height);
    RenderedFrame out;
    thread_local cv::Mat image_cache, depth_cache, labels_cache;
    out.image = reuse_or_create(image_cache, H, W, CV_8UC3);
    out.depth = reuse_or_create(depth_cache, H, W, CV_32FC1);
    out.labels = reuse_or_create(labels_cache, H, W, CV_16UC1);
    const float inf = std::numeric_limits<float>::infinity();

    const detail::Geometry g = detail::build_geometry(scene_, t);
    const Eigen::Matrix3f R = pose.world_from_camera().cast<float>();
    const Eigen::Matrix3f Rt = R.transpose();
    const Vec3 o = pose.position.cast<float>();
    const float fx = static_cast<float>(intrinsics_.fx), fy = static_cast<float>(intrinsics_.fy);
    const float cx = static_cast<float>(intrinsics_.cx), cy = static_cast<float>(intrinsics_.cy);
    // Ray of pixel (x, y) = D0 + x Du + y Dv: camera-frame z is 1, so the hit parameter IS the depth.
    const Vec3 D0 = R * Vec3((0.5f - cx) / fx, (0.5f - cy) / fy, 1.0f);
    const Vec3 Du = R.col(0) / fx, Dv = R.col(1) / fy;

    // Per-thread scratch (no allocation per frame once warm): which primitive and face each pixel shows.
    thread_local std::vector<std::uint16_t> hit_id;
    thread_local std::vector<std::uint8_t> hit_face;
    hit_id.assign(static_cast<std::size_t>(W) * H, kHitNothing);
    hit_face.resize(static_cast<std::size_t>(W) * H);
    float* depth = out.depth.ptr<float>();

    // Floor z = 0, analytic.
    for (int y = 0; y < H; ++y) {
        float* drow = depth + static_cast<std::size_t>(y) * W;
        std::uint16_t* hrow = hit_id.data() + static_cast<std::size_t>(y) * W;
        const float dz0 = D0.z() + y * Dv.z();
        for (int x = 0; x < W; ++x) {
            const float dz = dz0 + x * Du.z();
            if (o.z() > 0.0f && dz < -1e-7f) {
                drow[x] = -o.z() / dz;
                hrow[x] = kHitFloor;
            } else {
                drow[x] = inf;
            }
        }
    }

    // Primitives, nearest first, each over its screen rectangle only.
    std::vector<ScreenPrim> visible;
    visible.reserve(g.prims.size());
    for (std::size_t i = 0; i < g.prims.size(); ++i) {
        ScreenPrim sp;
        sp.index = static_cast<int>(i);
        const Primitive& p = g.prims[i];
        if (!screen_rect(p, Rt, o, intrinsics_, sp)) continue;
        if (p.kind == PrimKind::Convex) {
            for (int k = 0; k < p.face_count; ++k) sp.num[k] = p.faces[k].offset - p.faces[k].normal.dot(o);
        } else if (p.kind == PrimKind::Sphere) {
            sp.oc = o - p.a;
            sp.c = sp.oc.squaredNorm() - p.radius * p.radius;
            if (sp.c < 0) continue;  // camera inside
        }
        visible.push_back(sp);
    }
    std::sort(visible.begin(), visible.end(),
              [](const ScreenPrim& a, const ScreenPrim& b) { return a.min_depth < b.min_depth; });
    for (const ScreenPrim& sp : visible) {
        const Primitive& p = g.prims[sp.index];
        const auto id = static_cast<std::uint16_t>(2 + sp.index);
        if (p.kind == PrimKind::Convex) {
            // normal . ray is linear in the pixel position: one add per face and pixel.
            const int nf = p.face_count;
            float den0[6], den_dx[6], den_dy[6];
            for (int k = 0; k < nf; ++k) {
                den0[k] = p.faces[k].normal.dot(D0);
                den_dx[k] = p.faces[k].normal.dot(Du);
                den_dy[k] = p.faces[k].normal.dot(Dv);
            }
            for (int y = sp.y0; y <= sp.y1; ++y) {
                const std::size_t row = static_cast<std::size_t>(y) * W;
                float* drow = depth + row;
                float den[6];
                for (int k = 0; k < nf; ++k) den[k] = den0[k] + y * den_dy[k] + sp.x0 * den_dx[k];
                for (int x = sp.x0; x <= sp.x1; ++x) {
                    const float current = drow[x];
                    Hit h;
                    if (current > sp.min_depth && detail::intersect_convex(nf, sp.num, den, current, h)) {
                        drow[x] = h.t;
                        hit_id[row + x] = id;
                        hit_face[row + x] = static_cast<std::uint8_t>(h.face);
                    }
                    for (int k = 0; k < nf; ++k) den[k] += den_dx[k];
                }
            }
            continue;
        }
        for (int y = sp.y0; y <= sp.y1; ++y) {
            const std::size_t row = static_cast<std::size_t>(y) * W;
            float* drow = depth + row;
            Vec3 d = D0 + static_cast<float>(y) * Dv + static_cast<float>(sp.x0) * Du;
            for (int x = sp.x0; x <= sp.x1; ++x, d += Du) {
                const float current = drow[x];
                if (current <= sp.min_depth) continue;
                Hit h;
                bool hit = false;
                if (p.kind == PrimKind::Sphere) {
                    const float a = d.squaredNorm(), b = d.dot(sp.oc);
                    const float disc = b * b - a * sp.c;
                    if (disc >= 0.0f) {
                        const float tt = (-b - std::sqrt(disc)) / a;
                        if (tt > 0.0f && tt < current) {
                            h.t = tt;
                            h.face = 0;
                            hit = true;
                        }
                    }
                } else {
                    hit = detail::intersect(p, o, d, current, h);
                }
                if (hit) {
                    drow[x] = h.t;
                    hit_id[row + x] = id;
                    hit_face[row + x] = static_cast<std::uint8_t>(h.face);
                }
            }
        }
    }

    // Shading: texture x (ambient + directional Lambert, unless in shadow), labels.
    std::vector<std::shared_ptr<const detail::TextureTile>> tex_owner(g.materials.size());
    std::vector<const detail::TextureTile*> tex(g.materials.size());
    for (std::size_t i = 0; i < g.materials.size(); ++i) {
        tex_owner[i] = detail::texture_for(g.materials[i]);
        tex[i] = tex_owner[i].get();
    }
    const Light& light = scene_.light;
    Vec3 L = light.direction.cast<float>();
    if (L.squaredNorm() < 1e-12f) L = Vec3(0, 0, -1);
    L.normalize();
    const float ambient = static_cast<float>(light.ambient),
                directional = static_cast<float>(light.directional);
    std::unique_ptr<detail::ShadowCaster> shadows;
    if (light.shadows && directional > 0.0f && !g.prims.empty())
        shadows = std::make_unique<detail::ShadowCaster>(g, L);
    const cv::Vec3b sky(cv::saturate_cast<std::uint8_t>(scene_.sky_colour[0] * 255.0f),
                        cv::saturate_cast<std::uint8_t>(scene_.sky_colour[1] * 255.0f),
                        cv::saturate_cast<std::uint8_t>(scene_.sky_colour[2] * 255.0f));
    const float inv_fx = 1.0f / fx;
    for (int y = 0; y < H; ++y) {
        const std::size_t row = static_cast<std::size_t>(y) * W;
        cv::Vec3b* irow = out.image.ptr<cv::Vec3b>(y);
        std::uint16_t* lrow = out.labels.ptr<std::uint16_t>(y);
        Vec3 d = D0 + static_cast<float>(y) * Dv;
        int shadow_hint = -1;
        for (int x = 0; x < W; ++x, d += Du) {
            const std::uint16_t id = hit_id[row + x];
            if (id == kHitNothing) {
                irow[x] = sky;
                lrow[x] = label::kNothing;
                continue;
            }
            const float tt = depth[row + x];
            const Vec3 X = o + tt * d;
            Vec3 n;
            float u, v;
            int material;
            if (id == kHitFloor) {
                n = Vec3(0, 0, 1);
                u = X.x();
                v = X.y();
                material = 0;
                lrow[x] = label::kFloor;
            } else {
                const Primitive& p = g.prims[id - 2];
                const Hit h{tt, hit_face[row + x]};
                if (p.kind == PrimKind::Convex) {
                    const detail::Face& f = p.faces[h.face];
                    n = f.normal;
                    u = X.dot(f.u_axis);
                    v = X.dot(f.v_axis);
                    material = f.material;
                } else {
                    n = detail::surface_normal(p, h, X);
                    detail::surface_uv(p, h, X, u, v, material);
                }
                lrow[x] = p.label;
            }
            // Pixel footprint on the surface (|d| ~ 1 within the field of view), at most 8x the head-on one.
            const float dn = std::abs(n.dot(d));
            const float footprint = tt * inv_fx * (dn > 0.125f ? 1.0f / dn : 8.0f);
            const std::uint32_t albedo = tex[material]->sample(u, v, footprint);
            float lambert = -n.dot(L);
            if (lambert > 0.0f && shadows && shadows->occluded(X + 2e-3f * n, &shadow_hint)) lambert = 0.0f;
            const int shade = static_cast<int>(256.0f * (ambient + directional * std::max(0.0f, lambert)));
            irow[x] = cv::Vec3b(shade_byte(albedo & 0xff, shade), shade_byte((albedo >> 8) & 0xff, shade),
                                shade_byte((albedo >> 16) & 0xff, shade));
        }
    }

    detail::apply_sensor_effects(out, intrinsics_, pose, previous, effects, noise_seed);
    return out;
}

}  // namespace ers::sim
