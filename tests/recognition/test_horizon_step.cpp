// Session 25 (rec31): the horizon inside a box (horizon_step.hpp) and the stream rule that holds a frame
// called wall whose box shows it (manifest "detection" "horizon_wall_step"). A wall within range hides the
// horizon; the open floor's backdrop meets the floor on it in one straight step.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>
#include <vector>

#include "common/resources.hpp"
#include "recognition/horizon_step.hpp"
#include "recognition/obstacle_recognizer.hpp"
#include "stream_calls.hpp"

namespace ers::recognition {
namespace {

// A 320 x 240 frame: `above` grey above the line through rows (left, right), `below` under it, noise +-n.
cv::Mat stepped_frame(double left, double right, int above, int below, int n, std::mt19937_64& rng) {
    cv::Mat m(240, 320, CV_8UC1);
    std::uniform_int_distribution<int> d(-n, n);
    for (int y = 0; y < m.rows; ++y)
        for (int x = 0; x < m.cols; ++x) {
            const double v = left + (right - left) * (x + 0.5) / m.cols;
            m.at<uchar>(y, x) = cv::saturate_cast<uchar>((y + 0.5 < v ? above : below) + d(rng));
        }
    return m;
}

TEST(HorizonLine, IsTheFloorFarAheadTiltedByTheRoll) {
    const CameraIntrinsics K = CameraIntrinsics::from_hfov(320, 240);
    CameraPose pose;
    pose.pitch = 0.2;  // looking down: the horizon above the image centre
    const HorizonLine flat = horizon_line(K, pose, {320, 240});
    ASSERT_TRUE(flat.valid());
    EXPECT_NEAR(flat.left, K.cy - K.fy * std::tan(0.2), 0.05);
    EXPECT_NEAR(flat.right, flat.left, 1e-6);
    EXPECT_NEAR(flat.left, floor_row_px(K, pose, 1e4), 0.05);
    // The same view for a frame twice the size: rows scale with it.
    const HorizonLine big = horizon_line(K, pose, {640, 480});
    EXPECT_NEAR(big.left, 2 * flat.left, 1e-6);
    EXPECT_NEAR(big.at(320), 2 * flat.at(160), 1e-6);
    // Roll: right side down, the horizon rises on the right; its higher end is floor_row_px's.
    pose.roll = 0.05;
    const HorizonLine rolled = horizon_line(K, pose, {320, 240});
    EXPECT_LT(rolled.right, rolled.left - 10);
    EXPECT_NEAR(std::min(rolled.left, rolled.right), floor_row_px(K, pose, 1e4), 0.05);
    // Looking far up the floor far ahead is behind the camera's image plane: no line.
    pose.pitch = -1.7;
    EXPECT_FALSE(horizon_line(K, pose, {320, 240}).valid());
}

TEST(HorizonStep, IsTheBackdropsStepOnTheHorizonRowAcrossTheBox) {
    std::mt19937_64 rng(25);
    const cv::Mat f = stepped_frame(60, 60, 200, 80, 10, rng);
    HorizonLine h{60, 60, 320};
    const cv::Rect box(100, 40, 120, 120);
    EXPECT_NEAR(horizon_step(f, box, h), 120.0, 4.0);
    // The attitude estimate 3 rows off: the search finds the step; 8 rows off it does not.
    EXPECT_NEAR(horizon_step(f, box, HorizonLine{63, 63, 320}), 120.0, 4.0);
    EXPECT_LT(horizon_step(f, box, HorizonLine{68, 68, 320}), 10.0);
    HorizonStepParams wide;
    wide.search_px = 8;
    EXPECT_NEAR(horizon_step(f, box, HorizonLine{68, 68, 320}, wide), 120.0, 4.0);
    // A box below the horizon, an invalid line, a frame without the step: 0 or texture only.
    EXPECT_EQ(horizon_step(f, cv::Rect(100, 100, 120, 120), h), 0.0);
    EXPECT_EQ(horizon_step(f, box, HorizonLine{}), 0.0);
    const cv::Mat plain = stepped_frame(60, 60, 120, 120, 10, rng);
    EXPECT_LT(horizon_step(plain, box, h), 3.0);
    // A tilted horizon is followed along its tilt.
    const cv::Mat tilted = stepped_frame(20, 100, 60, 180, 10, rng);
    EXPECT_NEAR(horizon_step(tilted, box, HorizonLine{20, 100, 320}), 120.0, 4.0);
    EXPECT_LT(horizon_step(tilted, box, HorizonLine{60, 60, 320}), 100.0);
    // An obstacle hiding the horizon in the box's middle columns: no step there.
    cv::Mat hidden = f.clone();
    hidden(cv::Rect(110, 0, 100, 150)).setTo(140);
    EXPECT_LT(horizon_step(hidden, box, h), 3.0);
}

TEST(HorizonStep, FloorStepIsTheLargestStepBelowTheHorizon) {
    std::mt19937_64 rng(26);
    cv::Mat f = stepped_frame(60, 60, 200, 80, 6, rng);
    const HorizonLine h{60, 60, 320};
    const cv::Rect box(100, 40, 120, 120);
    EXPECT_LT(floor_step(f, box, h), 3.0);     // plain floor under the horizon
    f(cv::Rect(0, 120, 320, 120)).setTo(150);  // an edge 60 rows below the horizon, inside the box
    EXPECT_NEAR(floor_step(f, box, h), 70.0, 4.0);
    EXPECT_LT(floor_step(f, cv::Rect(100, 20, 80, 80), h), 3.0);  // above that edge
}

// The stream calls of one simulated stream (the eval's: 320 x 240, the robot's seed = the stream's), with
// the camera view the pipeline gives.
struct StreamCall {
    Recognition r;
    double step = 0.0;  // horizon_step of the shipped call's ROI
};
std::vector<StreamCall> stream_calls(const ObstacleRecognizer& rec, const std::string& scenario,
                                     std::uint64_t seed) {
    std::vector<StreamCall> out;
    testing::for_each_stream_call(
        rec, scenario, seed, [&](const cv::Mat& image, const CameraView& view, const Recognition& r) {
            StreamCall c;
            c.r = r;
            if (r.detected) {
                cv::Mat grey;
                cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
                c.step = horizon_step(grey, r.roi, horizon_line(view.intrinsics, view.pose, grey.size()));
            }
            out.push_back(c);
        });
    return out;
}

TEST(HorizonWallRule, WithoutTheKeyEveryStreamFrameIsAsBeforeAndWithItOnlyWallsShowingTheHorizonAreHeld) {
    auto rec = ObstacleRecognizer::load(resource_path("models/obstacles"));
    ASSERT_TRUE(rec.ok()) << rec.error().what();
    const RecognizerParams shipped = rec->params();
    EXPECT_EQ(shipped.horizon_wall_step, 0.0);  // not shipped
    EXPECT_EQ(RecognizerParams::from_json(Json::object()).horizon_wall_step, 0.0);
    EXPECT_TRUE(shipped.to_json().at("horizon_wall_step").is_null());  // absent: bundles stay as they were
    RecognizerParams on = shipped;
    on.horizon_wall_step = 30;
    EXPECT_EQ(RecognizerParams::from_json(on.to_json()).horizon_wall_step, 30.0);
    auto ruled = ObstacleRecognizer::load(resource_path("models/obstacles"));
    ASSERT_TRUE(ruled.ok());
    ruled->set_params(on);
    RecognizerParams unreachable = shipped;
    unreachable.horizon_wall_step = 1e9;
    auto never = ObstacleRecognizer::load(resource_path("models/obstacles"));
    ASSERT_TRUE(never.ok());
    never->set_params(unreachable);
    // Seed 2's people-crossing stream 900002307 calls the open floor's horizon a wall on 4 frames (the
    // breakdown, session 25); a wall 1.6-1.8 m ahead (900001000); a flight (900001200).
    int walls = 0, held = 0;
    for (const auto& [scenario, seed] :
         {std::pair{"people-crossing", 900002307ULL}, std::pair{"wall-ahead", 900001000ULL},
          std::pair{"stairs-ahead", 900001200ULL}}) {
        const auto base = stream_calls(*rec, scenario, seed);
        const auto off = stream_calls(*never, scenario, seed);
        const auto with = stream_calls(*ruled, scenario, seed);
        ASSERT_EQ(base.size(), 60u);
        ASSERT_EQ(off.size(), 60u);
        ASSERT_EQ(with.size(), 60u);
        for (std::size_t i = 0; i < base.size(); ++i) {
            const Recognition& x = base[i].r;
            EXPECT_EQ(off[i].r.detected, x.detected);
            EXPECT_EQ(off[i].r.roi, x.roi);
            EXPECT_EQ(off[i].r.cls, x.cls);
            EXPECT_EQ(off[i].r.held, x.held);
            const Recognition& y = with[i].r;
            const bool hold = x.detected && x.cls == ObstacleClass::Wall && base[i].step > 30;
            walls += x.detected && x.cls == ObstacleClass::Wall && !hold;
            held += hold;
            if (hold) {
                EXPECT_FALSE(y.detected) << scenario << " frame " << i;
                EXPECT_TRUE(y.held);
                EXPECT_EQ(y.cls, ObstacleClass::None);
            } else {
                EXPECT_EQ(y.detected, x.detected) << scenario << " frame " << i;
                EXPECT_EQ(y.roi, x.roi);
                EXPECT_EQ(y.cls, x.cls);
            }
            if (std::string(scenario) == "wall-ahead") {
                EXPECT_FALSE(hold) << "a wall 1.6-1.8 m ahead held, frame " << i;
            }
        }
    }
    EXPECT_GE(held, 1);
    EXPECT_GE(walls, 50);
    RecordProperty("walls", walls);
    RecordProperty("held", held);
}

}  // namespace
}  // namespace ers::recognition
