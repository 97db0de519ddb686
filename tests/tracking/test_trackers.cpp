// Both trackers on synthetic image streams: a textured world seen by a moving camera, patches that move
// on their own. The same contract for both methods, then what only the ego-motion tracker promises.
#include <gtest/gtest.h>

#include <algorithm>

#include "synthetic_frames.hpp"
#include "tracking/egomotion_tracker.hpp"
#include "tracking/klt_tracker.hpp"
#include "tracking/tracker.hpp"

using namespace ers::tracking;
using namespace ers::tracking::testing;

class BothTrackers : public ::testing::TestWithParam<Method> {};

TEST_P(BothTrackers, FirstFrameHasNoFlowAndNoObject) {
    auto tracker = make_tracker(GetParam());
    cv::Mat bg = texture({400, 320}, 1);
    auto r = tracker->process(render(
        bg, [](int) { return translation(0, 0); }, {}, 0));
    EXPECT_EQ(r.frame, 0);
    EXPECT_TRUE(r.flow.empty());
    EXPECT_TRUE(r.objects.empty());
    EXPECT_FALSE(r.moving_object);
}

TEST_P(BothTrackers, BlankAndEmptyFramesGiveNoObjectAndNoCrash) {
    auto tracker = make_tracker(GetParam());
    cv::Mat blank(240, 320, CV_8UC3, cv::Scalar(90, 90, 90));
    for (int i = 0; i < 4; ++i) {
        auto r = tracker->process(blank);
        EXPECT_TRUE(r.objects.empty());
        EXPECT_TRUE(r.flow.empty());
    }
    EXPECT_TRUE(tracker->process(cv::Mat()).objects.empty());
    EXPECT_TRUE(tracker->process(cv::Mat(240, 320, CV_32FC1, cv::Scalar(0.5))).objects.empty());
    // A size change in the middle of a stream restarts cleanly.
    cv::Mat bg = texture({400, 320}, 2);
    tracker->process(render(bg, [](int i) { return translation(-i, 0); }, {}, 0, {160, 120}));
    EXPECT_TRUE(tracker
                    ->process(render(
                        bg, [](int i) { return translation(-i, 0); }, {}, 1))
                    .objects.empty());
}

TEST_P(BothTrackers, TooFewFeaturesGiveNoObject) {
    TrackerParams p;
    p.features = 4;
    auto tracker = make_tracker(GetParam(), p);
    cv::Mat bg = texture({400, 320}, 3);
    std::vector<Patch> patches{{texture({30, 50}, 4), {100, 100}, {3, 0}}};
    for (int i = 0; i < 5; ++i) {
        auto r = tracker->process(render(
            bg, [](int k) { return translation(-k, 0); }, patches, i));
        EXPECT_TRUE(r.objects.empty());
    }
}

TEST_P(BothTrackers, FindsAPatchMovingAgainstAStillBackground) {
    auto tracker = make_tracker(GetParam());
    cv::Mat bg = texture({400, 320}, 5);
    std::vector<Patch> patches{{texture({40, 60}, 6, 1.2), {60, 80}, {3, 0.5}}};
    int found = 0;
    for (int i = 0; i < 12; ++i) {
        auto r = tracker->process(render(
            bg, [](int) { return translation(0, 0); }, patches, i));
        if (i < 3) continue;
        if (r.objects.empty()) continue;
        ++found;
        EXPECT_LT(cv::norm(r.objects[0].centre - patches[0].centre(i)), 12.0) << "frame " << i;
    }
    EXPECT_GE(found, 7);
}

INSTANTIATE_TEST_SUITE_P(Tracking, BothTrackers, ::testing::Values(Method::Paper, Method::EgoMotion),
                         [](const auto& info) { return std::string(to_string(info.param)); });

TEST(EgoMotionTracker, PureCameraRotationGivesNoObject) {
    EgoMotionTracker tracker{TrackerParams{}};
    cv::Mat bg = texture({640, 480}, 8);
    // A swaying head: yaw, pitch and roll oscillating a few degrees, several pixels per frame at the edges.
    auto camera = [](int i) {
        const double t = i / 30.0;
        return rotation(0.05 * std::sin(2 * M_PI * 0.75 * t), 0.04 * std::sin(2 * M_PI * 1.5 * t),
                        0.04 * std::sin(2 * M_PI * 0.75 * t + 1.0)) *
               translation(-160, -120);
    };
    int with_objects = 0;
    for (int i = 0; i < 30; ++i) {
        auto r = tracker.process(render(bg, camera, {}, i));
        if (!r.objects.empty()) ++with_objects;
        if (i > 0) {
            EXPECT_GT(r.flow.size(), 100u);
        }
    }
    EXPECT_EQ(with_objects, 0);
    EXPECT_TRUE(tracker.background().homography);
}

TEST(EgoMotionTracker, FindsAMoverWhileTheCameraSways) {
    EgoMotionTracker tracker{TrackerParams{}};
    cv::Mat bg = texture({640, 480}, 9);
    auto camera = [](int i) { return translation(-160 - 3.0 * std::sin(i * 0.3), -120 - 0.2 * i); };
    std::vector<Patch> patches{{texture({36, 60}, 10, 1.2), {40, 90}, {4, 0}}};
    int found = 0;
    for (int i = 0; i < 25; ++i) {
        auto r = tracker.process(render(bg, camera, patches, i));
        if (i < 3 || r.objects.empty()) continue;
        ASSERT_EQ(r.objects.size(), 1u) << "frame " << i;
        EXPECT_LT(cv::norm(r.objects[0].centre - patches[0].centre(i)), 8.0) << "frame " << i;
        ++found;
    }
    EXPECT_GE(found, 18);
}

TEST(EgoMotionTracker, TwoMoversAreTwoObjects) {
    EgoMotionTracker tracker{TrackerParams{}};
    cv::Mat bg = texture({640, 480}, 11);
    auto camera = [](int i) { return translation(-150 - i, -120); };
    std::vector<Patch> patches{{texture({36, 60}, 12, 1.2), {30, 40}, {4, 0}},
                               {texture({36, 60}, 13, 1.2), {250, 140}, {-3, 0}}};
    auto r = tracker.process(render(bg, camera, patches, 0));
    for (int i = 1; i < 10; ++i) r = tracker.process(render(bg, camera, patches, i));
    EXPECT_EQ(r.objects.size(), 2u);
}

/// Frames of a mostly flat background with a few textured squares (few corners, as the simulated floor),
/// the camera swaying sideways, and from frame `enter` on a large textured patch moving right: its fresh
/// corners outnumber the background's at once.
static std::vector<cv::Mat> big_mover_stream(int frames, int enter, float speed) {
    cv::Mat bg(480, 640, CV_8UC1, cv::Scalar(128));
    for (int k = 0; k < 24; ++k) {
        const cv::Rect r(40 + (k % 6) * 100, 40 + (k / 6) * 110, 14, 14);
        texture(r.size(), 40u + k, 1.2).copyTo(bg(r));
    }
    auto camera = [](int i) { return translation(-160 - 3.0 * std::sin(i * 0.35), -120); };
    std::vector<Patch> patch{{texture({130, 150}, 21, 1.2), {70, 40}, {speed, 0}}};
    std::vector<cv::Mat> out;
    for (int i = 0; i < frames; ++i)
        out.push_back(i < enter ? render(bg, camera, {}, i) : render(bg, camera, patch, i));
    return out;
}

TEST(EgoMotionTracker, ABigFreshMoverDoesNotBecomeTheBackground) {
    // background_veteran_frames: the corners seen as background for 5+ frames outvote the big patch's fresh
    // corners, so the background model stays the background's and the still squares are not reported.
    // Without it the fit takes the patch for the background and reports the squares as movers. (The patch
    // itself is not found either way: holding most corners, its residual is the frame's median, which
    // residual_noise_factor takes for noise; docs/tracking.md "Session 6: accuracy".)
    const int enter = 12, frames = 40;
    const auto stream = big_mover_stream(frames, enter, 2.5f);
    auto false_frames = [&](const TrackerParams& p) {
        EgoMotionTracker tracker{p};
        int count = 0;
        for (int i = 0; i < frames; ++i) {
            auto r = tracker.process(stream[i]);
            const cv::Rect patch(cvRound(70 + 2.5f * i), 40, 130, 150);
            bool outside = false;
            for (const auto& o : r.objects) outside = outside || !patch.contains(o.centre);
            count += i >= enter && outside;
        }
        return count;
    };
    TrackerParams p;
    EXPECT_EQ(false_frames(p), 0);
    p.background_veteran_frames = 0;
    EXPECT_GT(false_frames(p), 10);
}

TEST(EgoMotionTracker, APatchThatGoesBackAndForthIsNoObject) {
    // group_min_straightness (session 8): a group whose corners went back and forth over the residual
    // window (LK's slips and jitter on still structure) is no object; the same patch counts without it.
    cv::Mat bg = texture({640, 480}, 16);
    const cv::Mat patch_texture = texture({36, 60}, 17, 1.2);
    auto camera = [](int) { return translation(-160, -120); };
    auto frames_with_objects = [&](const TrackerParams& p) {
        EgoMotionTracker tracker{p};
        int count = 0;
        for (int i = 0; i < 30; ++i) {
            // 3 px right on even frames, back on odd ones.
            const std::vector<Patch> patch{{patch_texture, {140.0f + 3.0f * (i % 2), 90}, {0, 0}}};
            auto r = tracker.process(render(bg, camera, patch, i));
            count += i >= 8 && !r.objects.empty();
        }
        return count;
    };
    TrackerParams p;
    EXPECT_EQ(frames_with_objects(p), 0);
    p.group_min_straightness = 0;
    EXPECT_GT(frames_with_objects(p), 10);
}

TEST(EgoMotionTracker, IdSurvivesAShortOcclusion) {
    EgoMotionTracker tracker{TrackerParams{}};
    cv::Mat bg = texture({640, 480}, 14);
    auto camera = [](int) { return translation(-160, -120); };
    std::vector<Patch> patches{{texture({30, 50}, 15, 1.2), {20, 100}, {4, 0}}};
    int id_before = -1, id_after = -1;
    for (int i = 0; i < 60; ++i) {
        // A pillar covers x in [150, 190): the patch (30 wide, 4 px/frame) is wholly hidden for 3 frames.
        auto r = tracker.process(render(bg, camera, patches, i, {320, 240}, cv::Rect(150, 0, 40, 240)));
        const float cx = patches[0].centre(i).x;
        if (!r.objects.empty() && cx < 120) id_before = r.objects[0].id;
        if (!r.objects.empty() && cx > 215 && id_after < 0) id_after = r.objects[0].id;
    }
    ASSERT_GT(id_before, 0);
    EXPECT_EQ(id_after, id_before);
}

TEST(EgoMotionFloorModel, ExplainsTheFloorsParallaxThatTheRotationModelLeaves) {
    // Flow of a camera 0.45 m above a floor, pitched down 12 degrees, that turns a little and moves
    // 6 mm (forward and sideways): the floor's points move by its parallax, the far ones (above the
    // horizon) by the rotation alone.
    const cv::Size size(320, 240);
    const double f = 0.5 * size.width / std::tan(28.0 * CV_PI / 180.0), cx = 159.5, cy = 119.5;
    const double s12 = std::sin(12.0 * CV_PI / 180.0), c12 = std::cos(12.0 * CV_PI / 180.0);
    const double wx = 0.002, wy = -0.003, wz = 0.001, tx = 0.003, ty = 0.001, tz = 0.005;
    std::vector<cv::Point2f> from, to;
    for (int y = 10; y < 240; y += 20)
        for (int x = 10; x < 320; x += 20) {
            const double a = (x - cx) / f, b = (y - cy) / f;
            const double rho = std::max(0.0, b * c12 + s12) / 0.45;
            const double u = a * b * wx - (1 + a * a) * wy + b * wz + rho * (-tx + a * tz);
            const double v = (1 + b * b) * wx - a * b * wy - a * wz + rho * (-ty + b * tz);
            from.emplace_back(static_cast<float>(x), static_cast<float>(y));
            to.emplace_back(static_cast<float>(x + f * u), static_cast<float>(y + f * v));
        }
    FloorGeometry floor;
    const BackgroundMotion bg = fit_rotation_floor(from, to, 0.3, size, 56.0, floor);
    ASSERT_TRUE(bg.valid);
    EXPECT_TRUE(bg.floor);
    double worst_floor = 0, worst_rotation = 0;
    const BackgroundMotion rot = fit_rotation(from, to, 0.3, size, 56.0);
    for (std::size_t i = 0; i < from.size(); ++i) {
        worst_floor = std::max(worst_floor, cv::norm(to[i] - predict(bg, from[i])));
        worst_rotation = std::max(worst_rotation, cv::norm(to[i] - predict(rot, from[i])));
    }
    EXPECT_LT(worst_floor, 0.15);
    EXPECT_GT(worst_rotation, 1.0);  // the rotation model cannot follow the near floor
    // A sample implying a faster camera than camera_max_translation_m is refused: a mover on the floor.
    floor.max_translation_m = 0.001;
    const BackgroundMotion slow = fit_rotation_floor(from, to, 0.3, size, 56.0, floor);
    EXPECT_LT(cv::norm(slow.translation), 0.0011);
}

TEST(EgoMotionFloorModel, YawBoundKeepsACrowdMovingOneWayFromBeingTheBackground) {
    // 60 corners on movers that all shift 5 px to the left (what a yaw of 5 px per frame would do) and
    // 20 still background corners: unbounded, the movers are the background; with the yaw bound
    // (background_max_yaw_px 2 px, background_yaw_sequential) the still corners are, and the movers keep
    // their residual. (Skipping the samples outside the bound does not find them: 4 still corners out of
    // 80 come up in ~1 of 200 samples.)
    const cv::Size size(320, 240);
    std::vector<cv::Point2f> from, to;
    for (int k = 0; k < 60; ++k) {
        const cv::Point2f p(static_cast<float>(100 + (k % 10) * 8), static_cast<float>(60 + (k / 10) * 15));
        from.push_back(p), to.push_back(p + cv::Point2f(-5.0f, 0.0f));
    }
    for (int k = 0; k < 20; ++k) {
        const cv::Point2f p(static_cast<float>(10 + (k % 5) * 70), static_cast<float>(20 + (k / 5) * 60));
        from.push_back(p), to.push_back(p);
    }
    FloorGeometry floor;
    const BackgroundMotion free = fit_rotation_floor(from, to, 0.5, size, 56.0, floor);
    ASSERT_TRUE(free.valid);
    EXPECT_LT(cv::norm(to[0] - predict(free, from[0])), 1.0);  // the movers taken for the background
    floor.max_yaw_px = 2.0;
    floor.max_lateral_m = 0.003;  // else the floor's sideways parallax takes up the rest
    floor.yaw_sequential = true;  // a second fit, within the bound, to the vectors the first leaves
    const BackgroundMotion second = fit_rotation_floor(from, to, 0.5, size, 56.0, floor);
    ASSERT_TRUE(second.valid);
    for (std::size_t i = 60; i < from.size(); ++i) EXPECT_LT(cv::norm(to[i] - predict(second, from[i])), 0.5);
    EXPECT_GT(cv::norm(to[0] - predict(second, from[0])), 3.0);
}

TEST(Method, ParsesBothNames) {
    EXPECT_EQ(*method_from_string("paper"), Method::Paper);
    EXPECT_EQ(*method_from_string("egomotion"), Method::EgoMotion);
    auto bad = method_from_string("kalman");
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().what().find("kalman"), std::string::npos);
    TrackerParams p;
    p.clusters = 1;
    EXPECT_FALSE(validate(p).ok());
    EXPECT_EQ(validate(p).error().where, "clusters");
    EXPECT_TRUE(validate(TrackerParams{}).ok());
}

TEST(EgoMotionResidual, OnlyTheComponentAcrossAnEdgeCounts) {
    // A vertical step edge: motion along it (y) is invisible to LK, motion across it (x) is not.
    cv::Mat edge(40, 40, CV_8UC1, cv::Scalar(40));
    edge.colRange(20, 40).setTo(200);
    double isotropy = 1.0;
    const cv::Vec3d g = structure_tensor(edge, {20, 20}, 7);
    EXPECT_LT(visible_residual(g, {0, 3}, &isotropy), 0.05f);
    EXPECT_LT(isotropy, 0.01);
    EXPECT_NEAR(visible_residual(g, {3, 0}), 3.0f, 0.05f);
    // A textured patch (a corner-rich texture) keeps the whole residual.
    cv::Mat tex = texture({40, 40}, 3, 1.0);
    const cv::Vec3d t = structure_tensor(tex, {20, 20}, 7);
    EXPECT_GT(visible_residual(t, {0, 3}, &isotropy), 1.0f);
    EXPECT_GT(isotropy, 0.1);
}

TEST(TrackerParamsText, SetsEveryItemAndNamesTheBadOne) {
    ers::tracking::TrackerParams p;
    ASSERT_TRUE(ers::tracking::set_params(p, "features=123,residual_min_px=0.75"));
    EXPECT_EQ(p.features, 123);
    EXPECT_DOUBLE_EQ(p.residual_min_px, 0.75);
    EXPECT_TRUE(ers::tracking::set_params(p, ""));  // nothing to set
    auto bad = ers::tracking::set_params(p, "features=50,features");
    ASSERT_FALSE(bad);
    EXPECT_NE(bad.error().message.find("'features'"), std::string::npos);
    EXPECT_EQ(p.features, 50);  // items before the bad one are set
    auto unknown = ers::tracking::set_params(p, "no_such_knob=1");
    ASSERT_FALSE(unknown);
    EXPECT_EQ(unknown.error().where, "no_such_knob");
}

TEST(KltTracker, TrackIsTrackForwardThenFinishWithEveryVectorChecked) {
    TrackerParams p;
    p.lk_min_eigen = 3e-3;  // the ego-motion tracker's floor: fresh weak corners are dropped at detection
    KltTracker one(p), two(p);
    cv::Mat bg = texture({400, 320}, 5, 3.0);
    for (int i = 0; i < 8; ++i) {
        cv::Mat frame = render(
            bg, [](int k) { return translation(-1.5 * k, 0.5 * k); }, {}, i);
        const auto a = one.track(frame, true);
        auto b = two.track_forward(frame, true);
        const auto ok = two.finish(std::vector<uchar>(b.size(), 1));
        ASSERT_EQ(ok.size(), b.size());
        std::size_t k = 0;
        for (std::size_t j = 0; j < b.size(); ++j)
            if (ok[j]) b[k++] = b[j];
        b.resize(k);
        ASSERT_EQ(a.size(), b.size()) << "frame " << i;
        for (std::size_t j = 0; j < a.size(); ++j) {
            EXPECT_EQ(a[j].track_id, b[j].track_id);
            EXPECT_EQ(a[j].to, b[j].to);
        }
        if (i > 0) {
            EXPECT_GT(a.size(), 20u) << "frame " << i;
        }
    }
}

TEST(EgoMotionFloorModel, GyroPriorKeepsTheBackgroundUnderACrowdOfMovers) {
    // A pure camera rotation (yaw and a little roll, as the gyro reports it) seen by 20 corners, and 60
    // corners on movers that all shift 5 px to the left: fitted free, the crowd is the background; with the
    // rotation prior (FloorGeometry::rotation_prior_*, as TrackerParams::gyro_weight sets it) the rotation's
    // corners are, and the movers keep their residual.
    const cv::Size size(320, 240);
    const double f = 0.5 * size.width / std::tan(0.5 * 56.0 * CV_PI / 180.0);
    const double cx = 0.5 * (size.width - 1), cy = 0.5 * (size.height - 1);
    const cv::Matx33d k(f, 0, cx, 0, f, cy, 0, 0, 1);
    const double yaw = 0.006, roll = 0.002;  // rad per frame, about camera y and z
    const cv::Matx33d ry(std::cos(yaw), 0, std::sin(yaw), 0, 1, 0, -std::sin(yaw), 0, std::cos(yaw));
    const cv::Matx33d rz(std::cos(roll), -std::sin(roll), 0, std::sin(roll), std::cos(roll), 0, 0, 0, 1);
    const cv::Matx33d r = rz * ry;
    const cv::Matx33d h = k * r * k.inv();
    std::vector<cv::Point2f> from, to;
    for (int i = 0; i < 60; ++i) {
        const cv::Point2f p(static_cast<float>(100 + (i % 10) * 8), static_cast<float>(60 + (i / 10) * 15));
        from.push_back(p), to.push_back(apply(h, p) + cv::Point2f(-5.0f, 0.0f));
    }
    for (int i = 0; i < 20; ++i) {
        const cv::Point2f p(static_cast<float>(10 + (i % 5) * 70), static_cast<float>(20 + (i / 5) * 60));
        from.push_back(p), to.push_back(apply(h, p));
    }
    FloorGeometry floor;
    const BackgroundMotion free = fit_rotation_floor(from, to, 0.5, size, 56.0, floor);
    ASSERT_TRUE(free.valid);
    EXPECT_LT(cv::norm(to[0] - predict(free, from[0])), 1.0);  // the movers taken for the background
    floor.rotation_prior_weight = cv::Vec3d(1000, 1000, 1000);
    floor.rotation_prior_w = rotation_coefficients(r);
    const BackgroundMotion prior = fit_rotation_floor(from, to, 0.5, size, 56.0, floor);
    ASSERT_TRUE(prior.valid);
    for (std::size_t i = 60; i < from.size(); ++i) EXPECT_LT(cv::norm(to[i] - predict(prior, from[i])), 0.5);
    for (std::size_t i = 0; i < 60; ++i) EXPECT_GT(cv::norm(to[i] - predict(prior, from[i])), 3.0);
}

TEST(EgoMotionFloorModel, GyroRotationIntegratesTheRatesOverTheFrame) {
    std::vector<ers::Telemetry> samples(3);
    for (int i = 0; i < 3; ++i) {
        samples[i].t = 0.05 * i;
        samples[i].pitch = 0.2;                         // the mount's pitch, looking down
        samples[i].gyro_rad_s[2] = i == 1 ? 0.3 : 0.1;  // yaw rate (turning left)
    }
    // 0.04 .. 0.07: 10 ms at 0.1 rad/s, then 20 ms at 0.3 rad/s (the sample at 0.10 is not yet due).
    const cv::Vec3d w = rotation_coefficients(gyro_rotation(samples, 0.04, 0.07));
    const double turn = 0.01 * 0.1 + 0.02 * 0.3;
    // Turning left moves the scene right in the image (flow x = -f wy at the centre); looking down, part
    // of the yaw is a roll of the image.
    EXPECT_NEAR(-w[1], turn * std::cos(0.2), 1e-4);
    EXPECT_NEAR(std::abs(w[2]), turn * std::sin(0.2), 1e-4);
    EXPECT_NEAR(w[0], 0.0, 1e-6);
    const cv::Matx33d none = gyro_rotation({}, 0.0, 0.033);
    EXPECT_EQ(none, cv::Matx33d::eye());
}

TEST(EgoMotionTracker, WithTheGyroAGroupsCentreIsItsCornersMedian) {
    // A mover (a big textured patch) trailing a chain of small patches that move with it (as a person's
    // shadow or a second mover linked to the first): one group, most of its corners on the big patch. Its
    // centroid lies right of the big patch; the median of its corners (gyro_median_centre, frames with a
    // rotation prior) on it. The camera stands still and the prior says so.
    const cv::Mat bg = anchored_flat_background();
    auto camera = [](int) { return cv::Matx33d::eye(); };
    std::vector<Patch> patches{{texture({44, 60}, 70, 1.2), {40, 80}, {3, 0}}};
    for (int k = 0; k < 4; ++k)
        patches.push_back({texture({16, 16}, 71u + k, 1.2), {96.0f + 28.0f * k, 100}, {3, 0}});
    auto centre_x = [&](bool median) {
        TrackerParams p;
        p.gyro_median_centre = median;
        EgoMotionTracker tracker(p);
        std::vector<float> xs;
        for (int i = 0; i < 14; ++i) {
            if (i > 0) tracker.set_rotation_prior(cv::Matx33d::eye());
            const auto r = tracker.process(render(bg, camera, patches, i));
            if (i >= 6 && r.objects.size() == 1) xs.push_back(r.objects[0].centre.x - 3.0f * i);
        }
        return xs;
    };
    const std::vector<float> with = centre_x(true), without = centre_x(false);
    ASSERT_GE(with.size(), 6u);
    for (float x : with)
        EXPECT_LT(x, 40.0f + 44.0f) << "the median lies on the big patch";  // its right edge at 84
    ASSERT_GE(without.size(), 6u);
    float mean = 0;
    for (float x : without) mean += x / static_cast<float>(without.size());
    EXPECT_GT(mean, 84.0f) << "the centroid lies beside it";
}

TEST(EgoMotionTracker, WithTheGyroASlowCreepNearTheFeetIsWithinTheFloorsError) {
    // gyro_residual_parallax_m: near the bottom of the view the floor is a metre away, and a few mm of
    // error in the fitted translation moves it by more than a pixel, so there a residual of 0.8 px per
    // frame is not a mover (without the floor's bound it is: the frame's threshold is 0.5 px). Higher up
    // the same creep is reported.
    cv::Mat bg = texture({320, 240}, 80);
    auto camera = [](int) { return cv::Matx33d::eye(); };
    auto reported = [&](double parallax_m, float y) {
        TrackerParams p;
        p.gyro_residual_parallax_m = parallax_m;
        EgoMotionTracker tracker(p);
        std::vector<Patch> patch{{texture({50, 30}, 81, 1.2), {100, y}, {0.8f, 0}}};
        int frames = 0;
        for (int i = 0; i < 16; ++i) {
            if (i > 0) tracker.set_rotation_prior(cv::Matx33d::eye());
            const auto r = tracker.process(render(bg, camera, patch, i));
            frames += i >= 4 && !r.objects.empty();
        }
        return frames;
    };
    EXPECT_EQ(reported(TrackerParams{}.gyro_residual_parallax_m, 205), 0);
    EXPECT_GE(reported(0, 205), 8);
    EXPECT_GE(reported(TrackerParams{}.gyro_residual_parallax_m, 100), 8);
}

TEST(EgoMotionShadow, AGroupBrighterThanTheFloorAroundItIsNoShadow) {
    // brighter_than_floor (TrackerParams::shadow_max_brightness): a shadow only darkens the floor, so
    // corners on a white ball over a grey floor are an object, corners on a dark patch (a shadow's edge)
    // are not told apart by it.
    cv::Mat img(240, 320, CV_8UC3, cv::Scalar(110, 110, 110));
    cv::circle(img, {100, 150}, 14, cv::Scalar(230, 230, 230), -1);
    cv::rectangle(img, cv::Rect(200, 140, 40, 20), cv::Scalar(55, 55, 55), -1);
    const std::vector<cv::Point2f> ball{{90, 140}, {110, 140}, {90, 160}, {110, 160}, {100, 150}};
    const std::vector<cv::Point2f> shadow{{200, 140}, {240, 140}, {200, 160}, {240, 160}, {220, 150}};
    EXPECT_TRUE(brighter_than_floor(img, ball, 3, 1.25));
    EXPECT_FALSE(brighter_than_floor(img, shadow, 3, 1.25));
    EXPECT_FALSE(brighter_than_floor(cv::Mat(240, 320, CV_8UC1, cv::Scalar(0)), ball, 3, 1.25));
}

TEST(EgoMotionTracker, WithTheGyroAnExpandingPatchIsAnApproachingObject) {
    // expansion_radius_px (session 10b): a textured patch growing about its own centre by 1.5 % per frame
    // (an object walking at the camera) on a still textured background: its corners' residuals are 0 at
    // the centre and ~0.2 px per frame at its rim, below the mover thresholds, so without the divergence
    // fit nothing is reported; with it the patch is an object, centred on it.
    cv::Mat bg = texture({320, 240}, 90);
    const cv::Mat tex = texture({60, 60}, 91, 1.2);
    const cv::Point2f c(200, 36);
    auto frame_at = [&](int i) {
        cv::Mat frame;
        cv::cvtColor(bg, frame, cv::COLOR_GRAY2BGR);
        const double sc = 0.6 * std::pow(1.015, i);  // 36 px wide at first
        const cv::Mat m =
            (cv::Mat_<double>(2, 3) << sc, 0, c.x - sc * tex.cols / 2.0, 0, sc, c.y - sc * tex.rows / 2.0);
        cv::Mat warped, mask, warped_mask(tex.size(), CV_8UC1, cv::Scalar(255));
        cv::warpAffine(tex, warped, m, bg.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT);
        cv::warpAffine(warped_mask, mask, m, bg.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT);
        cv::Mat warped_bgr;
        cv::cvtColor(warped, warped_bgr, cv::COLOR_GRAY2BGR);
        warped_bgr.copyTo(frame, mask);
        return frame;
    };
    auto reported = [&](double radius, int* near_centre) {
        TrackerParams p;
        p.expansion_radius_px = radius;
        EgoMotionTracker tracker(p);
        int frames = 0;
        *near_centre = 0;
        for (int i = 0; i < 30; ++i) {
            if (i > 0) tracker.set_rotation_prior(cv::Matx33d::eye());
            const auto r = tracker.process(frame_at(i));
            if (i < 10) continue;
            frames += !r.objects.empty();
            for (const auto& o : r.objects) *near_centre += cv::norm(o.centre - c) < 12;
        }
        return frames;
    };
    int near_without = 0, near_with = 0;
    EXPECT_EQ(reported(0, &near_without), 0) << "below the residual thresholds";
    EXPECT_GE(reported(30, &near_with), 8);
    EXPECT_GE(near_with, 8);
}

TEST(EgoMotionChange, TheWarpedSceneAndAShadowChangeLittleAReplacedPatchMuch) {
    // change_map: the previous frame warped by the background model onto this one. The camera moved by
    // (-4, 2) px; a shadow (the texture darkened by 0.55) changes the gain only; a patch of other texture
    // changes the image. Without the warp (identity) the whole textured scene changes.
    const cv::Mat world = texture({400, 320}, 90, 2.0);
    const cv::Mat prev = render(
        world, [](int) { return translation(0, 0); }, {}, 0);
    cv::Mat cur = render(
        world, [](int) { return translation(-4, 2); }, {}, 0);
    const cv::Rect shadow(40, 40, 80, 64), replaced(200, 120, 64, 64), still(40, 150, 120, 70);
    cur(shadow).convertTo(cur(shadow), -1, 0.55);
    texture(replaced.size(), 91, 2.0).copyTo(cur(replaced));
    BackgroundMotion bg;
    bg.valid = true;
    bg.model = translation(-4, 2);
    const int cell = 4;
    auto mean_in = [&](const cv::Mat& change, cv::Rect r) {
        // the cells well inside r (one window's margin: the rim mixes both sides)
        const cv::Rect c(r.x / cell + 2, r.y / cell + 2, r.width / cell - 4, r.height / cell - 4);
        return cv::mean(change(c))[0];
    };
    const cv::Mat change = change_map(change_input(cur, cell), change_input(prev, cell), bg, cell, 1, 2.0);
    ASSERT_EQ(change.size(), cv::Size(80, 60));
    EXPECT_LT(mean_in(change, still), 0.1);
    EXPECT_LT(mean_in(change, shadow), 0.15) << "a gain change is no change";
    EXPECT_GT(mean_in(change, replaced), 0.6);
    EXPECT_GT(change_at(change, {232, 152}, cell, 0), 0.3f);
    BackgroundMotion none;
    none.valid = true;
    const cv::Mat raw = change_map(change_input(cur, cell), change_input(prev, cell), none, cell, 1, 2.0);
    EXPECT_GT(mean_in(raw, still), 0.3) << "the camera's motion itself, uncompensated";
}

TEST(EgoMotionRansac, CholeskySolveIsOpenCVsBitForBit) {
    // cholesky_solve (the RANSACs' small normal equations) gives cv::solve(DECOMP_CHOLESKY)'s x exactly,
    // on random positive-definite 4 x 4 and 7 x 7 systems, and fails (x = 0) where it fails.
    cv::RNG rng(3);
    auto check = [&](auto tag) {
        constexpr int N = decltype(tag)::value;
        for (int trial = 0; trial < 200; ++trial) {
            cv::Matx<double, N, N> a, ata;
            cv::Vec<double, N> b, want, got;
            for (int r = 0; r < N; ++r) {
                b[r] = rng.uniform(-1.0, 1.0);
                for (int c = 0; c < N; ++c)
                    a(r, c) = rng.uniform(-1.0, 1.0) * std::pow(10.0, rng.uniform(-3, 2));
            }
            ata = a.t() * a;
            for (int k = 0; k < N; ++k) ata(k, k) += trial % 3 == 0 ? 0.0 : 1e-3;
            const bool ok_cv = cv::solve(ata, b, want, cv::DECOMP_CHOLESKY);
            const bool ok = cholesky_solve(ata, b, got);
            ASSERT_EQ(ok, ok_cv);
            for (int k = 0; k < N; ++k) ASSERT_EQ(got[k], want[k]) << "N " << N << " trial " << trial;
        }
        cv::Matx<double, N, N> singular = cv::Matx<double, N, N>::zeros();
        cv::Vec<double, N> b = cv::Vec<double, N>::all(1), x;
        EXPECT_FALSE(cholesky_solve(singular, b, x));
        EXPECT_EQ(cv::norm(x), 0.0);
    };
    check(std::integral_constant<int, 4>{});
    check(std::integral_constant<int, 7>{});
}

TEST(EgoMotionChange, ChangeInputIsOpenCVsAreaResize) {
    // change_input's own cell mean (whole cells) equals cv::resize INTER_AREA + convertTo, value for
    // value, on random and on textured images; other sizes take cv::resize itself.
    cv::RNG rng(12);
    for (int cell : {2, 3, 4, 8}) {
        for (const cv::Size size : {cv::Size(320, 240), cv::Size(96, 48), cv::Size(322, 241)}) {
            cv::Mat grey(size, CV_8UC1);
            rng.fill(grey, cv::RNG::UNIFORM, 0, 256);
            texture({size.width / 2, size.height}, 90, 2.0)
                .copyTo(grey(cv::Rect(0, 0, size.width / 2, size.height)));
            cv::Mat small, want;
            cv::resize(grey, small, cv::Size(size.width / cell, size.height / cell), 0, 0, cv::INTER_AREA);
            small.convertTo(want, CV_32F);
            const cv::Mat got = change_input(grey, cell);
            ASSERT_EQ(got.size(), want.size());
            ASSERT_EQ(got.type(), CV_32F);
            EXPECT_EQ(cv::norm(got, want, cv::NORM_INF), 0.0) << "cell " << cell << ", " << size;
        }
    }
}

namespace {
/// Two objects reported, one centre on each of the two patches (where they are in frame `frame`).
template <class Objects>
bool one_centre_on_each(const std::vector<Patch>& patches, int frame, const Objects& objects) {
    if (objects.size() != 2) return false;
    int on[2] = {0, 0};
    for (const auto& o : objects)
        for (int k = 0; k < 2; ++k) on[k] += patches[k].box(frame).contains(o.centre);
    return on[0] == 1 && on[1] == 1;
}

/// Frames of a still camera over a flat floor with a few textured marks (the fit's background) and two
/// textured patches moving together side by side, 24 px apart (one group at group_radius_px 40): a
/// ball rolling beside a cart. The number of frames (of 18, from the 6th) with two objects, one centre
/// on each patch.
int frames_with_both(const TrackerParams& p) {
    const cv::Mat bg = anchored_flat_background();
    auto camera = [](int) { return cv::Matx33d::eye(); };
    const std::vector<Patch> patches{{texture({60, 56}, 70, 1.2), {40, 80}, {3, 0}},
                                     {texture({32, 32}, 71, 1.2), {124, 104}, {3, 0}}};
    EgoMotionTracker tracker(p);
    int both = 0;
    for (int i = 0; i < 18; ++i) {
        if (i > 0) tracker.set_rotation_prior(cv::Matx33d::eye());
        const auto r = tracker.process(render(bg, camera, patches, i));
        if (i >= 6) both += one_centre_on_each(patches, i, r.objects);
    }
    return both;
}
}  // namespace

TEST(EgoMotionChange, WithTheGyroAGroupOverTwoChangeBlobsIsSplit) {
    // change_split: the group spans two connected components of the change mask (the floor between
    // them is flat: no change), so it becomes two objects.
    TrackerParams p;  // the defaults (session 11: change_split on), but a tighter mask
    p.change_dilate = 0;
    const int with = frames_with_both(p);
    p.change_split = false;
    const int without = frames_with_both(p);
    EXPECT_EQ(without, 0);
    EXPECT_GE(with, 8);
}

namespace {
/// Frames of a still camera over the anchored flat floor with two textured patches side by side, 6 px
/// apart at first (one group at group_radius_px 40 while closer than that), the right one at `right_speed`
/// px / frame, the left one at 3: a ball overtaking a cart. Per frame from the 6th of 16, the reported
/// objects' centres; `both` gets the number of frames with two objects, one centre on each patch.
std::vector<std::vector<cv::Point2f>> side_by_side(const TrackerParams& p, float right_speed, int& both) {
    const cv::Mat bg = anchored_flat_background();
    auto camera = [](int) { return cv::Matx33d::eye(); };
    const std::vector<Patch> patches{{texture({56, 56}, 75, 1.2), {40, 90}, {3, 0}},
                                     {texture({44, 44}, 76, 1.2), {102, 96}, {right_speed, 0}}};
    EgoMotionTracker tracker(p);
    std::vector<std::vector<cv::Point2f>> centres;
    both = 0;
    for (int i = 0; i < 16; ++i) {
        if (i > 0) tracker.set_rotation_prior(cv::Matx33d::eye());
        const auto r = tracker.process(render(bg, camera, patches, i));
        if (i < 6) continue;
        centres.emplace_back();
        for (const auto& o : r.objects) centres.back().push_back(o.centre);
        both += one_centre_on_each(patches, i, r.objects);
    }
    return centres;
}
}  // namespace

TEST(EgoMotionMotionSplit, WithTheGyroAGroupOfTwoPatchesMovingApartIsSplit) {
    // motion_split_min_px (session 14 default): the right patch moves 1.8 px / frame faster than the left
    // one, so the group's corners form two clusters of residual motion, side by side, with the
    // difference kept over the window and over motion_split_persist_frames: two objects, one centre on
    // each. change_split is off in all runs (its blobs would split the group once the gap shows), so
    // only the motion split can act. Patches moving together are one object with it as without.
    TrackerParams p;  // the defaults, but change_split
    p.change_split = false;
    int without = 0, with = 0, still_without = 0, still_with = 0;
    side_by_side(p, 4.8f, with);
    const auto together_with = side_by_side(p, 3.0f, still_with);
    p.motion_split_min_px = 0;
    side_by_side(p, 4.8f, without);
    const auto together_without = side_by_side(p, 3.0f, still_without);
    EXPECT_EQ(without, 0);
    EXPECT_GE(with, 5) << "with " << with << " of 10";
    EXPECT_EQ(together_with, together_without);
    EXPECT_EQ(still_with, 0);
}

TEST(EgoMotionMotionSplit, WithTheGyroAGroupWhosePartsMoveApartForAFewFramesOnlyIsNotSplit) {
    // motion_split_persist_frames: the right patch is 1.8 px / frame faster than the left one for 3
    // frames, then as fast for 3, and so on (a leg's swing and stance beside the body); on this frame's
    // residuals and without the lead test, the group passes the other tests in the fast frames only.
    // Split at once (persistence 1) it becomes two objects (11 of 12 frames: the new track lives on);
    // with the default 4 in none.
    const cv::Mat bg = anchored_flat_background();
    auto camera = [](int) { return cv::Matx33d::eye(); };
    const cv::Mat left = texture({56, 56}, 75, 1.2), right = texture({44, 44}, 76, 1.2);
    auto right_x = [](int i) {  // 3 px per frame, plus 1.8 in the first 3 frames of every 6
        float x = 102;
        for (int k = 0; k < i; ++k) x += 3.0f + (k % 6 < 3 ? 1.8f : 0.0f);
        return x;
    };
    auto two_objects = [&](int persist) {
        TrackerParams p;
        p.change_split = false;
        p.motion_split_history = false, p.motion_split_frames = 0, p.motion_split_persist_frames = persist;
        EgoMotionTracker tracker(p);
        int frames = 0;
        for (int i = 0; i < 18; ++i) {
            if (i > 0) tracker.set_rotation_prior(cv::Matx33d::eye());
            const std::vector<Patch> patches{{left, {40.0f + 3.0f * i, 90}, {0, 0}},
                                             {right, {right_x(i), 96}, {0, 0}}};
            const auto r = tracker.process(render(bg, camera, patches, i));
            frames += i >= 6 && r.objects.size() == 2;
        }
        return frames;
    };
    EXPECT_GE(two_objects(1), 5);
    EXPECT_EQ(two_objects(4), 0);
}

namespace {
/// Frames of a still camera over the anchored flat floor with two textured patches on one row, 64 px apart
/// at first (two groups, two tracks), the left one at 5 and the right one at 1 px / frame for 10 frames,
/// then both at 3 (24 px apart: one group at group_radius_px 40, moving together): a ball that rolled up
/// to a cart. The number of frames (of 14, from the 14th) with two objects, one centre on each patch.
int frames_with_both_after_meeting(const TrackerParams& p) {
    const cv::Mat bg = anchored_flat_background();
    auto camera = [](int) { return cv::Matx33d::eye(); };
    const cv::Mat left = texture({56, 56}, 77, 1.2), right = texture({44, 44}, 78, 1.2);
    EgoMotionTracker tracker(p);
    int both = 0;
    for (int i = 0; i < 28; ++i) {
        if (i > 0) tracker.set_rotation_prior(cv::Matx33d::eye());
        const int a = std::min(i, 10), b = i - a;  // frames approaching, frames together
        const std::vector<Patch> patches{{left, {20.0f + 5.0f * a + 3.0f * b, 90}, {0, 0}},
                                         {right, {140.0f + 1.0f * a + 3.0f * b, 96}, {0, 0}}};
        const auto r = tracker.process(render(bg, camera, patches, i));
        if (i >= 14) both += one_centre_on_each(patches, 0, r.objects);  // origins are this frame's
    }
    return both;
}
}  // namespace

TEST(EgoMotionOwnSplit, WithTheGyroTwoTracksWhoseGroupsMergeKeepTheirOwnCorners) {
    // own_split_min_members: once the patches are one group, the track holding more of its corners takes
    // it and the other coasts out (one object); with the rule the group is split between the two tracks by
    // their members, two objects with one centre on each. change_split and motion_split are off in all
    // runs (the patches move together once they meet; the change blobs would split them too).
    TrackerParams p;
    p.change_split = false, p.motion_split_min_px = 0;
    p.own_split_min_members = 0;
    const int without = frames_with_both_after_meeting(p);
    p.own_split_min_members = 6, p.own_split_x_quantile = 0.1;
    const int with = frames_with_both_after_meeting(p);
    EXPECT_LE(without, 2) << "without " << without << " of 14";
    EXPECT_GE(with, 10) << "with " << with << " of 14";
}

namespace {
/// Frames of a still camera over the anchored flat floor: a tall patch (40 x 110, a person, its lowest row
/// 130) and a small one low beside it (36 x 36, a ball nearer the camera, its lowest row 170), 6 px apart,
/// both moving 3 px / frame (one group, one motion). The number of frames (of 12, from the 8th) with two
/// objects, one centre on each patch.
int frames_with_person_and_ball(const TrackerParams& p) {
    const cv::Mat bg = anchored_flat_background();
    auto camera = [](int) { return cv::Matx33d::eye(); };
    const cv::Mat person = texture({40, 110}, 79, 1.2), ball = texture({36, 36}, 80, 1.2);
    EgoMotionTracker tracker(p);
    int both = 0;
    for (int i = 0; i < 20; ++i) {
        if (i > 0) tracker.set_rotation_prior(cv::Matx33d::eye());
        const std::vector<Patch> patches{{person, {102.0f + 3.0f * i, 20}, {0, 0}},
                                         {ball, {60.0f + 3.0f * i, 134}, {0, 0}}};
        const auto r = tracker.process(render(bg, camera, patches, i));
        if (i >= 8) both += one_centre_on_each(patches, 0, r.objects);  // origins are this frame's
    }
    return both;
}
}  // namespace

TEST(EgoMotionFloorSplit, WithTheGyroTwoMoversOnRowsFarApartInOneGroupAreTwoObjects) {
    // floor_split_min_dy_px: the two patches move as one and are one group, one object centred between
    // them; with the rule the group is cut in x where the parts' lowest rows lie 25+ px apart (the ball's
    // top below the person's middle row), two objects with one centre on each. change_split and
    // motion_split are off in both runs.
    TrackerParams p;
    p.change_split = false, p.motion_split_min_px = 0;
    p.floor_split_min_dy_px = 0;
    const int without = frames_with_person_and_ball(p);
    p.floor_split_min_dy_px = 25, p.floor_split_top_test = true;
    const int with = frames_with_person_and_ball(p);
    EXPECT_LE(without, 2) << "without " << without << " of 12";
    EXPECT_GE(with, 8) << "with " << with << " of 12";
}

namespace {
/// As frames_with_person_and_ball, but beside the person a thin low patch (6 x 36, its lowest row 170, its
/// top below the person's middle row: a leg or an arm's edge, 8-9 corners) instead of the ball. The
/// number of frames (of 12, from the 8th) with an object centred on that patch, and (out) with one on the
/// person.
int frames_with_a_centre_on_the_leg(const TrackerParams& p, int& on_person) {
    const cv::Mat bg = anchored_flat_background();
    auto camera = [](int) { return cv::Matx33d::eye(); };
    const cv::Mat person = texture({40, 110}, 79, 1.2), leg = texture({6, 36}, 81, 3.0);
    EgoMotionTracker tracker(p);
    int on_leg = 0;
    on_person = 0;
    for (int i = 0; i < 20; ++i) {
        if (i > 0) tracker.set_rotation_prior(cv::Matx33d::eye());
        const std::vector<Patch> patches{{person, {102.0f + 3.0f * i, 20}, {0, 0}},
                                         {leg, {92.0f + 3.0f * i, 134}, {0, 0}}};
        const auto r = tracker.process(render(bg, camera, patches, i));
        if (i < 8) continue;
        bool l = false, q = false;
        for (const auto& o : r.objects)
            l |= patches[1].box(0).contains(o.centre), q |= patches[0].box(0).contains(o.centre);
        on_leg += l, on_person += q;
    }
    return on_leg;
}
}  // namespace

TEST(EgoMotionFloorSplit, WithTheGyroAFewCornersLowBesideAPersonAreNotCutOff) {
    // floor_split_min_part_features: the thin patch's lowest row is 40 px below the person's, so the
    // floor rule alone cuts its few corners off as an object of their own (in 12 of 12 frames); with the
    // rule a part needs 12 corners and the patch stays in the person's group (no object centred on it).
    // The ball of the test above (30+ corners) is split either way.
    TrackerParams p;
    p.change_split = false, p.motion_split_min_px = 0;
    p.floor_split_min_dy_px = 25, p.floor_split_top_test = true, p.floor_split_min_part_features = 0;
    int person_without = 0, person_with = 0;
    const int without = frames_with_a_centre_on_the_leg(p, person_without);
    const int ball_without = frames_with_person_and_ball(p);
    p.floor_split_min_part_features = 12;
    const int with = frames_with_a_centre_on_the_leg(p, person_with);
    const int ball_with = frames_with_person_and_ball(p);
    EXPECT_GE(without, 6) << "without " << without << " of 12";
    EXPECT_EQ(with, 0) << "with " << with << " of 12";
    EXPECT_GE(person_with, 10) << "with " << person_with << " of 12";
    EXPECT_GE(ball_with, 8) << "ball " << ball_with << " of 12 (without the rule " << ball_without << ")";
}

namespace {
/// Frames of a still camera over the anchored flat floor: a tall patch (40 x 110, a person) walking at 3 px
/// / frame behind an occluder as flat as the floor (x 110-230, rows 0-149) that leaves its lowest 10 rows
/// in view (its feet, or its shadow), and a second tall patch walking down at 2.5 px / frame apart from it on
/// the right. Over frames 22-31 (the first one wholly behind), the number of frames with an object reported
/// on the feet (its centre in the occluder's columns, below row 140), and with one on the second patch.
struct RemnantFrames {
    int on_feet = 0, on_other = 0;
};
RemnantFrames remnant_frames(const TrackerParams& p) {
    const cv::Mat bg = anchored_flat_background();
    auto camera = [](int) { return cv::Matx33d::eye(); };
    const std::vector<Patch> patches{{texture({40, 80}, 81, 1.2), {40, 80}, {3, 0}},
                                     {texture({32, 32}, 82, 1.2), {262, 60}, {0, 3}}};
    const cv::Rect occluder(110, 0, 120, 150);
    EgoMotionTracker tracker(p);
    RemnantFrames n;
    for (int i = 0; i < 32; ++i) {
        if (i > 0) tracker.set_rotation_prior(cv::Matx33d::eye());
        const auto r = tracker.process(render(bg, camera, patches, i, {320, 240}, occluder));
        if (i < 22) continue;
        bool feet = false, other = false;
        for (const auto& o : r.objects) {
            feet = feet || (o.centre.x >= 110 && o.centre.x < 230 && o.centre.y >= 140);
            other = other || patches[1].box(i).contains(o.centre);
        }
        n.on_feet += feet, n.on_other += other;
    }
    return n;
}
}  // namespace

TEST(EgoMotionRemnant, WithTheGyroATrackShrunkToTheFeetBelowAnOccluderIsNotReportedBesideAnother) {
    // remnant_window_frames: the first patch's group shrinks from ~80 corners to the ~21 on its feet
    // strip below the occluder, low in (and within the columns of) the box it had 5 frames before, and its
    // track goes on there; without the rule that strip is reported in most frames (8 of 10), with it in none
    // while the second patch is reported (it is reported either way). The size limits are the strip's
    // (the defaults, 12 corners and a quarter, are for the 320 x 240 walking streams' people).
    TrackerParams p;
    p.remnant_max_features = 24, p.remnant_max_share = 0.4;  // the strip keeps ~21 of the patch's 50-80
    p.remnant_window_frames = 0;
    const RemnantFrames without = remnant_frames(p);
    p.remnant_window_frames = 5;
    const RemnantFrames with = remnant_frames(p);
    EXPECT_GE(without.on_feet, 6) << "without " << without.on_feet << " of 10";
    EXPECT_LE(with.on_feet, 1) << "with " << with.on_feet << " of 10";
    EXPECT_GE(without.on_other, 8);
    EXPECT_GE(with.on_other, 8);
}

TEST(EgoMotionCoasting, WithTheGyroAVanishedGroupIsNotReportedCoastingOverStillFloor) {
    // coast_min_moving: a patch moves for 10 frames, then is gone (the flat floor again). Its track
    // coasts (report_coasting_frames 3); with the rule it is not reported, as nothing moves under its
    // predicted box. While the patch is there, it is reported either way.
    const cv::Mat bg = anchored_flat_background();
    auto camera = [](int) { return cv::Matx33d::eye(); };
    const std::vector<Patch> patch{{texture({48, 48}, 74, 1.2), {60, 90}, {3, 0}}};
    auto reported = [&](int min_moving, int& while_there) {  // objects reported after it vanished
        TrackerParams p;
        p.coast_min_moving = min_moving;
        EgoMotionTracker tracker(p);
        int after = 0;
        while_there = 0;
        for (int i = 0; i < 16; ++i) {
            if (i > 0) tracker.set_rotation_prior(cv::Matx33d::eye());
            const bool there = i < 10;
            const auto r = tracker.process(render(bg, camera, there ? patch : std::vector<Patch>{}, i));
            (there ? while_there : after) += static_cast<int>(r.objects.size());
        }
        return after;
    };
    int there_without = 0, there_with = 0;
    const int without = reported(0, there_without), with = reported(1, there_with);
    EXPECT_GE(without, 1) << "the track coasts";
    EXPECT_EQ(with, 0);
    EXPECT_GE(there_without, 4);
    EXPECT_EQ(there_with, there_without);
}

TEST(EgoMotionFeet, AnObjectAtAPersonsFeetIsNotReported) {
    // without_feet (feet_below_share): a small object centred in a person's lowest fifth or just below
    // their box (their feet, their shadow) goes; one beside the person, one higher up and a larger one
    // stay; off, nothing goes.
    auto obj = [](int id, cv::Rect box) {
        TrackedObject o;
        o.id = id, o.bbox = box;
        o.centre = cv::Point2f(box.x + box.width / 2.0f, box.y + box.height / 2.0f);
        o.features = 8;
        return o;
    };
    const std::vector<TrackedObject> objs{obj(1, {100, 10, 40, 110}),   // the person, bottom at 120
                                          obj(2, {105, 112, 24, 16}),   // at the feet (centre y 120)
                                          obj(3, {150, 110, 20, 20}),   // beside them
                                          obj(4, {110, 40, 20, 20}),    // on them, higher up
                                          obj(5, {90, 125, 60, 140})};  // below, larger
    TrackerParams p;
    p.feet_below_share = 0.3, p.feet_top_share = 0.8, p.feet_x_share = 0, p.feet_min_aspect = 0;
    std::vector<int> remap;
    const auto kept = without_feet(objs, p, &remap);
    std::vector<int> ids;
    for (const auto& o : kept) ids.push_back(o.id);
    EXPECT_EQ(ids, (std::vector<int>{1, 3, 4, 5}));
    EXPECT_EQ(remap, (std::vector<int>{0, -1, 1, 2, 3}));
    p.feet_below_share = 0;
    EXPECT_EQ(without_feet(objs, p).size(), objs.size());
    p.feet_below_share = 0.3, p.feet_min_aspect = 3.0;  // the person is not that upright
    EXPECT_EQ(without_feet(objs, p).size(), objs.size());
}

TEST(EgoMotionChange, WithTheGyroAGroupOverTwoChangeBlobsIsCentredOnTheLarger) {
    // change_centre: two patches of about one size side by side, one group; the median of all its
    // corners lies at the inner edge of one of them (as far from either centre as it can be), the median
    // of the larger blob's corners near that patch's centre.
    const cv::Mat bg = anchored_flat_background();
    auto camera = [](int) { return cv::Matx33d::eye(); };
    const std::vector<Patch> patches{{texture({44, 56}, 72, 1.2), {40, 80}, {3, 0}},
                                     {texture({40, 56}, 73, 1.2), {108, 80}, {3, 0}}};
    auto off_centre = [&](bool centre) {  // mean |x - the nearer patch's centre x| over the frames
        TrackerParams p;
        p.change_dilate = 0;
        p.change_split = false;
        p.change_centre = centre;
        EgoMotionTracker tracker(p);
        std::vector<float> d;
        for (int i = 0; i < 18; ++i) {
            if (i > 0) tracker.set_rotation_prior(cv::Matx33d::eye());
            const auto r = tracker.process(render(bg, camera, patches, i));
            if (i < 6 || r.objects.size() != 1) continue;
            const float x = r.objects[0].centre.x;
            d.push_back(std::min(std::abs(x - patches[0].centre(i).x), std::abs(x - patches[1].centre(i).x)));
        }
        float mean = 0;
        for (float v : d) mean += v / static_cast<float>(d.size());
        return d.size() >= 8 ? mean : 1e9f;
    };
    const float without = off_centre(false), with = off_centre(true);
    EXPECT_GT(without, 14.0f) << "the inner edge";
    EXPECT_LT(with, 8.0f);
}

namespace {
/// Frames of a still camera over the anchored flat floor: a large finely textured patch moving 3 px per
/// frame (a mover: the change map lights up under it) and, ~100 px from it, a small smooth patch creeping
/// 1.2 px per frame (its residual is over the mover threshold, but a smooth texture shifted by about a
/// pixel correlates with itself over the map's cells: no change). Summed over the frames from the 8th:
/// {objects reported, of them centred on the small patch}.
std::pair<int, int> still_small_reports(const TrackerParams& p, int from = 8, float creep_px = 1.2f) {
    const cv::Mat bg = anchored_flat_background();
    auto camera = [](int) { return cv::Matx33d::eye(); };
    const std::vector<Patch> patches{{texture({56, 56}, 81, 1.2), {40, 40}, {3, 0}},
                                     {texture({24, 24}, 82, 2.0), {200, 150}, {creep_px, 0}}};
    EgoMotionTracker tracker(p);
    int reported = 0, on_small = 0;
    for (int i = 0; i < 20; ++i) {
        if (i > 0) tracker.set_rotation_prior(cv::Matx33d::eye());
        const auto r = tracker.process(render(bg, camera, patches, i));
        if (i < from) continue;
        const cv::Point2f tl = patches[1].origin + patches[1].velocity * static_cast<float>(i);
        const cv::Rect2f small(tl - cv::Point2f(4, 4), cv::Size2f(28, 28));
        reported += static_cast<int>(r.objects.size());
        for (const auto& o : r.objects) on_small += small.contains(o.centre);
    }
    return {reported, on_small};
}
}  // namespace

TEST(EgoMotionStill, WithTheGyroASmallGroupLongOnNoChangeIsNotReportedBesideAnother) {
    // still_small_max_features: the small group stays on no change frame after frame while the large
    // mover is reported apart from it, so it is not reported; off, it is.
    TrackerParams p;
    p.still_small_max_features = 0;
    const auto [without_all, without_small] = still_small_reports(p);
    p.still_small_max_features = 16;
    const auto [with_all, with_small] = still_small_reports(p);
    EXPECT_GE(without_small, 8) << "the creeping patch is a mover without the rule";
    EXPECT_EQ(with_small, 0);
    EXPECT_EQ(with_all - with_small, without_all - without_small) << "the large mover stays";
}

TEST(EgoMotionStill, WithTheGyroAYoungSmallGroupOnNoChangeOnTheNearFloorIsNotReportedInItsFirstFrames) {
    // still_small_young_age: the persistence rule above reports the small group until it has 5 small
    // detections of history; a track reported for at most 4 frames is dropped on this frame's flag, when
    // its centre lies on the floor nearer than still_small_young_max_depth_m (the patch: ~1.3 m).
    TrackerParams p;
    p.still_small_young_age = -1;
    p.still_slow_max_residual_px = 0;  // it drops this patch too (below)
    const auto [old_all, old_small] = still_small_reports(p, 0);
    p.still_small_young_age = 4, p.still_small_young_max_depth_m = 8;
    const auto [young_all, young_small] = still_small_reports(p, 0);
    p.still_small_young_max_depth_m = 1;  // the patch is beyond: the persistence rule only
    const auto [far_all, far_small] = still_small_reports(p, 0);
    EXPECT_GE(old_small, 2) << "reported in its first frames without the young rule";
    EXPECT_EQ(young_small, 0);
    EXPECT_EQ(far_small, old_small);
    EXPECT_EQ(young_all - young_small, old_all - old_small) << "the large mover stays";
}

TEST(EgoMotionCentre, WithTheGyroAGroupIsCentredOnItsUprightPartNotTheStripBesideItsFoot) {
    // upright_centre_band: an upright patch (a person) with a wide low strip beside its bottom, moving
    // with it (its shadow on the floor): one group, most of its corners on the strip, so the corners'
    // median lies beside the upright patch. Centred on the corners within the x range of those above
    // the group's lowest 30 %, it lies on the upright patch.
    const cv::Mat bg = anchored_flat_background();
    auto camera = [](int) { return cv::Matx33d::eye(); };
    const std::vector<Patch> patches{{texture({30, 90}, 91, 1.2), {40, 40}, {3, 0}},
                                     {texture({170, 22}, 92, 1.2), {70, 108}, {3, 0}}};
    auto on_upright = [&](double band) {  // {frames with one object, of them centred on the upright patch}
        TrackerParams p;
        p.upright_centre_band = band, p.upright_centre_margin_px = 3;
        p.band_centre_share = 0;  // the report-only band rule (session 18) also moves this centre
        EgoMotionTracker tracker(p);
        int one = 0, on = 0;
        for (int i = 0; i < 16; ++i) {
            if (i > 0) tracker.set_rotation_prior(cv::Matx33d::eye());
            const auto r = tracker.process(render(bg, camera, patches, i));
            if (i < 6 || r.objects.size() != 1) continue;
            const cv::Point2f tl = patches[0].origin + patches[0].velocity * static_cast<float>(i);
            ++one, on += cv::Rect2f(tl, cv::Size2f(patches[0].texture.size())).contains(r.objects[0].centre);
        }
        return std::pair<int, int>{one, on};
    };
    const auto [one_without, on_without] = on_upright(0);
    const auto [one_with, on_with] = on_upright(0.3);
    ASSERT_GE(one_without, 8);
    EXPECT_EQ(on_without, 0) << "the median lies on the strip";
    EXPECT_EQ(one_with, one_without);
    EXPECT_EQ(on_with, one_with);
}

TEST(EgoMotionStill,
     WithTheGyroAYoungSmallGroupWhoseCornersAllStayUnderAPixelAndAHalfIsNotReportedBesideAnother) {
    // still_slow_max_residual_px: the change rules off (no detection counts as on no change), the small
    // group creeping 1.0 px per frame is reported beside the large mover; with the rule at 1.5 px none of
    // its corners moves that much and it is not reported while young; at 0.8 px (under its motion) it is.
    TrackerParams p;
    p.still_small_max_change = 0, p.still_small_young_age = -1;
    p.still_slow_max_residual_px = 0;
    const auto [off_all, off_small] = still_small_reports(p, 0, 1.0f);
    p.still_slow_max_residual_px = 1.5, p.still_slow_max_age = 100;
    const auto [on_all, on_small] = still_small_reports(p, 0, 1.0f);
    p.still_slow_max_age = 8;  // older tracks are reported again
    const auto [aged_all, aged_small] = still_small_reports(p, 0, 1.0f);
    p.still_slow_max_residual_px = 0.8, p.still_slow_max_age = 100;
    const auto [low_all, low_small] = still_small_reports(p, 0, 1.0f);
    EXPECT_GE(off_small, 8) << "the creeping patch is a mover without the rule";
    EXPECT_EQ(on_small, 0);
    EXPECT_GT(aged_small, 0);
    EXPECT_LT(aged_small, off_small);
    EXPECT_EQ(low_small, off_small);
    EXPECT_EQ(on_all - on_small, off_all - off_small) << "the large mover stays";
}

TEST(EgoMotionBelow, WithTheGyroAFlatPartBelowALargerOneMovingWithItIsNotReported) {
    // below_part_max_dv_px: an upright patch (a person's body) and, 50 px below its bottom, a wide low
    // patch moving with it (the feet or the shadow, tracked as a part of its own: too far below for the
    // feet rule). With the rule the low part is not reported; the upright one is, as without. A low part
    // that moves the other way (another object) and an upright one below stay.
    const cv::Mat bg = anchored_flat_background();
    auto camera = [](int) { return cv::Matx33d::eye(); };
    const Patch body{texture({40, 80}, 95, 1.2), {60, 20}, {3, 0}};
    auto reports = [&](double max_dv, const Patch& low) {  // {frames with the body, with the low part}
        TrackerParams p;
        p.below_part_max_dv_px = max_dv, p.below_part_tol_px = 10, p.below_part_min_aspect = 1.0;
        EgoMotionTracker tracker(p);
        int on_body = 0, on_low = 0;
        for (int i = 0; i < 16; ++i) {
            if (i > 0) tracker.set_rotation_prior(cv::Matx33d::eye());
            const auto r = tracker.process(render(bg, camera, {body, low}, i));
            if (i < 6) continue;
            auto box = [&](const Patch& q) {
                return cv::Rect2f(q.origin + q.velocity * static_cast<float>(i),
                                  cv::Size2f(q.texture.size()));
            };
            bool b = false, l = false;
            for (const auto& o : r.objects)
                b = b || box(body).contains(o.centre), l = l || box(low).contains(o.centre);
            on_body += b, on_low += l;
        }
        return std::pair<int, int>{on_body, on_low};
    };
    const Patch feet{texture({70, 20}, 96, 1.2), {45, 150}, {3, 0}};
    const auto [body_off, feet_off] = reports(0, feet);
    const auto [body_on, feet_on] = reports(6, feet);
    ASSERT_GE(feet_off, 6) << "the low part is an object of its own without the rule";
    ASSERT_GE(body_off, 6);
    EXPECT_EQ(feet_on, 0);
    EXPECT_EQ(body_on, body_off);
    const Patch other{texture({70, 20}, 96, 1.2), {120, 150}, {-4, 0}};  // dv 7 px per frame
    EXPECT_GE(reports(0, other).second, 6);
    EXPECT_EQ(reports(6, other).second, reports(0, other).second);
    const Patch upright{texture({20, 40}, 96, 1.2), {70, 150}, {3, 0}};
    EXPECT_EQ(reports(6, upright).second, reports(0, upright).second);
    EXPECT_GE(reports(0, upright).second, 6);
}

TEST(EgoMotionCentre, WithTheGyroAMoverLeavingTheViewIsReportedInsideItsBox) {
    // centre_in_box: a patch leaves the view at the right edge, 8 px per frame. Its visible part shrinks to
    // the edge while the Kalman filter keeps its velocity: the filtered centre runs beyond its box and the
    // image. With the rule it stays inside the box; while the whole patch is seen the centres are the same.
    const cv::Mat bg = anchored_flat_background();
    auto camera = [](int) { return cv::Matx33d::eye(); };
    const std::vector<Patch> patch{{texture({50, 80}, 95, 1.2), {180, 60}, {8, 0}}};
    auto centres = [&](bool in_box, int& outside) {  // the centres while it is whole; outside its box
        TrackerParams p;
        p.centre_in_box = in_box;
        EgoMotionTracker tracker(p);
        std::vector<cv::Point2f> whole;
        outside = 0;
        for (int i = 0; i < 20; ++i) {
            if (i > 0) tracker.set_rotation_prior(cv::Matx33d::eye());
            const auto r = tracker.process(render(bg, camera, patch, i));
            for (const auto& o : r.objects) {
                if (patch[0].centre(i).x + 25 < 320) whole.push_back(o.centre);
                const cv::Rect2f box(o.bbox);
                outside += o.features > 0 && !box.contains(o.centre);
            }
        }
        return whole;
    };
    int outside_off = 0, outside_on = 0;
    const auto whole_off = centres(false, outside_off);
    const auto whole_on = centres(true, outside_on);
    EXPECT_GE(outside_off, 1) << "the filter runs beyond the box";
    EXPECT_EQ(outside_on, 0);
    ASSERT_GE(whole_off.size(), 6u);
    EXPECT_EQ(whole_on, whole_off);
}

TEST(EgoMotionBand, WithTheGyroAPersonsShadowReachingBesideIsReportedAtThePerson) {
    // band_centre_share: an upright patch (a near person) and, at its bottom, a wide flat patch reaching
    // out to its right (the shadow on the floor), moving together: one group whose centre falls over the
    // shadow, beside the person. With the rule the report moves to the corners above the lowest rows,
    // into the person; a flat patch under the person alone (no reach beside it) is reported as without.
    const cv::Mat bg = anchored_flat_background();
    auto camera = [](int) { return cv::Matx33d::eye(); };
    const Patch person{texture({30, 80}, 97, 1.2), {60, 30}, {3, 0}};
    auto reports = [&](double share, const Patch& low, std::vector<cv::Point2f>* centres = nullptr) {
        TrackerParams p;
        p.band_centre_share = share;
        EgoMotionTracker tracker(p);
        int on_person = 0;
        for (int i = 0; i < 16; ++i) {
            if (i > 0) tracker.set_rotation_prior(cv::Matx33d::eye());
            const auto r = tracker.process(render(bg, camera, {person, low}, i));
            if (i < 6) continue;
            const cv::Rect2f box(person.origin + person.velocity * static_cast<float>(i),
                                 cv::Size2f(person.texture.size()));
            bool in = !r.objects.empty();
            for (const auto& o : r.objects) {
                in = in && box.contains(o.centre);
                if (centres) centres->push_back(o.centre);
            }
            on_person += in;
        }
        return on_person;
    };
    const Patch shadow{texture({200, 24}, 98, 1.2), {60, 110}, {3, 0}};
    const int off = reports(0, shadow), on = reports(0.35, shadow);
    EXPECT_LE(off, 2) << "without the rule the centre lies beside the person";
    EXPECT_GE(on, 8);
    const Patch under{texture({30, 24}, 98, 1.2), {60, 110}, {3, 0}};  // the feet: no reach beside
    std::vector<cv::Point2f> under_off, under_on;
    reports(0, under, &under_off), reports(0.35, under, &under_on);
    ASSERT_GE(under_off.size(), 6u);
    EXPECT_EQ(under_on, under_off);
}

TEST(EgoMotionBand, WithTheGyroABallLowBesideAPersonIsNotMovedWithAFlatBandRequired) {
    // band_centre_min_aspect: a compact patch (a ball, 60 x 44 px) rolls low beside an upright one (a
    // person), in its group and wholly in the group's lowest half, the group's centre on it: the band rule
    // alone moves that centre onto the person (the ball is lost); with a flat band required (1.5) it stays.
    // A flat strip there (a shadow) is still moved.
    const cv::Mat bg = anchored_flat_background();
    auto camera = [](int) { return cv::Matx33d::eye(); };
    const Patch person{texture({30, 80}, 97, 1.2), {60, 30}, {3, 0}};
    auto centres = [&](double share, double aspect, const Patch& low) {
        TrackerParams p;
        p.band_centre_share = share, p.band_centre_min_aspect = aspect;
        EgoMotionTracker tracker(p);
        std::vector<cv::Point2f> out;
        for (int i = 0; i < 16; ++i) {
            if (i > 0) tracker.set_rotation_prior(cv::Matx33d::eye());
            const auto r = tracker.process(render(bg, camera, {person, low}, i));
            if (i < 6) continue;
            for (const auto& o : r.objects) out.push_back(o.centre - low.velocity * static_cast<float>(i));
        }
        return out;  // relative to the low patch's motion: its frame-0 box holds the centres on it
    };
    const Patch ball{texture({60, 44}, 99, 1.2), {90, 96}, {3, 0}};
    const cv::Rect2f ball_box(ball.origin, cv::Size2f(ball.texture.size()));
    auto on_ball = [&](const std::vector<cv::Point2f>& cs) {
        return std::count_if(cs.begin(), cs.end(),
                             [&](const cv::Point2f& c) { return ball_box.contains(c); });
    };
    const auto plain = centres(0, 0, ball), moved = centres(0.5, 0, ball), kept = centres(0.5, 1.5, ball);
    ASSERT_GE(on_ball(plain), 8) << "the group's centre lies on the ball";
    EXPECT_EQ(on_ball(moved), 0);
    EXPECT_EQ(kept, plain);
    const Patch shadow{texture({200, 24}, 98, 1.2), {60, 110}, {3, 0}};
    EXPECT_NE(centres(0.5, 1.5, shadow), centres(0, 0, shadow));
}

namespace {
// Frames (of 20) in which a 24 x 24 px patch moving 3 px / frame is reported, every group counting as
// small (min_object_features above any group's size): only small_persist_min_features can report it.
int small_persist_reports(const TrackerParams& base, cv::Point2f origin) {
    TrackerParams p = base;
    p.min_object_features = 500;
    const cv::Mat bg = anchored_flat_background();
    auto camera = [](int) { return cv::Matx33d::eye(); };
    const std::vector<Patch> patches{{texture({24, 24}, 83, 1.2), origin, {3, 0}}};
    EgoMotionTracker tracker(p);
    int on = 0;
    for (int i = 0; i < 20; ++i) {
        if (i > 0) tracker.set_rotation_prior(cv::Matx33d::eye());
        const auto r = tracker.process(render(bg, camera, patches, i));
        const cv::Point2f tl = patches[0].origin + patches[0].velocity * static_cast<float>(i);
        const cv::Rect2f box(tl - cv::Point2f(4, 4), cv::Size2f(32, 32));
        for (const auto& o : r.objects) on += box.contains(o.centre);
    }
    return on;
}
}  // namespace

TEST(EgoMotionStill, WithTheGyroASmallGroupThatPersistsWhereLastFramesWasIsReportedUnlessOnTheNearFloor) {
    // small_persist_min_features: a group under min_object_features is kept when last frame's small group
    // overlapped it; above the horizon (rows 40-64) it is reported, on the floor ~1.3 m away (rows
    // 150-174) it stays dropped while small_persist_min_depth_m is 8, and is reported without the depth
    // test.
    TrackerParams p;
    p.small_persist_min_features = 0;
    const int off_high = small_persist_reports(p, {40, 40});
    p.small_persist_min_features = 3, p.small_persist_min_depth_m = 8;
    const int on_high = small_persist_reports(p, {40, 40});
    const int on_floor = small_persist_reports(p, {40, 150});
    p.small_persist_min_depth_m = 0;
    const int on_floor_no_depth = small_persist_reports(p, {40, 150});
    EXPECT_EQ(off_high, 0) << "every group is small: nothing without the rule";
    EXPECT_GE(on_high, 8);
    EXPECT_EQ(on_floor, 0);
    EXPECT_GE(on_floor_no_depth, 8);
}

namespace {
// Frames (of 8, after the first 10) with an object reported on a textured patch moving 3 px / frame: 48 x
// 48 px for 10 frames (a reported track), then a 12 x 12 px patch of another texture moving on in its
// place (few corners, none the track's members: its groups fall under min_object_features, as a person's
// whose track the shadow or size tests ended). `elsewhere`: the objects reported off the small patch.
int blob_reports(const TrackerParams& base, int& elsewhere) {
    TrackerParams p = base;
    p.min_object_features = 8, p.small_persist_min_features = 0;
    const cv::Mat bg = anchored_flat_background();
    auto camera = [](int) { return cv::Matx33d::eye(); };
    const std::vector<Patch> big{{texture({48, 48}, 84, 1.2), {60, 40}, {3, 0}}};
    const std::vector<Patch> small{{texture({12, 12}, 85, 1.2), {60, 40}, {3, 0}}};
    EgoMotionTracker tracker(p);
    int on = 0;
    elsewhere = 0;
    for (int i = 0; i < 18; ++i) {
        if (i > 0) tracker.set_rotation_prior(cv::Matx33d::eye());
        const auto r = tracker.process(render(bg, camera, i < 10 ? big : small, i));
        if (i < 10) continue;
        const cv::Point2f tl = small[0].origin + small[0].velocity * static_cast<float>(i);
        const cv::Rect2f box(tl - cv::Point2f(4, 4), cv::Size2f(20, 20));
        bool any = false;
        for (const auto& o : r.objects)
            any = any || box.contains(o.centre), elsewhere += !box.contains(o.centre);
        on += any;
    }
    return on;
}
}  // namespace

TEST(EgoMotionChangeBlob, WithTheGyroAMoverWhoseGroupsFellUnderTheSizeLimitIsReportedOnItsChangeBlob) {
    // change_blob_frames: after the track coasts out (2 frames, off the small patch), the frames are
    // silent without the rule; with it, the change blob holding the small patch's movers beside the
    // coasting box is reported in the 2 frames after the last report, on the patch.
    TrackerParams p;
    p.change_blob_frames = 0;
    int elsewhere_off = 0, elsewhere_on = 0;
    const int off = blob_reports(p, elsewhere_off);
    p.change_blob_frames = 2;
    const int on = blob_reports(p, elsewhere_on);
    EXPECT_EQ(off, 0);
    EXPECT_GE(on, 2);
    EXPECT_EQ(elsewhere_on, elsewhere_off) << "the coasting reports only";
    p.change_blob_coasting = false;  // the coasting box is what the blob continues here
    EXPECT_EQ(blob_reports(p, elsewhere_on), 0);
}
