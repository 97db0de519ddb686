// A ramp the recogniser calls stairs (ObstacleFusionParams::slope_over_stairs): the track's stair fits run to
// the model's last step (the ramp's texture goes on up) and the range sensors' slope fit holds one angle, so
// the verdict says slope and the robot is told to climb a slope with its angle. A flight called stairs stays
// stairs, though its slope fit is as steady.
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
    int frames = 0;            // frames with the obstacle in view
    int slope_verdicts = 0;    // ... whose verdict said slope
    int steady_slope_fit = 0;  // ... whose slope fit gave an angle
    Action first_manoeuvre = Action::Walk;
    double first_slope_deg = kNaN;
    double truth_slope_deg = kNaN;
};

/// `scenario` `seed` with the truth's ROI, the recogniser's class replaced by stairs on every frame (its
/// confusion on slope-ahead 8), `frames` frames of an open-loop walk.
Walk walk(const std::string& scenario, int seed, bool slope_over_stairs, int frames) {
    Walk r;
    const auto source = open_walk(scenario, seed);
    if (!source) return r;
    pipeline::SimFrameSource& src = *source;
    ObstacleFusionParams params;
    params.slope_over_stairs = slope_over_stairs;
    params.stride_m = src.robot().scenario().gait.stride_m;
    ObstacleFusion fusion(params);
    TruthFeed feed;
    cv::Mat image;
    for (int i = 0; i < frames && src.read(image); ++i) {
        ObstacleFusionInput in = feed.input(src, image);
        if (in.detected) in.cls = ObstacleClass::Stairs;
        r.truth_slope_deg = src.truth().obstacle.slope_deg;
        const ObstacleFusionOutput o = fusion.update(in);
        if (in.detected) {
            ++r.frames;
            r.slope_verdicts += o.verdict.cls == ObstacleClass::Slope;
            r.steady_slope_fit += o.slope_fit.ok;
        }
        const Action a = o.command.action;
        if (r.first_manoeuvre == Action::Walk && a != Action::Walk && a != Action::Stop) {
            r.first_manoeuvre = a;
            r.first_slope_deg = o.command.slope_deg;
        }
    }
    return r;
}
}  // namespace

TEST(SlopeOverStairs, ARampCalledStairsIsClimbedAsASlope) {
    // slope-ahead 3 (17.4 deg) and 7 (18.0 deg): the stair fit reads seed 3's texture as 9-10 steps of
    // 3.6 cm (12 of 15 fits), seed 7's as steps whose median riser is on the grid's 2 cm bound. Called
    // stairs, the robot is told to climb stairs (measured: at 0.59 / 0.55 m); with the switch the verdict
    // is a slope from 1.2 / 1.0 m and the robot climbs it with the fit's angle (17.2 / 16.9 deg).
    for (const int seed : {3, 7}) {
        const Walk off = walk("slope-ahead", seed, false, 300);
        const Walk on = walk("slope-ahead", seed, true, 300);
        EXPECT_EQ(off.slope_verdicts, 0) << "seed " << seed;
        EXPECT_EQ(off.first_manoeuvre, Action::ClimbStairs) << "seed " << seed;
        EXPECT_EQ(on.first_manoeuvre, Action::ClimbSlope) << "seed " << seed;
        EXPECT_NEAR(on.first_slope_deg, on.truth_slope_deg, 2.0) << "seed " << seed;
        EXPECT_GT(on.slope_verdicts, on.frames / 2) << "seed " << seed;
    }
}

TEST(SlopeOverStairs, AFlightWhoseSlopeFitIsSteadyStaysStairs) {
    // stairs-ahead 2 (4 steps) and 7 (6 steps): the range sensors' slope fit holds one angle for many frames
    // (11.7-12.2 / 21-24 deg), but the stair fits find the flight's own steps.
    for (const int seed : {2, 7}) {
        const Walk on = walk("stairs-ahead", seed, true, 450);
        EXPECT_GT(on.steady_slope_fit, 30) << "seed " << seed;
        EXPECT_EQ(on.slope_verdicts, 0) << "seed " << seed;
        EXPECT_EQ(on.first_manoeuvre, Action::ClimbStairs) << "seed " << seed;
    }
}
