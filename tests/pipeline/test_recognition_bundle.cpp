// The shipped obstacle bundle (resources/models/obstacles) on a fixed-seed simulated set: it loads, and it
// recognises the obstacle class of held-out simulated frames above a floor (chance among the four answers
// is 25%). The floor guards against a broken or mismatched bundle; accuracy itself is measured by
// `ers eval recognition` (docs/recognition.md).
#include <gtest/gtest.h>

#include "common/resources.hpp"
#include "pipeline/recognition_evaluation.hpp"
#include "recognition/obstacle_recognizer.hpp"

namespace ers::pipeline {
namespace {

TEST(RecognitionBundle, ShippedBundleBeatsChanceOnFixedSeedSimulatedFrames) {
    auto rec = recognition::ObstacleRecognizer::load(resource_path("models/obstacles"));
    ASSERT_TRUE(rec.ok()) << rec.error().what();
    SimulatedFramesParams p;
    p.per_class = 6;
    p.background = 1;
    p.seed = 424242;  // never used to train the shipped bundle (seed 1)
    p.frames_per_draw = 2;
    p.vary_camera = false;
    p.threads = 2;
    auto frames = simulated_training_frames(p);
    std::vector<recognition::LabelledFrame> obstacles;
    for (auto& f : frames)
        if (f.cls != recognition::ObstacleClass::None) obstacles.push_back(f);
    ASSERT_GE(obstacles.size(), 12u);
    const recognition::ClassAccuracy a = recognition::measure_accuracy(*rec, obstacles);
    const int correct = a.correct[1] + a.correct[2] + a.correct[3];
    const int total = a.frames[1] + a.frames[2] + a.frames[3];
    EXPECT_GE(static_cast<double>(correct) / total, 0.45)
        << "wall " << a.accuracy(recognition::ObstacleClass::Wall) << ", stairs "
        << a.accuracy(recognition::ObstacleClass::Stairs) << ", slope "
        << a.accuracy(recognition::ObstacleClass::Slope);
}

}  // namespace
}  // namespace ers::pipeline
