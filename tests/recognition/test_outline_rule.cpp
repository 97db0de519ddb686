// Session 22 (rec22): the side-outline rule. With manifest "detection" "outline_stairs" / "outline_slope" a
// frame voted slope whose side jaggedness (frame resolution, the view's rectangle of the class box grown by
// the view region) reaches outline_stairs becomes stairs, and one voted stairs whose measurable jaggedness is
// at most outline_slope becomes slope. Without the keys every bundle decides as before.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "common/resources.hpp"
#include "pipeline/frame_source.hpp"
#include "recognition/aligned_view.hpp"
#include "recognition/obstacle_recognizer.hpp"
#include "recognition/side_steps.hpp"
#include "shipped_bundle_copy.hpp"

namespace ers::recognition {
namespace {

namespace fs = std::filesystem;

TEST(OutlineRule, SwapsSlopeAndStairsOnlyPastItsThresholds) {
    const auto St = ObstacleClass::Stairs, Sl = ObstacleClass::Slope;
    EXPECT_EQ(outline_rule_class(Sl, 0.5, 0.45, 0.0), St);
    EXPECT_EQ(outline_rule_class(Sl, 0.45, 0.45, 0.0), St);
    EXPECT_EQ(outline_rule_class(Sl, 0.44, 0.45, 0.0), Sl);
    EXPECT_EQ(outline_rule_class(Sl, 0.9, 0.0, 0.2), Sl);  // that half off
    EXPECT_EQ(outline_rule_class(St, 0.15, 0.45, 0.2), Sl);
    EXPECT_EQ(outline_rule_class(St, 0.25, 0.45, 0.2), St);
    EXPECT_EQ(outline_rule_class(St, -1.0, 0.45, 0.2), St);  // not measurable: as it is
    EXPECT_EQ(outline_rule_class(St, 0.0, 0.45, 0.2), St);
    EXPECT_EQ(outline_rule_class(St, 0.1, 0.45, 0.0), St);
    // The floor gate: slope -> stairs only while the box's stage-2 mean is not confidently slope.
    EXPECT_EQ(outline_rule_class(Sl, 0.9, 0.45, 0.0, -0.5, 0.75), St);
    EXPECT_EQ(outline_rule_class(Sl, 0.9, 0.45, 0.0, -0.8, 0.75), Sl);
    EXPECT_EQ(outline_rule_class(Sl, 0.9, 0.45, 0.0, -3.0, 0.0), St);   // 0: no gate
    EXPECT_EQ(outline_rule_class(St, 0.1, 0.45, 0.2, -3.0, 0.75), Sl);  // the stairs half is not gated
    EXPECT_EQ(outline_rule_class(ObstacleClass::Wall, 0.9, 0.45, 0.2), ObstacleClass::Wall);
    EXPECT_EQ(outline_rule_class(ObstacleClass::None, 0.9, 0.45, 0.2), ObstacleClass::None);
}

// The shipped bundle with the outline keys written into its manifest's "detection", in a temp directory.
std::string bundle_with_outline(const std::string& name, double to_stairs, double to_slope) {
    return testing::shipped_bundle_copy(name, {},
                                        [&](Json& m) {
                                            Json& d = m["detection"];
                                            d["outline_stairs"] = to_stairs;
                                            d["outline_slope"] = to_slope;
                                            d["view_down"] = 0.3;
                                            d["view_up"] = 0.15;
                                            d["view_side"] = 0.35;
                                        })
        .string();
}

TEST(OutlineRule, RecognizeAppliesItOnTheClassBoxAndWithoutTheKeysNothingChanges) {
    if (!ObstacleRecognizer::load(resource_path("models/obstacles"))) GTEST_SKIP();
    const fs::path base_dir = testing::rule_free_bundle_copy("ers_test_outline_rule_base");
    ASSERT_FALSE(base_dir.empty());
    auto base = ObstacleRecognizer::load(base_dir.string());  // the shipped bundle without its rules
    ASSERT_TRUE(base) << base.error().what();
    EXPECT_FALSE(base->has_outline_rule());
    EXPECT_FALSE(base->has_view_rule());
    EXPECT_FALSE(base->params().to_json().contains("outline_stairs"));
    // Thresholds every measurable cue passes: each climbable frame with a measurable outline swaps class.
    const std::string dir = bundle_with_outline("ers_test_outline_rule", 1e-9, 1e9);
    ASSERT_FALSE(dir.empty());
    auto rec = ObstacleRecognizer::load(dir);
    ASSERT_TRUE(rec) << rec.error().what();
    ASSERT_TRUE(rec->has_outline_rule());
    const RecognizerParams& p = rec->params();
    EXPECT_EQ(RecognizerParams::from_json(p.to_json()).outline_slope, 1e9);
    EXPECT_EQ(RecognizerParams::from_json(p.to_json()).view_side, 0.35);
    int swapped = 0;
    testing::compare_rule_frames(
        *base, *rec, [&](const cv::Mat& grey, const Recognition& r0, const Recognition& r1) {
            const double cue = rec->outline_cue(grey, r0.roi, p.view_down, p.view_up, p.view_side);
            EXPECT_EQ(r1.outline, cue);
            const ObstacleClass other =
                r0.cls == ObstacleClass::Stairs ? ObstacleClass::Slope : ObstacleClass::Stairs;
            EXPECT_EQ(r1.cls, cue > 0 ? other : r0.cls);
            EXPECT_EQ(r1.climbable, true);
            swapped += r1.outline_overruled;
        });
    EXPECT_GT(swapped, 3);
    fs::remove_all(dir);
    fs::remove_all(base_dir);
}

TEST(OutlineRule, TheCueIsTheJaggednessOfTheViewsRectangleInTheGrownBox) {
    cv::Mat grey(240, 320, CV_8UC1, cv::Scalar(80));
    // A 4-step flight outline: each riser a 4 px wider bright band than the one above.
    for (int s = 0; s < 4; ++s)
        cv::rectangle(grey, cv::Rect(120 - 4 * s, 100 + 15 * s, 80 + 8 * s, 15), cv::Scalar(170), cv::FILLED);
    auto shipped = ObstacleRecognizer::load(resource_path("models/obstacles"));
    if (!shipped) GTEST_SKIP();
    const cv::Rect box(110, 90, 100, 80);
    const cv::Rect region = view_region(box, grey.size(), 0.3, 0.15, 0.35);
    const double want = side_jaggedness(grey, view_rectangle(grey, region, 0.15, true));
    EXPECT_EQ(shipped->outline_cue(grey, box, 0.3, 0.15, 0.35), want);
    EXPECT_GT(want, 0.4);
}

// Session 23: the shipped bundle carries both rules (rec20's view rule, then rec22's outline rule; since
// session 25 rec30's straight-sides rule after them, since session 26 rec33's stepped-ends rule last) over
// the four-member ensemble it had without them; the ensemble's own call is that bundle's bit for bit.
TEST(ShippedRules, TheViewRuleThenTheOutlineRuleOnTheEnsemblesCall) {
    auto shipped = ObstacleRecognizer::load(resource_path("models/obstacles"));
    if (!shipped) GTEST_SKIP() << shipped.error().what();
    ASSERT_TRUE(shipped->has_view_rule());
    ASSERT_TRUE(shipped->has_outline_rule());
    const RecognizerParams& p = shipped->params();
    const fs::path base_dir = testing::rule_free_bundle_copy("ers_test_shipped_rules_base");
    auto base = ObstacleRecognizer::load(base_dir.string());
    ASSERT_TRUE(base) << base.error().what();
    ASSERT_FALSE(base->has_view_rule());
    ASSERT_FALSE(base->has_outline_rule());
    int changed = 0;
    const int climbable = testing::compare_rule_frames(
        *base, *shipped, [&](const cv::Mat& grey, const Recognition& r0, const Recognition& r1) {
            const double v = shipped->view_margin(grey, r0.roi, p.view_down, p.view_up, p.view_side);
            const ObstacleClass after_view =
                view_rule_class(r0.cls, r0.stairs_margin, v, p.view_weight, p.view_threshold);
            const double cue = shipped->outline_cue(grey, r0.roi, p.view_down, p.view_up, p.view_side);
            const ObstacleClass after_outline = outline_rule_class(
                after_view, cue, p.outline_stairs, p.outline_slope, r0.stairs_margin, p.outline_stairs_floor);
            // session 25: then the straight-sides rule, on the consensus fit of the same rectangle
            const double straight = shipped->outline_cue(grey, r0.roi, p.view_down, p.view_up, p.view_side,
                                                         p.outline_search(), SideFit::Consensus);
            const ObstacleClass after_straight =
                straight_sides_class(after_outline, straight, v, p.straight_slope, p.straight_slope_view);
            // session 26: then the stepped-ends rule, on a slope call the straight-sides rule did not make,
            // with both ends' steps on the class box grown by the view's region
            ObstacleClass want = after_straight;
            if (after_outline == ObstacleClass::Slope) {
                const EndSteps e =
                    side_steps(grey, view_region(r0.roi, grey.size(), p.view_down, p.view_up, p.view_side));
                want = stepped_ends_class(after_straight, e.left, e.right, v, r0.stairs_margin,
                                          p.stepped_stairs, p.stepped_stairs_view, p.stepped_stairs_floor);
            }
            EXPECT_EQ(r1.cls, want);
            changed += r1.cls != r0.cls;
        });
    EXPECT_GT(climbable, 3);
    RecordProperty("changed", changed);
    fs::remove_all(base_dir);
}

// Session 23 (rec25): the cue's rectangle may find its columns with a bridging search (manifest
// "outline_columns_share" / "outline_columns_bridge") and its sides' lines by consensus
// ("outline_consensus"); absent, the view's own columns and the least-squares fit as before.
TEST(OutlineRule, ItsColumnSearchIsAManifestKeyAndAbsentIsTheViewsOwn) {
    const RecognizerParams d;
    EXPECT_TRUE(d.outline_search().is_default());
    EXPECT_FALSE(d.to_json().contains("outline_columns_bridge"));
    EXPECT_FALSE(d.to_json().contains("outline_columns_share"));
    Json j = d.to_json();
    j["outline_columns_bridge"] = 0.4;
    const RecognizerParams q = RecognizerParams::from_json(j);
    EXPECT_EQ(q.outline_columns_bridge, 0.4);
    EXPECT_FALSE(q.outline_search().is_default());
    EXPECT_EQ(RecognizerParams::from_json(q.to_json()).outline_columns_bridge, 0.4);
    EXPECT_EQ(RecognizerParams::from_json(q.to_json()).outline_columns_share, 0.3);
    EXPECT_FALSE(d.outline_consensus);
    EXPECT_FALSE(d.to_json().contains("outline_consensus"));
    j["outline_consensus"] = true;
    EXPECT_TRUE(RecognizerParams::from_json(RecognizerParams::from_json(j).to_json()).outline_consensus);

    // A flight of the floor's look: faint treads, and a dark notched end 40 px right of them.
    cv::Mat grey(240, 320, CV_8UC1, cv::Scalar(80));
    for (int s = 0; s < 4; ++s) {
        cv::rectangle(grey, cv::Rect(110 - 4 * s, 100 + 12 * s, 70 + 4 * s, 12), cv::Scalar(150), cv::FILLED);
        cv::rectangle(grey, cv::Rect(220 + 4 * s, 100 + 12 * s, 10, 12), cv::Scalar(20), cv::FILLED);
    }
    auto shipped = ObstacleRecognizer::load(resource_path("models/obstacles"));
    if (!shipped) GTEST_SKIP();
    const std::string dir = testing::shipped_bundle_copy("ers_test_outline_columns", {}, [&](Json& m) {
                                Json& det = m["detection"];
                                det["outline_stairs"] = 0.6;
                                det["outline_columns_bridge"] = 0.4;
                                det["view_down"] = 0.3;
                                det["view_up"] = 0.15;
                                det["view_side"] = 0.35;
                            }).string();
    ASSERT_FALSE(dir.empty());
    auto rec = ObstacleRecognizer::load(dir);
    ASSERT_TRUE(rec) << rec.error().what();
    EXPECT_EQ(rec->params().outline_columns_bridge, 0.4);
    const cv::Rect box(110, 90, 100, 60);
    const cv::Rect region = view_region(box, grey.size(), 0.3, 0.15, 0.35);
    const cv::Rect own = view_rectangle(grey, region, 0.15, true);
    const cv::Rect bridged = view_rectangle(grey, region, 0.15, true, rec->params().outline_search());
    EXPECT_GT(bridged.x + bridged.width, own.x + own.width + 20);  // the notched end kept
    EXPECT_EQ(rec->outline_cue(grey, box, 0.3, 0.15, 0.35), side_jaggedness(grey, bridged));
    EXPECT_EQ(shipped->outline_cue(grey, box, 0.3, 0.15, 0.35), side_jaggedness(grey, own));
    EXPECT_EQ(shipped->outline_cue(grey, box, 0.3, 0.15, 0.35, ColumnSearch{}, SideFit::Consensus),
              side_jaggedness(grey, own, SideFit::Consensus));
    fs::remove_all(dir);
}

}  // namespace
}  // namespace ers::recognition
