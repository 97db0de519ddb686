// Session 23 (rec24): the verifier over a stream's frames (manifest "detection" "verifier_frames" /
// "verifier_frames_margin"). Without the keys every stream frame is recognize()'s; with them an accepted box
// is reported only when the mean verifier margin over the last frames' best boxes that overlap it (rejected
// boxes with their negative margins, frames without one 0) exceeds the threshold, else the frame is held.
#include <gtest/gtest.h>

#include <vector>

#include "common/resources.hpp"
#include "recognition/obstacle_evidence.hpp"
#include "recognition/obstacle_recognizer.hpp"
#include "shipped_bundle_copy.hpp"
#include "verifier_walk.hpp"

namespace ers::recognition {
namespace {

// Simulated frames on which the shipped bundle accepts some boxes and rejects others: a flight, then an
// open floor and people crossing (the detections jump from one to the next).
std::vector<cv::Mat> stream_frames() {
    std::vector<cv::Mat> frames;
    for (const char* sc : {"stairs-ahead", "open-floor", "people-crossing", "slope-ahead"})
        for (const cv::Mat& g : testing::sim_grey_frames(sc)) frames.push_back(g);
    return frames;
}

// The frame's best box as the rule keeps it, from detect() and detection_margin() alone: the first
// detection the verifier accepts (recognize()'s walk), else the one it scores highest.
std::pair<cv::Rect, double> best_box(const ObstacleRecognizer& rec, const cv::Mat& grey) {
    const testing::VerifierWalk w = testing::verifier_walk(rec, grey, false);
    if (w.accepted.area() > 0) return {w.accepted, w.accepted_margin};
    return {w.best, w.best_margin};
}

TEST(VerifierFrames, WithoutTheKeysEveryStreamFrameIsRecognizesAndWithThemTheWindowDecides) {
    auto rec = ObstacleRecognizer::load(resource_path("models/obstacles"));
    ASSERT_TRUE(rec.ok()) << rec.error().what();
    ASSERT_TRUE(rec->has_verifier());
    RecognizerParams params = rec->params();
    EXPECT_EQ(params.verifier_frames, 10);  // shipped since session 23
    // Without the keys, as every bundle before session 23.
    params.verifier_frames = 0;
    params.verifier_frames_margin = 0.0;
    rec->set_params(params);
    EXPECT_EQ(RecognizerParams::from_json(Json::object()).verifier_frames, 0);
    EXPECT_TRUE(params.to_json().at("verifier_frames").is_null());  // absent: bundles stay as they were
    const std::vector<cv::Mat> frames = stream_frames();
    ASSERT_GE(frames.size(), 30u);
    RecognizerStream off;
    for (const cv::Mat& f : frames) {
        const Recognition a = rec->recognize(f), b = rec->recognize(f, off);
        EXPECT_EQ(b.detected, a.detected);
        EXPECT_EQ(b.roi, a.roi);
        EXPECT_EQ(b.cls, a.cls);
        EXPECT_EQ(b.object_margin, a.object_margin);
        EXPECT_FALSE(b.held);
        EXPECT_EQ(b.window_margin, 0.0);
    }

    // With the keys: each accepted frame's window mean is the mean over the last 3 frames of the best boxes'
    // margins that overlap its ROI (computed here from detect() and detection_margin()).
    params.verifier_frames = 3;
    params.verifier_frames_margin = 0.1;
    const RecognizerParams back = RecognizerParams::from_json(params.to_json());
    EXPECT_EQ(back.verifier_frames, 3);
    EXPECT_EQ(back.verifier_frames_margin, 0.1);
    rec->set_params(params);
    RecognizerStream on;
    std::vector<std::pair<cv::Rect, double>> kept;
    int accepted = 0, held = 0, rejected_counted = 0;
    for (const cv::Mat& f : frames) {
        const Recognition a = rec->recognize(f), b = rec->recognize(f, on);
        kept.push_back(best_box(*rec, f));
        if (kept.size() > 3) kept.erase(kept.begin());
        if (!a.detected) {
            EXPECT_FALSE(b.detected);
            EXPECT_FALSE(b.held);
            continue;
        }
        ++accepted;
        double sum = 0.0;
        for (const auto& [box, m] : kept)
            if (box.area() > 0 && box_iou(box, a.roi) >= ObstacleEvidence::kMinIou) {
                sum += m;
                rejected_counted += m <= 0;
            }
        const double mean = sum / static_cast<double>(kept.size());
        EXPECT_NEAR(b.window_margin, mean, 1e-9);
        EXPECT_EQ(b.frame_cls, a.cls);
        if (mean > 0.1) {
            EXPECT_TRUE(b.detected);
            EXPECT_FALSE(b.held);
            EXPECT_EQ(b.roi, a.roi);
            EXPECT_EQ(b.cls, a.cls);
        } else {
            ++held;
            EXPECT_TRUE(b.held);
            EXPECT_FALSE(b.detected);
            EXPECT_EQ(b.cls, ObstacleClass::None);
            EXPECT_TRUE(b.roi.empty());
        }
    }
    EXPECT_GT(accepted, 10);
    EXPECT_GT(rejected_counted, 0);  // a rejected box on an accepted patch entered some frame's mean
    // A threshold no window reaches holds every accepted frame; a fresh stream starts with an empty window.
    params.verifier_frames_margin = 1e9;
    rec->set_params(params);
    RecognizerStream all;
    for (const cv::Mat& f : frames) {
        const Recognition a = rec->recognize(f), b = rec->recognize(f, all);
        EXPECT_FALSE(b.detected);
        EXPECT_EQ(b.held, a.detected);
    }
    RecordProperty("accepted", accepted);
    RecordProperty("held", held);
}

// Session 23 (lead): with "verifier_frames_walls" false the window holds no frame called wall (a missed wall
// is the dangerous miss), and still holds the others.
TEST(VerifierFrames, WithoutWallsAFrameCalledWallIsNeverHeld) {
    auto rec = ObstacleRecognizer::load(resource_path("models/obstacles"));
    ASSERT_TRUE(rec.ok()) << rec.error().what();
    EXPECT_TRUE(RecognizerParams::from_json(Json::object()).verifier_frames_walls);
    RecognizerParams params = rec->params();
    params.verifier_frames = 10;
    params.verifier_frames_margin = 1e9;  // every other accepted frame is held
    params.verifier_frames_walls = false;
    EXPECT_FALSE(RecognizerParams::from_json(params.to_json()).verifier_frames_walls);
    rec->set_params(params);
    int walls = 0, held = 0;
    for (const char* sc : {"wall-ahead", "stairs-ahead"}) {
        RecognizerStream stream;
        for (const cv::Mat& f : testing::sim_grey_frames(sc)) {
            const Recognition a = rec->recognize(f), b = rec->recognize(f, stream);
            if (!a.detected) continue;
            if (a.cls == ObstacleClass::Wall) {
                ++walls;
                EXPECT_TRUE(b.detected);
                EXPECT_FALSE(b.held);
                EXPECT_EQ(b.cls, ObstacleClass::Wall);
            } else {
                ++held;
                EXPECT_TRUE(b.held);
                EXPECT_FALSE(b.detected);
            }
        }
    }
    EXPECT_GT(walls, 3);
    EXPECT_GT(held, 3);
}

}  // namespace
}  // namespace ers::recognition
