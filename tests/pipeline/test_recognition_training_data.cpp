// The recogniser's training data beyond the default set (session 8): walk frames at random gait phases
// with a draw offset (a mining pool), and hard-example mining with the shipped bundle
// (recognition/obstacle_training.hpp mine_hard_frames).
#include <gtest/gtest.h>

#include "common/resources.hpp"
#include "pipeline/recognition_evaluation.hpp"
#include "recognition/obstacle_recognizer.hpp"
#include "recognition/obstacle_training.hpp"
#include "recognition/verifier_training.hpp"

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

// Session 25 (rec32): --slope-lined changes the slope-ahead draws' ramps and nothing else.
TEST(RecognitionTrainingData, SlopeLinedChangesOnlyTheRampFrames) {
    SimulatedFramesParams p = pool_params(2);
    p.per_class = 6;
    p.frames_per_draw = 1;
    const auto base = simulated_training_frames(p);
    p.slope_lined = 1.0;
    const auto lined = simulated_training_frames(p);
    ASSERT_EQ(base.size(), lined.size());
    int slopes = 0, changed = 0;
    for (std::size_t i = 0; i < base.size(); ++i) {
        ASSERT_EQ(base[i].cls, lined[i].cls) << i;
        const double diff = cv::norm(base[i].image, lined[i].image, cv::NORM_INF);
        if (base[i].cls != ObstacleClass::Slope) {
            EXPECT_EQ(diff, 0.0) << i;
            continue;
        }
        ++slopes;
        EXPECT_EQ(base[i].roi, lined[i].roi) << i;  // the same ramp, walk and view: only its surface
        changed += diff > 0;
    }
    EXPECT_EQ(slopes, 6);
    EXPECT_GE(changed, 4);
    p.slope_lined = 0.0;  // and 0 is today's draw, bit for bit
    const auto zero = simulated_training_frames(p);
    ASSERT_EQ(zero.size(), base.size());
    for (std::size_t i = 0; i < base.size(); ++i)
        EXPECT_EQ(cv::norm(base[i].image, zero[i].image, cv::NORM_INF), 0.0) << i;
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

TEST(RecognitionTrainingData, VerifierMiningKeepsTheFramesTheVerifierIsToBlameFor) {
    auto rec = recognition::ObstacleRecognizer::load(resource_path("models/obstacles"));
    ASSERT_TRUE(rec.ok()) << rec.error().what();
    SimulatedFramesParams p = pool_params(2);
    p.per_class = 2;
    p.background = 6;  // obstacle-free frames too
    p.draw_offset = 800000;
    const auto pool = simulated_training_frames(p);
    ASSERT_EQ(pool.size(), 12u);
    recognition::VerifierMiningRound none, all;
    const auto hard = recognition::verifier_hard_frames(*rec, pool, 0.5, 0.0, 1, 2, none);
    EXPECT_EQ(none.pool_none, 6);
    EXPECT_EQ(none.pool_obstacle, 6);
    EXPECT_EQ(none.added_frames, static_cast<int>(hard.size()));
    EXPECT_EQ(none.added_frames, none.fired_none + none.lost_obstacle + none.wrong_box);
    for (int k : hard) {  // each: an obstacle-free frame that fired, an obstacle called none or boxed off it
        const auto& f = pool[static_cast<std::size_t>(k)];
        const auto r = rec->recognize(f.image);
        if (f.cls == ObstacleClass::None) {
            EXPECT_NE(r.cls, ObstacleClass::None) << k;
        } else {
            const double inter = (r.roi & f.roi).area();
            const double smaller = std::min(r.roi.area(), f.roi.area());
            EXPECT_TRUE(r.cls == ObstacleClass::None || smaller <= 0 || inter / smaller < 0.5) << k;
        }
    }
    EXPECT_EQ(recognition::verifier_hard_frames(*rec, pool, 0.5, 1.0, 1, 1, all).size(), pool.size());
    EXPECT_EQ(all.fired_none, none.fired_none);
    EXPECT_EQ(all.lost_obstacle, none.lost_obstacle);
}

TEST(RecognitionTrainingData, GroupFoldsKeepAFramesRoisInOneFold) {
    std::vector<int> groups;
    for (int g = 0; g < 30; ++g)
        for (int c = 0; c < 1 + g % 4; ++c) groups.push_back(g * 7);
    const auto fold = recognition::group_folds(groups, 3, 5);
    ASSERT_EQ(fold.size(), groups.size());
    int per_fold[3] = {0, 0, 0};
    for (std::size_t r = 0; r < groups.size(); ++r) {
        ASSERT_GE(fold[r], 0);
        ASSERT_LT(fold[r], 3);
        for (std::size_t q = 0; q < groups.size(); ++q)
            if (groups[q] == groups[r]) {
                EXPECT_EQ(fold[q], fold[r]);
            }
    }
    for (std::size_t r = 0; r < groups.size(); ++r)
        if (r == 0 || groups[r] != groups[r - 1]) per_fold[fold[r]]++;
    EXPECT_EQ(per_fold[0], 10);  // groups dealt round-robin
    EXPECT_EQ(per_fold[1], 10);
    EXPECT_EQ(per_fold[2], 10);
    EXPECT_EQ(recognition::group_folds(groups, 3, 5), fold);
}

}  // namespace
}  // namespace ers::pipeline
