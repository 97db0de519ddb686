// The Table 1 harness and both trackers on the simulated robot: scoring rules on hand-made truth, accuracy
// floors on a fixed-seed stream (regression guards, not the benchmark: `ers eval tracking` prints that),
// ids through an occlusion in a simulated scene, and `ers track` on a missing file.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "pipeline/gyro_window.hpp"
#include "pipeline/tracking_evaluation.hpp"
#include "sim/robot.hpp"

using namespace ers;
using namespace ers::pipeline;

namespace {

tracking::TrackResult reported(std::vector<cv::Point2f> centres) {
    tracking::TrackResult r;
    for (std::size_t i = 0; i < centres.size(); ++i)
        r.objects.push_back({static_cast<int>(i + 1), centres[i], cv::Rect(), 5, {}, 0});
    return r;
}

sim::FrameTruth truth_with(std::vector<std::array<int, 4>> boxes) {
    sim::FrameTruth t;
    t.t = 1.0;
    int id = 1;
    for (auto b : boxes) {
        sim::ObjectTruth o;
        o.id = id++;
        o.bbox = b;
        o.x = b[0] + b[2] / 2.0;
        o.y = b[1] + b[3] / 2.0;
        o.visible_fraction = 1.0;
        t.objects.push_back(o);
    }
    return t;
}

std::vector<sim::Mover> walking_movers(int n) {
    std::vector<sim::Mover> movers;
    for (int i = 1; i <= n; ++i) {
        sim::Mover m;
        m.id = i;
        m.path = {{2.0, 1.5}, {2.0, -1.5}};
        movers.push_back(m);
    }
    return movers;
}

}  // namespace

TEST(TrackingScoring, PaperAccuracyRule) {
    TrackingEvalParams p;
    TrackingScore s;
    const auto movers = walking_movers(2);
    auto t = truth_with({{100, 50, 40, 80}});
    score_frame(reported({{120, 90}}), t, movers, 30, p, s);            // inside: correct
    score_frame(reported({{120, 90}, {10, 10}}), t, movers, 30, p, s);  // one outside: wrong
    score_frame(reported({}), t, movers, 30, p, s);                     // nothing: wrong
    score_frame(reported({}), truth_with({}), movers, 30, p, s);        // empty and silent: correct
    score_frame(reported({{5, 5}}), truth_with({}), movers, 30, p, s);  // empty but reported: wrong
    EXPECT_EQ(s.frames, 5);
    EXPECT_EQ(s.correct, 2);
    EXPECT_EQ(s.mover_frames, 3);
    EXPECT_EQ(s.true_movers, 3);
    EXPECT_EQ(s.recalled, 2);
    EXPECT_NEAR(s.mean_centre_error(), 0.0, 1e-9);  // (120, 90) is the box's centre
    // A mover too small to count is not scored either way.
    TrackingScore small;
    score_frame(reported({}), truth_with({{10, 10, 5, 5}}), movers, 30, p, small);
    EXPECT_EQ(small.frames, 0);
}

TEST(TrackingStreams, TenRecipesWithTheirMovers) {
    int with_movers = 0, several = 0;
    for (int i = 0; i < 10; ++i) {
        auto s = tracking_stream(i, sim::MountKind::Walking, 5);
        ASSERT_TRUE(s.ok()) << s.error().what();
        with_movers += s->scenario.scene.movers.empty() ? 0 : 1;
        several += s->scenario.scene.movers.size() >= 3 ? 1 : 0;
        EXPECT_EQ(s->scenario.camera, sim::MountKind::Walking);
    }
    EXPECT_EQ(with_movers, 8);
    EXPECT_GE(several, 1);
    auto fixed = tracking_stream(1, sim::MountKind::Fixed, 5);
    EXPECT_FALSE(fixed->scenario.walking);
}

// Accuracy floors on one fixed-seed stream per method, set well below what each does today (measured with
// this stream: see docs/tracking.md), so a regression that breaks a method fails here.
TEST(TrackingEvaluation, AccuracyFloorOnAFixedSeedStream) {
    TrackingEvalParams p;
    p.streams = 2;  // an empty stream and one person crossing near
    p.frames = 40;
    p.features = {300};
    p.mounts = {sim::MountKind::Fixed};
    auto rows = evaluate_tracking(p);
    ASSERT_TRUE(rows.ok()) << rows.error().what();
    ASSERT_EQ(rows->size(), 2u);
    for (const auto& r : *rows) {
        SCOPED_TRACE(tracking::to_string(r.method));
        EXPECT_GT(r.score.frames, 50);
        EXPECT_GE(r.score.empty_accuracy(), 80.0);
        EXPECT_GE(r.score.accuracy(), 60.0);
        EXPECT_GE(r.score.recall(), 25.0);
    }
}

// The gyro prior (TrackingEvalParams::gyro, `ers eval tracking`'s default since session 10) reaches the
// egomotion rows only, and the markdown table and the CSV say which rows had it (the CSV's old columns
// first, as before).
TEST(TrackingEvaluation, GyroRowsAreMarkedInTheTableAndTheCsv) {
    TrackingEvalParams p;
    p.streams = 2;
    p.frames = 12;
    p.features = {300};
    p.mounts = {sim::MountKind::Walking};
    p.gyro = true;
    auto rows = evaluate_tracking(p);
    ASSERT_TRUE(rows.ok()) << rows.error().what();
    ASSERT_EQ(rows->size(), 2u);
    for (const auto& r : *rows) EXPECT_EQ(r.gyro, r.method == tracking::Method::EgoMotion);
    const std::string csv = tracking_csv(*rows);
    EXPECT_EQ(csv.substr(0, csv.find('\n')),
              "method,camera,features,ms_per_frame,accuracy,recall,centre_error_px,accuracy_mover_frames,"
              "accuracy_empty_frames,frames,mover_frames,correct,true_movers,recalled,false_alarm_frames,"
              "missed_frames,gyro");
    auto line_of = [&](const std::string& method) {
        const std::size_t a = csv.find("\n" + method + ",walking,300,");
        return a == std::string::npos ? std::string() : csv.substr(a + 1, csv.find('\n', a + 1) - a - 1);
    };
    EXPECT_EQ(line_of("paper").substr(line_of("paper").size() - 2), ",0");
    EXPECT_EQ(line_of("egomotion").substr(line_of("egomotion").size() - 2), ",1");
    const std::string md = tracking_markdown(*rows);
    EXPECT_NE(md.find("| frames | gyro |"), std::string::npos);
    EXPECT_NE(md.find(" | yes |"), std::string::npos);
    EXPECT_NE(md.find(" | no |"), std::string::npos);
    p.gyro = false;
    auto plain = evaluate_tracking(p);
    ASSERT_TRUE(plain.ok());
    for (const auto& r : *plain) EXPECT_FALSE(r.gyro);
}

// Failed from session 2 to 9 (a person split into parts whose ids alternated: 54 id changes in 90 frames
// with session 4's defaults, 12 at session 9's); passes since session 10's id handover and held parts
// (TrackerParams::id_handover, hold_parts; docs/tracking.md "Session 10: ids").
TEST(EgoMotionInSimulation, IdStaysStableThroughAShortOcclusion) {
    // A person walks behind a pillar in front of a fixed camera: the id before and after must match when the
    // gap is short. Built by hand so the gap is known: the pillar is narrow.
    auto stream = tracking_stream(6, sim::MountKind::Fixed, 3);
    ASSERT_TRUE(stream.ok());
    sim::Scenario s = stream->scenario;
    ASSERT_FALSE(s.scene.boxes.empty());
    s.scene.boxes.back().size_m.y() = 0.08;  // a thin pole: hidden for a few frames only
    s.scene.light.shadows = false;
    sim::SimulatedRobot robot(s, {320, 240}, 3);
    auto tracker = tracking::make_tracker(tracking::Method::EgoMotion);
    std::vector<int> ids;
    int hidden_frames = 0;
    for (int i = 0; i < 90; ++i) {
        auto f = robot.next_frame();
        auto r = tracker->process(f.image);
        bool hidden = !f.truth.objects.empty() && f.truth.objects[0].visible_fraction < 0.5;
        hidden_frames += hidden;
        for (const auto& o : r.objects)
            if (!f.truth.objects.empty()) {
                const auto& b = f.truth.objects[0].bbox;
                if (o.centre.x >= b[0] && o.centre.x < b[0] + b[2] && o.centre.y >= b[1] &&
                    o.centre.y < b[1] + b[3])
                    if (ids.empty() || ids.back() != o.id) ids.push_back(o.id);
            }
    }
    ASSERT_FALSE(ids.empty()) << "the person was never tracked";
    // One id for the person over the stream, allowing one re-acquisition.
    EXPECT_LE(ids.size(), 2u);
}

TEST(EgoMotionInSimulation, FlowLabelsNameTheObjectTheyBelongTo) {
    // Every flow vector marked as an object's names a reported object that has features this frame (the
    // console colours it by that index), also after objects were dropped from the list (coasting ones, a
    // person's feet tracked apart): a drop must not shift the labels of the objects after it. Walking
    // camera with the gyro prior, as the pipeline runs it, over streams with several movers and occlusions.
    int labelled = 0;
    for (int index : {3, 5, 7, 8}) {
        auto stream = tracking_stream(index, sim::MountKind::Walking, 21);
        ASSERT_TRUE(stream.ok()) << stream.error().what();
        sim::SimulatedRobot robot(stream->scenario, {320, 240}, 21);
        auto tracker = tracking::make_tracker(tracking::Method::EgoMotion);
        GyroWindow gyro;
        for (int i = 0; i < 100; ++i) {
            auto f = robot.next_frame();
            gyro.add(robot.telemetry_until(f.t));
            if (auto prior = gyro.rotation_to(f.t)) tracker->set_rotation_prior(*prior);
            const auto r = tracker->process(f.image);
            for (const auto& v : r.flow) {
                if (!v.object) continue;
                ++labelled;
                ASSERT_GE(v.cluster, 0) << "stream " << index << " frame " << i;
                ASSERT_LT(v.cluster, static_cast<int>(r.objects.size()))
                    << "stream " << index << " frame " << i;
                EXPECT_GT(r.objects[static_cast<std::size_t>(v.cluster)].features, 0)
                    << "stream " << index << " frame " << i << ": a vector labelled with a coasting object";
            }
        }
    }
    EXPECT_GT(labelled, 1000);
}

TEST(ErsTrack, MissingFileFailsWithStatus2NamingIt) {
    const std::string cmd =
        std::string(ERS_TEST_BINARY_DIR "/bin/ers") + " track /nonexistent/dir/walk-42.avi --jsonl - 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    ASSERT_NE(p, nullptr);
    std::string out;
    char buf[512];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    const int status = pclose(p);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 2);
    EXPECT_NE(out.find("/nonexistent/dir/walk-42.avi"), std::string::npos) << out;
}

TEST(ErsTrack, WritesOneJsonLinePerFrameFromARealVideo) {
    const std::string dir = ERS_TEST_BINARY_DIR "/test-scratch/ers-track";
    std::system(("mkdir -p " + dir).c_str());
    // Render a short simulated walk to a real MJPG video first, then track that file.
    const std::string ers = ERS_TEST_BINARY_DIR "/bin/ers";
    const std::string sim_cmd = ers + " track sim:people-crossing,seed=2,frames=12 --annotate " + dir +
                                "/walk.avi --method egomotion > /dev/null 2>&1";
    ASSERT_EQ(std::system(sim_cmd.c_str()), 0);
    FILE* p = popen((ers + " track " + dir + "/walk.avi --method paper --jsonl - 2>/dev/null").c_str(), "r");
    ASSERT_NE(p, nullptr);
    int lines = 0;
    char buf[8192];
    std::string first;
    while (std::fgets(buf, sizeof buf, p)) {
        if (lines == 0) first = buf;
        ++lines;
    }
    EXPECT_EQ(WEXITSTATUS(pclose(p)), 0);
    EXPECT_EQ(lines, 12);
    EXPECT_EQ(first.rfind("{\"frame\":0,", 0), 0u) << first;
    EXPECT_NE(first.find("\"objects\":[]"), std::string::npos) << first;
}
