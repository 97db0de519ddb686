// The stump search (recognition/stump_search.hpp) skips, without dividing, the splits that cannot win: it
// must find the stump the plain search finds, bit for bit, or a cascade trained before would change.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include "recognition/stump_search.hpp"

namespace ers::recognition {
namespace {

// Every split scored with both divisions (the search as it was before session 24).
StumpSplit plain_search(const std::vector<float>& sorted, const std::vector<std::uint16_t>& order,
                        const std::vector<BoostWeight>& wts, double w_total, double wy_total) {
    StumpSplit best;
    double wl = 0, wyl = 0;
    for (std::size_t k = 0; k + 1 < sorted.size(); ++k) {
        wl += wts[order[k]].w;
        wyl += wts[order[k]].wy;
        const float v0 = sorted[k], v1 = sorted[k + 1];
        if (!(v0 < v1)) continue;
        const double wr = w_total - wl, wyr = wy_total - wyl;
        if (wl <= 1e-300 || wr <= 1e-300) continue;
        const double err = w_total - (wyl * wyl / wl + wyr * wyr / wr);
        if (err < best.error) {
            best.error = err;
            float thr = 0.5f * (v0 + v1);
            if (!(thr > v0)) thr = v1;
            best.threshold = thr;
            best.left = static_cast<float>(wyl / wl);
            best.right = static_cast<float>(wyr / wr);
        }
    }
    return best;
}

struct Problem {
    std::vector<float> sorted;
    std::vector<std::uint16_t> order;
    std::vector<BoostWeight> weights;
    double w_total = 0, wy_total = 0, wpos = 0;
};

// n samples, values on a grid of `levels` (ties, as integer Haar sums give), weights spread over `spread`
// decades (late boosting rounds), labels random with `pos` of them positive.
Problem problem(std::mt19937& rng, int n, int levels, double spread, double pos) {
    Problem p;
    std::uniform_int_distribution<int> level(0, levels - 1);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<float> values(static_cast<std::size_t>(n));
    for (auto& v : values) v = static_cast<float>(level(rng)) * 0.37f - 5.0f;
    p.weights.resize(static_cast<std::size_t>(n));
    for (auto& w : p.weights) {
        const double y = u(rng) < pos ? 1.0 : -1.0;
        w.w = std::pow(10.0, -spread * u(rng));
        w.wy = w.w * y;
    }
    double norm = 0;
    for (const auto& w : p.weights) norm += w.w;
    for (auto& w : p.weights) {
        w.w /= norm;
        w.wy /= norm;
        p.w_total += w.w;
        p.wy_total += w.wy;
        if (w.wy > 0) p.wpos += w.w;
    }
    p.order.resize(static_cast<std::size_t>(n));
    std::iota(p.order.begin(), p.order.end(), std::uint16_t{0});
    std::sort(p.order.begin(), p.order.end(),
              [&](std::uint16_t a, std::uint16_t b) { return values[a] < values[b]; });
    for (auto i : p.order) p.sorted.push_back(values[i]);
    return p;
}

TEST(StumpSearch, GentleFindsThePlainSearchsStumpBitForBit) {
    std::mt19937 rng(24);
    int splits_found = 0;
    for (int trial = 0; trial < 600; ++trial) {
        const int n = 50 + trial % 7 * 300;
        const int levels = trial % 3 == 0 ? 8 : trial % 3 == 1 ? 200 : 100000;
        const double spread = trial % 4 * 3.0, pos = 0.1 + 0.2 * (trial % 5);
        const Problem p = problem(rng, n, levels, spread, pos);
        const StumpSplit fast = best_stump(p.sorted.data(), p.order.data(), n, p.weights.data(), p.w_total,
                                           p.wy_total, p.wpos, BoostType::Gentle);
        const StumpSplit plain = plain_search(p.sorted, p.order, p.weights, p.w_total, p.wy_total);
        ASSERT_EQ(fast.error, plain.error) << "trial " << trial;
        ASSERT_EQ(fast.threshold, plain.threshold) << "trial " << trial;
        ASSERT_EQ(fast.left, plain.left) << "trial " << trial;
        ASSERT_EQ(fast.right, plain.right) << "trial " << trial;
        splits_found += plain.error < 1e300;
    }
    EXPECT_GT(splits_found, 590);  // the problems have splits to find
}

TEST(StumpSearch, OneDistinctValueHasNoSplit) {
    std::vector<float> sorted(10, 1.5f);
    std::vector<std::uint16_t> order(10);
    std::iota(order.begin(), order.end(), std::uint16_t{0});
    std::vector<BoostWeight> w(10, {0.1, 0.1});
    const StumpSplit s =
        best_stump(sorted.data(), order.data(), 10, w.data(), 1.0, 1.0, 1.0, BoostType::Gentle);
    EXPECT_EQ(s.error, 1e300);
}

TEST(StumpSearch, GentleSplitsAPerfectlySeparableFeatureAtTheGap) {
    // Values 0..9; samples 0-4 negative, 5-9 positive: the split between 4 and 5, leaves -1 and +1.
    std::vector<float> sorted;
    std::vector<std::uint16_t> order;
    std::vector<BoostWeight> w;
    for (int i = 0; i < 10; ++i) {
        sorted.push_back(static_cast<float>(i));
        order.push_back(static_cast<std::uint16_t>(i));
        w.push_back({0.1, i < 5 ? -0.1 : 0.1});
    }
    const StumpSplit s =
        best_stump(sorted.data(), order.data(), 10, w.data(), 1.0, 0.0, 0.5, BoostType::Gentle);
    EXPECT_FLOAT_EQ(s.threshold, 4.5f);
    EXPECT_FLOAT_EQ(s.left, -1.0f);
    EXPECT_FLOAT_EQ(s.right, 1.0f);
    EXPECT_NEAR(s.error, 0.0, 1e-12);
}

}  // namespace
}  // namespace ers::recognition
