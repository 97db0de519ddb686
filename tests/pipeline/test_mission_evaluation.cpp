// The closed-loop mission check: the pipeline's commands drive the simulated robot, and the run is judged by
// what the robot did. A blind robot (no recogniser, no range stop) must be seen walking into the wall; with
// the range stop its sensors alone turn it away; open floor is a success that the robot walks on.
#include <gtest/gtest.h>

#include "pipeline/mission_evaluation.hpp"

using namespace ers::pipeline;

TEST(MissionEvaluation, ABlindRobotIsSeenToBumpIntoTheWall) {
    MissionParams p;
    p.scenarios = {"wall-ahead"};
    p.first_seed = 2;  // the wall 1.75 m ahead: reached within 500 frames
    p.seeds = 1;
    p.frames = 500;
    p.recognition = false;
    p.range_stop = false;
    auto e = evaluate_missions(p);
    ASSERT_TRUE(e.ok()) << e.error().what();
    ASSERT_EQ(e->runs.size(), 1u);
    const MissionRun& r = e->runs[0];
    EXPECT_EQ(r.obstacle, "wall");
    EXPECT_EQ(r.expected, "avoid");
    EXPECT_TRUE(r.bumped);
    EXPECT_FALSE(r.success);
    EXPECT_LT(r.bump_truth_m, 0.2);
    EXPECT_EQ(r.outcome.rfind("bumped", 0), 0u) << r.outcome;
    EXPECT_NE(to_markdown(*e).find("FAIL: bumped"), std::string::npos);

    // The same blind robot with the range stop: the sensors stop it short of the wall, and it turns away.
    p.range_stop = true;
    e = evaluate_missions(p);
    ASSERT_TRUE(e.ok()) << e.error().what();
    const MissionRun& s = e->runs[0];
    EXPECT_FALSE(s.bumped) << s.outcome;
    EXPECT_TRUE(s.first_action == "avoid_left" || s.first_action == "avoid_right") << s.first_action;
}

TEST(MissionEvaluation, OpenFloorIsWalkedOn) {
    MissionParams p;
    p.scenarios = {"open-floor"};
    p.seeds = 1;
    p.frames = 60;
    p.recognition = false;
    auto e = evaluate_missions(p);
    ASSERT_TRUE(e.ok()) << e.error().what();
    ASSERT_EQ(e->runs.size(), 1u);
    EXPECT_EQ(e->runs[0].frames, 60);
    EXPECT_FALSE(e->runs[0].bumped);
    EXPECT_TRUE(e->runs[0].success) << e->runs[0].outcome;
    EXPECT_EQ(to_json(*e)["runs"][0]["outcome"].as_string(), "walked on");
}

TEST(MissionEvaluation, AnUnknownScenarioIsAnError) {
    MissionParams p;
    p.scenarios = {"no-such-scenario"};
    p.seeds = 1;
    EXPECT_FALSE(evaluate_missions(p).ok());
}

// The whole chain on one fixed seed: the recogniser sees the flight, fusion puts it within the act distance
// in time, the decision sends climb_stairs with its geometry, and the robot goes up instead of bumping.
TEST(MissionEvaluation, TheRobotClimbsTheStairsOfAFixedSeed) {
    MissionParams p;
    p.scenarios = {"stairs-ahead"};
    p.seeds = 1;
    p.frames = 330;  // seed 1: the flight 1.2 m ahead, reached after about 9 s
    auto e = evaluate_missions(p);
    ASSERT_TRUE(e.ok()) << e.error().what();
    ASSERT_EQ(e->runs.size(), 1u);
    const MissionRun& r = e->runs[0];
    EXPECT_EQ(r.first_action, "climb_stairs");
    EXPECT_GE(r.first_action_truth_m, 0.3);
    EXPECT_NE(r.geometry, "none");
    EXPECT_FALSE(r.bumped) << r.outcome;
    EXPECT_TRUE(r.success) << r.outcome;
}
