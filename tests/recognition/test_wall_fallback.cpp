// Session 23 (rec23): the wall fallback. With manifest "detection" "fallback_neighbors" a frame where no
// group of raw cascade windows reaches min_neighbors gets the same windows grouped at the lower threshold
// (large boxes only) as fallback detections, which recognize() takes only when the verifier is sure of them
// and stage 1 calls them a wall. Without the keys every bundle detects and decides as before.
#include <gtest/gtest.h>

#include <filesystem>

#include "common/resources.hpp"
#include "recognition/model_bundle.hpp"
#include "recognition/obstacle_recognizer.hpp"
#include "shipped_bundle_copy.hpp"

namespace ers::recognition {
namespace {

namespace fs = std::filesystem;

// The session-23 wall the cascade barely fires on (bright noise texture, 2.5-2.7 m; held-out seed 13's
// 900013003, no box on all 60 frames with the shipped detection): grey frames 0, 3, ..., 57.
std::vector<cv::Mat> silent_wall_frames() {
    return testing::sim_grey_frames("wall-ahead", 900013003, 3);
}

bool is_fallback_key(const std::string& key) {
    return key.rfind("fallback_", 0) == 0;
}

// The shipped bundle without its wall fallback (shipped since session 23), as every bundle before it.
std::string bundle_without_fallback(const std::string& name) {
    return testing::shipped_bundle_copy(name, {},
                                        [](Json& m) { testing::drop_detection_keys(m, is_fallback_key); })
        .string();
}

std::string bundle_with_fallback(const std::string& name, int neighbours, int min_side, double margin,
                                 double wall_margin) {
    return testing::shipped_bundle_copy(name, {},
                                        [&](Json& m) {
                                            // rec23's pair alone: not rec34's second pair (shipped since
                                            // session 26)
                                            testing::drop_detection_keys(m, is_fallback_key);
                                            Json& d = m["detection"];
                                            d["fallback_neighbors"] = neighbours;
                                            d["fallback_min_side_px"] = min_side;
                                            d["fallback_margin"] = margin;
                                            d["fallback_wall_margin"] = wall_margin;
                                        })
        .string();
}

TEST(WallFallback, KeysRoundTripAndAreAbsentWithoutThem) {
    auto shipped = ObstacleRecognizer::load(resource_path("models/obstacles"));
    if (!shipped) GTEST_SKIP() << shipped.error().what();
    EXPECT_EQ(shipped->params().fallback_neighbors, 1);  // shipped since session 23
    const std::string base_dir = bundle_without_fallback("ers_test_wall_fallback_keys");
    auto base = ObstacleRecognizer::load(base_dir);
    ASSERT_TRUE(base) << base.error().what();
    EXPECT_EQ(base->params().fallback_neighbors, 0);
    EXPECT_FALSE(base->params().to_json().contains("fallback_neighbors"));
    fs::remove_all(base_dir);
    RecognizerParams p;
    p.fallback_neighbors = 2;
    p.fallback_min_side_px = 80;
    p.fallback_margin = 0.65;
    p.fallback_wall_margin = 0.6;
    const RecognizerParams q = RecognizerParams::from_json(p.to_json());
    EXPECT_EQ(q.fallback_neighbors, 2);
    EXPECT_EQ(q.fallback_min_side_px, 80);
    EXPECT_EQ(q.fallback_margin, 0.65);
    EXPECT_EQ(q.fallback_wall_margin, 0.6);
}

TEST(WallFallback, AFallbackBoxNeedsTheVerifiersMarginAndAStageOneWall) {
    const std::string dir = bundle_with_fallback("ers_test_wall_fallback_accepts", 1, 80, 0.65, 0.6);
    ASSERT_FALSE(dir.empty());
    auto rec = ObstacleRecognizer::load(dir);
    if (!rec) GTEST_SKIP() << rec.error().what();
    const Detection box{cv::Rect(0, 0, 200, 200), 30, false}, fb{cv::Rect(0, 0, 200, 200), 3, true};
    EXPECT_TRUE(rec->accepts(box, 0.1, -2.0));  // an ordinary detection: the verifier alone
    EXPECT_FALSE(rec->accepts(box, 0.0, 2.0));
    EXPECT_TRUE(rec->accepts(fb, 0.7, 0.61));
    EXPECT_FALSE(rec->accepts(fb, 0.65, 2.0));  // strictly above both
    EXPECT_FALSE(rec->accepts(fb, 0.9, 0.6));
    EXPECT_FALSE(rec->accepts(fb, 2.0, -1.0));  // a climbable call
    fs::remove_all(dir);
}

TEST(WallFallback, StageOneAloneGivesPredictsWallMarginBitForBit) {
    auto b = ModelBundle::load(resource_path("models/obstacles"));
    if (!b) GTEST_SKIP() << b.error().what();
    int walls = 0, climbable = 0;
    for (const std::string sc : {"wall-ahead", "slope-ahead", "open-floor"})
        for (const cv::Mat& grey : testing::sim_grey_frames(sc))
            for (const cv::Rect& box : {cv::Rect(40, 0, 240, 240), cv::Rect(100, 60, 120, 120)}) {
                const cv::Mat f = b->pca.project(b->pca.vector_of(grey, box));
                const auto d = b->svm.predict(f);
                EXPECT_EQ(b->svm.wall_margin(f), d.wall_margin);
                (d.wall_margin > 0 ? walls : climbable)++;
            }
    EXPECT_GT(walls, 0);
    EXPECT_GT(climbable, 0);
}

TEST(WallFallback, TheSilentWallIsFoundAndEveryOtherFrameDecidesAsBefore) {
    if (!ObstacleRecognizer::load(resource_path("models/obstacles"))) GTEST_SKIP();
    const std::string base_dir = bundle_without_fallback("ers_test_wall_fallback_base");
    auto base = ObstacleRecognizer::load(base_dir);  // the shipped bundle without the fallback
    ASSERT_TRUE(base) << base.error().what();
    const std::string dir = bundle_with_fallback("ers_test_wall_fallback", 1, 80, 0.65, 0.6);
    ASSERT_FALSE(dir.empty());
    auto rec = ObstacleRecognizer::load(dir);
    ASSERT_TRUE(rec) << rec.error().what();
    const auto frames = silent_wall_frames();
    ASSERT_EQ(frames.size(), 20u);
    int silent = 0, fallback_boxes = 0, walls = 0;
    for (const cv::Mat& grey : frames) {
        const auto d0 = base->detect(grey);
        const auto d1 = rec->detect(grey);
        const Recognition r0 = base->recognize(grey);
        const Recognition r1 = rec->recognize(grey);
        if (!d0.empty()) {  // the cascade fired: the same detections, the same decision
            ASSERT_EQ(d1.size(), d0.size());
            for (std::size_t i = 0; i < d0.size(); ++i) {
                EXPECT_EQ(d1[i].box, d0[i].box);
                EXPECT_EQ(d1[i].neighbours, d0[i].neighbours);
                EXPECT_FALSE(d1[i].fallback);
            }
            EXPECT_EQ(r1.cls, r0.cls);
            EXPECT_EQ(r1.roi, r0.roi);
            continue;
        }
        ++silent;
        EXPECT_EQ(r0.cls, ObstacleClass::None);
        for (const Detection& d : d1) {
            EXPECT_TRUE(d.fallback);
            EXPECT_LT(d.neighbours, base->params().min_neighbors + 1);
            EXPECT_GE(d.box.width, 160);  // 80 reference pixels in a 240-row frame
        }
        fallback_boxes += !d1.empty();
        if (r1.detected) {
            EXPECT_GT(r1.object_margin, 0.65);
            EXPECT_GT(r1.wall_margin, 0.6);
        }
        walls += r1.cls == ObstacleClass::Wall;
    }
    // Measured (session 23): all 20 frames silent, 15 with a fallback box, 14 of them walls (none without
    // the keys).
    EXPECT_GT(silent, 15);
    EXPECT_GT(fallback_boxes, 10);
    EXPECT_GT(walls, 10);
    fs::remove_all(dir);
    fs::remove_all(base_dir);
}

TEST(WallFallback, OnOpenCVsPlainSearchTheBoxesStayDetectMultiScalesOwn) {
    // level_step 0: detectMultiScale groups the windows itself; its raw windows are asked for only when it
    // found no group.
    auto plain = [](const std::string& name, bool keys) {
        return testing::shipped_bundle_copy(name, {},
                                            [&](Json& m) {
                                                Json& d = m["detection"];
                                                d["level_step"] = 0;
                                                testing::drop_detection_keys(m, is_fallback_key);
                                                if (!keys) return;
                                                d["fallback_neighbors"] = 1;
                                                d["fallback_min_side_px"] = 80;
                                                d["fallback_margin"] = 0.65;
                                                d["fallback_wall_margin"] = 0.6;
                                            })
            .string();
    };
    const std::string d0 = plain("ers_test_wall_fallback_plain0", false);
    const std::string d1 = plain("ers_test_wall_fallback_plain1", true);
    ASSERT_FALSE(d0.empty());
    auto r0 = ObstacleRecognizer::load(d0);
    if (!r0) GTEST_SKIP() << r0.error().what();
    auto r1 = ObstacleRecognizer::load(d1);
    ASSERT_TRUE(r1) << r1.error().what();
    int silent = 0, fallback_boxes = 0;
    for (const cv::Mat& grey : silent_wall_frames()) {
        const auto a = r0->detect(grey);
        const auto b = r1->detect(grey);
        if (!a.empty()) {
            ASSERT_EQ(b.size(), a.size());
            for (std::size_t i = 0; i < a.size(); ++i) {
                EXPECT_EQ(b[i].box, a[i].box);
                EXPECT_EQ(b[i].neighbours, a[i].neighbours);
                EXPECT_FALSE(b[i].fallback);
            }
            continue;
        }
        ++silent;
        for (const Detection& d : b) EXPECT_TRUE(d.fallback);
        fallback_boxes += !b.empty();
    }
    EXPECT_GT(silent, 5);
    EXPECT_GT(fallback_boxes, 0);
    fs::remove_all(d0);
    fs::remove_all(d1);
}

}  // namespace
}  // namespace ers::recognition
