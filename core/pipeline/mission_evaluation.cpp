#include "pipeline/mission_evaluation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "pipeline/pipeline.hpp"
#include "sim/robot.hpp"

namespace ers::pipeline {

namespace {

std::string expected_for(ObstacleClass c) {
    switch (c) {
        case ObstacleClass::Wall:
            return "avoid";
        case ObstacleClass::Stairs:
            return "climb_stairs";
        case ObstacleClass::Slope:
            return "climb_slope";
        default:
            return "walk";
    }
}

bool matches(const std::string& expected, const std::string& action) {
    if (expected == "avoid") return action == "avoid_left" || action == "avoid_right";
    return expected == action;
}

std::string fmt(const char* f, double v) {
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return b;
}

// The climb's parameters as the robot receives them; empty for other commands, "none" for a climb without.
std::string geometry_of(const fusion::Command& c) {
    char b[96];
    if (c.action == fusion::Action::ClimbStairs) {
        if (!(c.riser_m > 0) || !(c.tread_m > 0) || c.steps <= 0) return "none";
        std::snprintf(b, sizeof b, "riser %.3f m, tread %.3f m, %d steps", c.riser_m, c.tread_m, c.steps);
        return b;
    }
    if (c.action == fusion::Action::ClimbSlope) {
        if (!(c.slope_deg > 0)) return "none";
        std::snprintf(b, sizeof b, "%.1f deg", c.slope_deg);
        return b;
    }
    return "";
}

// What the run came to, against what the scene asks for. A robot told nothing at an obstacle walks into it
// and the simulator stops it there (a bump), so "no bump" is the core of every rule; climbing also needs the
// camera to have risen, i.e. the robot really went up.
void judge(MissionRun& r) {
    const bool right_first = matches(r.expected, r.first_action);
    if (r.bumped) {
        r.success = false;
        r.outcome = "bumped" + (std::isfinite(r.bump_truth_m) ? fmt(" at %.2f m", r.bump_truth_m) : "") +
                    " (first manoeuvre " + r.first_action + ")";
        return;
    }
    // A command nearer than this is too late for a real robot to change its gait, though the simulated one
    // (which climbs as soon as it is told) may still make it.
    constexpr double kLate_m = 0.25;
    const bool late = std::isfinite(r.first_action_truth_m) && r.first_action_truth_m < kLate_m;
    if (r.expected == "climb_stairs" || r.expected == "climb_slope") {
        // Onto it: up by half its rise or by 3 cm (a long ramp is not walked to its top within the run).
        const bool rose = r.rise_m >= std::min(0.5 * r.height_m, 0.03);
        const bool no_geometry = r.geometry == "none";
        r.success = right_first && rose && !late && !no_geometry;
        r.outcome =
            (rose ? "climbed " : "rose only ") + fmt("%.2f", r.rise_m) + fmt(" of %.2f m", r.height_m);
        if (!right_first) r.outcome += " (first manoeuvre " + r.first_action + ")";
        if (late) r.outcome += fmt(" (command late, at %.2f m)", r.first_action_truth_m);
        if (no_geometry) r.outcome += " (the climb carried no geometry: a robot refuses it)";
        return;
    }
    if (r.expected == "avoid") {
        r.success = right_first && !late;
        r.outcome =
            right_first ? "avoided (" + r.first_action + ")" : "no bump, first manoeuvre " + r.first_action;
        if (late) r.outcome += fmt(" (command late, at %.2f m)", r.first_action_truth_m);
        return;
    }
    r.success = r.first_action == "walk" && r.stop_frames == 0;
    r.outcome = r.first_action != "walk" ? "needless " + r.first_action
                : r.stop_frames > 0      ? "stopped for " + std::to_string(r.stop_frames) + " frames"
                                         : "walked on";
}

}  // namespace

Result<MissionEvaluation> evaluate_missions(const MissionParams& params) {
    const auto start = std::chrono::steady_clock::now();
    MissionEvaluation e;
    e.params = params;
    std::ofstream dump;
    if (!params.dump_jsonl.empty()) {
        dump.open(params.dump_jsonl);
        if (!dump) return Error{"cannot write", params.dump_jsonl};
    }
    for (const auto& scenario : params.scenarios) {
        for (int seed = params.first_seed; seed < params.first_seed + params.seeds; ++seed) {
            std::ostringstream spec;
            spec << "sim:" << scenario << ",seed=" << seed << ",camera=" << params.camera
                 << ",size=" << params.size.width << "x" << params.size.height;
            PipelineParams pp;
            pp.models_dir = params.models_dir;
            pp.recognize_every = std::max(1, params.recognize_every);
            pp.drive_simulated_robot = true;
            pp.recognition_enabled = params.recognition;
            pp.track_memory = params.track_memory;
            pp.fusion_switches = params.fusion_switches;
            if (!params.range_stop) pp.decision.range_stop_m = 0;
            pp.require_models = params.recognition;
            pp.max_frames = params.frames;
            auto opened = Pipeline::open(spec.str(), pp);
            if (!opened) return opened.error();
            Pipeline& p = **opened;
            sim::SimulatedRobot& robot = p.sim_source()->robot();
            MissionRun run;
            run.scenario = scenario;
            run.seed = seed;
            run.first_action_truth_m = run.first_action_estimate_m = run.bump_truth_m = fusion::kNaN;
            double z0 = fusion::kNaN;
            std::string last_action;
            std::uint32_t bumps_before = robot.bumps();
            while (auto r = p.step()) {
                const sim::FrameTruth& t = *r->truth;
                if (run.frames == 0) {
                    run.obstacle = to_string(t.obstacle.cls);
                    run.expected = expected_for(t.obstacle.cls);
                    run.height_m = std::isfinite(t.obstacle.height_m) ? t.obstacle.height_m : 0.0;
                    z0 = t.camera.position.z();
                }
                ++run.frames;
                const std::string action = fusion::to_string(r->command.action);
                if (!last_action.empty() && action != last_action) ++run.command_changes;
                last_action = action;
                run.stop_frames += action == "stop";
                if (run.first_action == "walk" && action != "walk" && action != "stop") {
                    run.first_action = action;
                    run.first_action_frame = r->frame;
                    run.first_action_truth_m = t.obstacle.distance_m;
                    run.first_action_estimate_m = r->command.distance_m;
                    run.geometry = geometry_of(r->command);
                }
                // The camera's own height follows the gait's bob (a few cm); the climb is what stays.
                run.rise_m = std::max(run.rise_m, t.camera.position.z() - z0 - 0.02);
                // Counted, not only read off bumped(): the decision's answer to the robot's blocked report
                // clears that within the frame.
                const bool bumped = robot.bumped() || robot.bumps() > bumps_before;
                bumps_before = robot.bumps();
                if (bumped && !run.bumped) {
                    run.bumped = true;
                    run.bump_frame = r->frame;
                    run.bump_truth_m = t.obstacle.distance_m;
                }
                if (dump) {
                    Json j = Json::object();
                    j["scenario"] = scenario;
                    j["seed"] = seed;
                    j["frame"] = r->frame;
                    j["truth_class"] = to_string(t.obstacle.cls);
                    j["truth_m"] = Json::number_or_null(t.obstacle.distance_m);
                    j["class"] = to_string(r->verdict.cls);
                    j["recognised"] = to_string(r->recognition.cls);
                    j["distance_m"] = Json::number_or_null(r->verdict.distance.distance_m);
                    j["action"] = action;
                    // The verdict's geometry, as the decision saw it (null: not measured this frame).
                    const fusion::ObstacleGeometry& g = r->verdict.geometry;
                    j["riser_m"] = Json::number_or_null(g.riser_m);
                    j["tread_m"] = Json::number_or_null(g.tread_m);
                    j["steps"] = g.steps;
                    j["slope_deg"] = Json::number_or_null(g.slope_deg);
                    j["reason"] = r->command.reason;
                    j["slope_fit_deg"] = r->slope_fit.ok ? Json(r->slope_fit.angle_deg) : Json();
                    j["slope_fit_rms_m"] = Json::number_or_null(r->slope_fit.height_rms_m);
                    j["flight_fits"] = r->flight.fits;
                    j["flight_riser"] = Json::number_or_null(r->flight.riser_m);
                    j["flight_riser_agree"] = r->flight.riser_agree;
                    j["flight_steps"] = r->flight.steps;
                    j["flight_steps_agree"] = r->flight.steps_agree;
                    j["flight_step_fits"] = r->flight.step_fits;
                    j["flight_inner_edge"] = Json::number_or_null(r->flight.inner_edge);
                    j["flight_at_model_end"] = r->flight.steps_at_model_end;
                    j["slope_over_stairs"] = r->slope_over_stairs;
                    j["stairs_over_slope"] = r->stairs_over_slope;
                    Json movers = Json::array();
                    for (const auto& o : r->tracking.objects)
                        movers.push_back(Json::array({o.bbox.x, o.bbox.y, o.bbox.width, o.bbox.height}));
                    j["movers"] = movers;
                    j["x"] = t.camera.position.x();
                    j["y"] = t.camera.position.y();
                    j["z"] = t.camera.position.z();
                    j["bumped"] = bumped;
                    dump << j.dump(6) << "\n";
                }
            }
            judge(run);
            e.runs.push_back(run);
        }
    }
    e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return e;
}

std::string to_markdown(const MissionEvaluation& e) {
    std::ostringstream o;
    auto m = [](double v) { return std::isfinite(v) ? fmt("%.2f", v) : std::string("-"); };
    o << "Closed-loop missions: the pipeline's commands drive the simulated robot (" << e.params.camera
      << " camera, " << e.params.size.width << "x" << e.params.size.height << ", " << e.params.frames
      << " frames per run)\n\n";
    o << "| scenario | seed | obstacle | expected | first manoeuvre | at frame | true m | fused m | geometry "
         "sent | bumped | "
         "rise m "
         "| command changes | stop frames | outcome "
         "|\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    std::map<std::string, std::pair<int, int>> per;
    for (const auto& r : e.runs) {
        o << "| " << r.scenario << " | " << r.seed << " | " << r.obstacle << " | " << r.expected << " | "
          << r.first_action << " | "
          << (r.first_action_frame >= 0 ? std::to_string(r.first_action_frame) : "-") << " | "
          << m(r.first_action_truth_m) << " | " << m(r.first_action_estimate_m) << " | "
          << (r.geometry.empty() ? "-" : r.geometry) << " | "
          << (r.bumped ? "yes, frame " + std::to_string(r.bump_frame) : "no") << " | " << m(r.rise_m) << " | "
          << r.command_changes << " | " << r.stop_frames << " | " << (r.success ? "**ok**: " : "FAIL: ")
          << r.outcome << " |\n";
        auto& c = per[r.scenario];
        c.first += r.success;
        c.second += 1;
    }
    o << "\n| scenario | succeeded |\n|---|---|\n";
    int ok = 0, all = 0;
    for (const auto& [s, c] : per) {
        o << "| " << s << " | " << c.first << " / " << c.second << " |\n";
        ok += c.first;
        all += c.second;
    }
    o << "| all | " << ok << " / " << all << " |\n\n" << fmt("%.1f s\n", e.seconds);
    return o.str();
}

Json to_json(const MissionEvaluation& e) {
    Json runs = Json::array();
    for (const auto& r : e.runs) {
        Json j = Json::object();
        j["scenario"] = r.scenario;
        j["seed"] = r.seed;
        j["obstacle"] = r.obstacle;
        j["expected"] = r.expected;
        j["first_action"] = r.first_action;
        j["first_action_frame"] = r.first_action_frame;
        j["first_action_truth_m"] = Json::number_or_null(r.first_action_truth_m);
        j["first_action_estimate_m"] = Json::number_or_null(r.first_action_estimate_m);
        j["geometry"] = r.geometry;
        j["bumped"] = r.bumped;
        j["bump_frame"] = r.bump_frame;
        j["bump_truth_m"] = Json::number_or_null(r.bump_truth_m);
        j["rise_m"] = r.rise_m;
        j["height_m"] = r.height_m;
        j["command_changes"] = r.command_changes;
        j["stop_frames"] = r.stop_frames;
        j["frames"] = r.frames;
        j["success"] = r.success;
        j["outcome"] = r.outcome;
        runs.push_back(j);
    }
    Json o = Json::object();
    o["runs"] = runs;
    o["seconds"] = e.seconds;
    return o;
}

}  // namespace ers::pipeline
