#pragma once
// Training material for the obstacle recogniser (paper 3.2.1: 500 walls, 500 slopes, 500 stairs and 1000
// negatives), drawn from the simulator with wide variation of viewpoint, distance, light and texture.
//   Dataset d = generate_dataset({.per_class = 500, .seed = 1});
//   write_dataset(d, "data/");  auto again = read_dataset("data/");

#include <cstdint>
#include <string>
#include <vector>

#include "common/result.hpp"
#include "sim/ground_truth.hpp"

namespace ers::sim {

struct DatasetParams {
    int per_class = 500;          // positives per obstacle class (wall, slope, stairs)
    int negatives_per_class = 0;  // 0: twice per_class in all (the paper's 1000 beside 500 of each)
    int window = 25;              // crop side in pixels (25 or 30)
    cv::Size frame_size{320, 240};
    std::uint64_t seed = 1;
    int threads = 0;  // 0: hardware concurrency
    /// false (as before): materials from a seeded pool (50 per stairs / slope surface, 110 floors and
    /// walls); true: every item draws its own from the whole parameter space (random_material).
    bool full_materials = false;
    /// Share of stairs and slope items drawn with the looks the recogniser confuses (session 7): low
    /// risers (2.5-5 cm, riser / tread <= 0.4) with tread = riser material; ramps of planks, bricks, tiles
    /// or noise (striped or strongly textured). 0: as before.
    double hard_looks = 0.0;
    /// Share of slope items whose surface is wood planks or bricks (lined_material; session 25: wood ramps
    /// are rare in random_material while treads are wood half the time). 0: as before, bit for bit.
    double slope_lined = 0.0;
};

/// One full frame of an obstacle (or of an obstacle-free scene) with its exact truth.
struct DatasetFrame {
    cv::Mat image;  // CV_8UC3 BGR
    ObstacleClass cls = ObstacleClass::None;
    cv::Rect roi;  // empty for None
    ObstacleTruth truth;
};

/// A window crop: grey, window x window, of an obstacle's ROI (positive) or of floor / clutter (negative).
struct DatasetCrop {
    cv::Mat image;                            // CV_8UC1
    ObstacleClass cls = ObstacleClass::None;  // None for negatives
    int frame = -1;                           // index into Dataset::frames it came from
};

struct Dataset {
    int window = 25;
    std::vector<DatasetFrame> frames;  // obstacle frames (one per positive) and obstacle-free frames
    std::vector<DatasetCrop> crops;
};

Dataset generate_dataset(const DatasetParams& params);
/// DIR/frames/NNNNNN.png, DIR/crops/{wall,slope,stairs,negative}/NNNNNN.png, DIR/labels.jsonl.
Status write_dataset(const Dataset& dataset, const std::string& dir);
Result<Dataset> read_dataset(const std::string& dir);

}  // namespace ers::sim
