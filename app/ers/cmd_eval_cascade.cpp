// `ers eval cascade`: the recogniser's ROI detector alone (cascade.xml + the manifest's "detection") on
// held-out simulated streams (the seeds of `ers eval recognition`): obstacle frames whose strongest
// detection overlaps the truth, obstacle-free frames with no detection, streams with no hit at all, and
// the detection's CPU time per frame on one thread. No PCA or SVM is needed, so a cascade trained with
// `ers train --cascade-only` can be scored in a minute.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "command.hpp"
#include "common/json.hpp"
#include "common/resources.hpp"
#include "frame_record.hpp"
#include "fusion/camera_distance.hpp"
#include "options.hpp"
#include "recognition/cascade_xml.hpp"
#include "recognition/haar_cascade_trainer.hpp"
#include "recognition/model_bundle.hpp"
#include "recognition/obstacle_evidence.hpp"
#include "recognition/obstacle_recognizer.hpp"
#include "recognition/training_samples.hpp"
#include "sim/robot.hpp"
#include "sim/scenario.hpp"

namespace {

using namespace ers;
using recognition::ObstacleClass;
namespace fs = std::filesystem;

double thread_cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

using recognition::overlap_of_smaller;
struct StreamResult {
    std::string scenario;
    std::uint64_t seed = 0;
    ObstacleClass cls = ObstacleClass::None;  // the stream's category (None: obstacle-free stream)
    int frames[4] = {0, 0, 0, 0};             // by truth class
    int hit = 0;  // obstacle frames whose strongest detection overlaps the truth (>= 0.5 of the smaller)
    int loose_hit = 0;  // ... overlaps it by >= 0.25 of the smaller (a wall's base square is half floor)
    int any_hit = 0;    // obstacle frames where some detection overlaps the truth
    int missed = 0;     // obstacle frames with no detection at all
    int clean = 0;      // obstacle-free frames with no detection
    double cpu_ms = 0, wall_ms = 0;
    int timed = 0;
    // --window-stats: the windows detectMultiScale scans whose box overlaps the truth ROI by >= 0.5 of
    // the smaller box (obstacle frames only).
    long long on_truth = 0;          // such windows
    long long flat = 0;              // ... rejected by HaarEvaluator::setWindow (std dev <= 10 grey levels)
    long long passed = 0;            // ... accepted by every stage
    std::vector<float> stds;         // their grey-level standard deviations (norm rect)
    std::vector<long long> depth;    // [k]: valid windows rejected by stage k; last: passed all
    std::vector<float> square_stds;  // std dev of the truth context square's own detector window
};

// The windows of `grey` that detect_obstacles() would scan (same resize, pyramid, steps and sizes) whose
// frame box overlaps `roi` by >= 0.5 of the smaller box: their standard deviation as HaarEvaluator sees it
// and how deep into the cascade they get.
void window_stats(const recognition::HaarCascade& cascade, const cv::Mat& frame_grey,
                  const recognition::RecognizerParams& p, const cv::Rect& roi, StreamResult& r) {
    const recognition::SearchImage si = recognition::search_image(frame_grey, p);  // as detect_obstacles
    const cv::Mat& grey = si.normalised;
    const cv::Mat& searched = si.image;
    const double back = si.back, k = si.k;
    const int min_side = p.min_size_px > 0 ? static_cast<int>(std::lround(p.min_size_px * k)) : 0;
    const int max_side = p.max_size_px > 0 ? static_cast<int>(std::lround(p.max_size_px * k)) : 0;
    const cv::Size w = cascade.window;
    const cv::Rect nr = recognition::norm_rect(w);
    const double area = nr.area();
    if (r.depth.empty()) r.depth.assign(cascade.stages.size() + 1, 0);
    for (const auto& l :
         recognition::build_pyramid(searched, w, std::max(1.01, p.scale_factor), cv::Size(min_side, min_side),
                                    cv::Size(max_side, max_side))) {
        const int* sum = l.sum.ptr<int>();
        const int step = static_cast<int>(l.sum.step1());
        const double* sq = l.sqsum.ptr<double>();
        const int qstep = static_cast<int>(l.sqsum.step1());
        for (int y = 0; y + w.height < l.sum.rows; y += l.ystep) {
            for (int x = 0; x + w.width < l.sum.cols; x += l.ystep) {
                const double f = l.scale * back;
                const cv::Rect box(cvRound(x * f), cvRound(y * f), cvRound(w.width * f),
                                   cvRound(w.height * f));
                if (overlap_of_smaller(box, roi) < 0.5) continue;
                const int* pp = sum + y * step + x;
                const int s = recognition::rect_sum(pp, step, nr);
                const double* q = sq + y * qstep + x;
                const double qs = q[nr.y * qstep + nr.x] - q[nr.y * qstep + nr.x + nr.width] -
                                  q[(nr.y + nr.height) * qstep + nr.x] +
                                  q[(nr.y + nr.height) * qstep + nr.x + nr.width];
                const double var = qs / area - (s / area) * (s / area);
                r.stds.push_back(static_cast<float>(std::sqrt(std::max(0.0, var))));
                ++r.on_truth;
                bool ok = false;
                const float nf = recognition::window_norm_factor(s, static_cast<unsigned>(qs), area, &ok);
                if (!ok) {
                    ++r.flat;
                    continue;
                }
                const int e = cascade.evaluate(pp, step, nf);
                if (e == 1) {
                    ++r.passed;
                    r.depth.back()++;
                } else {
                    r.depth[static_cast<std::size_t>(-e)]++;
                }
            }
        }
    }
    const cv::Rect sq = recognition::context_square(roi, grey.size());
    cv::Mat win = recognition::detector_window(grey, sq, w.width);
    cv::Scalar mean, dev;
    cv::meanStdDev(win(nr), mean, dev);
    r.square_stds.push_back(static_cast<float>(dev[0]));
}

// The lowest row of `box` (frame pixels) whose mean vertical-gradient magnitude across the box is at least
// `share` of the box's strongest row: where the lowest strong horizontal edge (an obstacle's base on the
// floor, or the horizon when it is the only edge) lies.
int lowest_edge_row(const cv::Mat& grey, const cv::Rect& box, double share) {
    const cv::Rect b = box & cv::Rect(0, 1, grey.cols, grey.rows - 2);
    if (b.area() <= 0) return -1;
    std::vector<double> prof(static_cast<std::size_t>(b.height), 0.0);
    for (int y = b.y; y < b.y + b.height; ++y) {
        const uchar* up = grey.ptr<uchar>(y - 1);
        const uchar* dn = grey.ptr<uchar>(y + 1);
        double acc = 0;
        for (int x = b.x; x < b.x + b.width; ++x) acc += std::abs(int(dn[x]) - int(up[x]));
        prof[static_cast<std::size_t>(y - b.y)] = acc / b.width;
    }
    const double top = *std::max_element(prof.begin(), prof.end());
    if (!(top > 0)) return -1;
    for (int i = b.height - 1; i >= 0; --i)
        if (prof[static_cast<std::size_t>(i)] >= share * top) return b.y + i;
    return -1;
}

float quantile(std::vector<float> v, double q) {
    if (v.empty()) return 0.f;
    const auto k = static_cast<std::size_t>(q * (v.size() - 1));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    return v[k];
}

int run_eval_cascade(const std::vector<std::string>& args) {
    cli::Options opts("ers eval cascade",
                      "Scores the obstacle ROI detector alone (a bundle's cascade.xml with its manifest "
                      "\"detection\" settings) on held-out simulated streams: obstacle frames whose "
                      "strongest detection overlaps the truth, obstacle-free frames with no detection, "
                      "and detection CPU ms per frame on one thread.");
    auto& models =
        opts.add_string("models", "", "bundle directory (cascade.xml, manifest.json); default: the shipped");
    auto& streams = opts.add_int("streams", 3, "held-out streams per obstacle category");
    auto& frames = opts.add_int("frames", 60, "frames per stream");
    auto& none_streams = opts.add_int("none-streams", -1, "obstacle-free streams (-1: as --streams)");
    auto& seed = opts.add_int("seed", 1, "held-out streams use seeds 900000000 + seed x 1000 + ...");
    auto& threads = opts.add_int("threads", 2, "worker threads (one stream each; OpenCV on one thread)");
    auto& size = opts.add_string("size", "320x240", "rendered frame size WxH");
    auto& scale = opts.add_double("scale-factor", 0, "override detection scale_factor (> 1)");
    auto& neighbours = opts.add_int("min-neighbors", -1, "override detection min_neighbors");
    auto& min_size = opts.add_int("min-size", -1, "override detection min_size_px (reference-height pixels)");
    auto& max_size = opts.add_int("max-size", -1, "override detection max_size_px");
    auto& reference = opts.add_int("reference-height", -1, "override detection reference_height");
    auto& gate = opts.add_int("min-centre-row", -1, "override detection min_centre_row_px (the row gate)");
    auto& gate_pose = opts.add_string(
        "gate", "telemetry",
        "camera view for the base-row gate: telemetry (the head's attitude estimate, as the pipeline "
        "gives it), truth (the simulator's camera pose), mount (the fixed mounting pitch) or off");
    auto& gate_distance =
        opts.add_double("gate-distance", -1, "override detection gate_distance_m (0: no base-row gate)");
    auto& gate_fraction =
        opts.add_double("gate-fraction", -1,
                        "override detection gate_box_fraction (the box row taken as the obstacle's base)");
    auto& contrast = opts.add_string(
        "contrast", "",
        "override detection contrast (none, equalize, clahe, stretch: as the cascade was trained)");
    auto& invert = opts.add_flag("invert", "diagnosis: search the inverted grey frame (255 - grey)");
    auto& dump = opts.add_string("dump", "", "write every 10th wrong frame with its boxes to this directory");
    auto& frames_jsonl = opts.add_string(
        "frames-jsonl", "",
        "write one JSON line per frame (stream, frame, truth class and roi, gate row, boxes) to this file");
    auto& edge_gate = opts.add_double(
        "edge-gate", 0,
        "experiment: drop boxes whose lowest strong horizontal edge (rows >= this share of the box's "
        "strongest, e.g. 0.5) lies above the base-row gate row (0: off)");
    auto& json = opts.add_string("json", "", "also write the summary as one JSON object to this file");
    auto& stats = opts.add_flag(
        "window-stats",
        "diagnosis: per stream, the scanned windows on the truth ROI (>= 0.5 of the smaller box): their grey "
        "standard deviation (HaarEvaluator rejects <= 10), how many pass every stage, where the rest stop");
    if (int rc = opts.parse(args); rc >= 0) return rc;
    int width = 0, height = 0;
    if (!cli::parse_size(size, width, height)) {
        std::cerr << "ers eval cascade: --size must be WxH\n";
        return 2;
    }
    const std::string dir = models.empty() ? resource_path("models/obstacles") : models;
    const std::string cascade_path = recognition::bundle_path(dir, recognition::bundle_file::kCascade);
    recognition::RecognizerParams rp;
    {
        std::ifstream f(recognition::bundle_path(dir, recognition::bundle_file::kManifest));
        std::stringstream ss;
        ss << f.rdbuf();
        auto m = Json::parse(ss.str());
        if (!f || !m) {
            std::cerr << "ers eval cascade: " << dir << "/manifest.json: missing or malformed\n";
            return 2;
        }
        rp = recognition::RecognizerParams::from_json(m->at("detection"));
    }
    if (scale > 1) rp.scale_factor = scale;
    if (neighbours >= 0) rp.min_neighbors = neighbours;
    if (min_size >= 0) rp.min_size_px = min_size;
    if (max_size >= 0) rp.max_size_px = max_size;
    if (reference >= 0) rp.reference_height = reference;
    if (gate >= 0) rp.min_centre_row_px = gate;
    if (gate_distance >= 0) rp.gate_distance_m = gate_distance;
    if (gate_fraction >= 0) rp.gate_box_fraction = gate_fraction;
    if (!contrast.empty()) {
        if (!recognition::is_contrast_mode(contrast)) {
            std::cerr << "ers eval cascade: --contrast must be none, equalize, clahe or stretch\n";
            return 2;
        }
        rp.contrast = contrast;
    }
    const std::string gate_kind = gate_pose;
    if (gate_kind != "telemetry" && gate_kind != "truth" && gate_kind != "mount" && gate_kind != "off") {
        std::cerr << "ers eval cascade: --gate must be telemetry, truth, mount or off\n";
        return 2;
    }
    {
        cv::CascadeClassifier probe;
        if (!probe.load(cascade_path)) {
            std::cerr << "ers eval cascade: " << cascade_path << ": OpenCV cannot load it\n";
            return 2;
        }
    }
    recognition::HaarCascade own;
    if (stats) {
        auto c = recognition::read_cascade_xml(cascade_path);
        if (!c) {
            std::cerr << "ers eval cascade: " << c.error().what() << "\n";
            return 2;
        }
        own = std::move(*c);
    }
    if (!dump.empty()) fs::create_directories(dump);
    std::ofstream per_frame;
    if (!frames_jsonl.empty()) {
        per_frame.open(frames_jsonl);
        if (!per_frame) {
            std::cerr << "ers eval cascade: cannot write " << frames_jsonl << "\n";
            return 2;
        }
    }

    std::vector<StreamResult> jobs;
    auto add_job = [&jobs](const std::string& scenario, std::uint64_t stream_seed, ObstacleClass cls) {
        StreamResult r;
        r.scenario = scenario;
        r.seed = stream_seed;
        r.cls = cls;
        jobs.push_back(std::move(r));
    };
    const char* scenarios[] = {"wall-ahead", "slope-ahead", "stairs-ahead"};
    const ObstacleClass classes[] = {ObstacleClass::Wall, ObstacleClass::Slope, ObstacleClass::Stairs};
    const std::uint64_t base = 900000000ull + static_cast<std::uint64_t>(seed) * 1000ull;
    for (int c = 0; c < 3; ++c)
        for (int i = 0; i < streams; ++i)
            add_job(scenarios[c], base + static_cast<std::uint64_t>(c * 100 + i), classes[c]);
    const int n_none = none_streams >= 0 ? none_streams : streams;
    for (int i = 0; i < n_none; ++i)
        add_job(i % 2 == 0 ? "open-floor" : "people-crossing", base + 300u + static_cast<unsigned>(i),
                ObstacleClass::None);

    const int cv_threads = cv::getNumThreads();
    cv::setNumThreads(1);
    std::mutex mu;
    recognition::parallel_chunks(
        static_cast<int>(jobs.size()), std::max(1, static_cast<int>(threads)), [&](int b, int e) {
            cv::CascadeClassifier cascade;
            if (!cascade.load(cascade_path)) return;
            for (int j = b; j < e; ++j) {
                StreamResult& r = jobs[static_cast<std::size_t>(j)];
                auto s = sim::load_scenario(r.scenario, r.seed);
                if (!s) continue;
                sim::SimulatedRobot robot(std::move(*s), {width, height}, r.seed);
                Telemetry attitude;  // the newest sample so far, as the pipeline holds it
                bool has_attitude = false;
                for (int f = 0; f < frames; ++f) {
                    auto frame = robot.next_frame();
                    if (gate_kind != "truth" && gate_kind != "mount") {
                        auto samples = robot.telemetry_until(frame.truth.t);
                        if (!samples.empty()) {
                            attitude = samples.back();
                            has_attitude = true;
                        }
                    }
                    cv::Mat grey;
                    cv::cvtColor(frame.image, grey, cv::COLOR_BGR2GRAY);
                    if (invert) grey = 255 - grey;
                    const auto w0 = std::chrono::steady_clock::now();
                    const double c0 = thread_cpu_ms();
                    double gate_row = -1;  // with --gate off: the telemetry's row, logged, not applied
                    {
                        recognition::CameraView view{robot.intrinsics(), {}};
                        const CameraMount& mount = robot.scenario().mount;
                        if (gate_kind == "truth")
                            view.pose = frame.truth.camera;
                        else if (gate_kind != "mount")
                            view.pose =
                                fusion::camera_pose(mount, has_attitude ? &attitude : nullptr, frame.truth.t);
                        else
                            view.pose = fusion::camera_pose(mount);
                        gate_row = recognition::base_row_gate(rp, grey.size(), view);
                    }
                    auto found = recognition::detect_obstacles(cascade, grey, rp,
                                                               gate_kind == "off" ? -1.0 : gate_row);
                    if (edge_gate > 0 && gate_row > 0) {
                        std::vector<recognition::Detection> kept;
                        for (const auto& d : found)
                            if (lowest_edge_row(grey, d.box, edge_gate) >= gate_row) kept.push_back(d);
                        found.swap(kept);
                    }
                    r.cpu_ms += thread_cpu_ms() - c0;
                    r.wall_ms +=
                        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0)
                            .count();
                    ++r.timed;
                    const ObstacleClass truth = frame.truth.obstacle.cls;
                    r.frames[static_cast<int>(truth)]++;
                    bool wrong = false;
                    const auto& t = frame.truth.obstacle.roi;
                    const cv::Rect roi(t[0], t[1], t[2], t[3]);
                    if (stats && truth != ObstacleClass::None && roi.area() > 0)
                        window_stats(own, grey, rp, roi, r);
                    if (truth == ObstacleClass::None) {
                        if (found.empty())
                            ++r.clean;
                        else
                            wrong = true;
                    } else if (found.empty()) {
                        ++r.missed;
                        wrong = true;
                    } else {
                        const double o = overlap_of_smaller(found.front().box, roi);
                        if (o >= 0.5)
                            ++r.hit;
                        else
                            wrong = true;
                        if (o >= 0.25) ++r.loose_hit;
                        for (const auto& d : found)
                            if (overlap_of_smaller(d.box, roi) >= 0.5) {
                                ++r.any_hit;
                                break;
                            }
                    }
                    if (per_frame.is_open()) {
                        Json line = cli::frame_record(r.scenario, r.seed, f, truth, roi,
                                                      frame.truth.obstacle.distance_m);
                        line["gate_row"] = gate_row;
                        Json boxes = Json::array();
                        for (std::size_t q = 0; q < found.size() && q < 5; ++q)
                            boxes.push_back(Json::array({found[q].box.x, found[q].box.y, found[q].box.width,
                                                         found[q].box.height, found[q].neighbours}));
                        line["boxes"] = boxes;
                        std::lock_guard<std::mutex> lock(mu);
                        per_frame << line.dump() << "\n";
                    }
                    if (wrong && !dump.empty() && f % 10 == 0) {
                        cv::Mat img = frame.image.clone();
                        if (gate_row > 0 && gate_kind != "off")
                            cv::line(img, {0, static_cast<int>(gate_row)},
                                     {img.cols, static_cast<int>(gate_row)}, {255, 0, 0}, 1);
                        if (roi.area() > 0) cv::rectangle(img, roi, {0, 255, 0}, 1);
                        for (std::size_t k = 0; k < found.size(); ++k)
                            cv::rectangle(img, found[k].box,
                                          k == 0 ? cv::Scalar(0, 0, 255) : cv::Scalar(0, 200, 255),
                                          k == 0 ? 2 : 1);
                        char name[160];
                        std::snprintf(name, sizeof name, "%s-%llu-%03d.png", r.scenario.c_str(),
                                      static_cast<unsigned long long>(r.seed), f);
                        cv::imwrite((fs::path(dump) / name).string(), img);
                    }
                }
                std::lock_guard<std::mutex> lock(mu);
                std::cerr << "stream " << r.scenario << " " << r.seed << ": " << r.hit << " hits, "
                          << r.missed << " without detection, " << r.clean << " clean of " << frames << "\n";
                if (stats && r.on_truth > 0) {
                    std::cerr << "  windows on the truth: " << r.on_truth << ", std dev <= 10: " << r.flat
                              << " (" << 100.0 * r.flat / r.on_truth << " %), std dev p10 / p50 / p90 "
                              << quantile(r.stds, 0.1) << " / " << quantile(r.stds, 0.5) << " / "
                              << quantile(r.stds, 0.9) << "; truth square's window std p10 / p50 / p90 "
                              << quantile(r.square_stds, 0.1) << " / " << quantile(r.square_stds, 0.5)
                              << " / " << quantile(r.square_stds, 0.9) << "; pass all stages: " << r.passed
                              << "; valid windows stopped at stage 0..n-1:";
                    for (std::size_t d = 0; d + 1 < r.depth.size(); ++d) std::cerr << " " << r.depth[d];
                    std::cerr << "\n";
                }
            }
        });
    cv::setNumThreads(cv_threads);

    // Summary per category.
    struct Sum {
        int frames = 0, hit = 0, loose_hit = 0, any_hit = 0, missed = 0, clean = 0, streams = 0,
            dead_streams = 0;
    } sums[4];
    double cpu = 0, wall = 0;
    int timed = 0;
    for (const auto& r : jobs) {
        Sum& s = sums[static_cast<int>(r.cls)];
        s.streams++;
        if (r.cls == ObstacleClass::None) {
            s.frames += r.frames[0];
            s.clean += r.clean;
        } else {
            s.frames += r.frames[static_cast<int>(r.cls)];
            s.hit += r.hit;
            s.loose_hit += r.loose_hit;
            s.any_hit += r.any_hit;
            s.missed += r.missed;
            if (r.hit == 0) s.dead_streams++;
        }
        cpu += r.cpu_ms;
        wall += r.wall_ms;
        timed += r.timed;
    }
    auto pct = [](int a, int b) { return b ? 100.0 * a / b : 0.0; };
    char buf[256];
    std::cout
        << "| truth | streams | frames | strongest box on the obstacle (%) | strongest >= 0.25 on it (%) "
           "| some box on it (%) | no detection (%) | streams with no hit |\n"
           "|---|---|---|---|---|---|---|---|\n";
    Json o = Json::object();
    o["models"] = dir;
    o["detection"] = rp.to_json();
    o["size"] = size;
    o["gate"] = gate_kind;
    int obstacle_frames = 0, obstacle_hits = 0;
    for (ObstacleClass c : {ObstacleClass::Wall, ObstacleClass::Slope, ObstacleClass::Stairs}) {
        const Sum& s = sums[static_cast<int>(c)];
        std::snprintf(buf, sizeof buf, "| %s | %d | %d | %.1f | %.1f | %.1f | %.1f | %d |\n",
                      recognition::to_string(c), s.streams, s.frames, pct(s.hit, s.frames),
                      pct(s.loose_hit, s.frames), pct(s.any_hit, s.frames), pct(s.missed, s.frames),
                      s.dead_streams);
        std::cout << buf;
        Json k = Json::object();
        k["frames"] = s.frames;
        k["strongest_on_truth"] = s.frames ? static_cast<double>(s.hit) / s.frames : 0.0;
        k["strongest_quarter_on_truth"] = s.frames ? static_cast<double>(s.loose_hit) / s.frames : 0.0;
        k["some_on_truth"] = s.frames ? static_cast<double>(s.any_hit) / s.frames : 0.0;
        k["no_detection"] = s.frames ? static_cast<double>(s.missed) / s.frames : 0.0;
        k["streams_without_hit"] = s.dead_streams;
        o[recognition::to_string(c)] = k;
        obstacle_frames += s.frames;
        obstacle_hits += s.hit;
    }
    const Sum& n = sums[0];
    std::snprintf(buf, sizeof buf, "| none | %d | %d | - | - | - | %.1f (correct) | - |\n", n.streams,
                  n.frames, pct(n.clean, n.frames));
    std::cout << buf;
    Json k = Json::object();
    k["frames"] = n.frames;
    k["no_detection"] = n.frames ? static_cast<double>(n.clean) / n.frames : 0.0;
    o["none"] = k;
    o["obstacle_hit_rate"] = obstacle_frames ? static_cast<double>(obstacle_hits) / obstacle_frames : 0.0;
    o["detect_cpu_ms"] = timed ? cpu / timed : 0.0;
    o["detect_wall_ms"] = timed ? wall / timed : 0.0;
    std::snprintf(buf, sizeof buf,
                  "\nobstacle frames with the strongest box on the obstacle: %.1f %%; obstacle-free frames "
                  "left alone: %.1f %%; detection %.2f ms CPU (%.2f ms wall-clock) per %s frame, one thread; "
                  "base-row gate: %s at %.2f m, box row %.2f\n",
                  pct(obstacle_hits, obstacle_frames), pct(n.clean, n.frames), timed ? cpu / timed : 0.0,
                  timed ? wall / timed : 0.0, size.c_str(), gate_kind.c_str(), rp.gate_distance_m,
                  rp.gate_box_fraction);
    std::cout << buf;
    if (!json.empty()) {
        std::ofstream f(json);
        f << o.dump() << "\n";
        if (!f) {
            std::cerr << "ers eval cascade: cannot write " << json << "\n";
            return 2;
        }
    }
    return 0;
}

}  // namespace

ERS_COMMAND(eval_cascade, "eval cascade",
            "the recogniser's ROI detector alone on held-out simulated streams: hits, false alarms, ms",
            run_eval_cascade);
