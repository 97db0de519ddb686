// The ego-motion tracker's time axis: Hungarian assignment and the constant-velocity Kalman track set.
#include <gtest/gtest.h>

#include "tracking/hungarian.hpp"
#include "tracking/object_kalman.hpp"

using namespace ers::tracking;

namespace {
// A small object detected at column x, row 50.
ObjectDetection det(float x) {
    ObjectDetection d;
    d.centre = {x, 50};
    d.bbox = cv::Rect(int(x) - 5, 40, 10, 20);
    d.features = 6;
    return d;
}
}  // namespace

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
    p.report_coasting_frames = 0;  // unseen tracks are not reported (coasting: the next test)
    ObjectTrackSet set(p);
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

TEST(ObjectTrackSet, ReportsAnEstablishedTrackWhileItCoasts) {
    TrackerParams p;
    p.confirm_frames = 2;
    p.max_missed_frames = 8;
    p.report_coasting_frames = 3;
    p.coast_min_hits = 5;
    ObjectTrackSet set(p);
    std::vector<TrackedObject> r;
    for (int i = 0; i < 8; ++i) r = set.update({det(10.0f + 3.0f * i)});  // x = 31 last
    ASSERT_EQ(r.size(), 1u);
    const int id = r[0].id;
    // Unseen: reported for 3 frames at the prediction (3 px/frame on), with no features, then not.
    for (int k = 1; k <= 3; ++k) {
        r = set.update({});
        ASSERT_EQ(r.size(), 1u) << "coasting frame " << k;
        EXPECT_EQ(r[0].id, id);
        EXPECT_EQ(r[0].features, 0);
        EXPECT_NEAR(r[0].centre.x, 31.0f + 3.0f * k, 1.5f);
        EXPECT_NEAR(r[0].bbox.x + 0.5f * r[0].bbox.width, 31.0f + 3.0f * k, 2.0f);
    }
    EXPECT_TRUE(set.update({}).empty());
    // A track seen fewer than coast_min_hits times is not reported once unseen.
    ObjectTrackSet young(p);
    young.update({det(100)});
    ASSERT_EQ(young.update({det(103)}).size(), 1u);
    EXPECT_TRUE(young.update({}).empty());
}

TEST(ObjectTrackSet, CarriedDetectionKeepsTheIdAtItsOwnCentre) {
    // carry_members: a detection naming its track's key skips the assignment; a carried one (from the
    // track's own corners, no group) is reported at its centre, keeps the id, but is no hit, so the track
    // ends after max_missed_frames of carrying; and only after carry_min_hits detections.
    TrackerParams p;
    p.confirm_frames = 2;
    p.carry_min_hits = 3;
    p.carry_report_frames = 8;
    p.max_missed_frames = 4;
    ObjectTrackSet tracks(p);
    std::vector<int> keys;
    std::vector<TrackedObject> out;
    for (int i = 0; i < 3; ++i) out = tracks.update({det(100.0f + i)}, nullptr, &keys);
    ASSERT_EQ(out.size(), 1u);
    const int id = out[0].id, key = keys[0];
    // A detection far beyond the gate that names the key still belongs to that track.
    ObjectDetection far = det(200);
    far.track_key = key;
    out = tracks.update({far}, nullptr, &keys);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0].id, id);
    EXPECT_EQ(keys[0], key);
    EXPECT_FALSE(out[0].carried);
    // Carried: reported at the detection's centre, not the filter's.
    for (int i = 1; i <= 4; ++i) {
        ObjectDetection c = det(200.0f + 2 * i);
        c.track_key = key;
        c.carried = true;
        out = tracks.update({c}, nullptr, &keys);
        ASSERT_EQ(out.size(), 1u) << i;
        EXPECT_EQ(out[0].id, id);
        EXPECT_TRUE(out[0].carried);
        EXPECT_FLOAT_EQ(out[0].centre.x, 200.0f + 2 * i);
    }
    // The fifth carried frame exceeds max_missed_frames: the track and its carried detection end.
    ObjectDetection c = det(210);
    c.track_key = key;
    c.carried = true;
    out = tracks.update({c}, nullptr, &keys);
    EXPECT_TRUE(out.empty());
    EXPECT_EQ(keys[0], -1);
    EXPECT_EQ(tracks.alive(), 0);
}

TEST(ObjectTrackSet, CarriedTrackNeedsItsHits) {
    TrackerParams p;
    p.confirm_frames = 2;
    p.carry_min_hits = 5;
    ObjectTrackSet tracks(p);
    std::vector<int> keys;
    for (int i = 0; i < 3; ++i) tracks.update({det(100.0f + i)}, nullptr, &keys);
    ObjectDetection c = det(104);
    c.track_key = keys[0];
    c.carried = true;
    EXPECT_TRUE(tracks.update({c}).empty());  // 3 hits < 5: not reported, still alive
    EXPECT_EQ(tracks.alive(), 1);
}

namespace {
// A detection with its own box (centre at the box's centre).
ObjectDetection boxed(int x, int y, int w, int h) {
    ObjectDetection d;
    d.bbox = cv::Rect(x, y, w, h);
    d.centre = {x + 0.5f * w, y + 0.5f * h};
    d.features = 8;
    return d;
}
// ... moving by (vx, 0) px/frame, as its features' median flow says.
ObjectDetection moving(int x, int y, int w, int h, float vx) {
    ObjectDetection d = boxed(x, y, w, h);
    d.velocity = {vx, 0};
    d.has_velocity = true;
    return d;
}
TrackerParams id_params() {
    TrackerParams p;
    p.confirm_frames = 2;
    p.max_missed_frames = 8;
    p.report_coasting_frames = 3;
    p.coast_min_hits = 5;
    return p;
}
}  // namespace

TEST(ObjectTrackSet, AReformedGroupOverTheCoastingPredictionKeepsItsId) {
    // A person's legs' group (small box at the bottom) is lost and the body's group (a tall box, its centre
    // beyond the gate from the legs' prediction) is found: with id_handover the new track takes the id.
    for (bool handover : {true, false}) {
        TrackerParams p = id_params();
        p.id_handover = handover;
        p.coast_hidden_by_detected = handover;  // else the old one, coasting inside the new box, is hidden
        ObjectTrackSet set(p);
        std::vector<TrackedObject> r;
        for (int i = 0; i < 8; ++i) r = set.update({boxed(100 + 2 * i, 150, 20, 20)});
        ASSERT_EQ(r.size(), 1u);
        const int id = r[0].id;
        // The body: 140 px tall, its centre 60 px above the legs' prediction (beyond the gate), its box
        // over that prediction.
        set.update({boxed(118, 30, 24, 140)});
        r = set.update({boxed(120, 30, 24, 140)});
        std::vector<int> ids;
        for (const auto& o : r) ids.push_back(o.id);
        if (handover) {
            ASSERT_EQ(ids, std::vector<int>{id}) << "one object, the old id";
        } else {
            ASSERT_EQ(ids.size(), 2u) << "a new id beside the coasting old one";
            EXPECT_NE(ids[0], id);
        }
    }
}

TEST(ObjectTrackSet, ACoastingObjectInsideADetectedOneIsNotReportedTwice) {
    for (bool hide : {true, false}) {
        TrackerParams p = id_params();
        p.id_handover = false;
        p.hold_parts = false;
        p.coast_hidden_by_detected = hide;
        ObjectTrackSet set(p);
        std::vector<TrackedObject> r;
        // A (small, moving right) and B (large, still, beside it) both established.
        for (int i = 0; i < 8; ++i) r = set.update({boxed(90 + 2 * i, 100, 10, 10), boxed(112, 60, 60, 100)});
        ASSERT_EQ(r.size(), 2u);
        // A is lost where B's box covers its prediction.
        r = set.update({boxed(112, 60, 60, 100)});
        r = set.update({boxed(112, 60, 60, 100)});
        EXPECT_EQ(r.size(), hide ? 1u : 2u);
    }
}

TEST(ObjectTrackSet, APartInsideAnObjectsRecentExtentIsHeldBack) {
    // A tall object, then only its top part is found while a second group appears low inside its recent
    // extent (the feet below an occluder): held back, not a second object; once it leaves, it is confirmed.
    for (bool hold : {true, false}) {
        TrackerParams p = id_params();
        p.hold_parts = hold;
        ObjectTrackSet set(p);
        std::vector<TrackedObject> r;
        for (int i = 0; i < 6; ++i) r = set.update({moving(100 + 2 * i, 20, 20, 120, 2)});
        ASSERT_EQ(r.size(), 1u);
        const int id = r[0].id;
        for (int i = 0; i < 3; ++i) {
            r = set.update({moving(112 + 2 * i, 40, 20, 40, 2), moving(114 + 2 * i, 110, 14, 16, 2)});
            if (hold) {
                ASSERT_EQ(r.size(), 1u) << "frame " << i;
                EXPECT_EQ(r[0].id, id);
            }
        }
        if (!hold) {
            EXPECT_EQ(r.size(), 2u);
        }
    }
}
