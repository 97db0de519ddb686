// The headless pipeline: the same frames and telemetry as `ers simulate`, run-time switches, overrides, the
// worker thread with its latest-wins hand-off, and clean errors on bad input.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "pipeline/latest_slot.hpp"
#include "pipeline/pipeline.hpp"
#include "sim/robot.hpp"
#include "sim/scenario.hpp"

using namespace ers;
using namespace ers::pipeline;

namespace {
PipelineParams no_models() {
    PipelineParams p;
    p.recognition_enabled = false;  // the tests must not depend on the shipped bundle
    p.require_models = false;
    return p;
}
}  // namespace

TEST(LatestSlot, LatestWinsAndCountsDropped) {
    LatestSlot<int> slot;
    EXPECT_FALSE(slot.take().has_value());
    slot.put(1);
    slot.put(2);
    slot.put(3);
    EXPECT_EQ(slot.dropped(), 2u);
    EXPECT_EQ(slot.take(), 3);
    EXPECT_FALSE(slot.take().has_value());
    slot.put(4);
    EXPECT_EQ(slot.wait_take(std::chrono::milliseconds(10)), 4);
    EXPECT_EQ(slot.dropped(), 2u);
}

TEST(LatestSlot, ConcurrentProducerAndConsumerLoseNothingButDrops) {
    LatestSlot<int> slot;
    std::atomic<int> taken{0};
    std::thread consumer([&] {
        for (;;) {
            auto v = slot.wait_take(std::chrono::milliseconds(50));
            if (v) ++taken;
            if (slot.closed() && !v) break;
        }
    });
    for (int i = 0; i < 2000; ++i) slot.put(i);
    slot.close();
    consumer.join();
    EXPECT_EQ(taken + static_cast<int>(slot.dropped()), 2000);
}

TEST(Pipeline, BadInputIsAnErrorNamingIt) {
    auto p = Pipeline::open("/nonexistent/video.avi", no_models());
    ASSERT_FALSE(p);
    EXPECT_NE(p.error().what().find("/nonexistent/video.avi"), std::string::npos);
    auto q = Pipeline::open("sim:no-such-scenario", no_models());
    EXPECT_FALSE(q);
}

TEST(Pipeline, MissingModelsFailOnlyWhenRequired) {
    PipelineParams p = no_models();
    p.recognition_enabled = true;
    p.require_models = true;
    p.models_dir = "/nonexistent/bundle";
    EXPECT_FALSE(Pipeline::open("sim:open-floor,seed=1", p));
    p.require_models = false;
    auto ok = Pipeline::open("sim:open-floor,seed=1", p);
    ASSERT_TRUE(ok);
    EXPECT_FALSE((*ok)->recognition_available());
    EXPECT_FALSE((*ok)->recognition_error().empty());
}

TEST(Pipeline, SimFramesAndTelemetryAreThoseOfTheSimulatedRobot) {
    auto p = Pipeline::open("sim:wall-ahead,seed=4,camera=walking", no_models());
    ASSERT_TRUE(p) << p.error().what();
    auto scenario = sim::load_scenario("wall-ahead", 4);
    ASSERT_TRUE(scenario);
    scenario->camera = sim::MountKind::Walking;
    sim::SimulatedRobot robot(*scenario, {320, 240}, 4);
    for (int i = 0; i < 8; ++i) {
        auto r = (*p)->step();
        ASSERT_TRUE(r);
        const auto f = robot.next_frame();
        const auto tm = robot.telemetry_until(f.t);
        EXPECT_EQ(r->frame, i);
        EXPECT_DOUBLE_EQ(r->t, f.t);
        ASSERT_EQ(r->image.size(), f.image.size());
        EXPECT_EQ(cv::norm(r->image, f.image, cv::NORM_INF), 0.0) << "frame " << i;
        ASSERT_TRUE(r->truth);
        EXPECT_EQ(r->truth->obstacle.cls, f.truth.obstacle.cls);
        if (!tm.empty()) {
            ASSERT_TRUE(r->has_telemetry);
            EXPECT_DOUBLE_EQ(r->telemetry.t, tm.back().t);
            EXPECT_EQ(std::isnan(r->telemetry.ultrasonic_m), std::isnan(tm.back().ultrasonic_m));
            if (!std::isnan(tm.back().ultrasonic_m)) {
                EXPECT_DOUBLE_EQ(r->telemetry.ultrasonic_m, tm.back().ultrasonic_m);
            }
        }
    }
}

TEST(Pipeline, MaxFramesEndsTheStream) {
    PipelineParams params = no_models();
    params.max_frames = 3;
    auto p = Pipeline::open("sim:open-floor,seed=2", params);
    ASSERT_TRUE(p);
    int n = 0;
    while ((*p)->step()) ++n;
    EXPECT_EQ(n, 3);
    EXPECT_TRUE((*p)->finished());
}

TEST(Pipeline, TrackingSwitchesAtRunTime) {
    auto p = Pipeline::open("sim:people-crossing,seed=1", no_models());
    ASSERT_TRUE(p);
    auto a = (*p)->step();
    ASSERT_TRUE(a);
    EXPECT_TRUE(a->tracking_ran);
    (*p)->set_tracking_enabled(false);
    auto b = (*p)->step();
    ASSERT_TRUE(b);
    EXPECT_FALSE(b->tracking_ran);
    EXPECT_TRUE(b->tracking.flow.empty());
    EXPECT_EQ(b->ms.track_ms, 0.0);
    (*p)->set_tracking_enabled(true);
    auto c = (*p)->step();
    ASSERT_TRUE(c);
    EXPECT_TRUE(c->tracking_ran);
    EXPECT_GE(c->ms.total_ms, c->ms.track_ms);
}

TEST(Pipeline, EmergencyStopOverridesTheCommand) {
    auto p = Pipeline::open("sim:open-floor,seed=1", no_models());
    ASSERT_TRUE(p);
    auto a = (*p)->step();
    ASSERT_TRUE(a);
    EXPECT_EQ(a->command.action, fusion::Action::Walk);
    (*p)->emergency_stop(true);
    auto b = (*p)->step();
    ASSERT_TRUE(b);
    EXPECT_EQ(b->command.action, fusion::Action::Stop);
    EXPECT_EQ(b->command.reason, "emergency stop");
    (*p)->emergency_stop(false);
    fusion::OperatorOverride o;
    o.manual = true;
    o.manual_action = fusion::Action::AvoidRight;
    (*p)->set_override(o);
    auto c = (*p)->step();
    ASSERT_TRUE(c);
    EXPECT_EQ(c->command.action, fusion::Action::AvoidRight);
    EXPECT_TRUE(c->command.manual);
}

TEST(Pipeline, WorkerHandsOverLatestResultsAndCountsDrops) {
    PipelineParams params = no_models();
    params.max_frames = 20;
    params.tracking_enabled = false;
    auto p = Pipeline::open("sim:open-floor,seed=3", params);
    ASSERT_TRUE(p);
    std::atomic<int> seen{0};
    (*p)->start([&](const FrameResult&) { ++seen; });
    // Nobody takes results while it runs: all but the last are overwritten (dropped).
    while ((*p)->running()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    (*p)->stop();
    EXPECT_EQ(seen, 20);
    EXPECT_EQ((*p)->frames_processed(), 20u);
    EXPECT_EQ((*p)->dropped_frames(), 19u);
    auto last = (*p)->take_latest();
    ASSERT_TRUE(last);
    EXPECT_EQ(last->frame, 19);
    EXPECT_TRUE((*p)->finished());
}

TEST(Pipeline, ExternalTelemetryReplacesTheSimulatedRobots) {
    auto p = Pipeline::open("sim:wall-ahead,seed=1", no_models());
    ASSERT_TRUE(p);
    Telemetry t;
    t.t = 123.0;
    t.ultrasonic_m = 0.7;
    (*p)->push_telemetry(t);
    auto r = (*p)->step();
    ASSERT_TRUE(r);
    EXPECT_TRUE(r->has_telemetry);
    EXPECT_DOUBLE_EQ(r->telemetry.t, 123.0);
}

TEST(Pipeline, JsonLineHasTheDocumentedKeys) {
    auto p = Pipeline::open("sim:stairs-ahead,seed=2", no_models());
    ASSERT_TRUE(p);
    auto r = (*p)->step();
    ASSERT_TRUE(r);
    const Json j = to_json(*r);
    for (const char* k : {"frame", "ms", "objects", "verdict", "command"}) EXPECT_TRUE(j.contains(k)) << k;
    for (const char* k : {"track", "recognize", "fuse", "total"}) EXPECT_TRUE(j.at("ms").contains(k)) << k;
    for (const char* k :
         {"class", "distance_m", "distance_sd_m", "riser_m", "tread_m", "steps", "slope_deg", "height_m"})
        EXPECT_TRUE(j.at("verdict").contains(k)) << k;
    EXPECT_TRUE(j.at("command").contains("action"));
    auto parsed = Json::parse(j.dump());
    EXPECT_TRUE(parsed);
}

namespace {
/// Per frame: how many flow vectors the tracker put on moving objects (what the prior changes first).
std::vector<int> object_vectors(PipelineParams params, int frames, bool foreign_clock) {
    params.max_frames = frames;
    auto p = Pipeline::open("sim:people-crossing,seed=3,camera=walking", params);
    EXPECT_TRUE(p);
    std::vector<int> out;
    if (!p) return out;
    for (int i = 0; i < frames; ++i) {
        if (foreign_clock) {  // a robot whose clock is not the camera's
            Telemetry t;
            t.t = 1000.0 + i / 30.0;
            t.gyro_rad_s[2] = 0.5;
            (*p)->push_telemetry(t);
        }
        auto r = (*p)->step();
        if (!r) break;
        int n = 0;
        for (const auto& v : r->tracking.flow) n += v.object ? 1 : 0;
        out.push_back(n);
    }
    return out;
}
}  // namespace

TEST(Pipeline, TheGyroReachesTheTrackerOnlyWhenItsSamplesCoverTheFrame) {
    PipelineParams with = no_models(), without = no_models();
    with.gyro_prior = true;
    without.gyro_prior = false;
    const auto a = object_vectors(with, 60, false), b = object_vectors(without, 60, false);
    ASSERT_EQ(a.size(), 60u);
    EXPECT_NE(a, b) << "the simulated robot's gyro changed nothing";
    // Samples on another clock never cover a frame's interval: no prior rather than a wrong one.
    EXPECT_EQ(object_vectors(with, 40, true), object_vectors(without, 40, true));
}
