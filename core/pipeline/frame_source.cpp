#include "pipeline/frame_source.hpp"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "sim/scenario.hpp"

namespace ers::pipeline {

namespace {

bool starts_with(const std::string& s, const std::string& prefix) {
    return s.size() >= prefix.size() && s.compare(0, prefix.size(), prefix) == 0;
}

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> out;
    std::string cur;
    for (char c : s) {
        if (c == sep) {
            out.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    out.push_back(cur);
    return out;
}

/// Converts whatever a capture delivers into CV_8UC3 BGR.
void to_bgr(const cv::Mat& in, cv::Mat& out) {
    if (in.channels() == 3 && in.depth() == CV_8U) {
        out = in;
    } else if (in.channels() == 1) {
        cv::Mat grey8;
        if (in.depth() != CV_8U)
            in.convertTo(grey8, CV_8U, in.depth() == CV_16U ? 1.0 / 256 : 1.0);
        else
            grey8 = in;
        cv::cvtColor(grey8, out, cv::COLOR_GRAY2BGR);
    } else if (in.channels() == 4) {
        cv::cvtColor(in, out, cv::COLOR_BGRA2BGR);
    } else {
        in.convertTo(out, CV_8UC3);
    }
}

class VideoSource : public FrameSource {
  public:
    VideoSource(std::string spec, cv::VideoCapture cap, SourceKind kind)
        : FrameSource(std::move(spec)), cap_(std::move(cap)), kind_(kind) {
        fps_ = cap_.get(cv::CAP_PROP_FPS);
        size_ = {static_cast<int>(cap_.get(cv::CAP_PROP_FRAME_WIDTH)),
                 static_cast<int>(cap_.get(cv::CAP_PROP_FRAME_HEIGHT))};
    }
    bool read(cv::Mat& frame) override {
        if (ended_) return false;
        cv::Mat raw;
        try {
            if (!cap_.read(raw) || raw.empty()) {
                ended_ = true;
                return false;
            }
        } catch (const cv::Exception&) {  // a truncated file may throw from the decoder
            ended_ = true;
            return false;
        }
        to_bgr(raw, frame);
        if (size_.area() <= 0) size_ = frame.size();
        ++index_;
        return true;
    }
    SourceKind kind() const override { return kind_; }
    double fps() const override { return fps_ > 0 && fps_ < 1000 ? fps_ : 0.0; }
    cv::Size size() const override { return size_; }

  private:
    cv::VideoCapture cap_;
    SourceKind kind_;
    double fps_ = 0;
    cv::Size size_;
    bool ended_ = false;
};

std::string format_index(const std::string& pattern, int i) {
    std::vector<char> buf(pattern.size() + 64);
    int n = std::snprintf(buf.data(), buf.size(), pattern.c_str(), i);
    if (n < 0) return {};
    if (static_cast<std::size_t>(n) >= buf.size()) {
        buf.resize(n + 1);
        std::snprintf(buf.data(), buf.size(), pattern.c_str(), i);
    }
    return std::string(buf.data());
}

/// Validates that a pattern has exactly one integer conversion (%d, %06d, ...), so snprintf is safe.
bool valid_pattern(const std::string& p) {
    int conversions = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p[i] != '%') continue;
        if (i + 1 < p.size() && p[i + 1] == '%') {
            ++i;
            continue;
        }
        std::size_t j = i + 1;
        while (j < p.size() && (std::isdigit(static_cast<unsigned char>(p[j])) || p[j] == '0')) ++j;
        if (j >= p.size() || p[j] != 'd') return false;
        ++conversions;
        i = j;
    }
    return conversions == 1;
}

class ImageSequenceSource : public FrameSource {
  public:
    ImageSequenceSource(std::string spec, int first, cv::Size size)
        : FrameSource(std::move(spec)), next_(first), size_(size) {}
    bool read(cv::Mat& frame) override {
        if (ended_) return false;
        cv::Mat raw = cv::imread(format_index(spec_, next_), cv::IMREAD_UNCHANGED);
        if (raw.empty()) {
            ended_ = true;
            return false;
        }
        to_bgr(raw, frame);
        ++next_;
        ++index_;
        return true;
    }
    SourceKind kind() const override { return SourceKind::ImageSequence; }
    double fps() const override { return 0.0; }
    cv::Size size() const override { return size_; }

  private:
    int next_;
    cv::Size size_;
    bool ended_ = false;
};

Result<std::unique_ptr<FrameSource>> open_sequence(const std::string& spec) {
    if (!valid_pattern(spec))
        return Error{"an image-sequence pattern needs exactly one integer field such as %06d", spec};
    for (int first : {0, 1}) {
        const std::string path = format_index(spec, first);
        if (!std::filesystem::exists(path)) continue;
        cv::Mat probe = cv::imread(path, cv::IMREAD_UNCHANGED);
        if (probe.empty()) return Error{"cannot read image " + path, spec};
        return std::unique_ptr<FrameSource>(new ImageSequenceSource(spec, first, probe.size()));
    }
    return Error{"no image " + format_index(spec, 0) + " or " + format_index(spec, 1) + " (no such file)",
                 spec};
}

Result<std::unique_ptr<FrameSource>> open_camera(const std::string& spec) {
    const std::string number = spec.substr(4);
    char* end = nullptr;
    long n = std::strtol(number.c_str(), &end, 10);
    if (number.empty() || *end != '\0' || n < 0 || n > 63)
        return Error{"expected cam:N with N a device number (0 for /dev/video0)", spec};
    cv::VideoCapture cap;
    try {
        cap.open(static_cast<int>(n), cv::CAP_V4L2);
    } catch (const cv::Exception&) {
    }
    if (!cap.isOpened()) return Error{"cannot open camera /dev/video" + std::to_string(n), spec};
    return std::unique_ptr<FrameSource>(new VideoSource(spec, std::move(cap), SourceKind::Camera));
}

Result<std::unique_ptr<FrameSource>> open_video(const std::string& spec) {
    std::error_code ec;
    if (!std::filesystem::exists(spec, ec)) return Error{"no such file", spec};
    if (std::filesystem::is_directory(spec, ec)) return Error{"is a directory, not a video file", spec};
    // Named backends only: with CAP_ANY a file FFmpeg cannot read falls through to the gPhoto2 backend,
    // which enumerates every USB camera (slow, leaks in libusb, and could open a real camera instead).
    cv::VideoCapture cap;
    for (int api : {cv::CAP_FFMPEG, cv::CAP_OPENCV_MJPEG}) {
        try {
            if (cap.open(spec, api)) break;
        } catch (const cv::Exception&) {
        }
    }
    if (!cap.isOpened()) return Error{"cannot open as a video (unreadable or unknown format)", spec};
    return std::unique_ptr<FrameSource>(new VideoSource(spec, std::move(cap), SourceKind::Video));
}

}  // namespace

FrameSource::~FrameSource() = default;

Result<SimSpec> parse_sim_spec(const std::string& spec) {
    if (!starts_with(spec, "sim:")) return Error{"a simulator spec starts with sim:", spec};
    auto parts = split(spec.substr(4), ',');
    SimSpec out;
    out.scenario = parts[0];
    if (out.scenario.empty()) return Error{"missing scenario name after sim:", spec};
    for (std::size_t i = 1; i < parts.size(); ++i) {
        const std::string& kv = parts[i];
        auto eq = kv.find('=');
        if (eq == std::string::npos) return Error{"expected key=value, got '" + kv + "'", spec};
        const std::string key = kv.substr(0, eq), value = kv.substr(eq + 1);
        if (key == "seed") {
            char* end = nullptr;
            unsigned long long s = std::strtoull(value.c_str(), &end, 10);
            if (value.empty() || *end != '\0' || value[0] == '-')
                return Error{"seed must be a non-negative integer, got '" + value + "'", spec};
            out.seed = s;
        } else if (key == "camera") {
            if (value == "fixed")
                out.camera = sim::MountKind::Fixed;
            else if (value == "walking")
                out.camera = sim::MountKind::Walking;
            else
                return Error{"camera must be fixed or walking, got '" + value + "'", spec};
        } else if (key == "size") {
            int w = 0, h = 0;
            char x = 0;
            char tail = 0;
            if (std::sscanf(value.c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 16 || h < 16 || w > 4096 ||
                h > 4096)
                return Error{"size must be WxH (16..4096), got '" + value + "'", spec};
            (void)x;
            out.size = {w, h};
        } else if (key == "frames") {
            char* end = nullptr;
            long n = std::strtol(value.c_str(), &end, 10);
            if (value.empty() || *end != '\0' || n < 0)
                return Error{"frames must be a non-negative integer, got '" + value + "'", spec};
            out.frames = static_cast<int>(n);
        } else {
            return Error{"unknown sim option '" + key + "' (seed, camera, size, frames)", spec};
        }
    }
    return out;
}

Result<std::unique_ptr<FrameSource>> FrameSource::open(const std::string& spec) {
    if (spec.empty()) return Error{"no input given", "INPUT"};
    if (starts_with(spec, "sim:")) {
        auto parsed = parse_sim_spec(spec);
        if (!parsed) return parsed.error();
        auto src = SimFrameSource::create(*parsed, spec);
        if (!src) return src.error();
        return std::unique_ptr<FrameSource>(std::move(*src));
    }
    if (starts_with(spec, "cam:")) return open_camera(spec);
    if (spec.find('%') != std::string::npos && !std::filesystem::exists(spec)) return open_sequence(spec);
    return open_video(spec);
}

// ---------------------------------------------------------------- simulator

SimFrameSource::SimFrameSource(std::string text, SimSpec spec, std::unique_ptr<sim::SimulatedRobot> robot)
    : FrameSource(std::move(text)), spec_sim_(std::move(spec)), robot_(std::move(robot)) {}

SimFrameSource::~SimFrameSource() = default;

Result<std::unique_ptr<SimFrameSource>> SimFrameSource::create(const SimSpec& spec, const std::string& text) {
    auto scenario = sim::load_scenario(spec.scenario, spec.seed);
    if (!scenario) {
        Error e = scenario.error();
        if (e.where.empty()) e.where = spec.scenario;
        return e;
    }
    sim::Scenario s = std::move(*scenario);
    if (spec.camera) {
        s.camera = *spec.camera;
        if (s.camera == sim::MountKind::Fixed) s.walking = false;
    }
    auto robot = std::make_unique<sim::SimulatedRobot>(std::move(s), spec.size, spec.seed);
    std::string name = text;
    if (name.empty()) name = "sim:" + spec.scenario;
    return std::unique_ptr<SimFrameSource>(new SimFrameSource(std::move(name), spec, std::move(robot)));
}

bool SimFrameSource::read(cv::Mat& frame) {
    if (spec_sim_.frames > 0 && index_ + 1 >= spec_sim_.frames) return false;
    last_ = robot_->next_frame();
    frame = last_.image;
    ++index_;
    return !frame.empty();
}

double SimFrameSource::fps() const {
    return robot_->scenario().fps;
}

std::vector<Telemetry> SimFrameSource::telemetry() {
    if (index_ < 0) return {};
    return robot_->telemetry_until(last_.t);
}

}  // namespace ers::pipeline
