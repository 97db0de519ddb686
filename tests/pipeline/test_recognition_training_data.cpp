// The recogniser's training data beyond the default set (session 8): walk frames at random gait phases
// with a draw offset (a mining pool), and hard-example mining with the shipped bundle
// (recognition/obstacle_training.hpp mine_hard_frames).
#include <gtest/gtest.h>

#include "common/resources.hpp"
#include "pipeline/recognition_evaluation.hpp"
#include "recognition/obstacle_recognizer.hpp"
#include "recognition/obstacle_training.hpp"

namespace ers::pipeline {
namespace {

using recognition::ObstacleClass;

SimulatedFramesParams pool_params(int threads) {
    SimulatedFramesParams p;
    p.per_class = 4;
    p.background = -1;  // obstacle frames only
    p.seed = 424242;
    p.frames_per_draw = 2;
    p.phase_frames = 60;
    p.draw_offset = 500000;
    p.vary_camera = false;
    p.threads = threads;
    return p;
}

TEST(RecognitionTrainingData, RandomPhasesAndDrawOffsetGiveOtherFramesWhateverTheThreads) {
    const auto a = simulated_training_frames(pool_params(1));
    const auto b = simulated_training_frames(pool_params(2));
    ASSERT_EQ(a.size(), 12u);
    ASSERT_EQ(b.size(), a.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_NE(a[i].cls, ObstacleClass::None);
        EXPECT_EQ(a[i].cls, b[i].cls);
        EXPECT_EQ(a[i].roi, b[i].roi);
        EXPECT_EQ(cv::norm(a[i].image, b[i].image, cv::NORM_INF), 0.0) << i;
    }
    SimulatedFramesParams d = pool_params(2);
    d.phase_frames = 0;
    d.draw_offset = 0;
    const auto c = simulated_training_frames(d);
    ASSERT_EQ(c.size(), a.size());
    EXPECT_GT(cv::norm(a[0].image, c[0].image, cv::NORM_L1), 0.0);
}

TEST(RecognitionTrainingData, MiningKeepsTheWrongFramesAndAShareOfTheRight) {
    auto rec = recognition::ObstacleRecognizer::load(resource_path("models/obstacles"));
    ASSERT_TRUE(rec.ok()) << rec.error().what();
    const auto pool = simulated_training_frames(pool_params(2));
    recognition::MiningRound none, all;
    const auto wrong = recognition::mine_hard_frames(*rec, pool, 0.0, 1, 2, none);
    EXPECT_EQ(none.pool, static_cast<int>(pool.size()));
    EXPECT_EQ(none.added, static_cast<int>(wrong.size()));
    EXPECT_EQ(none.added, none.wrong_by_class[1] + none.wrong_by_class[2] + none.wrong_by_class[3]);
    EXPECT_GE(none.added, std::max(none.wrong_frame, none.wrong_square));
    for (const auto& f : wrong) {  // each really is wrong, on the frame or on its true square
        const bool frame_wrong = rec->recognize(f.image).cls != f.cls;
        const bool square_wrong =
            rec->classify(f.image, recognition::context_square(f.roi, f.image.size())).cls != f.cls;
        EXPECT_TRUE(frame_wrong || square_wrong);
    }
    EXPECT_EQ(static_cast<int>(recognition::mine_hard_frames(*rec, pool, 1.0, 1, 2, all).size()), all.pool);
    EXPECT_EQ(all.wrong_frame, none.wrong_frame);
}

}  // namespace
}  // namespace ers::pipeline
