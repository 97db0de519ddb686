// KltTracker's own pieces against the OpenCV calls they stand in for.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "tracking/klt_tracker.hpp"

using namespace ers::tracking;

// lk_min_eigen_at must give the very float that calcOpticalFlowPyrLK compares with its threshold, so that
// keep_trackable drops exactly the corners that the next frame's LK would drop.
TEST(LkMinEigen, EqualsOpenCvsOwnValueBitForBit) {
#if !(defined(__x86_64__) || defined(__i386__))
    GTEST_SKIP() << "lk_min_eigen_at follows OpenCV's x86 (SSE) summation order; other builds sum otherwise";
#endif
    cv::RNG rng(7);
    long compared = 0, differ = 0;
    for (int it = 0; it < 6; ++it) {
        cv::Mat img(120, 160, CV_8UC1);
        rng.fill(img, cv::RNG::UNIFORM, 0, 256);
        cv::GaussianBlur(img, img, cv::Size(0, 0), 0.5 + it * 0.6);
        if (it % 2 == 0) img = img * 3;  // saturated patches: flat areas and strong edges
        for (int win : {15, 21, 7}) {
            std::vector<cv::Mat> pyr;
            cv::buildOpticalFlowPyramid(img, pyr, cv::Size(win, win), 0, true);
            std::vector<cv::Point2f> pts, out;
            for (int y = 0; y < img.rows; y += 2)
                for (int x = 0; x < img.cols; x += 3)
                    pts.emplace_back(static_cast<float>(x), static_cast<float>(y));
            std::vector<uchar> st;
            std::vector<float> err;
            cv::calcOpticalFlowPyrLK(pyr, pyr, pts, out, st, err, cv::Size(win, win), 0,
                                     cv::TermCriteria(cv::TermCriteria::COUNT, 1, 0),
                                     cv::OPTFLOW_LK_GET_MIN_EIGENVALS, 1e-3);
            for (std::size_t i = 0; i < pts.size(); ++i) {
                const float e = lk_min_eigen_at(
                    pyr[1], cv::Point(static_cast<int>(pts[i].x), static_cast<int>(pts[i].y)), win);
                ++compared;
                differ += std::memcmp(&e, &err[i], sizeof e) != 0;
            }
        }
    }
    EXPECT_EQ(differ, 0) << "of " << compared;
}

// good_features must pick what goodFeaturesToTrack picks, in its order: on whole frames and on cells of a
// frame (sub-matrices, whose derivatives see the pixels around them), with and without a mask, on images
// with many equal scores (flat steps) and on smooth ones.
TEST(GoodFeatures, EqualsGoodFeaturesToTrack) {
    cv::RNG rng(11);
    GoodFeaturesScratch scratch;
    int cases = 0;
    for (int it = 0; it < 12; ++it) {
        cv::Mat img(240, 320, CV_8UC1);
        rng.fill(img, cv::RNG::UNIFORM, 0, 256);
        cv::GaussianBlur(img, img, cv::Size(0, 0), 0.7 + 0.4 * (it % 4));
        if (it % 3 == 1) img = (img / 40) * 40;  // plateaus: many equal scores
        if (it % 3 == 2) img = img * 3;
        cv::Mat mask(img.size(), CV_8UC1, cv::Scalar(255));
        for (int k = 0; k < 60; ++k)
            cv::circle(mask, cv::Point(rng.uniform(0, 320), rng.uniform(0, 240)), 5, cv::Scalar(0), -1);
        const cv::Rect rois[] = {cv::Rect(0, 0, 320, 240), cv::Rect(80, 80, 80, 80), cv::Rect(0, 160, 80, 80),
                                 cv::Rect(37, 11, 61, 45), cv::Rect(240, 0, 80, 80)};
        for (const cv::Rect& r : rois)
            for (int masked = 0; masked < 2; ++masked)
                for (int max_corners : {300, 17, 0}) {
                    const cv::Mat m = masked ? cv::Mat(mask(r)) : cv::Mat();
                    std::vector<cv::Point2f> a, b;
                    cv::goodFeaturesToTrack(img(r), a, max_corners, 0.01, 5.0, m.empty() ? cv::noArray() : m,
                                            3);
                    good_features(img(r), b, max_corners, 0.01, 5.0, m, 3, scratch);
                    ASSERT_EQ(a, b) << "image " << it << " roi " << r << " masked " << masked << " max "
                                    << max_corners;
                    ++cases;
                }
    }
    EXPECT_EQ(cases, 12 * 5 * 2 * 3);
}

// good_features_fast's score is cornerMinEigenVal's up to float rounding, so it picks nearly the same
// corners: at least 99 % of goodFeaturesToTrack's, on frames and cells with and without a mask.
TEST(GoodFeaturesFast, PicksNearlyTheSameCorners) {
    cv::RNG rng(5);
    GoodFeaturesScratch scratch;
    std::size_t both = 0, total = 0;
    for (int it = 0; it < 8; ++it) {
        cv::Mat img(240, 320, CV_8UC1);
        rng.fill(img, cv::RNG::UNIFORM, 0, 256);
        cv::GaussianBlur(img, img, cv::Size(0, 0), 1.0 + 0.5 * (it % 4));
        cv::Mat mask(img.size(), CV_8UC1, cv::Scalar(255));
        for (int k = 0; k < 60; ++k)
            cv::circle(mask, cv::Point(rng.uniform(0, 320), rng.uniform(0, 240)), 5, cv::Scalar(0), -1);
        cv::Mat eig_cv;
        cv::cornerMinEigenVal(img, eig_cv, 3, 3);
        for (const cv::Rect& r :
             {cv::Rect(0, 0, 320, 240), cv::Rect(80, 80, 80, 80), cv::Rect(240, 160, 80, 80)})
            for (int masked = 0; masked < 2; ++masked) {
                const cv::Mat m = masked ? cv::Mat(mask(r)) : cv::Mat();
                std::vector<cv::Point2f> a, b;
                cv::goodFeaturesToTrack(img(r), a, 100, 0.01, 5.0, m.empty() ? cv::noArray() : m, 3);
                good_features_fast(img(r), b, 100, 0.01, 5.0, m, 3, scratch);
                total += a.size();
                for (const auto& p : a) both += std::find(b.begin(), b.end(), p) != b.end();
                EXPECT_NEAR(static_cast<double>(a.size()), static_cast<double>(b.size()), 3.0);
            }
        // The score itself, within float rounding, the border too.
        std::vector<cv::Point2f> one;
        good_features_fast(img, one, 1, 0.01, 5.0, cv::Mat(), 3, scratch);
        double worst = 0, top = 0;
        cv::minMaxLoc(eig_cv, nullptr, &top);
        for (int y = 0; y < img.rows; ++y)
            for (int x = 0; x < img.cols; ++x)
                worst = std::max(worst, std::abs(static_cast<double>(scratch.eig.at<float>(y, x) -
                                                                     eig_cv.at<float>(y, x))));
        EXPECT_LT(worst, 1e-6 * top) << "image " << it;
    }
    EXPECT_GE(static_cast<double>(both), 0.99 * static_cast<double>(total));
}
