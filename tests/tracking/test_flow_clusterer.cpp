// Paper 2.2.3 steps 3-8 on hand-made flow fields: the polar K-means, the circular angle, the merge rule.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>

#include "tracking/flow_clusterer.hpp"
#include "tracking/paper_tracker.hpp"

using namespace ers::tracking;

namespace {

/// A translating background of `n_bg` vectors over the image plus (optionally) an object of `n_obj`
/// vectors around `centre` moving by `obj_motion` with spread `obj_noise`.
std::vector<FlowVector> field(cv::Point2f bg_motion, double bg_noise, int n_bg, cv::Point2f centre,
                              cv::Point2f obj_motion, double obj_noise, int n_obj, unsigned seed = 7,
                              cv::Point2f* object_centroid = nullptr) {
    cv::RNG rng(seed);
    std::vector<FlowVector> flow;
    for (int i = 0; i < n_bg; ++i) {
        cv::Point2f p(rng.uniform(0.f, 320.f), rng.uniform(0.f, 240.f));
        cv::Point2f d = bg_motion + cv::Point2f(rng.gaussian(bg_noise), rng.gaussian(bg_noise));
        flow.push_back({p - d, p, -1, false});
    }
    for (int i = 0; i < n_obj; ++i) {
        cv::Point2f p = centre + cv::Point2f(rng.uniform(-12.f, 12.f), rng.uniform(-25.f, 25.f));
        cv::Point2f d = obj_motion + cv::Point2f(rng.gaussian(obj_noise), rng.gaussian(obj_noise));
        flow.push_back({p - d, p, -1, false});
        if (object_centroid) *object_centroid += p * (1.0f / static_cast<float>(n_obj));
    }
    return flow;
}

}  // namespace

TEST(PolarFlow, WrapAngleMapsIntoMinusPiPi) {
    EXPECT_NEAR(wrap_angle(2 * M_PI + 0.1), 0.1, 1e-12);
    EXPECT_NEAR(wrap_angle(-M_PI - 0.1), M_PI - 0.1, 1e-12);
    EXPECT_NEAR(wrap_angle(M_PI), M_PI, 1e-12);
    EXPECT_NEAR(wrap_angle(-M_PI), M_PI, 1e-12);  // (-pi, pi]
}

TEST(PolarFlow, DirectionsAcrossTheCutAreNeighbours) {
    const PolarFlow a{3.0, 179.0 * M_PI / 180}, b{3.0, -179.0 * M_PI / 180};
    const double w = 1.0;
    // 2 degrees apart, not 358.
    EXPECT_NEAR(std::sqrt(polar_distance2(a, b, w)), w * 3.0 * 2.0 * M_PI / 180, 1e-9);
}

TEST(FlowClusterer, TranslatingBackgroundPlusObjectCentreWithin3Px) {
    const cv::Point2f centre(230, 100);
    cv::Point2f truth(0, 0);  // the object's centre of gravity
    auto flow = field({2.0f, 1.0f}, 0.1, 260, centre, {-2.5f, 0.3f}, 0.6, 40, 7, &truth);
    TrackerParams params;
    auto objects = paper_objects(flow, params);
    ASSERT_EQ(objects.size(), 1u);
    EXPECT_LT(cv::norm(objects[0].centre - truth), 3.0);
    EXPECT_GE(objects[0].features, 30);
    EXPECT_LE(objects[0].features, 50);
    EXPECT_TRUE(objects[0].bbox.contains(cv::Point(static_cast<int>(centre.x), static_cast<int>(centre.y))));
}

TEST(FlowClusterer, FixedCameraObjectAmongStillBackground) {
    // A tripod: the background barely moves (sub-pixel noise), one object walks left.
    const cv::Point2f centre(80, 140);
    cv::Point2f truth(0, 0);
    auto flow = field({0.0f, 0.0f}, 0.05, 250, centre, {3.0f, 0.0f}, 0.7, 35, 8, &truth);
    auto objects = paper_objects(flow, TrackerParams{});
    ASSERT_EQ(objects.size(), 1u);
    EXPECT_LT(cv::norm(objects[0].centre - truth), 3.0);
}

TEST(FlowClusterer, OneMotionOnlyMergesIntoNoObject) {
    auto flow = field({2.0f, -1.0f}, 0.15, 300, {}, {}, 0, 0);
    auto objects = paper_objects(flow, TrackerParams{});
    EXPECT_TRUE(objects.empty());
    // And the labels are still there for the console.
    for (const auto& f : flow) {
        EXPECT_GE(f.cluster, 0);
        EXPECT_FALSE(f.object);
    }
}

TEST(FlowClusterer, AngleWrapAroundIsOneMotion) {
    // The whole image moves left: directions straddle +-180 degrees. A linear angle would split them into
    // two far-apart clusters (and "find" an object); the circular distance keeps them together.
    cv::RNG rng(3);
    std::vector<cv::Point2f> d;
    for (int i = 0; i < 300; ++i) {
        const double theta = M_PI + rng.gaussian(0.04);
        const double r = 3.0 + rng.gaussian(0.05);
        d.emplace_back(static_cast<float>(r * std::cos(theta)), static_cast<float>(r * std::sin(theta)));
    }
    TrackerParams params;
    FlowClusters c = cluster_flow(d, params);
    ASSERT_EQ(c.centres.size(), 2u);
    EXPECT_FALSE(c.moving_object);
    for (const auto& centre : c.centres) EXPECT_GT(std::abs(centre.theta), M_PI - 0.2);  // circular mean
}

TEST(FlowClusterer, TooFewVectorsGiveNoObject) {
    std::vector<cv::Point2f> d{{1, 0}, {0, 1}, {5, 5}};
    FlowClusters c = cluster_flow(d, TrackerParams{});
    EXPECT_FALSE(c.moving_object);
    EXPECT_TRUE(c.labels.empty());
    std::vector<FlowVector> none;
    EXPECT_TRUE(paper_objects(none, TrackerParams{}).empty());
}

TEST(FlowClusterer, MoreClustersHoldMoreObjects) {
    auto flow = field({1.5f, 0.0f}, 0.1, 250, {60, 120}, {-2.0f, 2.0f}, 0.3, 30, 11);
    auto second = field({}, 0, 0, {250, 120}, {1.5f, -3.0f}, 0.3, 30, 12);
    flow.insert(flow.end(), second.begin(), second.end());
    TrackerParams params;
    params.clusters = 3;
    auto objects = paper_objects(flow, params);
    ASSERT_EQ(objects.size(), 2u);
    bool left = false, right = false;
    for (const auto& o : objects) {
        left = left || cv::norm(o.centre - cv::Point2f(60, 120)) < 3.0;
        right = right || cv::norm(o.centre - cv::Point2f(250, 120)) < 3.0;
    }
    EXPECT_TRUE(left && right);
}

TEST(FlowClusterer, Deterministic) {
    auto a = field({2.0f, 1.0f}, 0.1, 200, {100, 100}, {-2.5f, 0.3f}, 0.6, 30);
    auto b = a;
    paper_objects(a, TrackerParams{});
    paper_objects(b, TrackerParams{});
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].cluster, b[i].cluster);
}
