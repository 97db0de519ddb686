// Obstacle training data: counts, shapes, determinism across threads, write/read (sim/dataset.hpp).
#include <gtest/gtest.h>

#include <filesystem>

#include "sim/dataset.hpp"
#include "sim/materials.hpp"
#include "sim/scenario.hpp"

using namespace ers::sim;

namespace {
DatasetParams small(int threads) {
    DatasetParams p;
    p.per_class = 4;
    p.window = 25;
    p.frame_size = {160, 120};
    p.seed = 9;
    p.threads = threads;
    return p;
}
}  // namespace

TEST(Dataset, CountsShapesAndRois) {
    const Dataset d = generate_dataset(small(2));
    int counts[4] = {0, 0, 0, 0};
    for (const auto& c : d.crops) {
        ++counts[static_cast<int>(c.cls)];
        EXPECT_EQ(c.image.type(), CV_8UC1);
        EXPECT_EQ(c.image.size(), cv::Size(25, 25));
        ASSERT_GE(c.frame, 0);
        EXPECT_EQ(d.frames[static_cast<std::size_t>(c.frame)].cls, c.cls);
    }
    EXPECT_EQ(counts[static_cast<int>(ObstacleClass::Wall)], 4);
    EXPECT_EQ(counts[static_cast<int>(ObstacleClass::Slope)], 4);
    EXPECT_EQ(counts[static_cast<int>(ObstacleClass::Stairs)], 4);
    EXPECT_EQ(counts[static_cast<int>(ObstacleClass::None)],
              8);  // twice per class, as the paper's 1000 : 500
    for (const auto& f : d.frames) {
        EXPECT_EQ(f.image.size(), cv::Size(160, 120));
        if (f.cls == ObstacleClass::None) continue;
        EXPECT_GT(f.roi.area(), 0);
        EXPECT_EQ(f.truth.cls, f.cls);
        EXPECT_GE(f.truth.distance_m, 0.2);
        EXPECT_LE(f.truth.distance_m, 3.5);
    }
}

TEST(Dataset, SameSeedSameDataWhateverTheThreads) {
    const Dataset a = generate_dataset(small(1)), b = generate_dataset(small(3));
    ASSERT_EQ(a.crops.size(), b.crops.size());
    for (std::size_t i = 0; i < a.crops.size(); ++i)
        EXPECT_EQ(cv::norm(a.crops[i].image, b.crops[i].image, cv::NORM_INF), 0.0) << i;
    // Crops differ from one another (the views really vary).
    EXPECT_GT(cv::norm(a.crops[0].image, a.crops[1].image, cv::NORM_L1), 0.0);
}

TEST(Dataset, WriteAndReadBack) {
    const Dataset d = generate_dataset(small(2));
    const auto dir = (std::filesystem::temp_directory_path() / "ers_test_dataset").string();
    std::filesystem::remove_all(dir);
    ASSERT_TRUE(write_dataset(d, dir).ok());
    EXPECT_TRUE(std::filesystem::exists(dir + "/crops/stairs"));
    auto back = read_dataset(dir);
    ASSERT_TRUE(back.ok()) << back.error().what();
    ASSERT_EQ(back->crops.size(), d.crops.size());
    ASSERT_EQ(back->frames.size(), d.frames.size());
    EXPECT_EQ(back->window, 25);
    for (std::size_t i = 0; i < d.crops.size(); ++i) {
        EXPECT_EQ(back->crops[i].cls, d.crops[i].cls);
        EXPECT_EQ(cv::norm(back->crops[i].image, d.crops[i].image, cv::NORM_INF), 0.0);  // PNG is lossless
    }
    EXPECT_EQ(back->frames[0].roi, d.frames[0].roi);
    EXPECT_FALSE(read_dataset(dir + "/missing").ok());
}

TEST(Dataset, HardLooksAndFullMaterialsLeaveTheDefaultAlone) {
    DatasetParams p = small(2);
    const Dataset base = generate_dataset(p);
    p.hard_looks = 1.0;
    const Dataset hard = generate_dataset(p);
    ASSERT_EQ(base.frames.size(), hard.frames.size());
    int stairs = 0;
    for (std::size_t i = 0; i < hard.frames.size(); ++i) {
        const auto& f = hard.frames[i];
        if (f.cls == ObstacleClass::Wall || f.cls == ObstacleClass::None) {  // walls, negatives unchanged
            EXPECT_EQ(cv::norm(f.image, base.frames[i].image, cv::NORM_INF), 0.0) << i;
        }
        if (f.cls != ObstacleClass::Stairs) continue;
        ++stairs;
        EXPECT_LE(f.truth.riser_m, 0.05 + 1e-9) << i;  // low risers only
        EXPECT_LE(f.truth.riser_m / f.truth.tread_m, 0.4 + 1e-9) << i;
    }
    EXPECT_EQ(stairs, 4);
    p.hard_looks = 0.0;
    p.full_materials = true;
    const Dataset full = generate_dataset(p);
    ASSERT_EQ(full.frames.size(), base.frames.size());
    EXPECT_GT(cv::norm(full.frames[0].image, base.frames[0].image, cv::NORM_L1), 0.0);
    p.threads = 1;  // still the same whatever the threads
    const Dataset full1 = generate_dataset(p);
    for (std::size_t i = 0; i < full.frames.size(); ++i)
        EXPECT_EQ(cv::norm(full.frames[i].image, full1.frames[i].image, cv::NORM_INF), 0.0) << i;
}

// Session 25 (rec32): training ramps of planks or bricks (ers train --slope-lined).
TEST(Dataset, SlopeLinedChangesTheRampsOnly) {
    DatasetParams p = small(2);
    const Dataset base = generate_dataset(p);
    p.slope_lined = 1.0;
    const Dataset lined = generate_dataset(p);
    ASSERT_EQ(base.frames.size(), lined.frames.size());
    int slopes = 0, changed = 0;
    for (std::size_t i = 0; i < lined.frames.size(); ++i) {
        const auto& f = lined.frames[i];
        ASSERT_EQ(f.cls, base.frames[i].cls);
        const double diff = cv::norm(f.image, base.frames[i].image, cv::NORM_INF);
        if (f.cls != ObstacleClass::Slope) {
            EXPECT_EQ(diff, 0.0) << i;  // walls, stairs, negatives as before
            continue;
        }
        ++slopes;
        changed += diff > 0;
    }
    EXPECT_EQ(slopes, 4);
    EXPECT_GE(changed, 3);  // a pooled material may already be wood or bricks, never all four alike
}

TEST(Dataset, LineSlopesGivesPlanksOrBricksWithItsShare) {
    auto s = load_scenario("slope-ahead", 900001100);  // an evaluation stream's draw
    ASSERT_TRUE(s.ok());
    ASSERT_EQ(s->scene.slopes.size(), 1u);
    const Material before = s->scene.slopes[0].material;
    Scene none = s->scene;
    Rng r0(1, 0x11edULL);
    EXPECT_FALSE(line_slopes(none, r0, 0.0));  // share 0: nothing drawn, nothing changed
    EXPECT_EQ(none.slopes[0].material.seed, before.seed);
    EXPECT_EQ(r0.next(), Rng(1, 0x11edULL).next());
    int lined = 0, wood = 0;
    for (std::uint64_t seed = 0; seed < 400; ++seed) {
        Scene scene = s->scene;
        Rng rng(seed, 0x11edULL);
        const bool did = line_slopes(scene, rng, 0.5);
        const TextureKind t = scene.slopes[0].material.texture;
        if (!did) {
            EXPECT_EQ(scene.slopes[0].material.seed, before.seed) << seed;
            continue;
        }
        ++lined;
        EXPECT_TRUE(t == TextureKind::Wood || t == TextureKind::Bricks) << seed;
        wood += t == TextureKind::Wood;
    }
    EXPECT_GT(lined, 160);
    EXPECT_LT(lined, 240);
    EXPECT_GT(wood, lined / 3);
    EXPECT_LT(wood, 2 * lined / 3);
    // The scenario itself (what the evaluation streams load) is untouched by any of it.
    auto again = load_scenario("slope-ahead", 900001100);
    ASSERT_TRUE(again.ok());
    EXPECT_EQ(again->scene.slopes[0].material.seed, before.seed);
    EXPECT_EQ(again->scene.slopes[0].material.texture, before.texture);
}
