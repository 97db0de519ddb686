#include "pipeline/tracking_evaluation.hpp"

#include <malloc.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <ostream>
#include <sstream>

#include "pipeline/gyro_window.hpp"
#include "sim/renderer.hpp"
#include "sim/robot.hpp"
#include "tracking/egomotion_tracker.hpp"
#include "tracking/track_drawing.hpp"

namespace ers::pipeline {

namespace {

constexpr int kRecipes = 10;
const char* const kRecipeNames[kRecipes] = {"empty",      "one-near",     "one-far",  "two-crossing",
                                            "rolling",    "towards",      "occluded", "several",
                                            "mixed-walk", "wall-no-mover"};

Result<sim::Scenario> load(const std::string& name, std::uint64_t seed) {
    auto s = sim::load_scenario(name, seed);
    if (!s) return s.error();
    return std::move(*s);
}

/// A person crossing the robot's path at `x` metres ahead, entering from just outside the view so that
/// most of the stream shows them.
void cross_at(sim::Mover& m, double x, double side, cv::RNG& rng) {
    const double half = 0.5 * x + 0.35;  // just outside the 56-degree view at that distance
    m.path = {{x, side * half}, {x + rng.uniform(-0.3, 0.3), -side * (half + 1.0)}};
    m.start_time_s = rng.uniform(0.0, 0.6);
    m.loop = false;
}

/// Writes a wrongly scored frame for inspection (TrackingEvalParams::dump_dir).
void dump_frame(const std::string& dir, const std::string& name, const cv::Mat& image,
                const tracking::TrackResult& result, const sim::FrameTruth& truth,
                const TrackingEvalParams& params) {
    cv::Mat bgr;
    if (image.channels() == 1)
        cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
    else
        bgr = image.clone();
    for (const auto& o : truth.objects) {
        if (o.bbox[2] <= 0 || o.bbox[3] <= 0) continue;
        const bool big =
            o.visible_fraction >= params.min_visible && o.bbox[2] * o.bbox[3] >= params.min_area_px;
        cv::rectangle(bgr, cv::Rect(o.bbox[0], o.bbox[1], o.bbox[2], o.bbox[3]),
                      big ? cv::Scalar(0, 255, 0) : cv::Scalar(0, 255, 255), 1);
    }
    tracking::draw_tracking(bgr, result);
    cv::resize(bgr, bgr, bgr.size() * 2, 0, 0, cv::INTER_NEAREST);
    cv::imwrite(dir + "/" + name + ".png", bgr);
}

/// What a label value shows, for the diagnostics: "floor", "mover", "wall", "stairs", "slope", "box",
/// "sky".
const char* label_kind(std::uint16_t l) {
    if (l == sim::label::kFloor) return "floor";
    if (l >= sim::label::kBoxBase) return "box";
    if (l >= sim::label::kSlopeBase) return "slope";
    if (l >= sim::label::kStairsBase) return "stairs";
    if (l >= sim::label::kWallBase) return "wall";
    if (l >= sim::label::kMoverBase) return "mover";
    return "sky";
}

/// One JSON line describing a scored frame (TrackingEvalParams::diag_file).
std::string diag_line(int stream, const std::string& recipe, int frame, const tracking::TrackResult& r,
                      const sim::FrameTruth& truth, const cv::Mat& labels, const TrackingScore& before,
                      const TrackingScore& after, const std::vector<sim::Mover>& movers, double fps,
                      const TrackingEvalParams& params, const tracking::BackgroundMotion* bg,
                      const cv::Mat& image, const cv::Mat& prev, const tracking::EgoMotionTracker* ego,
                      const cv::Mat& prev_labels,
                      const std::function<bool(const cv::Point2f&, cv::Point2f&)>& static_flow,
                      const std::function<cv::Point2f(const cv::Point2f&)>& rotation_flow) {
    std::ostringstream o;
    const auto* cd = ego && ego->corner_diag().size() == r.flow.size() ? &ego->corner_diag() : nullptr;
    auto inside = [](const std::array<int, 4>& b, const cv::Point2f& p) {
        return p.x >= b[0] && p.y >= b[1] && p.x < b[0] + b[2] && p.y < b[1] + b[3];
    };
    auto label_in = [](const cv::Mat& l, const cv::Point2f& p) -> std::uint16_t {
        const int x = cvRound(p.x), y = cvRound(p.y);
        if (l.empty() || x < 0 || y < 0 || x >= l.cols || y >= l.rows) return 0;
        return l.at<std::uint16_t>(y, x);
    };
    auto label_at = [&](const cv::Point2f& p) { return label_in(labels, p); };
    o << "{\"stream\":" << stream << ",\"recipe\":\"" << recipe << "\",\"frame\":" << frame
      << ",\"ok\":" << (after.correct > before.correct ? "true" : "false")
      << ",\"mover_frame\":" << (after.mover_frames > before.mover_frames ? "true" : "false")
      << ",\"false\":" << (after.false_alarm_frames > before.false_alarm_frames ? "true" : "false")
      << ",\"objects\":[";
    for (std::size_t k = 0; k < r.objects.size(); ++k) {
        const auto& ob = r.objects[k];
        int in_box = -1;
        for (const auto& t : truth.objects)
            if (t.bbox[2] > 0 && t.bbox[3] > 0 && inside(t.bbox, ob.centre)) in_box = t.id;
        o << (k ? "," : "") << "{\"id\":" << ob.id << ",\"x\":" << ob.centre.x << ",\"y\":" << ob.centre.y
          << ",\"bbox\":[" << ob.bbox.x << "," << ob.bbox.y << "," << ob.bbox.width << "," << ob.bbox.height
          << "],\"features\":" << ob.features << ",\"age\":" << ob.age << ",\"vx\":" << ob.velocity.x
          << ",\"vy\":" << ob.velocity.y << ",\"carried\":" << (ob.carried ? 1 : 0)
          << ",\"in_box\":" << in_box << ",\"centre_on\":\"" << label_kind(label_at(ob.centre)) << "\",";
        std::map<std::string, int> on;
        std::map<int, int> on_mover;
        for (const auto& f : r.flow) {
            if (f.cluster != static_cast<int>(k) || !f.object) continue;
            const std::uint16_t l = label_at(f.to);
            ++on[label_kind(l)];
            if (l >= sim::label::kMoverBase && l < sim::label::kWallBase)
                ++on_mover[l - sim::label::kMoverBase];
        }
        if (bg && bg->valid && !prev.empty()) {
            // The shadow test's share over the object's features: the rotation's homography, the floor's.
            std::vector<cv::Point2f> pts;
            for (const auto& f : r.flow)
                if (f.cluster == static_cast<int>(k) && f.object) pts.push_back(f.to);
            o << "\"sh\":[" << tracking::achromatic_change(image, prev, bg->model, pts, 3) << ","
              << tracking::achromatic_change(image, prev, *bg, pts, 3) << "],";
        }
        if (cd) {
            // The change map's values at the object's corners (change_cell_px): the share on change.
            int nc = 0, on_change = 0;
            for (std::size_t fi = 0; fi < r.flow.size(); ++fi) {
                const auto& f = r.flow[fi];
                if (f.cluster != static_cast<int>(k) || !f.object || (*cd)[fi].change < 0) continue;
                ++nc, on_change += (*cd)[fi].change > ego->params().change_min;
            }
            if (nc) {
                o << "\"chg\":" << static_cast<double>(on_change) / nc << ",\"chgv\":[";
                bool first_c = true;
                for (std::size_t fi = 0; fi < r.flow.size(); ++fi) {
                    const auto& f = r.flow[fi];
                    if (f.cluster != static_cast<int>(k) || !f.object || (*cd)[fi].change < 0) continue;
                    o << (first_c ? "" : ",") << (*cd)[fi].change, first_c = false;
                }
                o << "],";
            }
        }
        if (bg && bg->valid && bg->floor) {
            // Plane + parallax: a static corner off the floor moves, after the model, along the
            // translation's flow direction there (away from the heading); its share among the object's
            // corners (cos > 0.9, residual > 0.3 px) and their median cos.
            std::vector<double> cs, ct, ctr, own;
            int along = 0;
            for (const auto& f : r.flow) {
                if (f.cluster != static_cast<int>(k) || !f.object) continue;
                const cv::Point2f res = f.to - tracking::predict(*bg, f.from);
                const double a = (f.from.x - bg->cx) / bg->focal, b = (f.from.y - bg->cy) / bg->focal;
                const cv::Vec3d& t = bg->translation;
                const double dx = -t[0] + a * t[2], dy = -t[1] + b * t[2];
                const double nr = std::hypot(res.x, res.y), nd = std::hypot(dx, dy);
                if (nr < 1e-6 || nd < 1e-12) continue;
                const double c = (res.x * dx + res.y * dy) / (nr * nd);
                cs.push_back(c);
                along += c > 0.9 && nr > 0.3;
                cv::Point2f qs;
                if (static_flow && static_flow(f.from, qs)) {
                    const cv::Point2f tr = qs - rotation_flow(f.from);  // the true translation's flow
                    const double ntr = std::hypot(tr.x, tr.y);
                    if (ntr > 1e-6) {
                        ct.push_back((tr.x * dx + tr.y * dy) / (ntr * nd));
                        const cv::Point2f rt = f.to - qs;  // the corner's own motion (truth)
                        ctr.push_back((res.x * tr.x + res.y * tr.y) / (nr * ntr));
                        own.push_back(std::hypot(rt.x, rt.y));
                    }
                }
            }
            if (!cs.empty()) {
                std::sort(cs.begin(), cs.end());
                o << "\"par\":[" << cs.size() << "," << static_cast<double>(along) / cs.size() << ","
                  << cs[cs.size() / 2] << "],";
                auto med = [](std::vector<double> v) {
                    if (v.empty()) return -9.0;
                    std::sort(v.begin(), v.end());
                    return v[v.size() / 2];
                };
                o << "\"part\":[" << med(ct) << "," << med(ctr) << "," << med(own) << "],";
                // The object's median residual against the median residual of the other corners in a
                // ring around its box (the local background: a static structure's parallax is shared).
                std::vector<double> ox, oy, rx, ry;
                const cv::Rect bb = ob.bbox;
                for (const auto& f : r.flow) {
                    const cv::Point2f res = f.to - tracking::predict(*bg, f.from);
                    if (f.cluster == static_cast<int>(k) && f.object) {
                        ox.push_back(res.x), oy.push_back(res.y);
                        continue;
                    }
                    if (f.object) continue;
                    const double ddx = std::max({bb.x - f.to.x, 0.0f, f.to.x - (bb.x + bb.width)});
                    const double ddy = std::max({bb.y - f.to.y, 0.0f, f.to.y - (bb.y + bb.height)});
                    const double dd = std::max(ddx, ddy);
                    if (dd > 0 && dd <= 25) rx.push_back(res.x), ry.push_back(res.y);
                }
                {
                    // cos of each corner's residual with the ray from the heading's focus (the image
                    // centre's column on the horizon row) through it: static parallax is radial.
                    const double ex = bg->cx, ey = bg->cy - bg->focal * bg->floor_sin / bg->floor_cos;
                    std::vector<double> cr;
                    for (const auto& f : r.flow) {
                        if (f.cluster != static_cast<int>(k) || !f.object) continue;
                        const cv::Point2f res = f.to - tracking::predict(*bg, f.from);
                        const double px = f.from.x - ex, py = f.from.y - ey;
                        const double nr = std::hypot(res.x, res.y), np = std::hypot(px, py);
                        if (nr > 1e-6 && np > 1e-6) cr.push_back((res.x * px + res.y * py) / (nr * np));
                    }
                    if (!cr.empty()) o << "\"rad\":" << med(cr) << ",";
                }
                if (!ox.empty()) {
                    // Each corner's residual length (px), for quantiles beyond the median.
                    o << "\"resv\":[";
                    for (std::size_t q = 0; q < ox.size(); ++q)
                        o << (q ? "," : "") << std::hypot(ox[q], oy[q]);
                    o << "],";
                }
                if (!rx.empty() && !ox.empty()) {
                    const double mox = med(ox), moy = med(oy), mrx = med(rx), mry = med(ry);
                    o << "\"ring\":[" << rx.size() << "," << std::hypot(mrx, mry) << ","
                      << std::hypot(mox, moy) << "," << std::hypot(mox - mrx, moy - mry) << "],";
                }
            }
        }
        o << "\"on\":{";
        bool first = true;
        for (const auto& [name, c] : on) o << (first ? "" : ",") << "\"" << name << "\":" << c, first = false;
        o << "},\"on_mover\":{";
        first = true;
        for (const auto& [id, c] : on_mover)
            o << (first ? "" : ",") << "\"" << id << "\":" << c, first = false;
        o << "}}";
    }
    o << "],\"truth\":[";
    bool first = true;
    for (const auto& t : truth.objects) {
        if (t.bbox[2] <= 0 || t.bbox[3] <= 0) continue;
        double speed = 0;
        for (const auto& m : movers) {
            if (m.id != t.id) continue;
            const double dt = 1.0 / (fps > 0 ? fps : 30.0);
            speed = (sim::mover_position(m, truth.t) - sim::mover_position(m, truth.t - dt)).norm() / dt;
        }
        const bool sig = t.visible_fraction >= params.min_visible &&
                         t.bbox[2] * t.bbox[3] >= params.min_area_px && speed > 0.05;
        bool recalled = false;
        for (const auto& ob : r.objects) recalled = recalled || inside(t.bbox, ob.centre);
        int flow_in = 0, flow_on = 0, obj_flow_on = 0;
        int flow_on2 = 0;              // on the mover in the previous frame too (a corner that follows it)
        std::vector<cv::Point2f> raw;  // their image motions
        std::vector<float> own;        // ... less a static point's there (true ego-motion): their own
        std::vector<float> res;        // residuals after the background model of the corners on the mover
        std::vector<float> win;        // their window sums (egomotion)
        std::vector<float> chg;        // the change map under them (egomotion, -1: none)
        int movers_on = 0;
        std::array<int, 4> fates{0, 0, 0, 0};
        for (std::size_t fi = 0; fi < r.flow.size(); ++fi) {
            const auto& f = r.flow[fi];
            if (!inside(t.bbox, f.to)) continue;
            ++flow_in;
            const bool on = label_at(f.to) == sim::label::kMoverBase + t.id;
            flow_on += on;
            obj_flow_on += on && f.object;
            flow_on2 += on && label_in(prev_labels, f.from) == label_at(f.to);
            if (on) raw.push_back(f.to - f.from);
            cv::Point2f q;
            if (on && label_in(prev_labels, f.from) == label_at(f.to) && static_flow &&
                static_flow(f.from, q))
                own.push_back(static_cast<float>(cv::norm(f.to - q)));
            if (on && cd) {
                win.push_back((*cd)[fi].window);
                chg.push_back((*cd)[fi].change);
                movers_on += (*cd)[fi].mover;
                ++fates[(*cd)[fi].fate];
            }
            if (on && bg && bg->valid)
                res.push_back(static_cast<float>(cv::norm(f.to - tracking::predict(*bg, f.from))));
        }
        std::sort(res.begin(), res.end());
        o << (first ? "" : ",") << "{\"id\":" << t.id << ",\"kind\":\"" << t.kind << "\",\"x\":" << t.x
          << ",\"y\":" << t.y << ",\"bbox\":[" << t.bbox[0] << "," << t.bbox[1] << "," << t.bbox[2] << ","
          << t.bbox[3] << "],\"vis\":" << t.visible_fraction << ",\"dist\":" << t.distance_m
          << ",\"speed\":" << speed << ",\"sig\":" << (sig ? "true" : "false")
          << ",\"recalled\":" << (recalled ? "true" : "false") << ",\"flow_in\":" << flow_in
          << ",\"flow_on\":" << flow_on << ",\"flow_on2\":" << flow_on2 << ",\"own_med\":" <<
            [&] {
                if (own.empty()) return -1.0f;
                std::sort(own.begin(), own.end());
                return own[own.size() / 2];
            }()
          << ",\"raw_med\":[" <<
            [&] {
                if (raw.empty()) return std::string("0,0");
                std::vector<float> xs, ys;
                for (const auto& v : raw) xs.push_back(v.x), ys.push_back(v.y);
                std::sort(xs.begin(), xs.end()), std::sort(ys.begin(), ys.end());
                return std::to_string(xs[xs.size() / 2]) + "," + std::to_string(ys[ys.size() / 2]);
            }()
          << "]"
          << ",\"obj_flow_on\":" << obj_flow_on
          << ",\"res_med\":" << (res.empty() ? -1.0f : res[res.size() / 2])
          << ",\"res_max\":" << (res.empty() ? -1.0f : res.back());
        if (cd) {
            std::sort(win.begin(), win.end());
            o << ",\"win_med\":" << (win.empty() ? -1.0f : win[win.size() / 2])
              << ",\"win_max\":" << (win.empty() ? -1.0f : win.back()) << ",\"chg_med\":" <<
                [&] {
                    if (chg.empty()) return -1.0f;
                    std::sort(chg.begin(), chg.end());
                    return chg[chg.size() / 2];
                }()
              << ",\"movers_on\":" << movers_on << ",\"fates\":[" << fates[0] << "," << fates[1] << ","
              << fates[2] << "," << fates[3] << "]";
        }
        o << "}";
        first = false;
    }
    o << "]";
    if (cd) {
        // The frame's corners: how many, how many on true movers, and the median residual of the others
        // (how well the background model fits the static scene).
        int on_movers = 0;
        std::vector<float> static_res;
        for (std::size_t fi = 0; fi < r.flow.size(); ++fi) {
            const std::uint16_t l = label_at(r.flow[fi].to);
            if (l >= sim::label::kMoverBase && l < sim::label::kWallBase)
                ++on_movers;
            else
                static_res.push_back((*cd)[fi].residual);
        }
        std::sort(static_res.begin(), static_res.end());
        // The same floor model fitted to the static corners only (an oracle: how well it could fit).
        std::vector<cv::Point2f> sf, st;
        for (const auto& f : r.flow) {
            const std::uint16_t l = label_at(f.to);
            if (!(l >= sim::label::kMoverBase && l < sim::label::kWallBase))
                sf.push_back(f.from), st.push_back(f.to);
        }
        float oracle_med = -1, model_med = -1;
        if (sf.size() >= 8 && bg && bg->valid) {
            const auto& tp = params.tracker;
            tracking::FloorGeometry fg;
            fg.height_m = tp.camera_height_m, fg.pitch_deg = tp.camera_pitch_deg;
            fg.max_translation_m = tp.camera_max_translation_m;
            const auto om = tracking::fit_rotation_floor(sf, st, tp.ransac_threshold_px, image.size(),
                                                         tp.camera_hfov_deg, fg);
            std::vector<float> a, b;
            for (std::size_t k = 0; k < sf.size(); ++k) {
                a.push_back(static_cast<float>(cv::norm(st[k] - tracking::predict(om, sf[k]))));
                b.push_back(static_cast<float>(cv::norm(st[k] - tracking::predict(*bg, sf[k]))));
            }
            std::sort(a.begin(), a.end()), std::sort(b.begin(), b.end());
            if (om.valid) oracle_med = a[a.size() / 2];
            model_med = b[b.size() / 2];
        }
        o << ",\"oracle_med\":" << oracle_med << ",\"model_med\":" << model_med;
        // The background model against the true ego-motion (static pixels at both ends, depth known):
        // median |model's prediction - true position|, and the median true residual of those corners.
        if (static_flow && bg && bg->valid) {
            std::vector<float> err, tres;
            for (const auto& f : r.flow) {
                const std::uint16_t l0 = label_in(prev_labels, f.from), l1 = label_at(f.to);
                const bool mover0 = l0 >= sim::label::kMoverBase && l0 < sim::label::kWallBase;
                const bool mover1 = l1 >= sim::label::kMoverBase && l1 < sim::label::kWallBase;
                cv::Point2f q;
                if (mover0 || mover1 || !static_flow(f.from, q)) continue;
                err.push_back(static_cast<float>(cv::norm(tracking::predict(*bg, f.from) - q)));
                tres.push_back(static_cast<float>(cv::norm(f.to - q)));
            }
            std::sort(err.begin(), err.end()), std::sort(tres.begin(), tres.end());
            const cv::Point2f c(0.5f * (image.cols - 1), 0.5f * (image.rows - 1));
            const cv::Point2f rt = rotation_flow(c) - c, rm = tracking::apply(bg->model, c) - c;
            o << ",\"rot_true\":[" << rt.x << "," << rt.y << "],\"rot_model\":[" << rm.x << "," << rm.y
              << "]";
            o << ",\"ego_err\":" << (err.empty() ? -1.0f : err[err.size() / 2])
              << ",\"ego_err_max\":" << (err.empty() ? -1.0f : err.back())
              << ",\"static_true_res\":" << (tres.empty() ? -1.0f : tres[tres.size() / 2]);
        }
        // Static corners away (> 8 px) from every true box, by label: count and median residual.
        std::map<std::string, std::vector<float>> away;
        for (std::size_t fi = 0; fi < r.flow.size(); ++fi) {
            const auto& f = r.flow[fi];
            const std::uint16_t l = label_at(f.to);
            if (l >= sim::label::kMoverBase && l < sim::label::kWallBase) continue;
            bool near = false;
            for (const auto& t : truth.objects) {
                const std::array<int, 4> g{t.bbox[0] - 8, t.bbox[1] - 8, t.bbox[2] + 16, t.bbox[3] + 16};
                near = near || (t.bbox[2] > 0 && inside(g, f.to));
            }
            away[near ? std::string("near") : std::string(label_kind(l))].push_back((*cd)[fi].residual);
        }
        o << ",\"static_by\":{";
        bool fst = true;
        for (auto& [k, v] : away) {
            std::sort(v.begin(), v.end());
            o << (fst ? "" : ",") << "\"" << k << "\":[" << v.size() << "," << v[v.size() / 2] << "]";
            fst = false;
        }
        o << "}";
        o << ",\"n_flow\":" << r.flow.size() << ",\"n_on_movers\":" << on_movers
          << ",\"static_res_med\":" << (static_res.empty() ? -1.0f : static_res[static_res.size() / 2]);
    }
    if (cd)
        o << ",\"thr\":" << ego->mover_threshold()
          << ",\"wthr\":" << (std::isfinite(ego->window_threshold()) ? ego->window_threshold() : -1.0);
    if (bg && bg->valid && !prev.empty()) {
        // Shadow-test values of the frame's residual movers on true movers and on the floor (diagnostics).
        std::vector<cv::Point2f> on_mover, on_floor;
        for (const auto& f : r.flow) {
            if (cv::norm(f.to - tracking::predict(*bg, f.from)) <= 0.5) continue;
            const std::uint16_t l = label_at(f.to);
            if (l >= sim::label::kMoverBase && l < sim::label::kWallBase) on_mover.push_back(f.to);
            if (l == sim::label::kFloor) on_floor.push_back(f.to);
        }
        // [count, share] per set: the pooled shadow test (achromatic_change) of those corners.
        // then with the gain test (achromatic_change's gain_tolerance 0.1, 0.2) and the floor's warp.
        o << ",\"sh_mover\":[" << on_mover.size() << ","
          << tracking::achromatic_change(image, prev, bg->model, on_mover, 3) << ","
          << tracking::achromatic_change(image, prev, bg->model, on_mover, 3, 0.1) << ","
          << tracking::achromatic_change(image, prev, bg->model, on_mover, 3, 0.2) << ","
          << tracking::achromatic_change(image, prev, *bg, on_mover, 3, 0.1) << "],\"sh_floor\":["
          << on_floor.size() << "," << tracking::achromatic_change(image, prev, bg->model, on_floor, 3) << ","
          << tracking::achromatic_change(image, prev, bg->model, on_floor, 3, 0.1) << ","
          << tracking::achromatic_change(image, prev, bg->model, on_floor, 3, 0.2) << ","
          << tracking::achromatic_change(image, prev, *bg, on_floor, 3, 0.1);
        o << "]";
    }
    o << "}\n";
    return o.str();
}

}  // namespace

void add_score(TrackingScore& total, const TrackingScore& s) {
    total.frames += s.frames;
    total.mover_frames += s.mover_frames;
    total.correct += s.correct;
    total.correct_mover_frames += s.correct_mover_frames;
    total.correct_empty_frames += s.correct_empty_frames;
    total.true_movers += s.true_movers;
    total.recalled += s.recalled;
    total.centre_error_sum += s.centre_error_sum;
    total.false_alarm_frames += s.false_alarm_frames;
    total.missed_frames += s.missed_frames;
    total.processed += s.processed;
    total.ms_sum += s.ms_sum;
}

double thread_cpu_ms() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

double process_cpu_ms() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

void keep_freed_memory() {
#if defined(__GLIBC__)
    mallopt(M_MMAP_THRESHOLD,
            32 << 20);  // (glibc maximum) buffers below 32 MB come from the heap and stay mapped
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
#endif
}

Result<TrackingStream> tracking_stream(int index, sim::MountKind camera, std::uint64_t seed) {
    const int recipe = ((index % kRecipes) + kRecipes) % kRecipes;
    TrackingStream out;
    out.index = index;
    out.recipe = kRecipeNames[recipe];
    cv::RNG rng(seed * 7919 + 17);
    Result<sim::Scenario> loaded = Error{"no scenario", "tracking_stream"};
    switch (recipe) {
        case 0:
            loaded = load("open-floor", seed);
            break;
        case 1:
        case 2:
        case 3:
        case 6:
        case 7:
            loaded = load("people-crossing", seed);
            break;
        case 4:
            loaded = load("rolling-objects", seed);
            break;
        case 5:
            loaded = load("corridor", seed);
            break;
        case 8:
            loaded = load("mixed-walk", seed);
            break;
        case 9:
            loaded = load("wall-ahead", seed);
            break;
    }
    if (!loaded) return loaded.error();
    sim::Scenario s = std::move(*loaded);
    auto& movers = s.scene.movers;
    switch (recipe) {
        case 1:  // one person, near
            movers.resize(1);
            cross_at(movers[0], rng.uniform(1.6, 2.2), rng.uniform(0.0, 1.0) < 0.5 ? 1 : -1, rng);
            break;
        case 2:  // one person, far
            movers.resize(1);
            cross_at(movers[0], rng.uniform(3.2, 4.5), rng.uniform(0.0, 1.0) < 0.5 ? 1 : -1, rng);
            break;
        case 3: {  // two people crossing each other in opposite directions
            movers.resize(1);
            movers.push_back(movers[0]);
            movers[1].id = 2;
            movers[1].material.colour = cv::Vec3f(movers[0].material.colour[2], movers[0].material.colour[0],
                                                  movers[0].material.colour[1]);
            const double x = rng.uniform(1.6, 2.4);
            cross_at(movers[0], x, 1, rng);
            cross_at(movers[1], x + rng.uniform(0.3, 0.8), -1, rng);
            break;
        }
        case 6: {  // a person passing behind a pillar
            movers.resize(1);
            const double x = rng.uniform(2.0, 2.8);
            cross_at(movers[0], x, rng.uniform(0.0, 1.0) < 0.5 ? 1 : -1, rng);
            movers[0].start_time_s = 0.0;
            sim::Box pillar;
            pillar.centre = {x - rng.uniform(0.6, 0.9), rng.uniform(-0.25, 0.25)};
            pillar.yaw = 0;
            pillar.size_m = {0.15, rng.uniform(0.15, 0.3), 1.6};
            pillar.material.texture = sim::TextureKind::Bricks;
            pillar.material.colour = {0.35f, 0.4f, 0.65f};
            s.scene.boxes.push_back(pillar);
            break;
        }
        case 7: {  // several: three people and a ball at various distances
            movers.resize(1);
            for (int i = 1; i < 3; ++i) {
                movers.push_back(movers[0]);
                movers[i].id = i + 1;
                movers[i].height_m = rng.uniform(0.75, 1.25);
                movers[i].speed_mps = rng.uniform(0.35, 0.9);
                movers[i].material.colour = cv::Vec3f(static_cast<float>(rng.uniform(0.1, 0.9)),
                                                      static_cast<float>(rng.uniform(0.1, 0.9)),
                                                      static_cast<float>(rng.uniform(0.1, 0.9)));
            }
            cross_at(movers[0], rng.uniform(1.2, 1.8), 1, rng);
            cross_at(movers[1], rng.uniform(2.0, 2.8), -1, rng);
            cross_at(movers[2], rng.uniform(3.0, 4.0), 1, rng);
            sim::Mover ball;
            ball.id = 4;
            ball.kind = sim::MoverKind::Ball;
            ball.height_m = rng.uniform(0.15, 0.3);
            ball.speed_mps = rng.uniform(0.5, 1.0);
            ball.material.texture = sim::TextureKind::Tiles;
            ball.material.colour = {0.1f, 0.3f, 0.9f};
            cross_at(ball, rng.uniform(1.4, 2.2), -1, rng);
            movers.push_back(ball);
            break;
        }
        default:
            break;  // the built-in scenario as it comes
    }
    if (recipe == 0 || recipe == 9) movers.clear();
    s.camera = camera;
    if (camera == sim::MountKind::Fixed) s.walking = false;
    s.name += std::string("/") + out.recipe;
    out.scenario = std::move(s);
    return out;
}

void score_frame(const tracking::TrackResult& result, const sim::FrameTruth& truth,
                 const std::vector<sim::Mover>& movers, double fps, const TrackingEvalParams& params,
                 TrackingScore& score) {
    auto inside = [](const std::array<int, 4>& b, const cv::Point2f& p) {
        return p.x >= b[0] && p.y >= b[1] && p.x < b[0] + b[2] && p.y < b[1] + b[3];
    };
    auto moving = [&](int id) {
        for (const auto& m : movers) {
            if (m.id != id) continue;
            const double dt = 1.0 / (fps > 0 ? fps : 30.0);
            const Eigen::Vector2d a = sim::mover_position(m, truth.t - dt),
                                  b = sim::mover_position(m, truth.t);
            return (b - a).norm() / dt > 0.05;
        }
        return false;
    };
    std::vector<const sim::ObjectTruth*> visible, significant;
    for (const auto& o : truth.objects) {
        if (o.bbox[2] <= 0 || o.bbox[3] <= 0) continue;
        visible.push_back(&o);
        if (o.visible_fraction >= params.min_visible && o.bbox[2] * o.bbox[3] >= params.min_area_px &&
            moving(o.id))
            significant.push_back(&o);
    }
    for (const auto* o : significant) {
        ++score.true_movers;
        double best = std::numeric_limits<double>::infinity();
        for (const auto& r : result.objects)
            if (inside(o->bbox, r.centre))
                best = std::min(best, std::hypot(r.centre.x - o->x, r.centre.y - o->y));
        if (std::isfinite(best)) {
            ++score.recalled;
            score.centre_error_sum += best;
        }
    }
    if (!significant.empty()) {
        bool ok = !result.objects.empty();
        for (const auto& r : result.objects) {
            bool in_some = false;
            for (const auto* o : visible) in_some = in_some || inside(o->bbox, r.centre);
            ok = ok && in_some;
        }
        bool false_alarm = false;
        for (const auto& r : result.objects) {
            bool in_some = false;
            for (const auto* o : visible) in_some = in_some || inside(o->bbox, r.centre);
            false_alarm = false_alarm || !in_some;
        }
        ++score.frames;
        ++score.mover_frames;
        score.false_alarm_frames += false_alarm;
        score.missed_frames += result.objects.empty();
        score.correct += ok;
        score.correct_mover_frames += ok;
    } else if (visible.empty()) {
        const bool ok = result.objects.empty();
        ++score.frames;
        score.false_alarm_frames += !ok;
        score.correct += ok;
        score.correct_empty_frames += ok;
    }
}

Result<std::vector<TrackingEvalRow>> evaluate_tracking(const TrackingEvalParams& params,
                                                       std::ostream* progress) {
    if (params.streams < 1) return Error{"must be >= 1", "streams"};
    if (params.frames < 2) return Error{"must be >= 2", "frames"};
    if (params.features.empty() || params.methods.empty() || params.mounts.empty())
        return Error{"nothing to evaluate", "features/methods/mounts"};
    const int threads_before = cv::getNumThreads();
    if (params.single_thread) cv::setNumThreads(1);

    std::ofstream diag_out;
    if (!params.diag_file.empty()) {
        diag_out.open(params.diag_file);
        if (!diag_out) {
            cv::setNumThreads(threads_before);
            return Error{"cannot write " + params.diag_file, "diag"};
        }
    }
    const bool diag = diag_out.is_open();
    std::vector<TrackingEvalRow> rows;
    for (auto mount : params.mounts)
        for (auto method : params.methods)
            for (int f : params.features)
                rows.push_back({method, mount, f, params.gyro && method == tracking::Method::EgoMotion, {}});

    std::vector<double> gyro_err;  // --gyro --verbose: the prior's error against the true rotation
    for (auto mount : params.mounts) {
        for (int s = 0; s < params.streams; ++s) {
            auto stream = tracking_stream(s, mount, params.seed + static_cast<std::uint64_t>(s));
            if (!stream) {
                cv::setNumThreads(threads_before);
                return stream.error();
            }
            const std::vector<sim::Mover> movers = stream->scenario.scene.movers;
            const double fps = stream->scenario.fps;
            sim::SimulatedRobot robot(stream->scenario, params.size,
                                      params.seed + static_cast<std::uint64_t>(s));
            std::vector<cv::Mat> frames, labels, depths;
            const CameraIntrinsics K = CameraIntrinsics::from_hfov(params.size.width, params.size.height,
                                                                   stream->scenario.mount.hfov_deg);
            std::vector<sim::FrameTruth> truths;
            // The robot's samples that arrived by each frame's time (telemetry_until's order), fed to a
            // GyroWindow as the pipeline feeds its own.
            std::vector<std::vector<Telemetry>> arrived(static_cast<std::size_t>(params.frames));
            for (int i = 0; i < params.frames; ++i) {
                auto f = robot.next_frame();
                if (params.gyro) arrived[static_cast<std::size_t>(i)] = robot.telemetry_until(f.t);
                frames.push_back(f.image);
                if (diag || params.oracle_background) labels.push_back(f.labels), depths.push_back(f.depth);
                truths.push_back(std::move(f.truth));
            }
            int with_movers = 0;
            for (const auto& t : truths) with_movers += t.objects.empty() ? 0 : 1;
            std::ostringstream per_row;
            for (auto& row : rows) {
                if (row.camera != mount) continue;
                TrackingScore stream_score;
                tracking::TrackerParams tp = params.tracker;
                tp.features = row.features;
                auto tracker = tracking::make_tracker(row.method, tp);
                auto* ego = dynamic_cast<tracking::EgoMotionTracker*>(tracker.get());
                GyroWindow gyro;
                for (int i = 0; i < params.frames; ++i) {
                    if (ego && params.oracle_background && i > 0) {
                        // The floor model fitted to the true motion of static pixels (every 8th).
                        ego->set_background_oracle([&, i](cv::Size size) {
                            std::vector<cv::Point2f> from, to;
                            const cv::Mat& dp = depths[i - 1];
                            const cv::Mat& lb = labels[i - 1];
                            for (int y = 4; y < dp.rows; y += 8)
                                for (int x = 4; x < dp.cols; x += 8) {
                                    const std::uint16_t l = lb.at<std::uint16_t>(y, x);
                                    if (l >= sim::label::kMoverBase && l < sim::label::kWallBase) continue;
                                    const float z = dp.at<float>(y, x);
                                    if (!std::isfinite(z) || z <= 0) continue;
                                    const Eigen::Vector3d pw = truths[i - 1].camera.camera_to_world(
                                        K.ray(x + 0.5, y + 0.5) * static_cast<double>(z));
                                    const Eigen::Vector3d pn = truths[i].camera.world_to_camera(pw);
                                    if (pn.z() <= 0.01) continue;
                                    const cv::Point2d u = K.project(pn);
                                    from.emplace_back(static_cast<float>(x), static_cast<float>(y));
                                    to.emplace_back(static_cast<float>(u.x - 0.5),
                                                    static_cast<float>(u.y - 0.5));
                                }
                            tracking::FloorGeometry fg;
                            fg.height_m = tp.camera_height_m, fg.pitch_deg = tp.camera_pitch_deg;
                            fg.max_translation_m = tp.camera_max_translation_m;
                            return tracking::fit_rotation_floor(from, to, tp.ransac_threshold_px, size,
                                                                tp.camera_hfov_deg, fg);
                        });
                    }
                    const double c0 = thread_cpu_ms();
                    if (row.gyro) gyro.add(arrived[static_cast<std::size_t>(i)]);
                    const auto prior = row.gyro ? gyro.rotation_to(truths[i].t) : std::nullopt;
                    if (prior) {
                        const cv::Matx33d& rg = *prior;
                        tracker->set_rotation_prior(rg);
                        if (progress && row.method == tracking::Method::EgoMotion) {
                            // The prior's yaw and pitch flow at the image centre against the truth's.
                            const Eigen::Matrix3d rt = truths[i].camera.world_from_camera().transpose() *
                                                       truths[i - 1].camera.world_from_camera();
                            cv::Matx33d rtc;
                            for (int a = 0; a < 3; ++a)
                                for (int b = 0; b < 3; ++b) rtc(a, b) = rt(a, b);
                            const cv::Vec3d wg = tracking::rotation_coefficients(rg),
                                            wt = tracking::rotation_coefficients(rtc);
                            gyro_err.push_back(K.fx * std::abs(wg[1] - wt[1]));
                            gyro_err.push_back(K.fx * std::abs(wg[0] - wt[0]));
                        }
                    }
                    auto r = tracker->process(frames[i]);
                    stream_score.processed += 1;
                    stream_score.ms_sum += thread_cpu_ms() - c0;
                    if (i == 0) continue;  // no flow on the first frame
                    const TrackingScore before = stream_score;
                    score_frame(r, truths[i], movers, fps, params, stream_score);
                    if (diag && stream_score.frames > before.frames)
                        diag_out << diag_line(
                            s, stream->recipe, i, r, truths[i], labels[i], before, stream_score, movers, fps,
                            params, ego ? &ego->background() : nullptr, frames[i], frames[i - 1], ego,
                            labels[i - 1],
                            [&](const cv::Point2f& from, cv::Point2f& q) {
                                const cv::Mat& dp = depths[i - 1];
                                const int x = cvRound(from.x), y = cvRound(from.y);
                                if (dp.empty() || x < 0 || y < 0 || x >= dp.cols || y >= dp.rows)
                                    return false;
                                const float z = dp.at<float>(y, x);
                                if (!std::isfinite(z) || z <= 0) return false;
                                const Eigen::Vector3d pc = K.ray(from.x + 0.5, from.y + 0.5) * z;
                                const Eigen::Vector3d pw = truths[i - 1].camera.camera_to_world(pc);
                                const Eigen::Vector3d pn = truths[i].camera.world_to_camera(pw);
                                if (pn.z() <= 0.01) return false;
                                const cv::Point2d u = K.project(pn);
                                q = cv::Point2f(static_cast<float>(u.x - 0.5), static_cast<float>(u.y - 0.5));
                                return true;
                            },
                            [&](const cv::Point2f& from) {
                                // A point at infinity: the camera's rotation only.
                                const Eigen::Vector3d d = K.ray(from.x + 0.5, from.y + 0.5);
                                const Eigen::Vector3d dw = truths[i - 1].camera.world_from_camera() * d;
                                const Eigen::Vector3d dn =
                                    truths[i].camera.world_from_camera().transpose() * dw;
                                const cv::Point2d u = K.project(dn);
                                return cv::Point2f(static_cast<float>(u.x - 0.5),
                                                   static_cast<float>(u.y - 0.5));
                            });
                    if (!params.dump_dir.empty() && stream_score.frames > before.frames &&
                        stream_score.correct == before.correct) {
                        char name[160];
                        std::snprintf(
                            name, sizeof name, "s%02d_%s_%s%d_f%03d_%s", s, stream->recipe.c_str(),
                            tracking::to_string(row.method), row.features, i,
                            stream_score.false_alarm_frames > before.false_alarm_frames ? "false" : "missed");
                        dump_frame(params.dump_dir, name, frames[i], r, truths[i], params);
                        if (ego && !ego->change().empty()) {
                            // The change map (change_cell_px): 1 - correlation, 0..1 as black..white.
                            cv::Mat c8;
                            ego->change().convertTo(c8, CV_8U, 255.0);
                            cv::resize(c8, c8, frames[i].size() * 2, 0, 0, cv::INTER_NEAREST);
                            cv::imwrite(params.dump_dir + "/" + name + "_change.png", c8);
                        }
                    }
                }
                add_score(row.score, stream_score);
                const auto& q = stream_score;
                per_row << "  " << tracking::to_string(row.method) << " " << row.features << ": accuracy "
                        << q.correct << "/" << q.frames << ", recall " << q.recalled << "/" << q.true_movers
                        << ", false-alarm frames " << q.false_alarm_frames << ", missed frames "
                        << q.missed_frames << "\n";
            }
            if (progress)
                *progress << "stream " << s << " (" << (mount == sim::MountKind::Fixed ? "fixed" : "walking")
                          << ", " << stream->recipe << ", " << movers.size() << " movers, " << with_movers
                          << "/" << params.frames << " frames with a visible mover)\n"
                          << per_row.str() << std::flush;
        }
    }
    if (progress && !gyro_err.empty()) {
        std::sort(gyro_err.begin(), gyro_err.end());
        *progress
            << "gyro prior: |rotation flow error| at the image centre (yaw and pitch, px per frame): median "
            << gyro_err[gyro_err.size() / 2] << ", 90 % " << gyro_err[gyro_err.size() * 9 / 10] << ", max "
            << gyro_err.back() << "\n";
    }
    cv::setNumThreads(threads_before);
    return rows;
}

namespace {
const char* mount_name(sim::MountKind m) {
    return m == sim::MountKind::Fixed ? "fixed" : "walking";
}
std::string fmt(double v, int decimals) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}
}  // namespace

std::string tracking_markdown(const std::vector<TrackingEvalRow>& rows) {
    std::ostringstream out;
    std::vector<tracking::Method> methods;
    for (const auto& r : rows)
        if (std::find(methods.begin(), methods.end(), r.method) == methods.end()) methods.push_back(r.method);
    for (auto method : methods) {
        out << "\nMethod `" << tracking::to_string(method) << "`\n\n"
            << "| camera | num_features | processing time (ms) | tracking accuracy (%) | recall (%) | "
               "centre error (px) | accuracy, mover frames (%) | accuracy, empty frames (%) | frames | gyro "
               "|\n"
            << "|---|---|---|---|---|---|---|---|---|---|\n";
        TrackingScore total;
        int n = 0;
        for (const auto& r : rows) {
            if (r.method != method) continue;
            const auto& s = r.score;
            out << "| " << mount_name(r.camera) << " | " << r.features << " | " << fmt(s.ms_per_frame(), 2)
                << " | " << fmt(s.accuracy(), 2) << " | " << fmt(s.recall(), 2) << " | "
                << fmt(s.mean_centre_error(), 1) << " | " << fmt(s.mover_accuracy(), 2) << " | "
                << fmt(s.empty_accuracy(), 2) << " | " << s.frames << " | " << (r.gyro ? "yes" : "no")
                << " |\n";
            add_score(total, s);
            ++n;
        }
        if (n > 1)
            out << "| average | | " << fmt(total.ms_per_frame(), 2) << " | " << fmt(total.accuracy(), 2)
                << " | " << fmt(total.recall(), 2) << " | " << fmt(total.mean_centre_error(), 1) << " | "
                << fmt(total.mover_accuracy(), 2) << " | " << fmt(total.empty_accuracy(), 2) << " | "
                << total.frames << " | |\n";
    }
    return out.str();
}

std::string tracking_csv(const std::vector<TrackingEvalRow>& rows) {
    std::ostringstream out;
    out << "method,camera,features,ms_per_frame,accuracy,recall,centre_error_px,accuracy_mover_frames,"
           "accuracy_empty_frames,frames,mover_frames,correct,true_movers,recalled,false_alarm_frames,"
           "missed_frames,gyro\n";
    for (const auto& r : rows) {
        const auto& s = r.score;
        out << tracking::to_string(r.method) << "," << mount_name(r.camera) << "," << r.features << ","
            << fmt(s.ms_per_frame(), 3) << "," << fmt(s.accuracy(), 3) << "," << fmt(s.recall(), 3) << ","
            << fmt(s.mean_centre_error(), 3) << "," << fmt(s.mover_accuracy(), 3) << ","
            << fmt(s.empty_accuracy(), 3) << "," << s.frames << "," << s.mover_frames << "," << s.correct
            << "," << s.true_movers << "," << s.recalled << "," << s.false_alarm_frames << ","
            << s.missed_frames << "," << (r.gyro ? 1 : 0) << "\n";
    }
    return out.str();
}

}  // namespace ers::pipeline
