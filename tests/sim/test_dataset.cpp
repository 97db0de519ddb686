// Obstacle training data: counts, shapes, determinism across threads, write/read (sim/dataset.hpp).
#include <gtest/gtest.h>

#include <filesystem>

#include "sim/dataset.hpp"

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
