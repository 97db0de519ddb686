// Tracker cost against bare OpenCV on the same frames (issue 3 target: at most 1.3x a goodFeaturesToTrack +
// calcOpticalFlowPyrLK per frame at 320x240 on one core). Frames come from the simulated walking robot.
//   build-*/bin/bench_tracking --benchmark_filter=320x240
#include <benchmark/benchmark.h>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "pipeline/tracking_evaluation.hpp"
#include "sim/robot.hpp"
#include "tracking/lk_flow.hpp"
#include "tracking/tracker.hpp"

namespace {

// Both sides under the same allocator settings (tracking_evaluation.hpp: by default OpenCV's per-call work
// images cost page faults whose number depends on the heap's history, the old 5x disagreement with
// `ers bench tracking`).
[[maybe_unused]] const bool g_heap = (ers::pipeline::keep_freed_memory(), true);

const std::vector<cv::Mat>& frames() {
    static const std::vector<cv::Mat> cached = [] {
        auto stream = ers::pipeline::tracking_stream(1, ers::sim::MountKind::Walking, 2);
        ers::sim::SimulatedRobot robot(stream->scenario, {320, 240}, 2);
        std::vector<cv::Mat> out;
        for (int i = 0; i < 60; ++i) {
            cv::Mat grey;
            cv::cvtColor(robot.next_frame().image, grey, cv::COLOR_BGR2GRAY);
            out.push_back(grey);
        }
        return out;
    }();
    return cached;
}

void BM_BareOpenCV(benchmark::State& state) {
    cv::setNumThreads(1);
    const auto& f = frames();
    ers::tracking::TrackerParams p;  // the tracker's own corner and LK parameters: the same work
    p.features = static_cast<int>(state.range(0));
    const cv::Size win(p.lk_window_px, p.lk_window_px);
    std::size_t i = 0;
    for (auto _ : state) {
        const cv::Mat& prev = f[i % f.size()];
        const cv::Mat& next = f[(i + 1) % f.size()];
        std::vector<cv::Point2f> corners, moved;
        std::vector<uchar> status;
        std::vector<float> err;
        cv::goodFeaturesToTrack(prev, corners, p.features, p.quality_level, p.min_distance_px, cv::noArray(),
                                p.block_size);
        if (!corners.empty())
            cv::calcOpticalFlowPyrLK(prev, next, corners, moved, status, err, win, p.lk_levels);
        benchmark::DoNotOptimize(moved.data());
        ++i;
    }
}

void BM_Tracker(benchmark::State& state, ers::tracking::Method method) {
    cv::setNumThreads(1);
    const auto& f = frames();
    ers::tracking::TrackerParams p;
    p.features = static_cast<int>(state.range(0));
    auto tracker = ers::tracking::make_tracker(method, p);
    std::size_t i = 0;
    for (auto _ : state) {
        auto r = tracker->process(f[i % f.size()]);
        benchmark::DoNotOptimize(r.objects.data());
        if (++i % f.size() == 0) tracker->reset();  // no jump from the last frame to the first
    }
}

// LK alone, on the same pyramids (with derivatives) and corners as the trackers' forward pass (window 15,
// one level above the base, up to 20 iterations): OpenCV's calcOpticalFlowPyrLK against lk_flow, which
// gives the same points bit for bit.
void BM_Lk(benchmark::State& state, bool own) {
    cv::setNumThreads(1);
    const auto& f = frames();
    ers::tracking::TrackerParams p;
    const cv::Size win(p.lk_window_px, p.lk_window_px);
    const cv::TermCriteria term(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, p.lk_iterations, 0.03);
    std::vector<std::vector<cv::Mat>> pyramids(f.size());
    std::vector<std::vector<cv::Point2f>> corners(f.size());
    for (std::size_t k = 0; k < f.size(); ++k) {
        cv::buildOpticalFlowPyramid(f[k], pyramids[k], win, 1, true);
        cv::goodFeaturesToTrack(f[k], corners[k], 300, p.quality_level, p.min_distance_px, cv::noArray(),
                                p.block_size);
    }
    std::size_t i = 0;
    for (auto _ : state) {
        const std::size_t a = i % f.size(), b = (i + 1) % f.size();
        std::vector<cv::Point2f> moved;
        std::vector<uchar> status;
        if (own)
            ers::tracking::lk_flow(pyramids[a], pyramids[b], corners[a], moved, status, win, 1, term, 0,
                                   3e-3);
        else
            cv::calcOpticalFlowPyrLK(pyramids[a], pyramids[b], corners[a], moved, status, cv::noArray(), win,
                                     1, term, 0, 3e-3);
        benchmark::DoNotOptimize(moved.data());
        ++i;
    }
}

}  // namespace

BENCHMARK_CAPTURE(BM_Lk, opencv, false)->Name("320x240/lk_opencv")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Lk, own, true)->Name("320x240/lk_flow")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BareOpenCV)
    ->Name("320x240/bare_gftt_lk")
    ->Arg(200)
    ->Arg(300)
    ->Arg(400)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Tracker, paper, ers::tracking::Method::Paper)
    ->Name("320x240/paper")
    ->Arg(200)
    ->Arg(300)
    ->Arg(400)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Tracker, egomotion, ers::tracking::Method::EgoMotion)
    ->Name("320x240/egomotion")
    ->Arg(200)
    ->Arg(300)
    ->Arg(400)
    ->Unit(benchmark::kMillisecond);
