#include "pipeline/fusion_evaluation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <tuple>

#include "common/resources.hpp"
#include "fusion/camera_distance.hpp"
#include "pipeline/frame_source.hpp"
#include "recognition/obstacle_recognizer.hpp"

namespace ers::pipeline {

void median_p90(std::vector<double>& v, double& median, double& p90) {
    median = p90 = 0;
    if (v.empty()) return;
    std::sort(v.begin(), v.end());
    auto q = [&](double f) {
        const double pos = f * (v.size() - 1);
        const auto i = static_cast<std::size_t>(pos);
        const double a = pos - i;
        return i + 1 < v.size() ? (1 - a) * v[i] + a * v[i + 1] : v[i];
    };
    median = q(0.5);
    p90 = q(0.9);
}

namespace {

struct Key {
    std::string quantity, obstacle, source, unit;
    double target;
    bool operator<(const Key& o) const {
        return std::tie(quantity, obstacle, source) < std::tie(o.quantity, o.obstacle, o.source);
    }
};

struct Bucket {
    std::vector<double> errors;
    int in_range = 0;
};

}  // namespace

Result<FusionEvaluation> evaluate_fusion(const FusionEvaluationParams& params) {
    const auto start = std::chrono::steady_clock::now();
    FusionEvaluation e;
    e.params = params;
    std::optional<recognition::ObstacleRecognizer> recognizer;
    if (params.use_recognizer) {
        auto r = recognition::ObstacleRecognizer::load(
            params.models_dir.empty() ? ers::resource_path("models/obstacles") : params.models_dir);
        if (!r) return r.error();
        recognizer.emplace(std::move(*r));
    }
    std::ofstream dump;
    if (!params.dump_jsonl.empty()) {
        dump.open(params.dump_jsonl);
        if (!dump) return Error{"cannot write", params.dump_jsonl};
    }
    std::map<Key, Bucket> buckets;
    std::map<std::string, std::vector<double>> stage_ms;  // per scenario: fusion's thread CPU per frame
    std::map<std::string, std::vector<double>> fit_ms;    // ... on the frames the stair fit ran
    auto add = [&](const Key& k, double err, bool in_range) {
        Bucket& b = buckets[k];
        if (in_range) ++b.in_range;
        if (std::isfinite(err)) b.errors.push_back(err);
    };
    // Per class: (|fused - truth|, stated sd) of each scored frame, for the sd calibration.
    std::map<std::string, std::vector<std::pair<double, double>>> sd_pairs;
    const auto& fp = params.fusion;
    constexpr double kBin = 0.25;
    std::map<std::pair<std::string, int>, std::vector<double>> binned;  // (quantity, bin) -> signed errors
    auto add_binned = [&](const std::string& q, double d, double err) {
        if (std::isfinite(err)) binned[{q, static_cast<int>(std::floor(d / kBin))}].push_back(err);
    };
    for (const std::string& scenario : params.scenarios) {
        for (int seed = params.first_seed; seed < params.first_seed + params.seeds; ++seed) {
            std::ostringstream spec;
            spec << "sim:" << scenario << ",seed=" << seed << ",camera=" << params.camera
                 << ",size=" << params.size.width << "x" << params.size.height;
            auto parsed = parse_sim_spec(spec.str());
            if (!parsed) return parsed.error();
            auto source = SimFrameSource::create(*parsed, spec.str());
            if (!source) return source.error();
            SimFrameSource& src = **source;
            fusion::ObstacleFusionParams run_fp = fp;
            if (params.odometry) run_fp.stride_m = src.robot().scenario().gait.stride_m;
            fusion::ObstacleFusion fusion_stage(run_fp);
            // The recogniser as the pipeline calls it: one stream, frames in order, with the camera view of
            // the newest telemetry (the bundle's track_every, base-row gate and evidence_frames apply).
            recognition::RecognizerStream rec_stream;
            Telemetry latest;
            bool has_latest = false;
            cv::Mat frame;
            std::vector<double> seed_distance, seed_riser, seed_tread, seed_slope;
            int seed_geometry_frames = 0;  // frames in range of a stairs / slope scene
            FusionSeedRow seed_row;
            seed_row.scenario = scenario;
            seed_row.seed = seed;
            for (int i = 0; i < params.frames && src.read(frame); ++i) {
                ++e.frames_total;
                const sim::FrameTruth& truth = src.truth();
                fusion::ObstacleFusionInput in;
                in.frame = frame;
                in.t = truth.t;
                in.intrinsics = src.robot().intrinsics();
                in.mount = src.robot().scenario().mount;
                in.telemetry = src.telemetry();
                if (!in.telemetry.empty()) {
                    latest = in.telemetry.back();
                    has_latest = true;
                }
                in.latest_telemetry = has_latest ? &latest : nullptr;
                const auto& ob = truth.obstacle;
                if (recognizer) {
                    const recognition::CameraView view{
                        in.intrinsics, fusion::camera_pose(in.mount, in.latest_telemetry, truth.t)};
                    const auto rec = has_latest ? recognizer->recognize(frame, view, rec_stream)
                                                : recognizer->recognize(frame, rec_stream);
                    in.detected = rec.detected;
                    in.roi = rec.roi;
                    in.cls = rec.cls;
                } else {
                    in.detected = ob.cls != sim::ObstacleClass::None && ob.roi[2] > 0 && ob.roi[3] > 0;
                    in.roi = cv::Rect(ob.roi[0], ob.roi[1], ob.roi[2], ob.roi[3]);
                    in.roi_kind = fusion::RoiKind::Outline;
                    in.cls = ob.cls;
                }
                // --truth-pose: the simulator's camera pose (heading frame, yaw 0) instead of the
                // telemetry's.
                CameraPose true_pose = truth.camera;
                true_pose.position = Eigen::Vector3d(0, 0, truth.camera.position.z());
                true_pose.yaw = 0;
                if (params.truth_pose) in.pose_override = &true_pose;
                timespec cpu0{}, cpu1{};
                clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu0);
                const fusion::ObstacleFusionOutput out = fusion_stage.update(in);
                clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu1);
                stage_ms[scenario].push_back((cpu1.tv_sec - cpu0.tv_sec) * 1e3 +
                                             (cpu1.tv_nsec - cpu0.tv_nsec) * 1e-6);
                if (out.stair_fit) fit_ms[scenario].push_back(stage_ms[scenario].back());
                const double d = ob.distance_m;
                const bool in_range = ob.cls != sim::ObstacleClass::None && std::isfinite(d) &&
                                      d >= params.min_distance_m && d <= params.max_distance_m;
                if (!in_range) continue;
                const std::string cls = sim::to_string(ob.cls);
                auto rel = [&](double est) {
                    return std::isfinite(est) ? 100.0 * std::abs(est - d) / d : NAN;
                };
                // Per source: each reading offered this frame (camera), and the raw range sensors.
                double camera = NAN;
                for (const auto& m : out.measurements)
                    if (m.source == fusion::DistanceSource::Camera) camera = m.distance_m;
                add({"distance", cls, "camera", "%", 5.0}, rel(camera), true);
                if (ob.cls == sim::ObstacleClass::Wall) {
                    const double us =
                        has_latest ? latest.ultrasonic_m + fp.distance.ultrasonic.offset_m : NAN;
                    const double ir = has_latest ? latest.infrared_m + fp.distance.infrared.offset_m : NAN;
                    add({"distance", cls, "ultrasonic", "%", 5.0}, rel(us), true);
                    add({"distance", cls, "infrared", "%", 5.0}, rel(ir),
                        true);  // coverage: frames with a reading
                }
                const bool same_class = out.verdict.cls == ob.cls;
                const double fused =
                    same_class && out.verdict.distance.valid ? out.verdict.distance.distance_m : NAN;
                add({"distance", cls, "fused", "%", 5.0}, rel(fused), true);
                if (std::isfinite(fused)) seed_distance.push_back(rel(fused));
                if (std::isfinite(fused) && std::isfinite(out.verdict.distance.sd_m))
                    for (const std::string& k : {cls, std::string("all")})
                        sd_pairs[k].emplace_back(std::abs(fused - d), out.verdict.distance.sd_m);
                add({"distance", "all", "fused", "%", 5.0}, rel(fused), true);
                const auto& g = out.verdict.geometry;
                if (ob.cls == sim::ObstacleClass::Stairs) {
                    ++seed_geometry_frames;
                    seed_row.truth_riser_m = ob.riser_m;
                    seed_row.truth_tread_m = ob.tread_m;
                    if (same_class && std::isfinite(g.riser_m)) {
                        seed_riser.push_back(100.0 * std::abs(g.riser_m - ob.riser_m));
                        // A riser may come without a tread (stair_tread_agreement_share): no NaN in the p90.
                        if (std::isfinite(g.tread_m))
                            seed_tread.push_back(100.0 * std::abs(g.tread_m - ob.tread_m));
                    }
                    if (same_class) {
                        add_binned("tread", d, 100.0 * (g.tread_m - ob.tread_m));
                        add_binned("riser", d, 100.0 * (g.riser_m - ob.riser_m));
                        add_binned("tread (fit)", d, 100.0 * (out.frame_geometry.tread_m - ob.tread_m));
                        if (std::isfinite(fused)) add_binned("distance", d, 100.0 * (fused - d) / d);
                    }
                    add({"riser", cls, "vision", "cm", 1.0},
                        same_class ? 100.0 * std::abs(g.riser_m - ob.riser_m) : NAN, true);
                    add({"tread", cls, "vision", "cm", 2.0},
                        same_class ? 100.0 * std::abs(g.tread_m - ob.tread_m) : NAN, true);
                    add({"steps", cls, "vision", "steps", 0.0},
                        same_class && g.steps > 0 ? std::abs(g.steps - ob.steps) : NAN, true);
                } else if (ob.cls == sim::ObstacleClass::Slope) {
                    ++seed_geometry_frames;
                    seed_row.truth_slope_deg = ob.slope_deg;
                    if (same_class && std::isfinite(g.slope_deg))
                        seed_slope.push_back(std::abs(g.slope_deg - ob.slope_deg));
                    add({"slope", cls, "ultrasonic+camera", "deg", 2.0},
                        same_class ? std::abs(g.slope_deg - ob.slope_deg) : NAN, true);
                } else if (ob.cls == sim::ObstacleClass::Wall && std::isfinite(ob.height_m)) {
                    add({"wall height", cls, "vision", "cm", 0.0},
                        same_class ? 100.0 * std::abs(g.height_m - ob.height_m) : NAN,
                        std::isfinite(g.height_m));
                }
                if (dump.is_open()) {
                    auto num = [](double x) { return std::isfinite(x) ? Json(x) : Json(); };
                    const auto& fg = out.frame_geometry;
                    Json j = Json::object();
                    j["scenario"] = scenario;
                    j["seed"] = seed;
                    j["frame"] = i;
                    j["cls"] = cls;
                    j["d_true"] = d;
                    j["fusion_cpu_ms"] = stage_ms[scenario].back();
                    j["stair_fit"] = out.stair_fit;
                    j["d_camera"] = num(camera);
                    j["d_fused"] = num(fused);
                    j["sd_fused"] = num(out.verdict.distance.sd_m);
                    j["used"] = static_cast<int>(out.verdict.distance.used);
                    j["rejected"] = static_cast<int>(out.verdict.distance.rejected);
                    j["riser_true"] = num(ob.riser_m);
                    j["tread_true"] = num(ob.tread_m);
                    j["steps_true"] = ob.steps;
                    j["slope_true"] = num(ob.slope_deg);
                    j["riser"] = num(g.riser_m);
                    j["tread"] = num(g.tread_m);
                    j["steps"] = g.steps;
                    j["slope"] = num(g.slope_deg);
                    j["riser_frame"] = num(fg.riser_m);
                    j["tread_frame"] = num(fg.tread_m);
                    j["steps_frame"] = fg.steps;
                    j["slope_frame"] = num(fg.slope_deg);
                    j["base_row"] = num(fg.base_row_px);
                    j["roi_bottom"] = ob.roi[1] + ob.roi[3];
                    j["roi_true"] = Json::array({ob.roi[0], ob.roi[1], ob.roi[2], ob.roi[3]});
                    j["roi"] = Json::array({in.roi.x, in.roi.y, in.roi.width, in.roi.height});
                    j["base_row_true"] =
                        num(fusion::image_row_of(in.intrinsics, true_pose, Eigen::Vector3d(d, 0.0, 0.0)));
                    j["cls_in"] = in.detected ? std::string(ers::to_string(in.cls)) : std::string("none");
                    j["segments"] = out.stair_segments;
                    j["stair_score"] = out.stair_score;
                    j["stair_rival"] = out.stair_rival_score;
                    j["stair_ambiguous"] = out.stair_ambiguous;
                    j["slope_fit_deg"] = out.slope_fit.ok ? Json(out.slope_fit.angle_deg) : Json();
                    j["slope_fit_rms_m"] = num(out.slope_fit.height_rms_m);
                    j["slope_fit_sd_deg"] = num(out.slope_fit.sd_deg);
                    j["cls_verdict"] = std::string(ers::to_string(out.verdict.cls));
                    j["stair_d"] = num(out.stair_distance_m);
                    j["stair_hidden"] = out.stair_first_riser_hidden;
                    j["stair_inner_edge"] = out.stair_inner_edge;
                    j["stair_probe"] = out.stair_probe;
                    j["stairs_over_slope"] = out.stairs_over_slope;
                    j["probe_riser"] = num(out.probe_riser_m);
                    j["probe_tread"] = num(out.probe_tread_m);
                    j["probe_steps"] = out.probe_steps;
                    j["flight_fits"] = out.flight.fits;
                    j["flight_riser"] = num(out.flight.riser_m);
                    j["flight_riser_agree"] = out.flight.riser_agree;
                    j["flight_steps"] = out.flight.steps;
                    j["flight_steps_agree"] = out.flight.steps_agree;
                    j["flight_step_fits"] = out.flight.step_fits;
                    j["flight_inner_edge"] = num(out.flight.inner_edge);
                    j["flight_at_model_end"] = out.flight.steps_at_model_end;
                    j["slope_over_stairs"] = out.slope_over_stairs;
                    j["box_base_row"] = num(out.box_base_row_px);
                    {
                        Json c = Json::array();
                        for (double row : out.box_candidates) c.push_back(row);
                        j["box_candidates"] = c;
                    }
                    j["box_out_of_view"] = out.box_out_of_view;
                    j["box_reseeded"] = out.box_reseeded;
                    j["track_row"] = num(out.track_row_px);
                    j["d_track"] = num(out.verdict.distance.valid ? out.verdict.distance.distance_m : NAN);
                    j["pitch_err_deg"] = (out.pose.pitch - truth.camera.pitch) * 180.0 / M_PI;
                    j["roll_err_deg"] = (out.pose.roll - truth.camera.roll) * 180.0 / M_PI;
                    j["height_err_m"] = out.pose.position.z() - truth.camera.position.z();
                    j["pitch_true_deg"] = truth.camera.pitch * 180.0 / M_PI;
                    j["height_true_m"] = truth.camera.position.z();
                    j["gait_phase"] = has_latest ? latest.gait_phase : 0.0;
                    j["telemetry_age_s"] = has_latest ? truth.t - latest.t : -1.0;
                    if (ob.cls == sim::ObstacleClass::Stairs && i % 6 == 0 &&
                        !src.robot().scenario().scene.stairs.empty() && in.roi.area() > 0) {
                        // The true flight along the ROI's central column, seen from the true pose, and
                        // the stair fit given the true pose and / or the true first riser's distance.
                        const sim::Stairs& st = src.robot().scenario().scene.stairs.front();
                        CameraPose tp = truth.camera;
                        tp.position = Eigen::Vector3d(0, 0, truth.camera.position.z());
                        const double uc = in.roi.x + in.roi.width / 2.0;
                        if (auto q = fusion::point_on_horizontal_plane(in.intrinsics, tp, uc,
                                                                       in.roi.y + in.roi.height, 0.0)) {
                            const double yw = truth.camera.position.y() + q->y();
                            const double c = std::cos(st.yaw), sn = std::sin(st.yaw);
                            const double dc =
                                st.start.x() - (yw - st.start.y()) * sn / c - truth.camera.position.x();
                            const double te = st.tread_m / c;
                            j["d_column_true"] = dc;
                            Json edges = Json::array();
                            for (const auto& ec : fusion::check_stair_edges(frame, in.roi, in.intrinsics, tp,
                                                                            dc, st.riser_m, te, fp.stairs)) {
                                Json je = Json::array();
                                je.push_back(ec.nose ? 1 : 0);
                                je.push_back(ec.row);
                                je.push_back(num(ec.peak_row - ec.row));
                                je.push_back(ec.strength);
                                edges.push_back(je);
                            }
                            j["edges_true"] = edges;
                            const double dfused =
                                out.verdict.distance.valid ? out.verdict.distance.distance_m : fusion::kNaN;
                            auto fit = [&](const CameraPose& pose, double dist, const char* name) {
                                if (!std::isfinite(dist)) return;
                                const auto s = fusion::estimate_stairs(frame, in.roi, in.intrinsics, pose,
                                                                       dist, fp.stairs);
                                if (!s.ok) return;
                                Json jf = Json::object();
                                jf["score"] = s.score;
                                int steps_truth = 0;
                                jf["score_truth"] =
                                    num(fusion::stair_flight_score(frame, in.roi, in.intrinsics, pose, dc,
                                                                   st.riser_m, te, fp.stairs, &steps_truth));
                                jf["steps_truth"] = steps_truth;
                                jf["steps"] = s.steps;
                                jf["riser"] = s.riser_m;
                                jf["tread"] = s.tread_m;
                                jf["d"] = s.distance_m;
                                jf["hidden"] = s.first_riser_hidden;
                                j[name] = jf;
                            };
                            fit(tp, dc, "fit_true_pose_dist");
                            fit(tp, dfused, "fit_true_pose");
                            fit(out.pose, dc, "fit_true_dist");
                            fit(out.pose, dfused, "fit_fused");
                            j["tread_column_true"] = te;
                        }
                    }
                    j["us"] = has_latest ? num(latest.ultrasonic_m) : Json();
                    j["ir"] = has_latest ? num(latest.infrared_m) : Json();
                    dump << j.dump() << "\n";
                }
            }
            auto p90_of = [](std::vector<double>& v) {
                if (v.empty()) return fusion::kNaN;
                double m = 0, q = 0;
                median_p90(v, m, q);
                return q;
            };
            if (seed_geometry_frames > 0)
                seed_row.geometry_coverage =
                    100.0 *
                    static_cast<double>(std::isfinite(seed_row.truth_riser_m) ? seed_riser.size()
                                                                              : seed_slope.size()) /
                    seed_geometry_frames;
            seed_row.distance_p90 = p90_of(seed_distance);
            seed_row.riser_p90 = p90_of(seed_riser);
            seed_row.tread_p90 = p90_of(seed_tread);
            seed_row.slope_p90 = p90_of(seed_slope);
            e.per_seed.push_back(seed_row);
        }
    }
    for (auto& [k, b] : buckets) {
        FusionErrorRow row;
        row.quantity = k.quantity;
        row.obstacle = k.obstacle;
        row.source = k.source;
        row.unit = k.unit;
        row.target = k.target;
        row.n = static_cast<int>(b.errors.size());
        row.frames_in_range = b.in_range;
        row.frames_estimated = row.n;
        median_p90(b.errors, row.median, row.p90);
        e.rows.push_back(row);
    }
    for (const std::string& scenario : params.scenarios) {
        std::vector<double>& v = stage_ms[scenario];
        FusionEvaluation::StageTime st;
        st.scenario = scenario;
        st.frames = static_cast<int>(v.size());
        for (double x : v) st.mean_ms += x, st.max_ms = std::max(st.max_ms, x);
        if (!v.empty()) st.mean_ms /= v.size();
        median_p90(v, st.median_ms, st.p90_ms);
        std::vector<double>& f = fit_ms[scenario];
        st.fit_frames = static_cast<int>(f.size());
        for (double x : f) st.fit_mean_ms += x;
        if (!f.empty()) st.fit_mean_ms /= f.size();
        median_p90(f, st.fit_median_ms, st.fit_p90_ms);
        e.fusion_cpu.push_back(st);
    }
    for (const char* k : {"wall", "stairs", "slope", "all"}) {
        auto it = sd_pairs.find(k);
        if (it == sd_pairs.end() || it->second.empty()) continue;
        FusionEvaluation::SdCalibration c;
        c.obstacle = k;
        c.frames = static_cast<int>(it->second.size());
        std::vector<double> sds, errs;
        int in1 = 0, in2 = 0;
        for (const auto& [err, sd] : it->second) {
            in1 += err <= sd;
            in2 += err <= 2.0 * sd;
            sds.push_back(sd);
            errs.push_back(err);
        }
        c.within_1sd = 100.0 * in1 / c.frames;
        c.within_2sd = 100.0 * in2 / c.frames;
        double q90 = 0;
        median_p90(sds, c.median_sd_m, q90);
        median_p90(errs, c.median_error_m, q90);
        e.sd_calibration.push_back(c);
    }
    for (const char* q : {"distance", "riser", "tread", "tread (fit)"})
        for (auto& [key, errors] : binned) {
            if (key.first != q) continue;
            FusionDistanceBin b;
            b.quantity = q;
            b.from_m = key.second * kBin;
            b.to_m = b.from_m + kBin;
            b.n = static_cast<int>(errors.size());
            double q90 = 0;
            median_p90(errors, b.signed_median, q90);
            std::vector<double> a(errors.size());
            for (std::size_t k = 0; k < a.size(); ++k) a[k] = std::abs(errors[k]);
            median_p90(a, b.abs_median, b.p90);
            e.by_distance.push_back(b);
        }
    e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return e;
}

std::string to_markdown(const FusionEvaluation& e, bool per_seed) {
    std::ostringstream o;
    o << "Fusion errors against the simulator's ground truth, " << e.params.min_distance_m << "-"
      << e.params.max_distance_m << " m, " << e.params.size.width << "x" << e.params.size.height << ", "
      << e.params.camera << " camera, " << e.params.seeds << " seeds (" << e.params.first_seed << "-"
      << e.params.first_seed + e.params.seeds - 1 << ") x " << e.params.frames << " frames per scenario, "
      << (e.params.use_recognizer ? "real recogniser" : "oracle ROI and class") << " (" << e.frames_total
      << " frames, " << static_cast<int>(e.seconds) << " s)\n\n";
    o << "| quantity | obstacle | source | frames | coverage | median | p90 | target |\n";
    o << "|---|---|---|---:|---:|---:|---:|---:|\n";
    char buf[256];
    for (const auto& r : e.rows) {
        const double coverage = r.frames_in_range ? 100.0 * r.n / r.frames_in_range : 0.0;
        std::string target =
            r.target > 0 ? "<= " + std::to_string(r.target).substr(0, 4) + " " + r.unit : "-";
        std::snprintf(buf, sizeof buf, "| %s | %s | %s | %d | %.0f%% | %.2f %s | %.2f %s | %s |\n",
                      r.quantity.c_str(), r.obstacle.c_str(), r.source.c_str(), r.n, coverage, r.median,
                      r.unit.c_str(), r.p90, r.unit.c_str(), target.c_str());
        o << buf;
    }
    o << "\nFusion stage, thread CPU per frame (ObstacleFusion::update):";
    for (const auto& st : e.fusion_cpu) {
        std::snprintf(buf, sizeof buf, " %s mean %.3f / median %.3f / p90 %.3f / max %.2f ms;",
                      st.scenario.c_str(), st.mean_ms, st.median_ms, st.p90_ms, st.max_ms);
        o << buf;
    }
    for (const auto& st : e.fusion_cpu) {
        if (st.fit_frames == 0) continue;
        std::snprintf(buf, sizeof buf,
                      " %s on its %d stair fit frames mean %.3f / median %.3f / p90 %.3f ms;",
                      st.scenario.c_str(), st.fit_frames, st.fit_mean_ms, st.fit_median_ms, st.fit_p90_ms);
        o << buf;
    }
    o << "\n";
    if (!e.sd_calibration.empty()) {
        o << "\nFused distance's stated sd against its error (share of the frames within 1 / 2 sd; a "
             "calibrated Gaussian: 68 / 95 %):";
        for (const auto& c : e.sd_calibration) {
            std::snprintf(buf, sizeof buf,
                          " %s %.1f / %.1f %% (median sd %.1f cm, error %.1f cm, %d frames);",
                          c.obstacle.c_str(), c.within_1sd, c.within_2sd, 100.0 * c.median_sd_m,
                          100.0 * c.median_error_m, c.frames);
            o << buf;
        }
        o << "\n";
    }
    if (e.params.by_distance && !e.by_distance.empty()) {
        o << "\nStairs by true distance (estimate - truth; the verdict's riser / tread / fused distance, and "
             "\"tread (fit)\": the frame's own stair fit, on the frames it ran):\n\n";
        o << "| quantity | distance | frames | signed median | median abs | p90 abs |\n";
        o << "|---|---|---:|---:|---:|---:|\n";
        for (const auto& b : e.by_distance) {
            const char* unit = b.quantity == "distance" ? "%" : "cm";
            std::snprintf(buf, sizeof buf, "| %s | %.2f-%.2f m | %d | %+.2f %s | %.2f %s | %.2f %s |\n",
                          b.quantity.c_str(), b.from_m, b.to_m, b.n, b.signed_median, unit, b.abs_median,
                          unit, b.p90, unit);
            o << buf;
        }
    }
    if (per_seed) {
        o << "\nPer seed (p90 of the fused distance, riser, tread, slope angle; coverage: share of the "
             "frames "
             "with a riser / tread or angle, the rest said \"no estimate\"; the scene's truth):\n\n";
        o << "| scenario | seed | distance p90 | riser p90 | tread p90 | slope p90 | coverage | truth |\n";
        o << "|---|---:|---:|---:|---:|---:|---:|---|\n";
        auto cell = [](double x, const char* unit) {
            if (!std::isfinite(x)) return std::string("-");
            char b[48];
            std::snprintf(b, sizeof b, "%.2f %s", x, unit);
            return std::string(b);
        };
        for (const auto& r : e.per_seed) {
            std::string truth = "-";
            if (std::isfinite(r.truth_riser_m))
                truth = "riser " + cell(100 * r.truth_riser_m, "cm") + ", tread " +
                        cell(100 * r.truth_tread_m, "cm");
            else if (std::isfinite(r.truth_slope_deg))
                truth = cell(r.truth_slope_deg, "deg");
            o << "| " << r.scenario << " | " << r.seed << " | " << cell(r.distance_p90, "%") << " | "
              << cell(r.riser_p90, "cm") << " | " << cell(r.tread_p90, "cm") << " | "
              << cell(r.slope_p90, "deg") << " | " << cell(r.geometry_coverage, "%") << " | " << truth
              << " |\n";
        }
    }
    return o.str();
}

std::string to_csv(const FusionEvaluation& e) {
    std::ostringstream o;
    o << "quantity,obstacle,source,unit,frames,frames_in_range,median,p90,target\n";
    for (const auto& r : e.rows)
        o << r.quantity << "," << r.obstacle << "," << r.source << "," << r.unit << "," << r.n << ","
          << r.frames_in_range << "," << r.median << "," << r.p90 << "," << r.target << "\n";
    return o.str();
}

Json to_json(const FusionEvaluation& e) {
    Json j = Json::object();
    j["frames"] = e.frames_total;
    j["seconds"] = e.seconds;
    Json rows = Json::array();
    for (const auto& r : e.rows) {
        Json jr = Json::object();
        jr["quantity"] = r.quantity;
        jr["obstacle"] = r.obstacle;
        jr["source"] = r.source;
        jr["unit"] = r.unit;
        jr["frames"] = r.n;
        jr["frames_in_range"] = r.frames_in_range;
        jr["median"] = r.median;
        jr["p90"] = r.p90;
        jr["target"] = r.target;
        rows.push_back(jr);
    }
    j["rows"] = rows;
    Json seeds = Json::array();
    auto num = [](double x) { return std::isfinite(x) ? Json(x) : Json(); };
    for (const auto& r : e.per_seed) {
        Json js = Json::object();
        js["scenario"] = r.scenario;
        js["seed"] = r.seed;
        js["distance_p90"] = num(r.distance_p90);
        js["riser_p90"] = num(r.riser_p90);
        js["tread_p90"] = num(r.tread_p90);
        js["slope_p90"] = num(r.slope_p90);
        js["geometry_coverage"] = num(r.geometry_coverage);
        seeds.push_back(js);
    }
    j["per_seed"] = seeds;
    Json cal = Json::array();
    for (const auto& c : e.sd_calibration) {
        Json jc = Json::object();
        jc["obstacle"] = c.obstacle;
        jc["frames"] = c.frames;
        jc["within_1sd_pct"] = c.within_1sd;
        jc["within_2sd_pct"] = c.within_2sd;
        jc["median_sd_m"] = c.median_sd_m;
        jc["median_error_m"] = c.median_error_m;
        cal.push_back(jc);
    }
    j["sd_calibration"] = cal;
    Json cpu = Json::array();
    for (const auto& st : e.fusion_cpu) {
        Json jc = Json::object();
        jc["scenario"] = st.scenario;
        jc["frames"] = st.frames;
        jc["mean_ms"] = st.mean_ms;
        jc["median_ms"] = st.median_ms;
        jc["p90_ms"] = st.p90_ms;
        jc["max_ms"] = st.max_ms;
        jc["fit_frames"] = st.fit_frames;
        jc["fit_mean_ms"] = st.fit_mean_ms;
        jc["fit_median_ms"] = st.fit_median_ms;
        jc["fit_p90_ms"] = st.fit_p90_ms;
        cpu.push_back(jc);
    }
    j["fusion_cpu"] = cpu;
    if (e.params.by_distance) {
        Json bins = Json::array();
        for (const auto& b : e.by_distance) {
            Json jb = Json::object();
            jb["quantity"] = b.quantity;
            jb["from_m"] = b.from_m;
            jb["to_m"] = b.to_m;
            jb["frames"] = b.n;
            jb["signed_median"] = b.signed_median;
            jb["abs_median"] = b.abs_median;
            jb["p90"] = b.p90;
            bins.push_back(jb);
        }
        j["by_distance"] = bins;
    }
    return j;
}

}  // namespace ers::pipeline
