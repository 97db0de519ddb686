// Evidence over a stream's frames (session 16): a stray frame inside a run of frames on one obstacle takes
// the run's class, a box that does not overlap the run starts afresh, frames without a box let the run
// decay, and frames <= 1 is this frame alone. Session 23 (rec24): VerifierWindow, the verifier's margins over
// the last frames.
#include <gtest/gtest.h>

#include "recognition/obstacle_evidence.hpp"

namespace ers::recognition {
namespace {

// The camera sways: each frame's box a few pixels off the last.
cv::Rect swayed(int i) {
    return {100 + (i % 3) * 3, 60 + (i % 2) * 2, 120 + (i % 2) * 4, 120};
}

TEST(ObstacleEvidence, AStrayFrameInsideARunTakesTheRunsClass) {
    ObstacleEvidence ev;
    for (int i = 0; i < 4; ++i) EXPECT_EQ(ev.add(swayed(i), ObstacleClass::Stairs, 5), ObstacleClass::Stairs);
    EXPECT_EQ(ev.add(swayed(4), ObstacleClass::Slope, 5), ObstacleClass::Stairs);  // the stray frame
    EXPECT_EQ(ev.size(), 5);
    EXPECT_EQ(ev.add(swayed(5), ObstacleClass::Stairs, 5), ObstacleClass::Stairs);
    EXPECT_EQ(ev.size(), 5);  // the last 5 frames only
    // A wall seen in one frame of a run of slopes is decided a slope too: the class, not only stage 2's.
    ObstacleEvidence w;
    for (int i = 0; i < 3; ++i) w.add(swayed(i), ObstacleClass::Slope, 3);
    EXPECT_EQ(w.add(swayed(3), ObstacleClass::Wall, 3), ObstacleClass::Slope);
    // A tie goes to this frame's class: two slopes after two stairs in a window of 4 are slopes.
    ObstacleEvidence t;
    t.add(swayed(0), ObstacleClass::Stairs, 4);
    t.add(swayed(1), ObstacleClass::Stairs, 4);
    EXPECT_EQ(t.add(swayed(2), ObstacleClass::Slope, 4), ObstacleClass::Stairs);
    EXPECT_EQ(t.add(swayed(3), ObstacleClass::Slope, 4), ObstacleClass::Slope);
    // Once the run has changed class for good, the evidence follows it.
    EXPECT_EQ(t.add(swayed(4), ObstacleClass::Slope, 4), ObstacleClass::Slope);
}

TEST(ObstacleEvidence, ANewObstacleStartsAfresh) {
    ObstacleEvidence ev;
    for (int i = 0; i < 5; ++i) ev.add(swayed(i), ObstacleClass::Stairs, 5);
    // Another box elsewhere in the frame (no overlap): its own class, and a run of one frame.
    EXPECT_EQ(ev.add({0, 0, 60, 60}, ObstacleClass::Wall, 5), ObstacleClass::Wall);
    EXPECT_EQ(ev.size(), 1);
    // A box that overlaps the last one by less than kMinIou is another obstacle too.
    const cv::Rect a(0, 0, 100, 100), b(70, 0, 100, 100);
    EXPECT_LT(box_iou(a, b), ObstacleEvidence::kMinIou);
    ObstacleEvidence e2;
    for (int i = 0; i < 3; ++i) e2.add(a, ObstacleClass::Stairs, 5);
    EXPECT_EQ(e2.add(b, ObstacleClass::Slope, 5), ObstacleClass::Slope);
    EXPECT_EQ(e2.size(), 1);
    e2.reset();
    EXPECT_EQ(e2.size(), 0);
}

TEST(ObstacleEvidence, FramesWithoutABoxLetTheRunDecay) {
    ObstacleEvidence ev;
    for (int i = 0; i < 3; ++i) ev.add(swayed(i), ObstacleClass::Stairs, 5);
    ev.miss();  // lost for a frame: the run keeps two of its frames
    EXPECT_EQ(ev.size(), 2);
    EXPECT_EQ(ev.add(swayed(3), ObstacleClass::Slope, 5), ObstacleClass::Stairs);
    for (int i = 0; i < 5; ++i) ev.miss();  // lost for longer: gone
    EXPECT_EQ(ev.size(), 0);
    EXPECT_EQ(ev.add(swayed(4), ObstacleClass::Slope, 5), ObstacleClass::Slope);
}

TEST(ObstacleEvidence, OneFrameIsThisFrameAlone) {
    ObstacleEvidence ev;
    for (int i = 0; i < 4; ++i) ev.add(swayed(i), ObstacleClass::Stairs, 5);
    EXPECT_EQ(ev.add(swayed(4), ObstacleClass::Slope, 1), ObstacleClass::Slope);
    EXPECT_EQ(ev.add(swayed(5), ObstacleClass::Slope, 0), ObstacleClass::Slope);
    EXPECT_EQ(ev.size(), 0);
}

// Session 23 (rec24): the verifier's margins over a stream's last frames.
TEST(VerifierWindow, IsTheMeanMarginOfTheOverlappingBoxesOverTheLastFrames) {
    VerifierWindow w;
    EXPECT_EQ(w.mean_margin(swayed(0)), 0.0);  // nothing kept
    w.add(swayed(0), 0.6, 4);
    EXPECT_DOUBLE_EQ(w.mean_margin(swayed(0)), 0.6);  // a stream's first frame: that frame alone
    w.add(swayed(1), 0.2, 4);
    EXPECT_DOUBLE_EQ(w.mean_margin(swayed(1)), 0.4);
    // A frame without a box, and one whose box is elsewhere, count 0 for this box.
    w.add({}, 5.0, 4);
    w.add({0, 0, 40, 40}, 2.0, 4);
    EXPECT_DOUBLE_EQ(w.mean_margin(swayed(1)), 0.8 / 4);
    EXPECT_DOUBLE_EQ(w.mean_margin({0, 0, 40, 40}), 2.0 / 4);
    EXPECT_EQ(w.size(), 4);
    // Only the last 4 frames: the 0.6 is gone.
    w.add(swayed(2), 0.3, 4);
    EXPECT_EQ(w.size(), 4);
    EXPECT_DOUBLE_EQ(w.mean_margin(swayed(2)), 0.5 / 4);
    w.reset();
    EXPECT_EQ(w.size(), 0);
}

TEST(VerifierWindow, ARejectedBoxOnThePatchPullsTheMeanDown) {
    // A floor patch the verifier accepts by a little on some frames and rejects on the others: the mean
    // stays about 0, while a box accepted frame after frame keeps its margin.
    VerifierWindow floor, obstacle;
    for (int i = 0; i < 10; ++i) {
        floor.add(swayed(i), i % 2 ? 0.15 : -0.2, 10);
        obstacle.add(swayed(i), 0.15, 10);
    }
    EXPECT_LT(floor.mean_margin(swayed(9)), 0.0);
    EXPECT_DOUBLE_EQ(obstacle.mean_margin(swayed(9)), 0.15);
}

TEST(BoxIou, IsTheIntersectionOverTheUnion) {
    EXPECT_DOUBLE_EQ(box_iou({0, 0, 10, 10}, {0, 0, 10, 10}), 1.0);
    EXPECT_DOUBLE_EQ(box_iou({0, 0, 10, 10}, {5, 0, 10, 10}), 50.0 / 150.0);
    EXPECT_DOUBLE_EQ(box_iou({0, 0, 10, 10}, {20, 0, 10, 10}), 0.0);
    EXPECT_DOUBLE_EQ(box_iou({}, {}), 0.0);
}

}  // namespace
}  // namespace ers::recognition
