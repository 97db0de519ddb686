// Session 26 (rec35): the horizon's place in a box (horizon_place in horizon_step.hpp) and the stream rule
// that holds a frame the verifier window is unsure of on a box where no obstacle in range sits (manifest
// "detection" "place_margin" / "place_wall_margin" / "place_above" / "place_below"): the open floor's
// horizon (the box reaching up into the backdrop) or a shadow on the floor (the box wholly under it).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "common/resources.hpp"
#include "recognition/horizon_step.hpp"
#include "recognition/obstacle_recognizer.hpp"
#include "shipped_bundle_copy.hpp"
#include "stream_calls.hpp"

namespace ers::recognition {
namespace {

TEST(HorizonPlace, IsWhereTheHorizonCrossesTheBoxCentreColumnInSides) {
    const HorizonLine flat{60, 60, 320};
    EXPECT_NEAR(horizon_place(cv::Rect(100, 40, 120, 120), flat), 20.0 / 120.0, 1e-9);  // below the top
    EXPECT_NEAR(horizon_place(cv::Rect(100, 90, 120, 120), flat), -0.25, 1e-9);         // box under it
    EXPECT_NEAR(horizon_place(cv::Rect(0, 0, 100, 100), flat), 0.6, 1e-9);
    // A tilted line is read at the box's centre column (x 160: row 60).
    const HorizonLine tilted{20, 100, 320};
    EXPECT_NEAR(horizon_place(cv::Rect(100, 40, 120, 120), tilted), 20.0 / 120.0, 1e-9);
    EXPECT_NEAR(horizon_place(cv::Rect(0, 40, 120, 120), tilted), (35.0 - 40.0) / 120.0, 1e-9);
    EXPECT_TRUE(std::isnan(horizon_place(cv::Rect(100, 40, 120, 120), HorizonLine{})));
    EXPECT_TRUE(std::isnan(horizon_place(cv::Rect(), flat)));
}

RecognizerParams with_place(RecognizerParams p) {
    p.place_margin = 0.5;
    p.place_wall_margin = 0.3;
    p.place_above = 0.3;
    p.place_below = 0.15;
    return p;
}

bool is_place_key(const std::string& key) {
    return key.rfind("place_", 0) == 0;
}

// The shipped bundle as it decided before the place rule (shipped since session 26, walls never held).
std::filesystem::path shipped_without_place(const std::string& name) {
    return testing::shipped_without(name, is_place_key);
}

TEST(PlaceRule, KeysRoundTripAndAreAbsentWithoutThem) {
    auto with = ObstacleRecognizer::load(resource_path("models/obstacles"));
    ASSERT_TRUE(with.ok()) << with.error().what();
    EXPECT_EQ(with->params().place_margin, 0.5);                // shipped since session 26
    EXPECT_TRUE(std::isnan(with->params().place_wall_margin));  // walls never held
    const std::filesystem::path dir = shipped_without_place("ers_test_place_keys");
    auto rec = ObstacleRecognizer::load(dir.string());
    ASSERT_TRUE(rec.ok()) << rec.error().what();
    std::filesystem::remove_all(dir);
    const RecognizerParams shipped = rec->params();
    EXPECT_EQ(shipped.place_margin, 0.0);
    EXPECT_TRUE(std::isnan(shipped.place_wall_margin));
    const Json j = shipped.to_json();
    for (const char* k : {"place_margin", "place_wall_margin", "place_above", "place_below"})
        EXPECT_TRUE(j.at(k).is_null()) << k;  // absent: bundles stay as they were
    const RecognizerParams on = with_place(shipped);
    const RecognizerParams back = RecognizerParams::from_json(on.to_json());
    EXPECT_EQ(back.place_margin, 0.5);
    EXPECT_EQ(back.place_wall_margin, 0.3);
    EXPECT_EQ(back.place_above, 0.3);
    EXPECT_EQ(back.place_below, 0.15);
    // The climbable key alone: walls are never held, and no wall key is written.
    RecognizerParams climbable = shipped;
    climbable.place_margin = 0.5;
    EXPECT_TRUE(climbable.to_json().at("place_wall_margin").is_null());
    EXPECT_TRUE(std::isnan(RecognizerParams::from_json(climbable.to_json()).place_wall_margin));
}

// The stream calls of one simulated stream (the eval's: 320 x 240, the robot's seed = the stream's), with
// the camera view the pipeline gives, and the horizon's place in each call's ROI.
struct StreamCall {
    Recognition r;
    double u = NAN;
};

std::vector<StreamCall> stream_calls(const ObstacleRecognizer& rec, const std::string& scenario,
                                     std::uint64_t seed) {
    std::vector<StreamCall> out;
    testing::for_each_stream_call(
        rec, scenario, seed, [&](const cv::Mat& image, const CameraView& view, const Recognition& r) {
            StreamCall c;
            c.r = r;
            if (r.detected)
                c.u = horizon_place(r.roi, horizon_line(view.intrinsics, view.pose, image.size()));
            out.push_back(c);
        });
    return out;
}

TEST(PlaceRule, OnlyCallsTheVerifierIsUnsureOfOutsideTheObstaclesPlaceAreHeld) {
    const std::filesystem::path dir = shipped_without_place("ers_test_place_rule");
    auto rec = ObstacleRecognizer::load(dir.string());
    ASSERT_TRUE(rec.ok()) << rec.error().what();
    auto ruled = ObstacleRecognizer::load(dir.string());
    ASSERT_TRUE(ruled.ok());
    const RecognizerParams on = with_place(rec->params());
    ruled->set_params(on);
    // Spent seed 41's people-crossing stream 900041307 (a person's long shadow on a wood floor, called
    // wall / stairs / slope on 49 frames) and open floor 900041302 (the horizon over tiles, 26 frames); a
    // wall, a ramp and a flight of seed 1, which keep every frame.
    int held = 0, calls = 0;
    for (const auto& [scenario, seed] :
         {std::pair{"people-crossing", 900041307ULL}, std::pair{"open-floor", 900041302ULL},
          std::pair{"wall-ahead", 900001000ULL}, std::pair{"slope-ahead", 900001100ULL},
          std::pair{"stairs-ahead", 900001200ULL}}) {
        const auto base = stream_calls(*rec, scenario, seed);
        const auto with = stream_calls(*ruled, scenario, seed);
        ASSERT_EQ(base.size(), 60u);
        ASSERT_EQ(with.size(), 60u);
        for (std::size_t i = 0; i < base.size(); ++i) {
            const Recognition& x = base[i].r;
            const Recognition& y = with[i].r;
            const double most = x.cls == ObstacleClass::Wall ? on.place_wall_margin : on.place_margin;
            const bool hold = x.detected && !x.remembered &&
                              (base[i].u > on.place_above || base[i].u < -on.place_below) &&
                              x.window_margin <= most;
            held += hold;
            calls += x.detected;
            if (hold) {
                EXPECT_FALSE(y.detected) << scenario << " frame " << i;
                EXPECT_TRUE(y.held);
                EXPECT_EQ(y.cls, ObstacleClass::None);
            } else if (x.remembered && !y.detected) {
                // a wall the memory took from walls the rule held before: the memory's, not the rule's
                EXPECT_FALSE(y.held) << scenario << " frame " << i;
            } else {
                EXPECT_EQ(y.detected, x.detected) << scenario << " frame " << i;
                EXPECT_EQ(y.roi, x.roi);
                EXPECT_EQ(y.cls, x.cls);
                EXPECT_EQ(y.held, x.held);
            }
            if (std::string(scenario) != "people-crossing" && std::string(scenario) != "open-floor") {
                EXPECT_FALSE(hold) << scenario << " frame " << i;
            }
        }
    }
    EXPECT_GE(held, 20);
    RecordProperty("held", held);
    RecordProperty("calls", calls);
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ers::recognition
