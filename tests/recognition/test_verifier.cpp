// The verifier (svm-object.yml, stage 0: obstacle vs background): a bundle without it behaves as before, a
// malformed one fails naming the file, one that rejects every ROI leaves every frame None, one that accepts
// every ROI changes nothing, and one trained by train_verifier keeps true obstacle squares.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>

#include "recognition/model_bundle.hpp"
#include "recognition/obstacle_recognizer.hpp"
#include "recognition/obstacle_training.hpp"
#include "recognition/training_samples.hpp"
#include "recognition/verifier_training.hpp"
#include "recognition_test_util.hpp"

namespace ers::recognition {
namespace {

namespace fs = std::filesystem;

class VerifierBundle : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = (fs::temp_directory_path() / "ers_test_bundle_verifier").string();
        fs::remove_all(dir_);
        frames_ = new std::vector<LabelledFrame>(testing::synthetic_frames(40, 3));
        auto rep = train_obstacle_bundle(*frames_, testing::tiny_training_params(), dir_);
        ASSERT_TRUE(rep.ok()) << rep.error().what();
        held_out_ = new std::vector<LabelledFrame>(testing::synthetic_frames(8, 77));
    }
    static void TearDownTestSuite() {
        fs::remove_all(dir_);
        delete frames_;
        delete held_out_;
    }
    // A copy of the bundle with an svm-object.yml that calls `obstacle_rows` obstacles (label 0) and
    // `background_rows` background (label 1).
    static std::string with_verifier(const std::string& name, const cv::Mat& obstacle_rows,
                                     const cv::Mat& background_rows) {
        const std::string copy = dir_ + "-" + name;
        fs::remove_all(copy);
        fs::copy(dir_, copy);
        cv::Mat x, y;
        x.push_back(obstacle_rows);
        x.push_back(background_rows);
        for (int i = 0; i < obstacle_rows.rows; ++i) y.push_back(0);
        for (int i = 0; i < background_rows.rows; ++i) y.push_back(1);
        auto svm = cv::ml::SVM::create();
        svm->setType(cv::ml::SVM::C_SVC);
        svm->setKernel(cv::ml::SVM::LINEAR);
        svm->setC(1.0);
        svm->train(x, cv::ml::ROW_SAMPLE, y);
        svm->save(bundle_path(copy, bundle_file::kSvmObject));
        return copy;
    }
    // PCA features of the detections and context squares of the held-out frames, and far-away rows.
    static void feature_sets(cv::Mat& real, cv::Mat& far) {
        auto b = ModelBundle::load(dir_);
        ASSERT_TRUE(b.ok());
        auto rec = ObstacleRecognizer::load(dir_);
        ASSERT_TRUE(rec.ok());
        for (const auto& f : *held_out_) {
            for (const Detection& d : rec->detect(f.image))
                real.push_back(b->pca.project(b->pca.vector_of(f.image, d.box)));
            if (f.roi.area() > 0)
                real.push_back(
                    b->pca.project(b->pca.vector_of(f.image, context_square(f.roi, f.image.size()))));
        }
        ASSERT_GT(real.rows, 4);
        far = cv::Mat(real.rows, real.cols, CV_32F, cv::Scalar(1e4f));
        for (int i = 0; i < far.rows; ++i) far.at<float>(i, i % far.cols) = 2e4f;
    }
    static std::string dir_;
    static std::vector<LabelledFrame>* frames_;
    static std::vector<LabelledFrame>* held_out_;
};
std::string VerifierBundle::dir_;
std::vector<LabelledFrame>* VerifierBundle::frames_ = nullptr;
std::vector<LabelledFrame>* VerifierBundle::held_out_ = nullptr;

TEST_F(VerifierBundle, WithoutTheFileTheStrongestDetectionIsClassifiedAsBefore) {
    ASSERT_FALSE(fs::exists(bundle_path(dir_, bundle_file::kSvmObject)));
    auto rec = ObstacleRecognizer::load(dir_);
    ASSERT_TRUE(rec.ok()) << rec.error().what();
    EXPECT_FALSE(rec->has_verifier());
    for (const auto& f : *held_out_) {
        Recognition r = rec->recognize(f.image);
        auto found = rec->detect(f.image);
        EXPECT_EQ(r.candidates, 0);
        EXPECT_EQ(r.detected, !found.empty());
        if (!found.empty()) {
            EXPECT_EQ(r.roi, found.front().box);
        }
    }
}

TEST_F(VerifierBundle, ARejectingVerifierLeavesEveryFrameNone) {
    cv::Mat real, far;
    feature_sets(real, far);
    const std::string dir = with_verifier("reject", far, real);
    auto rec = ObstacleRecognizer::load(dir);
    ASSERT_TRUE(rec.ok()) << rec.error().what();
    ASSERT_TRUE(rec->has_verifier());
    int frames_with_detections = 0;
    for (const auto& f : *held_out_) {
        const auto found = rec->detect(f.image);
        Recognition r = rec->recognize(f.image);
        EXPECT_FALSE(r.detected);
        EXPECT_EQ(r.cls, ObstacleClass::None);
        EXPECT_EQ(r.candidates, static_cast<int>(found.size()));  // every candidate was tried
        frames_with_detections += !found.empty();
    }
    EXPECT_GT(frames_with_detections, 0);
    rec->set_use_verifier(false);  // switched off: detections are classified again
    int detected = 0;
    for (const auto& f : *held_out_) detected += rec->recognize(f.image).detected;
    EXPECT_EQ(detected, frames_with_detections);
    fs::remove_all(dir);
}

TEST_F(VerifierBundle, AnAcceptingVerifierChangesNothing) {
    cv::Mat real, far;
    feature_sets(real, far);
    const std::string dir = with_verifier("accept", real, far);
    auto plain = ObstacleRecognizer::load(dir_);
    auto rec = ObstacleRecognizer::load(dir);
    ASSERT_TRUE(plain.ok() && rec.ok());
    ASSERT_TRUE(rec->has_verifier());
    for (const auto& f : *held_out_) {
        Recognition a = plain->recognize(f.image), b = rec->recognize(f.image);
        EXPECT_EQ(a.detected, b.detected);
        EXPECT_EQ(a.roi, b.roi);
        EXPECT_EQ(a.cls, b.cls);
        if (b.detected) {
            EXPECT_EQ(b.candidates, 1);
            EXPECT_GT(b.object_margin, 0.0);
        }
    }
    fs::remove_all(dir);
}

// pca-object.yml (session 8): the verifier reads its own PCA, the classifier pca.yml. With a copy of
// pca.yml there the answers are exactly those of the shared features (votes on: the separate path
// vectorises the class box and its copies anew); a malformed one is an error naming it.
TEST_F(VerifierBundle, AVerifierWithItsOwnPcaDecidesAsWithTheSharedOne) {
    cv::Mat real, far;
    feature_sets(real, far);
    const std::string dir = with_verifier("ownpca", real, far);
    auto shared = ObstacleRecognizer::load(dir);
    ASSERT_TRUE(shared.ok());
    fs::copy_file(bundle_path(dir, bundle_file::kPca), bundle_path(dir, bundle_file::kPcaObject));
    auto own = ObstacleRecognizer::load(dir);
    ASSERT_TRUE(own.ok()) << own.error().what();
    for (double scale : {1.0, 1.15}) {
        RecognizerParams p = shared->params();
        p.classify_votes = 8;
        p.verifier_votes = 8;
        p.classify_scale = scale;
        shared->set_params(p);
        own->set_params(p);
        for (const auto& f : *held_out_) {
            Recognition a = shared->recognize(f.image), b = own->recognize(f.image);
            EXPECT_EQ(a.detected, b.detected);
            EXPECT_EQ(a.roi, b.roi);
            EXPECT_EQ(a.cls, b.cls);
            EXPECT_EQ(a.object_margin, b.object_margin);
            EXPECT_EQ(a.wall_margin, b.wall_margin);
        }
    }
    std::ofstream(bundle_path(dir, bundle_file::kPcaObject)) << "%YAML:1.0\nside: [\n";
    auto bad = ObstacleRecognizer::load(dir);
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().where, bundle_path(dir, bundle_file::kPcaObject));
    fs::remove_all(dir);
}

// The second look (session 14): a verifier that calls the detections' vectors at widen 2.5 obstacles and
// their vectors at the PCA's widen background rejects them on the first look; with second_look_widen 2.5
// the recogniser accepts the first detection whose second-look mean margin beats second_look_margin, as
// detection_margin() says, and with the second look off (or an unreachable margin) it is as before.
TEST_F(VerifierBundle, TheSecondLookAcceptsWhatTheWidenedLookRejects) {
    auto b = ModelBundle::load(dir_);
    ASSERT_TRUE(b.ok());
    ASSERT_EQ(b->pca.spec().shape.widen, 1.0);
    RoiVectorSpec wide = b->pca.spec();
    wide.shape.widen = 2.5;
    auto plain = ObstacleRecognizer::load(dir_);
    ASSERT_TRUE(plain.ok());
    cv::Mat at_wide, at_pca;
    for (const auto& f : *frames_)
        for (const Detection& d : plain->detect(f.image)) {
            at_wide.push_back(b->pca.project(roi_vector(f.image, d.box, wide)));
            at_pca.push_back(b->pca.project(b->pca.vector_of(f.image, d.box)));
        }
    ASSERT_GT(at_pca.rows, 4);
    const std::string dir = with_verifier("second", at_wide, at_pca);
    auto rec = ObstacleRecognizer::load(dir);
    ASSERT_TRUE(rec.ok()) << rec.error().what();
    RecognizerParams p = rec->params();
    p.verifier_votes = 8;
    rec->set_params(p);
    auto detected_frames = [&]() {
        int n = 0;
        for (const auto& f : *held_out_) n += rec->recognize(f.image).detected;
        return n;
    };
    const int first_only = detected_frames();
    p.second_look_widen = 2.5;
    p.second_look_margin = 1e9;  // unreachable: as without the second look
    rec->set_params(p);
    EXPECT_EQ(detected_frames(), first_only);
    p.second_look_margin = 0.0;
    rec->set_params(p);
    int second_looks = 0;
    for (const auto& f : *held_out_) {
        const Recognition r = rec->recognize(f.image);
        // recognize()'s walk: the first detection detection_margin() accepts.
        std::optional<cv::Rect> accepted;
        double margin = 0;
        bool second = false;
        for (const Detection& d : rec->detect(f.image)) {
            margin = rec->detection_margin(f.image, d.box, &second);
            if (margin > 0) {
                accepted = d.box;
                break;
            }
        }
        ASSERT_EQ(r.detected, accepted.has_value());
        if (!accepted) continue;
        EXPECT_EQ(r.roi, *accepted);
        EXPECT_NEAR(r.object_margin, margin, 1e-9);
        EXPECT_EQ(r.second_look, second);
        second_looks += r.second_look;
    }
    EXPECT_GT(second_looks, 0);
    EXPECT_GT(detected_frames(), first_only);
    fs::remove_all(dir);
}

TEST(RecognizerParamsSecondLook, TheManifestKeysRoundTripAndAreAbsentWhenOff) {
    RecognizerParams off;
    const Json j = off.to_json();
    EXPECT_TRUE(j.at("second_look_widen").is_null());
    EXPECT_EQ(RecognizerParams::from_json(j).second_look_widen, 0.0);
    RecognizerParams on;
    on.second_look_widen = 1.0;
    on.second_look_margin = 1.25;
    const RecognizerParams back = RecognizerParams::from_json(on.to_json());
    EXPECT_EQ(back.second_look_widen, 1.0);
    EXPECT_EQ(back.second_look_margin, 1.25);
}

TEST_F(VerifierBundle, AMalformedOrMismatchedFileIsAnErrorNamingIt) {
    const std::string copy = dir_ + "-broken";
    fs::remove_all(copy);
    fs::copy(dir_, copy);
    const std::string victim = bundle_path(copy, bundle_file::kSvmObject);
    std::ofstream(victim) << "<?xml version=\"1.0\"?>\n<opencv_storage><garbage>1 2";
    auto bad = ObstacleRecognizer::load(copy);
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().where, victim);
    // A trained SVM of another feature size.
    auto svm = cv::ml::SVM::create();
    svm->setKernel(cv::ml::SVM::LINEAR);
    cv::Mat x = (cv::Mat_<float>(4, 3) << 0, 0, 0, 0, 1, 0, 5, 5, 5, 5, 6, 5);
    cv::Mat y = (cv::Mat_<int>(4, 1) << 0, 0, 1, 1);
    svm->train(x, cv::ml::ROW_SAMPLE, y);
    svm->save(victim);
    auto mismatched = ObstacleRecognizer::load(copy);
    ASSERT_FALSE(mismatched.ok());
    EXPECT_EQ(mismatched.error().where, victim);
    fs::remove_all(copy);
}

TEST_F(VerifierBundle, ATrainedVerifierKeepsTrueObstacleSquares) {
    auto b = ModelBundle::load(dir_);
    ASSERT_TRUE(b.ok());
    VerifierTrainingParams vp;
    vp.detection = RecognizerParams::from_json(b->manifest.at("detection"));
    vp.C = 10;
    vp.gamma = 0.05;
    auto v = train_verifier(*frames_, bundle_path(dir_, bundle_file::kCascade), b->pca, vp);
    if (!v.ok()) {
        // Too few background detections on this synthetic world is the one acceptable failure.
        ASSERT_EQ(v.error().where, "data") << v.error().what();
        GTEST_SKIP() << v.error().what();
    }
    const std::string copy = dir_ + "-trained";
    fs::remove_all(copy);
    fs::copy(dir_, copy);
    v->svm->save(bundle_path(copy, bundle_file::kSvmObject));
    auto rec = ObstacleRecognizer::load(copy);
    ASSERT_TRUE(rec.ok()) << rec.error().what();
    int obstacles = 0, kept = 0;
    for (const auto& f : *held_out_)
        if (f.roi.area() > 0) {
            ++obstacles;
            kept += rec->object_margin(f.image, context_square(f.roi, f.image.size())) > 0;
        }
    EXPECT_GE(kept, obstacles * 7 / 10) << kept << " of " << obstacles;
    fs::remove_all(copy);
}

}  // namespace
}  // namespace ers::recognition
