// Session 24 (rec26): the gates on the two rules' slope -> stairs swaps. With manifest "detection"
// "view_stairs_outline" G the view rule turns a slope vote into stairs only when the outline cue is not
// measured straight (not measurable, or >= G); with "outline_stairs_view" V the outline rule turns a slope
// into stairs only when the view margin is above -V. Without the keys a bundle decides as before (tests
// OutlineRule.*, ViewRule.*); the shipped bundle has them since session 24.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include "common/resources.hpp"
#include "recognition/obstacle_recognizer.hpp"
#include "shipped_bundle_copy.hpp"

namespace ers::recognition {
namespace {

namespace fs = std::filesystem;

TEST(RuleGates, TheViewsSlopeToStairsWaitsForAnOutlineThatIsNotStraight) {
    const auto St = ObstacleClass::Stairs, Sl = ObstacleClass::Slope;
    EXPECT_EQ(view_stairs_gate(Sl, St, 0.15, 0.3), Sl);  // measured straight: the vote stays
    EXPECT_EQ(view_stairs_gate(Sl, St, 0.3, 0.3), St);   // at the threshold: the view's
    EXPECT_EQ(view_stairs_gate(Sl, St, 0.8, 0.3), St);
    EXPECT_EQ(view_stairs_gate(Sl, St, -1.0, 0.3), St);  // not measurable: the view's
    EXPECT_EQ(view_stairs_gate(Sl, St, 0.0, 0.3), St);
    EXPECT_EQ(view_stairs_gate(Sl, St, 0.15, 0.0), St);  // 0: no gate
    EXPECT_EQ(view_stairs_gate(St, Sl, 0.15, 0.3), Sl);  // stairs -> slope is not gated
    EXPECT_EQ(view_stairs_gate(Sl, Sl, 0.15, 0.3), Sl);
    EXPECT_EQ(view_stairs_gate(St, St, 0.15, 0.3), St);
}

TEST(RuleGates, TheOutlinesSlopeToStairsWaitsForAViewThatIsNotConfidentlySlope) {
    const auto St = ObstacleClass::Stairs, Sl = ObstacleClass::Slope;
    // The shipped outline half (0.6, floor 0.75) with the view gate at 1.75.
    EXPECT_EQ(outline_rule_class(Sl, 0.9, 0.6, 0.0, -0.5, 0.75, -1.0, 1.75), St);
    EXPECT_EQ(outline_rule_class(Sl, 0.9, 0.6, 0.0, -0.5, 0.75, -1.75, 1.75), Sl);
    EXPECT_EQ(outline_rule_class(Sl, 0.9, 0.6, 0.0, -0.5, 0.75, -2.2, 1.75), Sl);
    EXPECT_EQ(outline_rule_class(Sl, 0.9, 0.6, 0.0, -0.5, 0.75, 0.0, 1.75), St);  // view not asked
    EXPECT_EQ(outline_rule_class(Sl, 0.9, 0.6, 0.0, -0.5, 0.75, -2.2, 0.0), St);  // 0: no gate
    EXPECT_EQ(outline_rule_class(St, 0.1, 0.6, 0.2, 0.5, 0.75, 2.2, 1.75), Sl);   // stairs half: not gated
}

TEST(RuleGates, TheKeysRoundTripAndAbsentAreOff) {
    const RecognizerParams d;
    EXPECT_EQ(d.view_stairs_outline, 0.0);
    EXPECT_EQ(d.outline_stairs_view, 0.0);
    EXPECT_FALSE(d.to_json().contains("view_stairs_outline"));
    EXPECT_FALSE(d.to_json().contains("outline_stairs_view"));
    Json j = d.to_json();
    j["view_stairs_outline"] = 0.3;
    j["outline_stairs_view"] = 1.75;
    const RecognizerParams q = RecognizerParams::from_json(RecognizerParams::from_json(j).to_json());
    EXPECT_EQ(q.view_stairs_outline, 0.3);
    EXPECT_EQ(q.outline_stairs_view, 1.75);
    j["view_stairs_outline"] = -1.0;
    EXPECT_EQ(RecognizerParams::from_json(j).view_stairs_outline, 0.0);
    // Session 24 (lead): the shipped bundle carries the gates (docs/recognition.md "Session 24 (lead)").
    auto shipped = ObstacleRecognizer::load(resource_path("models/obstacles"));
    if (!shipped) GTEST_SKIP();
    EXPECT_EQ(shipped->params().view_stairs_outline, 0.2);
    EXPECT_EQ(shipped->params().outline_stairs_view, 1.75);
}

// The shipped bundle, rules and view decider included, with `edit` applied to its manifest's "detection".
fs::path shipped_with(const std::string& name, const std::function<void(Json&)>& edit) {
    return testing::shipped_variant(
        name, [](const std::string&) { return true; }, [&](Json& manifest) { edit(manifest["detection"]); });
}

// Seed 16's wood ramp 900016107 (the view called 24 of its 60 frames stairs, its sides measured straight) and
// the ramp 900016101 (the outline called 5 stairs with the view confidently slope): with both gates a frame
// decides as the gates on the rule-free ensemble's call say, and every frame that changes against the shipped
// bundle is a stairs the gates give back to slope.
TEST(RuleGates, OnSeed16sRampsTheGatedRulesGiveStairsBackToSlope) {
    // "shipped": the shipped bundle with its gates off (0), as it decided before they shipped.
    const fs::path ungated_dir = shipped_with("ers_test_rule_gates_ungated", [](Json& d) {
        d["view_stairs_outline"] = 0.0;
        d["outline_stairs_view"] = 0.0;
    });
    ASSERT_FALSE(ungated_dir.empty());
    auto shipped = ObstacleRecognizer::load(ungated_dir.string());
    if (!shipped) GTEST_SKIP() << shipped.error().what();
    ASSERT_TRUE(shipped->has_view_rule() && shipped->has_outline_rule());
    const fs::path base_dir = testing::rule_free_bundle_copy("ers_test_rule_gates_base");
    auto base = ObstacleRecognizer::load(base_dir.string());
    ASSERT_TRUE(base) << base.error().what();
    const fs::path dir = shipped_with("ers_test_rule_gates", [](Json& d) {
        d["view_stairs_outline"] = 0.3;
        d["outline_stairs_view"] = 1.75;
    });
    ASSERT_FALSE(dir.empty());
    auto gated = ObstacleRecognizer::load(dir.string());
    ASSERT_TRUE(gated) << gated.error().what();
    const RecognizerParams& p = gated->params();
    ASSERT_EQ(p.view_stairs_outline, 0.3);
    int climbable = 0, view_gated = 0, outline_gated = 0;
    for (const long long seed : {900016107LL, 900016101LL})
        for (const cv::Mat& grey : testing::sim_grey_frames("slope-ahead", seed, 1)) {
            const Recognition r0 = base->recognize(grey), rs = shipped->recognize(grey),
                              rg = gated->recognize(grey);
            ASSERT_EQ(rg.detected, r0.detected);
            ASSERT_EQ(rg.roi, r0.roi);
            if (!r0.detected || !is_climbable(r0.cls)) {
                EXPECT_EQ(rg.cls, rs.cls);
                continue;
            }
            ++climbable;
            const double v = gated->view_margin(grey, r0.roi, p.view_down, p.view_up, p.view_side);
            const double cue = gated->outline_cue(grey, r0.roi, p.view_down, p.view_up, p.view_side);
            const ObstacleClass ruled =
                view_rule_class(r0.cls, r0.stairs_margin, v, p.view_weight, p.view_threshold);
            const ObstacleClass after_view = view_stairs_gate(r0.cls, ruled, cue, p.view_stairs_outline);
            EXPECT_EQ(rg.cls,
                      outline_rule_class(after_view, cue, p.outline_stairs, p.outline_slope, r0.stairs_margin,
                                         p.outline_stairs_floor, v, p.outline_stairs_view));
            if (rg.cls != rs.cls) {
                EXPECT_EQ(rs.cls, ObstacleClass::Stairs);
                EXPECT_EQ(rg.cls, ObstacleClass::Slope);
                (after_view != ruled ? view_gated : outline_gated)++;
            }
        }
    EXPECT_GT(climbable, 60);
    EXPECT_GT(view_gated, 3);     // 900016107's straight sides
    EXPECT_GT(outline_gated, 0);  // 900016101's confident view
    RecordProperty("view_gated", view_gated);
    RecordProperty("outline_gated", outline_gated);
    fs::remove_all(dir);
    fs::remove_all(ungated_dir);
    fs::remove_all(base_dir);
}

}  // namespace
}  // namespace ers::recognition
