// Scenario files: JSON or YAML (read with cv::FileStorage), validated field by field. Every error names the
// file and the field ("scene.stairs[0].riser_m: expected a number > 0"). Unknown fields are errors too, so
// typos do not pass silently. The format is documented in docs/simulation.md.
#include <cmath>
#include <fstream>
#include <limits>
#include <opencv2/core.hpp>
#include <optional>
#include <set>
#include <sstream>

#include "common/opencv_error.hpp"
#include "sim/scenario.hpp"
#include "sim/scenario_file_reader.hpp"

namespace ers::sim {

namespace {
using detail::kAny;
using detail::kDeg;
using detail::kFraction;
using detail::kNonNegative;
using detail::kPositive;
using detail::Range;
using Reader = detail::ScenarioReader;

void read_scene(Reader& r, const cv::FileNode& n, const std::string& path, Scene& scene) {
    if (!r.map(n, path, {"floor", "light", "sky_colour", "walls", "stairs", "slopes", "boxes", "movers"}))
        return;
    r.material(n, path, "floor", scene.floor);
    const cv::FileNode light = n["light"];
    if (!light.empty()) {
        const std::string lp = path + ".light";
        if (r.map(light, lp, {"direction", "directional", "ambient", "shadows"})) {
            double d[3];
            if (r.vec(light, lp, "direction", d, 3)) {
                scene.light.direction = {d[0], d[1], d[2]};
                if (scene.light.direction.norm() < 1e-9 || d[2] >= 0)
                    r.fail(lp + ".direction", "expected a direction pointing down (z < 0)");
            }
            r.number(light, lp, "directional", scene.light.directional, kNonNegative);
            r.number(light, lp, "ambient", scene.light.ambient, kNonNegative);
            r.boolean(light, lp, "shadows", scene.light.shadows);
        }
    }
    r.colour(n, path, "sky_colour", scene.sky_colour);
    r.list(n, path, "walls", scene.walls, [&](const cv::FileNode& w, const std::string& p, Wall& wall) {
        if (!r.map(w, p, {"centre", "yaw_deg", "width_m", "height_m", "thickness_m", "material"})) return;
        r.xy(w, p, "centre", wall.centre);
        r.angle(w, p, "yaw_deg", wall.yaw);
        r.number(w, p, "width_m", wall.width_m, kPositive);
        r.number(w, p, "height_m", wall.height_m, kPositive);
        r.number(w, p, "thickness_m", wall.thickness_m, kPositive);
        r.material(w, p, "material", wall.material);
    });
    r.list(n, path, "stairs", scene.stairs, [&](const cv::FileNode& s, const std::string& p, Stairs& st) {
        if (!r.map(s, p,
                   {"start", "yaw_deg", "steps", "riser_m", "tread_m", "width_m", "landing_m", "material",
                    "tread_material", "riser_material"}))
            return;
        r.xy(s, p, "start", st.start);
        r.angle(s, p, "yaw_deg", st.yaw);
        r.integer(s, p, "steps", st.steps, 1, 50);
        r.number(s, p, "riser_m", st.riser_m, kPositive);
        r.number(s, p, "tread_m", st.tread_m, kPositive);
        r.number(s, p, "width_m", st.width_m, kPositive);
        r.number(s, p, "landing_m", st.landing_m, kNonNegative);
        r.material(s, p, "material", st.tread_material);
        if (!s["material"].empty()) st.riser_material = st.tread_material;
        r.material(s, p, "tread_material", st.tread_material);
        r.material(s, p, "riser_material", st.riser_material);
    });
    r.list(n, path, "slopes", scene.slopes, [&](const cv::FileNode& s, const std::string& p, Slope& sl) {
        if (!r.map(s, p, {"start", "yaw_deg", "angle_deg", "length_m", "width_m", "top_m", "material"}))
            return;
        r.xy(s, p, "start", sl.start);
        r.angle(s, p, "yaw_deg", sl.yaw);
        r.number(s, p, "angle_deg", sl.angle_deg, Range{0, 60, true});
        r.number(s, p, "length_m", sl.length_m, kPositive);
        r.number(s, p, "width_m", sl.width_m, kPositive);
        r.number(s, p, "top_m", sl.top_m, kNonNegative);
        r.material(s, p, "material", sl.material);
    });
    r.list(n, path, "boxes", scene.boxes, [&](const cv::FileNode& b, const std::string& p, Box& box) {
        if (!r.map(b, p, {"centre", "yaw_deg", "size_m", "material"})) return;
        r.xy(b, p, "centre", box.centre);
        r.angle(b, p, "yaw_deg", box.yaw);
        double s[3];
        if (r.vec(b, p, "size_m", s, 3, kPositive)) box.size_m = {s[0], s[1], s[2]};
        r.material(b, p, "material", box.material);
    });
    int next_id = 1;
    r.list(n, path, "movers", scene.movers, [&](const cv::FileNode& m, const std::string& p, Mover& mv) {
        mv.id = next_id++;
        if (!r.map(m, p,
                   {"id", "kind", "path", "speed_mps", "start_time_s", "loop", "height_m", "material",
                    "second_material"}))
            return;
        r.integer(m, p, "id", mv.id, 1, 899);
        std::string kind = "human";
        r.string(m, p, "kind", kind);
        if (kind == "human")
            mv.kind = MoverKind::Human;
        else if (kind == "ball")
            mv.kind = MoverKind::Ball;
        else if (kind == "cart")
            mv.kind = MoverKind::Cart;
        else
            r.fail(p + ".kind", "expected human, ball or cart");
        const cv::FileNode pts = m["path"];
        if (!pts.empty()) {
            if (!pts.isSeq() || pts.size() < 1) {
                r.fail(p + ".path", "expected a list of [x, y] points");
            } else {
                mv.path.clear();
                for (int i = 0; i < static_cast<int>(pts.size()) && !r.failed(); ++i) {
                    const cv::FileNode pt = pts[i];
                    const std::string pp = p + ".path[" + std::to_string(i) + "]";
                    if (!pt.isSeq() || pt.size() != 2 || (!pt[0].isInt() && !pt[0].isReal()) ||
                        (!pt[1].isInt() && !pt[1].isReal()))
                        r.fail(pp, "expected [x, y] in metres");
                    else
                        mv.path.push_back({static_cast<double>(pt[0]), static_cast<double>(pt[1])});
                }
            }
        }
        r.number(m, p, "speed_mps", mv.speed_mps, kNonNegative);
        r.number(m, p, "start_time_s", mv.start_time_s, kNonNegative);
        r.boolean(m, p, "loop", mv.loop);
        r.number(m, p, "height_m", mv.height_m, kPositive);
        r.material(m, p, "material", mv.material);
        r.material(m, p, "second_material", mv.second_material);
    });
    std::set<int> ids;
    for (std::size_t i = 0; i < scene.movers.size() && !r.failed(); ++i)
        if (!ids.insert(scene.movers[i].id).second)
            r.fail(path + ".movers[" + std::to_string(i) + "].id", "duplicate mover id");
}

void read_scenario(Reader& r, const cv::FileNode& root, Scenario& s) {
    if (!r.map(root, "",
               {"name", "description", "base", "fps", "camera", "walking", "auto_climb", "turn_rate_deg_s",
                "start", "mount", "gait", "sensors", "effects", "scene"}))
        return;
    r.string(root, "", "name", s.name);
    r.string(root, "", "description", s.description);
    r.number(root, "", "fps", s.fps, Range{0, 1000, true});
    if (!root["camera"].empty()) {
        std::string cam;
        r.string(root, "", "camera", cam);
        if (cam == "fixed")
            s.camera = MountKind::Fixed;
        else if (cam == "walking")
            s.camera = MountKind::Walking;
        else if (!r.failed())
            r.fail("camera", "expected fixed or walking");
    }
    r.boolean(root, "", "walking", s.walking);
    r.boolean(root, "", "auto_climb", s.auto_climb);
    double turn = s.turn_rate_rad_s / kDeg;
    r.number(root, "", "turn_rate_deg_s", turn, Range{-90, 90});
    s.turn_rate_rad_s = turn * kDeg;
    const cv::FileNode start = root["start"];
    if (!start.empty() && r.map(start, "start", {"x", "y", "yaw_deg"})) {
        r.number(start, "start", "x", s.start_xy.x());
        r.number(start, "start", "y", s.start_xy.y());
        r.angle(start, "start", "yaw_deg", s.start_yaw);
    }
    const cv::FileNode mount = root["mount"];
    if (!mount.empty() && r.map(mount, "mount", {"height_m", "pitch_deg", "hfov_deg"})) {
        r.number(mount, "mount", "height_m", s.mount.height_m, kPositive);
        r.number(mount, "mount", "pitch_deg", s.mount.pitch_deg, Range{-80, 80});
        r.number(mount, "mount", "hfov_deg", s.mount.hfov_deg, Range{5, 170});
    }
    const cv::FileNode g = root["gait"];
    if (!g.empty() && r.map(g, "gait",
                            {"step_frequency_hz", "stride_m", "bob_m", "sway_m", "roll_deg", "pitch_deg",
                             "yaw_deg", "heel_strike_deg", "heel_strike_m", "double_support"})) {
        GaitParams& p = s.gait;
        r.number(g, "gait", "step_frequency_hz", p.step_frequency_hz, Range{0, 10, true});
        r.number(g, "gait", "stride_m", p.stride_m, kNonNegative);
        r.number(g, "gait", "bob_m", p.bob_m, kNonNegative);
        r.number(g, "gait", "sway_m", p.sway_m, kNonNegative);
        r.number(g, "gait", "roll_deg", p.roll_deg, kNonNegative);
        r.number(g, "gait", "pitch_deg", p.pitch_deg, kNonNegative);
        r.number(g, "gait", "yaw_deg", p.yaw_deg, kNonNegative);
        r.number(g, "gait", "heel_strike_deg", p.heel_strike_deg, kNonNegative);
        r.number(g, "gait", "heel_strike_m", p.heel_strike_m, kNonNegative);
        r.number(g, "gait", "double_support", p.double_support, Range{0, 1, false});
    }
    const cv::FileNode sn = root["sensors"];
    if (!sn.empty() && r.map(sn, "sensors",
                             {"telemetry_hz", "ultrasonic_cone_deg", "ultrasonic_min_m", "ultrasonic_max_m",
                              "ultrasonic_noise_m", "ultrasonic_height_m", "infrared_min_m", "infrared_max_m",
                              "infrared_noise_v", "infrared_height_m", "infrared_tilt_deg", "gyro_bias_rad_s",
                              "gyro_noise_rad_s"})) {
        SensorParams& p = s.sensors;
        r.number(sn, "sensors", "telemetry_hz", p.telemetry_hz, Range{0, 1000, true});
        r.number(sn, "sensors", "ultrasonic_cone_deg", p.ultrasonic_cone_deg, Range{0, 90, true});
        r.number(sn, "sensors", "ultrasonic_min_m", p.ultrasonic_min_m, kNonNegative);
        r.number(sn, "sensors", "ultrasonic_max_m", p.ultrasonic_max_m, kPositive);
        r.number(sn, "sensors", "ultrasonic_noise_m", p.ultrasonic_noise_m, kNonNegative);
        r.number(sn, "sensors", "ultrasonic_height_m", p.ultrasonic_height_m, kPositive);
        r.number(sn, "sensors", "infrared_min_m", p.infrared_min_m, kNonNegative);
        r.number(sn, "sensors", "infrared_max_m", p.infrared_max_m, kPositive);
        r.number(sn, "sensors", "infrared_noise_v", p.infrared_noise_v, kNonNegative);
        r.number(sn, "sensors", "infrared_height_m", p.infrared_height_m, kPositive);
        r.number(sn, "sensors", "infrared_tilt_deg", p.infrared_tilt_deg, Range{-80, 80});
        r.number(sn, "sensors", "gyro_bias_rad_s", p.gyro_bias_rad_s, kNonNegative);
        r.number(sn, "sensors", "gyro_noise_rad_s", p.gyro_noise_rad_s, kNonNegative);
        if (!r.failed() && p.ultrasonic_min_m >= p.ultrasonic_max_m)
            r.fail("sensors.ultrasonic_min_m", "expected less than ultrasonic_max_m");
    }
    const cv::FileNode e = root["effects"];
    if (!e.empty()) {
        if (e.isString()) {
            const std::string v = static_cast<std::string>(e);
            if (v == "on" || v == "all")
                s.effects = SensorEffects::all();
            else if (v == "off" || v == "none")
                s.effects = SensorEffects::none();
            else
                r.fail("effects", "expected on, off or a mapping of strengths");
        } else if (r.map(e, "effects",
                         {"noise_sigma", "motion_blur", "exposure_s", "exposure_jitter", "vignetting",
                          "jpeg_quality"})) {
            r.number(e, "effects", "noise_sigma", s.effects.noise_sigma, kNonNegative);
            r.number(e, "effects", "motion_blur", s.effects.motion_blur, kNonNegative);
            r.number(e, "effects", "exposure_s", s.effects.exposure_s, kNonNegative);
            r.number(e, "effects", "exposure_jitter", s.effects.exposure_jitter, kFraction);
            r.number(e, "effects", "vignetting", s.effects.vignetting, kFraction);
            r.integer(e, "effects", "jpeg_quality", s.effects.jpeg_quality, 0, 100);
        }
    }
    const cv::FileNode scene = root["scene"];
    if (!scene.empty()) read_scene(r, scene, "scene", s.scene);
}

std::string read_text(const std::string& path, bool& ok) {
    std::ifstream in(path, std::ios::binary);
    ok = in.good();
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}
}  // namespace

Result<Scenario> load_scenario_file(const std::string& path, std::uint64_t seed) {
    bool readable = false;
    std::string text = read_text(path, readable);
    if (!readable) return Error{"cannot open scenario file", path};
    const auto dot = path.rfind('.');
    const std::string ext = dot == std::string::npos ? "" : path.substr(dot);
    const bool yaml = ext == ".yml" || ext == ".yaml";
    const bool json = ext == ".json";
    if (!yaml && !json && ext != ".xml")
        return Error{"unknown scenario file type (want .json, .yml or .yaml)", path};
    // OpenCV's YAML reader wants a "%YAML:1.0" first line; plain YAML files are accepted too.
    if (yaml && text.rfind("%YAML", 0) != 0) text = "%YAML:1.0\n" + text;
    const int format = yaml   ? cv::FileStorage::FORMAT_YAML
                       : json ? cv::FileStorage::FORMAT_JSON
                              : cv::FileStorage::FORMAT_XML;
    cv::FileStorage fs;
    try {
        if (!fs.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY | format))
            return Error{"cannot parse scenario file", path};
    } catch (const cv::Exception& e) {
        return Error{"malformed file: " + opencv_error_text(e), path};
    }
    const cv::FileNode root = fs.root();
    const auto slash = path.rfind('/');
    Reader reader(slash == std::string::npos ? "." : path.substr(0, slash));
    Scenario s;
    const auto base_name = root.isMap() ? root["base"] : cv::FileNode();
    if (!base_name.empty()) {
        if (!base_name.isString()) return Error{"base: expected the name of a built-in scenario", path};
        auto base = builtin_scenario(static_cast<std::string>(base_name), seed);
        if (!base) return Error{"base: " + base.error().what(), path};
        s = *base;
    }
    std::string stem = slash == std::string::npos ? path : path.substr(slash + 1);
    if (stem.rfind('.') != std::string::npos) stem = stem.substr(0, stem.rfind('.'));
    s.name = stem;
    try {
        read_scenario(reader, root, s);
    } catch (const cv::Exception& e) {
        return Error{"malformed file: " + opencv_error_text(e), path};
    }
    if (reader.failed()) return Error{reader.error(), path};
    return s;
}

}  // namespace ers::sim
