// Session 26 (rec33): the ends' steps (side_steps.hpp) and the stepped-ends rule. With manifest "detection"
// "stepped_stairs" T a frame called slope after the view, outline and straight-sides rules becomes stairs
// when both its ends, on the class box grown by the view's region, stand still and jump as a staircase's do
// (side_steps >= T on each); "stepped_stairs_view" / "stepped_stairs_floor" gate it on the view margin and
// the stage-2 mean. Without the key a bundle decides as before.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <random>

#include "common/resources.hpp"
#include "recognition/aligned_view.hpp"
#include "recognition/obstacle_recognizer.hpp"
#include "recognition/side_steps.hpp"
#include "recognition_test_util.hpp"
#include "shipped_bundle_copy.hpp"

namespace ers::recognition {
namespace {

namespace fs = std::filesystem;

bool is_stepped_key(const std::string& key) {
    return key.rfind("stepped_", 0) == 0;
}

TEST(SideSteps, AStaircaseEndStandsStillAndJumpsAStraightSlantedEndMovesOnEveryRow) {
    std::mt19937_64 rng(5);
    const cv::Rect r(30, 50, 140, 70);
    auto [ramp, flight] = testing::ramp_and_flight(rng);
    const EndSteps straight = side_steps(ramp, r), stepped = side_steps(flight, r);
    EXPECT_LT(straight.left, 0.3);
    EXPECT_LT(straight.right, 0.3);
    EXPECT_GT(straight.left, -1.0);  // measured
    EXPECT_GT(straight.right, -1.0);
    EXPECT_GT(stepped.left, 0.7);
    EXPECT_GT(stepped.right, 0.7);
    // an upright end does not widen: 0; too small a rectangle: -1
    cv::Mat box = testing::noise_image({240, 200}, rng, 170, 4);
    cv::rectangle(box, cv::Rect(50, 58, 100, 60), cv::Scalar(80), cv::FILLED);
    EXPECT_EQ(side_steps(box, r).left, 0.0);
    EXPECT_EQ(side_steps(box, r).right, 0.0);
    EXPECT_EQ(side_steps(ramp, cv::Rect(30, 50, 12, 8)).left, -1.0);
    // the frame's own colour image reads as its grey
    cv::Mat bgr;
    cv::cvtColor(flight, bgr, cv::COLOR_GRAY2BGR);
    EXPECT_EQ(side_steps(bgr, r).left, stepped.left);
}

TEST(SteppedEnds, ASlopeCallWithBothEndsSteppedBecomesStairs) {
    const auto St = ObstacleClass::Stairs, Sl = ObstacleClass::Slope, W = ObstacleClass::Wall;
    EXPECT_EQ(stepped_ends_class(Sl, 0.6, 0.7, -1.0, -1.0, 0.5, 0.0, 0.0), St);
    EXPECT_EQ(stepped_ends_class(Sl, 0.5, 0.5, -1.0, -1.0, 0.5, 0.0, 0.0), St);   // at the threshold
    EXPECT_EQ(stepped_ends_class(Sl, 0.4, 0.7, -1.0, -1.0, 0.5, 0.0, 0.0), Sl);   // one end straight
    EXPECT_EQ(stepped_ends_class(Sl, 0.7, -1.0, -1.0, -1.0, 0.5, 0.0, 0.0), Sl);  // one end not measurable
    EXPECT_EQ(stepped_ends_class(Sl, 0.6, 0.7, -1.0, -1.0, 0.0, 0.0, 0.0), Sl);   // 0: off
    EXPECT_EQ(stepped_ends_class(Sl, 0.6, 0.7, -1.0, -1.0, 0.5, 0.75, 0.0), Sl);  // the view not above -V
    EXPECT_EQ(stepped_ends_class(Sl, 0.6, 0.7, -0.5, -1.0, 0.5, 0.75, 0.0), St);
    EXPECT_EQ(stepped_ends_class(Sl, 0.6, 0.7, -0.5, -1.6, 0.5, 0.75, 1.5), Sl);  // stage 2 below -M
    EXPECT_EQ(stepped_ends_class(Sl, 0.6, 0.7, -0.5, -1.4, 0.5, 0.75, 1.5), St);
    EXPECT_EQ(stepped_ends_class(St, 0.0, 0.0, -1.0, -1.0, 0.5, 0.0, 0.0), St);  // stairs is never made slope
    EXPECT_EQ(stepped_ends_class(W, 0.9, 0.9, 1.0, 0.0, 0.5, 0.0, 0.0), W);
}

TEST(SteppedEnds, TheKeysRoundTripAndAbsentAreOff) {
    const RecognizerParams d;
    EXPECT_EQ(d.stepped_stairs, 0.0);
    EXPECT_FALSE(d.to_json().contains("stepped_stairs"));
    EXPECT_FALSE(d.to_json().contains("stepped_stairs_view"));
    EXPECT_FALSE(d.to_json().contains("stepped_stairs_floor"));
    Json j = d.to_json();
    j["stepped_stairs"] = 0.5;
    j["stepped_stairs_view"] = 0.75;
    j["stepped_stairs_floor"] = 1.5;
    const RecognizerParams q = RecognizerParams::from_json(RecognizerParams::from_json(j).to_json());
    EXPECT_EQ(q.stepped_stairs, 0.5);
    EXPECT_EQ(q.stepped_stairs_view, 0.75);
    EXPECT_EQ(q.stepped_stairs_floor, 1.5);
    j["stepped_stairs"] = -1.0;
    EXPECT_EQ(RecognizerParams::from_json(j).stepped_stairs, 0.0);
    auto shipped = ObstacleRecognizer::load(resource_path("models/obstacles"));
    if (!shipped) GTEST_SKIP();
    EXPECT_EQ(shipped->params().stepped_stairs, 0.4);  // shipped since session 26
    EXPECT_EQ(shipped->params().stepped_stairs_view, 0.75);
    const fs::path off = testing::shipped_without("ers_test_stepped_keys", is_stepped_key);
    auto base = ObstacleRecognizer::load(off.string());
    ASSERT_TRUE(base) << base.error().what();
    EXPECT_EQ(base->params().stepped_stairs, 0.0);
    EXPECT_FALSE(base->params().to_json().contains("stepped_stairs"));
    fs::remove_all(off);
}

// Seed 42's low-riser flight 900042201 (5 x 3.6 cm, plaster on plaster: stage 2 calls a third of its frames
// slope, on the truth's box too) and a ramp of the same seed (900042103): a shipped copy with the key decides
// every frame as the shipped bundle without it (the rule is shipped since session 26), but for slope calls
// whose ends, measured apart on the class box grown by the view's region, both step: those become stairs.
// Without the rule no frame would change and the test would fail.
TEST(SteppedEnds, OnALowRiserFlightTheRuleGivesSlopeCallsBackToStairs) {
    if (!ObstacleRecognizer::load(resource_path("models/obstacles"))) GTEST_SKIP();
    const fs::path base_dir = testing::shipped_without("ers_test_stepped_ends_base", is_stepped_key);
    auto shipped = ObstacleRecognizer::load(base_dir.string());
    ASSERT_TRUE(shipped) << shipped.error().what();
    ASSERT_EQ(shipped->params().stepped_stairs, 0.0);
    const fs::path dir = testing::shipped_variant(
        "ers_test_stepped_ends", [](const std::string&) { return true; },
        [](Json& m) {
            testing::drop_detection_keys(m, is_stepped_key);
            m["detection"]["stepped_stairs"] = 0.5;
        });
    ASSERT_FALSE(dir.empty());
    auto ruled = ObstacleRecognizer::load(dir.string());
    ASSERT_TRUE(ruled) << ruled.error().what();
    const RecognizerParams& p = ruled->params();
    ASSERT_EQ(p.stepped_stairs, 0.5);
    int given_back = 0, ramp_lost = 0;
    for (const auto& [scenario, seed] : {std::pair<std::string, long long>{"stairs-ahead", 900042201LL},
                                         std::pair<std::string, long long>{"slope-ahead", 900042103LL}})
        for (const cv::Mat& grey : testing::sim_grey_frames(scenario, seed, 1)) {
            const Recognition rs = shipped->recognize(grey), rr = ruled->recognize(grey);
            ASSERT_EQ(rr.detected, rs.detected);
            ASSERT_EQ(rr.roi, rs.roi);
            if (!rs.detected || rs.cls != ObstacleClass::Slope || rs.straight_overruled) {
                EXPECT_EQ(rr.cls, rs.cls);
                EXPECT_FALSE(rr.stepped_overruled);
                continue;
            }
            // the rule's inputs, measured apart: both ends' steps on the class box grown by the view's region
            const cv::Rect region = view_region(rs.roi, grey.size(), p.view_down, p.view_up, p.view_side);
            ASSERT_GT(region.area(), 0);
            const EndSteps e = side_steps(grey, region);
            const ObstacleClass want =
                stepped_ends_class(ObstacleClass::Slope, e.left, e.right, rs.view_margin, rs.stairs_margin,
                                   p.stepped_stairs, 0.0, 0.0);
            EXPECT_EQ(rr.cls, want);
            EXPECT_EQ(rr.stepped_overruled, want != ObstacleClass::Slope);
            EXPECT_EQ(rr.steps_left, e.left);
            EXPECT_EQ(rr.steps_right, e.right);
            if (rr.cls != rs.cls) {
                given_back += scenario == "stairs-ahead";
                ramp_lost += scenario == "slope-ahead";
            }
        }
    EXPECT_GT(given_back, 0);
    RecordProperty("given_back", given_back);
    RecordProperty("ramp_lost", ramp_lost);
    fs::remove_all(dir);
    fs::remove_all(base_dir);
}

}  // namespace
}  // namespace ers::recognition
