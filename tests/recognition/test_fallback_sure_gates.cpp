// Session 26 (rec34): the wall fallback's second pair of gates. With manifest "detection"
// "fallback_sure_margin" / "fallback_sure_wall_margin" a fallback box is also taken when the verifier is
// surer of it (margin > the first) and stage 1 less sure (wall margin > the second) than the first pair
// asks. Without the keys every bundle decides as before; with them only frames without an accepted box
// change.
#include <gtest/gtest.h>

#include <filesystem>

#include "common/resources.hpp"
#include "recognition/obstacle_recognizer.hpp"
#include "shipped_bundle_copy.hpp"

namespace ers::recognition {
namespace {

namespace fs = std::filesystem;

bool is_sure_key(const std::string& key) {
    return key.rfind("fallback_sure_", 0) == 0;
}

// The shipped bundle (every file, every rule) with the second pair at `margin` / `wall_margin`, or without
// it when `margin` is 0.
fs::path shipped_with_sure_gates(const std::string& name, double margin, double wall_margin) {
    return testing::shipped_variant(
        name, [](const std::string&) { return true; },
        [&](Json& m) {
            testing::drop_detection_keys(m, is_sure_key);
            if (margin <= 0) return;
            m["detection"]["fallback_sure_margin"] = margin;
            m["detection"]["fallback_sure_wall_margin"] = wall_margin;
        });
}

TEST(FallbackSureGates, KeysRoundTripAndAreAbsentWithoutThem) {
    auto shipped = ObstacleRecognizer::load(resource_path("models/obstacles"));
    if (!shipped) GTEST_SKIP() << shipped.error().what();
    EXPECT_EQ(shipped->params().fallback_sure_margin, 0.8);  // shipped since session 26
    EXPECT_EQ(shipped->params().fallback_sure_wall_margin, 0.3);
    const fs::path off = shipped_with_sure_gates("ers_test_fallback_sure_keys", 0, 0);
    auto base = ObstacleRecognizer::load(off.string());
    ASSERT_TRUE(base) << base.error().what();
    EXPECT_EQ(base->params().fallback_sure_margin, 0.0);
    EXPECT_FALSE(base->params().to_json().contains("fallback_sure_margin"));
    EXPECT_FALSE(base->params().to_json().contains("fallback_sure_wall_margin"));
    fs::remove_all(off);
    RecognizerParams p;
    p.fallback_neighbors = 1;
    p.fallback_margin = 0.65;
    p.fallback_wall_margin = 0.6;
    p.fallback_sure_margin = 0.8;
    p.fallback_sure_wall_margin = 0.3;
    const RecognizerParams q = RecognizerParams::from_json(p.to_json());
    EXPECT_EQ(q.fallback_sure_margin, 0.8);
    EXPECT_EQ(q.fallback_sure_wall_margin, 0.3);
    p.fallback_sure_margin = 0.0;
    EXPECT_FALSE(p.to_json().contains("fallback_sure_margin"));
    EXPECT_EQ(RecognizerParams::from_json(p.to_json()).fallback_sure_margin, 0.0);
}

TEST(FallbackSureGates, AFallbackBoxPassesEitherPair) {
    const fs::path on = shipped_with_sure_gates("ers_test_fallback_sure_on", 0.8, 0.3);
    const fs::path off = shipped_with_sure_gates("ers_test_fallback_sure_off", 0, 0);
    ASSERT_FALSE(on.empty());
    auto rec = ObstacleRecognizer::load(on.string());
    if (!rec) GTEST_SKIP() << rec.error().what();
    auto base = ObstacleRecognizer::load(off.string());
    ASSERT_TRUE(base) << base.error().what();
    ASSERT_EQ(rec->params().fallback_margin, 0.65);  // the shipped first pair
    ASSERT_EQ(rec->params().fallback_wall_margin, 0.6);
    const Detection box{cv::Rect(0, 0, 200, 200), 30, false}, fb{cv::Rect(0, 0, 200, 200), 3, true};
    EXPECT_TRUE(rec->accepts(box, 0.1, -2.0));  // an ordinary detection: the verifier alone
    EXPECT_TRUE(rec->accepts(fb, 0.7, 0.61));   // the first pair
    EXPECT_TRUE(rec->accepts(fb, 0.85, 0.35));  // the second pair
    EXPECT_FALSE(base->accepts(fb, 0.85, 0.35));
    EXPECT_FALSE(rec->accepts(fb, 0.8, 0.5));  // strictly above both
    EXPECT_FALSE(rec->accepts(fb, 2.0, 0.3));
    EXPECT_FALSE(rec->accepts(fb, 0.75, 0.5));  // neither pair
    EXPECT_FALSE(rec->accepts(fb, 2.0, -0.5));  // a climbable call
    EXPECT_DOUBLE_EQ(rec->params().fallback_wall_floor(), 0.3);
    EXPECT_DOUBLE_EQ(base->params().fallback_wall_floor(), 0.6);
    fs::remove_all(on);
    fs::remove_all(off);
}

// Held-out seed 42's 900042003 (a concrete wall at 2.4-2.7 m, its top out of the frame; the cascade boxes
// it on 1 of 60 frames): every frame, the shipped bundle with and without the second pair. A frame changes
// only where the shipped call took no box, and then it is a wall on a fallback box that only the second
// pair passes. An obstacle-free stream whose fallback boxes stage 1 calls a wall weakly (seed 3's
// people-crossing 900003307) keeps every call.
TEST(FallbackSureGates, TheUnsureWallGetsWallsAndNothingElseChanges) {
    const fs::path on = shipped_with_sure_gates("ers_test_fallback_sure_wall_on", 0.8, 0.3);
    const fs::path off = shipped_with_sure_gates("ers_test_fallback_sure_wall_off", 0, 0);
    ASSERT_FALSE(on.empty());
    auto rec = ObstacleRecognizer::load(on.string());
    if (!rec) GTEST_SKIP() << rec.error().what();
    auto base = ObstacleRecognizer::load(off.string());
    ASSERT_TRUE(base) << base.error().what();
    int gained = 0, frames = 0;
    for (const auto& [scenario, seed] : {std::pair<std::string, long long>{"wall-ahead", 900042003LL},
                                         std::pair<std::string, long long>{"people-crossing", 900003307LL}})
        for (const cv::Mat& grey : testing::sim_grey_frames(scenario, seed, 1)) {
            ++frames;
            const Recognition r0 = base->recognize(grey), r1 = rec->recognize(grey);
            if (r0.detected) {  // the same box and call as before
                EXPECT_TRUE(r1.detected);
                EXPECT_EQ(r1.roi, r0.roi);
                EXPECT_EQ(r1.cls, r0.cls);
                continue;
            }
            if (!r1.detected) continue;
            EXPECT_EQ(scenario, "wall-ahead");
            EXPECT_EQ(r1.cls, ObstacleClass::Wall);
            EXPECT_GT(r1.object_margin, 0.8);  // the second pair, not the first
            EXPECT_GT(r1.wall_margin, 0.3);
            EXPECT_FALSE(r1.object_margin > 0.65 && r1.wall_margin > 0.6);
            ++gained;
        }
    EXPECT_EQ(frames, 120);
    RecordProperty("gained", gained);
    // Measured (session 26): 8 of the 60 wall frames (the stream eval too: 4 -> 12 walls); none without
    // the second pair.
    EXPECT_GE(gained, 5);
    fs::remove_all(on);
    fs::remove_all(off);
}

}  // namespace
}  // namespace ers::recognition
