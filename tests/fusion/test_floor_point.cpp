// A distance track that puts the obstacle's foot below the image suppresses every camera reading from the
// recogniser's box (box_out_of_view_by_track); one that started from a wrong, near reading then holds itself
// against the image (ObstacleFusionParams::box_floor_point_walk_m). Rendered scenes, the real recogniser.
#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/fusion_evaluation.hpp"

using namespace ers;

namespace {
/// Fused slope distance (median, p90 in %) of one slope-ahead run with the recogniser's box.
std::pair<double, double> slope_distance(int seed, bool line_test, bool floor_point) {
    pipeline::FusionEvaluationParams p;
    p.scenarios = {"slope-ahead"};
    p.seeds = 1;
    p.first_seed = seed;
    p.use_recognizer = true;
    if (!line_test) p.fusion.box_base.line_gap_px = 0;
    p.fusion.box_floor_point_walk_m = floor_point ? 0.15 : 0.0;
    auto e = pipeline::evaluate_fusion(p);
    EXPECT_TRUE(e) << e.error().what();
    if (!e) return {NAN, NAN};
    for (const auto& r : e->rows)
        if (r.quantity == "distance" && r.obstacle == "slope" && r.source == "fused")
            return {r.median, r.p90};
    return {NAN, NAN};
}
}  // namespace

// Slope-ahead 17 without session 20's floor-line test: a tile joint at 0.69 m starts the track (the ramp is
// at 2.0 m), the joint leaves the image and the track's foot with it, and from then on the box's readings are
// suppressed: fused distance median 81.7 %, the track down to -0.14 m. The ramp's foot in the box stays where
// a floor point would over the walk, beyond the track's foot: the track restarts from it (frame 112; median
// 0.80 %). The first 3.7 s stay lost (odometry's cadence needs 2 s, the test 15 cm of walking): p90 86 %.
TEST(FloorPoint, ATrackLockedBelowTheImageRestartsFromTheFloorInView) {
    EXPECT_LT(slope_distance(17, false, true).first, 5.0);
}
