// lk_flow against calcOpticalFlowPyrLK on the same pyramids: the same points and statuses, bit for bit.
#include <gtest/gtest.h>

#include <cstring>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "tracking/lk_flow.hpp"

using namespace ers::tracking;

namespace {

// A textured frame and a second one moved by a small rotation, scale and shift (so the flow is not one
// shift), with noise, flat plateaus or saturated patches depending on `kind`.
void frame_pair(cv::RNG& rng, int kind, cv::Mat& a, cv::Mat& b) {
    a.create(240, 320, CV_8UC1);
    rng.fill(a, cv::RNG::UNIFORM, 0, 256);
    cv::GaussianBlur(a, a, cv::Size(0, 0), 1.0 + 0.6 * (kind % 3));
    if (kind % 4 == 1) a = (a / 40) * 40;
    if (kind % 4 == 2) a = a * 3;
    const cv::Mat m = cv::getRotationMatrix2D(cv::Point2f(160.f + static_cast<float>(kind), 120.f),
                                              0.8 * (kind - 2), 1.0 + 0.01 * kind);
    cv::Mat warp = m.clone();
    warp.at<double>(0, 2) += rng.uniform(-6.0, 6.0);
    warp.at<double>(1, 2) += rng.uniform(-4.0, 4.0);
    cv::warpAffine(a, b, warp, a.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
    cv::Mat noise(a.size(), CV_8UC1);
    rng.fill(noise, cv::RNG::UNIFORM, 0, 6);
    b += noise;
}

bool same_bits(const std::vector<cv::Point2f>& p, const std::vector<cv::Point2f>& q) {
    return p.size() == q.size() &&
           (p.empty() || std::memcmp(p.data(), q.data(), p.size() * sizeof p[0]) == 0);
}

}  // namespace

// The tracker's forward pass (initial flow, 1 or 3 levels) and its backward pass (started at the origin),
// windows with and without a remainder past 8 columns, points inside, at and beyond the border (statuses
// 0), flat areas (minimum-eigenvalue drops), a few iterations and many.
TEST(LkFlow, EqualsCalcOpticalFlowPyrLKBitForBit) {
#if !(defined(__x86_64__) || defined(__i386__))
    GTEST_SKIP() << "lk_flow calls calcOpticalFlowPyrLK itself off x86";
#endif
    cv::RNG rng(23);
    int cases = 0;
    long points = 0, dropped = 0;
    for (int kind = 0; kind < 6; ++kind) {
        cv::Mat a, b;
        frame_pair(rng, kind, a, b);
        for (int win : {15, 21, 8, 9, 16}) {
            const cv::Size ws(win, win);
            for (int levels : {1, 3, 0}) {
                std::vector<cv::Mat> pa, pb;
                cv::buildOpticalFlowPyramid(a, pa, ws, levels, true);
                cv::buildOpticalFlowPyramid(b, pb, ws, levels, true);
                std::vector<cv::Point2f> from, guess;
                for (int k = 0; k < 400; ++k) {
                    const cv::Point2f p(rng.uniform(-3.f, 323.f), rng.uniform(-3.f, 243.f));
                    from.push_back(k % 7 == 0 ? cv::Point2f(std::floor(p.x), std::floor(p.y)) : p);
                    guess.push_back(from.back() +
                                    cv::Point2f(rng.uniform(-3.f, 3.f), rng.uniform(-3.f, 3.f)));
                }
                for (int mode = 0; mode < 4; ++mode) {
                    const bool initial = mode % 2 == 1;
                    const cv::TermCriteria term =
                        mode < 2 ? cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 20, 0.03)
                                 : cv::TermCriteria(cv::TermCriteria::COUNT, 3, 0);
                    const double min_eigen = mode < 2 ? 3e-3 : 1e-4;
                    const int flags = initial ? cv::OPTFLOW_USE_INITIAL_FLOW : 0;
                    for (int backward = 0; backward < 2; ++backward) {
                        const auto& p0 = backward ? pb : pa;
                        const auto& p1 = backward ? pa : pb;
                        std::vector<cv::Point2f> to_cv = guess, to_own = guess;
                        std::vector<uchar> st_cv, st_own;
                        cv::calcOpticalFlowPyrLK(p0, p1, from, to_cv, st_cv, cv::noArray(), ws, levels, term,
                                                 flags, min_eigen);
                        lk_flow(p0, p1, from, to_own, st_own, ws, levels, term, flags, min_eigen);
                        ASSERT_EQ(st_cv, st_own) << "kind " << kind << " win " << win << " levels " << levels
                                                 << " mode " << mode << " backward " << backward;
                        ASSERT_TRUE(same_bits(to_cv, to_own))
                            << "kind " << kind << " win " << win << " levels " << levels << " mode " << mode;
                        points += static_cast<long>(from.size());
                        for (uchar s : st_cv) dropped += s == 0;
                        ++cases;
                    }
                }
            }
        }
    }
    EXPECT_EQ(cases, 6 * 5 * 3 * 4 * 2);
    EXPECT_GT(dropped, points / 50);  // the drops were exercised too
    EXPECT_LT(dropped, points / 2);
}

// No points: empty outputs, as calcOpticalFlowPyrLK gives.
TEST(LkFlow, NoPointsGiveEmptyOutputs) {
    cv::Mat a(60, 80, CV_8UC1, cv::Scalar(7));
    std::vector<cv::Mat> pa;
    cv::buildOpticalFlowPyramid(a, pa, cv::Size(15, 15), 1, true);
    std::vector<cv::Point2f> from, to(3);
    std::vector<uchar> st(3);
    lk_flow(pa, pa, from, to, st, cv::Size(15, 15), 1, cv::TermCriteria(cv::TermCriteria::COUNT, 5, 0), 0,
            1e-4);
    EXPECT_TRUE(to.empty());
    EXPECT_TRUE(st.empty());
}
