// The ego-motion tracker's time axis: Hungarian assignment and the constant-velocity Kalman track set.
#include <gtest/gtest.h>

#include "tracking/hungarian.hpp"
#include "tracking/object_kalman.hpp"

using namespace ers::tracking;

TEST(Hungarian, FindsTheCheapestAssignment) {
    // Greedy would take (0,0)=1 and then pay 10; the optimum is 2 + 3.
    std::vector<std::vector<double>> cost{{1, 2}, {3, 10}};
    auto m = solve_assignment(cost);
    EXPECT_EQ(m[0], 1);
    EXPECT_EQ(m[1], 0);
}

TEST(Hungarian, RectangularBothWays) {
    auto wide = solve_assignment({{5, 1, 9}});
    EXPECT_EQ(wide[0], 1);
    auto tall = solve_assignment({{5}, {1}, {9}});
    EXPECT_EQ(tall[0], -1);
    EXPECT_EQ(tall[1], 0);
    EXPECT_EQ(tall[2], -1);
    EXPECT_TRUE(solve_assignment({}).empty());
}

TEST(ConstantVelocityKalman, LearnsTheVelocity) {
    ConstantVelocityKalman k({0, 0}, 1.0, 1.0);
    for (int i = 1; i <= 20; ++i) {
        k.predict();
        k.update({2.0f * i, -1.0f * i});
    }
    EXPECT_NEAR(k.velocity().x, 2.0, 0.2);
    EXPECT_NEAR(k.velocity().y, -1.0, 0.2);
    k.predict();
    EXPECT_NEAR(k.position().x, 42.0, 1.0);
}

TEST(ObjectTrackSet, ConfirmsCoastsAndKeepsIds) {
    TrackerParams p;
    p.confirm_frames = 2;
    p.max_missed_frames = 4;
    ObjectTrackSet set(p);
    auto det = [](float x) {
        ObjectDetection d;
        d.centre = {x, 50};
        d.bbox = cv::Rect(int(x) - 5, 40, 10, 20);
        d.features = 6;
        return d;
    };
    EXPECT_TRUE(set.update({det(10)}).empty());  // tentative
    auto r = set.update({det(13)});
    ASSERT_EQ(r.size(), 1u);
    const int id = r[0].id;
    for (float x = 16; x < 30; x += 3) r = set.update({det(x)});
    // Three frames unseen, then back where constant velocity puts it.
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(set.update({}).empty());
    r = set.update({det(43)});
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0].id, id);
    // Gone for longer than max_missed_frames: a new id.
    for (int i = 0; i < 6; ++i) set.update({});
    set.update({det(200)});
    r = set.update({det(203)});
    ASSERT_EQ(r.size(), 1u);
    EXPECT_NE(r[0].id, id);
}
