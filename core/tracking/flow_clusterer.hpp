#pragma once
// Paper 2.2.3 steps 3-7: the flow vectors in polar feature space S' = {(r, theta)}, K-means into k clusters,
// the standard deviation of each, the widest-spread cluster as the moving object, and the merge rule (centres
// closer than a threshold: one motion, no object).
//
// Direction is circular: theta = -179 deg and +179 deg are 2 degrees apart, not 358. The K-means distance is
//   d^2 = (r_a - r_b)^2 + (w * (r_a + r_b) / 2 * wrap(theta_a - theta_b))^2,   wrap() into (-pi, pi],
// with w = TrackerParams::angle_weight (dimensionless). The angular term is the arc length between the two
// directions at the pair's mean speed, so both terms are in pixels per frame: a direction only counts as much
// as its vector is long. (A fixed weight per radian would let the random directions of the near-zero
// vectors of a still background dominate, and make the background the "wider" cluster; the paper does not
// say how it scaled theta against r.) A cluster's centre direction is
// the circular mean atan2(sum sin, sum cos) of its members, never the arithmetic mean, and its spread (the
// paper's sigma, eq. 11) is the root mean square of this same distance to the centre.
//   auto c = cluster_flow(vectors, params);   if (c.moving_object) mark(c.object_clusters);

#include <opencv2/core.hpp>
#include <vector>

#include "tracking/tracker.hpp"

namespace ers::tracking {

/// A point of the polar feature space: speed (pixels per frame) and direction (radians, atan2(dy, dx)).
struct PolarFlow {
    double r = 0.0;
    double theta = 0.0;
};

PolarFlow to_polar(const cv::Point2f& displacement);
/// Wraps an angle difference into (-pi, pi].
double wrap_angle(double radians);
/// The circular K-means distance above (squared), with w = angle_weight (dimensionless).
double polar_distance2(const PolarFlow& a, const PolarFlow& b, double angle_weight);

struct FlowClusters {
    std::vector<int> labels;           // cluster of each input vector (0..k-1); empty when too few vectors
    std::vector<PolarFlow> centres;    // per cluster
    std::vector<double> spread;        // per cluster: RMS distance to the centre (paper's sigma)
    std::vector<int> counts;           // members per cluster
    int background = -1;               // the cluster taken as background (smallest spread)
    std::vector<int> object_clusters;  // clusters taken as moving objects (paper k = 2: the wider one)
    bool moving_object = false;        // false when merged (centres closer than the threshold) or too few
};

/// Clusters the displacements (to - from) of the vectors. Deterministic (fixed-seed k-means++ seeding,
/// best of three starts). k = params.clusters; fewer than 2 * min_cluster_features vectors: no clusters.
/// k = 2 follows the paper exactly (the wider cluster is the object unless the centres are closer than
/// merge_distance). k > 2: the narrowest cluster is the background, and every other cluster whose centre is
/// at least merge_distance from it and holds min_cluster_features vectors is an object.
FlowClusters cluster_flow(const std::vector<cv::Point2f>& displacements, const TrackerParams& params);

}  // namespace ers::tracking
