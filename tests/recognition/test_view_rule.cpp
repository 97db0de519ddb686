// Session 22: stage 2's aligned view as a decider beside the mean. With manifest "detection" "view_weight"
// > 0 the bundle's svm-stairs-view.yml stays out of stage 2's mean (the ensemble decides bit for bit as the
// bundle without the view) and is asked once per frame, on the class box: it overrules a voted stairs /
// slope when its weighed margin outweighs the class box's stage-2 mean. Without the key the view joins the
// mean as in session 21, and a bundle without a view decides as before.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <random>
#include <sstream>

#include "common/resources.hpp"
#include "pipeline/frame_source.hpp"
#include "recognition/aligned_view.hpp"
#include "recognition/model_bundle.hpp"
#include "recognition/obstacle_recognizer.hpp"
#include "recognition_test_util.hpp"
#include "shipped_bundle_copy.hpp"

namespace ers::recognition {
namespace {

namespace fs = std::filesystem;

TEST(ViewRule, OverrulesAClimbableVoteOnlyWhenTheWeighedViewOutweighsTheBoxMargin) {
    const auto St = ObstacleClass::Stairs, Sl = ObstacleClass::Slope;
    // The view against the vote: w |v| + m (m counted on the view's side) against the threshold.
    EXPECT_EQ(view_rule_class(St, 0.8, -0.5, 4.0, 0.75), Sl);   // 2.0 - 0.8 = 1.2 > 0.75
    EXPECT_EQ(view_rule_class(St, 0.8, -0.5, 2.0, 0.75), St);   // 1.0 - 0.8 = 0.2
    EXPECT_EQ(view_rule_class(Sl, -0.3, 0.4, 4.0, 0.75), St);   // 1.6 - 0.3 = 1.3
    EXPECT_EQ(view_rule_class(Sl, 0.2, 0.15, 4.0, 0.75), St);   // the box on the view's side: 0.6 + 0.2
    EXPECT_EQ(view_rule_class(Sl, -0.2, 0.15, 4.0, 0.75), Sl);  // 0.6 - 0.2
    // The view agreeing with the vote, a wall, none, no weight or no view: the vote as it is.
    EXPECT_EQ(view_rule_class(St, -2.0, 3.0, 4.0, 0.75), St);
    EXPECT_EQ(view_rule_class(ObstacleClass::Wall, 0.0, -3.0, 4.0, 0.0), ObstacleClass::Wall);
    EXPECT_EQ(view_rule_class(ObstacleClass::None, 0.0, 3.0, 4.0, 0.0), ObstacleClass::None);
    EXPECT_EQ(view_rule_class(St, 0.8, -5.0, 0.0, 0.0), St);
    EXPECT_EQ(view_rule_class(St, 0.8, 0.0, 4.0, 0.0), St);
}

TEST(ViewRule, TheRegionGrowsTheBoxDownUpAndSidewaysWithinTheFrame) {
    // 0.3 / 0.15 of the height down / up, 0.35 of the width each side.
    EXPECT_EQ(view_region({100, 80, 100, 100}, {320, 240}, 0.3, 0.15, 0.35), cv::Rect(65, 65, 170, 145));
    EXPECT_EQ(view_region({0, 150, 100, 80}, {320, 240}, 0.5, 0.0, 0.2),
              cv::Rect(0, 150, 120, 90));  // clipped
    EXPECT_EQ(view_region({10, 20, 30, 40}, {320, 240}, 0, 0, 0), cv::Rect(10, 20, 30, 40));
}

// Floor (grey 90, noise) with a brighter band of rows [top, top + h): stepped or smooth (as
// test_aligned_view).
cv::Mat band_scene(int top, int h, bool stepped, std::mt19937_64& rng) {
    cv::Mat m = testing::noise_image({240, 200}, rng, 90, 8);
    for (int y = top; y < top + h; ++y)
        for (int x = 50; x < 170; ++x) {
            const int add = stepped ? ((y - top) / 8 % 2 == 0 ? 90 : 50) : 70;
            m.at<uchar>(y, x) = cv::saturate_cast<uchar>(m.at<uchar>(y, x) + add);
        }
    return m;
}

// The shipped bundle without its rules plus a small aligned view (6 components) and a view SVM on it, in a
// temp directory; `weight` > 0 writes manifest "detection" "view_weight" (and the region keys).
std::string bundle_with_view(const std::string& name, double weight) {
    const fs::path src = resource_path("models/obstacles");
    const fs::path dir = testing::shipped_bundle_copy(name, {"pca.yml"}, [&](Json& m) {
        if (weight <= 0) return;
        Json& d = m["detection"];
        d["view_weight"] = weight;
        d["view_threshold"] = 0.5;
        d["view_down"] = 0.15;
        d["view_side"] = 0.1;
    });
    if (dir.empty()) return {};
    auto pca = ObstaclePca::load((src / "pca.yml").string());
    if (!pca) return {};
    std::mt19937_64 rng(22);
    AlignedViewSpec spec;
    cv::Mat rows;
    const cv::Rect box(40, 20, 140, 140);
    for (int i = 0; i < 12; ++i)
        rows.push_back(aligned_view_vector(band_scene(45 + 4 * i, 30 + i, i % 2 == 0, rng), box, spec));
    if (!pca->set_stairs_view(spec, cv::PCA(rows, cv::Mat(), cv::PCA::DATA_AS_ROW, 6), 1.0)) return {};
    if (!pca->save((dir / "pca.yml").string())) return {};
    std::normal_distribution<float> g(0.f, 1.f);
    cv::Mat x(60, 6, CV_32F), y(60, 1, CV_32S);
    for (int i = 0; i < x.rows; ++i) {
        y.at<int>(i) = i % 2;
        for (int c = 0; c < 6; ++c) x.at<float>(i, c) = 30.f * g(rng) + (i % 2 == 0 ? 20.f : -20.f);
    }
    auto view = cv::ml::SVM::create();
    view->setKernel(cv::ml::SVM::LINEAR);
    view->setC(1.0);
    view->train(x, cv::ml::ROW_SAMPLE, y);
    view->save((dir / bundle_file::kSvmStairsView).string());
    return dir.string();
}

TEST(ViewRule, TheKeyKeepsTheViewOutOfTheMeanAndRecognizeAppliesItOnTheClassBox) {
    if (!ModelBundle::load(resource_path("models/obstacles"))) GTEST_SKIP();
    // The shipped bundle without its rules: the four-member ensemble the view is added to.
    const fs::path base_dir = testing::rule_free_bundle_copy("ers_test_view_rule_base");
    ASSERT_FALSE(base_dir.empty());
    auto base = ObstacleRecognizer::load(base_dir.string());
    ASSERT_TRUE(base) << base.error().what();
    ASSERT_FALSE(base->has_view_decider());
    const std::string dir = bundle_with_view("ers_test_view_rule", 1000.0);
    ASSERT_FALSE(dir.empty());
    auto b = ModelBundle::load(dir);
    ASSERT_TRUE(b) << b.error().what();
    auto sb = ModelBundle::load(base_dir.string());
    ASSERT_TRUE(sb);
    EXPECT_FALSE(b->view_decider.empty());
    EXPECT_EQ(b->svm.stairs_view_members(), 0);
    EXPECT_EQ(b->svm.stairs_members(), sb->svm.stairs_members());
    auto rec = ObstacleRecognizer::load(dir);
    ASSERT_TRUE(rec) << rec.error().what();
    ASSERT_TRUE(rec->has_view_rule());
    const RecognizerParams& p = rec->params();
    EXPECT_EQ(p.view_weight, 1000.0);
    EXPECT_EQ(p.view_down, 0.15);
    EXPECT_EQ(p.view_side, 0.1);
    EXPECT_EQ(RecognizerParams::from_json(p.to_json()).view_threshold, 0.5);

    int overruled = 0;
    // The ensemble's own decision is the base's bit for bit: the view is not in its mean.
    const int climbable = testing::compare_rule_frames(
        *base, *rec, [&](const cv::Mat& grey, const Recognition& r0, const Recognition& r1) {
            // classify_scale 1: the class box is the ROI.
            const double v = rec->view_margin(grey, r0.roi, p.view_down, p.view_up, p.view_side);
            EXPECT_EQ(r1.view_margin, v);
            EXPECT_EQ(r1.cls, view_rule_class(r0.cls, r0.stairs_margin, v, p.view_weight, p.view_threshold));
            EXPECT_EQ(r1.view_overruled, r1.cls != r0.cls);
            overruled += r1.view_overruled;
            // A vote against the view, weakly on its own box, goes to the view.
            Recognition against = r0;
            against.cls = v > 0 ? ObstacleClass::Slope : ObstacleClass::Stairs;
            against.stairs_margin = v > 0 ? -0.01 : 0.01;
            const Recognition got = rec->apply_view_rule(grey, r0.roi, against);
            EXPECT_EQ(got.cls, v > 0 ? ObstacleClass::Stairs : ObstacleClass::Slope);
            EXPECT_TRUE(got.view_overruled);
            EXPECT_EQ(base->apply_view_rule(grey, r0.roi, against).cls, against.cls);  // no view: as it is
        });
    EXPECT_GT(climbable, 3);
    RecordProperty("overruled", overruled);
    fs::remove_all(dir);
    fs::remove_all(base_dir);
}

TEST(ViewRule, WithoutTheKeyTheViewJoinsTheMeanAsInSession21) {
    if (!ModelBundle::load(resource_path("models/obstacles"))) GTEST_SKIP();
    const std::string dir = bundle_with_view("ers_test_view_member", 0.0);
    ASSERT_FALSE(dir.empty());
    auto b = ModelBundle::load(dir);
    ASSERT_TRUE(b) << b.error().what();
    const fs::path base_dir = testing::rule_free_bundle_copy("ers_test_view_member_base");
    auto sb = ModelBundle::load(base_dir.string());
    ASSERT_TRUE(sb) << sb.error().what();
    EXPECT_TRUE(sb->view_decider.empty());
    EXPECT_TRUE(b->view_decider.empty());
    EXPECT_EQ(b->svm.stairs_view_members(), 1);
    EXPECT_EQ(b->svm.stairs_members(), sb->svm.stairs_members() + 1);
    auto rec = ObstacleRecognizer::load(dir);
    ASSERT_TRUE(rec);
    EXPECT_FALSE(rec->has_view_rule());
    EXPECT_FALSE(rec->has_view_decider());
    Recognition r;
    r.detected = true;
    r.cls = ObstacleClass::Stairs;
    const cv::Mat grey(240, 320, CV_8UC1, cv::Scalar(90));
    EXPECT_EQ(rec->apply_view_rule(grey, {100, 80, 100, 100}, r).cls, ObstacleClass::Stairs);
    EXPECT_EQ(rec->view_margin(grey, {100, 80, 100, 100}, 0, 0), 0.0);
    fs::remove_all(dir);
    fs::remove_all(base_dir);
}

}  // namespace
}  // namespace ers::recognition
