#include "sim/human_figure.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "sim/renderer.hpp"

namespace ers::sim::detail {
namespace {

Vec3 at(const Eigen::Vector2d& xy, float z) {
    return {static_cast<float>(xy.x()), static_cast<float>(xy.y()), z};
}

int add_material(Geometry& g, const Material& m) {
    g.materials.push_back(m);
    return static_cast<int>(g.materials.size()) - 1;
}

/// A skin tone picked by the mover id (flat with a little noise, so faces are not all the same).
Material skin_for(int id) {
    static const cv::Vec3f tones[] = {{0.62f, 0.74f, 0.93f},
                                      {0.45f, 0.58f, 0.80f},
                                      {0.30f, 0.42f, 0.62f},
                                      {0.20f, 0.28f, 0.42f},
                                      {0.55f, 0.68f, 0.86f}};
    Material m;
    m.texture = TextureKind::Plaster;
    m.colour = tones[static_cast<unsigned>(id) % 5];
    m.second_colour = m.colour * 0.85f;
    m.scale_m = 0.1f;
    m.contrast = 0.3f;
    m.seed = static_cast<std::uint32_t>(id);
    return m;
}

std::uint16_t mover_label(const Mover& m) {
    return static_cast<std::uint16_t>(label::kMoverBase + std::clamp(m.id, 0, 899));
}

void add_human(const Mover& m, const MoverState& s, Geometry& g) {
    const int clothes = add_material(g, m.material);
    const int trousers = add_material(g, m.second_material);
    const int skin = add_material(g, skin_for(m.id));
    const std::uint16_t lab = mover_label(m);
    const float h = static_cast<float>(m.height_m);
    const float c = static_cast<float>(std::cos(s.heading)), sn = static_cast<float>(std::sin(s.heading));
    const Vec3 fwd(c, sn, 0), left(-sn, c, 0), up(0, 0, 1);
    const Vec3 base = at(s.xy, 0.0f);
    // Walking phase: one full cycle (two steps) per 0.8 body heights walked.
    const float phase = static_cast<float>(2.0 * M_PI * s.travelled_m / (0.8 * m.height_m));
    const float leg_swing = s.moving ? 0.45f * std::sin(phase) : 0.0f;
    const float arm_swing = s.moving ? 0.35f * std::sin(phase) : 0.0f;
    const float bob = s.moving ? 0.012f * h * std::abs(std::cos(phase)) : 0.0f;

    // Torso (box facing the heading) and head.
    Eigen::Matrix3f axes;
    axes.col(0) = fwd;
    axes.col(1) = left;
    axes.col(2) = up;
    const float hip_z = 0.50f * h + bob, shoulder_z = 0.80f * h + bob;
    g.prims.push_back(make_box(base + (0.5f * (hip_z + shoulder_z + 0.03f * h)) * up, axes,
                               Vec3(0.08f * h, 0.14f * h, 0.5f * (shoulder_z - hip_z) + 0.03f * h),
                               {clothes, clothes, clothes, clothes, clothes, clothes}, lab));
    g.prims.push_back(make_sphere(base + (0.905f * h + bob) * up, 0.068f * h, skin, lab));
    // Legs from the hips, swinging opposite each other about the lateral axis.
    const float leg_len = 0.46f * h, leg_r = 0.045f * h;
    for (int side = -1; side <= 1; side += 2) {
        const float a = side * leg_swing;
        const Vec3 hip = base + hip_z * up + (side * 0.07f * h) * left;
        const Vec3 foot = hip + leg_len * (std::sin(a) * fwd - std::cos(a) * up);
        g.prims.push_back(make_capsule(hip, foot, leg_r, trousers, lab));
    }
    // Arms from the shoulders, each swinging against the leg on its side.
    const float arm_len = 0.33f * h, arm_r = 0.032f * h;
    for (int side = -1; side <= 1; side += 2) {
        const float a = -side * arm_swing;
        const Vec3 shoulder = base + (shoulder_z - 0.02f * h) * up + (side * 0.18f * h) * left;
        const Vec3 hand = shoulder + arm_len * (std::sin(a) * fwd - std::cos(a) * up);
        g.prims.push_back(make_capsule(shoulder, hand, arm_r, clothes, lab));
    }
}

void add_ball(const Mover& m, const MoverState& s, Geometry& g) {
    const float r = static_cast<float>(m.height_m / 2);
    Primitive p = make_sphere(at(s.xy, r), r, add_material(g, m.material), mover_label(m));
    // Rolling without slipping: turned by travelled / r about the left axis (z x heading).
    const Eigen::Vector3f left(static_cast<float>(-std::sin(s.heading)),
                               static_cast<float>(std::cos(s.heading)), 0.0f);
    const float angle = static_cast<float>(s.travelled_m / std::max(1e-3f, r));
    p.texture_frame = Eigen::AngleAxisf(angle, left).toRotationMatrix().transpose();
    g.prims.push_back(p);
}

void add_cart(const Mover& m, const MoverState& s, Geometry& g) {
    const int body = add_material(g, m.material);
    const int wheels = add_material(g, m.second_material);
    const std::uint16_t lab = mover_label(m);
    const float h = static_cast<float>(m.height_m);
    const float c = static_cast<float>(std::cos(s.heading)), sn = static_cast<float>(std::sin(s.heading));
    Eigen::Matrix3f axes;
    axes << c, -sn, 0, sn, c, 0, 0, 0, 1;
    const Vec3 fwd = axes.col(0), left = axes.col(1);
    const float wheel_r = 0.14f * h, length = 1.3f * h, width = 0.8f * h;
    const Vec3 base = at(s.xy, 0.0f);
    g.prims.push_back(make_box(base + Vec3(0, 0, 0.5f * (h + 2 * wheel_r)), axes,
                               Vec3(0.5f * length, 0.5f * width, 0.5f * (h - 2 * wheel_r)),
                               {body, body, body, body, body, body}, lab));
    for (int i = 0; i < 4; ++i) {
        const float along = (i & 1 ? 0.35f : -0.35f) * length, across = (i & 2 ? 0.4f : -0.4f) * width;
        g.prims.push_back(
            make_sphere(base + along * fwd + across * left + Vec3(0, 0, wheel_r), wheel_r, wheels, lab));
    }
}

}  // namespace

MoverState mover_state(const Mover& m, double t) {
    MoverState s;
    if (m.path.empty()) return s;
    s.xy = m.path.front();
    const std::size_t n = m.path.size();
    const std::size_t segments = n < 2 ? 0 : (m.loop ? n : n - 1);
    double total = 0.0;
    for (std::size_t i = 0; i < segments; ++i) total += (m.path[(i + 1) % n] - m.path[i]).norm();
    if (segments == 0 || total <= 1e-12) return s;
    const double walked = std::max(0.0, t - m.start_time_s) * std::max(0.0, m.speed_mps);
    double along = walked;
    if (m.loop) {
        along = std::fmod(walked, total);
        s.moving = walked > 0.0;
        s.travelled_m = walked;
    } else {
        along = std::min(walked, total);
        s.moving = walked > 0.0 && walked < total;
        s.travelled_m = along;
    }
    for (std::size_t i = 0; i < segments; ++i) {
        const Eigen::Vector2d a = m.path[i], b = m.path[(i + 1) % n];
        const double len = (b - a).norm();
        if (len <= 1e-12) continue;
        s.heading = std::atan2(b.y() - a.y(), b.x() - a.x());
        if (along <= len || i + 1 == segments) {
            s.xy = a + (b - a) * std::min(1.0, along / len);
            return s;
        }
        along -= len;
    }
    return s;
}

void add_mover(const Mover& m, double t, Geometry& g) {
    const MoverState s = mover_state(m, t);
    switch (m.kind) {
        case MoverKind::Human:
            add_human(m, s, g);
            break;
        case MoverKind::Ball:
            add_ball(m, s, g);
            break;
        case MoverKind::Cart:
            add_cart(m, s, g);
            break;
    }
}

}  // namespace ers::sim::detail

namespace ers::sim {

Eigen::Vector2d mover_position(const Mover& m, double t, double* heading) {
    const detail::MoverState s = detail::mover_state(m, t);
    if (heading) *heading = s.heading;
    return s.xy;
}

}  // namespace ers::sim
