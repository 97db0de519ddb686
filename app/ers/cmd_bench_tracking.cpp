// `ers bench tracking`: the tracker's cost against bare OpenCV (goodFeaturesToTrack + calcOpticalFlowPyrLK)
// on the same simulated frames, side by side in one run, on one core (issue 3: target <= 1.3x at 320x240).
// The tracker runs twice: image only, and with the gyro's rotation prior as the pipeline feeds it (the
// simulated robot's telemetry, bias and noise included), since that is what the console runs.
#include <cstdio>
#include <iostream>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "command.hpp"
#include "options.hpp"
#include "pipeline/gyro_window.hpp"
#include "pipeline/tracking_evaluation.hpp"
#include "sim/robot.hpp"
#include "tracking/tracker.hpp"

namespace {

int run_bench_tracking(const std::vector<std::string>& args) {
    ers::cli::Options opts(
        "ers bench tracking",
        "Per-frame CPU time of bare OpenCV goodFeaturesToTrack + calcOpticalFlowPyrLK and of the\n"
        "tracker on the same simulated walking-camera frames, one core, and their ratio.");
    auto& method_text = opts.add_string("method", "egomotion", "paper | egomotion");
    auto& features = opts.add_int("features", 300, "corners (both sides)");
    auto& frames_n = opts.add_int("frames", 200, "frames rendered (then processed in order)");
    auto& repeats = opts.add_int("repeats", 3, "passes over the frames (the best pass counts)");
    auto& size = opts.add_string("size", "320x240", "frame size WxH");
    auto& seed = opts.add_int("seed", 2, "stream seed");
    auto& set = opts.add_string("set", "",
                                "tracker parameter overrides name=value[,name=value...] "
                                "(core/tracking/tracker.hpp TrackerParams; the baseline keeps the corner "
                                "and LK settings)");
    if (int rc = opts.parse(args); rc >= 0) return rc;
    auto method = ers::tracking::method_from_string(method_text);
    if (!method) {
        std::cerr << "ers bench tracking: " << method.error().what() << "\n";
        return 2;
    }
    int w = 0, h = 0;
    if (!ers::cli::parse_size(size, w, h) || w < 32 || h < 32) {
        std::cerr << "ers bench tracking: --size: expected WxH, got '" << size << "'\n";
        return 2;
    }
    if (features < 1 || frames_n < 2 || repeats < 1 || seed < 0) {
        std::cerr << "ers bench tracking: --features, --frames, --repeats must be positive\n";
        return 2;
    }
    auto stream =
        ers::pipeline::tracking_stream(1, ers::sim::MountKind::Walking, static_cast<std::uint64_t>(seed));
    if (!stream) {
        std::cerr << "ers bench tracking: " << stream.error().what() << "\n";
        return 1;
    }
    ers::sim::SimulatedRobot robot(stream->scenario, {w, h}, static_cast<std::uint64_t>(seed));
    std::vector<cv::Mat> frames;
    std::vector<double> times;
    // Per frame, the telemetry that arrived since the previous one (the timed pass feeds it to a
    // GyroWindow, as the pipeline does).
    std::vector<std::vector<ers::Telemetry>> arrived;
    for (int i = 0; i < frames_n; ++i) {
        auto f = robot.next_frame();
        arrived.push_back(robot.telemetry_until(f.t));
        cv::Mat grey;
        cv::cvtColor(f.image, grey, cv::COLOR_BGR2GRAY);
        frames.push_back(grey);
        times.push_back(f.t);
    }
    cv::setNumThreads(1);
    ers::pipeline::keep_freed_memory();
    ers::tracking::TrackerParams params;
    params.features = features;
    ers::tracking::TrackerParams tracker_params = params;
    if (auto st = ers::tracking::set_params(tracker_params, set); !st) {
        std::cerr << "ers bench tracking: --set: " << st.error().what() << "\n";
        return 2;
    }
    // The same work on both sides: the tracker's corner count, quality, spacing, block size, LK window
    // and pyramid levels. The baseline detects on frame i-1 and tracks into frame i (one forward pass, no
    // check), which is what a bare OpenCV loop does; the tracker adds whatever it adds on top.
    const cv::Size win(params.lk_window_px, params.lk_window_px);
    std::size_t sink = 0;
    auto bare_pass = [&] {
        const double t0 = ers::pipeline::process_cpu_ms();
        for (std::size_t i = 1; i < frames.size(); ++i) {
            std::vector<cv::Point2f> corners, moved;
            std::vector<uchar> status;
            std::vector<float> err;
            cv::goodFeaturesToTrack(frames[i - 1], corners, params.features, params.quality_level,
                                    params.min_distance_px, cv::noArray(), params.block_size);
            if (!corners.empty())
                cv::calcOpticalFlowPyrLK(frames[i - 1], frames[i], corners, moved, status, err, win,
                                         params.lk_levels);
            sink += moved.size();
        }
        return (ers::pipeline::process_cpu_ms() - t0) / static_cast<double>(frames.size() - 1);
    };
    auto tracker_pass = [&](bool gyro) {
        auto tracker = ers::tracking::make_tracker(*method, tracker_params);
        ers::pipeline::GyroWindow window;
        window.add(arrived[0]);
        (void)window.rotation_to(times[0]);
        tracker->process(frames[0]);
        const double t0 = ers::pipeline::process_cpu_ms();
        for (std::size_t i = 1; i < frames.size(); ++i) {
            if (gyro) {
                window.add(arrived[i]);
                if (auto R = window.rotation_to(times[i])) tracker->set_rotation_prior(*R);
            }
            sink += tracker->process(frames[i]).flow.size();
        }
        return (ers::pipeline::process_cpu_ms() - t0) / static_cast<double>(frames.size() - 1);
    };
    bare_pass();  // warm-up of all three (first-touch of buffers, OpenCV's lazy initialisation)
    tracker_pass(false);
    tracker_pass(true);
    double best_bare = 1e30, best_tracker = 1e30, best_gyro = 1e30;
    for (int r = 0; r < repeats; ++r) {  // alternating passes, so a neighbour's load hits all alike
        best_bare = std::min(best_bare, bare_pass());
        best_tracker = std::min(best_tracker, tracker_pass(false));
        best_gyro = std::min(best_gyro, tracker_pass(true));
    }
    if (sink == 0) std::cerr << "(no vectors)\n";
    std::printf(
        "bench tracking: %dx%d, %d features, %d frames, best of %d alternating passes after a warm-up,\n"
        "one core (process CPU time), LK window %d, %d levels\n",
        w, h, features, frames_n, repeats, params.lk_window_px, params.lk_levels);
    std::printf("  bare goodFeaturesToTrack + calcOpticalFlowPyrLK: %.3f ms/frame\n", best_bare);
    std::printf("  tracker (%s):%*s %.3f ms/frame\n", ers::tracking::to_string(*method),
                static_cast<int>(29 - std::string(ers::tracking::to_string(*method)).size()), "",
                best_tracker);
    std::printf("  tracker (%s), gyro prior:%*s %.3f ms/frame\n", ers::tracking::to_string(*method),
                static_cast<int>(17 - std::string(ers::tracking::to_string(*method)).size()), "", best_gyro);
    std::printf("  ratio tracker / bare: %.2fx (target <= 1.30x)\n", best_tracker / best_bare);
    std::printf("  ratio tracker with the gyro prior / bare: %.2fx (what the pipeline runs)\n",
                best_gyro / best_bare);
    return 0;
}

}  // namespace

ERS_COMMAND(bench_tracking, "bench tracking", "tracker cost vs bare OpenCV flow, one core",
            run_bench_tracking);
