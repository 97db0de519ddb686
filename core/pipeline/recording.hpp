#pragma once
// A console recording (issue 7): the camera video (MJPG AVI through cv::VideoWriter) plus a JSON-lines event
// log with timestamps: the pipeline's per-frame results (verdict, command, timings), telemetry, link
// commands and operator actions. The log is flushed at least once a second so a killed console loses at most
// a second of events. Replayed by the console (its video through the pipeline) and by `ers replay`.
//   auto rec = RecordingWriter::create("run1", {.source = "sim:stairs-ahead", .fps = 30, .size = {320,
//   240}});
//   (*rec)->add_frame(result);  (*rec)->add_event("operator", Json::object());  (*rec)->close();
//   auto loaded = load_recording("run1");   // header, events, video path
//
// Layout of a recording directory DIR:  DIR/video.avi (one frame per "frame" event, in order) and
// DIR/events.jsonl, whose first line is {"type":"header","version":1,"source","fps","width","height",
// "started"} and every further line {"type": T, "t": seconds since the recording began, ...}:
//   "frame":     {"video_frame": n, "result": <ers run JSON line of that frame>}
//   "telemetry": {"origin": "link"|"source", ultrasonic_m, infrared_m, gyro_rad_s, roll, pitch, yaw,
//                 gait_phase, step_count, battery_v}
//   "command":   {"sent": <link command, as text>, ...}      "operator": {"action": "...", ...}
//   "note":      {"text": "..."}                              "footer": {"frames": N} (clean close only)

#include <chrono>
#include <cstdint>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <vector>

#include "common/json.hpp"
#include "common/result.hpp"
#include "common/telemetry.hpp"
#include "pipeline/pipeline.hpp"

namespace ers::pipeline {

constexpr int kRecordingVersion = 1;
constexpr const char* kRecordingVideo = "video.avi";
constexpr const char* kRecordingEvents = "events.jsonl";

struct RecordingHeader {
    std::string source;       // the source spec the frames came from
    double fps = 30.0;        // frames per second written into the video header
    cv::Size size{320, 240};  // frame size (pixels); frames of another size are resized to it
};

/// Telemetry as a recording line's members (no "type"/"t").
Json telemetry_to_json(const Telemetry& telemetry);

/// Writes one recording. Thread-safety: every member may be called from any thread (one mutex); the
/// pipeline's worker adds frames while the GUI thread adds operator actions.
class RecordingWriter {
  public:
    /// Creates DIR (and parents) and opens both files. Errors name the directory or file at fault.
    static Result<std::unique_ptr<RecordingWriter>> create(
        const std::string& dir, const RecordingHeader& header,
        std::chrono::milliseconds flush_interval = std::chrono::milliseconds(1000));
    ~RecordingWriter();  // close()
    RecordingWriter(const RecordingWriter&) = delete;
    RecordingWriter& operator=(const RecordingWriter&) = delete;

    /// The frame into the video and its result as a "frame" line.
    void add_frame(const FrameResult& result);
    void add_telemetry(const Telemetry& telemetry, const std::string& origin);
    /// Any other event: `members` (an object) gets "type" and "t" put first.
    void add_event(const std::string& type, const Json& members);
    /// Flushes the log when the flush interval has passed (add_* call it; call it from a timer too).
    void maybe_flush();
    void flush();
    /// Writes the footer and closes both files; later add_* calls are ignored.
    void close();

    const std::string& dir() const { return dir_; }
    std::uint64_t frames() const;
    std::uint64_t events() const;

  private:
    RecordingWriter() = default;
    void write_line_locked(const std::string& type, const Json& members);
    double now_s() const;

    mutable std::mutex mutex_;
    std::string dir_;
    RecordingHeader header_;
    std::ofstream log_;
    cv::VideoWriter video_;
    std::chrono::steady_clock::time_point started_;
    std::chrono::steady_clock::time_point last_flush_;
    std::chrono::milliseconds flush_interval_{1000};
    std::uint64_t frames_ = 0;
    std::uint64_t events_ = 0;
    bool closed_ = false;
};

/// A recording read back.
struct Recording {
    std::string dir;
    std::string video_path;  // DIR/video.avi
    RecordingHeader header;
    std::vector<Json> events;           // every line after the header, in order
    std::map<std::string, int> counts;  // events per type
    bool complete = false;              // a footer was found (closed cleanly)
    int bad_lines = 0;                  // lines that did not parse (a torn last line after a kill)
    double duration_s = 0.0;            // "t" of the last event
    /// The "frame" events' results, in order.
    std::vector<const Json*> frames() const;
};

/// Loads DIR/events.jsonl (the header must parse; a torn last line is counted, not fatal) and checks the
/// video exists. Errors name the file and line.
Result<Recording> load_recording(const std::string& dir);

}  // namespace ers::pipeline
