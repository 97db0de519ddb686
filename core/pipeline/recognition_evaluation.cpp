#include "pipeline/recognition_evaluation.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <sstream>

#include "pipeline/sim_camera_view.hpp"
#include "recognition/cascade_xml.hpp"
#include "recognition/haar_cascade_trainer.hpp"
#include "recognition/model_bundle.hpp"
#include "recognition/training_samples.hpp"
#include "sim/materials.hpp"
#include "sim/robot.hpp"
#include "sim/scenario.hpp"

namespace ers::pipeline {

using recognition::LabelledFrame;
using recognition::ObstacleClass;

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

cv::Rect roi_of(const sim::ObstacleTruth& t) {
    return {t.roi[0], t.roi[1], t.roi[2], t.roi[3]};
}

cv::Mat keep(const cv::Mat& bgr, bool grey) {
    if (!grey) return bgr.clone();
    cv::Mat g;
    cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
    return g;
}

// Frames of one scenario draw that show `want` (None: obstacle-free).
std::vector<LabelledFrame> frames_of_draw(const std::string& scenario, std::uint64_t seed, ObstacleClass want,
                                          const SimulatedFramesParams& p) {
    std::vector<LabelledFrame> out;
    auto s = sim::load_scenario(scenario, seed);
    if (!s) return out;
    if (p.vary_camera) {
        std::mt19937_64 rng(seed ^ 0x5bd1e995ull);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        s->mount.height_m *= 1.0 + (u(rng) > 0 ? 0.25 : 0.2) * std::abs(u(rng));
        s->mount.pitch_deg += 6.0 * u(rng);
        s->mount.hfov_deg = 57.0 + 7.0 * u(rng);
    }
    if (want == ObstacleClass::Slope && p.slope_lined > 0) {  // training only: the evaluation never sets it
        sim::Rng rng(seed, 0x11edULL);
        sim::line_slopes(s->scene, rng, p.slope_lined);
    }
    sim::SimulatedRobot robot(std::move(*s), p.size, seed);
    // A rendered frame joins the set when it shows `want` (an obstacle's ROI of at least 8 x 8 px).
    auto take = [&](const auto& f) {
        const ObstacleClass c = f.truth.obstacle.cls;
        if (c != want) return;
        const cv::Rect roi = roi_of(f.truth.obstacle);
        if (want != ObstacleClass::None && roi.area() < 64) return;
        out.push_back({keep(f.image, p.grey), c, want == ObstacleClass::None ? cv::Rect() : roi});
    };
    if (p.phase_frames > 0) {
        std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ull);
        std::vector<int> at(static_cast<std::size_t>(std::max(1, p.frames_per_draw)));
        for (int& a : at) a = static_cast<int>(rng() % static_cast<std::uint64_t>(p.phase_frames));
        std::sort(at.begin(), at.end());
        at.erase(std::unique(at.begin(), at.end()), at.end());
        const double fps = robot.scenario().fps;  // frame i is at t = i / fps
        int next = 0;                             // the frame next_frame() gives
        for (int a : at) {
            if (a > next) robot.advance_to((a - 0.5) / fps);
            take(robot.next_frame());
            next = a + 1;
        }
        return out;
    }
    if (p.walk_offset_frames > 0) {
        std::mt19937_64 rng(seed ^ 0x2545f4914f6cdd1dull);
        const int skip = static_cast<int>(rng() % static_cast<std::uint64_t>(p.walk_offset_frames));
        for (int i = 0; i < skip; ++i) robot.next_frame();
    }
    const int total = p.frames_per_draw * std::max(1, p.frame_step);
    for (int i = 0; i < total; ++i) {
        auto f = robot.next_frame();
        if (i % std::max(1, p.frame_step) == 0) take(f);
    }
    return out;
}

}  // namespace

std::vector<LabelledFrame> simulated_training_frames(const SimulatedFramesParams& p) {
    struct Want {
        ObstacleClass cls;
        int count;
    };
    const int background = p.background > 0 ? p.background : (p.background < 0 ? 0 : 2 * p.per_class);
    const std::vector<Want> wants{{ObstacleClass::Wall, p.per_class},
                                  {ObstacleClass::Stairs, p.per_class},
                                  {ObstacleClass::Slope, p.per_class},
                                  {ObstacleClass::None, background}};
    std::vector<LabelledFrame> all;
    std::uint64_t draw = 0;
    for (const Want& w : wants) {
        std::vector<LabelledFrame> got;
        // Batches of draws in parallel; results kept in draw order, so the set does not depend on threads.
        for (int round = 0; round < 8 && static_cast<int>(got.size()) < w.count; ++round) {
            const int missing = w.count - static_cast<int>(got.size());
            const int draws = std::max(1, (missing + p.frames_per_draw - 1) / p.frames_per_draw * 5 / 4 + 1);
            std::vector<std::vector<LabelledFrame>> per(static_cast<std::size_t>(draws));
            recognition::parallel_chunks(draws, p.threads, [&](int b, int e) {
                for (int k = b; k < e; ++k) {
                    const std::uint64_t d = draw + static_cast<std::uint64_t>(k);
                    const auto& bg = p.background_scenarios;
                    const std::string name = w.cls == ObstacleClass::Wall     ? "wall-ahead"
                                             : w.cls == ObstacleClass::Stairs ? "stairs-ahead"
                                             : w.cls == ObstacleClass::Slope  ? "slope-ahead"
                                             : bg.empty() ? (d % 2 == 0 ? "open-floor" : "people-crossing")
                                                          : bg[static_cast<std::size_t>(d % bg.size())];
                    per[static_cast<std::size_t>(k)] =
                        frames_of_draw(name, p.seed * 1000000ull + p.draw_offset + d, w.cls, p);
                }
            });
            draw += static_cast<std::uint64_t>(draws);
            for (auto& v : per)
                for (auto& f : v)
                    if (static_cast<int>(got.size()) < w.count) got.push_back(std::move(f));
        }
        for (auto& f : got) all.push_back(std::move(f));
    }
    return all;
}

std::vector<LabelledFrame> frames_from_dataset(const sim::Dataset& d, bool grey) {
    std::vector<LabelledFrame> out;
    out.reserve(d.frames.size());
    for (const auto& f : d.frames) {
        if (f.image.empty()) continue;
        LabelledFrame l;
        l.image = f.image.channels() == 3 ? keep(f.image, grey) : f.image.clone();
        l.cls = f.cls;
        l.roi = l.cls == ObstacleClass::None ? cv::Rect() : f.roi;
        out.push_back(std::move(l));
    }
    return out;
}

Result<std::vector<RecognitionEvalRow>> run_recognition_evaluation(
    const RecognitionEvalParams& p, const std::function<void(const std::string&)>& log) {
    namespace fs = std::filesystem;
    if (p.training_frames.empty() && p.bundle_dir.empty()) return Error{"no training frames", "training"};
    if (p.work_dir.empty()) return Error{"no work directory", "work_dir"};
    std::error_code ec;
    fs::create_directories(p.work_dir, ec);
    if (ec) return Error{"cannot create directory: " + ec.message(), p.work_dir};
    auto say = [&](const std::string& s) {
        if (log) log(s);
    };

    // 1. Train every configuration: one cascade per window, one head per (components, kernel); or score the
    //    given bundle only.
    std::vector<RecognitionEvalRow> rows;
    std::vector<std::string> dirs;
    if (!p.bundle_dir.empty()) {
        auto b = recognition::ModelBundle::load(p.bundle_dir);
        if (!b) return b.error();
        RecognitionEvalRow row;
        row.window = b->window.width;
        row.components = b->pca.components();
        auto k = recognition::svm_kernel_from_string(b->manifest.at("kernel").as_string());
        row.kernel = k ? *k : recognition::SvmKernel::Rbf;
        rows.push_back(row);
        dirs.push_back(p.bundle_dir);
    }
    for (int window : (p.bundle_dir.empty() ? p.windows : std::vector<int>{})) {
        recognition::ObstacleTrainingParams tp = p.training;
        tp.window = window;
        if (p.threads > 0) tp.threads = p.threads;
        auto t0 = Clock::now();
        auto cascade = recognition::train_roi_cascade(p.training_frames, tp, say);
        if (!cascade) return cascade.error();
        char name[64];
        std::snprintf(name, sizeof name, "cascade-w%d.xml", window);
        const std::string cascade_path = (fs::path(p.work_dir) / name).string();
        if (auto st = recognition::write_cascade_xml(cascade->cascade, cascade_path); !st) return st.error();
        say("window " + std::to_string(window) + ": cascade trained in " + std::to_string(seconds_since(t0)) +
            " s");
        cv::CascadeClassifier cc;
        if (!cc.load(cascade_path)) return Error{"OpenCV cannot load the cascade", cascade_path};
        const auto samples = recognition::classifier_samples(p.training_frames, cc, tp);
        for (int comps : p.components) {
            for (recognition::SvmKernel k : p.kernels) {
                tp.components = comps;
                tp.roi_side = 0;
                tp.kernel = k;
                auto t1 = Clock::now();
                auto head = recognition::train_classifier_head(p.training_frames, samples, tp);
                if (!head) return head.error();
                std::snprintf(name, sizeof name, "w%d-pc%d-%s", window, comps, recognition::to_string(k));
                const std::string dir = (fs::path(p.work_dir) / name).string();
                fs::create_directories(dir, ec);
                fs::copy_file(cascade_path, recognition::bundle_path(dir, recognition::bundle_file::kCascade),
                              fs::copy_options::overwrite_existing, ec);
                if (ec) return Error{"cannot copy the cascade: " + ec.message(), dir};
                Json m = Json::object();
                m["format"] = "ers-obstacle-bundle-1";
                m["window"] = window;
                m["components"] = comps;
                m["roi_side"] = head->pca.side();
                m["vector"] = recognition::to_string(head->pca.spec().kind);
                m["kernel"] = recognition::to_string(k);
                m["note"] = "Table 2 evaluation configuration (ers eval recognition)";
                m["detection"] = tp.detection.to_json();
                if (auto st = recognition::save_bundle_parts(dir, head->pca, head->svm, m); !st)
                    return st.error();
                RecognitionEvalRow row;
                row.window = window;
                row.components = comps;
                row.kernel = k;
                row.train_seconds = seconds_since(t1);
                rows.push_back(row);
                dirs.push_back(dir);
                say(std::string("trained ") + name + " (" + head->svm.describe_wall_stage() + " | " +
                    head->svm.describe_stairs_stage() + ")");
            }
        }
    }

    // 2. Held-out streams, rendered once, every configuration on every frame; one recogniser set per thread,
    //    OpenCV single-threaded so that ms/frame is one core's time.
    struct Job {
        std::string scenario;
        std::uint64_t seed;
    };
    std::vector<Job> jobs;
    const char* scenarios[] = {"wall-ahead", "slope-ahead", "stairs-ahead"};
    for (int c = 0; c < 3; ++c)
        for (int i = 0; i < p.streams_per_class; ++i)
            jobs.push_back(
                {scenarios[c], 900000000ull + p.seed * 1000ull + static_cast<std::uint64_t>(c * 100 + i)});
    for (int i = 0; i < p.none_streams; ++i)
        jobs.push_back({i % 2 == 0 ? "open-floor" : "people-crossing",
                        900000000ull + p.seed * 1000ull + static_cast<std::uint64_t>(300 + i)});
    const int threads = p.threads > 0 ? p.threads : std::max(1, cv::getNumberOfCPUs());
    const int cv_threads = cv::getNumThreads();
    cv::setNumThreads(1);
    std::mutex mu;
    std::vector<recognition::ClassAccuracy> acc(rows.size()), oracle(rows.size());
    std::vector<int> missed(rows.size(), 0);
    std::string load_error;
    int done = 0;
    recognition::parallel_chunks(static_cast<int>(jobs.size()), threads, [&](int b, int e) {
        std::vector<recognition::ObstacleRecognizer> recs;
        for (const auto& d : dirs) {
            auto r = p.bundle_dir.empty() ? recognition::ObstacleRecognizer::load(d, p.training.detection)
                                          : recognition::ObstacleRecognizer::load(d);
            if (!r) {
                std::lock_guard<std::mutex> lock(mu);
                load_error = r.error().what();
                return;
            }
            recs.push_back(std::move(*r));
        }
        std::vector<recognition::ClassAccuracy> local(rows.size()), local_oracle(rows.size());
        std::vector<int> local_missed(rows.size(), 0);
        for (int j = b; j < e; ++j) {
            auto s = sim::load_scenario(jobs[static_cast<std::size_t>(j)].scenario,
                                        jobs[static_cast<std::size_t>(j)].seed);
            if (!s) continue;
            sim::SimulatedRobot robot(std::move(*s), {320, 240}, jobs[static_cast<std::size_t>(j)].seed);
            SimCameraView views(robot);  // the base-row gate's pose, as the pipeline gives it
            // One stream state per recogniser: the frames go in stream order (temporal search, track_every).
            std::vector<recognition::RecognizerStream> streams(recs.size());
            for (int f = 0; f < p.frames_per_stream; ++f) {
                auto frame = robot.next_frame();
                const recognition::CameraView view = views.at(frame.truth.t);
                const ObstacleClass truth = frame.truth.obstacle.cls;
                for (std::size_t k = 0; k < recs.size(); ++k) {
                    auto r = recs[k].recognize(frame.image, view, streams[k]);
                    auto& a = local[k];
                    a.frames[static_cast<int>(truth)]++;
                    a.confusion[static_cast<int>(truth)][static_cast<int>(r.cls)]++;
                    if (r.cls == truth) a.correct[static_cast<int>(truth)]++;
                    a.total_ms += r.ms;
                    if (truth != ObstacleClass::None && !r.detected) local_missed[k]++;
                    if (p.oracle_roi && truth != ObstacleClass::None) {
                        const cv::Rect roi = roi_of(frame.truth.obstacle);
                        if (roi.area() <= 0) continue;
                        const cv::Rect sq = recognition::context_square(roi, frame.image.size());
                        // session 22: with its view rule, as recognize() decides its class box
                        auto o = recs[k].apply_view_rule(frame.image, sq, recs[k].classify(frame.image, sq));
                        o = recs[k].apply_outline_rule(frame.image, sq, o);
                        auto& q = local_oracle[k];
                        q.frames[static_cast<int>(truth)]++;
                        q.confusion[static_cast<int>(truth)][static_cast<int>(o.cls)]++;
                        if (o.cls == truth) q.correct[static_cast<int>(truth)]++;
                    }
                }
            }
            std::lock_guard<std::mutex> lock(mu);
            ++done;
            if (log) log("stream " + std::to_string(done) + "/" + std::to_string(jobs.size()) + " done");
        }
        std::lock_guard<std::mutex> lock(mu);
        auto merge = [](recognition::ClassAccuracy& into, const recognition::ClassAccuracy& from) {
            for (int t = 0; t < 4; ++t) {
                into.frames[t] += from.frames[t];
                into.correct[t] += from.correct[t];
                for (int q = 0; q < 4; ++q) into.confusion[t][q] += from.confusion[t][q];
            }
            into.total_ms += from.total_ms;
        };
        for (std::size_t k = 0; k < local.size(); ++k) {
            merge(acc[k], local[k]);
            merge(oracle[k], local_oracle[k]);
            missed[k] += local_missed[k];
        }
    });
    cv::setNumThreads(cv_threads);
    if (!load_error.empty()) return Error{load_error, "bundle"};
    for (std::size_t k = 0; k < rows.size(); ++k) {
        rows[k].accuracy = acc[k];
        rows[k].oracle = oracle[k];
        rows[k].missed = missed[k];
        rows[k].ms_per_frame = acc[k].mean_ms();
    }
    return rows;
}

namespace {
std::string pct(const recognition::ClassAccuracy& a, ObstacleClass c) {
    if (a.frames[static_cast<int>(c)] == 0) return "-";
    char b[16];
    std::snprintf(b, sizeof b, "%.1f", 100.0 * a.accuracy(c));
    return b;
}
const char* kernel_name(recognition::SvmKernel k) {
    return k == recognition::SvmKernel::Linear ? "linear"
           : k == recognition::SvmKernel::Poly ? "polynomial"
                                               : "RBF";
}
}  // namespace

std::string table2_markdown(const std::vector<RecognitionEvalRow>& rows) {
    std::ostringstream o;
    o << "| Ada_win_size | num_PC | SVM_kernel | wall (%) | slope (%) | stairs (%) | none (%) | time (ms) "
         "|\n";
    o << "|---|---|---|---|---|---|---|---|\n";
    double sw = 0, ss = 0, st = 0, sn = 0, sm = 0;
    for (const auto& r : rows) {
        char ms[16];
        std::snprintf(ms, sizeof ms, "%.2f", r.ms_per_frame);
        o << "| " << r.window << "x" << r.window << " | " << r.components << " | " << kernel_name(r.kernel)
          << " | " << pct(r.accuracy, ObstacleClass::Wall) << " | " << pct(r.accuracy, ObstacleClass::Slope)
          << " | " << pct(r.accuracy, ObstacleClass::Stairs) << " | " << pct(r.accuracy, ObstacleClass::None)
          << " | " << ms << " |\n";
        sw += r.accuracy.accuracy(ObstacleClass::Wall);
        ss += r.accuracy.accuracy(ObstacleClass::Slope);
        st += r.accuracy.accuracy(ObstacleClass::Stairs);
        sn += r.accuracy.accuracy(ObstacleClass::None);
        sm += r.ms_per_frame;
    }
    if (!rows.empty()) {
        const double n = static_cast<double>(rows.size());
        char b[200];
        std::snprintf(b, sizeof b, "| average | | | %.2f | %.2f | %.2f | %.2f | %.2f |\n", 100 * sw / n,
                      100 * ss / n, 100 * st / n, 100 * sn / n, sm / n);
        o << b;
        const auto& a = rows.front().accuracy;
        o << "\nFrames per truth class: wall " << a.frames[1] << ", slope " << a.frames[3] << ", stairs "
          << a.frames[2] << ", none " << a.frames[0] << ".\n";
    }
    return o.str();
}

std::string table2_csv(const std::vector<RecognitionEvalRow>& rows) {
    std::ostringstream o;
    o << "window,components,kernel,wall_accuracy,slope_accuracy,stairs_accuracy,none_accuracy,ms_per_frame,"
         "wall_frames,slope_frames,stairs_frames,none_frames,train_seconds\n";
    for (const auto& r : rows) {
        char b[320];
        std::snprintf(b, sizeof b, "%d,%d,%s,%.4f,%.4f,%.4f,%.4f,%.3f,%d,%d,%d,%d,%.1f\n", r.window,
                      r.components, recognition::to_string(r.kernel),
                      r.accuracy.accuracy(ObstacleClass::Wall), r.accuracy.accuracy(ObstacleClass::Slope),
                      r.accuracy.accuracy(ObstacleClass::Stairs), r.accuracy.accuracy(ObstacleClass::None),
                      r.ms_per_frame, r.accuracy.frames[1], r.accuracy.frames[3], r.accuracy.frames[2],
                      r.accuracy.frames[0], r.train_seconds);
        o << b;
    }
    return o.str();
}

}  // namespace ers::pipeline
