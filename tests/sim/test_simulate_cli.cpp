// `ers simulate` end to end through the built binary: outputs, gt.jsonl, exit status 2 on bad input.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/videoio.hpp>

#include "common/json.hpp"
#include "sim/ground_truth.hpp"

namespace fs = std::filesystem;

namespace {
const std::string kErs = ERS_TEST_BINARY_DIR "/bin/ers";

int run(const std::string& args, const std::string& log) {
    const int rc = std::system((kErs + " " + args + " >" + log + " 2>&1").c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}
std::string slurp(const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
}
}  // namespace

TEST(SimulateCli, WritesVideoAndGroundTruth) {
    const fs::path out = fs::temp_directory_path() / "ers_test_simulate";
    fs::remove_all(out);
    const std::string log = (out.string() + ".log");
    ASSERT_EQ(
        run("simulate --scenario stairs-ahead --frames 4 --seed 2 --size 96x72 --png --out " + out.string(),
            log),
        0)
        << slurp(log);
    EXPECT_NE(slurp(log).find("gt.jsonl"), std::string::npos);  // says where it wrote
    EXPECT_TRUE(fs::exists(out / "frames" / "000003.png"));
    cv::VideoCapture video((out / "video.avi").string());
    ASSERT_TRUE(video.isOpened());
    cv::Mat frame;
    int frames = 0;
    while (video.read(frame)) ++frames;
    EXPECT_EQ(frames, 4);
    std::ifstream gt(out / "gt.jsonl");
    std::string line;
    int lines = 0;
    while (std::getline(gt, line)) {
        auto j = ers::Json::parse(line);
        ASSERT_TRUE(j.ok()) << line;
        for (const char* key : {"frame", "t", "camera", "objects", "obstacle", "sensors"})
            EXPECT_TRUE(j->contains(key)) << key;
        auto truth = ers::sim::frame_truth_from_json(*j);
        ASSERT_TRUE(truth.ok());
        EXPECT_EQ(truth->frame, lines);
        EXPECT_EQ(truth->obstacle.cls, ers::sim::ObstacleClass::Stairs);
        ++lines;
    }
    EXPECT_EQ(lines, 4);
}

TEST(SimulateCli, BadScenarioFileExitsTwoNamingTheField) {
    const fs::path dir = fs::temp_directory_path() / "ers_test_simulate_bad";
    fs::create_directories(dir);
    const std::string file = (dir / "bad.json").string();
    std::ofstream(file) << R"({"scene": {"stairs": [{"riser_m": 0, "tread_m": 0.1}]}})";
    const std::string log = (dir / "log.txt").string();
    EXPECT_EQ(run("simulate --scenario " + file + " --frames 2 --out " + (dir / "out").string(), log), 2);
    const std::string text = slurp(log);
    EXPECT_NE(text.find("bad.json"), std::string::npos) << text;
    EXPECT_NE(text.find("scene.stairs[0].riser_m"), std::string::npos) << text;
    EXPECT_EQ(run("simulate --scenario nowhere-land --frames 2 --out " + (dir / "out").string(), log), 2);
    EXPECT_EQ(run("simulate --size 12 --out " + (dir / "out").string(), log), 2);
    EXPECT_EQ(run("simulate --camera tripod --out " + (dir / "out").string(), log), 2);
}
