// The cascade trainer on a tiny problem (a dark square on noise): the exported cascade loads in
// cv::CascadeClassifier and finds the square, and OpenCV decides every window exactly as the trainer's
// own evaluator does (guards against a normalisation or threshold mismatch with cascadedetect.cpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <opencv2/objdetect.hpp>

#include "recognition/cascade_xml.hpp"
#include "recognition/haar_cascade_trainer.hpp"
#include "recognition_test_util.hpp"

namespace ers::recognition {
namespace {

using testing::draw_dark_square;
using testing::noise_image;
using testing::square_window;

struct TinyProblem {
    std::vector<cv::Mat> positives, background;
};

TinyProblem tiny_problem(int window, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    TinyProblem t;
    for (int i = 0; i < 300; ++i) t.positives.push_back(square_window(window, rng));
    for (int i = 0; i < 30; ++i) t.background.push_back(noise_image({96, 72}, rng));
    return t;
}

CascadeTrainingResult train_tiny(int window) {
    TinyProblem t = tiny_problem(window, 11);
    CascadeTrainerParams p;
    p.window = window;
    p.max_stages = 6;
    p.feature_pool = 1500;
    p.threads = 2;
    p.seed = 3;
    auto r = HaarCascadeTrainer(p).train(t.positives, t.background);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().what());
    return r.ok() ? *r : CascadeTrainingResult{};
}

std::string temp_path(const std::string& name) {
    return (std::filesystem::temp_directory_path() / ("ers_test_" + name)).string();
}

TEST(HaarCascadeTrainer, TinyProblemCascadeLoadsInOpenCvAndFindsTheSquare) {
    CascadeTrainingResult r = train_tiny(20);
    ASSERT_FALSE(r.cascade.empty());
    EXPECT_GE(r.stages.size(), 2u);
    for (const auto& s : r.stages) {
        std::cout << s.line() << "\n";
        EXPECT_GE(s.hit_rate, 0.99) << s.line();
    }
    std::cout << "stop: " << r.stop_reason << ", " << r.cascade.weak_count() << " weak\n";
    const std::string path = temp_path("tiny_cascade.xml");
    ASSERT_TRUE(write_cascade_xml(r.cascade, path).ok());
    cv::CascadeClassifier cc;
    ASSERT_TRUE(cc.load(path));
    EXPECT_EQ(cc.getOriginalWindowSize(), cv::Size(20, 20));

    std::mt19937_64 rng(99);
    int found = 0;
    for (int trial = 0; trial < 10; ++trial) {
        cv::Mat img = noise_image({160, 120}, rng);
        std::uniform_int_distribution<int> pos(5, 80), side(24, 36);
        const int s = side(rng);
        // The square is 55% of the window: a window of s / 0.55 around it.
        const cv::Rect sq(pos(rng), pos(rng) / 2 + 5, s, s);
        draw_dark_square(img, sq, rng);
        std::vector<cv::Rect> hits;
        std::vector<int> neighbours;
        cc.detectMultiScale(img, hits, neighbours, 1.1, 2);
        bool ok = false;
        for (const auto& h : hits) {
            const cv::Point c = (h.tl() + h.br()) / 2, cs = (sq.tl() + sq.br()) / 2;
            if (std::abs(c.x - cs.x) < s / 2 && std::abs(c.y - cs.y) < s / 2) ok = true;
        }
        found += ok;
    }
    EXPECT_GE(found, 8);
    // Plain noise has (almost) no detections.
    int false_hits = 0;
    for (int trial = 0; trial < 10; ++trial) {
        std::vector<cv::Rect> hits;
        cc.detectMultiScale(noise_image({160, 120}, rng), hits, 1.1, 2);
        false_hits += static_cast<int>(hits.size());
    }
    EXPECT_LE(false_hits, 3);
    std::filesystem::remove(path);
}

TEST(HaarCascadeTrainer, OpenCvDecidesEveryWindowAsTheTrainersEvaluator) {
    CascadeTrainingResult r = train_tiny(20);
    ASSERT_FALSE(r.cascade.empty());
    const std::string path = temp_path("tiny_cascade_same.xml");
    ASSERT_TRUE(write_cascade_xml(r.cascade, path).ok());
    cv::CascadeClassifier cc(path);
    ASSERT_FALSE(cc.empty());
    std::mt19937_64 rng(5);
    int accepted = 0, agree = 0;
    const int n = 400;
    for (int i = 0; i < n; ++i) {
        cv::Mat w = i % 2 ? square_window(20, rng) : noise_image({20, 20}, rng, 120, 10 + i % 50);
        // A window-sized image has exactly one window at scale 1: OpenCV returns it iff it accepts.
        std::vector<cv::Rect> hits;
        cc.detectMultiScale(w, hits, 1.1, 0);
        const bool ours = r.cascade.accepts(make_window_sample(w));
        agree += (ours == !hits.empty());
        accepted += ours;
    }
    EXPECT_EQ(agree, n);
    EXPECT_GT(accepted, n / 4);
    std::filesystem::remove(path);
}

TEST(HaarCascadeTrainer, FirstStageWeakCapsTheEarlyStages) {
    // Guards the cheap-first-stages schedule: stage k has at most first_stage_weak x (k + 1) stumps.
    TinyProblem t = tiny_problem(20, 11);
    std::mt19937_64 rng(12);
    for (int i = 0; i < 150; ++i) t.positives.push_back(noise_image({20, 20}, rng));  // inseparable share
    CascadeTrainerParams p;
    p.window = 20;
    p.max_stages = 4;
    p.feature_pool = 1500;
    p.max_false_alarm = 0.05;  // unreachable with noise among the positives: stages run to their caps
    p.first_stage_weak = 2;
    p.max_weak_per_stage = 5;
    p.threads = 2;
    p.seed = 3;
    auto r = HaarCascadeTrainer(p).train(t.positives, t.background);
    ASSERT_TRUE(r.ok()) << r.error().what();
    ASSERT_GE(r->cascade.stages.size(), 2u);
    for (std::size_t k = 0; k < r->cascade.stages.size(); ++k)
        EXPECT_LE(r->cascade.stages[k].stumps.size(), std::min<std::size_t>(5, 2 * (k + 1))) << "stage " << k;
    EXPECT_EQ(r->cascade.stages[0].stumps.size(), 2u);
}

TEST(HaarCascadeTrainer, RejectsBadInput) {
    CascadeTrainerParams p;
    p.window = 20;
    HaarCascadeTrainer t(p);
    std::vector<cv::Mat> wrong_size{cv::Mat(10, 10, CV_8UC1, cv::Scalar(0))};
    EXPECT_FALSE(t.train(wrong_size, {}).ok());
    std::vector<cv::Mat> flat(20, cv::Mat(20, 20, CV_8UC1, cv::Scalar(128)));
    auto r = t.train(flat, {});
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("texture"), std::string::npos);
}

}  // namespace
}  // namespace ers::recognition
