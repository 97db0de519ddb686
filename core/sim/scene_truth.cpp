#include "sim/scene_truth.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "sim/renderer.hpp"

namespace ers::sim {

namespace {
using Poly = std::vector<Eigen::Vector2d>;

Poly rect(const Eigen::Vector2d& origin, double yaw, double x0, double x1, double y0, double y1) {
    const Eigen::Vector2d f(std::cos(yaw), std::sin(yaw)), l(-std::sin(yaw), std::cos(yaw));
    return {origin + x0 * f + y0 * l, origin + x1 * f + y0 * l, origin + x1 * f + y1 * l,
            origin + x0 * f + y1 * l};
}

// Sutherland-Hodgman: keeps the part of `poly` with a * p.x + b * p.y <= c.
Poly clip(const Poly& poly, double a, double b, double c) {
    Poly out;
    const std::size_t n = poly.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector2d& p = poly[i];
        const Eigen::Vector2d& q = poly[(i + 1) % n];
        const double dp = a * p.x() + b * p.y() - c, dq = a * q.x() + b * q.y() - c;
        if (dp <= 0) out.push_back(p);
        if ((dp < 0 && dq > 0) || (dp > 0 && dq < 0)) out.push_back(p + (q - p) * (dp / (dp - dq)));
    }
    return out;
}

struct Crossing {
    bool crosses = false;
    double near_m = kNaN;  // along the heading from the camera
};

// Where a footprint meets the corridor, in the camera's heading frame.
Crossing cross_corridor(const Poly& world, const CameraPose& camera, double heading,
                        const CorridorParams& c) {
    const Eigen::Vector2d o = camera.position.head<2>();
    const Eigen::Vector2d f(std::cos(heading), std::sin(heading)), l(-std::sin(heading), std::cos(heading));
    Poly local;
    for (const auto& p : world) local.push_back({(p - o).dot(f), (p - o).dot(l)});
    Crossing result;
    Poly in = clip(local, -1, 0, 0);      // x >= 0
    in = clip(in, 1, 0, c.range_m);       // x <= range
    in = clip(in, 0, 1, c.width_m / 2);   // y <= w/2
    in = clip(in, 0, -1, c.width_m / 2);  // y >= -w/2
    if (!in.empty()) {
        result.crosses = true;
        result.near_m = std::numeric_limits<double>::infinity();
        for (const auto& p : in) result.near_m = std::min(result.near_m, p.x());
        return result;
    }
    // Not in the corridor: the nearest point of the footprint ahead of the camera.
    Poly ahead = clip(local, -1, 0, 0);
    if (!ahead.empty()) {
        result.near_m = std::numeric_limits<double>::infinity();
        for (const auto& p : ahead) result.near_m = std::min(result.near_m, p.x());
    }
    return result;
}

void fill_dimensions(const Scene& scene, ObstacleClass cls, int index, ObstacleTruth& o) {
    o.cls = cls;
    if (cls == ObstacleClass::Wall) {
        const Wall& w = scene.walls[static_cast<std::size_t>(index)];
        o.height_m = w.height_m;
        o.width_m = w.width_m;
    } else if (cls == ObstacleClass::Stairs) {
        const Stairs& s = scene.stairs[static_cast<std::size_t>(index)];
        o.height_m = s.steps * s.riser_m;
        o.riser_m = s.riser_m;
        o.tread_m = s.tread_m;
        o.steps = s.steps;
        o.width_m = s.width_m;
    } else if (cls == ObstacleClass::Slope) {
        const Slope& s = scene.slopes[static_cast<std::size_t>(index)];
        o.height_m = s.length_m * std::tan(s.angle_deg * M_PI / 180.0);
        o.width_m = s.width_m;
        o.slope_deg = s.angle_deg;
    }
}

std::uint16_t obstacle_label(ObstacleClass cls, int index) {
    const int base = cls == ObstacleClass::Wall     ? label::kWallBase
                     : cls == ObstacleClass::Stairs ? label::kStairsBase
                                                    : label::kSlopeBase;
    return static_cast<std::uint16_t>(base + index);
}

struct Bounds {
    double radius, top;
};
Bounds mover_bounds(const Mover& m) {
    switch (m.kind) {
        case MoverKind::Ball:
            return {0.55 * m.height_m, 1.05 * m.height_m};
        case MoverKind::Cart:
            return {0.85 * m.height_m, 1.05 * m.height_m};
        case MoverKind::Human:
            break;
    }
    return {0.45 * m.height_m, 1.05 * m.height_m};
}

const char* kind_name(MoverKind k) {
    switch (k) {
        case MoverKind::Ball:
            return "ball";
        case MoverKind::Cart:
            return "cart";
        case MoverKind::Human:
            break;
    }
    return "human";
}

// Pixels the mover covers when rendered alone (on a grid, scaled to full resolution).
double pixels_alone(const Mover& m, double t, const CameraIntrinsics& K, const CameraPose& camera) {
    const Eigen::Vector2d xy = mover_position(m, t);
    const Bounds b = mover_bounds(m);
    double u0 = 1e9, u1 = -1e9, v0 = 1e9, v1 = -1e9;
    bool behind = false;
    for (int i = 0; i < 8; ++i) {
        const Eigen::Vector3d corner(xy.x() + (i & 1 ? b.radius : -b.radius),
                                     xy.y() + (i & 2 ? b.radius : -b.radius), i & 4 ? b.top : 0.0);
        const Eigen::Vector3d pc = camera.world_to_camera(corner);
        if (pc.z() < 0.05) {
            behind = true;
            continue;
        }
        const cv::Point2d px = K.project(pc);
        u0 = std::min(u0, px.x), u1 = std::max(u1, px.x), v0 = std::min(v0, px.y), v1 = std::max(v1, px.y);
    }
    // A part behind the camera: bound the search to a wide margin around the image.
    const double margin_u = K.width, margin_v = K.height;
    if (behind) u0 = -margin_u, u1 = K.width + margin_u, v0 = -margin_v, v1 = K.height + margin_v;
    u0 = std::max(u0, -margin_u), u1 = std::min(u1, K.width + margin_u);
    v0 = std::max(v0, -margin_v), v1 = std::min(v1, K.height + margin_v);
    if (u1 <= u0 || v1 <= v0) return 0.0;
    const double area = (u1 - u0) * (v1 - v0);
    const double step = std::max(1.0, std::sqrt(area / 2500.0));
    Scene alone;
    alone.movers.push_back(m);
    const std::uint16_t want = static_cast<std::uint16_t>(label::kMoverBase + m.id);
    const Eigen::Matrix3d R = camera.world_from_camera();
    long hits = 0;
    for (double v = v0 + step / 2; v < v1; v += step)
        for (double u = u0 + step / 2; u < u1; u += step) {
            const Eigen::Vector3d dir = R * K.ray(u, v);
            if (cast_ray(alone, t, camera.position, dir, 60.0).label == want) ++hits;
        }
    return static_cast<double>(hits) * step * step;
}
}  // namespace

std::vector<Eigen::Vector2d> footprint(const Wall& w) {
    return rect(w.centre, w.yaw, -w.thickness_m / 2, w.thickness_m / 2, -w.width_m / 2, w.width_m / 2);
}
std::vector<Eigen::Vector2d> footprint(const Stairs& s) {
    return rect(s.start, s.yaw, 0.0, s.steps * s.tread_m + s.landing_m, -s.width_m / 2, s.width_m / 2);
}
std::vector<Eigen::Vector2d> footprint(const Slope& s) {
    return rect(s.start, s.yaw, 0.0, s.length_m + s.top_m, -s.width_m / 2, s.width_m / 2);
}
std::vector<Eigen::Vector2d> footprint(const Box& b) {
    return rect(b.centre, b.yaw, -b.size_m.x() / 2, b.size_m.x() / 2, -b.size_m.y() / 2, b.size_m.y() / 2);
}

std::array<int, 4> label_box(const cv::Mat& labels, std::uint16_t value, int* count) {
    int x0 = labels.cols, y0 = labels.rows, x1 = -1, y1 = -1, n = 0;
    for (int y = 0; y < labels.rows; ++y) {
        const std::uint16_t* row = labels.ptr<std::uint16_t>(y);
        for (int x = 0; x < labels.cols; ++x)
            if (row[x] == value) {
                ++n;
                x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
            }
    }
    if (count) *count = n;
    if (n == 0) return {0, 0, 0, 0};
    return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

std::vector<ObjectTruth> objects_in_view(const Scene& scene, double t, const CameraIntrinsics& K,
                                         const CameraPose& camera, const cv::Mat& labels, int min_pixels) {
    struct Acc {
        long n = 0;
        double sx = 0, sy = 0;
        int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
    };
    std::map<std::uint16_t, Acc> acc;
    for (int y = 0; y < labels.rows; ++y) {
        const std::uint16_t* row = labels.ptr<std::uint16_t>(y);
        for (int x = 0; x < labels.cols; ++x) {
            const std::uint16_t l = row[x];
            if (l < label::kMoverBase || l >= label::kWallBase) continue;
            Acc& a = acc[l];
            ++a.n;
            a.sx += x + 0.5, a.sy += y + 0.5;
            a.x0 = std::min(a.x0, x), a.x1 = std::max(a.x1, x), a.y0 = std::min(a.y0, y),
            a.y1 = std::max(a.y1, y);
        }
    }
    std::vector<ObjectTruth> out;
    for (const Mover& m : scene.movers) {
        auto it = acc.find(static_cast<std::uint16_t>(label::kMoverBase + m.id));
        if (it == acc.end() || it->second.n < min_pixels) continue;
        const Acc& a = it->second;
        ObjectTruth o;
        o.id = m.id;
        o.kind = kind_name(m.kind);
        o.x = a.sx / a.n;
        o.y = a.sy / a.n;
        o.bbox = {a.x0, a.y0, a.x1 - a.x0 + 1, a.y1 - a.y0 + 1};
        const double alone = pixels_alone(m, t, K, camera);
        o.visible_fraction = alone > 0 ? std::min(1.0, static_cast<double>(a.n) / alone) : 1.0;
        o.distance_m = (mover_position(m, t) - camera.position.head<2>()).norm();
        out.push_back(o);
    }
    return out;
}

ObstacleTruth describe_obstacle(const Scene& scene, ObstacleClass cls, int index, const CameraPose& camera,
                                double heading, const cv::Mat& labels, const CorridorParams& corridor) {
    ObstacleTruth o;
    fill_dimensions(scene, cls, index, o);
    Poly fp;
    if (cls == ObstacleClass::Wall) fp = footprint(scene.walls[static_cast<std::size_t>(index)]);
    if (cls == ObstacleClass::Stairs) fp = footprint(scene.stairs[static_cast<std::size_t>(index)]);
    if (cls == ObstacleClass::Slope) fp = footprint(scene.slopes[static_cast<std::size_t>(index)]);
    o.distance_m = cross_corridor(fp, camera, heading, corridor).near_m;
    if (!labels.empty()) {
        int n = 0;
        o.roi = label_box(labels, obstacle_label(cls, index), &n);
        o.visible_fraction = static_cast<double>(n) / (labels.rows * labels.cols);
    }
    return o;
}

ObstacleTruth obstacle_ahead(const Scene& scene, const CameraPose& camera, double heading,
                             const cv::Mat& labels, const CorridorParams& corridor) {
    ObstacleClass best_cls = ObstacleClass::None;
    int best_index = -1;
    double best = std::numeric_limits<double>::infinity();
    auto consider = [&](ObstacleClass cls, int i, const Poly& fp) {
        const Crossing c = cross_corridor(fp, camera, heading, corridor);
        if (c.crosses && c.near_m < best) best = c.near_m, best_cls = cls, best_index = i;
    };
    for (std::size_t i = 0; i < scene.walls.size(); ++i)
        consider(ObstacleClass::Wall, static_cast<int>(i), footprint(scene.walls[i]));
    for (std::size_t i = 0; i < scene.stairs.size(); ++i)
        consider(ObstacleClass::Stairs, static_cast<int>(i), footprint(scene.stairs[i]));
    for (std::size_t i = 0; i < scene.slopes.size(); ++i)
        consider(ObstacleClass::Slope, static_cast<int>(i), footprint(scene.slopes[i]));
    if (best_cls == ObstacleClass::None) return {};
    return describe_obstacle(scene, best_cls, best_index, camera, heading, labels, corridor);
}

}  // namespace ers::sim
