#include "pipeline/recording.hpp"

#include <ctime>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <sstream>

namespace ers::pipeline {

namespace fs = std::filesystem;

Json telemetry_to_json(const Telemetry& t) {
    Json o = Json::object();
    o["time_s"] = t.t;
    o["ultrasonic_m"] = Json::number_or_null(t.ultrasonic_m);
    o["infrared_m"] = Json::number_or_null(t.infrared_m);
    o["gyro_rad_s"] = Json::array({t.gyro_rad_s[0], t.gyro_rad_s[1], t.gyro_rad_s[2]});
    o["roll"] = t.roll;
    o["pitch"] = t.pitch;
    o["yaw"] = t.yaw;
    o["gait_phase"] = t.gait_phase;
    o["step_count"] = static_cast<unsigned>(t.step_count);
    o["battery_v"] = t.battery_v;
    o["walking"] = t.walking;
    o["blocked"] = t.blocked;
    return o;
}

Result<std::unique_ptr<RecordingWriter>> RecordingWriter::create(const std::string& dir,
                                                                 const RecordingHeader& header,
                                                                 std::chrono::milliseconds flush_interval) {
    if (dir.empty()) return Error{"no recording directory given", "recording"};
    if (header.size.width <= 0 || header.size.height <= 0)
        return Error{"frame size must be positive", "recording size"};
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) return Error{"cannot create the directory: " + ec.message(), dir};
    std::unique_ptr<RecordingWriter> w(new RecordingWriter());
    w->dir_ = dir;
    w->header_ = header;
    w->flush_interval_ = flush_interval;
    const std::string log_path = (fs::path(dir) / kRecordingEvents).string();
    w->log_.open(log_path, std::ios::out | std::ios::trunc);
    if (!w->log_) return Error{"cannot open for writing", log_path};
    const std::string video_path = (fs::path(dir) / kRecordingVideo).string();
    const double fps = header.fps > 0 ? header.fps : 30.0;
    w->video_.open(video_path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, header.size, true);
    if (!w->video_.isOpened()) return Error{"cannot open the MJPG video writer", video_path};
    w->started_ = std::chrono::steady_clock::now();
    w->last_flush_ = w->started_;

    std::time_t now = std::time(nullptr);
    char stamp[32] = {0};
    std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    Json h = Json::object();
    h["type"] = "header";
    h["version"] = kRecordingVersion;
    h["source"] = header.source;
    h["fps"] = fps;
    h["width"] = header.size.width;
    h["height"] = header.size.height;
    h["started"] = std::string(stamp);
    w->log_ << h.dump() << "\n";
    w->log_.flush();
    return w;
}

RecordingWriter::~RecordingWriter() {
    close();
}

double RecordingWriter::now_s() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

void RecordingWriter::write_line_locked(const std::string& type, const Json& members) {
    Json line = Json::object();
    line["type"] = type;
    line["t"] = now_s();
    if (members.is_object())
        for (const auto& [k, v] : members.members())
            if (k != "type" && k != "t") line[k] = v;
    log_ << line.dump() << "\n";
    ++events_;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_flush_ >= flush_interval_) {
        log_.flush();
        last_flush_ = now;
    }
}

void RecordingWriter::add_frame(const FrameResult& result) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_ || result.image.empty()) return;
    if (result.image.size() == header_.size && result.image.type() == CV_8UC3) {
        video_.write(result.image);
    } else {
        cv::Mat resized;
        cv::resize(result.image, resized, header_.size);
        if (resized.type() != CV_8UC3) cv::cvtColor(resized, resized, cv::COLOR_GRAY2BGR);
        video_.write(resized);
    }
    Json m = Json::object();
    m["video_frame"] = static_cast<unsigned long long>(frames_);
    m["result"] = to_json(result);
    ++frames_;
    write_line_locked("frame", m);
}

void RecordingWriter::add_telemetry(const Telemetry& telemetry, const std::string& origin) {
    Json m = telemetry_to_json(telemetry);
    m["origin"] = origin;
    add_event("telemetry", m);
}

void RecordingWriter::add_event(const std::string& type, const Json& members) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) return;
    write_line_locked(type, members);
}

void RecordingWriter::maybe_flush() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_flush_ >= flush_interval_) {
        log_.flush();
        last_flush_ = now;
    }
}

void RecordingWriter::flush() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) return;
    log_.flush();
    last_flush_ = std::chrono::steady_clock::now();
}

void RecordingWriter::close() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) return;
    Json m = Json::object();
    m["frames"] = static_cast<unsigned long long>(frames_);
    write_line_locked("footer", m);
    log_.flush();
    log_.close();
    video_.release();
    closed_ = true;
}

std::uint64_t RecordingWriter::frames() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return frames_;
}

std::uint64_t RecordingWriter::events() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return events_;
}

std::vector<const Json*> Recording::frames() const {
    std::vector<const Json*> out;
    for (const auto& e : events)
        if (e.at("type").as_string() == "frame") out.push_back(&e.at("result"));
    return out;
}

Result<Recording> load_recording(const std::string& dir) {
    Recording rec;
    rec.dir = dir;
    if (!fs::is_directory(dir)) return Error{"no such recording directory", dir};
    const std::string log_path = (fs::path(dir) / kRecordingEvents).string();
    std::ifstream in(log_path);
    if (!in) return Error{"cannot open the event log", log_path};
    std::string line;
    int line_no = 0;
    bool have_header = false;
    while (std::getline(in, line)) {
        ++line_no;
        if (line.empty()) continue;
        auto parsed = Json::parse(line);
        if (!parsed) {
            // A torn line can only be the last one written before a kill; anything else is corruption.
            ++rec.bad_lines;
            if (!have_header)
                return Error{"the header does not parse: " + parsed.error().message,
                             log_path + ":" + std::to_string(line_no)};
            continue;
        }
        Json j = std::move(*parsed);
        const std::string type = j.at("type").as_string();
        if (!have_header) {
            if (type != "header") return Error{"the first line is not a recording header", log_path + ":1"};
            if (j.at("version").as_number(-1) != kRecordingVersion)
                return Error{"unsupported recording version", log_path + ":1"};
            rec.header.source = j.at("source").as_string();
            rec.header.fps = j.at("fps").as_number(30.0);
            rec.header.size = cv::Size(static_cast<int>(j.at("width").as_number(0)),
                                       static_cast<int>(j.at("height").as_number(0)));
            have_header = true;
            continue;
        }
        if (type.empty()) {
            ++rec.bad_lines;
            continue;
        }
        if (type == "footer") rec.complete = true;
        rec.duration_s = std::max(rec.duration_s, j.at("t").as_number(0.0));
        ++rec.counts[type];
        rec.events.push_back(std::move(j));
    }
    if (!have_header) return Error{"empty event log (no header)", log_path};
    rec.video_path = (fs::path(dir) / kRecordingVideo).string();
    if (!fs::exists(rec.video_path)) return Error{"the recording's video is missing", rec.video_path};
    return rec;
}

}  // namespace ers::pipeline
