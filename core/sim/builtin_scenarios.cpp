// The built-in scenarios, each randomised by a seed: distances, sizes, textures, colours, light, mover paths
// and speeds. Distances are chosen so that a walk of a few hundred frames at the default gait approaches
// (but does not yet reach) the obstacle.
#include <cmath>
#include <functional>
#include <map>

#include "sim/materials.hpp"
#include "sim/random.hpp"
#include "sim/scenario.hpp"

namespace ers::sim {

namespace {
constexpr double kDeg = M_PI / 180.0;

Scenario base(const std::string& name, Rng& rng) {
    Scenario s;
    s.name = name;
    s.scene.floor = random_material(rng, SurfaceUse::Floor);
    s.scene.light = random_light(rng);
    s.scene.sky_colour = random_sky(rng);
    return s;
}

Mover human(Rng& rng, int id, Eigen::Vector2d from, Eigen::Vector2d to) {
    Mover m;
    m.id = id;
    m.kind = MoverKind::Human;
    m.path = {from, to};
    m.speed_mps = rng.uniform(0.35, 0.9);
    m.start_time_s = rng.uniform(0.0, 0.5);
    m.loop = true;
    m.height_m = rng.uniform(0.75, 1.25);
    m.material = random_material(rng, SurfaceUse::Clothes);
    m.second_material = random_material(rng, SurfaceUse::Skin);
    return m;
}

Box clutter(Rng& rng, double x, double y) {
    Box b;
    b.centre = {x, y};
    b.yaw = rng.uniform(-0.6, 0.6);
    b.size_m = {rng.uniform(0.1, 0.4), rng.uniform(0.1, 0.4), rng.uniform(0.08, 0.35)};
    b.material = random_material(rng, SurfaceUse::Box);
    return b;
}

Wall wall(Rng& rng, double distance, double yaw) {
    Wall w;
    w.yaw = yaw;
    w.thickness_m = 0.1;
    w.centre = {distance + w.thickness_m / 2, rng.uniform(-0.3, 0.3)};
    w.width_m = rng.uniform(1.8, 4.0);
    w.height_m = rng.uniform(0.8, 2.0);
    w.material = random_material(rng, SurfaceUse::Wall);
    return w;
}

Stairs stairs(Rng& rng, double distance) {
    Stairs st;
    st.start = {distance, rng.uniform(-0.1, 0.1)};
    st.yaw = rng.uniform(-8, 8) * kDeg;
    st.steps = rng.integer(3, 6);
    st.riser_m = rng.uniform(0.03, 0.08);
    st.tread_m = rng.uniform(0.10, 0.20);
    st.width_m = rng.uniform(0.7, 1.4);
    st.landing_m = rng.uniform(0.3, 0.8);
    st.tread_material = random_material(rng, SurfaceUse::StairsTread);
    st.riser_material = rng.chance(0.5) ? st.tread_material : random_material(rng, SurfaceUse::StairsRiser);
    return st;
}

Slope slope(Rng& rng, double distance) {
    Slope sl;
    sl.start = {distance, rng.uniform(-0.1, 0.1)};
    sl.yaw = rng.uniform(-8, 8) * kDeg;
    sl.angle_deg = rng.uniform(6.0, 20.0);
    sl.length_m = rng.uniform(0.6, 1.5);
    sl.width_m = rng.uniform(0.7, 1.4);
    sl.top_m = rng.uniform(0.3, 0.8);
    sl.material = random_material(rng, SurfaceUse::Slope);
    return sl;
}

void side_clutter(Rng& rng, Scenario& s, int max_boxes) {
    const int n = rng.integer(0, max_boxes);
    for (int i = 0; i < n; ++i) {
        const double side = rng.chance(0.5) ? 1.0 : -1.0;
        s.scene.boxes.push_back(clutter(rng, rng.uniform(0.8, 4.0), side * rng.uniform(0.5, 1.5)));
    }
}

Scenario open_floor(Rng& rng) {
    Scenario s = base("open-floor", rng);
    s.description = "an open floor with a little clutter to the sides; nothing ahead";
    side_clutter(rng, s, 3);
    return s;
}

Scenario people_crossing(Rng& rng) {
    Scenario s = base("people-crossing", rng);
    s.description =
        "one to three people crossing the robot's path 1.2-3 m ahead, entering the view within ~1 s";
    const int n = rng.integer(1, 3);
    for (int i = 0; i < n; ++i) {
        const double x = rng.uniform(1.2, 3.0);
        const double side = i % 2 == 0 ? 1.0 : -1.0;
        const double half = rng.uniform(1.0, 1.8);  // starts just outside the view, enters within ~1 s
        s.scene.movers.push_back(
            human(rng, i + 1, {x, side * half}, {x + rng.uniform(-0.4, 0.4), -side * half}));
        s.scene.movers.back().loop = true;
    }
    side_clutter(rng, s, 2);
    return s;
}

Scenario wall_ahead(Rng& rng) {
    Scenario s = base("wall-ahead", rng);
    s.description = "a wall 1.5-3 m ahead, across the path (turned up to 15 degrees)";
    s.scene.walls.push_back(wall(rng, rng.uniform(1.5, 3.0), rng.uniform(-15, 15) * kDeg));
    side_clutter(rng, s, 2);
    return s;
}

Scenario stairs_ahead(Rng& rng) {
    Scenario s = base("stairs-ahead", rng);
    s.description = "a flight of 3-6 steps 1.2-2.5 m ahead (riser 3-8 cm, tread 10-20 cm)";
    s.scene.stairs.push_back(stairs(rng, rng.uniform(1.2, 2.5)));
    side_clutter(rng, s, 2);
    return s;
}

Scenario slope_ahead(Rng& rng) {
    Scenario s = base("slope-ahead", rng);
    s.description = "a ramp of 6-20 degrees 1.2-2.5 m ahead";
    s.scene.slopes.push_back(slope(rng, rng.uniform(1.2, 2.5)));
    side_clutter(rng, s, 2);
    return s;
}

Scenario mixed_walk(Rng& rng) {
    Scenario s = base("mixed-walk", rng);
    s.description = "a longer walk: a person and a ball crossing, clutter, stairs then a wall further on";
    s.scene.movers.push_back(human(rng, 1, {rng.uniform(1.5, 2.5), 1.4}, {rng.uniform(1.5, 2.5), -1.8}));
    Mover ball;
    ball.id = 2;
    ball.kind = MoverKind::Ball;
    ball.height_m = rng.uniform(0.12, 0.25);
    const double bx = rng.uniform(2.0, 3.0);
    ball.path = {{bx, -1.8}, {bx + 0.3, 1.8}};
    ball.speed_mps = rng.uniform(0.4, 1.0);
    ball.start_time_s = rng.uniform(2.0, 5.0);
    ball.material = random_material(rng, SurfaceUse::Ball);
    ball.second_material = random_material(rng, SurfaceUse::Ball);
    s.scene.movers.push_back(ball);
    s.scene.stairs.push_back(stairs(rng, rng.uniform(3.2, 4.0)));
    Wall far = wall(rng, 0.0, rng.uniform(-10, 10) * kDeg);
    const Stairs& st = s.scene.stairs.back();
    far.centre = {st.start.x() + st.steps * st.tread_m + st.landing_m + rng.uniform(1.0, 2.0), 0.0};
    s.scene.walls.push_back(far);
    Wall side = wall(rng, 0.0, M_PI / 2);
    side.centre = {rng.uniform(1.0, 2.5), rng.chance(0.5) ? 1.2 : -1.2};
    side.width_m = rng.uniform(1.5, 3.0);
    s.scene.walls.push_back(side);
    side_clutter(rng, s, 4);
    s.turn_rate_rad_s = rng.uniform(-1.0, 1.0) * kDeg;
    return s;
}

Scenario corridor(Rng& rng) {
    Scenario s = base("corridor", rng);
    s.description =
        "a corridor 1-1.6 m wide ending in a wall 3.5-5 m ahead, a person walking towards the robot";
    const double half = rng.uniform(0.5, 0.8), end = rng.uniform(3.5, 5.0);
    const Material walls = random_material(rng, SurfaceUse::Wall);
    for (double side : {1.0, -1.0}) {
        Wall w;
        w.yaw = M_PI / 2;
        w.centre = {end / 2, side * (half + 0.05)};
        w.width_m = end + 1.0;
        w.height_m = rng.uniform(1.2, 2.0);
        w.material = walls;
        s.scene.walls.push_back(w);
    }
    Wall back = wall(rng, end, 0.0);
    back.centre.y() = 0.0;
    back.width_m = 2 * half + 0.3;
    back.material = rng.chance(0.5) ? walls : random_material(rng, SurfaceUse::Wall);
    s.scene.walls.push_back(back);
    s.scene.movers.push_back(
        human(rng, 1, {end - 0.4, rng.uniform(-0.2, 0.2)}, {1.0, rng.uniform(-0.2, 0.2)}));
    return s;
}

Scenario rolling_objects(Rng& rng) {
    Scenario s = base("rolling-objects", rng);
    s.description = "balls and a cart rolling across the floor ahead (non-human movers)";
    const int n = rng.integer(2, 3);
    for (int i = 0; i < n; ++i) {
        Mover m;
        m.id = i + 1;
        m.kind = i == 0 ? MoverKind::Cart : MoverKind::Ball;
        m.height_m = m.kind == MoverKind::Cart ? rng.uniform(0.2, 0.4) : rng.uniform(0.1, 0.3);
        const double x = rng.uniform(1.0, 2.5), side = rng.chance(0.5) ? 1.0 : -1.0;
        m.path = {{x, side * rng.uniform(0.6, 1.2)}, {x + rng.uniform(-0.5, 0.5), -side * 2.0}};
        m.speed_mps = rng.uniform(0.3, 1.0);
        m.start_time_s = rng.uniform(0.0, 0.5);
        m.material = random_material(rng, m.kind == MoverKind::Cart ? SurfaceUse::Box : SurfaceUse::Ball);
        m.second_material = random_material(rng, SurfaceUse::Ball);
        s.scene.movers.push_back(m);
    }
    side_clutter(rng, s, 2);
    return s;
}

using Builder = std::function<Scenario(Rng&)>;
const std::vector<std::pair<std::string, Builder>>& builders() {
    static const std::vector<std::pair<std::string, Builder>> b{
        {"open-floor", open_floor},     {"people-crossing", people_crossing}, {"wall-ahead", wall_ahead},
        {"stairs-ahead", stairs_ahead}, {"slope-ahead", slope_ahead},         {"mixed-walk", mixed_walk},
        {"corridor", corridor},         {"rolling-objects", rolling_objects}};
    return b;
}
}  // namespace

std::vector<std::string> builtin_scenarios() {
    std::vector<std::string> names;
    for (const auto& [name, fn] : builders()) names.push_back(name);
    return names;
}

Result<Scenario> builtin_scenario(const std::string& name, std::uint64_t seed) {
    for (const auto& [n, fn] : builders()) {
        if (n != name) continue;
        std::uint64_t name_hash = 1469598103934665603ULL;  // FNV-1a: portable, unlike std::hash
        for (char c : name) name_hash = (name_hash ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
        Rng rng(hash64(seed, streams::kScenario, name_hash));
        return fn(rng);
    }
    std::string known;
    for (const auto& n : builtin_scenarios()) known += (known.empty() ? "" : ", ") + n;
    return Error{"unknown scenario (built-in: " + known + "; or give a .json/.yml file)", name};
}

Result<Scenario> load_scenario(const std::string& name_or_path, std::uint64_t seed) {
    for (const auto& n : builtin_scenarios())
        if (n == name_or_path) return builtin_scenario(n, seed);
    const auto dot = name_or_path.rfind('.');
    if (dot != std::string::npos || name_or_path.find('/') != std::string::npos)
        return load_scenario_file(name_or_path, seed);
    return builtin_scenario(name_or_path, seed);
}

}  // namespace ers::sim
