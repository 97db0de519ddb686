// `ers eval fusion`: distance, stair and slope errors of the fusion stage against the simulator's truth.
#include <fstream>
#include <iostream>
#include <sstream>

#include "command.hpp"
#include "fusion/obstacle_fusion.hpp"
#include "options.hpp"
#include "pipeline/fusion_evaluation.hpp"

namespace {

int run_eval_fusion(const std::vector<std::string>& args) {
    ers::cli::Options opts(
        "ers eval fusion",
        "Score distance fusion and obstacle geometry against the simulator's ground truth at "
        "0.3-2 m: median and 90th percentile error per quantity, per source and fused.");
    auto& seeds = opts.add_int("seeds", 4, "seeds per scenario (first-seed .. first-seed+N-1)");
    auto& first_seed = opts.add_int("first-seed", 1, "first seed (e.g. --first-seed 9 --seeds 8: 9-16)");
    auto& per_seed = opts.add_flag("per-seed", "also print one row per scenario and seed");
    auto& frames = opts.add_int("frames", 300, "frames per run (30 fps)");
    auto& size_text = opts.add_string("size", "320x240", "frame size WxH");
    auto& camera = opts.add_string("camera", "walking", "camera mount: fixed or walking");
    auto& scenarios = opts.add_string("scenarios", "wall-ahead,stairs-ahead,slope-ahead",
                                      "comma-separated scenarios (names or files)");
    auto& use_recognizer = opts.add_flag("recognizer", "use the real recogniser instead of the truth's ROI");
    auto& models = opts.add_string("models", "", "with --recognizer: model bundle directory");
    auto& csv = opts.add_string("csv", "", "also write the table as CSV to FILE");
    auto& dump = opts.add_string("dump", "", "also write one JSON line per scored frame to FILE");
    auto& no_odometry = opts.add_flag(
        "no-odometry", "fusion does not know the robot's stride (no step-counter closing speed)");
    auto& by_distance = opts.add_flag(
        "by-distance", "also print the stairs' signed / absolute errors per 0.25 m of true distance");
    auto& truth_pose = opts.add_flag(
        "truth-pose", "diagnostics: give fusion the simulator's true camera pose instead of the telemetry's");
    auto& switches = opts.add_string(
        "fusion-switch", "",
        std::string("fusion switches NAME=on|off[,...]: ") + ers::fusion::fusion_switch_names());
    auto& json = opts.add_flag("json", "print JSON instead of the markdown table");
    auto& quick = opts.add_flag("quick", "1 seed x 200 frames per scenario");
    if (int rc = opts.parse(args); rc >= 0) return rc;

    ers::pipeline::FusionEvaluationParams p;
    if (!ers::cli::parse_size(size_text, p.size.width, p.size.height) || p.size.width < 16 ||
        p.size.height < 16) {
        std::cerr << "ers eval fusion: --size wants WxH, got '" << size_text << "'\n";
        return 2;
    }
    if (camera != "fixed" && camera != "walking") {
        std::cerr << "ers eval fusion: --camera must be fixed or walking\n";
        return 2;
    }
    if (seeds < 1 || frames < 1) {
        std::cerr << "ers eval fusion: --seeds and --frames must be >= 1\n";
        return 2;
    }
    p.camera = camera;
    p.seeds = quick ? 1 : seeds;
    p.first_seed = first_seed;
    p.odometry = !no_odometry;
    p.by_distance = by_distance;
    p.truth_pose = truth_pose;
    p.frames = quick ? 200 : frames;
    p.use_recognizer = use_recognizer;
    p.models_dir = models;
    p.dump_jsonl = dump;
    if (std::string bad; !ers::fusion::set_fusion_switches(p.fusion, switches, &bad)) {
        std::cerr << "ers eval fusion: --fusion-switch: unknown '" << bad << "'\n";
        return 2;
    }
    p.scenarios.clear();
    std::stringstream ss(scenarios);
    for (std::string s; std::getline(ss, s, ',');)
        if (!s.empty()) p.scenarios.push_back(s);
    auto e = ers::pipeline::evaluate_fusion(p);
    if (!e) {
        std::cerr << "ers eval fusion: " << e.error().what() << "\n";
        return 2;
    }
    if (json)
        std::cout << ers::pipeline::to_json(*e).dump(6) << "\n";
    else
        std::cout << ers::pipeline::to_markdown(*e, per_seed);
    if (!csv.empty()) {
        std::ofstream f(csv);
        if (!f) {
            std::cerr << "ers eval fusion: " << csv << ": cannot write\n";
            return 2;
        }
        f << ers::pipeline::to_csv(*e);
    }
    return 0;
}

}  // namespace

ERS_COMMAND(eval_fusion, "eval fusion",
            "distance / stair / slope errors of fusion against the simulator's truth", run_eval_fusion);
