// `ers eval recognition`: the paper's Table 2 on held-out simulated streams (window 25/30 x PCA components
// 25/50 x SVM kernel linear/poly/RBF): per-class accuracy and milliseconds per frame, markdown and CSV.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cmd_eval_recognition_breakdown.hpp"
#include "command.hpp"
#include "options.hpp"
#include "pipeline/recognition_evaluation.hpp"

namespace {

using namespace ers;

int run_eval_recognition(const std::vector<std::string>& args) {
    cli::Options opts(
        "ers eval recognition",
        "Table 2: trains every configuration (window 25/30, 25/50 PCA components, linear/poly/RBF "
        "SVM) on simulated frames, then scores them on held-out simulated streams of walls, slopes "
        "and stairs (seeds never used in training).");
    auto& quick =
        opts.add_flag("quick", "a small run: 60 training frames per class, 2 streams of 90 frames per class");
    auto& per_class = opts.add_int("per-class", 200, "training frames per obstacle class (simulated)");
    auto& streams = opts.add_int("streams", 10, "held-out streams per category (the paper: 10)");
    auto& frames = opts.add_int("frames", 300, "frames per stream (the paper: 10 s at 30 fps = 300)");
    auto& seed = opts.add_int("seed", 1, "seed of the training data and of the held-out streams");
    auto& work = opts.add_string("work", "", "directory for the trained bundles (default: a temporary one)");
    auto& csv = opts.add_string("csv", "", "also write the table as CSV to this file");
    auto& markdown = opts.add_string("markdown", "", "also write the markdown table to this file");
    auto& threads = opts.add_int("threads", 0, "worker threads (0: all cores)");
    auto& models = opts.add_string(
        "models", "", "score only this bundle (no training; e.g. the shipped resources/models/obstacles)");
    auto& none_streams = opts.add_int("none-streams", -1,
                                      "held-out obstacle-free streams (open-floor / people-crossing) for the "
                                      "none column (-1: as --streams)");
    auto& oracle =
        opts.add_flag("oracle-roi",
                      "also classify the TRUE ROI of every obstacle frame (the classifier's share of "
                      "the errors, apart from the cascade's)");
    auto& breakdown = opts.add_flag(
        "breakdown",
        "with --models: instead of Table 2, per stream the frames right and the cause of each loss (no box, "
        "verifier rejected every box, box off the truth, classifier wrong on a good box, false alarm)");
    auto& frames_jsonl = opts.add_string(
        "frames-jsonl", "", "with --breakdown: one JSON line per frame with every detection and its margins");
    auto& dump = opts.add_string("dump", "",
                                 "with --breakdown: write every 10th lost frame of each cause and stream "
                                 "(boxes drawn) into this existing directory");
    auto& classify_scale = opts.add_double(
        "classify-scale", -1,
        "with --breakdown: classify each detection grown by this factor about its centre (overrides manifest "
        "detection \"classify_scale\"; -1: the bundle's)");
    auto& classify_votes = opts.add_int(
        "classify-votes", -1,
        "with --breakdown: the class is the majority of the box and N (<= 8) shifted / scaled copies of it "
        "(overrides manifest detection \"classify_votes\"; -1: the bundle's)");
    auto& verifier_votes = opts.add_int(
        "verifier-votes", -1,
        "with --breakdown: the verifier's margin is the mean over the box and N (<= 8) shifted / scaled "
        "copies (overrides manifest detection \"verifier_votes\"; -1: the bundle's)");
    auto& looks = opts.add_flag(
        "looks",
        "with --breakdown: also a table of each stream's look (obstacle size / angle, materials, "
        "light, distance and ROI size over the stream)");
    auto& probe_verifier = opts.add_flag(
        "probe-verifier",
        "with --breakdown --frames-jsonl: each box's verifier margins under other boxes and widen factors "
        "(\"probe\", for offline replays; slow)");
    auto& outline_records = opts.add_flag("outline-records",
                                          "with --breakdown --frames-jsonl: also the outline cue with "
                                          "bridged columns and the consensus fit and "
                                          "stage 2 on the re-centred square (\"jag_bridge\", "
                                          "\"jag_consensus\", \"recentred\"; session 23, slower)");
    auto& stream =
        opts.add_string("stream", "",
                        "with --breakdown: only this stream, SCENARIO:SEED (e.g. stairs-ahead:3, the "
                        "run `ers eval mission` makes with that seed; session 24)");
    if (int rc = opts.parse(args); rc >= 0) return rc;
    if (quick) {
        if (!opts.given("per-class")) per_class = 60;
        if (!opts.given("streams")) streams = 2;
        if (!opts.given("frames")) frames = 90;
    }
    if (per_class < 4 || streams < 1 || frames < 1) {
        std::cerr << "ers eval recognition: --per-class >= 4, --streams >= 1 and --frames >= 1\n";
        return 2;
    }
    if (breakdown) {
        if (models.empty()) {
            std::cerr << "ers eval recognition: --breakdown needs --models DIR\n";
            return 2;
        }
        cli::BreakdownParams bp;
        bp.models = models;
        bp.streams = streams;
        bp.none_streams = none_streams >= 0 ? none_streams : streams;
        bp.frames = frames;
        bp.seed = static_cast<std::uint64_t>(seed);
        bp.threads = threads > 0 ? threads : 1;
        bp.frames_jsonl = frames_jsonl;
        bp.dump_dir = dump;
        bp.classify_scale = classify_scale;
        bp.verifier_votes = static_cast<int>(verifier_votes);
        bp.classify_votes = static_cast<int>(classify_votes);
        bp.looks = looks;
        bp.probe_verifier = probe_verifier;
        bp.outline_records = outline_records;
        bp.stream = stream;
        return cli::run_recognition_breakdown(bp);
    }
    namespace fs = std::filesystem;
    const std::string dir =
        work.empty() ? (fs::temp_directory_path() / ("ers-eval-recognition-" + std::to_string(seed))).string()
                     : work;
    const auto t0 = std::chrono::steady_clock::now();
    auto log = [](const std::string& s) { std::cerr << s << "\n"; };

    pipeline::SimulatedFramesParams sp;
    sp.per_class = per_class;
    sp.seed = static_cast<std::uint64_t>(seed);
    sp.threads = threads;
    pipeline::RecognitionEvalParams ep;
    if (models.empty()) {
        ep.training_frames = pipeline::simulated_training_frames(sp);
        log("eval recognition: " + std::to_string(ep.training_frames.size()) + " training frames");
    }
    ep.bundle_dir = models;
    ep.oracle_roi = oracle;
    ep.none_streams = none_streams >= 0 ? none_streams : streams;
    ep.streams_per_class = streams;
    ep.frames_per_stream = frames;
    ep.seed = static_cast<std::uint64_t>(seed);
    ep.work_dir = dir;
    ep.threads = threads;
    ep.training.seed = static_cast<std::uint64_t>(seed);
    ep.training.threads = threads;
    if (quick) ep.training.cascade.max_stages = 8;
    auto rows = pipeline::run_recognition_evaluation(ep, log);
    if (!rows) {
        std::cerr << "ers eval recognition: " << rows.error().what() << "\n";
        return 1;
    }
    std::string md = pipeline::table2_markdown(*rows);
    {
        std::ostringstream extra;
        extra << "\nObstacle frames without any detection:";
        for (const auto& r : *rows)
            extra << " w" << r.window << "-pc" << r.components << "-" << recognition::to_string(r.kernel)
                  << " " << r.missed << ";";
        extra << "\n";
        if (oracle) {
            extra << "\nClassifier alone on the TRUE ROIs (context squares; --oracle-roi):\n\n";
            std::vector<pipeline::RecognitionEvalRow> o = *rows;
            for (auto& r : o) r.accuracy = r.oracle;
            extra << pipeline::table2_markdown(o);
        }
        for (const auto& r : *rows) {
            extra << "\nConfusion w" << r.window << "-pc" << r.components << "-"
                  << recognition::to_string(r.kernel)
                  << " (truth -> predicted): " << r.accuracy.to_json().dump() << "\n";
            if (oracle) extra << "  oracle ROIs: " << r.oracle.to_json().dump() << "\n";
        }
        md += extra.str();
    }
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << md << "\n(" << streams << " streams x " << frames << " frames per category, " << per_class
              << " training frames per class, seed " << seed << ", " << secs << " s; bundles in " << dir
              << ")\n";
    if (!csv.empty()) {
        std::ofstream f(csv);
        f << pipeline::table2_csv(*rows);
        if (!f) {
            std::cerr << "ers eval recognition: cannot write " << csv << "\n";
            return 2;
        }
    }
    if (!markdown.empty()) {
        std::ofstream f(markdown);
        f << md;
        if (!f) {
            std::cerr << "ers eval recognition: cannot write " << markdown << "\n";
            return 2;
        }
    }
    return 0;
}

}  // namespace

ERS_COMMAND(eval_recognition, "eval recognition",
            "Table 2: obstacle recognition accuracy and time on simulated streams", run_eval_recognition);
