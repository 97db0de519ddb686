// Speed of the obstacle recogniser (issue target: <= 5 ms per 320x240 frame on one core; the paper: ~22 ms).
// Uses the shipped bundle (resources/models/obstacles) on simulated frames of each category, OpenCV limited
// to one thread. Run: build/bin/bench_recognition (ERS_BENCH_MODELS=DIR: another bundle). The CPU column is
// the process's CPU time per frame, the fairer figure on a shared machine.
//
// BM_Split/*: the recogniser's steps one by one on the frames `ers bench` times (sim:mixed-walk, seed 1,
// 320x240, walking camera, the frame's camera view from the newest telemetry as the pipeline gives it):
// grey conversion, the cascade search (detect_obstacles: resize to the reference height, OpenCV's
// detectMultiScale and its grouping), the ROI vector, the PCA projection and the two SVM stages on the
// strongest detection. The counters give raw (ungrouped) cascade windows and grouped detections per frame.
//   build-*/bin/bench_recognition --benchmark_filter=Split
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "common/resources.hpp"
#include "fusion/camera_distance.hpp"
#include "pipeline/frame_source.hpp"
#include "recognition/aligned_view.hpp"
#include "recognition/model_bundle.hpp"
#include "recognition/obstacle_recognizer.hpp"
#include "sim/robot.hpp"
#include "sim/scenario.hpp"

namespace {

std::string bundle_dir() {
    const char* dir = std::getenv("ERS_BENCH_MODELS");
    return dir && *dir ? std::string(dir) : ers::resource_path("models/obstacles");
}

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
    auto rec = ers::recognition::ObstacleRecognizer::load(bundle_dir());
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

// The frames of `ers bench` (sim:mixed-walk,seed=1,size=320x240), grey, with their camera views.
struct SplitFrames {
    std::vector<cv::Mat> bgr, grey;
    std::vector<ers::recognition::CameraView> views;
};
const SplitFrames& split_frames() {
    static const SplitFrames cached = [] {
        SplitFrames out;
        const std::string spec = "sim:mixed-walk,seed=1,size=320x240";
        auto parsed = ers::pipeline::parse_sim_spec(spec);
        if (!parsed) return out;
        auto source = ers::pipeline::SimFrameSource::create(*parsed, spec);
        if (!source) return out;
        ers::Telemetry newest;
        bool has = false;
        cv::Mat f;
        for (int i = 0; i < 150 && (*source)->read(f); ++i) {
            for (const ers::Telemetry& t : (*source)->telemetry()) newest = t, has = true;
            out.bgr.push_back(f.clone());
            cv::Mat g;
            cv::cvtColor(f, g, cv::COLOR_BGR2GRAY);
            out.grey.push_back(g);
            out.views.push_back({(*source)->robot().intrinsics(),
                                 ers::fusion::camera_pose((*source)->robot().scenario().mount,
                                                          has ? &newest : nullptr, (*source)->truth().t)});
        }
        return out;
    }();
    return cached;
}

// ViewRectangle / ViewMargin / OutlineCue: the decision rules' parts on the strongest detection grown by the
// bundle's view region (session 23: both rules search the same band and columns).
enum class Step {
    Grey,
    Detect,
    DetectRaw,
    Recognize,
    RoiVector,
    Pca,
    Svm,
    ViewRectangle,
    ViewMargin,
    OutlineCue
};

void BM_Split(benchmark::State& state, Step step) {
    cv::setNumThreads(1);
    auto bundle = ers::recognition::ModelBundle::load(bundle_dir());
    auto rec = ers::recognition::ObstacleRecognizer::load(bundle_dir());
    if (!bundle || !rec) {
        state.SkipWithError("bundle not loadable");
        return;
    }
    const SplitFrames& f = split_frames();
    if (f.grey.empty()) {
        state.SkipWithError("no frames");
        return;
    }
    // The strongest detection of every frame (the frame itself when none: the classifier's worst case).
    std::vector<cv::Rect> roi;
    std::vector<cv::Mat> vec, feat;
    double detections = 0;
    for (std::size_t i = 0; i < f.grey.size(); ++i) {
        auto d = rec->detect(f.grey[i], f.views[i]);
        detections += static_cast<double>(d.size());
        roi.push_back(d.empty() ? cv::Rect(0, 0, f.grey[i].cols, f.grey[i].rows) : d.front().box);
        vec.push_back(bundle->pca.vector_of(f.grey[i], roi.back()));
        feat.push_back(bundle->pca.project(vec.back()));
    }
    if (step == Step::DetectRaw) {
        auto p = rec->params();
        p.min_neighbors = 0;
        rec->set_params(p);
        double raw = 0;
        for (std::size_t k = 0; k < f.grey.size(); ++k)
            raw += static_cast<double>(rec->detect(f.grey[k], f.views[k]).size());
        state.counters["raw_windows_per_frame"] = raw / static_cast<double>(f.grey.size());
    }
    std::size_t i = 0;
    for (auto _ : state) {
        const std::size_t k = i++ % f.grey.size();
        switch (step) {
            case Step::Grey: {
                cv::Mat g;
                cv::cvtColor(f.bgr[k], g, cv::COLOR_BGR2GRAY);
                benchmark::DoNotOptimize(g.data);
                break;
            }
            case Step::DetectRaw:
            case Step::Detect: {
                auto d = rec->detect(f.grey[k], f.views[k]);
                benchmark::DoNotOptimize(d.data());
                break;
            }
            case Step::Recognize: {
                auto r = rec->recognize(f.bgr[k], f.views[k]);
                benchmark::DoNotOptimize(r);
                break;
            }
            case Step::RoiVector: {
                cv::Mat v = bundle->pca.vector_of(f.grey[k], roi[k]);
                benchmark::DoNotOptimize(v.data);
                break;
            }
            case Step::Pca: {
                cv::Mat p = bundle->pca.project(vec[k]);
                benchmark::DoNotOptimize(p.data);
                break;
            }
            case Step::Svm: {
                auto d = bundle->svm.predict(feat[k]);
                benchmark::DoNotOptimize(d);
                break;
            }
            case Step::ViewRectangle: {
                const auto& p = rec->params();
                const cv::Rect region = ers::recognition::view_region(roi[k], f.grey[k].size(), p.view_down,
                                                                      p.view_up, p.view_side);
                cv::Rect r = ers::recognition::view_rectangle(f.grey[k], region, 0.15, true);
                benchmark::DoNotOptimize(r);
                break;
            }
            case Step::ViewMargin: {
                const auto& p = rec->params();
                double v = rec->view_margin(f.grey[k], roi[k], p.view_down, p.view_up, p.view_side);
                benchmark::DoNotOptimize(v);
                break;
            }
            case Step::OutlineCue: {
                const auto& p = rec->params();
                double c = rec->outline_cue(f.grey[k], roi[k], p.view_down, p.view_up, p.view_side);
                benchmark::DoNotOptimize(c);
                break;
            }
        }
    }
    state.counters["detections_per_frame"] = detections / static_cast<double>(f.grey.size());
    state.SetLabel("mixed-walk 320x240, 1 thread");
}

BENCHMARK_CAPTURE(BM_Split, recognize, Step::Recognize)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Split, grey, Step::Grey)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Split, detect, Step::Detect)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Split, detect_no_grouping, Step::DetectRaw)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Split, roi_vector, Step::RoiVector)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Split, pca, Step::Pca)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Split, svm, Step::Svm)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Split, view_rectangle, Step::ViewRectangle)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Split, view_margin, Step::ViewMargin)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Split, outline_cue, Step::OutlineCue)->Unit(benchmark::kMillisecond);

}  // namespace
