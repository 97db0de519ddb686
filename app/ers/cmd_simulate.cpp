// `ers simulate`: a simulated walk rendered to a video (MJPG AVI) with per-frame ground truth (gt.jsonl).
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "command.hpp"
#include "options.hpp"
#include "sim/robot.hpp"
#include "sim/scenario.hpp"

namespace {
namespace fs = std::filesystem;
using namespace ers::sim;

double thread_cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Rendering speed alone (Renderer::render), single thread, on the scenario's own walk.
void bench(const Scenario& scenario, cv::Size size, int frames, std::uint64_t seed) {
    SimulatedRobot robot(scenario, size, seed);
    std::vector<CameraPose> poses;
    for (int i = 0; i < std::max(frames, 2); ++i) {
        robot.next_frame();
        poses.push_back(robot.camera_pose());
    }
    Renderer renderer(robot.scenario().scene, robot.intrinsics());
    for (int pass = 0; pass < 2; ++pass) {
        const SensorEffects effects = pass == 0 ? SensorEffects::none() : SensorEffects::all();
        const auto start = std::chrono::steady_clock::now();
        const double cpu_start = thread_cpu_seconds();
        for (std::size_t i = 0; i < poses.size(); ++i) {
            const CameraPose* prev = i > 0 ? &poses[i - 1] : nullptr;
            RenderedFrame f = renderer.render(poses[i], i / scenario.fps, effects, pass ? prev : nullptr, i);
            (void)f;
        }
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const double cpu = thread_cpu_seconds() - cpu_start;
        std::cout << "bench: " << scenario.name << " " << size.width << "x" << size.height << " effects "
                  << (pass ? "on " : "off") << ": " << std::fixed << std::setprecision(1) << poses.size() / s
                  << " frames/s wall, " << poses.size() / cpu << " frames/s per CPU-second (" << poses.size()
                  << " frames, one thread)\n";
    }
}

int run_simulate(const std::vector<std::string>& args) {
    ers::cli::Options opts(
        "ers simulate",
        "Render a simulated walk of the robot's head camera to DIR/video.avi (MJPG) with one\n"
        "ground-truth JSON object per frame in DIR/gt.jsonl (docs/ground-truth.md).");
    std::string names;
    for (const auto& n : builtin_scenarios()) names += (names.empty() ? "" : ", ") + n;
    auto& scenario_name =
        opts.add_string("scenario", "mixed-walk", "built-in name (" + names + ") or a .json/.yml file");
    auto& frames = opts.add_int("frames", 300, "number of frames to render");
    auto& seed = opts.add_int("seed", 1, "randomises the scenario and all sensor noise");
    auto& size_text = opts.add_string("size", "320x240", "frame size WxH in pixels");
    auto& camera =
        opts.add_string("camera", "", "fixed (tripod) or walking; default: the scenario's (walking)");
    auto& out = opts.add_string("out", "", "output directory", /*required=*/false);
    auto& png = opts.add_flag("png", "also write DIR/frames/000000.png ...");
    auto& effects = opts.add_string("effects", "", "sensor effects on|off; default: the scenario's (on)");
    auto& do_bench = opts.add_flag("bench", "print rendering frames/s at this size with effects off and on");
    if (int rc = opts.parse(args); rc >= 0) return rc;

    int width = 0, height = 0;
    if (!ers::cli::parse_size(size_text, width, height) || width < 16 || height < 16 || width > 4096 ||
        height > 4096) {
        std::cerr << "ers simulate: --size wants WxH between 16x16 and 4096x4096, got '" << size_text
                  << "'\n";
        return 2;
    }
    if (frames < 1) {
        std::cerr << "ers simulate: --frames must be at least 1\n";
        return 2;
    }
    if (seed < 0) {
        std::cerr << "ers simulate: --seed must be >= 0\n";
        return 2;
    }
    auto loaded = load_scenario(scenario_name, static_cast<std::uint64_t>(seed));
    if (!loaded) {
        std::cerr << "ers simulate: " << loaded.error().what() << "\n";
        return 2;
    }
    Scenario scenario = std::move(*loaded);
    if (camera == "fixed") {
        scenario.camera = MountKind::Fixed;
    } else if (camera == "walking") {
        scenario.camera = MountKind::Walking;
        scenario.walking = true;
    } else if (!camera.empty()) {
        std::cerr << "ers simulate: --camera wants fixed or walking, got '" << camera << "'\n";
        return 2;
    }
    if (effects == "off") {
        scenario.effects = SensorEffects::none();
    } else if (effects == "on") {
        scenario.effects = SensorEffects::all();
    } else if (!effects.empty()) {
        std::cerr << "ers simulate: --effects wants on or off, got '" << effects << "'\n";
        return 2;
    }
    const cv::Size size(width, height);
    if (do_bench) {
        bench(scenario, size, std::min(frames, 300), static_cast<std::uint64_t>(seed));
        if (out.empty()) return 0;
    }
    if (out.empty()) {
        std::cerr << "ers simulate: missing --out (see --help)\n";
        return 2;
    }
    std::error_code ec;
    fs::create_directories(out, ec);
    if (png) fs::create_directories(fs::path(out) / "frames", ec);
    if (ec) {
        std::cerr << "ers simulate: cannot create " << out << ": " << ec.message() << "\n";
        return 2;
    }
    const std::string video_path = (fs::path(out) / "video.avi").string();
    const std::string gt_path = (fs::path(out) / "gt.jsonl").string();
    cv::VideoWriter video(video_path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), scenario.fps, size, true);
    if (!video.isOpened()) {
        std::cerr << "ers simulate: cannot write " << video_path << "\n";
        return 1;
    }
    std::ofstream gt(gt_path);
    if (!gt) {
        std::cerr << "ers simulate: cannot write " << gt_path << "\n";
        return 1;
    }
    SimulatedRobot robot(scenario, size, static_cast<std::uint64_t>(seed));
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < frames; ++i) {
        SimulatedRobot::Frame f = robot.next_frame();
        video.write(f.image);
        if (png) {
            char name[32];
            std::snprintf(name, sizeof name, "%06d.png", f.index);
            cv::imwrite((fs::path(out) / "frames" / name).string(), f.image);
        }
        gt << ers::sim::to_json(f.truth).dump() << "\n";
    }
    video.release();
    gt.close();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "simulate: " << scenario.name << " seed " << seed << ", " << frames << " frames " << width
              << "x" << height << ", " << (scenario.camera == MountKind::Fixed ? "fixed" : "walking")
              << " camera, " << std::fixed << std::setprecision(1) << frames / s << " frames/s\n"
              << "simulate: wrote " << video_path << "\n"
              << "simulate: wrote " << gt_path << "\n";
    if (png) std::cout << "simulate: wrote " << (fs::path(out) / "frames").string() << "/000000.png ...\n";
    return 0;
}
}  // namespace

ERS_COMMAND(simulate, "simulate", "render a simulated walk to a video with its ground truth", run_simulate);
