#pragma once
// Fusion's input for a simulated stream whose obstacle ROI is the truth's outline: the frame, its time, the
// camera model, the telemetry since the last frame and the newest sample kept across frames (the tests that
// walk a scenario open-loop through ObstacleFusion share it).
//   TruthFeed feed;  while (src.read(image)) { ObstacleFusionInput in = feed.input(src, image); ... }
#include <gtest/gtest.h>

#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "common/telemetry.hpp"
#include "fusion/obstacle_fusion.hpp"
#include "pipeline/frame_source.hpp"

namespace ers::fusion {

struct TruthFeed {
    Telemetry latest;
    bool has_latest = false;

    /// The input for `src`'s current frame `image`: `detected` when the truth has an obstacle in view, the
    /// ROI its outline (RoiKind::Outline), the class the truth's. The caller may replace the class. The input
    /// points into this feed (latest_telemetry): keep the feed alive while the input is used.
    ObstacleFusionInput input(pipeline::SimFrameSource& src, const cv::Mat& image) {
        const sim::FrameTruth& truth = src.truth();
        ObstacleFusionInput in;
        in.frame = image;
        in.t = truth.t;
        in.intrinsics = src.robot().intrinsics();
        in.mount = src.robot().scenario().mount;
        in.telemetry = src.telemetry();
        if (!in.telemetry.empty()) latest = in.telemetry.back(), has_latest = true;
        in.latest_telemetry = has_latest ? &latest : nullptr;
        const auto& ob = truth.obstacle;
        in.detected = ob.cls != sim::ObstacleClass::None && ob.roi[2] > 0 && ob.roi[3] > 0;
        in.roi = cv::Rect(ob.roi[0], ob.roi[1], ob.roi[2], ob.roi[3]);
        in.roi_kind = RoiKind::Outline;
        in.cls = ob.cls;
        return in;
    }
};

/// `scenario` `seed` on the walking camera at 320x240, for an open-loop walk through fusion; null (with a
/// test failure) when the source cannot be made.
inline std::unique_ptr<pipeline::SimFrameSource> open_walk(const std::string& scenario, int seed) {
    auto spec = pipeline::parse_sim_spec("sim:" + scenario + ",seed=" + std::to_string(seed) +
                                         ",camera=walking,size=320x240");
    EXPECT_TRUE(spec);
    if (!spec) return nullptr;
    auto source = pipeline::SimFrameSource::create(*spec);
    EXPECT_TRUE(source);
    if (!source) return nullptr;
    return std::move(*source);
}

}  // namespace ers::fusion
