// `ers run INPUT [--frames N] [--jsonl FILE|-]`: the whole pipeline headless (issue 5), one JSON line per
// frame: tracking objects, recognition, the fused verdict with its geometry, and the walking command.
#include <fstream>
#include <iostream>
#include <memory>

#include "command.hpp"
#include "options.hpp"
#include "pipeline/pipeline.hpp"

namespace {

int run_run(const std::vector<std::string>& args) {
    ers::cli::Options opts(
        "ers run",
        "Run the whole pipeline (tracking, recognition, fusion, decision) headless on INPUT: a "
        "video, an image sequence (frames/%06d.png), cam:N, or "
        "sim:SCENARIO[,seed=S,camera=fixed|walking,size=WxH].");
    auto& input =
        opts.add_positional("INPUT", "video file, image-sequence pattern, cam:N or sim:SCENARIO[,...]");
    auto& frames = opts.add_int("frames", 0, "stop after N frames (0: until the input ends; sim: 300)");
    auto& jsonl = opts.add_string("jsonl", "-", "write one JSON object per frame to FILE ('-' = stdout)");
    auto& method = opts.add_string("method", "egomotion", "tracker method: paper or egomotion");
    auto& features = opts.add_int("features", 300, "features the tracker follows");
    auto& clusters = opts.add_int("clusters", 2, "K-means clusters (paper method)");
    auto& models =
        opts.add_string("models", "", "obstacle model bundle directory (default: the shipped one)");
    auto& every = opts.add_int("recognize-every", 1, "run the recogniser on every k-th frame");
    auto& no_tracking = opts.add_flag("no-tracking", "switch the tracker off");
    auto& no_recognition = opts.add_flag("no-recognition", "switch the recogniser off (no models needed)");
    auto& no_gate = opts.add_flag("no-recognition-gate",
                                  "do not drop detections whose base is beyond the bundle's gate distance");
    if (int rc = opts.parse(args); rc >= 0) return rc;

    ers::pipeline::PipelineParams params;
    auto m = ers::tracking::method_from_string(method);
    if (!m) {
        std::cerr << "ers run: " << m.error().what() << "\n";
        return 2;
    }
    params.tracker_method = *m;
    params.tracker.features = features;
    params.tracker.clusters = clusters;
    params.models_dir = models;
    params.recognize_every = every;
    params.tracking_enabled = !no_tracking;
    params.recognition_enabled = !no_recognition;
    params.require_models = !no_recognition;
    params.recognition_gate = !no_gate;
    if (every < 1) {
        std::cerr << "ers run: --recognize-every must be >= 1\n";
        return 2;
    }
    if (frames < 0) {
        std::cerr << "ers run: --frames must be >= 0\n";
        return 2;
    }
    params.max_frames = frames;
    const bool sim = input.rfind("sim:", 0) == 0;
    if (sim && frames == 0 && input.find("frames=") == std::string::npos) params.max_frames = 300;

    auto pipeline = ers::pipeline::Pipeline::open(input, params);
    if (!pipeline) {
        std::cerr << "ers run: " << pipeline.error().what() << "\n";
        return 2;
    }
    ers::cli::JsonlOutput output;
    if (!output.open(jsonl, "ers run")) return 2;
    std::ostream* out = output.stream() ? output.stream() : &std::cout;
    int n = 0;
    while (auto r = (*pipeline)->step()) {
        *out << ers::pipeline::to_json(*r).dump(6) << "\n";
        ++n;
    }
    out->flush();
    if (n == 0) {
        std::cerr << "ers run: " << input << ": no frame could be read\n";
        return 2;
    }
    if (jsonl != "-") std::cerr << "ers run: " << n << " frames -> " << jsonl << "\n";
    return 0;
}

}  // namespace

ERS_COMMAND(run, "run", "the whole pipeline headless: tracking, recognition, fusion, walking command",
            run_run);
