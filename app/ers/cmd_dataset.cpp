// `ers dataset`: training material for the obstacle recogniser (paper 3.2.1), drawn from the simulator.
#include <chrono>
#include <iomanip>
#include <iostream>

#include "command.hpp"
#include "options.hpp"
#include "sim/dataset.hpp"

namespace {
int run_dataset(const std::vector<std::string>& args) {
    ers::cli::Options opts(
        "ers dataset",
        "Write window crops of walls, slopes and stairs (positives) and of floor and clutter\n"
        "(negatives), the full frames with their ROI boxes, and DIR/labels.jsonl.");
    auto& out = opts.add_string("out", "", "output directory", /*required=*/true);
    auto& per_class = opts.add_int("per-class", 500, "positives per obstacle class (the paper: 500)");
    auto& negatives =
        opts.add_int("negatives", 0, "negative crops in all (0: twice --per-class, the paper's 1000)");
    auto& seed = opts.add_int("seed", 1, "randomises every frame");
    auto& window = opts.add_int("window", 25, "crop side in pixels: 25 or 30 (the paper's window sizes)");
    auto& size_text = opts.add_string("size", "320x240", "full frame size WxH");
    auto& threads = opts.add_int("threads", 0, "worker threads (0: all cores)");
    if (int rc = opts.parse(args); rc >= 0) return rc;
    int w = 0, h = 0;
    if (!ers::cli::parse_size(size_text, w, h) || w < 64 || h < 64 || w > 4096 || h > 4096) {
        std::cerr << "ers dataset: --size wants WxH between 64x64 and 4096x4096, got '" << size_text << "'\n";
        return 2;
    }
    if (window != 25 && window != 30) {
        std::cerr << "ers dataset: --window must be 25 or 30, got " << window << "\n";
        return 2;
    }
    if (per_class < 1 || per_class > 100000 || negatives < 0 || seed < 0 || threads < 0) {
        std::cerr << "ers dataset: --per-class wants 1..100000, --negatives, --seed and --threads >= 0\n";
        return 2;
    }
    ers::sim::DatasetParams p;
    p.per_class = per_class;
    p.negatives_per_class = negatives;
    p.window = window;
    p.frame_size = {w, h};
    p.seed = static_cast<std::uint64_t>(seed);
    p.threads = threads;
    const auto t0 = std::chrono::steady_clock::now();
    const ers::sim::Dataset d = ers::sim::generate_dataset(p);
    const auto t1 = std::chrono::steady_clock::now();
    if (auto st = ers::sim::write_dataset(d, out); !st) {
        std::cerr << "ers dataset: " << st.error().what() << "\n";
        return 1;
    }
    const auto t2 = std::chrono::steady_clock::now();
    int counts[4] = {0, 0, 0, 0};
    for (const auto& c : d.crops) ++counts[static_cast<int>(c.cls)];
    using ers::sim::ObstacleClass;
    std::cout << std::fixed << std::setprecision(1) << "dataset: " << counts[int(ObstacleClass::Wall)]
              << " wall, " << counts[int(ObstacleClass::Slope)] << " slope, "
              << counts[int(ObstacleClass::Stairs)] << " stairs, " << counts[int(ObstacleClass::None)]
              << " negative crops (" << window << "x" << window << "), " << d.frames.size()
              << " frames; generated in " << std::chrono::duration<double>(t1 - t0).count()
              << " s, written in " << std::chrono::duration<double>(t2 - t1).count() << " s\n"
              << "dataset: wrote " << out << "/labels.jsonl, " << out << "/frames/, " << out << "/crops/\n";
    return 0;
}
}  // namespace

ERS_COMMAND(dataset, "dataset", "write obstacle training crops, frames and labels from the simulator",
            run_dataset);
