#include "sim/ground_truth.hpp"

#include <cmath>

namespace ers::sim {

namespace {
Json box_json(const std::array<int, 4>& b) {
    return Json::array({b[0], b[1], b[2], b[3]});
}

double num(const Json& j, const std::string& key) {
    const Json& v = j.at(key);
    return v.is_number() ? v.as_number() : kNaN;
}

bool read_box(const Json& j, std::array<int, 4>& out) {
    if (j.is_null()) {
        out = {0, 0, 0, 0};
        return true;
    }
    if (!j.is_array() || j.size() != 4) return false;
    for (std::size_t i = 0; i < 4; ++i) {
        if (!j[i].is_number()) return false;
        out[i] = static_cast<int>(std::lround(j[i].as_number()));
    }
    return true;
}

Json triple(const double v[3]) {
    return Json::array({Json::number_or_null(v[0]), Json::number_or_null(v[1]), Json::number_or_null(v[2])});
}
void read_triple(const Json& j, double v[3]) {
    for (std::size_t i = 0; i < 3; ++i)
        v[i] = (j.is_array() && j.size() == 3 && j[i].is_number()) ? j[i].as_number() : kNaN;
}
}  // namespace

Json to_json(const ObstacleTruth& o) {
    Json j = Json::object();
    const bool any = o.cls != ObstacleClass::None;
    const bool stairs = o.cls == ObstacleClass::Stairs;
    j["class"] = to_string(o.cls);
    j["roi"] = any ? box_json(o.roi) : Json();
    j["distance_m"] = Json::number_or_null(o.distance_m);
    j["height_m"] = Json::number_or_null(o.height_m);
    j["riser_m"] = Json::number_or_null(stairs ? o.riser_m : kNaN);
    j["tread_m"] = Json::number_or_null(stairs ? o.tread_m : kNaN);
    j["steps"] = stairs ? Json(o.steps) : Json();
    j["width_m"] = Json::number_or_null(o.width_m);
    j["slope_deg"] = Json::number_or_null(o.cls == ObstacleClass::Slope ? o.slope_deg : kNaN);
    j["visible_fraction"] = o.visible_fraction;
    return j;
}

Result<ObstacleTruth> obstacle_truth_from_json(const Json& j) {
    if (!j.is_object()) return Error{"expected an object", "obstacle"};
    ObstacleTruth o;
    if (!j.at("class").is_string()) return Error{"expected a string", "obstacle.class"};
    o.cls = obstacle_class_from_string(j.at("class").as_string());
    if (!read_box(j.at("roi"), o.roi)) return Error{"expected [x, y, w, h] or null", "obstacle.roi"};
    o.distance_m = num(j, "distance_m");
    o.height_m = num(j, "height_m");
    o.riser_m = num(j, "riser_m");
    o.tread_m = num(j, "tread_m");
    o.steps = static_cast<int>(j.at("steps").as_number(0));
    o.width_m = num(j, "width_m");
    o.slope_deg = num(j, "slope_deg");
    o.visible_fraction = j.at("visible_fraction").as_number(0);
    return o;
}

Json to_json(const Telemetry& s) {
    Json j = Json::object();
    j["t"] = s.t;
    j["ultrasonic_m"] = Json::number_or_null(s.ultrasonic_m);
    j["ultrasonic_true_m"] = Json::number_or_null(s.ultrasonic_true_m);
    j["infrared_m"] = Json::number_or_null(s.infrared_m);
    j["infrared_true_m"] = Json::number_or_null(s.infrared_true_m);
    j["infrared_voltage"] = Json::number_or_null(s.infrared_voltage);
    j["gyro_rad_s"] = triple(s.gyro_rad_s);
    j["gyro_true_rad_s"] = triple(s.gyro_true_rad_s);
    j["roll"] = s.roll;
    j["pitch"] = s.pitch;
    j["yaw"] = s.yaw;
    j["gait_phase"] = s.gait_phase;
    j["step_count"] = static_cast<unsigned long>(s.step_count);
    j["battery_v"] = s.battery_v;
    j["walking"] = s.walking;
    j["blocked"] = s.blocked;
    return j;
}

Telemetry telemetry_from_json(const Json& j) {
    Telemetry s;
    s.t = j.at("t").as_number(0);
    s.ultrasonic_m = num(j, "ultrasonic_m");
    s.ultrasonic_true_m = num(j, "ultrasonic_true_m");
    s.infrared_m = num(j, "infrared_m");
    s.infrared_true_m = num(j, "infrared_true_m");
    s.infrared_voltage = num(j, "infrared_voltage");
    read_triple(j.at("gyro_rad_s"), s.gyro_rad_s);
    read_triple(j.at("gyro_true_rad_s"), s.gyro_true_rad_s);
    s.roll = j.at("roll").as_number(0);
    s.pitch = j.at("pitch").as_number(0);
    s.yaw = j.at("yaw").as_number(0);
    s.gait_phase = j.at("gait_phase").as_number(0);
    s.step_count = static_cast<std::uint32_t>(j.at("step_count").as_number(0));
    s.battery_v = j.at("battery_v").as_number(0);
    s.walking = j.at("walking").as_bool(false);
    s.blocked = j.at("blocked").as_bool(false);  // absent in files written before session 17
    return s;
}

Json to_json(const FrameTruth& truth) {
    Json j = Json::object();
    j["frame"] = truth.frame;
    j["t"] = truth.t;
    Json cam = Json::object();
    cam["x"] = truth.camera.position.x();
    cam["y"] = truth.camera.position.y();
    cam["z"] = truth.camera.position.z();
    cam["roll"] = truth.camera.roll;
    cam["pitch"] = truth.camera.pitch;
    cam["yaw"] = truth.camera.yaw;
    j["camera"] = cam;
    Json objects = Json::array();
    for (const ObjectTruth& o : truth.objects) {
        Json oj = Json::object();
        oj["id"] = o.id;
        oj["kind"] = o.kind;
        oj["x"] = o.x;
        oj["y"] = o.y;
        oj["bbox"] = box_json(o.bbox);
        oj["visible_fraction"] = o.visible_fraction;
        oj["distance_m"] = o.distance_m;
        objects.push_back(oj);
    }
    j["objects"] = objects;
    j["obstacle"] = to_json(truth.obstacle);
    j["sensors"] = to_json(truth.sensors);
    return j;
}

Result<FrameTruth> frame_truth_from_json(const Json& j) {
    if (!j.is_object()) return Error{"expected a JSON object", "gt"};
    FrameTruth t;
    if (!j.at("frame").is_number()) return Error{"expected a number", "frame"};
    t.frame = static_cast<int>(j.at("frame").as_number());
    if (!j.at("t").is_number()) return Error{"expected a number", "t"};
    t.t = j.at("t").as_number();
    const Json& cam = j.at("camera");
    if (!cam.is_object()) return Error{"expected an object", "camera"};
    for (const char* k : {"x", "y", "z", "roll", "pitch", "yaw"})
        if (!cam.at(k).is_number()) return Error{"expected a number", std::string("camera.") + k};
    t.camera.position = {cam.at("x").as_number(), cam.at("y").as_number(), cam.at("z").as_number()};
    t.camera.roll = cam.at("roll").as_number();
    t.camera.pitch = cam.at("pitch").as_number();
    t.camera.yaw = cam.at("yaw").as_number();
    const Json& objects = j.at("objects");
    if (!objects.is_array()) return Error{"expected an array", "objects"};
    for (std::size_t i = 0; i < objects.size(); ++i) {
        const Json& oj = objects[i];
        ObjectTruth o;
        o.id = static_cast<int>(oj.at("id").as_number(0));
        o.kind = oj.at("kind").is_string() ? oj.at("kind").as_string() : "";
        o.x = oj.at("x").as_number(0);
        o.y = oj.at("y").as_number(0);
        if (!read_box(oj.at("bbox"), o.bbox))
            return Error{"expected [x, y, w, h]", "objects[" + std::to_string(i) + "].bbox"};
        o.visible_fraction = oj.at("visible_fraction").as_number(0);
        o.distance_m = oj.at("distance_m").as_number(0);
        t.objects.push_back(o);
    }
    auto obstacle = obstacle_truth_from_json(j.at("obstacle"));
    if (!obstacle) return obstacle.error();
    t.obstacle = *obstacle;
    if (j.at("sensors").is_object()) t.sensors = telemetry_from_json(j.at("sensors"));
    return t;
}

}  // namespace ers::sim
