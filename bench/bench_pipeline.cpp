// Google Benchmark of the fusion stage and the whole pipeline on pre-rendered simulated frames (one core).
// `ers bench` prints the side-by-side table the issue asks for; this target breaks the cost down.
#include <benchmark/benchmark.h>

#include <map>
#include <opencv2/core/utility.hpp>

#include "fusion/distance_filter.hpp"
#include "fusion/obstacle_fusion.hpp"
#include "fusion/stair_geometry.hpp"
#include "pipeline/pipeline.hpp"

namespace {

struct Frames {
    std::vector<cv::Mat> images;
    std::vector<ers::sim::FrameTruth> truths;
    ers::CameraIntrinsics K;
    ers::CameraMount mount;
};

const Frames& frames(const std::string& scenario, int w, int h) {
    static std::map<std::string, Frames> cache;
    const std::string key = scenario + std::to_string(w) + "x" + std::to_string(h);
    auto it = cache.find(key);
    if (it != cache.end()) return it->second;
    Frames f;
    const std::string spec =
        "sim:" + scenario + ",seed=1,size=" + std::to_string(w) + "x" + std::to_string(h);
    auto parsed = ers::pipeline::parse_sim_spec(spec);
    auto src = ers::pipeline::SimFrameSource::create(*parsed, spec);
    cv::Mat m;
    for (int i = 0; i < 60 && (*src)->read(m); ++i) {
        f.images.push_back(m.clone());
        f.truths.push_back((*src)->truth());
    }
    f.K = (*src)->robot().intrinsics();
    f.mount = (*src)->robot().scenario().mount;
    return cache[key] = std::move(f);
}

void BM_DistanceFilterUpdate(benchmark::State& state) {
    ers::fusion::DistanceFilter f;
    double t = 0;
    for (auto _ : state) {
        t += 1.0 / 30;
        auto d = f.update(t, {{ers::fusion::DistanceSource::Camera, 1.0, 0.03},
                              {ers::fusion::DistanceSource::Ultrasonic, 0.95, 0.02},
                              {ers::fusion::DistanceSource::Infrared, NAN, NAN}});
        benchmark::DoNotOptimize(d);
    }
}
BENCHMARK(BM_DistanceFilterUpdate);

void BM_FusionStage(benchmark::State& state, const char* scenario) {
    cv::setNumThreads(1);
    const Frames& f = frames(scenario, 320, 240);
    ers::fusion::ObstacleFusion fusion;
    std::size_t i = 0;
    for (auto _ : state) {
        const auto& truth = f.truths[i % f.truths.size()];
        ers::fusion::ObstacleFusionInput in;
        in.frame = f.images[i % f.images.size()];
        in.t = truth.t + (i / f.images.size()) * 10.0;
        in.intrinsics = f.K;
        in.mount = f.mount;
        in.detected = truth.obstacle.roi[2] > 0;
        in.roi = cv::Rect(truth.obstacle.roi[0], truth.obstacle.roi[1], truth.obstacle.roi[2],
                          truth.obstacle.roi[3]);
        in.cls = ers::fusion::obstacle_class_from_string(ers::sim::to_string(truth.obstacle.cls));
        in.telemetry = {truth.sensors};
        in.latest_telemetry = &truth.sensors;
        benchmark::DoNotOptimize(fusion.update(in));
        ++i;
    }
}
BENCHMARK_CAPTURE(BM_FusionStage, stairs, "stairs-ahead");
BENCHMARK_CAPTURE(BM_FusionStage, wall, "wall-ahead");
BENCHMARK_CAPTURE(BM_FusionStage, slope, "slope-ahead");

void BM_Pipeline(benchmark::State& state) {
    cv::setNumThreads(1);
    const int w = static_cast<int>(state.range(0)), h = w * 3 / 4;
    const Frames& f = frames("mixed-walk", w, h);
    ers::pipeline::PipelineParams p;
    p.require_models = false;
    auto pipeline = ers::pipeline::Pipeline::open(
        "sim:mixed-walk,seed=1,size=" + std::to_string(w) + "x" + std::to_string(h), p);
    std::size_t i = 0;
    for (auto _ : state) {
        const auto& truth = f.truths[i % f.truths.size()];
        benchmark::DoNotOptimize((*pipeline)->process(f.images[i % f.images.size()], truth.t, truth));
        ++i;
    }
}
BENCHMARK(BM_Pipeline)->Arg(320)->Arg(640)->Unit(benchmark::kMillisecond);

}  // namespace
