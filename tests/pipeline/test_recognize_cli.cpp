// `ers recognize` on a simulation: its frames are one stream through the stream call, so the bundle's
// evidence_frames applies (session 16) while images stay decided alone.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/json.hpp"

namespace {
namespace fs = std::filesystem;
const std::string kErs = ERS_TEST_BINARY_DIR "/bin/ers";
const std::string kShipped = ERS_TEST_SOURCE_DIR "/resources/models/obstacles";

std::vector<ers::Json> recognize(const std::string& input, const std::string& models,
                                 const std::string& out) {
    const std::string cmd =
        kErs + " recognize " + input + " --frames 3 --models " + models + " --jsonl " + out + " 2>/dev/null";
    const int status = std::system(cmd.c_str());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << cmd;
    std::vector<ers::Json> lines;
    std::ifstream in(out);
    for (std::string line; std::getline(in, line);) {
        auto j = ers::Json::parse(line);
        EXPECT_TRUE(j.ok()) << line;
        if (j.ok()) lines.push_back(*j);
    }
    return lines;
}
}  // namespace

TEST(RecognizeCli, ASimulationIsOneStreamWithTheBundlesEvidence) {
    // The shipped bundle's files, its manifest with evidence_frames 5 and a start margin no box reaches:
    // every run's first box is held back, so frame 0 is None in a stream and wall frames follow.
    const fs::path dir = fs::path(ERS_TEST_BINARY_DIR) / "recognize_cli_evidence";
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (const auto& e : fs::directory_iterator(kShipped))
        if (e.path().filename() != "manifest.json") fs::create_symlink(e.path(), dir / e.path().filename());
    std::stringstream text;
    text << std::ifstream(kShipped + "/manifest.json").rdbuf();
    auto manifest = ers::Json::parse(text.str());
    ASSERT_TRUE(manifest.ok());
    ers::Json detection = manifest->at("detection");
    detection["evidence_frames"] = 5;
    detection["evidence_start_margin"] = 1e9;
    (*manifest)["detection"] = detection;
    std::ofstream(dir / "manifest.json") << manifest->dump();

    const std::string out = ERS_TEST_BINARY_DIR "/recognize_cli_evidence.jsonl";
    const auto shipped = recognize("sim:wall-ahead,seed=2", kShipped, out);
    const auto held = recognize("sim:wall-ahead,seed=2", dir.string(), out);
    ASSERT_EQ(shipped.size(), 3u);
    ASSERT_EQ(held.size(), 3u);
    for (const auto& j : shipped) EXPECT_EQ(j.at("class").as_string(), "wall");
    EXPECT_EQ(held[0].at("class").as_string(), "none");  // the run's first box, held back
    EXPECT_FALSE(held[0].at("detected").as_bool());
    EXPECT_EQ(held[1].at("class").as_string(), "wall");  // the next frame on it is reported
    EXPECT_EQ(held[2].at("class").as_string(), "wall");
    fs::remove_all(dir);
}
