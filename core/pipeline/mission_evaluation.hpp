#pragma once
// `ers eval mission`: the whole pipeline in closed loop with the simulated robot, scored by what the robot
// ends up doing. Every other evaluation scores one stage on the frames of an open-loop walk; this one lets
// the pipeline's commands drive the robot (as the console does), so a late or wrong command shows as a robot
// that walked into the stairs instead of climbing them. Per run: the first command that is not `walk`, the
// true distance when it was given, whether the robot bumped into something, how far it rose, and the outcome
// against what the scene asks for (wall: avoid without a bump; stairs / slope: climb; open floor: keep
// walking).
//   MissionEvaluation e = evaluate_missions(MissionParams{});   std::cout << to_markdown(e);

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "common/json.hpp"
#include "common/result.hpp"

namespace ers::pipeline {

struct MissionParams {
    std::vector<std::string> scenarios{"wall-ahead", "stairs-ahead", "slope-ahead", "open-floor"};
    int seeds = 4;       // seeds first_seed .. first_seed + seeds - 1 per scenario
    int first_seed = 1;  // e.g. 9 with seeds 8: seeds 9-16
    int frames = 450;    // frames per run (30 fps: 15 s, enough to reach and pass an obstacle 1-2 m ahead)
    cv::Size size{320, 240};
    std::string camera = "walking";  // fixed or walking
    std::string models_dir;          // empty: the shipped bundle
    int recognize_every = 1;
    bool recognition = true;      // false: the recogniser is off (the robot is told of no obstacle)
    bool track_memory = true;     // false: PipelineParams::track_memory off (the verdict as before session 8)
    bool range_stop = true;       // false: DecisionParams::range_stop_m 0 (no stop for a near range reading)
    std::string fusion_switches;  // PipelineParams::fusion_switches ("slope_over_stairs=on", ...)
    std::string dump_jsonl;       // non-empty: one JSON line per frame (truth, verdict, command, robot state)
};

/// One closed-loop run.
struct MissionRun {
    std::string scenario;
    int seed = 0;
    std::string obstacle;  // the truth's class at frame 0: "wall", "stairs", "slope" or "none"
    std::string expected;  // what the scene asks for: "avoid", "climb_stairs", "climb_slope", "walk"
    std::string first_action = "walk";  // first avoid / climb command ("walk": none was given)
    int first_action_frame = -1;
    double first_action_truth_m = 0;     // true distance to the obstacle then (NaN: none in view)
    double first_action_estimate_m = 0;  // the distance the decision acted on (NaN: none)
    /// What the first climb command told the robot: "riser 0.04 m, tread 0.10 m, 3 steps", "12.0 deg", or
    /// "none" when it carried no geometry: a robot refuses such a climb (ers-robot-sim does), so it fails.
    std::string geometry;
    bool bumped = false;  // the robot was stopped by something in the way
    int bump_frame = -1;
    double bump_truth_m = 0;  // true distance at the bump (NaN: none in view)
    double rise_m = 0;        // how far the camera rose above its start (climbing), metres
    double height_m = 0;      // the obstacle's rise (stairs, slope; truth), metres
    int command_changes = 0;  // how often the command's action changed (flicker shows here)
    int stop_frames = 0;      // frames under a stop command (a mover in the path, real or not)
    int frames = 0;
    bool success = false;
    std::string outcome;  // one line: "climbed 0.10 m", "bumped at 0.09 m", "avoided", ...
};

struct MissionEvaluation {
    MissionParams params;
    std::vector<MissionRun> runs;
    double seconds = 0;  // wall-clock time of the whole evaluation
};

Result<MissionEvaluation> evaluate_missions(const MissionParams& params);

/// Markdown: one row per run, then the success count per scenario.
std::string to_markdown(const MissionEvaluation& e);
Json to_json(const MissionEvaluation& e);

}  // namespace ers::pipeline
