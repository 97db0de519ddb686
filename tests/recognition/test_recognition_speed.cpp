// Session 10's speed-ups of the recogniser give the slow path's answers: the grouping of the cascade's raw
// windows is cv::groupRectangles' exactly.
#include <gtest/gtest.h>

#include <opencv2/objdetect.hpp>
#include <random>
#include <vector>

#include "recognition/obstacle_recognizer.hpp"

namespace ers::recognition {
namespace {

// Raw windows as a cascade leaves them: clusters of same-level boxes (a few sizes) around a few centres,
// some strays, in scan order per level.
std::vector<cv::Rect> raw_windows(std::mt19937& rng, int clusters, int per_cluster) {
    std::uniform_int_distribution<int> cx(20, 300), cy(20, 220), jitter(-6, 6), strays(0, 280);
    const int sides[] = {49, 61, 76, 95, 119};
    std::vector<cv::Rect> out;
    for (int c = 0; c < clusters; ++c) {
        const int x = cx(rng), y = cy(rng);
        for (int k = 0; k < per_cluster; ++k) {
            const int s = sides[static_cast<std::size_t>(rng() % 5)];
            out.emplace_back(x - s / 2 + jitter(rng), y - s / 2 + jitter(rng), s, s);
        }
    }
    for (int k = 0; k < per_cluster / 4; ++k) {
        const int s = sides[static_cast<std::size_t>(rng() % 5)];
        out.emplace_back(strays(rng), strays(rng) % 200, s, s);
    }
    std::shuffle(out.begin(), out.end(), rng);
    return out;
}

TEST(GroupRectangles, IsOpenCVsExactly) {
    std::mt19937 rng(7);
    int compared = 0, nonempty = 0;
    for (int trial = 0; trial < 400; ++trial) {
        const int clusters = 1 + trial % 4, per = 5 + (trial * 7) % 200;
        const std::vector<cv::Rect> raw = raw_windows(rng, clusters, per);
        for (int threshold : {0, 1, 3, 18}) {
            for (double eps : {0.2, 0.1}) {
                std::vector<cv::Rect> a = raw, b = raw;
                std::vector<int> wa, wb;
                cv::groupRectangles(a, wa, threshold, eps);
                group_rectangles(b, wb, threshold, eps);
                ASSERT_EQ(a, b) << "trial " << trial << " threshold " << threshold << " eps " << eps;
                ASSERT_EQ(wa, wb) << "trial " << trial << " threshold " << threshold << " eps " << eps;
                ++compared;
                if (!a.empty()) ++nonempty;
            }
        }
    }
    EXPECT_EQ(compared, 3200);
    EXPECT_GT(nonempty, 1000);
    std::vector<cv::Rect> none;
    std::vector<int> w{5};
    group_rectangles(none, w, 3, 0.2);
    EXPECT_TRUE(none.empty());
    EXPECT_TRUE(w.empty());
}

}  // namespace
}  // namespace ers::recognition
