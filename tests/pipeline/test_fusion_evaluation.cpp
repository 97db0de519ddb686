// Geometry and distance on rendered scenes (fixed seeds): accuracy floors at the tolerances, with the
// truth's ROI and class standing in for the recogniser so the floors guard fusion alone.
#include <gtest/gtest.h>

#include "pipeline/fusion_evaluation.hpp"

using namespace ers::pipeline;

namespace {
const FusionErrorRow* row(const FusionEvaluation& e, const std::string& quantity, const std::string& obstacle,
                          const std::string& source) {
    for (const auto& r : e.rows)
        if (r.quantity == quantity && r.obstacle == obstacle && r.source == source) return &r;
    return nullptr;
}

FusionEvaluation run(const std::string& scenario) {
    FusionEvaluationParams p;
    p.scenarios = {scenario};
    p.seeds = 1;
    p.frames = 250;
    auto e = evaluate_fusion(p);
    EXPECT_TRUE(e) << (e ? "" : e.error().what());
    return e ? *e : FusionEvaluation{};
}
}  // namespace

TEST(FusionEvaluation, StairsGeometryWithinTolerance) {
    const auto e = run("stairs-ahead");
    const auto* riser = row(e, "riser", "stairs", "vision");
    const auto* tread = row(e, "tread", "stairs", "vision");
    const auto* distance = row(e, "distance", "stairs", "fused");
    ASSERT_TRUE(riser && tread && distance);
    EXPECT_GT(riser->n, 50);
    EXPECT_LT(riser->median, 1.0);     // cm
    EXPECT_LT(tread->median, 2.0);     // cm
    EXPECT_LT(distance->median, 5.0);  // %
}

TEST(FusionEvaluation, SlopeAngleWithinTolerance) {
    const auto e = run("slope-ahead");
    const auto* slope = row(e, "slope", "slope", "ultrasonic+camera");
    const auto* distance = row(e, "distance", "slope", "fused");
    ASSERT_TRUE(slope && distance);
    EXPECT_GT(slope->n, 50);
    EXPECT_LT(slope->median, 2.0);  // degrees
    EXPECT_LT(distance->median, 5.0);
}

TEST(FusionEvaluation, WallDistanceFusedBeatsTheCamera) {
    FusionEvaluationParams p;
    p.scenarios = {"wall-ahead"};
    p.seeds = 1;
    p.frames = 300;
    auto e = evaluate_fusion(p);
    ASSERT_TRUE(e);
    const auto* fused = row(*e, "distance", "wall", "fused");
    const auto* camera = row(*e, "distance", "wall", "camera");
    ASSERT_TRUE(fused && camera);
    EXPECT_GT(fused->n, 20);
    EXPECT_LT(fused->median, 5.0);
    EXPECT_LE(fused->median, camera->median);
}

TEST(FusionEvaluation, UnknownScenarioIsAnError) {
    FusionEvaluationParams p;
    p.scenarios = {"no-such-scenario"};
    p.seeds = 1;
    EXPECT_FALSE(evaluate_fusion(p));
}
