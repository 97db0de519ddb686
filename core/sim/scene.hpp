#pragma once
// The simulated world's content: a floor plane and analytic primitives (walls, stairs, slopes, boxes) plus
// moving objects on paths. Everything the ray caster draws and the ground truth describes comes from here.
//   Scene s; s.walls.push_back({.centre = {1.5, 0}, .width_m = 2.0});
//
// World frame (metres, right-handed, REP-103): x forward (the robot's initial heading), y left, z up; the
// floor is z = 0. Yaw angles are radians about +z, 0 meaning "facing along +x".

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace ers::sim {

enum class TextureKind { Flat, Bricks, Tiles, Wood, Carpet, Concrete, Plaster, Noise, Image };

/// How a surface looks. Colours are BGR in [0, 1]; `scale_m` is the size of one texture period in metres.
struct Material {
    TextureKind texture = TextureKind::Concrete;
    cv::Vec3f colour{0.6f, 0.6f, 0.6f};
    cv::Vec3f second_colour{0.4f, 0.4f, 0.4f};  // mortar, grout, grain, noise contrast
    float scale_m = 0.25f;
    float contrast = 0.5f;   // 0 = flat colour, 1 = full texture contrast
    std::string image_path;  // for TextureKind::Image: tiled over the surface, scale_m per tile
    std::uint32_t seed = 0;  // procedural textures differ by seed
};

/// A vertical slab. `centre` is the middle of its base line on the floor; its face points along -heading
/// towards the robot when yaw = 0 (the face is the plane x = centre.x - thickness/2).
struct Wall {
    Eigen::Vector2d centre{2.0, 0.0};
    double yaw = 0.0;
    double width_m = 2.0;
    double height_m = 1.2;
    double thickness_m = 0.1;
    Material material;
};

/// A flight of `steps` steps going up along +heading. `start` is the middle of the first riser's foot.
/// Step i (0-based) occupies [i*tread, (i+1)*tread) along the heading and rises to (i+1)*riser; the top step
/// continues as a landing of `landing_m`.
struct Stairs {
    Eigen::Vector2d start{1.5, 0.0};
    double yaw = 0.0;
    int steps = 4;
    double riser_m = 0.05;
    double tread_m = 0.12;
    double width_m = 0.8;
    double landing_m = 0.5;
    Material tread_material;
    Material riser_material;
};

/// A ramp rising from the floor along +heading at `angle_deg` over `length_m` (along the floor), then a flat
/// top of `top_m`. `start` is the middle of its foot line.
struct Slope {
    Eigen::Vector2d start{1.5, 0.0};
    double yaw = 0.0;
    double angle_deg = 10.0;
    double length_m = 1.0;
    double width_m = 0.8;
    double top_m = 0.5;
    Material material;
};

/// Static clutter: an axis-aligned (in its own yaw) box standing on the floor.
struct Box {
    Eigen::Vector2d centre{1.0, 0.5};
    double yaw = 0.0;
    Eigen::Vector3d size_m{0.2, 0.2, 0.2};  // length (along yaw), width, height
    Material material;
};

enum class MoverKind { Human, Ball, Cart };

/// A moving object following a polyline at constant speed (looping or bouncing back at the end).
/// Humans have a body, head and swinging limbs scaled to `height_m`; a Ball is a sphere of
/// diameter height_m; a Cart is a box of height_m.
struct Mover {
    int id = 1;
    MoverKind kind = MoverKind::Human;
    std::vector<Eigen::Vector2d> path{{2.0, 1.5}, {2.0, -1.5}};
    double speed_mps = 0.6;
    double start_time_s = 0.0;  // before this it waits at path[0]
    bool loop = true;           // false: stop at the end
    double height_m = 0.9;      // a walking robot's world is small; people at 1.7 m fill the frame
    Material material;          // clothes / surface
    Material second_material;   // skin / trousers
};

/// Directional sun-like light plus ambient. Lambert shading; hard shadows are optional (they cost a ray).
struct Light {
    Eigen::Vector3d direction{-0.4, 0.3, -1.0};  // direction the light travels (world frame)
    double directional = 0.75;
    double ambient = 0.35;
    bool shadows = true;
};

struct Scene {
    Material floor;
    std::vector<Wall> walls;
    std::vector<Stairs> stairs;
    std::vector<Slope> slopes;
    std::vector<Box> boxes;
    std::vector<Mover> movers;
    Light light;
    cv::Vec3f sky_colour{0.85f, 0.8f, 0.75f};  // what rays that hit nothing see (a far backdrop)
};

}  // namespace ers::sim
