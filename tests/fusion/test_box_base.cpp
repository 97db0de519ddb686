// The obstacle's base from the recogniser's box (RoiKind::Detector): the cascade's window is a context square
// whose bottom may lie well above or below the base, so the base is the lowest step edge (floor below it)
// from the box's upper part down to the image's bottom; thin lines on the floor (tile joints) are no step.
// And the recogniser's ROI on rendered scenes: the fused distance within the 5 % at p90 (fixed
// seeds).
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "fusion/obstacle_base.hpp"
#include "pipeline/fusion_evaluation.hpp"

using namespace ers;
using namespace ers::fusion;

namespace {
/// 320x240: a blue-grey wall above row `base`, a brown tiled floor below it (1 px light joints every 14 px,
/// the first 6 px below the base), a little noise.
cv::Mat wall_on_tiles(int base) {
    cv::Mat frame(240, 320, CV_8UC3);
    frame.rowRange(0, base).setTo(cv::Scalar(120, 105, 95));
    frame.rowRange(base, 240).setTo(cv::Scalar(60, 90, 130));
    for (int y = base + 6; y < 240; y += 14) frame.row(y).setTo(cv::Scalar(150, 170, 200));
    cv::Mat noise(frame.size(), CV_8UC3);
    cv::randn(noise, cv::Scalar::all(0), cv::Scalar::all(3));
    frame += noise;
    return frame;
}
}  // namespace

TEST(BoxBase, FoundWhereverTheBoxEnds) {
    const cv::Mat frame = wall_on_tiles(150);
    // Box bottom 10 px below the base, 70 px below it, and 20 px above it (the base below the box).
    for (const cv::Rect box :
         {cv::Rect(100, 30, 130, 130), cv::Rect(100, 90, 130, 130), cv::Rect(100, 0, 130, 130)}) {
        const double v = find_base_row_in_box(frame, box, 0.0);
        ASSERT_TRUE(std::isfinite(v)) << box;
        EXPECT_NEAR(v, 150.0, 1.0) << box;
    }
    // The ROI's own refinement looks only near the box's bottom: it misses a base 70 px above it.
    const double old = find_base_row(frame, cv::Rect(100, 90, 130, 130));
    EXPECT_TRUE(!std::isfinite(old) || std::abs(old - 150.0) > 5.0);
}

TEST(BoxBase, TileJointsAloneAreNoBase) {
    const cv::Mat frame = wall_on_tiles(0);  // floor only
    EXPECT_TRUE(std::isnan(find_base_row_in_box(frame, cv::Rect(100, 40, 130, 130), 0.0)));
}

TEST(BoxBase, NoHigherThanTheCallersBound) {
    const cv::Mat frame = wall_on_tiles(150);
    EXPECT_TRUE(std::isnan(find_base_row_in_box(frame, cv::Rect(100, 0, 130, 130), 160.0)));
}

// The recogniser's ROI (the shipped bundle) on seeds whose class it gets right nearly always: the fused
// distance within 5 % at p90 (before session 7: 47.9 % and 50.5 %, the base searched near the box's bottom).
TEST(BoxBase, RecogniserRoiDistanceWithinToleranceAtP90) {
    for (const char* scenario : {"wall-ahead", "stairs-ahead"}) {
        pipeline::FusionEvaluationParams p;
        p.scenarios = {scenario};
        p.seeds = 1;
        p.first_seed = std::string(scenario) == "wall-ahead" ? 1 : 2;
        p.use_recognizer = true;
        auto e = pipeline::evaluate_fusion(p);
        ASSERT_TRUE(e) << e.error().what();
        const std::string obstacle = std::string(scenario) == "wall-ahead" ? "wall" : "stairs";
        for (const auto& r : e->rows)
            if (r.quantity == "distance" && r.obstacle == obstacle && r.source == "fused") {
                EXPECT_GT(r.n, 100) << scenario;
                EXPECT_LT(r.p90, 5.0) << scenario;
            }
    }
}

// The recogniser's box reaches up to ~45 px above a flight (a context square; the flight at 2 m is 35-60 px
// tall), so the stair fit's profile held the background above its landing: stairs-ahead 1 and 7 gave tread
// p90 2.39 / 2.96 cm with the box against 0.11 / 2.96 cm on the truth's ROI. The fit now runs again on the
// box cut one step above its first fit's top nose (ObstacleFusionParams::box_stair_refit_steps).
TEST(BoxBase, StairFitOnTheBoxCutAtTheFlightsTop) {
    for (const int seed : {1, 7}) {
        double p90[2] = {0, 0};
        for (const bool refit : {false, true}) {
            pipeline::FusionEvaluationParams p;
            p.scenarios = {"stairs-ahead"};
            p.seeds = 1;
            p.first_seed = seed;
            p.use_recognizer = true;
            p.fusion.box_stair_refit_steps = refit ? 1.0 : -1.0;
            auto e = pipeline::evaluate_fusion(p);
            ASSERT_TRUE(e) << e.error().what();
            for (const auto& r : e->rows)
                if (r.quantity == "tread" && r.obstacle == "stairs" && r.source == "vision") {
                    EXPECT_GT(r.n, 150) << "seed " << seed;
                    p90[refit] = r.p90;
                }
        }
        EXPECT_GT(p90[0], 2.0) << "seed " << seed << ": the box's background no longer hurts the fit";
        EXPECT_LT(p90[1], 2.0) << "seed " << seed;  // cm (was 2.39 / 2.96)
    }
}
