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

// Near the camera a tile joint is 4-5 px of dark grout between two rows of the same tile: the narrow step
// test sees the dark side of it as a step and, being the lowest, it won over the obstacle's foot (slope-ahead
// 17: the base at row 193, 0.83 m, for a ramp's foot at row 116, 2.0 m). A distant flight's thin tread is a
// line too, but only inside the flight's columns: it stays a base.
TEST(BoxBase, AJointAcrossTheFloorIsNoBaseAThinTreadIs) {
    // The ramp's foot a step of 25 grey levels, the joint 30 darker: strong enough against the foot's step
    // (lowest_step_fraction) to be the lowest base without the line test.
    cv::Mat frame(240, 320, CV_8UC3, cv::Scalar(150, 165, 170));         // grey tiles
    frame(cv::Rect(100, 60, 130, 56)).setTo(cv::Scalar(135, 180, 195));  // a wooden ramp, foot at 116
    frame.rowRange(193, 197).setTo(cv::Scalar(120, 135, 140));           // a 4 px joint across the floor
    cv::Mat noise(frame.size(), CV_16SC3);
    cv::RNG rng(20);  // its own generator: the frame must not depend on the tests run before it
    rng.fill(noise, cv::RNG::NORMAL, 0, 2);
    cv::Mat noisy;
    cv::add(frame, noise, noisy, cv::noArray(), CV_8UC3);
    frame = noisy;
    const cv::Rect box(90, 16, 146, 146);
    BoxBaseParams no_line_test;
    no_line_test.line_gap_px = 0;
    EXPECT_NEAR(find_base_row_in_box(frame, box, 0.0, no_line_test), 195.0, 2.5);  // one of the joint's edges
    EXPECT_NEAR(find_base_row_in_box(frame, box, 0.0), 116.0, 1.0);                // the default: the foot

    // The same joint, but only inside the box's columns (a light 4 px tread of a flight under the ramp's
    // colour): it is the obstacle's, so one of its edges stays the lowest base.
    cv::Mat tread = frame.clone();
    tread.rowRange(193, 197).setTo(cv::Scalar(150, 165, 170));
    tread(cv::Rect(100, 193, 130, 4)).setTo(cv::Scalar(120, 135, 140));
    const double v = find_base_row_in_box(tread, box, 0.0);
    EXPECT_GT(v, 191.0);
    EXPECT_LT(v, 199.0);
}

// The scene that showed it: the recogniser's box on slope-ahead 17, whose fused distance read 0.6 m down to
// -0.1 m for a ramp 2.0-1.3 m away (p90 102 %): its track had started from the joint's reading.
TEST(BoxBase, RecogniserRoiOnATiledFloorFindsTheRampsFoot) {
    pipeline::FusionEvaluationParams p;
    p.scenarios = {"slope-ahead"};
    p.seeds = 1;
    p.first_seed = 17;
    p.use_recognizer = true;
    auto e = pipeline::evaluate_fusion(p);
    ASSERT_TRUE(e) << e.error().what();
    bool seen = false;
    for (const auto& r : e->rows)
        if (r.quantity == "distance" && r.obstacle == "slope" && r.source == "fused") {
            seen = true;
            EXPECT_GT(r.n, 200);
            EXPECT_LT(r.p90, 5.0);
        }
    EXPECT_TRUE(seen);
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
            // The refit alone: the unsure fits' drop takes seed 1's tread p90 to 1.39 cm without it.
            p.fusion.drop_ambiguous_stair_fits = false;
            p.fusion.drop_stair_fits_on_bound = false;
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

// stairs-ahead 5 has brick risers with a mortar line across each: a flight of twice the riser whose noses are
// those lines fits the edges about as well as the true one (4 x 11 cm against 5 x 5.2 cm), the fit took
// either from frame to frame and the window stated 11 cm on most frames (riser p90 5.77 cm). A fit whose
// rival of half or twice its riser scores within 80 % of it now gives no riser (drop_ambiguous_stair_fits):
// nearly every fit there is ambiguous, so few frames have an estimate, and most of those are right. Session
// 23's bundle calls the flight stairs on every frame (frames 270-299 were slope): 36 frames with a riser,
// median error 0.26 cm, but frames 282-287 state 3.4 cm for 5.2 (p90 1.81 cm; the session-22 bundle: 12
// frames, 0.29 / 0.37 cm).
TEST(BoxBase, AmbiguousStairFitsStateNoRiser) {
    double p90[2] = {0, 0}, median[2] = {0, 0};
    int n[2] = {0, 0};
    for (const bool drop : {false, true}) {
        pipeline::FusionEvaluationParams p;
        p.scenarios = {"stairs-ahead"};
        p.seeds = 1;
        p.first_seed = 5;
        p.use_recognizer = true;
        p.fusion.drop_ambiguous_stair_fits = drop;
        p.fusion.drop_stair_fits_on_bound = drop;
        auto e = pipeline::evaluate_fusion(p);
        ASSERT_TRUE(e) << e.error().what();
        for (const auto& r : e->rows)
            if (r.quantity == "riser" && r.obstacle == "stairs" && r.source == "vision")
                p90[drop] = r.p90, median[drop] = r.median, n[drop] = r.n;
    }
    EXPECT_GT(p90[0], 5.0) << "the mortar lines no longer mislead the fit";
    EXPECT_GT(n[0], 150);
    EXPECT_LT(n[1], n[0] / 2);  // frames with a riser (227 before, 36 after)
    if (n[1] > 0) {
        EXPECT_LT(median[1], 0.5);  // cm (was 5.64)
        EXPECT_LT(p90[1], 2.5);     // no frame states the mortar lines' 11 cm (was 5.77)
    }
}
