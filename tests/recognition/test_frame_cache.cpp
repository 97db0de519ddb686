// The training frame cache (ERS_TRAIN_CACHE): a set drawn once is read back bit for bit by the next command
// with the same key, and a damaged or foreign file is drawn anew rather than trusted.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "recognition/frame_cache.hpp"
#include "recognition_test_util.hpp"

namespace ers::recognition {
namespace {

namespace fs = std::filesystem;

std::vector<LabelledFrame> some_frames() {
    std::mt19937_64 rng(7);
    std::vector<LabelledFrame> out;
    LabelledFrame grey;
    grey.image = testing::noise_image({64, 48}, rng);
    grey.cls = ObstacleClass::Stairs;
    grey.roi = {5, 6, 30, 20};
    out.push_back(grey);
    LabelledFrame colour;
    cv::merge(std::vector<cv::Mat>{testing::noise_image({40, 30}, rng), testing::noise_image({40, 30}, rng),
                                   testing::noise_image({40, 30}, rng)},
              colour.image);
    colour.cls = ObstacleClass::None;
    out.push_back(colour);
    out.push_back(LabelledFrame{});  // an empty image survives too
    return out;
}

bool same(const std::vector<LabelledFrame>& a, const std::vector<LabelledFrame>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i].cls != b[i].cls || a[i].roi != b[i].roi || a[i].image.size() != b[i].image.size() ||
            (!a[i].image.empty() &&
             (a[i].image.type() != b[i].image.type() || cv::norm(a[i].image, b[i].image, cv::NORM_INF) != 0)))
            return false;
    }
    return true;
}

class FrameCache : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("ers-frame-cache-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path only_file() const {
        fs::path f;
        for (const auto& e : fs::directory_iterator(dir_)) f = e.path();
        return f;
    }
    fs::path dir_;
};

TEST_F(FrameCache, ASetDrawnOnceIsReadBackBitForBit) {
    int draws = 0;
    const auto make = [&] {
        ++draws;
        return some_frames();
    };
    std::ostringstream log;
    const auto first = cached_frames(dir_, "streams seed=1", make, &log);
    const auto again = cached_frames(dir_, "streams seed=1", make, &log);
    EXPECT_EQ(draws, 1);
    EXPECT_TRUE(same(first, some_frames()));
    EXPECT_TRUE(same(again, first));
    EXPECT_NE(log.str().find("read 3 frames"), std::string::npos) << log.str();
    cached_frames(dir_, "streams seed=2", make);  // another key: drawn
    EXPECT_EQ(draws, 2);
    cached_frames({}, "streams seed=1", make);  // no directory: no cache
    EXPECT_EQ(draws, 3);
}

TEST_F(FrameCache, ATruncatedOrForeignFileIsDrawnAnew) {
    int draws = 0;
    const auto make = [&] {
        ++draws;
        return some_frames();
    };
    cached_frames(dir_, "k", make);
    const fs::path file = only_file();
    fs::resize_file(file, fs::file_size(file) - 100);  // half a frame lost
    std::ostringstream log;
    EXPECT_TRUE(same(cached_frames(dir_, "k", make, &log), some_frames()));
    EXPECT_EQ(draws, 2);
    EXPECT_NE(log.str().find("drawing anew"), std::string::npos) << log.str();
    EXPECT_TRUE(same(cached_frames(dir_, "k", make), some_frames()));  // rewritten whole: read back
    EXPECT_EQ(draws, 2);
    {  // garbage with a header that claims a huge frame: no allocation of it, drawn anew
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out << "ers-train-frames-1" << std::string(64, '\x7f');
    }
    EXPECT_TRUE(same(cached_frames(dir_, "k", make), some_frames()));
    EXPECT_EQ(draws, 3);
}

}  // namespace
}  // namespace ers::recognition
