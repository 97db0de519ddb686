// FrameSource: real files through cv::VideoCapture / imread, the sim: spec, and clear errors for bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "pipeline/frame_source.hpp"

using namespace ers::pipeline;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
    fs::path dir = fs::path(ERS_TEST_BINARY_DIR) / "test-scratch" / "frame_source" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

cv::Mat numbered_frame(int i, cv::Size size = {160, 120}) {
    cv::Mat f(size, CV_8UC3, cv::Scalar(20, 40, 60));
    cv::rectangle(f, cv::Rect(5 + 4 * i, 30, 20, 30), cv::Scalar(250, 250, 250), -1);
    return f;
}

void write_video(const fs::path& path, int frames) {
    cv::VideoWriter w(path.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25.0, {160, 120});
    ASSERT_TRUE(w.isOpened());
    for (int i = 0; i < frames; ++i) w.write(numbered_frame(i));
}

}  // namespace

TEST(FrameSource, ReadsAVideoFileToItsEnd) {
    const fs::path video = scratch("video") / "clip.avi";
    write_video(video, 12);
    auto src = FrameSource::open(video.string());
    ASSERT_TRUE(src.ok()) << src.error().what();
    EXPECT_EQ((*src)->kind(), SourceKind::Video);
    EXPECT_EQ((*src)->size(), cv::Size(160, 120));
    EXPECT_NEAR((*src)->fps(), 25.0, 0.01);
    cv::Mat frame;
    int n = 0;
    while ((*src)->read(frame)) {
        EXPECT_EQ(frame.type(), CV_8UC3);
        ++n;
    }
    EXPECT_EQ(n, 12);
    EXPECT_EQ((*src)->index(), 11);
    EXPECT_FALSE((*src)->read(frame));  // stays ended
}

TEST(FrameSource, TruncatedVideoEndsCleanly) {
    const fs::path video = scratch("truncated") / "clip.avi";
    write_video(video, 30);
    fs::resize_file(video, fs::file_size(video) / 2);
    auto src = FrameSource::open(video.string());
    ASSERT_TRUE(src.ok()) << src.error().what();
    cv::Mat frame;
    int n = 0;
    while ((*src)->read(frame) && n < 100) ++n;
    EXPECT_GT(n, 0);
    EXPECT_LT(n, 30);
}

TEST(FrameSource, MissingOrUnreadableFileIsAnErrorNamingIt) {
    auto missing = FrameSource::open("/nonexistent/walk.avi");
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(missing.error().what().find("/nonexistent/walk.avi"), std::string::npos);

    const fs::path junk = scratch("junk") / "junk.avi";
    std::ofstream(junk) << "this is not a video";
    auto unreadable = FrameSource::open(junk.string());
    ASSERT_FALSE(unreadable.ok());
    EXPECT_NE(unreadable.error().what().find(junk.string()), std::string::npos);

    auto camera = FrameSource::open("cam:63");
    ASSERT_FALSE(camera.ok());
    EXPECT_NE(camera.error().what().find("cam:63"), std::string::npos);
    EXPECT_FALSE(FrameSource::open("cam:x").ok());
    EXPECT_FALSE(FrameSource::open("").ok());
}

TEST(FrameSource, ImageSequenceFromZeroOrOne) {
    for (int first : {0, 1}) {
        const fs::path dir = scratch("sequence" + std::to_string(first));
        for (int i = 0; i < 5; ++i) {
            char name[32];
            std::snprintf(name, sizeof name, "%06d.png", first + i);
            cv::imwrite((dir / name).string(), numbered_frame(i));
        }
        auto src = FrameSource::open((dir / "%06d.png").string());
        ASSERT_TRUE(src.ok()) << src.error().what();
        EXPECT_EQ((*src)->kind(), SourceKind::ImageSequence);
        EXPECT_EQ((*src)->size(), cv::Size(160, 120));
        cv::Mat frame;
        int n = 0;
        while ((*src)->read(frame)) {
            // Lossless: the frame is exactly what was written.
            EXPECT_EQ(cv::norm(frame, numbered_frame(n), cv::NORM_INF), 0.0);
            ++n;
        }
        EXPECT_EQ(n, 5);
    }
    auto none = FrameSource::open((scratch("empty") / "%06d.png").string());
    ASSERT_FALSE(none.ok());
    EXPECT_NE(none.error().what().find("%06d.png"), std::string::npos);
    EXPECT_FALSE(FrameSource::open((scratch("bad") / "%s.png").string()).ok());
}

TEST(SimSpec, ParsesEveryKey) {
    auto s = parse_sim_spec("sim:people-crossing,seed=7,camera=fixed,size=640x480,frames=50");
    ASSERT_TRUE(s.ok()) << s.error().what();
    EXPECT_EQ(s->scenario, "people-crossing");
    EXPECT_EQ(s->seed, 7u);
    ASSERT_TRUE(s->camera.has_value());
    EXPECT_EQ(*s->camera, ers::sim::MountKind::Fixed);
    EXPECT_EQ(s->size, cv::Size(640, 480));
    EXPECT_EQ(s->frames, 50);
    auto plain = parse_sim_spec("sim:open-floor");
    ASSERT_TRUE(plain.ok());
    EXPECT_FALSE(plain->camera.has_value());
    EXPECT_EQ(plain->seed, 1u);
    EXPECT_EQ(plain->size, cv::Size(320, 240));
}

TEST(SimSpec, BadKeysAndValuesAreNamed) {
    for (const char* bad : {"sim:", "sim:x,camera=tripod", "sim:x,seed=-1", "sim:x,size=320", "sim:x,speed=2",
                            "sim:x,seed", "sim:x,frames=ten"}) {
        auto s = parse_sim_spec(bad);
        ASSERT_FALSE(s.ok()) << bad;
        EXPECT_EQ(s.error().where, bad);
    }
    auto s = parse_sim_spec("sim:x,camera=tripod");
    EXPECT_NE(s.error().message.find("tripod"), std::string::npos);
}

TEST(SimFrameSource, FramesComeWithTruth) {
    auto src = FrameSource::open("sim:people-crossing,seed=3,camera=walking,size=160x120,frames=3");
    ASSERT_TRUE(src.ok()) << src.error().what();
    auto* sim = dynamic_cast<SimFrameSource*>(src->get());
    ASSERT_NE(sim, nullptr);
    EXPECT_EQ(sim->size(), cv::Size(160, 120));
    cv::Mat frame;
    int n = 0;
    while (sim->read(frame)) {
        EXPECT_EQ(frame.size(), cv::Size(160, 120));
        EXPECT_EQ(frame.type(), CV_8UC3);
        EXPECT_EQ(sim->truth().frame, n);
        ++n;
    }
    EXPECT_EQ(n, 3);  // frames=3 ends the stream
    EXPECT_GT(sim->fps(), 0.0);
}

TEST(SimFrameSource, UnknownScenarioIsNamed) {
    auto src = FrameSource::open("sim:no-such-scenario-here");
    ASSERT_FALSE(src.ok());
    EXPECT_NE(src.error().what().find("no-such-scenario-here"), std::string::npos);
}
