// A flight the recogniser calls a slope (ObstacleFusionParams::stairs_over_slope): the track's stair fits
// hold one flight (the same step count and riser from fit to fit, edges above the texture's level), so the
// verdict says stairs and the robot is told to climb stairs with their geometry, not a slope. A ramp whose
// texture the stair fit reads as many small steps stays a slope.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "fusion/obstacle_fusion.hpp"
#include "pipeline/frame_source.hpp"
#include "truth_feed.hpp"

using namespace ers;
using namespace ers::fusion;

namespace {

struct Walk {
    int frames = 0;           // frames with the obstacle in view
    int stairs_verdicts = 0;  // ... whose verdict said stairs
    int stated = 0;           // ... stairs with a riser
    int riser_off = 0;        // ... whose riser is more than 1 cm off the truth
    Action first_manoeuvre = Action::Walk;
    double first_riser_m = kNaN;
};

/// `scenario` `seed` with the truth's ROI, the recogniser's class replaced by a slope on every frame (its
/// confusion on stairs-ahead 3 and 6), `frames` frames of an open-loop walk.
Walk walk(const std::string& scenario, int seed, bool stairs_over_slope, int frames) {
    Walk r;
    const auto source = open_walk(scenario, seed);
    if (!source) return r;
    pipeline::SimFrameSource& src = *source;
    ObstacleFusionParams params;
    params.stairs_over_slope = stairs_over_slope;
    params.stride_m = src.robot().scenario().gait.stride_m;
    ObstacleFusion fusion(params);
    TruthFeed feed;
    cv::Mat image;
    for (int i = 0; i < frames && src.read(image); ++i) {
        const sim::FrameTruth& truth = src.truth();
        const auto& ob = truth.obstacle;
        ObstacleFusionInput in = feed.input(src, image);
        if (in.detected) in.cls = ObstacleClass::Slope;
        const ObstacleFusionOutput o = fusion.update(in);
        if (in.detected) {
            ++r.frames;
            if (o.verdict.cls == ObstacleClass::Stairs) {
                ++r.stairs_verdicts;
                if (std::isfinite(o.verdict.geometry.riser_m)) {
                    ++r.stated;
                    r.riser_off += std::abs(o.verdict.geometry.riser_m - ob.riser_m) > 0.01;
                }
            }
        }
        const Action a = o.command.action;
        if (r.first_manoeuvre == Action::Walk && a != Action::Walk && a != Action::Stop) {
            r.first_manoeuvre = a;
            r.first_riser_m = o.command.riser_m;
        }
    }
    return r;
}
}  // namespace

TEST(StairsOverSlope, AFlightCalledSlopeIsClimbedAsStairs) {
    // stairs-ahead 6: riser 3.43 cm, tread 14.46 cm, 3 steps, 1.99 m ahead at frame 0. Measured: stairs from
    // 1.8 m on, climb_stairs at 0.56 m with riser 4.0 cm; without, climb_slope.
    const Walk off = walk("stairs-ahead", 6, false, 400);
    const Walk on = walk("stairs-ahead", 6, true, 400);
    EXPECT_EQ(off.stairs_verdicts, 0);
    EXPECT_EQ(off.first_manoeuvre, Action::ClimbSlope);  // the robot would walk into the first riser
    EXPECT_EQ(on.first_manoeuvre, Action::ClimbStairs);
    EXPECT_NEAR(on.first_riser_m, 0.0343, 0.01);
    EXPECT_GT(on.stairs_verdicts, on.frames / 2);
    EXPECT_LT(on.riser_off, on.stated / 10 + 1);
}

TEST(StairsOverSlope, ARampWhoseTextureLooksLikeStepsStaysASlope) {
    // slope-ahead 3 and 7: the stair fit finds "flights" of 9-10 small steps on the ramp's texture, with
    // inner edges as strong as a real flight's (3-4 grey levels per pixel).
    for (const int seed : {3, 7}) {
        const Walk on = walk("slope-ahead", seed, true, 300);
        EXPECT_GT(on.frames, 200) << "seed " << seed;
        EXPECT_EQ(on.stairs_verdicts, 0) << "seed " << seed;
        EXPECT_EQ(on.first_manoeuvre, Action::ClimbSlope) << "seed " << seed;
    }
}
