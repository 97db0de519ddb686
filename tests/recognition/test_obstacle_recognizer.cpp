// The whole recogniser on a small synthetic world: a bundle trained by train_obstacle_bundle loads, finds
// and classifies held-out frames, leaves empty frames alone, and every missing or malformed bundle file
// fails with that file named.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "recognition/model_bundle.hpp"
#include "recognition/obstacle_recognizer.hpp"
#include "recognition/obstacle_training.hpp"
#include "recognition_test_util.hpp"

namespace ers::recognition {
namespace {

namespace fs = std::filesystem;

class SyntheticBundle : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = (fs::temp_directory_path() / "ers_test_bundle").string();
        fs::remove_all(dir_);
        auto rep =
            train_obstacle_bundle(testing::synthetic_frames(40, 1), testing::tiny_training_params(), dir_);
        ASSERT_TRUE(rep.ok()) << rep.error().what();
        report_ = new ObstacleTrainingReport(std::move(*rep));
    }
    static void TearDownTestSuite() {
        fs::remove_all(dir_);
        delete report_;
    }
    static std::string dir_;
    static ObstacleTrainingReport* report_;
};
std::string SyntheticBundle::dir_;
ObstacleTrainingReport* SyntheticBundle::report_ = nullptr;

TEST_F(SyntheticBundle, WritesEveryFileAndAManifest) {
    for (const char* f : {bundle_file::kCascade, bundle_file::kPca, bundle_file::kSvmWall,
                          bundle_file::kSvmStairs, bundle_file::kManifest})
        EXPECT_TRUE(fs::exists(bundle_path(dir_, f))) << f;
    auto rec = ObstacleRecognizer::load(dir_, testing::tiny_training_params().detection);
    ASSERT_TRUE(rec.ok()) << rec.error().what();
    EXPECT_EQ(rec->window(), 20);
    EXPECT_EQ(rec->components(), 10);
    EXPECT_EQ(rec->manifest().at("window").as_number(), 20);
    EXPECT_TRUE(rec->manifest().at("validation").is_object());
}

TEST_F(SyntheticBundle, LoadsTheDetectionSettingsItWasTrainedWith) {
    const RecognizerParams trained = testing::tiny_training_params().detection;
    auto rec = ObstacleRecognizer::load(dir_);  // no params: the manifest's "detection"
    ASSERT_TRUE(rec.ok()) << rec.error().what();
    EXPECT_EQ(rec->params().min_size_px, trained.min_size_px);
    EXPECT_EQ(rec->params().min_neighbors, trained.min_neighbors);
    EXPECT_DOUBLE_EQ(rec->params().scale_factor, trained.scale_factor);
    RecognizerParams other;
    other.min_neighbors = 7;
    auto given = ObstacleRecognizer::load(dir_, other);  // explicit params win
    ASSERT_TRUE(given.ok());
    EXPECT_EQ(given->params().min_neighbors, 7);
    const RecognizerParams back = RecognizerParams::from_json(other.to_json());
    EXPECT_EQ(back.min_neighbors, 7);
    EXPECT_EQ(back.min_size_px, other.min_size_px);
    EXPECT_EQ(RecognizerParams::from_json(Json()).min_size_px, RecognizerParams{}.min_size_px);
}

TEST_F(SyntheticBundle, RecognisesHeldOutFrames) {
    auto rec = ObstacleRecognizer::load(dir_, testing::tiny_training_params().detection);
    ASSERT_TRUE(rec.ok());
    const ClassAccuracy a = measure_accuracy(*rec, testing::synthetic_frames(20, 77));
    EXPECT_GE(a.accuracy(ObstacleClass::Wall), 0.8);
    EXPECT_GE(a.accuracy(ObstacleClass::Stairs), 0.8);
    EXPECT_GE(a.accuracy(ObstacleClass::Slope), 0.8);
    EXPECT_GE(a.accuracy(ObstacleClass::None), 0.4);  // a 5-stage test cascade still fires on some noise
    // The JSON form of one recognition.
    std::mt19937_64 rng(3);
    const LabelledFrame f = testing::synthetic_frame(ObstacleClass::Stairs, rng);
    const Recognition r = rec->recognize(f.image);
    const Json j = to_json(r);
    EXPECT_EQ(j.at("detected").as_bool(), r.detected);
    EXPECT_EQ(j.at("class").as_string(), to_string(r.cls));
    EXPECT_EQ(j.at("climbable").as_bool(), is_climbable(r.cls));
    if (r.detected) {
        EXPECT_EQ(j.at("roi").size(), 4u);
    }
    EXPECT_GE(r.ms, 0.0);
    // An empty frame is an even surface, not a crash.
    EXPECT_EQ(rec->recognize(cv::Mat()).cls, ObstacleClass::None);
}

TEST_F(SyntheticBundle, MissingOrMalformedFilesAreNamed) {
    for (const char* f : {bundle_file::kCascade, bundle_file::kPca, bundle_file::kSvmWall,
                          bundle_file::kSvmStairs, bundle_file::kManifest}) {
        const std::string copy = dir_ + "-broken";
        fs::remove_all(copy);
        fs::copy(dir_, copy);
        const std::string victim = bundle_path(copy, f);
        fs::remove(victim);
        auto missing = ObstacleRecognizer::load(copy);
        ASSERT_FALSE(missing.ok()) << f;
        EXPECT_EQ(missing.error().where, victim);
        std::ofstream(victim) << "<?xml version=\"1.0\"?>\n<opencv_storage><garbage>1 2";
        auto bad = ObstacleRecognizer::load(copy);
        ASSERT_FALSE(bad.ok()) << f;
        EXPECT_EQ(bad.error().where, victim);
        fs::remove_all(copy);
    }
    auto nowhere = ObstacleRecognizer::load(dir_ + "-does-not-exist");
    ASSERT_FALSE(nowhere.ok());
    EXPECT_EQ(nowhere.error().where, dir_ + "-does-not-exist");
}

}  // namespace
}  // namespace ers::recognition
