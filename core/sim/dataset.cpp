// Generation of the obstacle recogniser's training material (sim/dataset.hpp). Each item (one positive or
// one negative) is drawn from its own counter-based generator (seed, item index), so the data set is the
// same whatever the number of threads.
#include "sim/dataset.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <thread>

#include "sim/gait.hpp"
#include "sim/materials.hpp"
#include "sim/random.hpp"
#include "sim/renderer.hpp"
#include "sim/scene_truth.hpp"

namespace ers::sim {

namespace {
constexpr double kDeg = M_PI / 180.0;
constexpr int kAttempts = 12;

// Textures are built once per distinct material (renderer's texture cache, 512 entries): items draw their
// materials from a seeded pool of a few hundred instead of inventing new ones each time, which keeps the
// cache warm and generation fast while the looks still vary widely.
class MaterialPool {
  public:
    explicit MaterialPool(std::uint64_t seed, bool full = false) : full_(full) {
        Rng rng(seed, streams::kDataset);
        rng = rng.fork(0xfeedULL);
        const std::pair<SurfaceUse, int> sizes[] = {
            {SurfaceUse::Floor, 110},      {SurfaceUse::Wall, 110}, {SurfaceUse::StairsTread, 50},
            {SurfaceUse::StairsRiser, 50}, {SurfaceUse::Slope, 50}, {SurfaceUse::Box, 40},
            {SurfaceUse::Clothes, 16},     {SurfaceUse::Skin, 4},   {SurfaceUse::Ball, 10}};
        for (const auto& [use, n] : sizes)
            for (int i = 0; i < n; ++i) pool_[static_cast<int>(use)].push_back(random_material(rng, use));
    }
    Material pick(Rng& rng, SurfaceUse use) const {
        if (full_) return random_material(rng, use);
        return rng.pick(pool_[static_cast<int>(use)]);
    }

  private:
    bool full_ = false;
    std::vector<Material> pool_[9];
};

struct Item {
    DatasetFrame frame;
    DatasetCrop crop;
    bool ok = false;
};

SensorEffects random_effects(Rng& rng) {
    SensorEffects e;
    e.noise_sigma = rng.chance(0.8) ? rng.uniform(0.5, 5.0) : 0.0;
    e.motion_blur = rng.chance(0.6) ? rng.uniform(0.3, 2.0) : 0.0;
    e.exposure_s = 1.0 / 60;
    e.exposure_jitter = rng.uniform(0.0, 0.15);
    e.vignetting = rng.uniform(0.0, 0.45);
    e.jpeg_quality = rng.chance(0.6) ? rng.integer(40, 95) : 0;
    return e;
}

Mover random_person(const MaterialPool& pool, Rng& rng, int id) {
    Mover m;
    m.id = id;
    m.kind = rng.chance(0.75) ? MoverKind::Human : (rng.chance(0.5) ? MoverKind::Ball : MoverKind::Cart);
    m.height_m = m.kind == MoverKind::Human ? rng.uniform(0.6, 1.6) : rng.uniform(0.12, 0.4);
    const Eigen::Vector2d p(rng.uniform(0.8, 4.0), rng.uniform(-1.5, 1.5));
    const double h = rng.uniform(-M_PI, M_PI);
    m.path = {p, p + Eigen::Vector2d(std::cos(h), std::sin(h)) * 3.0};
    m.speed_mps = rng.uniform(0.0, 0.8);
    m.start_time_s = 0.0;
    m.material = pool.pick(rng, m.kind == MoverKind::Human ? SurfaceUse::Clothes : SurfaceUse::Ball);
    m.second_material = pool.pick(rng, m.kind == MoverKind::Human ? SurfaceUse::Skin : SurfaceUse::Ball);
    return m;
}

void add_clutter(const MaterialPool& pool, Rng& rng, Scene& scene, int max_boxes, double min_abs_y) {
    const int n = rng.integer(0, max_boxes);
    for (int i = 0; i < n; ++i) {
        Box b;
        const double side = rng.chance(0.5) ? 1.0 : -1.0;
        b.centre = {rng.uniform(0.5, 4.0), side * rng.uniform(min_abs_y, min_abs_y + 1.5)};
        b.yaw = rng.uniform(-M_PI, M_PI);
        b.size_m = {rng.uniform(0.08, 0.5), rng.uniform(0.08, 0.5), rng.uniform(0.05, 0.5)};
        b.material = pool.pick(rng, SurfaceUse::Box);
        scene.boxes.push_back(b);
    }
}

/// The camera: origin, heading near +x, height and pitch jitter, walking sway from a random gait phase.
CameraPose random_camera(Rng& rng, CameraPose* previous) {
    GaitParams g;
    const double scale = rng.uniform(0.0, 1.6);
    g.bob_m *= scale, g.sway_m *= scale, g.roll_deg *= scale, g.pitch_deg *= scale, g.yaw_deg *= scale;
    const Gait gait(g);
    const double t = rng.uniform(0.0, 4.0);
    const double height = rng.uniform(0.33, 0.6);
    const double pitch = rng.uniform(4.0, 24.0) * kDeg;
    const double yaw = rng.uniform(-5.0, 5.0) * kDeg;
    auto pose_at = [&](double tt) {
        const HeadOffset o = gait.head_offset(tt);
        CameraPose p;
        p.position = {o.position_m.x(), o.position_m.y(), height + o.position_m.z()};
        p.roll = o.roll;
        p.pitch = pitch + o.pitch;
        p.yaw = yaw + o.yaw;
        return p;
    };
    if (previous) *previous = pose_at(t - 1.0 / 60);
    return pose_at(t);
}

bool striped(const Material& m) {
    return m.texture == TextureKind::Wood || m.texture == TextureKind::Bricks ||
           m.texture == TextureKind::Tiles || m.texture == TextureKind::Noise;
}

void place_obstacle(const MaterialPool& pool, Rng& rng, ObstacleClass cls, Scene& scene, bool hard) {
    const double d = rng.uniform(0.3, 3.0);
    const double yaw = rng.uniform(-35.0, 35.0) * kDeg;
    const double lateral = rng.uniform(-0.5, 0.5) * std::min(1.0, d);
    const Eigen::Vector2d near(d, lateral);
    if (cls == ObstacleClass::Wall) {
        Wall w;
        w.yaw = yaw;
        w.thickness_m = rng.uniform(0.05, 0.3);
        w.centre = near + 0.5 * w.thickness_m * Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
        w.width_m = rng.uniform(0.6, 4.0);
        w.height_m = rng.uniform(0.4, 2.5);
        w.material = pool.pick(rng, SurfaceUse::Wall);
        scene.walls.push_back(w);
    } else if (cls == ObstacleClass::Stairs) {
        Stairs s;
        s.start = near;
        s.yaw = yaw;
        s.steps = rng.integer(2, 8);
        const bool full_size = rng.chance(0.35);  // people's stairs as well as the robot's small ones
        s.riser_m = full_size ? rng.uniform(0.12, 0.19) : rng.uniform(0.025, 0.10);
        s.tread_m = full_size ? rng.uniform(0.24, 0.34) : rng.uniform(0.08, 0.22);
        s.width_m = rng.uniform(0.5, 2.2);
        s.landing_m = rng.uniform(0.2, 1.2);
        s.tread_material = pool.pick(rng, SurfaceUse::StairsTread);
        s.riser_material = rng.chance(0.5) ? s.tread_material : pool.pick(rng, SurfaceUse::StairsRiser);
        if (hard) {  // a low riser, tread and riser of one material
            s.riser_m = rng.uniform(0.025, 0.05);
            s.tread_m = rng.uniform(std::max(0.08, s.riser_m / 0.4), 0.2);
            s.riser_material = s.tread_material;
        }
        scene.stairs.push_back(s);
    } else {
        Slope s;
        s.start = near;
        s.yaw = yaw;
        s.angle_deg = rng.uniform(5.0, 28.0);
        s.length_m = rng.uniform(0.5, 2.5);
        s.width_m = rng.uniform(0.5, 2.2);
        s.top_m = rng.uniform(0.2, 1.0);
        s.material = pool.pick(rng, SurfaceUse::Slope);
        for (int k = 0; hard && k < 16 && !striped(s.material); ++k)
            s.material = pool.pick(rng, SurfaceUse::Slope);
        scene.slopes.push_back(s);
    }
}

cv::Mat grey_crop(const cv::Mat& image, cv::Rect box, int window) {
    cv::Mat grey;
    cv::cvtColor(image(box), grey, cv::COLOR_BGR2GRAY);
    cv::Mat out;
    cv::resize(grey, out, cv::Size(window, window), 0, 0,
               box.width > window ? cv::INTER_AREA : cv::INTER_LINEAR);
    return out;
}

/// A square box around `roi` (side = its longer edge, at least `min_side`), moved inside the image.
cv::Rect square_around(const cv::Rect& roi, cv::Size size, int min_side) {
    int side = std::max({roi.width, roi.height, min_side});
    side = std::min({side, size.width, size.height});
    int x = roi.x + roi.width / 2 - side / 2, y = roi.y + roi.height / 2 - side / 2;
    x = std::clamp(x, 0, size.width - side);
    y = std::clamp(y, 0, size.height - side);
    return {x, y, side, side};
}

Item make_positive(const MaterialPool& pool, const DatasetParams& p, ObstacleClass cls, Rng rng) {
    Item item;
    const CameraIntrinsics K =
        CameraIntrinsics::from_hfov(p.frame_size.width, p.frame_size.height, rng.uniform(50.0, 64.0));
    const int min_pixels = std::max(200, p.frame_size.area() / 150);
    // Drawn apart from the item's generator so that hard_looks = 0 leaves every item as it was.
    const bool hard = p.hard_looks > 0 && cls != ObstacleClass::Wall &&
                      rng.fork(0x4a7dULL).uniform(0.0, 1.0) < p.hard_looks;
    // The same for a lined ramp: its own fork, so slope_lined = 0 draws nothing new.
    const bool lined = p.slope_lined > 0 && cls == ObstacleClass::Slope &&
                       rng.fork(0x11edULL).uniform(0.0, 1.0) < p.slope_lined;
    for (int attempt = 0; attempt < kAttempts; ++attempt) {
        Rng r = rng.fork(static_cast<std::uint64_t>(attempt));
        Scene scene;
        scene.floor = pool.pick(r, SurfaceUse::Floor);
        scene.light = random_light(r, 0.75);
        scene.sky_colour = random_sky(r);
        place_obstacle(pool, r, cls, scene, hard);
        if (lined) {
            Rng lr = r.fork(0x11edULL);
            for (Slope& sl : scene.slopes) sl.material = lined_material(lr);
        }
        add_clutter(pool, r, scene, 3, 0.9);
        if (r.chance(0.2)) scene.movers.push_back(random_person(pool, r, 1));
        CameraPose previous;
        const CameraPose pose = random_camera(r, &previous);
        const SensorEffects effects = random_effects(r);
        Renderer renderer(scene, K);
        RenderedFrame f =
            renderer.render(pose, 0.0, effects, effects.motion_blur > 0 ? &previous : nullptr, r.next());
        ObstacleTruth truth = describe_obstacle(scene, cls, 0, pose, pose.yaw, f.labels);
        const cv::Rect roi(truth.roi[0], truth.roi[1], truth.roi[2], truth.roi[3]);
        const int pixels = static_cast<int>(truth.visible_fraction * p.frame_size.area() + 0.5);
        if (pixels < min_pixels || roi.width < p.window || roi.height < p.window / 2) continue;
        item.frame.image = f.image.clone();  // render() reuses per-thread buffers
        item.frame.cls = cls;
        item.frame.roi = roi;
        item.frame.truth = truth;
        item.crop.image = grey_crop(f.image, square_around(roi, p.frame_size, p.window), p.window);
        item.crop.cls = cls;
        item.ok = true;
        return item;
    }
    return item;
}

Item make_negative(const MaterialPool& pool, const DatasetParams& p, Rng rng) {
    Item item;
    const CameraIntrinsics K =
        CameraIntrinsics::from_hfov(p.frame_size.width, p.frame_size.height, rng.uniform(50.0, 64.0));
    Scene scene;
    scene.floor = pool.pick(rng, SurfaceUse::Floor);
    scene.light = random_light(rng, 0.75);
    scene.sky_colour = random_sky(rng);
    add_clutter(pool, rng, scene, 6, 0.0);
    const int people = rng.chance(0.4) ? rng.integer(1, 2) : 0;
    for (int i = 0; i < people; ++i) scene.movers.push_back(random_person(pool, rng, i + 1));
    CameraPose previous;
    const CameraPose pose = random_camera(rng, &previous);
    const SensorEffects effects = random_effects(rng);
    Renderer renderer(scene, K);
    RenderedFrame f =
        renderer.render(pose, 0.0, effects, effects.motion_blur > 0 ? &previous : nullptr, rng.next());
    // Half of the crops centre on clutter or a person when one shows, the others anywhere below the horizon.
    cv::Rect box;
    std::vector<cv::Rect> things;
    for (std::size_t i = 0; i < scene.boxes.size(); ++i) {
        int n = 0;
        const auto b = label_box(f.labels, static_cast<std::uint16_t>(label::kBoxBase + i), &n);
        if (n > 100) things.push_back({b[0], b[1], b[2], b[3]});
    }
    for (const Mover& m : scene.movers) {
        int n = 0;
        const auto b = label_box(f.labels, static_cast<std::uint16_t>(label::kMoverBase + m.id), &n);
        if (n > 100) things.push_back({b[0], b[1], b[2], b[3]});
    }
    const cv::Size size = p.frame_size;
    if (!things.empty() && rng.chance(0.5)) {
        const cv::Rect t = rng.pick(things);
        const int grow = static_cast<int>(std::max(t.width, t.height) * rng.uniform(0.0, 0.6));
        box =
            square_around({t.x - grow / 2, t.y - grow / 2, t.width + grow, t.height + grow}, size, p.window);
    } else {
        const int max_side = std::min(size.width, size.height);
        const int side = rng.integer(std::min(max_side, p.window * 2), max_side);
        const int x = rng.integer(0, size.width - side);
        const int y = rng.integer(std::min(size.height - side, size.height / 4), size.height - side);
        box = {x, y, side, side};
    }
    item.frame.image = f.image.clone();  // render() reuses per-thread buffers
    item.frame.cls = ObstacleClass::None;
    item.crop.image = grey_crop(f.image, box, p.window);
    item.crop.cls = ObstacleClass::None;
    item.ok = true;
    return item;
}
}  // namespace

Dataset generate_dataset(const DatasetParams& params) {
    DatasetParams p = params;
    p.per_class = std::max(0, p.per_class);
    p.window = std::max(8, p.window);
    const int negatives = p.negatives_per_class > 0 ? p.negatives_per_class : 2 * p.per_class;
    const int total = 3 * p.per_class + negatives;
    const ObstacleClass classes[3] = {ObstacleClass::Wall, ObstacleClass::Slope, ObstacleClass::Stairs};
    std::vector<Item> items(static_cast<std::size_t>(total));
    const Rng root(p.seed, streams::kDataset);
    const MaterialPool pool(p.seed, p.full_materials);
    std::atomic<int> next{0};
    auto worker = [&] {
        for (int i = next++; i < total; i = next++) {
            const Rng rng = root.fork(static_cast<std::uint64_t>(i));
            items[static_cast<std::size_t>(i)] = i < 3 * p.per_class
                                                     ? make_positive(pool, p, classes[i / p.per_class], rng)
                                                     : make_negative(pool, p, rng);
        }
    };
    unsigned threads = p.threads > 0 ? static_cast<unsigned>(p.threads) : std::thread::hardware_concurrency();
    threads = std::clamp(threads, 1u, 64u);
    std::vector<std::thread> workers;
    for (unsigned t = 1; t < threads; ++t) workers.emplace_back(worker);
    worker();
    for (auto& t : workers) t.join();

    Dataset d;
    d.window = p.window;
    for (Item& it : items) {
        if (!it.ok) continue;
        it.crop.frame = static_cast<int>(d.frames.size());
        d.frames.push_back(std::move(it.frame));
        d.crops.push_back(std::move(it.crop));
    }
    return d;
}

}  // namespace ers::sim
