// `ers bench [--json] [--size WxH]`: milliseconds per frame of a bare OpenCV goodFeaturesToTrack +
// calcOpticalFlowPyrLK baseline, the tracker, the recogniser and the whole pipeline, on the same simulated
// frames, in one run, on one core (issue 5 targets: pipeline <= 8 ms at 320x240, <= 20 ms at 640x480).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>
#include <optional>

#include "command.hpp"
#include "common/resources.hpp"
#include "fusion/camera_distance.hpp"
#include "options.hpp"
#include "pipeline/fusion_evaluation.hpp"
#include "pipeline/pipeline.hpp"
#include "pipeline/tracking_evaluation.hpp"
#include "recognition/model_bundle.hpp"
#include "recognition/obstacle_recognizer.hpp"

namespace {

// Milliseconds of this thread's CPU time (default; a machine shared with other jobs does not inflate it) or
// of the wall clock (--wall). Everything timed runs on this one thread (cv::setNumThreads(1)).
bool g_wall = false;
struct Stamp {
    std::chrono::steady_clock::time_point wall;
    timespec cpu;
};
Stamp now() {
    Stamp s;
    s.wall = std::chrono::steady_clock::now();
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &s.cpu);
    return s;
}
double since(const Stamp& t0) {
    const Stamp t1 = now();
    if (g_wall) return std::chrono::duration<double, std::milli>(t1.wall - t0.wall).count();
    return (t1.cpu.tv_sec - t0.cpu.tv_sec) * 1e3 + (t1.cpu.tv_nsec - t0.cpu.tv_nsec) * 1e-6;
}

// The mean matters beside the median when the recogniser runs on every k-th frame: the median is a frame
// without it, the mean is what a frame costs on average (the CPU a robot must budget).
struct Stat {
    double median = NAN, p90 = NAN, mean = NAN;
};
Stat stat(std::vector<double> v) {
    Stat s;
    if (v.empty()) return s;
    double sum = 0.0;
    for (double x : v) sum += x;
    s.mean = sum / static_cast<double>(v.size());
    ers::pipeline::median_p90(v, s.median, s.p90);
    return s;
}

// `--svm-kernels` (session 11): each SVM of the bundle (stage 1, the stage-2 members, the verifier) timed on
// its own: microseconds of thread CPU per row, OpenCV's exact floats (ERS_SVM_PATH=exact) against the fast
// kernel one row at a time and in batches of 4, with the L2 cache flushed (8 MB touched) before each call, as
// in the recogniser, where the cascade and the other SVMs run in between. Rows: support vectors moved a
// little (fixed seed). Also the largest |fast - exact| margin over those rows.
int bench_svm_kernels(const std::string& models) {
    namespace rec = ers::recognition;
    const std::string dir = models.empty() ? ers::resource_path("models/obstacles") : models;
    std::vector<std::pair<std::string, cv::Ptr<cv::ml::SVM>>> svms;
    for (const std::string name : {"svm-wall.yml", "svm-stairs.yml", "svm-stairs-1.yml", "svm-stairs-2.yml",
                                   "svm-stairs-3.yml", "svm-stairs-4.yml", "svm-object.yml"})
        if (auto svm = rec::load_svm_file(rec::bundle_path(dir, name))) svms.emplace_back(name, *svm);
    if (svms.empty()) {
        std::cerr << "ers bench: no SVM files in " << dir << "\n";
        return 2;
    }
    std::vector<char> junk(std::size_t{8} << 20, 1);
    volatile int sink = 0;
    auto flush = [&] {
        for (std::size_t i = 0; i < junk.size(); i += 64) sink = sink + junk[i];
    };
    std::printf(
        "ers bench --svm-kernels: %s, us of thread CPU per row, L2 flushed before each call, fast = %s\n",
        dir.c_str(), rec::to_string(rec::resolve_svm_path(rec::SvmPath::Fast)));
    std::printf("%-18s %6s %4s %10s %10s %14s %10s %10s %16s\n", "SVM", "SVs", "vars", "exact", "fast",
                "fast, 4 rows", "exact hot", "fast hot", "max |fast-exact|");
    cv::RNG rng(11);
    for (const auto& [name, svm] : svms) {
        const rec::SvmMargin exact(svm, rec::SvmPath::Exact), fast(svm, rec::SvmPath::Fast);
        const cv::Mat sv = svm->getSupportVectors();
        constexpr int kRows = 120;
        std::vector<cv::Mat> rows;
        for (int i = 0; i < kRows; ++i) {
            cv::Mat r = sv.row(rng.uniform(0, sv.rows)).clone();
            cv::Mat noise(r.size(), CV_32F);
            rng.fill(noise, cv::RNG::NORMAL, 0.0, 0.1);
            rows.push_back(r + noise);
        }
        double te = 0, tf = 0, tb = 0, worst = 0;
        for (int i = 0; i < kRows; ++i) {
            flush();
            auto t0 = now();
            const float e = exact(rows[static_cast<std::size_t>(i)]);
            te += since(t0);
            flush();
            t0 = now();
            const float f = fast(rows[static_cast<std::size_t>(i)]);
            tf += since(t0);
            worst = std::max(worst, static_cast<double>(std::abs(e - f)));
        }
        double he = 0, hf = 0;  // hot: the same SVM over and over (its support vectors stay in L2)
        for (int i = 0; i < kRows; ++i) {
            auto t0 = now();
            sink = sink + (exact(rows[static_cast<std::size_t>(i)]) > 0);
            he += since(t0);
        }
        for (int i = 0; i < kRows; ++i) {
            auto t0 = now();
            sink = sink + (fast(rows[static_cast<std::size_t>(i)]) > 0);
            hf += since(t0);
        }
        for (int i = 0; i + 4 <= kRows; i += 4) {
            const float* x[4];
            float out[4];
            for (int j = 0; j < 4; ++j) x[j] = rows[static_cast<std::size_t>(i + j)].ptr<float>(0);
            flush();
            const auto t0 = now();
            fast.margins(x, 4, out);
            tb += since(t0);
        }
        std::printf("%-18s %6d %4d %10.1f %10.1f %14.1f %10.1f %10.1f %16.2g\n", name.c_str(), sv.rows,
                    sv.cols, te * 1e3 / kRows, tf * 1e3 / kRows, tb * 1e3 / kRows, he * 1e3 / kRows,
                    hf * 1e3 / kRows, worst);
    }
    return 0;
}

int run_bench(const std::vector<std::string>& args) {
    ers::cli::Options opts(
        "ers bench",
        "Milliseconds per frame, one core, on the same simulated frames: bare OpenCV "
        "goodFeaturesToTrack + calcOpticalFlowPyrLK, the tracker, the recogniser, the whole "
        "pipeline (median and 90th percentile).");
    auto& json = opts.add_flag(
        "json", "print {size, bare_lk_ms, track_ms, recognize_ms, pipeline_ms, track_over_bare}");
    auto& size_text = opts.add_string("size", "320x240", "frame size WxH");
    auto& frames = opts.add_int("frames", 150, "frames to time");
    auto& scenario = opts.add_string("scenario", "mixed-walk", "simulated scenario the frames come from");
    auto& method = opts.add_string("method", "egomotion", "tracker method: paper or egomotion");
    auto& features = opts.add_int("features", 300, "features for the baseline and the tracker");
    auto& models = opts.add_string("models", "", "model bundle (default: the shipped one)");
    auto& wall = opts.add_flag("wall", "time by the wall clock instead of the thread's CPU time");
    auto& every = opts.add_int(
        "recognize-every", 3, "also time the pipeline with the recogniser on every k-th frame (paper 3.2.2)");
    auto& svm_kernels = opts.add_flag(
        "svm-kernels", "instead: each SVM of the bundle alone, exact against the fast kernel (us per row)");
    if (int rc = opts.parse(args); rc >= 0) return rc;
    if (svm_kernels) {
        cv::setNumThreads(1);
        g_wall = wall;
        return bench_svm_kernels(models);
    }
    int w = 0, h = 0;
    if (!ers::cli::parse_size(size_text, w, h) || w < 16 || h < 16) {
        std::cerr << "ers bench: --size wants WxH, got '" << size_text << "'\n";
        return 2;
    }
    auto m = ers::tracking::method_from_string(method);
    if (!m) {
        std::cerr << "ers bench: " << m.error().what() << "\n";
        return 2;
    }
    if (frames < 2 || features < 1 || every < 1) {
        std::cerr << "ers bench: --frames must be >= 2, --features and --recognize-every >= 1\n";
        return 2;
    }
    cv::setNumThreads(1);
    g_wall = wall;
    const std::string spec = "sim:" + scenario + ",seed=1,size=" + size_text;
    auto parsed = ers::pipeline::parse_sim_spec(spec);
    if (!parsed) {
        std::cerr << "ers bench: " << parsed.error().what() << "\n";
        return 2;
    }
    auto source = ers::pipeline::SimFrameSource::create(*parsed, spec);
    if (!source) {
        std::cerr << "ers bench: " << source.error().what() << "\n";
        return 2;
    }
    // Render first, so only the perception is timed.
    // The recogniser is given each frame's camera view as the pipeline gives it (its base-row gate):
    // the newest telemetry's attitude carried to the frame's time.
    std::vector<cv::Mat> images;
    std::vector<ers::sim::FrameTruth> truths;
    std::vector<ers::recognition::CameraView> views;
    cv::Mat f;
    ers::Telemetry newest;
    bool has_telemetry = false;
    for (int i = 0; i < frames && (*source)->read(f); ++i) {
        images.push_back(f.clone());
        truths.push_back((*source)->truth());
        for (const ers::Telemetry& t : (*source)->telemetry()) newest = t, has_telemetry = true;
        views.push_back({(*source)->robot().intrinsics(),
                         ers::fusion::camera_pose((*source)->robot().scenario().mount,
                                                  has_telemetry ? &newest : nullptr, truths.back().t)});
    }

    // 1. Bare OpenCV: detect corners on the previous frame, track them into this one, with the tracker's
    // own corner and LK parameters (the same work as the tracker's flow, minus what the tracker adds).
    // 2. The tracker alone. Each runs once untimed first (buffers, lazy initialisation), then timed.
    ers::pipeline::keep_freed_memory();  // see tracking_evaluation.hpp: page faults otherwise dominate
    ers::tracking::TrackerParams tp;
    tp.features = features;
    std::vector<double> bare, track;
    for (int pass = 0; pass < 2; ++pass) {
        bare.clear();
        cv::Mat prev;
        std::vector<cv::Point2f> p0, p1;
        std::vector<unsigned char> status;
        std::vector<float> err;
        const cv::Size win(tp.lk_window_px, tp.lk_window_px);
        for (const auto& img : images) {
            const auto t0 = now();
            cv::Mat grey;
            cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
            if (!prev.empty()) {
                cv::goodFeaturesToTrack(prev, p0, tp.features, tp.quality_level, tp.min_distance_px,
                                        cv::noArray(), tp.block_size);
                if (!p0.empty()) cv::calcOpticalFlowPyrLK(prev, grey, p0, p1, status, err, win, tp.lk_levels);
            }
            prev = grey;
            if (&img != &images.front()) bare.push_back(since(t0));
        }
        track.clear();
        auto tracker = ers::tracking::make_tracker(*m, tp);
        for (std::size_t i = 0; i < images.size(); ++i) {
            const auto t0 = now();
            tracker->process(images[i]);
            if (i > 0) track.push_back(since(t0));
        }
    }
    // 3. The recogniser alone, then its steps one by one on the same frames (the split): grey conversion,
    // the cascade search (resize, detectMultiScale and its grouping, the gate), and on the strongest
    // detection the ROI vector, the PCA projection and the hierarchical SVM (recognize() without a verifier
    // does exactly these).
    std::vector<double> recognize, grey_ms, detect_ms, vector_ms, pca_ms, svm_ms, no_votes_ms, votes_ms;
    std::string recognizer_note;
    std::string
        detector;  // ObstacleRecognizer::detector(): "opencv" (the default) or "own" (ERS_CASCADE=own)
    {
        const std::string dir = models.empty() ? ers::resource_path("models/obstacles") : models;
        auto rec = ers::recognition::ObstacleRecognizer::load(dir);
        if (rec) detector = rec->detector();
        auto bundle = ers::recognition::ModelBundle::load(dir);
        if (rec && bundle) {
            // The stream call, as the pipeline makes it (the bundle's track_every applies; 0: recognize()).
            ers::recognition::RecognizerStream stream;
            for (std::size_t i = 0; i < images.size(); ++i) {
                const auto t0 = now();
                rec->recognize(images[i], views[i], stream);
                recognize.push_back(since(t0));
            }
            // The votes (classify_votes, verifier_votes): the same stream call with both 0, per frame the
            // difference (only when the bundle votes).
            const auto& params = rec->params();
            if (params.classify_votes > 0 || params.verifier_votes > 0) {
                auto rec0 = ers::recognition::ObstacleRecognizer::load(dir);
                if (rec0) {
                    auto p0 = params;
                    p0.classify_votes = 0;
                    p0.verifier_votes = 0;
                    rec0->set_params(p0);
                    ers::recognition::RecognizerStream stream0;
                    for (std::size_t i = 0; i < images.size(); ++i) {
                        const auto t0 = now();
                        rec0->recognize(images[i], views[i], stream0);
                        no_votes_ms.push_back(since(t0));
                        votes_ms.push_back(recognize[i] - no_votes_ms.back());
                    }
                }
            }
            for (std::size_t i = 0; i < images.size(); ++i) {
                auto t0 = now();
                cv::Mat grey;
                cv::cvtColor(images[i], grey, cv::COLOR_BGR2GRAY);
                grey_ms.push_back(since(t0));
                t0 = now();
                const auto found = rec->detect(grey, views[i]);
                detect_ms.push_back(since(t0));
                if (found.empty()) continue;
                t0 = now();
                const cv::Mat v = bundle->pca.vector_of(grey, found.front().box);
                vector_ms.push_back(since(t0));
                t0 = now();
                const cv::Mat x = bundle->pca.project(v);
                pca_ms.push_back(since(t0));
                t0 = now();
                // Stage 2's row-profile block (session 10) is made when stage 2 is reached, as recognize()
                // does (session 22: without a view decider's HOG, which recognize() makes once, after the
                // vote).
                bundle->svm.predict(x, [&] { return bundle->stage2_block(grey, found.front().box); });
                svm_ms.push_back(since(t0));
            }
        } else {
            recognizer_note = rec ? bundle.error().what() : rec.error().what();
        }
    }
    // 4. The whole pipeline on the same frames (tracking, recognition, fusion, decision): with the recogniser
    // on every frame (k = 1, `pipeline_ms`), on every k-th (--recognize-every), and without it (what the
    // pipeline costs besides the recogniser). Each pipeline is fresh; the fusion stage's own share is timed
    // by the pipeline (FrameResult::ms.fuse_ms, wall clock).
    struct PipelineRun {
        std::vector<double> total, fuse;
    };
    auto run_pipeline = [&](int k, bool recognition) -> std::optional<PipelineRun> {
        ers::pipeline::PipelineParams pp;
        pp.tracker_method = *m;
        pp.tracker.features = features;
        pp.models_dir = models;
        pp.require_models = false;
        pp.recognize_every = k;
        pp.recognition_enabled = recognition;
        auto p = ers::pipeline::Pipeline::open(spec, pp);
        if (!p) {
            std::cerr << "ers bench: " << p.error().what() << "\n";
            return std::nullopt;
        }
        PipelineRun run;
        for (std::size_t i = 0; i < images.size(); ++i) {
            const auto t0 = now();
            const auto r = (*p)->process(images[i], truths[i].t, truths[i]);
            if (i > 0) run.total.push_back(since(t0)), run.fuse.push_back(r.ms.fuse_ms);
        }
        return run;
    };
    const auto every_frame = run_pipeline(1, true);
    const auto every_k = run_pipeline(every, true);
    const auto no_recognition = run_pipeline(1, false);
    if (!every_frame || !every_k || !no_recognition) return 2;
    const std::vector<double>& whole = every_frame->total;
    const Stat b = stat(bare), t = stat(track), r = stat(recognize), p = stat(whole);
    const Stat pk = stat(every_k->total), pn = stat(no_recognition->total), fu = stat(every_frame->fuse);
    const double ratio = t.median / b.median;
    if (json) {
        ers::Json j = ers::Json::object();
        j["size"] = size_text;
        j["bare_lk_ms"] = b.median;
        j["track_ms"] = t.median;
        j["recognize_ms"] = ers::Json::number_or_null(r.median);
        j["pipeline_ms"] = p.median;  // recogniser on every frame (k = 1)
        j["track_over_bare"] = ratio;
        j["pipeline_p90_ms"] = p.p90;
        j["recognize_every"] = every;
        j["pipeline_every_k_ms"] = pk.median;  // recogniser on every k-th frame
        j["pipeline_every_k_p90_ms"] = pk.p90;
        j["pipeline_mean_ms"] = p.mean;
        j["pipeline_every_k_mean_ms"] = pk.mean;
        j["pipeline_no_recognition_ms"] = pn.median;  // tracker + fusion + the pipeline's own work
        j["fuse_ms"] = fu.median;                     // fusion stage, wall clock, k = 1
        j["fuse_p90_ms"] = fu.p90;
        j["recognize_p90_ms"] = ers::Json::number_or_null(r.p90);
        j["recognize_over_bare"] = ers::Json::number_or_null(r.median / b.median);
        j["recognize_detector"] = detector;
        // The recogniser's split (medians; the classifier steps over the frames with a detection).
        j["recognize_grey_ms"] = ers::Json::number_or_null(stat(grey_ms).median);
        j["recognize_detect_ms"] = ers::Json::number_or_null(stat(detect_ms).median);
        j["recognize_detect_p90_ms"] = ers::Json::number_or_null(stat(detect_ms).p90);
        j["recognize_vector_ms"] = ers::Json::number_or_null(stat(vector_ms).median);
        j["recognize_pca_ms"] = ers::Json::number_or_null(stat(pca_ms).median);
        j["recognize_svm_ms"] = ers::Json::number_or_null(stat(svm_ms).median);
        j["recognize_no_votes_ms"] = ers::Json::number_or_null(stat(no_votes_ms).median);
        j["recognize_votes_ms"] = ers::Json::number_or_null(stat(votes_ms).median);
        j["clock"] = wall ? "wall" : "thread_cpu";
        std::cout << j.dump(4) << "\n";
        return 0;
    }
    std::printf("ers bench: %s, %zu frames of sim:%s, tracker %s with %d features, one core, %s\n",
                size_text.c_str(), images.size(), scenario.c_str(), method.c_str(), features,
                wall ? "wall clock" : "thread CPU time");
    std::printf("%-28s %10s %10s %10s\n", "stage", "median ms", "p90 ms", "mean ms");
    std::printf("%-28s %10.2f %10.2f %10.2f\n", "bare goodFeatures+LK", b.median, b.p90, b.mean);
    std::printf("%-28s %10.2f %10.2f %10.2f\n", "tracker", t.median, t.p90, t.mean);
    if (recognize.empty())
        std::printf("%-28s %10s %10s %10s   (%s)\n", "recogniser", "-", "-", "-", recognizer_note.c_str());
    else {
        std::printf("%-28s %10.2f %10.2f %10.2f   (%.2f x bare)\n", "recogniser", r.median, r.p90, r.mean,
                    r.median / b.median);
        auto row = [](const char* name, const std::vector<double>& v, const char* note) {
            const Stat s = stat(v);
            std::printf("%-28s %10.3f %10.3f %10.3f%s\n", name, s.median, s.p90, s.mean, note);
        };
        row("  grey conversion", grey_ms, "");
        const std::string detector_note =
            "   (" + detector + (detector == "own" ? ": ERS_CASCADE=own" : ": detectMultiScale") + ")";
        row("  detection (cascade)", detect_ms, detector_note.c_str());
        char note[64];
        std::snprintf(note, sizeof note, "   (%zu frames with a detection)", vector_ms.size());
        row("  ROI vector", vector_ms, note);
        row("  PCA projection", pca_ms, "");
        row("  SVM stages", svm_ms, "");
        if (!votes_ms.empty()) {
            row("  without the votes", no_votes_ms, "");
            row("  votes", votes_ms, "   (per frame: recogniser - without)");
        }
    }
    std::printf("%-28s %10.2f %10.2f %10.2f\n", "whole pipeline, k = 1", p.median, p.p90, p.mean);
    char label[64];
    std::snprintf(label, sizeof label, "whole pipeline, k = %d", static_cast<int>(every));
    std::printf("%-28s %10.2f %10.2f %10.2f\n", label, pk.median, pk.p90, pk.mean);
    std::printf("%-28s %10.2f %10.2f %10.2f\n", "pipeline, no recogniser", pn.median, pn.p90, pn.mean);
    std::printf("%-28s %10.2f %10.2f %10.2f   (wall clock, inside the k = 1 run)\n", "  fusion stage",
                fu.median, fu.p90, fu.mean);
    std::printf("k: the recogniser runs on every k-th frame and its answer is reused in between\n");
    std::printf("tracker / bare = %.2f\n", ratio);
    return 0;
}

}  // namespace

ERS_COMMAND(bench, "bench", "ms per frame: bare LK baseline, tracker, recogniser, whole pipeline (one core)",
            run_bench);
