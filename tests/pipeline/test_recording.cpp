// Recording and replay format (core/pipeline/recording.hpp): round trip, flushing, torn lines, bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <thread>

#include "pipeline/recording.hpp"

namespace fs = std::filesystem;
using namespace ers;
using namespace ers::pipeline;

namespace {

std::string temp_dir(const std::string& name) {
    fs::path p = fs::path(ERS_TEST_BINARY_DIR) / "test-recordings" / name;
    fs::remove_all(p);
    return p.string();
}

FrameResult make_result(int i) {
    FrameResult r;
    r.frame = i;
    r.t = i / 30.0;
    r.image = cv::Mat(240, 320, CV_8UC3, cv::Scalar(20, 40, 60));
    cv::circle(r.image, {40 + 5 * i, 120}, 20, cv::Scalar(255, 255, 255), -1);
    r.verdict.cls = fusion::ObstacleClass::Stairs;
    r.command.action = fusion::Action::ClimbStairs;
    return r;
}

}  // namespace

TEST(Recording, RoundTripKeepsEveryEventAndFrame) {
    const std::string dir = temp_dir("round-trip");
    auto w = RecordingWriter::create(dir, {.source = "sim:stairs-ahead", .fps = 30, .size = {320, 240}});
    ASSERT_TRUE(w) << w.error().what();
    for (int i = 0; i < 12; ++i) (*w)->add_frame(make_result(i));
    Telemetry t;
    t.ultrasonic_m = 1.25;
    (*w)->add_telemetry(t, "link");
    Json op = Json::object();
    op["action"] = "emergency_stop";
    (*w)->add_event("operator", op);
    (*w)->close();

    auto rec = load_recording(dir);
    ASSERT_TRUE(rec) << rec.error().what();
    EXPECT_TRUE(rec->complete);
    EXPECT_EQ(rec->header.source, "sim:stairs-ahead");
    EXPECT_EQ(rec->header.size, cv::Size(320, 240));
    EXPECT_EQ(rec->counts["frame"], 12);
    EXPECT_EQ(rec->counts["telemetry"], 1);
    EXPECT_EQ(rec->counts["operator"], 1);
    const auto frames = rec->frames();
    ASSERT_EQ(frames.size(), 12u);
    EXPECT_EQ(frames[3]->at("frame").as_number(), 3);
    EXPECT_EQ(frames[3]->at("command").at("action").as_string(), "climb_stairs");
    for (const auto& e : rec->events)
        if (e.at("type").as_string() == "telemetry") {
            EXPECT_DOUBLE_EQ(e.at("ultrasonic_m").as_number(), 1.25);
        }

    cv::VideoCapture cap(rec->video_path);
    ASSERT_TRUE(cap.isOpened());
    int n = 0;
    cv::Mat f;
    while (cap.read(f)) {
        EXPECT_EQ(f.size(), cv::Size(320, 240));
        ++n;
    }
    EXPECT_EQ(n, 12);
}

TEST(Recording, EventsReachTheDiskWithinTheFlushIntervalWithoutClose) {
    // Guards "a killed console loses at most a second": lines must be on disk while the writer is open.
    const std::string dir = temp_dir("flush");
    auto w = RecordingWriter::create(dir, {.source = "x", .fps = 30, .size = {64, 48}},
                                     std::chrono::milliseconds(50));
    ASSERT_TRUE(w) << w.error().what();
    (*w)->add_event("note", Json::object());
    std::this_thread::sleep_for(std::chrono::milliseconds(80));
    (*w)->add_event("note", Json::object());  // due: flushes both
    auto rec = load_recording(dir);
    ASSERT_TRUE(rec) << rec.error().what();
    EXPECT_FALSE(rec->complete);
    EXPECT_EQ(rec->counts["note"], 2);
}

TEST(Recording, TornLastLineIsCountedNotFatal) {
    const std::string dir = temp_dir("torn");
    {
        auto w = RecordingWriter::create(dir, {.source = "x", .fps = 30, .size = {64, 48}});
        ASSERT_TRUE(w);
        (*w)->add_event("note", Json::object());
    }
    std::ofstream(fs::path(dir) / kRecordingEvents, std::ios::app) << "{\"type\":\"fra";
    auto rec = load_recording(dir);
    ASSERT_TRUE(rec) << rec.error().what();
    EXPECT_EQ(rec->bad_lines, 1);
    EXPECT_EQ(rec->counts["note"], 1);
}

TEST(Recording, BadInputNamesTheFile) {
    auto missing = load_recording("/nonexistent/recording");
    ASSERT_FALSE(missing);
    EXPECT_NE(missing.error().what().find("/nonexistent/recording"), std::string::npos);

    const std::string dir = temp_dir("bad-header");
    fs::create_directories(dir);
    std::ofstream(fs::path(dir) / kRecordingEvents) << "{\"type\":\"frame\"}\n";
    auto bad = load_recording(dir);
    ASSERT_FALSE(bad);
    EXPECT_NE(bad.error().what().find("events.jsonl:1"), std::string::npos);

    auto unwritable = RecordingWriter::create("/proc/ers-cannot-write", {.source = "x"});
    EXPECT_FALSE(unwritable);
}
