// Speed of the obstacle recogniser (issue target: <= 5 ms per 320x240 frame on one core; the paper: ~22 ms).
// Uses the shipped bundle (resources/models/obstacles) on simulated frames of each category, OpenCV limited
// to one thread. Run: build/bin/bench_recognition (ERS_BENCH_MODELS=DIR: another bundle). The CPU column is
// the process's CPU time per frame, the fairer figure on a shared machine.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <opencv2/core/utility.hpp>
#include <string>

#include "common/resources.hpp"
#include "recognition/obstacle_recognizer.hpp"
#include "sim/robot.hpp"
#include "sim/scenario.hpp"

namespace {

std::vector<cv::Mat> frames_of(const char* scenario, int n) {
    std::vector<cv::Mat> out;
    auto s = ers::sim::load_scenario(scenario, 4242);
    if (!s) return out;
    ers::sim::SimulatedRobot robot(std::move(*s), {320, 240}, 4242);
    for (int i = 0; i < n; ++i) {
        auto f = robot.next_frame();
        if (i % 5 == 0) out.push_back(f.image);
    }
    return out;
}

void BM_Recognize(benchmark::State& state, const char* scenario) {
    cv::setNumThreads(1);
    const char* dir = std::getenv("ERS_BENCH_MODELS");
    auto rec = ers::recognition::ObstacleRecognizer::load(
        dir && *dir ? std::string(dir) : ers::resource_path("models/obstacles"));
    if (!rec) {
        state.SkipWithError(rec.error().what().c_str());
        return;
    }
    const auto frames = frames_of(scenario, 40);
    std::size_t i = 0;
    for (auto _ : state) {
        auto r = rec->recognize(frames[i++ % frames.size()]);
        benchmark::DoNotOptimize(r);
    }
    state.SetLabel("320x240, 1 thread");
}

BENCHMARK_CAPTURE(BM_Recognize, wall, "wall-ahead")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Recognize, stairs, "stairs-ahead")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Recognize, slope, "slope-ahead")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Recognize, open_floor, "open-floor")->Unit(benchmark::kMillisecond);

}  // namespace
