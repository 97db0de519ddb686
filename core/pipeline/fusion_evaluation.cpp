#include "pipeline/fusion_evaluation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <tuple>

#include "common/resources.hpp"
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
    auto add = [&](const Key& k, double err, bool in_range) {
        Bucket& b = buckets[k];
        if (in_range) ++b.in_range;
        if (std::isfinite(err)) b.errors.push_back(err);
    };
    const auto& fp = params.fusion;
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
                    const auto rec = recognizer->recognize(frame);
                    in.detected = rec.detected;
                    in.roi = rec.roi;
                    in.cls = rec.cls;
                } else {
                    in.detected = ob.cls != sim::ObstacleClass::None && ob.roi[2] > 0 && ob.roi[3] > 0;
                    in.roi = cv::Rect(ob.roi[0], ob.roi[1], ob.roi[2], ob.roi[3]);
                    in.cls = ob.cls;
                }
                const fusion::ObstacleFusionOutput out = fusion_stage.update(in);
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
                add({"distance", "all", "fused", "%", 5.0}, rel(fused), true);
                const auto& g = out.verdict.geometry;
                if (ob.cls == sim::ObstacleClass::Stairs) {
                    ++seed_geometry_frames;
                    seed_row.truth_riser_m = ob.riser_m;
                    seed_row.truth_tread_m = ob.tread_m;
                    if (same_class && std::isfinite(g.riser_m)) {
                        seed_riser.push_back(100.0 * std::abs(g.riser_m - ob.riser_m));
                        seed_tread.push_back(100.0 * std::abs(g.tread_m - ob.tread_m));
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
                    j["segments"] = out.stair_segments;
                    j["stair_score"] = out.stair_score;
                    j["stair_d"] = num(out.stair_distance_m);
                    j["stair_hidden"] = out.stair_first_riser_hidden;
                    j["stair_inner_edge"] = out.stair_inner_edge;
                    j["pitch_err_deg"] = (out.pose.pitch - truth.camera.pitch) * 180.0 / M_PI;
                    j["roll_err_deg"] = (out.pose.roll - truth.camera.roll) * 180.0 / M_PI;
                    j["height_err_m"] = out.pose.position.z() - truth.camera.position.z();
                    j["gait_phase"] = has_latest ? latest.gait_phase : 0.0;
                    j["telemetry_age_s"] = has_latest ? truth.t - latest.t : -1.0;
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
                    static_cast<double>(std::isfinite(seed_row.truth_riser_m) ? seed_tread.size()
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
    return j;
}

}  // namespace ers::pipeline
