// KltTracker's own pieces against the OpenCV calls they stand in for.
#include <gtest/gtest.h>

#include <cstring>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "tracking/klt_tracker.hpp"

using namespace ers::tracking;

// lk_min_eigen_at must give the very float that calcOpticalFlowPyrLK compares with its threshold, so that
// keep_trackable drops exactly the corners that the next frame's LK would drop.
TEST(LkMinEigen, EqualsOpenCvsOwnValueBitForBit) {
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
