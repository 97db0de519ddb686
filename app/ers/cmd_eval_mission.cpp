// `ers eval mission`: the whole pipeline in closed loop with the simulated robot, scored by the outcome.
#include <fstream>
#include <iostream>
#include <sstream>

#include "command.hpp"
#include "fusion/obstacle_fusion.hpp"
#include "options.hpp"
#include "pipeline/mission_evaluation.hpp"

namespace {

int run_eval_mission(const std::vector<std::string>& args) {
    ers::cli::Options opts("ers eval mission",
                           "Let the pipeline's commands drive the simulated robot towards walls, stairs and "
                           "slopes and score what the robot did: avoided, climbed, or bumped into it.");
    auto& scenarios = opts.add_string("scenarios", "wall-ahead,stairs-ahead,slope-ahead,open-floor",
                                      "comma-separated scenarios (names or files)");
    auto& seeds = opts.add_int("seeds", 4, "seeds per scenario (first-seed .. first-seed+N-1)");
    auto& first_seed = opts.add_int("first-seed", 1, "first seed");
    auto& frames = opts.add_int("frames", 450, "frames per run (30 fps)");
    auto& size_text = opts.add_string("size", "320x240", "frame size WxH");
    auto& camera = opts.add_string("camera", "walking", "camera mount: fixed or walking");
    auto& models =
        opts.add_string("models", "", "obstacle model bundle directory (default: the shipped one)");
    auto& every = opts.add_int("recognize-every", 1, "run the recogniser on every k-th frame");
    auto& no_recognition = opts.add_flag("no-recognition", "switch the recogniser off (a blind baseline)");
    auto& no_memory = opts.add_flag(
        "no-track-memory", "the verdict follows the recogniser frame by frame, a lost obstacle is forgotten");
    auto& no_range_stop = opts.add_flag(
        "no-range-stop",
        "no stop for an ultrasonic / infrared reading under 0.25 m (DecisionParams::range_stop_m)");
    auto& dump = opts.add_string("dump", "", "also write one JSON line per frame to FILE");
    auto& switches = opts.add_string(
        "fusion-switch", "",
        std::string("fusion switches NAME=on|off[,...]: ") + ers::fusion::fusion_switch_names());
    auto& json = opts.add_flag("json", "print JSON instead of the markdown table");
    if (int rc = opts.parse(args); rc >= 0) return rc;

    ers::pipeline::MissionParams p;
    if (!ers::cli::parse_size(size_text, p.size.width, p.size.height) || p.size.width < 16 ||
        p.size.height < 16) {
        std::cerr << "ers eval mission: --size wants WxH, got '" << size_text << "'\n";
        return 2;
    }
    if (camera != "fixed" && camera != "walking") {
        std::cerr << "ers eval mission: --camera must be fixed or walking\n";
        return 2;
    }
    if (seeds < 1 || frames < 1 || every < 1) {
        std::cerr << "ers eval mission: --seeds, --frames and --recognize-every must be >= 1\n";
        return 2;
    }
    p.camera = camera;
    p.seeds = seeds;
    p.first_seed = first_seed;
    p.frames = frames;
    p.models_dir = models;
    p.recognize_every = every;
    p.dump_jsonl = dump;
    p.recognition = !no_recognition;
    p.track_memory = !no_memory;
    p.range_stop = !no_range_stop;
    p.fusion_switches = switches;
    p.scenarios.clear();
    std::stringstream ss(scenarios);
    for (std::string s; std::getline(ss, s, ',');)
        if (!s.empty()) p.scenarios.push_back(s);
    auto e = ers::pipeline::evaluate_missions(p);
    if (!e) {
        std::cerr << "ers eval mission: " << e.error().what() << "\n";
        return 2;
    }
    if (json)
        std::cout << ers::pipeline::to_json(*e).dump(6) << "\n";
    else
        std::cout << ers::pipeline::to_markdown(*e);
    return 0;
}

}  // namespace

ERS_COMMAND(eval_mission, "eval mission",
            "closed loop: the pipeline drives the simulated robot; avoided / climbed / bumped per run",
            run_eval_mission);
