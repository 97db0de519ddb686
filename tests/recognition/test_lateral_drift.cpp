// Session 24 (rec28): a stream's climbable call on a box that crosses the view (manifest "detection"
// "drift_frames" / "drift_px" / "drift_margin"). LateralDrift is the least-squares slope of the centre column
// of the last frames' overlapping best boxes; without the keys every stream frame is as before, with them a
// frame called stairs or slope whose box drifts faster than drift_px and whose verifier window is at most
// drift_margin is held, and a frame called wall never is.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/resources.hpp"
#include "recognition/obstacle_evidence.hpp"
#include "recognition/obstacle_recognizer.hpp"
#include "shipped_bundle_copy.hpp"
#include "verifier_walk.hpp"

namespace ers::recognition {
namespace {

// The frame's best box as the stream call keeps it, from recognize() and detect() / detection_margin():
// the accepted detection, else the one the verifier scores highest (test_verifier_window.cpp's walk).
cv::Rect best_box(const ObstacleRecognizer& rec, const cv::Mat& grey) {
    const Recognition r = rec.recognize(grey);
    if (r.detected) return r.roi;
    return testing::verifier_walk(rec, grey, true).best;
}

TEST(LateralDrift, IsTheSlopeOfTheOverlappingBoxesCentreColumn) {
    LateralDrift d;
    EXPECT_TRUE(std::isnan(d.drift_px(cv::Rect(100, 50, 120, 120))));
    // A box moving 3 px right each frame, a frame without a box and a box elsewhere in between.
    d.add(cv::Rect(100, 50, 120, 120), 20);
    d.add(cv::Rect(103, 50, 120, 120), 20);
    d.add(cv::Rect(), 20);
    d.add(cv::Rect(0, 0, 30, 30), 20);  // does not overlap: left out of the fit
    EXPECT_TRUE(std::isnan(d.drift_px(cv::Rect(109, 50, 120, 120))));  // 2 boxes < kMinBoxes
    d.add(cv::Rect(112, 50, 120, 120), 20);
    d.add(cv::Rect(115, 50, 120, 120), 20);
    EXPECT_NEAR(d.drift_px(cv::Rect(115, 50, 120, 120)), 3.0, 1e-9);
    // Only the last `frames` frames are kept: the box moving back left 2 px a frame takes over.
    for (int i = 1; i <= 5; ++i) d.add(cv::Rect(115 - 2 * i, 50, 120, 120), 5);
    EXPECT_EQ(d.size(), 5);
    EXPECT_NEAR(d.drift_px(cv::Rect(105, 50, 120, 120)), -2.0, 1e-9);
    // A box that sways back and forth does not drift.
    LateralDrift sway;
    for (int i = 0; i < 20; ++i) sway.add(cv::Rect(100 + (i % 2 == 0 ? 2 : -2), 50, 120, 120), 20);
    EXPECT_NEAR(sway.drift_px(cv::Rect(100, 50, 120, 120)), 0.0, 0.25);
}

TEST(DriftRule, WithoutTheKeysEveryStreamFrameIsAsBeforeAndWithThemOnlyClimbableCallsAreHeld) {
    auto rec = ObstacleRecognizer::load(resource_path("models/obstacles"));
    ASSERT_TRUE(rec.ok()) << rec.error().what();
    ASSERT_TRUE(rec->has_verifier());
    const RecognizerParams shipped = rec->params();
    EXPECT_EQ(shipped.drift_frames, 0);  // not shipped
    EXPECT_EQ(RecognizerParams::from_json(Json::object()).drift_frames, 0);
    EXPECT_TRUE(shipped.to_json().at("drift_frames").is_null());  // absent: bundles stay as they were
    RecognizerParams on = shipped;
    on.drift_frames = 20;
    on.drift_px = 1.5;
    on.drift_margin = 0.4;
    const RecognizerParams back = RecognizerParams::from_json(on.to_json());
    EXPECT_EQ(back.drift_frames, 20);
    EXPECT_EQ(back.drift_px, 1.5);
    EXPECT_EQ(back.drift_margin, 0.4);

    // Every frame of these walks (stride 1): a flight, people crossing, a wall. The people cross the view.
    std::vector<std::vector<cv::Mat>> walks;
    for (const char* sc : {"stairs-ahead", "people-crossing", "wall-ahead"})
        walks.push_back(testing::sim_grey_frames(sc, 3, 1));
    // A drift no box reaches: every stream frame is the shipped stream call's.
    on.drift_px = 1e9;
    on.drift_margin = 1e9;
    auto never = ObstacleRecognizer::load(resource_path("models/obstacles"));
    ASSERT_TRUE(never.ok());
    never->set_params(on);
    for (const auto& walk : walks) {
        RecognizerStream a, b;
        for (const cv::Mat& f : walk) {
            const Recognition x = rec->recognize(f, a), y = never->recognize(f, b);
            EXPECT_EQ(y.detected, x.detected);
            EXPECT_EQ(y.roi, x.roi);
            EXPECT_EQ(y.cls, x.cls);
            EXPECT_EQ(y.held, x.held);
        }
    }
    // Any drift and any margin: a climbable call is held exactly when kMinBoxes of the last 20 frames' best
    // boxes overlap it (its drift is then defined), a wall never; a frame the shipped stream call does not
    // report stays unreported.
    on.drift_px = -1.0;
    auto always = ObstacleRecognizer::load(resource_path("models/obstacles"));
    ASSERT_TRUE(always.ok());
    always->set_params(on);
    int walls = 0, held = 0;
    for (const auto& walk : walks) {
        RecognizerStream a, b;
        LateralDrift mirror;  // the rule's boxes, kept here from recognize() and detect() alone
        for (const cv::Mat& f : walk) {
            const Recognition x = rec->recognize(f, a), y = always->recognize(f, b);
            mirror.add(best_box(*rec, f), 20);
            if (!x.detected) {
                EXPECT_FALSE(y.detected);
                continue;
            }
            if (x.cls == ObstacleClass::Wall) {
                ++walls;
                EXPECT_TRUE(y.detected);
                EXPECT_FALSE(y.held);
                EXPECT_EQ(y.cls, ObstacleClass::Wall);
            } else {
                const bool defined = !std::isnan(mirror.drift_px(x.roi));
                EXPECT_EQ(y.held, defined);
                EXPECT_EQ(y.detected, !defined);
                held += y.held;
                if (y.held) {
                    EXPECT_EQ(y.cls, ObstacleClass::None);
                }
            }
        }
    }
    EXPECT_GT(walls, 10);
    EXPECT_GT(held, 10);
    RecordProperty("walls", walls);
    RecordProperty("held", held);
}

}  // namespace
}  // namespace ers::recognition
