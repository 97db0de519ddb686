// The ray-casting renderer (sim/renderer.hpp): geometry lands where the camera model says, depth is exact,
// labels name the primitive, cast_ray hits what it should, movers follow their paths, output is
// deterministic, each sensor effect acts only when its strength is non-zero, bad textures do not crash.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/renderer.hpp"

namespace {

using namespace ers::sim;
using ers::CameraIntrinsics;
using ers::CameraPose;

constexpr double kPitch = 12.0 * M_PI / 180.0;

CameraPose head_pose() {
    CameraPose p;
    p.position = {0.0, 0.0, 0.45};
    p.pitch = kPitch;
    return p;
}

Scene wall_scene(double distance) {
    Scene s;
    Wall w;
    w.thickness_m = 0.1;
    w.centre = {distance + w.thickness_m / 2, 0.0};  // face at x = distance
    w.width_m = 3.0;
    w.height_m = 1.2;
    w.material.texture = TextureKind::Bricks;
    s.walls.push_back(w);
    return s;
}

Scene busy_scene() {
    Scene s;
    s.floor.texture = TextureKind::Tiles;
    s.walls = wall_scene(3.0).walls;
    Stairs st;
    st.start = {1.2, -0.5};
    st.steps = 5;
    st.tread_material.texture = TextureKind::Wood;
    s.stairs.push_back(st);
    Slope sl;
    sl.start = {1.2, 0.6};
    sl.width_m = 0.5;
    sl.material.texture = TextureKind::Carpet;
    s.slopes.push_back(sl);
    Box b;
    b.centre = {0.9, 0.0};
    b.material.texture = TextureKind::Concrete;
    s.boxes.push_back(b);
    Mover h;
    h.id = 7;
    h.path = {{2.0, 1.0}, {2.0, -1.0}};
    s.movers.push_back(h);
    Mover ball;
    ball.id = 8;
    ball.kind = MoverKind::Ball;
    ball.height_m = 0.2;
    ball.path = {{1.5, 0.8}, {1.5, -0.8}};
    s.movers.push_back(ball);
    return s;
}

bool same_bytes(const cv::Mat& a, const cv::Mat& b) {
    return a.size() == b.size() && a.type() == b.type() &&
           std::equal(a.datastart, a.dataend, b.datastart, b.dataend);
}

TEST(Renderer, OutputsHaveTheRequestedSizeAndTypes) {
    const Scene s = busy_scene();
    const Renderer r(s, CameraIntrinsics::from_hfov(160, 100));
    const RenderedFrame f = r.render(head_pose(), 0.0, SensorEffects::none());
    EXPECT_EQ(f.image.size(), cv::Size(160, 100));
    EXPECT_EQ(f.image.type(), CV_8UC3);
    EXPECT_EQ(f.depth.type(), CV_32FC1);
    EXPECT_EQ(f.labels.type(), CV_16UC1);
}

TEST(Renderer, WallBaseIsAtThePredictedRowAndDepthIsExact) {
    const double distance = 1.5;
    const Scene s = wall_scene(distance);
    const auto k = CameraIntrinsics::from_hfov(320, 240, 56.0);
    const CameraPose pose = head_pose();
    const RenderedFrame f = Renderer(s, k).render(pose, 0.0, SensorEffects::none());
    const double base_v = k.project(pose.world_to_camera({distance, 0.0, 0.0})).y;
    const int col = k.width / 2;
    int first_floor_row = -1;
    for (int y = 1; y < k.height; ++y)
        if (f.labels.at<std::uint16_t>(y - 1, col) == label::kWallBase &&
            f.labels.at<std::uint16_t>(y, col) == label::kFloor)
            first_floor_row = y;
    ASSERT_GE(first_floor_row, 0) << "no wall-to-floor edge in the centre column";
    EXPECT_NEAR(first_floor_row, base_v, 1.0);
    // Depth along the optical axis at wall pixels equals the geometry of the ray meeting the plane x = 1.5.
    const Eigen::Matrix3d r = pose.world_from_camera();
    for (int y : {first_floor_row - 1, first_floor_row - 30, 20}) {
        const Eigen::Vector3d ray = k.ray(col + 0.5, y + 0.5);  // camera z = 1
        const Eigen::Vector3d d = r * ray;
        const double t = (distance - pose.position.x()) / d.x();
        ASSERT_EQ(f.labels.at<std::uint16_t>(y, col), label::kWallBase) << "row " << y;
        EXPECT_NEAR(f.depth.at<float>(y, col), t, 1e-3 * t) << "row " << y;
    }
    // Floor depth below the wall: the ray meets z = 0.
    const int y = k.height - 1;
    const Eigen::Vector3d d = r * k.ray(col + 0.5, y + 0.5);
    EXPECT_NEAR(f.depth.at<float>(y, col), -pose.position.z() / d.z(), 1e-4);
}

TEST(Renderer, SkyHasInfiniteDepthAndNoLabel) {
    const Scene s;  // floor only
    CameraPose up = head_pose();
    up.pitch = -0.2;  // looking up: the horizon crosses the image
    const RenderedFrame f =
        Renderer(s, CameraIntrinsics::from_hfov(64, 48)).render(up, 0.0, SensorEffects::none());
    EXPECT_TRUE(std::isinf(f.depth.at<float>(0, 32)));
    EXPECT_EQ(f.labels.at<std::uint16_t>(0, 32), label::kNothing);
    EXPECT_EQ(f.labels.at<std::uint16_t>(47, 32), label::kFloor);
}

TEST(Renderer, LabelsMarkEachPrimitiveWhereItProjects) {
    const Scene s = busy_scene();
    const auto k = CameraIntrinsics::from_hfov(320, 240);
    const CameraPose pose = head_pose();
    const RenderedFrame f = Renderer(s, k).render(pose, 0.0, SensorEffects::none());
    auto label_at = [&](const Eigen::Vector3d& world) {
        const cv::Point2d px = k.project(pose.world_to_camera(world));
        return f.labels.at<std::uint16_t>(static_cast<int>(px.y), static_cast<int>(px.x));
    };
    EXPECT_EQ(label_at({0.9, 0.0, 0.1}), label::kBoxBase + 0);       // box front face centre
    EXPECT_EQ(label_at({1.2, -0.5, 0.02}), label::kStairsBase + 0);  // first riser
    EXPECT_EQ(label_at({1.7, 0.6, 0.5 * std::tan(10 * M_PI / 180)}),
              label::kSlopeBase + 0);                               // on the incline
    EXPECT_EQ(label_at({1.99, 1.0, 0.45}), label::kMoverBase + 7);  // the human's torso at path[0]
    EXPECT_EQ(label_at({3.0, -1.2, 0.6}), label::kWallBase + 0);
    EXPECT_EQ(label_at({1.0, 0.4, 0.0}), label::kFloor);
}

TEST(Renderer, CastRayHitsWallFloorStairsSlopeAndMovers) {
    const Scene s = busy_scene();
    RayHit h = cast_ray(s, 0.0, {0.0, 1.5, 0.3}, {1.0, 0.0, 0.0});
    EXPECT_EQ(h.label, label::kWallBase);
    EXPECT_NEAR(h.distance_m, 3.0, 1e-4);
    EXPECT_NEAR(h.normal.x(), -1.0, 1e-6);
    h = cast_ray(s, 0.0, {0.0, 0.0, 0.3}, {0.0, 0.0, -2.0});  // direction need not be unit
    EXPECT_EQ(h.label, label::kFloor);
    EXPECT_NEAR(h.distance_m, 0.3, 1e-6);
    EXPECT_TRUE(std::isinf(cast_ray(s, 0.0, {0.0, 0.0, 0.3}, {0.0, 0.0, 1.0}).distance_m));
    // Stairs: below the first riser height the first riser, above it the second.
    h = cast_ray(s, 0.0, {0.0, -0.5, 0.03}, {1.0, 0.0, 0.0});
    EXPECT_EQ(h.label, label::kStairsBase);
    EXPECT_NEAR(h.distance_m, 1.2, 1e-4);
    h = cast_ray(s, 0.0, {0.0, -0.5, 0.07}, {1.0, 0.0, 0.0});
    EXPECT_NEAR(h.distance_m, 1.2 + 0.12, 1e-4);
    // Slope: straight down onto the incline, 0.4 m past its foot.
    h = cast_ray(s, 0.0, {1.6, 0.6, 1.0}, {0.0, 0.0, -1.0});
    EXPECT_EQ(h.label, label::kSlopeBase);
    EXPECT_NEAR(h.point.z(), 0.4 * std::tan(10 * M_PI / 180), 1e-4);
    // Ball of diameter 0.2 at (1.5, 0.8) at t = 0: hit from the side at its equator.
    h = cast_ray(s, 0.0, {1.0, 0.8, 0.1}, {1.0, 0.0, 0.0});
    EXPECT_EQ(h.label, label::kMoverBase + 8);
    EXPECT_NEAR(h.distance_m, 0.4, 1e-4);
    // Max distance: the wall beyond it is not reported.
    EXPECT_TRUE(std::isinf(cast_ray(s, 0.0, {0.0, 1.5, 0.3}, {1.0, 0.0, 0.0}, 2.0).distance_m));
}

TEST(Renderer, MoverPositionFollowsItsPathAtConstantSpeed) {
    Mover m;
    m.path = {{0.0, 0.0}, {2.0, 0.0}};
    m.speed_mps = 1.0;
    m.loop = false;
    m.start_time_s = 1.0;
    double heading = 9;
    EXPECT_NEAR((mover_position(m, 0.5, &heading) - Eigen::Vector2d(0, 0)).norm(), 0.0, 1e-12);  // waiting
    EXPECT_NEAR(heading, 0.0, 1e-12);
    EXPECT_NEAR((mover_position(m, 2.0) - Eigen::Vector2d(1, 0)).norm(), 0.0, 1e-12);
    EXPECT_NEAR((mover_position(m, 9.0) - Eigen::Vector2d(2, 0)).norm(), 0.0, 1e-12);  // stopped at the end
    m.loop = true;  // closed path: 2 m out, 2 m back
    EXPECT_NEAR((mover_position(m, 1.0 + 3.0, &heading) - Eigen::Vector2d(1, 0)).norm(), 0.0, 1e-12);
    EXPECT_NEAR(std::abs(heading), M_PI, 1e-12);
    EXPECT_NEAR((mover_position(m, 1.0 + 4.5) - Eigen::Vector2d(0.5, 0)).norm(), 0.0, 1e-9);
    m.path = {{1.0, 2.0}};
    EXPECT_NEAR((mover_position(m, 5.0) - Eigen::Vector2d(1, 2)).norm(), 0.0, 1e-12);
}

TEST(Renderer, WalkingHumanMovesItsLimbs) {
    Scene s;
    Mover h;
    h.id = 3;
    h.path = {{1.5, 0.0}, {1.5, 0.0001}};  // walks on the spot (almost): only the limbs move
    h.speed_mps = 0.5;
    s.movers.push_back(h);
    const Renderer r(s, CameraIntrinsics::from_hfov(160, 120));
    const cv::Mat a = r.render(head_pose(), 0.0, SensorEffects::none()).labels;
    h.path = {{1.5, 0.0}, {1.5, 2.0}};
    s.movers[0] = h;
    const cv::Mat b = r.render(head_pose(), 0.0, SensorEffects::none()).labels;
    const cv::Mat c = r.render(head_pose(), 0.36, SensorEffects::none()).labels;  // a quarter walking cycle
    EXPECT_GT(cv::countNonZero(a == label::kMoverBase + 3), 100);
    EXPECT_GT(cv::countNonZero(b != c), 20) << "limbs did not swing";
}

TEST(Renderer, SameInputsGiveIdenticalBytes) {
    const Scene s = busy_scene();
    const Renderer r(s, CameraIntrinsics::from_hfov(160, 120));
    CameraPose prev = head_pose();
    prev.yaw = 0.01;
    const RenderedFrame a = r.render(head_pose(), 0.4, SensorEffects::all(), &prev, 42);
    const RenderedFrame b = r.render(head_pose(), 0.4, SensorEffects::all(), &prev, 42);
    EXPECT_TRUE(same_bytes(a.image, b.image));
    EXPECT_TRUE(same_bytes(a.depth, b.depth));
    EXPECT_TRUE(same_bytes(a.labels, b.labels));
    const RenderedFrame c = r.render(head_pose(), 0.4, SensorEffects::all(), &prev, 43);
    EXPECT_FALSE(same_bytes(a.image, c.image)) << "noise does not depend on the seed";
    EXPECT_TRUE(same_bytes(a.depth, c.depth));
}

TEST(Renderer, EachEffectChangesTheImageOnlyWhenItsStrengthIsNonZero) {
    const Scene s = busy_scene();
    const Renderer r(s, CameraIntrinsics::from_hfov(160, 120));
    CameraPose prev = head_pose();
    prev.yaw = 0.02;
    prev.pitch += 0.01;
    const cv::Mat clean = r.render(head_pose(), 0.0, SensorEffects::none(), &prev, 1).image.clone();
    auto with = [&](auto set) {
        SensorEffects e = SensorEffects::none();
        set(e);
        return r.render(head_pose(), 0.0, e, &prev, 1).image.clone();
    };
    const std::vector<std::pair<const char*, cv::Mat>> on = {
        {"noise", with([](SensorEffects& e) { e.noise_sigma = 3.0; })},
        {"motion blur", with([](SensorEffects& e) { e.motion_blur = 1.0; })},
        {"exposure jitter", with([](SensorEffects& e) { e.exposure_jitter = 0.2; })},
        {"vignetting", with([](SensorEffects& e) { e.vignetting = 0.3; })},
        {"jpeg", with([](SensorEffects& e) { e.jpeg_quality = 30; })},
    };
    for (const auto& [name, img] : on) EXPECT_FALSE(same_bytes(img, clean)) << name << " had no effect";
    SensorEffects zero = SensorEffects::none();
    zero.exposure_s = 0.1;  // exposure alone blurs nothing
    EXPECT_TRUE(same_bytes(r.render(head_pose(), 0.0, zero, &prev, 1).image, clean));
    // Blur follows camera motion: none when the camera did not move.
    CameraPose same = head_pose();
    SensorEffects blur = SensorEffects::none();
    blur.motion_blur = 1.0;
    EXPECT_TRUE(same_bytes(r.render(head_pose(), 0.0, blur, &same, 1).image, clean));
    // Vignetting darkens the corners, not the centre.
    const cv::Mat& vig = on[3].second;
    EXPECT_LT(cv::sum(vig(cv::Rect(0, 0, 10, 10)))[1], cv::sum(clean(cv::Rect(0, 0, 10, 10)))[1]);
}

TEST(Renderer, MissingTextureImageFallsBackToFlatColour) {
    Scene s = wall_scene(1.0);
    s.walls[0].material.texture = TextureKind::Image;
    s.walls[0].material.image_path = "/nonexistent/dir/no-such-texture.png";
    s.walls[0].material.colour = {0.2f, 0.4f, 0.8f};
    s.light.shadows = false;
    const RenderedFrame f =
        Renderer(s, CameraIntrinsics::from_hfov(64, 48)).render(head_pose(), 0.0, SensorEffects::none());
    const cv::Vec3b c = f.image.at<cv::Vec3b>(10, 32);
    ASSERT_EQ(f.labels.at<std::uint16_t>(10, 32), label::kWallBase);
    // Lit by the ambient term plus the Lambert term of the light on the face: flat, no pattern.
    EXPECT_EQ(c, f.image.at<cv::Vec3b>(12, 30));
    EXPECT_GT(c[2], c[0]);  // red channel (0.8) brighter than blue (0.2)
}

TEST(Renderer, ShadowsDarkenTheFloorBehindABox) {
    Scene s;
    s.floor.texture = TextureKind::Flat;
    Box b;
    b.centre = {1.5, 0.0};
    b.size_m = {0.3, 0.3, 0.3};
    s.boxes.push_back(b);
    s.light.direction = {0.0, 1.0, -1.0};  // towards +y, down at 45 degrees: the shadow lies left of the box
    const auto k = CameraIntrinsics::from_hfov(160, 120);
    CameraPose pose = head_pose();
    pose.position.z() = 1.0;
    pose.pitch = 0.5;
    const Eigen::Vector3d shadowed(1.5, 0.3, 0.0), lit(1.5, 0.8, 0.0);
    auto grey = [&](const Scene& sc, const Eigen::Vector3d& w) {
        const RenderedFrame f = Renderer(sc, k).render(pose, 0.0, SensorEffects::none());
        const cv::Point2d px = k.project(pose.world_to_camera(w));
        return f.image.at<cv::Vec3b>(static_cast<int>(px.y), static_cast<int>(px.x))[1];
    };
    EXPECT_LT(grey(s, shadowed) + 20, grey(s, lit));
    s.light.shadows = false;
    EXPECT_EQ(grey(s, shadowed), grey(s, lit));
}

}  // namespace
