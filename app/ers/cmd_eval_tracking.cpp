// `ers eval tracking`: Table 1 of the paper reproduced and extended on simulated streams.
#include <fstream>
#include <iostream>

#include "command.hpp"
#include "options.hpp"
#include "pipeline/tracking_evaluation.hpp"

namespace {

std::vector<int> parse_int_list(const std::string& text, bool& ok) {
    std::vector<int> out;
    std::size_t pos = 0;
    ok = !text.empty();
    while (ok && pos <= text.size()) {
        const std::size_t comma = text.find(',', pos);
        const std::string item =
            text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
        char* end = nullptr;
        const long v = std::strtol(item.c_str(), &end, 10);
        if (item.empty() || *end != '\0' || v < 1 || v > 20000) ok = false;
        out.push_back(static_cast<int>(v));
        if (comma == std::string::npos) break;
        pos = comma + 1;
    }
    return out;
}

int run_eval_tracking(const std::vector<std::string>& args) {
    ers::cli::Options opts(
        "ers eval tracking",
        "Table 1 (paper 3.1) on simulated streams: per camera mount, feature count and method,\n"
        "ms/frame, the paper's accuracy, recall and mean centre error. Prints a markdown table.");
    auto& streams = opts.add_int("streams", 10, "streams per camera mount (paper: 10)");
    auto& frames = opts.add_int("frames", 100, "frames per stream (paper: 100)");
    auto& features = opts.add_string("features", "200,300,400", "comma-separated feature counts");
    auto& methods = opts.add_string("methods", "paper,egomotion", "comma-separated methods");
    auto& cameras = opts.add_string("cameras", "fixed,walking", "comma-separated mounts");
    auto& clusters = opts.add_int("clusters", 2, "K-means clusters for the paper method");
    auto& seed = opts.add_int("seed", 1, "stream i uses seed + i");
    auto& size = opts.add_string("size", "320x240", "frame size WxH");
    auto& csv = opts.add_string("csv", "", "also write the rows as CSV to FILE");
    auto& quick = opts.add_flag("quick", "a small run: 4 streams of 40 frames, 300 features only");
    auto& set = opts.add_string("set", "",
                                "tracker parameter overrides name=value[,name=value...] "
                                "(core/tracking/tracker.hpp TrackerParams)");
    auto& verbose = opts.add_flag("verbose", "print one line per stream and its scores per configuration");
    auto& dump =
        opts.add_string("dump", "", "write every wrongly scored frame as DIR/sNN_recipe_..._fNNN.png");
    auto& diag = opts.add_string("diag", "",
                                 "write one JSON line per scored frame to FILE (reported objects and what "
                                 "their features lie on, true objects; for the breakdown of errors)");
    auto& oracle = opts.add_flag("oracle-background",
                                 "diagnostics: egomotion's background model fitted to the true ego-motion "
                                 "(simulator depth and poses) of static pixels instead of the tracks");
    auto& gyro = opts.add_flag("gyro",
                               "egomotion: a rotation prior per frame from the simulated gyro as the robot "
                               "reports it (with its bias and noise; TrackerParams::gyro_weight); the "
                               "default since session 10, as the robot's pipeline has it");
    auto& no_gyro = opts.add_flag("no-gyro",
                                  "egomotion image-only, without the gyro prior (the paper method never has "
                                  "it; the table's gyro column says which a row used)");
    if (int rc = opts.parse(args); rc >= 0) return rc;

    ers::pipeline::TrackingEvalParams p;
    p.streams = streams;
    p.frames = frames;
    bool ok = true;
    p.features = parse_int_list(features, ok);
    if (!ok) {
        std::cerr << "ers eval tracking: --features: expected numbers like 200,300,400, got '" << features
                  << "'\n";
        return 2;
    }
    p.methods.clear();
    for (std::size_t pos = 0; pos <= methods.size();) {
        const std::size_t comma = methods.find(',', pos);
        auto m = ers::tracking::method_from_string(methods.substr(pos, comma - pos));
        if (!m) {
            std::cerr << "ers eval tracking: --methods: " << m.error().message << "\n";
            return 2;
        }
        p.methods.push_back(*m);
        if (comma == std::string::npos) break;
        pos = comma + 1;
    }
    p.mounts.clear();
    for (std::size_t pos = 0; pos <= cameras.size();) {
        const std::size_t comma = cameras.find(',', pos);
        const std::string c = cameras.substr(pos, comma - pos);
        if (c == "fixed") {
            p.mounts.push_back(ers::sim::MountKind::Fixed);
        } else if (c == "walking") {
            p.mounts.push_back(ers::sim::MountKind::Walking);
        } else {
            std::cerr << "ers eval tracking: --cameras: unknown mount '" << c << "' (fixed, walking)\n";
            return 2;
        }
        if (comma == std::string::npos) break;
        pos = comma + 1;
    }
    if (!ers::cli::parse_size(size, p.size.width, p.size.height) || p.size.width < 32 || p.size.height < 32) {
        std::cerr << "ers eval tracking: --size: expected WxH, got '" << size << "'\n";
        return 2;
    }
    if (quick) {
        if (!opts.given("streams")) p.streams = 4;
        if (!opts.given("frames")) p.frames = 40;
        if (!opts.given("features")) p.features = {300};
    }
    if (seed < 0) {
        std::cerr << "ers eval tracking: --seed: must be >= 0\n";
        return 2;
    }
    p.seed = static_cast<std::uint64_t>(seed);
    p.dump_dir = dump;
    p.diag_file = diag;
    p.oracle_background = oracle;
    if (gyro && no_gyro) {
        std::cerr << "ers eval tracking: --gyro and --no-gyro exclude each other\n";
        return 2;
    }
    p.gyro = !no_gyro;
    p.tracker.clusters = clusters;
    if (auto st = ers::tracking::set_params(p.tracker, set); !st) {
        std::cerr << "ers eval tracking: --set: " << st.error().what() << "\n";
        return 2;
    }
    if (auto v = ers::tracking::validate(p.tracker); !v) {
        std::cerr << "ers eval tracking: --" << v.error().where << ": " << v.error().message << "\n";
        return 2;
    }
    ers::pipeline::keep_freed_memory();  // timing without the allocator's page faults (both methods alike)
    auto rows = ers::pipeline::evaluate_tracking(p, verbose ? &std::cerr : nullptr);
    if (!rows) {
        std::cerr << "ers eval tracking: --" << rows.error().what() << "\n";
        return 2;
    }
    std::cout << "Table 1 on simulated streams: " << p.streams << " streams x " << p.frames
              << " frames per mount, " << p.size.width << "x" << p.size.height << ", one core, seed "
              << p.seed << "\n"
              << ers::pipeline::tracking_markdown(*rows);
    if (!csv.empty()) {
        std::ofstream out(csv);
        out << ers::pipeline::tracking_csv(*rows);
        if (!out) {
            std::cerr << "ers eval tracking: cannot write " << csv << "\n";
            return 2;
        }
        std::cerr << "ers eval tracking: wrote " << csv << "\n";
    }
    return 0;
}

}  // namespace

ERS_COMMAND(eval_tracking, "eval tracking", "Table 1: tracking accuracy and time on simulated streams",
            run_eval_tracking);
