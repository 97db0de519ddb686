// Session 25 (rec29): the wall memory (manifest "detection" "wall_memory_frames" / "wall_memory_count" /
// "wall_memory_iou" / "wall_memory_margin" / "wall_memory_wall_margin"). WallMemory counts the last frames
// called wall on an overlapping box; without the keys every stream frame is as before, with them a frame
// whose boxes the verifier all rejected is called wall only where the stream called walls before, and only
// when stage 1 and the class vote say wall.
#include <gtest/gtest.h>

#include <vector>

#include "common/resources.hpp"
#include "recognition/obstacle_evidence.hpp"
#include "recognition/obstacle_recognizer.hpp"
#include "shipped_bundle_copy.hpp"
#include "verifier_walk.hpp"

namespace ers::recognition {
namespace {

// The frame's best rejected box as the stream call keeps it (the verifier window's), from detect() and
// detection_margin() alone, and its margin; an empty box when a detection is accepted.
std::pair<cv::Rect, double> best_rejected(const ObstacleRecognizer& rec, const cv::Mat& grey) {
    const testing::VerifierWalk w = testing::verifier_walk(rec, grey, true);
    if (w.accepted.area() > 0) return {cv::Rect(), 0.0};
    return {w.best, w.best_margin};
}

TEST(WallMemory, CountsTheKeptWallBoxesOverlappingABox) {
    WallMemory w;
    const cv::Rect wall(80, 20, 170, 170);
    EXPECT_EQ(w.count(wall, 0.7), 0);
    w.add(wall, 4);
    w.add(cv::Rect(), 4);                   // a frame not called wall
    w.add(cv::Rect(84, 24, 164, 164), 4);   // IoU 0.93
    w.add(cv::Rect(150, 20, 170, 170), 4);  // IoU 0.34: another place
    EXPECT_EQ(w.count(wall, 0.7), 2);
    EXPECT_EQ(w.count(wall, 0.3), 3);
    // Only the last `frames` are kept: the first wall box goes.
    w.add(cv::Rect(), 4);
    EXPECT_EQ(w.size(), 4);
    EXPECT_EQ(w.count(wall, 0.7), 1);
    w.reset();
    EXPECT_EQ(w.count(wall, 0.0), 0);
}

TEST(WallMemory, KeysRoundTripAbsentAreOffAndTheShippedBundleCarriesThem) {
    const RecognizerParams off = RecognizerParams::from_json(Json::object());
    EXPECT_EQ(off.wall_memory_frames, 0);
    EXPECT_TRUE(off.to_json().at("wall_memory_frames").is_null());  // absent: bundles stay as they were
    EXPECT_TRUE(off.to_json().at("wall_memory_count").is_null());
    auto rec = ObstacleRecognizer::load(resource_path("models/obstacles"));
    ASSERT_TRUE(rec.ok()) << rec.error().what();
    const RecognizerParams shipped = rec->params();
    EXPECT_EQ(shipped.wall_memory_frames, 10);  // shipped in session 25
    EXPECT_EQ(shipped.wall_memory_count, 3);
    RecognizerParams on = shipped;
    on.wall_memory_frames = 12;
    on.wall_memory_count = 4;
    on.wall_memory_iou = 0.6;
    on.wall_memory_margin = 0.25;
    on.wall_memory_wall_margin = 0.75;
    const RecognizerParams back = RecognizerParams::from_json(on.to_json());
    EXPECT_EQ(back.wall_memory_frames, 12);
    EXPECT_EQ(back.wall_memory_count, 4);
    EXPECT_EQ(back.wall_memory_iou, 0.6);
    EXPECT_EQ(back.wall_memory_margin, 0.25);
    EXPECT_EQ(back.wall_memory_wall_margin, 0.75);
}

// Held-out seed 34's plain bright wall (900034001, noise L1.00 filling the frame's top): the verifier rejects
// its box on about half the frames, between frames it accepts. Every frame of the walk (stride 1), and a
// flight and people crossing: with the keys a frame differs from the shipped stream call only when that call
// reported nothing, the frame's best rejected box has margin > -wall_memory_margin, >= wall_memory_count of
// the last frames' wall calls (kept here from the shipped calls) overlap it, and remembered_wall() says
// wall; it is then that box, called wall.
TEST(WallMemory, ARejectedBoxIsCalledWallOnlyWhereTheStreamCalledWallsBefore) {
    auto rec = ObstacleRecognizer::load(resource_path("models/obstacles"));
    ASSERT_TRUE(rec.ok()) << rec.error().what();
    ASSERT_TRUE(rec->has_verifier());
    RecognizerParams shipped_off = rec->params();  // the shipped bundle without its wall memory
    shipped_off.wall_memory_frames = 0;
    rec->set_params(shipped_off);
    RecognizerParams on = rec->params();
    on.wall_memory_frames = 10;
    on.wall_memory_count = 3;
    on.wall_memory_iou = 0.7;
    on.wall_memory_margin = 0.5;
    on.wall_memory_wall_margin = 0.5;
    auto mem = ObstacleRecognizer::load(resource_path("models/obstacles"));
    ASSERT_TRUE(mem.ok());
    mem->set_params(on);
    int remembered = 0, frames = 0;
    for (const auto& [sc, seed] : std::vector<std::pair<const char*, long long>>{
             {"wall-ahead", 900034001}, {"stairs-ahead", 3}, {"people-crossing", 3}}) {
        RecognizerStream a, b;
        WallMemory mirror;  // the stream's wall calls, kept here from the shipped calls
        for (const cv::Mat& f : testing::sim_grey_frames(sc, seed, 1)) {
            ++frames;
            const Recognition x = rec->recognize(f, a), y = mem->recognize(f, b);
            bool expect = false;
            cv::Rect box;
            if (!x.detected && !x.held) {
                const auto [r, m] = best_rejected(*rec, f);
                box = r;
                expect = r.area() > 0 && m > -on.wall_memory_margin &&
                         mirror.count(r, on.wall_memory_iou) >= 3 &&
                         mem->remembered_wall(f, r).cls == ObstacleClass::Wall;
            }
            EXPECT_EQ(y.remembered, expect) << sc << " frame " << frames;
            if (expect) {
                ++remembered;
                EXPECT_TRUE(y.detected);
                EXPECT_EQ(y.cls, ObstacleClass::Wall);
                EXPECT_EQ(y.roi, box);
                mirror.add(cv::Rect(), 10);  // a remembered wall is not a call the memory counts
            } else {
                EXPECT_EQ(y.detected, x.detected);
                EXPECT_EQ(y.roi, x.roi);
                EXPECT_EQ(y.cls, x.cls);
                EXPECT_EQ(y.held, x.held);
                mirror.add(x.detected && x.cls == ObstacleClass::Wall ? x.roi : cv::Rect(), 10);
            }
        }
    }
    EXPECT_GT(remembered, 5);  // 900034001's frames between accepted walls
    RecordProperty("remembered", remembered);
}

}  // namespace
}  // namespace ers::recognition
