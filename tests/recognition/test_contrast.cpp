// The frame's contrast normalisation before the cascade (manifest detection "contrast"): a dark,
// low-contrast obstacle, whose windows OpenCV's HaarEvaluator rejects outright (std dev <= 10), becomes
// detectable when training and detection normalise the frame identically; bundles without the key detect
// as before, an unknown mode is an error naming manifest.json.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "recognition/integral_image.hpp"
#include "recognition/model_bundle.hpp"
#include "recognition/obstacle_recognizer.hpp"
#include "recognition/obstacle_training.hpp"
#include "recognition/training_samples.hpp"
#include "recognition_test_util.hpp"

namespace ers::recognition {
namespace {

namespace fs = std::filesystem;

// A dim frame: the synthetic world's frame with its contrast cut to an eighth, in dark greys.
LabelledFrame dim(LabelledFrame f) {
    f.image.convertTo(f.image, CV_8U, 0.125, 20);
    return f;
}

TEST(Contrast, ModesAndTheirEffectOnTheWindowDeviation) {
    EXPECT_TRUE(is_contrast_mode("none"));
    EXPECT_TRUE(is_contrast_mode("equalize"));
    EXPECT_TRUE(is_contrast_mode("clahe"));
    EXPECT_TRUE(is_contrast_mode("stretch"));
    EXPECT_FALSE(is_contrast_mode("bogus"));
    std::mt19937_64 rng(3);
    const LabelledFrame f = dim(testing::synthetic_frame(ObstacleClass::Wall, rng));
    const cv::Mat same = normalise_contrast(f.image, "none");
    EXPECT_EQ(same.data, f.image.data);  // "none" is the frame itself
    const cv::Rect sq = context_square(f.roi, f.image.size());
    EXPECT_FALSE(make_window_sample(detector_window(f.image, sq, 20)).valid);  // OpenCV rejects it
    auto deviation = [&](const cv::Mat& img) {
        cv::Scalar mean, dev;
        cv::meanStdDev(detector_window(img, sq, 20)(norm_rect({20, 20})), mean, dev);
        return dev[0];
    };
    const cv::Mat eq = normalise_contrast(f.image, "equalize");
    ASSERT_EQ(eq.size(), f.image.size());
    EXPECT_TRUE(make_window_sample(detector_window(eq, sq, 20)).valid);
    EXPECT_GT(deviation(eq), 4 * deviation(f.image));
    const cv::Mat cl = normalise_contrast(f.image, "clahe");  // local, clipped: a milder lift
    ASSERT_EQ(cl.size(), f.image.size());
    EXPECT_GT(deviation(cl), deviation(f.image));
    // stretch: a gain k = target / the frame's deviation (at most kStretchMaxGain) about the mean, so a
    // window's deviation grows by up to k (less where the gain clips at 0 or 255); the Haar decisions,
    // divided by it, change only where it clips.
    cv::Scalar mean, dev;
    cv::meanStdDev(f.image, mean, dev);
    const double k = std::min(kStretchTargetStd / dev[0], kStretchMaxGain);
    ASSERT_GT(k, 2.0);
    const cv::Mat st = normalise_contrast(f.image, "stretch");
    EXPECT_GT(deviation(st), 2.0 * deviation(f.image));
    EXPECT_LE(deviation(st), k * deviation(f.image) + 0.5);
    cv::Mat bright;
    cv::normalize(f.image, bright, 0, 255, cv::NORM_MINMAX);
    EXPECT_EQ(normalise_contrast(bright, "stretch").data, bright.data);  // contrast enough: unchanged
}

TEST(Contrast, IsADetectionSettingOldManifestsReadAsNone) {
    RecognizerParams p;
    EXPECT_EQ(p.contrast, "none");
    EXPECT_EQ(RecognizerParams::from_json(Json::object()).contrast, "none");
    p.contrast = "equalize";
    EXPECT_EQ(RecognizerParams::from_json(p.to_json()).contrast, "equalize");
}

TEST(Contrast, TrainedAndDetectedWithEqualisationFindsDimObstacles) {
    const std::string dir = (fs::temp_directory_path() / "ers_test_contrast_bundle").string();
    fs::remove_all(dir);
    std::vector<LabelledFrame> frames;
    for (auto& f : testing::synthetic_frames(40, 2)) frames.push_back(dim(std::move(f)));
    ObstacleTrainingParams tp = testing::tiny_training_params();
    tp.detection.contrast = "equalize";
    auto rep = train_obstacle_bundle(frames, tp, dir);
    ASSERT_TRUE(rep.ok()) << rep.error().what();
    auto rec = ObstacleRecognizer::load(dir);  // the manifest's detection, contrast included
    ASSERT_TRUE(rec.ok()) << rec.error().what();
    EXPECT_EQ(rec->params().contrast, "equalize");
    std::mt19937_64 rng(11);
    int found = 0, raw_found = 0;
    RecognizerParams raw = rec->params();
    raw.contrast = "none";
    auto plain = ObstacleRecognizer::load(dir, raw);
    ASSERT_TRUE(plain.ok());
    for (int i = 0; i < 12; ++i) {
        const LabelledFrame f = dim(testing::synthetic_frame(ObstacleClass::Wall, rng));
        for (const auto& d : rec->detect(f.image))
            if ((d.box & f.roi).area() >= 0.5 * std::min(d.box.area(), f.roi.area())) {
                ++found;
                break;
            }
        raw_found += !plain->detect(f.image).empty();
    }
    EXPECT_GE(found, 9);
    EXPECT_EQ(raw_found, 0);  // without the normalisation no window of a dim frame is even evaluated

    // An unknown mode in the manifest is an error naming the file.
    const std::string manifest = bundle_path(dir, bundle_file::kManifest);
    Json m = rec->manifest();
    m["detection"]["contrast"] = "bogus";
    std::ofstream(manifest) << m.dump() << "\n";
    auto bad = ModelBundle::load(dir);
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().where, manifest);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace ers::recognition
