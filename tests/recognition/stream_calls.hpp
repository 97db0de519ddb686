// The recogniser's stream calls on one simulated stream, as the eval and the pipeline make them: the rules
// that read a stream's past frames or the camera's view (the wall memory, the horizon and place rules) are
// tested on these.
#pragma once

#include <cstdint>
#include <functional>
#include <opencv2/core/mat.hpp>
#include <string>
#include <utility>

#include "pipeline/sim_camera_view.hpp"
#include "recognition/obstacle_recognizer.hpp"
#include "sim/robot.hpp"
#include "sim/scenario.hpp"

namespace ers::recognition::testing {

/// The first `frames` frames of `scenario` with robot seed `seed` (the eval's streams: 320 x 240, the robot's
/// seed the stream's), each recognised by `rec` as one stream's call with the camera view the pipeline gives,
/// handed to `each(image, view, call)`. False: the scenario did not load.
inline bool for_each_stream_call(
    const ObstacleRecognizer& rec, const std::string& scenario, std::uint64_t seed,
    const std::function<void(const cv::Mat&, const CameraView&, const Recognition&)>& each, int frames = 60) {
    auto s = sim::load_scenario(scenario, seed);
    if (!s) return false;
    sim::SimulatedRobot robot(std::move(*s), {320, 240}, seed);
    pipeline::SimCameraView views(robot);
    RecognizerStream stream;
    for (int f = 0; f < frames; ++f) {
        auto frame = robot.next_frame();
        const CameraView view = views.at(frame.truth.t);
        each(frame.image, view, rec.recognize(frame.image, view, stream));
    }
    return true;
}

}  // namespace ers::recognition::testing
