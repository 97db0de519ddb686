// A flight lit from behind casts its shadow on the floor towards the camera, and the lowest step edge in the
// recogniser's box is then the shadow's near edge, not the foot (BoxBaseParams::shadow_max_ratio, session
// 22).
#include <gtest/gtest.h>

#include <cmath>

#include "fusion/obstacle_base.hpp"
#include "fusion/obstacle_fusion.hpp"
#include "pipeline/fusion_evaluation.hpp"

using namespace ers;
using namespace ers::fusion;

namespace {
BoxBaseParams with_shadow_test() {
    BoxBaseParams p;
    ObstacleFusionParams f;
    EXPECT_TRUE(set_fusion_switch(f, "box_shadow_test", true));
    p.shadow_max_ratio = f.box_base.shadow_max_ratio;
    return p;
}

/// 320x240, a grey floor; from row 150 up a light riser (to 120) and a tread; rows [150, 150 + shadow) are
/// `band` (the floor's colour times 0.55: its shadow, or anything else).
cv::Mat flight(const cv::Scalar& floor, const cv::Scalar& band, int shadow) {
    cv::Mat frame(240, 320, CV_8UC3, floor);
    frame(cv::Rect(90, 90, 150, 30)).setTo(cv::Scalar(150, 160, 165));   // tread
    frame(cv::Rect(90, 120, 150, 30)).setTo(cv::Scalar(185, 190, 190));  // riser, foot at 150
    frame(cv::Rect(80, 150, 170, shadow)).setTo(band);
    cv::Mat noise(frame.size(), CV_16SC3);
    cv::RNG rng(22);  // its own generator: the frame must not depend on the tests run before it
    rng.fill(noise, cv::RNG::NORMAL, 0, 2);
    cv::Mat noisy;
    cv::add(frame, noise, noisy, cv::noArray(), CV_8UC3);
    return noisy;
}
}  // namespace

TEST(ShadowBase, TheShadowsNearEdgeIsNoBase) {
    const cv::Scalar floor(120, 130, 140);
    const cv::Mat frame = flight(floor, floor * 0.55, 10);
    const cv::Rect box(80, 50, 170, 140);
    EXPECT_NEAR(find_base_row_in_box(frame, box, 0.0), 160.0, 1.0);  // off (the default): the shadow's edge
    EXPECT_NEAR(find_base_row_in_box(frame, box, 0.0, with_shadow_test()), 150.0, 1.0);  // the foot
}

TEST(ShadowBase, ADarkBandOfAnotherColourOrUnderADarkerOneIsKept) {
    const cv::Scalar floor(120, 130, 140);
    const cv::Rect box(80, 50, 170, 140);
    // Not the floor's colours darker: a dark blue mat in front of the flight is the lowest step still.
    const cv::Mat mat = flight(floor, cv::Scalar(110, 60, 40), 10);
    EXPECT_NEAR(find_base_row_in_box(mat, box, 0.0, with_shadow_test()), 160.0, 1.0);
    // The floor's colours darker, but what lies above the band is darker still (a riser's lower course
    // under its mortar line and a darker course).
    cv::Mat courses = flight(floor, floor * 0.55, 10);
    courses(cv::Rect(90, 120, 150, 30)).setTo(floor * 0.4);
    cv::Mat noise(courses.size(), CV_16SC3);
    cv::RNG rng(23);
    rng.fill(noise, cv::RNG::NORMAL, 0, 2);
    cv::Mat noisy;
    cv::add(courses, noise, noisy, cv::noArray(), CV_8UC3);
    EXPECT_NEAR(find_base_row_in_box(noisy, box, 0.0, with_shadow_test()), 160.0, 1.0);
}

// The scene that showed it: stairs-ahead 43 with the recogniser (a grey flight on a grey floor, lit from
// behind): its fused distance was 25-30 % short on most frames (p90 55 %), the fits anchored on the
// shadow's edge taking the foot for hidden.
TEST(ShadowBase, RecogniserRoiOnABackLitFlightFindsItsFoot) {
    double p90[2] = {0, 0};
    for (const bool on : {false, true}) {
        pipeline::FusionEvaluationParams p;
        p.scenarios = {"stairs-ahead"};
        p.seeds = 1;
        p.first_seed = 43;
        p.use_recognizer = true;
        ASSERT_TRUE(set_fusion_switch(p.fusion, "box_shadow_test", on));
        auto e = pipeline::evaluate_fusion(p);
        ASSERT_TRUE(e) << e.error().what();
        for (const auto& r : e->rows)
            if (r.quantity == "distance" && r.obstacle == "stairs" && r.source == "fused") {
                EXPECT_GT(r.n, 200);
                p90[on] = r.p90;
            }
    }
    EXPECT_GT(p90[0], 30.0) << "the shadow's edge no longer misleads the box's base";
    EXPECT_LT(p90[1], 5.0);  // % (was 55.4)
}
