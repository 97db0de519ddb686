// OpenCV cascade XML: a written cascade reads back identical (features, thresholds, leaves) and decides
// every window the same; cv::CascadeClassifier loads it; malformed files fail naming the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/objdetect.hpp>

#include "recognition/cascade_xml.hpp"
#include "recognition/haar_cascade_trainer.hpp"
#include "recognition_test_util.hpp"

namespace ers::recognition {
namespace {

HaarCascade tiny_cascade() {
    std::mt19937_64 rng(21);
    std::vector<cv::Mat> pos, bg;
    for (int i = 0; i < 200; ++i) pos.push_back(testing::square_window(20, rng));
    for (int i = 0; i < 20; ++i) bg.push_back(testing::noise_image({80, 60}, rng));
    CascadeTrainerParams p;
    p.window = 20;
    p.max_stages = 4;
    p.feature_pool = 1000;
    p.threads = 2;
    p.max_false_alarm = 0.2;  // more stumps per stage: a richer file to round-trip
    auto r = HaarCascadeTrainer(p).train(pos, bg);
    EXPECT_TRUE(r.ok());
    return r.ok() ? r->cascade : HaarCascade{};
}

std::string temp_path(const std::string& name) {
    return (std::filesystem::temp_directory_path() / ("ers_test_" + name)).string();
}

TEST(CascadeXml, WrittenThenReadGivesTheSameCascadeAndDecisions) {
    const HaarCascade c = tiny_cascade();
    ASSERT_FALSE(c.empty());
    const std::string path = temp_path("roundtrip.xml");
    ASSERT_TRUE(write_cascade_xml(c, path).ok());
    auto back = read_cascade_xml(path);
    ASSERT_TRUE(back.ok()) << back.error().what();
    ASSERT_EQ(back->stages.size(), c.stages.size());
    ASSERT_EQ(back->features.size(), c.features.size());
    EXPECT_EQ(back->window, c.window);
    for (std::size_t s = 0; s < c.stages.size(); ++s) {
        EXPECT_EQ(back->stages[s].threshold, c.stages[s].threshold);
        ASSERT_EQ(back->stages[s].stumps.size(), c.stages[s].stumps.size());
        for (std::size_t k = 0; k < c.stages[s].stumps.size(); ++k) {
            EXPECT_EQ(back->stages[s].stumps[k].feature, c.stages[s].stumps[k].feature);
            EXPECT_EQ(back->stages[s].stumps[k].threshold, c.stages[s].stumps[k].threshold);  // exact floats
            EXPECT_EQ(back->stages[s].stumps[k].left, c.stages[s].stumps[k].left);
            EXPECT_EQ(back->stages[s].stumps[k].right, c.stages[s].stumps[k].right);
        }
    }
    cv::CascadeClassifier cc(path);
    ASSERT_FALSE(cc.empty());
    std::mt19937_64 rng(8);
    for (int i = 0; i < 300; ++i) {
        cv::Mat w =
            i % 3 ? testing::square_window(20, rng) : testing::noise_image({20, 20}, rng, 100, 5 + i % 60);
        const WindowSample s = make_window_sample(w);
        std::vector<cv::Rect> hits;
        cc.detectMultiScale(w, hits, 1.1, 0);
        EXPECT_EQ(c.evaluate(s), back->evaluate(s));
        EXPECT_EQ(c.accepts(s), !hits.empty()) << "window " << i;
    }
    std::filesystem::remove(path);
}

TEST(CascadeXml, MalformedFilesFailNamingTheFile) {
    const std::string path = temp_path("bad_cascade.xml");
    auto missing = read_cascade_xml(path + ".none");
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error().where, path + ".none");
    std::ofstream(path) << "<?xml version=\"1.0\"?>\n<opencv_storage><cascade><stageType>BOOST</stageType>"
                           "<featureType>LBP</featureType></cascade></opencv_storage>\n";
    auto lbp = read_cascade_xml(path);
    ASSERT_FALSE(lbp.ok());
    EXPECT_EQ(lbp.error().where, path);
    std::ofstream(path) << "<?xml version=\"1.0\"?>\n<opencv_storage><cascade><stag";
    auto broken = read_cascade_xml(path);
    ASSERT_FALSE(broken.ok());
    EXPECT_EQ(broken.error().where, path);
    HaarCascade empty;
    EXPECT_FALSE(write_cascade_xml(empty, path).ok());
    std::filesystem::remove(path);
}

}  // namespace
}  // namespace ers::recognition
