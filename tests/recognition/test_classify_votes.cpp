// The classifier's vote over shifted / scaled copies of the ROI (RecognizerParams::classify_votes).
#include <gtest/gtest.h>

#include "recognition/obstacle_recognizer.hpp"
#include "recognition/training_samples.hpp"

namespace ers::recognition {
namespace {

TEST(ClassifyVotes, BoxesAreSquaresInsideTheFrameInTheDocumentedOrder) {
    const cv::Size frame(320, 240);
    const cv::Rect box(100, 80, 100, 100);
    const auto v = vote_boxes(box, frame, 8);
    ASSERT_EQ(v.size(), 8u);
    for (const auto& b : v) {
        EXPECT_EQ(b.width, b.height);
        EXPECT_EQ(b & cv::Rect(0, 0, frame.width, frame.height), b);
    }
    EXPECT_EQ(v[0], cv::Rect(110, 80, 100, 100));  // right by 10 % of the side
    EXPECT_EQ(v[1], cv::Rect(90, 80, 100, 100));   // left
    EXPECT_EQ(v[2], cv::Rect(100, 90, 100, 100));  // down
    EXPECT_EQ(v[3], cv::Rect(100, 70, 100, 100));  // up
    EXPECT_EQ(v[4].width, 85);
    EXPECT_EQ(v[5].width, 115);
    EXPECT_EQ(vote_boxes(box, frame, 3).size(), 3u);
    EXPECT_EQ(vote_boxes(box, frame, 20).size(), 8u);
    EXPECT_TRUE(vote_boxes(box, frame, 0).empty());
    // At the frame's edge the copies are clamped inside, a box as tall as the frame is not grown.
    for (const auto& b : vote_boxes(cv::Rect(80, 0, 240, 240), frame, 8)) {
        EXPECT_LE(b.height, 240);
        EXPECT_EQ(b & cv::Rect(0, 0, frame.width, frame.height), b);
    }
}

TEST(ClassifyVotes, MajorityWithTiesToTheBoxItself) {
    const int wall = static_cast<int>(ObstacleClass::Wall);
    const int stairs = static_cast<int>(ObstacleClass::Stairs);
    const int slope = static_cast<int>(ObstacleClass::Slope);
    EXPECT_EQ(majority_class(slope, {}), slope);
    EXPECT_EQ(majority_class(slope, {stairs}), slope);                    // 1 : 1, the box wins
    EXPECT_EQ(majority_class(slope, {stairs, stairs}), stairs);           // 2 : 1
    EXPECT_EQ(majority_class(wall, {stairs, slope, wall, slope}), wall);  // wall 2, slope 2: the box's
    EXPECT_EQ(majority_class(wall, {slope, slope, wall, slope}), slope);  // slope 3, wall 2
}

TEST(ClassifyVotes, ManifestKeyRoundTripsAndDefaultsToOff) {
    RecognizerParams p;
    EXPECT_EQ(p.classify_votes, 0);
    EXPECT_EQ(RecognizerParams::from_json(Json::object()).classify_votes, 0);
    p.classify_votes = 8;
    EXPECT_EQ(RecognizerParams::from_json(p.to_json()).classify_votes, 8);
    EXPECT_EQ(p.verifier_votes, 0);
    EXPECT_EQ(RecognizerParams::from_json(Json::object()).verifier_votes, 0);
    p.verifier_votes = 8;
    EXPECT_EQ(RecognizerParams::from_json(p.to_json()).verifier_votes, 8);
}

// classify_scale (session 7): the class box is the detection grown about its centre, square, inside the
// frame; scale 1 is the box itself; 1.15 is exactly vote box 5 (the recogniser reuses its features).
TEST(ClassifyVotes, ClassifyScaleBoxAndManifestKey) {
    const cv::Size frame(320, 240);
    const cv::Rect box(100, 80, 100, 100);
    EXPECT_EQ(scaled_box(box, frame, 1.0), box);
    EXPECT_EQ(scaled_box(box, frame, 1.2), cv::Rect(90, 70, 120, 120));
    EXPECT_EQ(scaled_box(cv::Rect(250, 180, 60, 60), frame, 1.5), cv::Rect(230, 150, 90, 90));  // moved in
    EXPECT_EQ(scaled_box(cv::Rect(0, 0, 220, 220), frame, 1.5).height, 240);  // at most the frame's height
    EXPECT_EQ(scaled_box(box, frame, 1.15), vote_boxes(box, frame, 8)[5]);
    RecognizerParams p;
    EXPECT_EQ(p.classify_scale, 1.0);
    EXPECT_EQ(RecognizerParams::from_json(Json::object()).classify_scale, 1.0);
    p.classify_scale = 1.15;
    EXPECT_DOUBLE_EQ(RecognizerParams::from_json(p.to_json()).classify_scale, 1.15);
}

// widen_votes (session 9): absent by default and then not written (manifests stay as before); a list of
// factors round-trips, factors outside 1..4 are dropped.
TEST(ClassifyVotes, WidenVotesManifestKey) {
    RecognizerParams p;
    EXPECT_TRUE(p.widen_votes.empty());
    EXPECT_TRUE(p.to_json().at("widen_votes").is_null());
    EXPECT_TRUE(RecognizerParams::from_json(Json::object()).widen_votes.empty());
    p.widen_votes = {1.3, 1.9};
    const auto back = RecognizerParams::from_json(p.to_json());
    ASSERT_EQ(back.widen_votes.size(), 2u);
    EXPECT_DOUBLE_EQ(back.widen_votes[0], 1.3);
    EXPECT_DOUBLE_EQ(back.widen_votes[1], 1.9);
    Json j = Json::object();
    j["widen_votes"] = Json::array();
    j["widen_votes"].push_back(0.5);
    j["widen_votes"].push_back(1.4);
    EXPECT_EQ(RecognizerParams::from_json(j).widen_votes, std::vector<double>{1.4});
}

}  // namespace
}  // namespace ers::recognition
