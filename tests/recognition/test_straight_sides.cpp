// Session 25 (rec30): the straight-sides rule. With manifest "detection" "straight_slope" T (and
// "straight_slope_view" V) a frame called stairs after the view and outline rules becomes slope when its
// ends, fitted by consensus on the outline rule's rectangle, are measured straight (0 < cue < T) and the view
// margin is below -V. Without the key a bundle decides as before; the shipped bundle carries it since session
// 25.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include "common/resources.hpp"
#include "recognition/aligned_view.hpp"
#include "recognition/obstacle_recognizer.hpp"
#include "shipped_bundle_copy.hpp"

namespace ers::recognition {
namespace {

namespace fs = std::filesystem;

TEST(StraightSides, AStairsCallWithStraightEndsAndTheViewOnSlopeBecomesSlope) {
    const auto St = ObstacleClass::Stairs, Sl = ObstacleClass::Slope, W = ObstacleClass::Wall;
    EXPECT_EQ(straight_sides_class(St, 0.2, -1.0, 0.25, 0.75), Sl);
    EXPECT_EQ(straight_sides_class(St, 0.25, -1.0, 0.25, 0.75), St);  // at the threshold: not straight
    EXPECT_EQ(straight_sides_class(St, 0.2, -0.75, 0.25, 0.75), St);  // the view not below -V
    EXPECT_EQ(straight_sides_class(St, 0.2, 0.0, 0.25, 0.75), St);    // the view not asked
    EXPECT_EQ(straight_sides_class(St, -1.0, -1.0, 0.25, 0.75), St);  // not measurable
    EXPECT_EQ(straight_sides_class(St, 0.0, -1.0, 0.25, 0.75), St);
    EXPECT_EQ(straight_sides_class(St, 0.2, -1.0, 0.0, 0.75), St);  // 0: off
    EXPECT_EQ(straight_sides_class(Sl, 0.9, 1.0, 0.25, 0.75), Sl);  // slope is never made stairs
    EXPECT_EQ(straight_sides_class(W, 0.2, -1.0, 0.25, 0.75), W);
}

TEST(StraightSides, TheKeysRoundTripAndAbsentAreOff) {
    const RecognizerParams d;
    EXPECT_EQ(d.straight_slope, 0.0);
    EXPECT_FALSE(d.to_json().contains("straight_slope"));
    EXPECT_FALSE(d.to_json().contains("straight_slope_view"));
    Json j = d.to_json();
    j["straight_slope"] = 0.25;
    j["straight_slope_view"] = 0.75;
    const RecognizerParams q = RecognizerParams::from_json(RecognizerParams::from_json(j).to_json());
    EXPECT_EQ(q.straight_slope, 0.25);
    EXPECT_EQ(q.straight_slope_view, 0.75);
    j["straight_slope"] = -1.0;
    EXPECT_EQ(RecognizerParams::from_json(j).straight_slope, 0.0);
    auto shipped = ObstacleRecognizer::load(resource_path("models/obstacles"));
    if (!shipped) GTEST_SKIP();
    EXPECT_EQ(shipped->params().straight_slope, 0.25);  // shipped in session 25
    EXPECT_EQ(shipped->params().straight_slope_view, 0.75);
}

// Seed 2's wood ramp 900002104 (the ensemble calls it stairs on the cascade's box; its ends measure straight
// by the consensus fit, the view says slope) and a flight of seed 2 (900002203): the shipped bundle decides
// every frame as it does without the straight_* keys, but for stairs calls whose consensus cue on the
// outline rule's rectangle is straight with the view below -V: those become slope. The ramp gets frames back.
TEST(StraightSides, OnSeed2sWoodRampTheRuleGivesStairsBackToSlope) {
    auto ruled = ObstacleRecognizer::load(resource_path("models/obstacles"));
    if (!ruled) GTEST_SKIP() << ruled.error().what();
    ASSERT_TRUE(ruled->has_view_rule() && ruled->has_outline_rule());
    const fs::path dir = testing::shipped_variant(
        "ers_test_straight_sides", [](const std::string&) { return true; },
        [](Json& m) {
            testing::drop_detection_keys(
                m, [](const std::string& key) { return key.rfind("straight_", 0) == 0; });
        });
    ASSERT_FALSE(dir.empty());
    auto shipped = ObstacleRecognizer::load(dir.string());  // the shipped bundle without the rule
    ASSERT_TRUE(shipped) << shipped.error().what();
    ASSERT_EQ(shipped->params().straight_slope, 0.0);
    const RecognizerParams& p = ruled->params();
    ASSERT_EQ(p.straight_slope, 0.25);
    int given_back = 0, flight_stairs = 0, flight_frames = 0;
    for (const auto& [scenario, seed] : {std::pair<std::string, long long>{"slope-ahead", 900002104LL},
                                         std::pair<std::string, long long>{"stairs-ahead", 900002203LL}})
        for (const cv::Mat& grey : testing::sim_grey_frames(scenario, seed, 1)) {
            const Recognition rs = shipped->recognize(grey), rr = ruled->recognize(grey);
            ASSERT_EQ(rr.detected, rs.detected);
            ASSERT_EQ(rr.roi, rs.roi);
            if (scenario == "stairs-ahead") {
                ++flight_frames;
                flight_stairs += rr.cls == ObstacleClass::Stairs;
            }
            if (!rs.detected || rs.cls != ObstacleClass::Stairs) {
                EXPECT_EQ(rr.cls, rs.cls);
                EXPECT_FALSE(rr.straight_overruled);
                continue;
            }
            // the rule's inputs, measured apart: the consensus cue on the outline rule's rectangle
            const cv::Rect region = view_region(rs.roi, grey.size(), p.view_down, p.view_up, p.view_side);
            const double cue = ruled->outline_cue(grey, rs.roi, p.view_down, p.view_up, p.view_side,
                                                  p.outline_search(), SideFit::Consensus);
            ASSERT_GT(region.area(), 0);
            const ObstacleClass want = straight_sides_class(ObstacleClass::Stairs, cue, rs.view_margin,
                                                            p.straight_slope, p.straight_slope_view);
            EXPECT_EQ(rr.cls, want);
            EXPECT_EQ(rr.straight_overruled, want != ObstacleClass::Stairs);
            if (rr.cls != rs.cls) {
                EXPECT_EQ(rr.cls, ObstacleClass::Slope);
                given_back += scenario == "slope-ahead";
            }
        }
    EXPECT_GT(given_back, 5);  // 900002104: 17 frames of the stream calls on seed 2's records
    EXPECT_EQ(flight_frames, 60);
    RecordProperty("given_back", given_back);
    RecordProperty("flight_stairs", flight_stairs);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace ers::recognition
