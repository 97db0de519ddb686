// `ers eval recognition --models DIR --breakdown`: where the held-out frames are lost, per stream and per
// cause. The same streams, seeds and camera views as run_recognition_evaluation; each frame's detections
// (detect(frame, view)) are walked as recognize() walks them (strongest first, the first one the verifier
// accepts is classified), so the class is recognize()'s, and every frame gets one cause:
//   ok          the class is right
//   no_box      the cascade gave no detection (after the base-row gate; or only fallback groups, all
//               rejected: RecognizerParams::fallback_neighbors)
//   rejected    the verifier rejected every detection (on_truth: one of them overlapped the truth)
//   wrong_box   the classified box does not overlap the truth by >= 0.5 of the smaller box
//   wrong_class the classified box is on the truth, the classifier's class is wrong
//   false_alarm an obstacle-free frame given a class
//   held        an obstacle frame whose box the stream's evidence held back (evidence_start_margin)
// --frames-jsonl F writes one line per frame with every detection (box, neighbours, overlap, verifier
// margin, class of classify()), so other verifier thresholds can be replayed offline; session 24: also the
// movers in view ("movers": people's boxes from the simulator's truth) and the head's attitude estimate
// ("pose": roll, pitch, yaw), to tell a false alarm on a person from one on the horizon or a shadow.
#include "cmd_eval_recognition_breakdown.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <mutex>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "common/json.hpp"
#include "frame_record.hpp"
#include "pipeline/sim_camera_view.hpp"
#include "recognition/haar_cascade_trainer.hpp"
#include "recognition/horizon_step.hpp"
#include "recognition/obstacle_evidence.hpp"
#include "recognition/obstacle_recognizer.hpp"
#include "recognition/side_steps.hpp"
#include "recognition/training_samples.hpp"
#include "sim/robot.hpp"
#include "sim/scenario.hpp"

namespace ers::cli {

namespace {

using recognition::ObstacleClass;

// Session 25 (rec31): the spread (standard deviation, grey levels) of the 8 rows above the horizon
// line (1 row apart from it) in the box's middle 60 % of columns: the backdrop is flat, a wall's face is
// not. NaN when the horizon row at the box's middle column is outside the box or no row is in the frame.
double backdrop_spread(const cv::Mat& grey, const cv::Rect& box, const recognition::HorizonLine& h) {
    const cv::Rect b = box & cv::Rect(0, 0, grey.cols, grey.rows);
    if (!h.valid() || b.area() <= 0) return NAN;
    const double centre = h.at(b.x + 0.5 * b.width);
    if (!(centre >= b.y && centre < b.y + b.height)) return NAN;
    const double k = grey.rows / 240.0;
    const int gap = static_cast<int>(std::lround(k)),
              rows = std::max(1, static_cast<int>(std::lround(8 * k)));
    double sum = 0.0, sum2 = 0.0;
    int n = 0;
    for (int c = b.x + static_cast<int>(0.2 * b.width); c < b.x + b.width - static_cast<int>(0.2 * b.width);
         ++c) {
        const int v = static_cast<int>(std::lround(h.at(c + 0.5)));
        for (int r = std::max(0, v - gap - rows); r < std::min(grey.rows, v - gap); ++r) {
            const double g = grey.at<std::uint8_t>(r, c);
            sum += g;
            sum2 += g * g;
            ++n;
        }
    }
    if (n == 0) return NAN;
    const double mean = sum / n;
    return std::sqrt(std::max(0.0, sum2 / n - mean * mean));
}

// Session 22: the view decider's margin on `box` grown {down, up, each side} by these fractions of its
// height / width (the regions the view rule's view_down / view_up / view_side can choose from).
const double kViewRegions[][3] = {
    {0, 0, 0},       {0.25, 0.1, 0.25},  {0.2, 0, 0.15}, {0.2, 0.15, 0.15}, {0.3, 0, 0.15}, {0.3, 0.15, 0.15},
    {0.45, 0, 0.15}, {0.45, 0.15, 0.15}, {0.2, 0, 0.25}, {0.2, 0.15, 0.25}, {0.3, 0, 0.25}, {0.3, 0.15, 0.25},
    {0.45, 0, 0.25}, {0.45, 0.15, 0.25}, {0.2, 0, 0.35}, {0.2, 0.15, 0.35}, {0.3, 0, 0.35}, {0.3, 0.15, 0.35},
    {0.45, 0, 0.35}, {0.45, 0.15, 0.35}, {0.2, 0, 0.5},  {0.2, 0.15, 0.5},  {0.3, 0, 0.5},  {0.3, 0.15, 0.5},
    {0.45, 0, 0.5},  {0.45, 0.15, 0.5}};
// Session 23 (rec25): the column searches' bridges (ColumnSearch::bridge) the jsonl's "jag_bridge" and
// "recentred" records are taken with.
const double kBridges[] = {0.0, 0.15, 0.3, 0.5, 1.0};
Json view_grid(const recognition::ObstacleRecognizer& rec, const cv::Mat& grey, const cv::Rect& box) {
    Json g = Json::array();
    for (const auto& r : kViewRegions) g.push_back(rec.view_margin(grey, box, r[0], r[1], r[2]));
    return g;
}

using recognition::overlap_of_smaller;

enum Cause { kOk, kNoBox, kRejected, kRejectedOnTruth, kWrongBox, kWrongClass, kFalseAlarm, kHeld, kCauses };
const char* kCauseNames[kCauses] = {"ok",        "no_box",      "rejected",    "rejected_on_truth",
                                    "wrong_box", "wrong_class", "false_alarm", "held"};

struct StreamBreakdown {
    std::string scenario;
    std::uint64_t seed = 0;
    ObstacleClass category = ObstacleClass::None;
    int frames = 0;  // frames of the stream's category (obstacle frames; all for a none stream)
    int other = 0;   // frames whose truth is another class (not counted below)
    int cause[kCauses] = {};
    int predicted[4] = {};  // over the category's frames
    int oracle_ok = 0;      // classifier right on the TRUE context square (obstacle frames)
    int oracle_accept = 0;  // verifier accepts the TRUE context square
    std::string look;       // --looks: the scene's parameters
    double min_distance = 1e9, max_distance = -1e9;  // truth distance over the category's frames
    double roi_w = 0, roi_h = 0, square = 0;         // summed truth ROI size and context-square side
};

const char* texture_name(sim::TextureKind k) {
    switch (k) {
        case sim::TextureKind::Flat:
            return "flat";
        case sim::TextureKind::Bricks:
            return "bricks";
        case sim::TextureKind::Tiles:
            return "tiles";
        case sim::TextureKind::Wood:
            return "wood";
        case sim::TextureKind::Carpet:
            return "carpet";
        case sim::TextureKind::Concrete:
            return "concrete";
        case sim::TextureKind::Plaster:
            return "plaster";
        case sim::TextureKind::Noise:
            return "noise";
        case sim::TextureKind::Image:
            return "image";
    }
    return "?";
}

// "bricks 0.25 m c0.6 L0.45": texture, period, contrast, luminance of the main colour (BGR in [0, 1]).
std::string material_look(const sim::Material& m) {
    char b[96];
    const double lum = 0.114 * m.colour[0] + 0.587 * m.colour[1] + 0.299 * m.colour[2];
    std::snprintf(b, sizeof b, "%s %.2f m c%.2f L%.2f", texture_name(m.texture), m.scale_m, m.contrast, lum);
    return b;
}

// The drawn obstacle, materials and light of a built-in scenario, one table cell.
std::string scene_look(const sim::Scenario& s) {
    char b[400];
    std::string o;
    for (const auto& w : s.scene.walls) {
        std::snprintf(b, sizeof b, "wall %.2f x %.2f m at %.2f m, yaw %.0f deg, %s; ", w.width_m, w.height_m,
                      w.centre.x(), w.yaw * 180 / M_PI, material_look(w.material).c_str());
        o += b;
    }
    for (const auto& st : s.scene.stairs) {
        std::snprintf(b, sizeof b,
                      "stairs %d x riser %.3f / tread %.3f m, width %.2f, at %.2f m, yaw %.0f deg, tread %s, "
                      "riser %s; ",
                      st.steps, st.riser_m, st.tread_m, st.width_m, st.start.x(), st.yaw * 180 / M_PI,
                      material_look(st.tread_material).c_str(), material_look(st.riser_material).c_str());
        o += b;
    }
    for (const auto& sl : s.scene.slopes) {
        std::snprintf(b, sizeof b,
                      "slope %.1f deg x %.2f m, width %.2f, top %.2f, at %.2f m, yaw %.0f deg, %s; ",
                      sl.angle_deg, sl.length_m, sl.width_m, sl.top_m, sl.start.x(), sl.yaw * 180 / M_PI,
                      material_look(sl.material).c_str());
        o += b;
    }
    const auto& l = s.scene.light;
    const double elev = std::asin(std::clamp(-l.direction.z() / l.direction.norm(), -1.0, 1.0)) * 180 / M_PI;
    std::snprintf(b, sizeof b, "floor %s; light elev %.0f deg, dir %.2f, amb %.2f%s; %zu boxes, %zu movers",
                  material_look(s.scene.floor).c_str(), elev, l.directional, l.ambient,
                  l.shadows ? ", shadows" : "", s.scene.boxes.size(), s.scene.movers.size());
    return o + b;
}

// --probe-verifier: the verifier's margins of one detection under other looks, for offline replays:
// [the box and its 8 vote boxes one by one (pca.yml's widen); the mean over those 9 boxes at widen 1.0,
// 1.3, 2.0, 2.4; the mean over the box grown x1.2 / x1.4 about its centre and its 8 vote boxes; the same for
// the box moved down / up by 0.15 of its side; class of classify() on the box grown x1.2 / x1.4].
Json verifier_probe(const recognition::ObstacleRecognizer& rec, const cv::Mat& grey, const cv::Rect& box) {
    Json out = Json::array();
    const auto vb = recognition::vote_boxes(box, grey.size(), 8);
    out.push_back(rec.object_margin(grey, box));
    for (const cv::Rect& v : vb) out.push_back(rec.object_margin(grey, v));
    auto mean_over = [&](const cv::Rect& c, double widen) {
        double m = widen > 0 ? rec.object_margin(grey, c, widen) : rec.object_margin(grey, c);
        const auto cv = recognition::vote_boxes(c, grey.size(), 8);
        for (const cv::Rect& v : cv)
            m += widen > 0 ? rec.object_margin(grey, v, widen) : rec.object_margin(grey, v);
        return m / static_cast<double>(cv.size() + 1);
    };
    for (double w : {1.0, 1.3, 2.0, 2.4}) out.push_back(mean_over(box, w));
    const cv::Rect g12 = recognition::scaled_box(box, grey.size(), 1.2);
    const cv::Rect g14 = recognition::scaled_box(box, grey.size(), 1.4);
    out.push_back(mean_over(g12, 0));
    out.push_back(mean_over(g14, 0));
    const cv::Rect frame(0, 0, grey.cols, grey.rows);
    const int dy = static_cast<int>(std::lround(0.15 * box.height));
    out.push_back(mean_over((box + cv::Point(0, dy)) & frame, 0));
    out.push_back(mean_over((box - cv::Point(0, dy)) & frame, 0));
    out.push_back(recognition::to_string(rec.classify(grey, g12).cls));
    out.push_back(recognition::to_string(rec.classify(grey, g14).cls));
    return out;
}

}  // namespace

int run_recognition_breakdown(const BreakdownParams& p) {
    std::vector<StreamBreakdown> jobs;
    const char* scenarios[] = {"wall-ahead", "slope-ahead", "stairs-ahead"};
    const ObstacleClass classes[] = {ObstacleClass::Wall, ObstacleClass::Slope, ObstacleClass::Stairs};
    const std::uint64_t base = 900000000ull + p.seed * 1000ull;
    for (int c = 0; c < 3; ++c)
        for (int i = 0; i < p.streams; ++i) {
            StreamBreakdown s;
            s.scenario = scenarios[c];
            s.seed = base + static_cast<std::uint64_t>(c * 100 + i);
            s.category = classes[c];
            jobs.push_back(s);
        }
    for (int i = 0; i < p.none_streams; ++i) {
        StreamBreakdown s;
        s.scenario = i % 2 == 0 ? "open-floor" : "people-crossing";
        s.seed = base + 300u + static_cast<unsigned>(i);
        jobs.push_back(s);
    }
    if (!p.stream.empty()) {
        // session 24: one named stream (e.g. a mission's run) in place of the held-out set
        const auto colon = p.stream.rfind(':');
        StreamBreakdown s;
        s.scenario = p.stream.substr(0, colon);
        s.seed = colon == std::string::npos ? 0 : std::strtoull(p.stream.c_str() + colon + 1, nullptr, 10);
        for (int c = 0; c < 3; ++c)
            if (s.scenario == scenarios[c]) s.category = classes[c];
        if (colon == std::string::npos || !sim::load_scenario(s.scenario, s.seed)) {
            std::cerr << "ers eval recognition: --stream wants SCENARIO:SEED, got '" << p.stream << "'\n";
            return 2;
        }
        jobs.assign(1, s);
    }
    std::ofstream jsonl;
    if (!p.frames_jsonl.empty()) {
        jsonl.open(p.frames_jsonl);
        if (!jsonl) {
            std::cerr << "ers eval recognition: cannot write " << p.frames_jsonl << "\n";
            return 2;
        }
    }
    {
        auto probe = recognition::ObstacleRecognizer::load(p.models);
        if (!probe) {
            std::cerr << "ers eval recognition: " << probe.error().what() << "\n";
            return 2;
        }
    }
    const int cv_threads = cv::getNumThreads();
    cv::setNumThreads(1);
    std::mutex mu;
    recognition::parallel_chunks(static_cast<int>(jobs.size()), std::max(1, p.threads), [&](int b, int e) {
        auto rec = recognition::ObstacleRecognizer::load(p.models);
        if (!rec) return;
        if (p.classify_votes >= 0) {
            recognition::RecognizerParams rp = rec->params();
            rp.classify_votes = p.classify_votes;
            rec->set_params(rp);
        }
        if (p.verifier_votes >= 0) {
            recognition::RecognizerParams rp = rec->params();
            rp.verifier_votes = p.verifier_votes;
            rec->set_params(rp);
        }
        if (p.classify_scale > 0) {
            recognition::RecognizerParams rp = rec->params();
            rp.classify_scale = p.classify_scale;
            rec->set_params(rp);
        }
        for (int j = b; j < e; ++j) {
            StreamBreakdown& r = jobs[static_cast<std::size_t>(j)];
            auto s = sim::load_scenario(r.scenario, r.seed);
            if (!s) continue;
            if (p.looks) r.look = scene_look(*s);
            sim::SimulatedRobot robot(std::move(*s), {320, 240}, r.seed);
            pipeline::SimCameraView views(robot);
            std::ostringstream lines;
            // The stream's evidence (manifest evidence_frames), as the stream call keeps it. Frames of
            // another class than the stream's are skipped here, so they do not reach it.
            recognition::ObstacleEvidence evidence;
            // rec24: the verifier's margins over the last frames (manifest verifier_frames), as the stream
            // call keeps them
            recognition::VerifierWindow window;
            recognition::LateralDrift drift_window;  // rec28 (manifest drift_frames)
            recognition::WallMemory walls;           // rec29 (manifest wall_memory_frames)
            for (int f = 0; f < p.frames; ++f) {
                auto frame = robot.next_frame();
                const recognition::CameraView view = views.at(frame.truth.t);
                const ObstacleClass truth = frame.truth.obstacle.cls;
                if (truth != r.category) {
                    ++r.other;
                    continue;
                }
                ++r.frames;
                const auto& t = frame.truth.obstacle.roi;
                const cv::Rect roi(t[0], t[1], t[2], t[3]);
                if (truth != ObstacleClass::None && roi.area() > 0) {
                    r.min_distance = std::min(r.min_distance, frame.truth.obstacle.distance_m);
                    r.max_distance = std::max(r.max_distance, frame.truth.obstacle.distance_m);
                    r.roi_w += roi.width;
                    r.roi_h += roi.height;
                    r.square += recognition::context_square(roi, frame.image.size()).width;
                }
                cv::Mat grey;
                cv::cvtColor(frame.image, grey, cv::COLOR_BGR2GRAY);
                const auto found = rec->detect(grey, view);
                // recognize()'s walk: the first detection the verifier accepts is classified.
                Json boxes = Json::array();
                int chosen = -1;
                double chosen_margin = 0.0;
                bool held = false;
                bool any_on_truth = false;
                recognition::Recognition got;
                Json view_record = Json::object();
                std::vector<double> margins;  // each detection's, as recognize() decides it
                for (std::size_t q = 0; q < found.size(); ++q) {
                    const auto& d = found[q];
                    // as recognize() decides (the vote boxes' mean; the second look when it is on)
                    const double m = rec->detection_margin(grey, d.box);
                    margins.push_back(m);
                    const double ov = roi.area() > 0 ? overlap_of_smaller(d.box, roi) : 0.0;
                    if (ov >= 0.5) any_on_truth = true;
                    recognition::Recognition c;
                    const cv::Rect cbox =
                        recognition::scaled_box(d.box, grey.size(), rec->params().classify_scale);
                    if ((chosen < 0 && m > 0) || jsonl.is_open()) c = rec->classify(grey, cbox);
                    // session 23: a fallback box also needs its stage-1 wall margin (as recognize())
                    const bool want_class = chosen < 0 && rec->accepts(d, m, c.wall_margin);
                    const int votes = rec->params().classify_votes;
                    if (want_class && votes > 0) {  // as recognize() votes
                        std::vector<int> classes;
                        for (const cv::Rect& v : recognition::vote_boxes(cbox, grey.size(), votes))
                            classes.push_back(static_cast<int>(rec->classify(grey, v).cls));
                        c.cls = static_cast<ObstacleClass>(
                            recognition::majority_class(static_cast<int>(c.cls), classes));
                    }
                    if (want_class && jsonl.is_open() && rec->has_view_decider()) {
                        // session 22: the view rule's inputs, to replay it offline (voted class, the
                        // class box's stage-2 mean, the view's margin over a grid of regions)
                        view_record["voted"] = recognition::to_string(c.cls);
                        view_record["m"] = c.stairs_margin;
                        view_record["v"] = view_grid(*rec, grey, cbox);
                    }
                    if (want_class && jsonl.is_open()) {
                        // session 22 (rec22): the outline cue on the class box grown by s17's region and
                        // by none, to replay the outline rule offline (with the view rule's inputs above)
                        view_record["voted"] = recognition::to_string(c.cls);
                        view_record["m"] = c.stairs_margin;
                        view_record["jag"] = Json::array({rec->outline_cue(grey, cbox, 0.3, 0.15, 0.35),
                                                          rec->outline_cue(grey, cbox, 0, 0, 0)});
                        // session 26 (rec33): on the outline rule's rectangle, the two ends' step agreement
                        // and the consensus fit's jaggedness
                        const auto& rp = rec->params();
                        const cv::Rect rg = recognition::view_region(cbox, grey.size(), rp.view_down,
                                                                     rp.view_up, rp.view_side);
                        const cv::Rect rr = rg.area() > 0 ? recognition::view_rectangle(grey, rg, 0.15, true,
                                                                                        rp.outline_search())
                                                          : cv::Rect();
                        const recognition::EndSteps es = recognition::side_steps(grey, rr);
                        // and on the grown region itself, and on its band without the column search
                        const recognition::EndSteps eg = recognition::side_steps(grey, rg);
                        const cv::Rect rb =
                            rg.area() > 0 ? recognition::view_rectangle(grey, rg, 0.15, false) : cv::Rect();
                        const recognition::EndSteps eb = recognition::side_steps(grey, rb);
                        view_record["steps_region"] = Json::array({eg.left, eg.right, eb.left, eb.right});
                        view_record["steps"] =
                            Json::array({es.left, es.right,
                                         rr.area() > 0 ? recognition::side_jaggedness(
                                                             grey, rr, recognition::SideFit::Consensus)
                                                       : 0.0});
                    }
                    if (want_class && jsonl.is_open() && p.outline_records) {
                        // session 23 (rec25): the cue on s17's region with the columns found by a
                        // bridging search (kBridges), and stage 2 on the context square of the view's
                        // rectangle there (the class box re-centred on the obstacle the view found)
                        Json jb = Json::array(), rc = Json::array();
                        for (const double b : kBridges) {
                            recognition::ColumnSearch s;
                            s.bridge = b;
                            jb.push_back(rec->outline_cue(grey, cbox, 0.3, 0.15, 0.35, s));
                            const cv::Rect vr = recognition::view_rectangle(
                                grey, recognition::view_region(cbox, grey.size(), 0.3, 0.15, 0.35), 0.15,
                                true, s);
                            if (vr.area() > 0) {
                                const cv::Rect sq = recognition::context_square(vr, grey.size());
                                const auto k = rec->classify(grey, sq);
                                rc.push_back(Json::array({recognition::to_string(k.cls), k.stairs_margin,
                                                          rec->view_margin(grey, sq, 0, 0, 0)}));
                            } else {
                                rc.push_back(Json());
                            }
                        }
                        view_record["jag_bridge"] = jb;
                        // the consensus fit (SideFit::Consensus) on the default and a 0.15 bridge's columns
                        recognition::ColumnSearch b15;
                        b15.bridge = 0.15;
                        view_record["jag_consensus"] = Json::array(
                            {rec->outline_cue(grey, cbox, 0.3, 0.15, 0.35, recognition::ColumnSearch{},
                                              recognition::SideFit::Consensus),
                             rec->outline_cue(grey, cbox, 0.3, 0.15, 0.35, b15,
                                              recognition::SideFit::Consensus)});
                        view_record["recentred"] = rc;
                    }
                    if (want_class) c = rec->apply_view_rule(grey, cbox, c);     // session 22, as recognize()
                    if (want_class) c = rec->apply_outline_rule(grey, cbox, c);  // rec22, as recognize()
                    if (want_class) {
                        chosen = static_cast<int>(q);
                        chosen_margin = m;
                        got = c;
                    }
                    if (jsonl.is_open() && q < 8) {
                        Json row =
                            Json::array({d.box.x, d.box.y, d.box.width, d.box.height, d.neighbours, ov, m,
                                         recognition::to_string(c.cls), c.wall_margin, c.stairs_margin});
                        if (p.probe_verifier) row.push_back(verifier_probe(*rec, grey, d.box));
                        if (d.fallback) row.push_back("fallback");  // session 23 (after the probe)
                        boxes.push_back(row);
                    }
                }
                ObstacleClass cls = chosen >= 0 ? got.cls : ObstacleClass::None;
                ObstacleClass frame_cls = cls;
                // The frame's best box and its margin: the accepted one, else the rejected one scored
                // highest (what the wall memory, the verifier window and the drift rule keep, as
                // recognize() does; a remembered wall is that same rejected box).
                const auto [best_box, best_margin] = [&]() {
                    const cv::Rect image(0, 0, grey.cols, grey.rows);
                    std::pair<cv::Rect, double> best{cv::Rect(), 0.0};
                    if (chosen >= 0)
                        return std::pair{found[static_cast<std::size_t>(chosen)].box & image, chosen_margin};
                    for (std::size_t q = 0; q < found.size(); ++q) {
                        const cv::Rect bq = found[q].box & image;
                        if (bq.area() <= 0 || found[q].fallback) continue;  // as recognize()
                        if (best.first.area() <= 0 || margins[q] > best.second) best = {bq, margins[q]};
                    }
                    return best;
                }();
                bool remembered = false;
                if (const auto& rp = rec->params();
                    rp.wall_memory_frames > 0 && rec->has_verifier() && chosen < 0) {
                    // rec29: the best rejected box taken as a wall where the stream called walls before, as
                    // the stream call does (remembered_wall: stage 1 and the class vote)
                    const cv::Rect& best = best_box;
                    const double best_m = best_margin;
                    if (best.area() > 0 && best_m > -rp.wall_memory_margin &&
                        walls.count(best, rp.wall_memory_iou) >= rp.wall_memory_count) {
                        const auto w = rec->remembered_wall(grey, best);
                        if (w.cls == ObstacleClass::Wall) {
                            for (std::size_t q = 0; q < found.size() && chosen < 0; ++q)
                                if (!found[q].fallback &&
                                    (found[q].box & cv::Rect(0, 0, grey.cols, grey.rows)) == best &&
                                    margins[q] == best_m)
                                    chosen = static_cast<int>(q);
                            chosen_margin = best_m;
                            got = w;
                            cls = frame_cls = ObstacleClass::Wall;
                            remembered = true;
                        }
                    }
                }
                double window_margin = 0.0;
                if (const int n = rec->params().verifier_frames; n > 0 && rec->has_verifier()) {
                    window.add(best_box, best_margin, n);
                    if (chosen >= 0) {
                        window_margin = window.mean_margin(best_box);
                        if (!(window_margin > rec->params().verifier_frames_margin) &&
                            (rec->params().verifier_frames_walls || cls != ObstacleClass::Wall)) {
                            cls = ObstacleClass::None;
                            held = true;
                        }
                    }
                }
                double drift = 0.0;
                if (const int n = rec->params().drift_frames; n > 0 && rec->has_verifier()) {
                    // rec28: the best box's sideways drift over the last frames (manifest drift_frames), as
                    // the stream call keeps it: the same best box as the verifier window's
                    drift_window.add(best_box, n);
                    if (chosen >= 0 && !held && recognition::is_climbable(cls)) {
                        drift = drift_window.drift_px(best_box);
                        const double sure = rec->params().verifier_frames > 0 ? window_margin : chosen_margin;
                        if (std::abs(drift) > rec->params().drift_px && sure <= rec->params().drift_margin) {
                            cls = ObstacleClass::None;
                            held = true;
                        }
                    }
                }
                if (const double t = rec->params().horizon_wall_step;
                    t > 0 && chosen >= 0 && !held && cls == ObstacleClass::Wall) {
                    // rec31: a box called wall that shows the horizon (as the stream call holds it)
                    const recognition::HorizonLine hl =
                        recognition::horizon_line(view.intrinsics, view.pose, grey.size());
                    const cv::Rect cb = found[static_cast<std::size_t>(chosen)].box;
                    if (recognition::horizon_step(grey, cb, hl) > t) {
                        cls = ObstacleClass::None;
                        held = true;
                    }
                }
                if (const auto& rp = rec->params();
                    rp.place_margin > 0 && chosen >= 0 && !held && !remembered) {
                    // rec35: the verifier unsure of a box where no obstacle in range sits (as the stream
                    // call)
                    const recognition::HorizonLine hl =
                        recognition::horizon_line(view.intrinsics, view.pose, grey.size());
                    const double u = recognition::horizon_place(
                        found[static_cast<std::size_t>(chosen)].box & cv::Rect(0, 0, grey.cols, grey.rows),
                        hl);
                    const double sure = rp.verifier_frames > 0 ? window_margin : chosen_margin;
                    if (hl.valid() && rp.place_holds(u, cls, sure)) {
                        cls = ObstacleClass::None;
                        held = true;
                    }
                }
                if (const int n = rec->params().evidence_frames; n > 1) {
                    const double start = rec->params().evidence_start_margin;
                    if (chosen >= 0 && !held) {
                        cls = evidence.add(found[static_cast<std::size_t>(chosen)].box &
                                               cv::Rect(0, 0, grey.cols, grey.rows),
                                           cls, n);
                        // a run's first box the verifier is unsure of waits for the next frame
                        if (evidence.size() == 1 && start > 0 && chosen_margin <= start) {
                            cls = ObstacleClass::None;
                            held = true;
                        }
                    } else {
                        evidence.miss();
                    }
                }
                if (const int n = rec->params().wall_memory_frames; n > 0 && rec->has_verifier())
                    walls.add(chosen >= 0 && cls == ObstacleClass::Wall && !remembered
                                  ? found[static_cast<std::size_t>(chosen)].box &
                                        cv::Rect(0, 0, grey.cols, grey.rows)
                                  : cv::Rect(),
                              n);
                r.predicted[static_cast<int>(cls)]++;
                Cause cause = kOk;
                if (truth == ObstacleClass::None) {
                    cause = cls == ObstacleClass::None ? kOk : kFalseAlarm;
                } else if (cls == truth) {
                    cause = kOk;
                } else if (found.empty() ||
                           (chosen < 0 && std::all_of(found.begin(), found.end(),
                                                      [](const auto& d) { return d.fallback; }))) {
                    cause = kNoBox;  // session 23: fallback groups all rejected count as no box, as before
                } else if (held) {
                    cause = kHeld;
                } else if (chosen < 0) {
                    cause = any_on_truth ? kRejectedOnTruth : kRejected;
                } else if (overlap_of_smaller(found[static_cast<std::size_t>(chosen)].box, roi) < 0.5) {
                    cause = kWrongBox;
                } else {
                    cause = kWrongClass;
                }
                r.cause[cause]++;
                if (!p.dump_dir.empty() && cause != kOk && (r.cause[cause] - 1) % 10 == 0) {
                    // Truth green, the classified box red, other detections orange; name says the cause.
                    cv::Mat img = frame.image.clone();
                    if (roi.area() > 0) cv::rectangle(img, roi, {0, 255, 0}, 1);
                    for (std::size_t q = 0; q < found.size(); ++q)
                        cv::rectangle(
                            img, found[q].box,
                            static_cast<int>(q) == chosen ? cv::Scalar(0, 0, 255) : cv::Scalar(0, 160, 255),
                            static_cast<int>(q) == chosen ? 2 : 1);
                    char name[200];
                    std::snprintf(name, sizeof name, "/%s-%llu-%03d-%s-%s.png", r.scenario.c_str(),
                                  static_cast<unsigned long long>(r.seed), f, kCauseNames[cause],
                                  recognition::to_string(cls));
                    cv::imwrite(p.dump_dir + name, img);
                }
                double oracle_margin = 0;
                std::string oracle_cls;
                if (truth != ObstacleClass::None && roi.area() > 0) {
                    const cv::Rect sq = recognition::context_square(roi, grey.size());
                    auto o = rec->classify(grey, sq);
                    if (jsonl.is_open() && rec->has_view_decider()) {
                        view_record["oracle_voted"] = recognition::to_string(o.cls);
                        view_record["oracle_m"] = o.stairs_margin;
                        view_record["oracle_v"] = Json::array({rec->view_margin(grey, sq, 0, 0)});
                    }
                    if (jsonl.is_open()) {
                        view_record["oracle_voted"] = recognition::to_string(o.cls);
                        view_record["oracle_jag"] = Json::array({rec->outline_cue(grey, sq, 0, 0, 0)});
                        const cv::Rect orr = recognition::view_rectangle(grey, sq, 0.15, true);
                        const recognition::EndSteps oes = recognition::side_steps(grey, orr);
                        view_record["oracle_steps"] = Json::array({oes.left, oes.right});
                    }
                    o = rec->apply_view_rule(grey, sq, o);     // session 22: as recognize() decides its box
                    o = rec->apply_outline_rule(grey, sq, o);  // rec22
                    oracle_cls = recognition::to_string(o.cls);
                    if (o.cls == truth) ++r.oracle_ok;
                    oracle_margin = rec->object_margin(grey, sq);
                    if (oracle_margin > 0) ++r.oracle_accept;
                }
                if (jsonl.is_open()) {
                    Json line =
                        frame_record(r.scenario, r.seed, f, truth, roi, frame.truth.obstacle.distance_m);
                    line["class"] = recognition::to_string(cls);
                    if (rec->params().evidence_frames > 1 || rec->params().verifier_frames > 0)
                        line["frame_class"] = recognition::to_string(frame_cls);
                    if (rec->params().verifier_frames > 0) line["window_margin"] = window_margin;
                    if (rec->params().drift_frames > 0 && std::isfinite(drift)) line["drift_px"] = drift;
                    if (remembered) line["remembered"] = true;
                    line["cause"] = kCauseNames[cause];
                    line["chosen"] = chosen;
                    line["boxes"] = boxes;
                    if (!oracle_cls.empty()) {
                        line["oracle_class"] = oracle_cls;
                        line["oracle_object_margin"] = oracle_margin;
                    }
                    if (view_record.size() > 0) line["view"] = view_record;
                    if (!frame.truth.objects.empty()) {
                        // session 24 (rec28): the movers in view (people, balls, carts), to tell which
                        // false alarms sit on a person: [x, y, w, h, distance m, visible fraction]
                        Json movers = Json::array();
                        for (const auto& o : frame.truth.objects)
                            movers.push_back(Json::array({o.bbox[0], o.bbox[1], o.bbox[2], o.bbox[3],
                                                          o.distance_m, o.visible_fraction}));
                        line["movers"] = movers;
                    }
                    // rec28: the head's attitude estimate the gate uses (radians), for the egomotion
                    line["pose"] = Json::array({view.pose.roll, view.pose.pitch, view.pose.yaw});
                    if (chosen >= 0) {
                        // session 25 (rec31): the horizon's step inside the chosen box (search 3, 0, 6 rows)
                        const recognition::HorizonLine hl =
                            recognition::horizon_line(view.intrinsics, view.pose, grey.size());
                        const cv::Rect cb = found[static_cast<std::size_t>(chosen)].box;
                        Json hs = Json::array();
                        for (const int search : {3, 0, 6}) {
                            recognition::HorizonStepParams hp;
                            hp.search_px = search;
                            hs.push_back(recognition::horizon_step(grey, cb, hl, hp));
                        }
                        line["horizon_step"] = hs;
                        line["floor_step"] = recognition::floor_step(grey, cb, hl);
                        if (const double sp = backdrop_spread(grey, cb, hl); std::isfinite(sp))
                            line["backdrop_spread"] = sp;
                    }
                    lines << line.dump() << "\n";
                }
            }
            std::lock_guard<std::mutex> lock(mu);
            if (jsonl.is_open()) jsonl << lines.str();
            std::cerr << "breakdown: " << r.scenario << " " << r.seed << " done\n";
        }
    });
    cv::setNumThreads(cv_threads);

    std::ostringstream o;
    o << "\nLosses per stream (" << p.models << ", seed " << p.seed << ", " << p.frames
      << " frames per stream; frames of the stream's own class; rejected: the verifier rejected every "
         "box, (on truth): one of them was on the truth):\n\n";
    o << "| stream | seed | frames | ok | no box | rejected | rejected (on truth) | wrong box | wrong class "
         "| "
         "false alarm | held | predicted none / wall / stairs / slope | oracle class ok | verifier accepts "
         "truth |\n";
    o << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    StreamBreakdown tot[4];
    for (const auto& r : jobs) {
        o << "| " << r.scenario << " | " << r.seed << " | " << r.frames;
        for (int c = 0; c < kCauses; ++c) o << " | " << r.cause[c];
        o << " | " << r.predicted[0] << " / " << r.predicted[1] << " / " << r.predicted[2] << " / "
          << r.predicted[3];
        if (r.category == ObstacleClass::None)
            o << " | - | - |\n";
        else
            o << " | " << r.oracle_ok << " | " << r.oracle_accept << " |\n";
        StreamBreakdown& t = tot[static_cast<int>(r.category)];
        t.frames += r.frames;
        for (int c = 0; c < kCauses; ++c) t.cause[c] += r.cause[c];
        for (int c = 0; c < 4; ++c) t.predicted[c] += r.predicted[c];
        t.oracle_ok += r.oracle_ok;
        t.oracle_accept += r.oracle_accept;
    }
    const ObstacleClass order[] = {ObstacleClass::Wall, ObstacleClass::Slope, ObstacleClass::Stairs,
                                   ObstacleClass::None};
    for (ObstacleClass c : order) {
        const StreamBreakdown& t = tot[static_cast<int>(c)];
        if (t.frames == 0) continue;
        char pct[32];
        std::snprintf(pct, sizeof pct, "%.1f %%", 100.0 * t.cause[kOk] / t.frames);
        o << "| **all " << recognition::to_string(c) << "** (" << pct << ") | | " << t.frames;
        for (int k = 0; k < kCauses; ++k) o << " | " << t.cause[k];
        o << " | " << t.predicted[0] << " / " << t.predicted[1] << " / " << t.predicted[2] << " / "
          << t.predicted[3];
        if (c == ObstacleClass::None)
            o << " | - | - |\n";
        else
            o << " | " << t.oracle_ok << " | " << t.oracle_accept << " |\n";
    }
    if (p.looks) {
        o << "\nLooks per stream (the scenario's draw; distance: truth near-edge distance over the stream's "
             "frames; ROI: mean truth box; square: mean context-square side):\n\n";
        o << "| stream | seed | ok | distance m | ROI w x h | square | look "
             "|\n|---|---|---|---|---|---|---|\n";
        for (const auto& r : jobs) {
            char b[160];
            if (r.category == ObstacleClass::None || r.frames == 0)
                std::snprintf(b, sizeof b, "| %s | %llu | %d | - | - | - | ", r.scenario.c_str(),
                              static_cast<unsigned long long>(r.seed), r.cause[kOk]);
            else
                std::snprintf(b, sizeof b, "| %s | %llu | %d | %.2f-%.2f | %.0f x %.0f | %.0f | ",
                              r.scenario.c_str(), static_cast<unsigned long long>(r.seed), r.cause[kOk],
                              r.min_distance, r.max_distance, r.roi_w / r.frames, r.roi_h / r.frames,
                              r.square / r.frames);
            o << b << r.look << " |\n";
        }
    }
    std::cout << o.str();
    return 0;
}

}  // namespace ers::cli
