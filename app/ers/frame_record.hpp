#pragma once
// The head of the per-frame JSON lines that the recognition evaluations write (`ers eval cascade
// --frames-jsonl`, `ers eval recognition --breakdown --frames-jsonl`): which stream and frame, and the truth
// there, so that both files join on the same keys.
//   Json line = frame_record(scenario, seed, f, truth, roi, distance_m);
//   line["boxes"] = ...;

#include <cstdint>
#include <opencv2/core/types.hpp>
#include <string>

#include "common/json.hpp"
#include "common/obstacle_class.hpp"

namespace ers::cli {

inline Json frame_record(const std::string& scenario, std::uint64_t seed, int frame, ObstacleClass truth,
                         const cv::Rect& roi, double distance_m) {
    Json line = Json::object();
    line["scenario"] = scenario;
    line["seed"] = static_cast<double>(seed);
    line["frame"] = frame;
    line["truth"] = to_string(truth);
    line["roi"] = Json::array({roi.x, roi.y, roi.width, roi.height});
    line["distance_m"] = distance_m;
    return line;
}

}  // namespace ers::cli
