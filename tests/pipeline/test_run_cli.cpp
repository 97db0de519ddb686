// `ers run` end to end: one JSON object per frame, and a clean failure with status 2 on bad input.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <cstdlib>
#include <fstream>
#include <string>

#include "common/json.hpp"

namespace {
const std::string kErs = ERS_TEST_BINARY_DIR "/bin/ers";

int run(const std::string& args) {
    const int status = std::system((kErs + " " + args + " > /dev/null 2>&1").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
}  // namespace

TEST(RunCli, MissingInputFailsWithStatus2) {
    EXPECT_EQ(run("run /nonexistent/input.avi --no-recognition"), 2);
    EXPECT_EQ(run("run sim:no-such-scenario --no-recognition"), 2);
    EXPECT_EQ(run("run sim:open-floor,size=banana --no-recognition"), 2);
    EXPECT_EQ(run("run sim:open-floor --recognize-every 0 --no-recognition"), 2);
    EXPECT_EQ(run("run sim:open-floor --models /nonexistent/bundle"), 2);
}

TEST(RunCli, CorruptVideoFailsWithStatus2) {
    const std::string path = ERS_TEST_BINARY_DIR "/run_cli_corrupt.avi";
    std::ofstream(path) << "this is not a video";
    EXPECT_EQ(run("run " + path + " --no-recognition"), 2);
}

TEST(RunCli, WritesOneJsonObjectPerFrame) {
    const std::string out = ERS_TEST_BINARY_DIR "/run_cli_out.jsonl";
    ASSERT_EQ(run("run sim:wall-ahead,seed=2 --frames 4 --no-recognition --jsonl " + out), 0);
    std::ifstream in(out);
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
        auto j = ers::Json::parse(line);
        ASSERT_TRUE(j) << line;
        EXPECT_EQ(j->at("frame").as_number(-1), n);
        EXPECT_TRUE(j->at("command").at("action").is_string());
        EXPECT_TRUE(j->at("verdict").contains("distance_sd_m"));
        ++n;
    }
    EXPECT_EQ(n, 4);
}
