#include "tracking/flow_clusterer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>

namespace ers::tracking {

PolarFlow to_polar(const cv::Point2f& d) {
    return {std::hypot(static_cast<double>(d.x), static_cast<double>(d.y)),
            std::atan2(static_cast<double>(d.y), static_cast<double>(d.x))};
}

double wrap_angle(double a) {
    a = std::remainder(a, 2.0 * M_PI);  // into [-pi, pi]
    if (a <= -M_PI) a += 2.0 * M_PI;
    return a;
}

double polar_distance2(const PolarFlow& a, const PolarFlow& b, double w) {
    const double dr = a.r - b.r;
    const double dt = w * 0.5 * (a.r + b.r) * wrap_angle(a.theta - b.theta);
    return dr * dr + dt * dt;
}

namespace {

struct Run {
    std::vector<int> labels;
    std::vector<PolarFlow> centres;
    double inertia = std::numeric_limits<double>::infinity();
};

/// Centre of a set of polar points: arithmetic mean speed, circular mean direction.
PolarFlow polar_mean(const std::vector<PolarFlow>& pts, const std::vector<int>& labels, int k) {
    double r = 0, s = 0, c = 0;
    int n = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        if (labels[i] != k) continue;
        r += pts[i].r;
        s += std::sin(pts[i].theta);
        c += std::cos(pts[i].theta);
        ++n;
    }
    if (n == 0) return {};
    return {r / n, (s == 0 && c == 0) ? 0.0 : std::atan2(s, c)};
}

Run kmeans_once(const std::vector<PolarFlow>& pts, int k, double w, int iterations, cv::RNG& rng) {
    const int n = static_cast<int>(pts.size());
    Run run;
    // k-means++ seeding with a fixed-seed generator: deterministic, robust to single outliers.
    run.centres.push_back(pts[rng.uniform(0, n)]);
    std::vector<double> d2(n, std::numeric_limits<double>::infinity());
    while (static_cast<int>(run.centres.size()) < k) {
        double total = 0;
        for (int i = 0; i < n; ++i) {
            d2[i] = std::min(d2[i], polar_distance2(pts[i], run.centres.back(), w));
            total += d2[i];
        }
        if (total <= 0) {
            run.centres.push_back(pts[rng.uniform(0, n)]);
            continue;
        }
        double pick = rng.uniform(0.0, total);
        int chosen = n - 1;
        for (int i = 0; i < n; ++i) {
            pick -= d2[i];
            if (pick <= 0) {
                chosen = i;
                break;
            }
        }
        run.centres.push_back(pts[chosen]);
    }
    run.labels.assign(n, 0);
    for (int it = 0; it < iterations; ++it) {
        bool changed = false;
        for (int i = 0; i < n; ++i) {
            int best = 0;
            double best_d = std::numeric_limits<double>::infinity();
            for (int c = 0; c < k; ++c) {
                const double d = polar_distance2(pts[i], run.centres[c], w);
                if (d < best_d) {
                    best_d = d;
                    best = c;
                }
            }
            if (run.labels[i] != best || it == 0) changed = changed || run.labels[i] != best;
            run.labels[i] = best;
        }
        for (int c = 0; c < k; ++c) {
            if (std::find(run.labels.begin(), run.labels.end(), c) != run.labels.end())
                run.centres[c] = polar_mean(pts, run.labels, c);
        }
        if (!changed && it > 0) break;
    }
    run.inertia = 0;
    for (int i = 0; i < n; ++i) run.inertia += polar_distance2(pts[i], run.centres[run.labels[i]], w);
    return run;
}

}  // namespace

FlowClusters cluster_flow(const std::vector<cv::Point2f>& displacements, const TrackerParams& params) {
    FlowClusters out;
    const int k = std::max(2, params.clusters);
    const int n = static_cast<int>(displacements.size());
    if (n < 2 * std::max(1, params.min_cluster_features) || n < k) return out;

    std::vector<PolarFlow> pts(n);
    for (int i = 0; i < n; ++i) pts[i] = to_polar(displacements[i]);
    const double w = params.angle_weight;

    cv::RNG rng(0x5eed1234ULL);
    Run best;
    for (int attempt = 0; attempt < 3; ++attempt) {
        Run run = kmeans_once(pts, k, w, params.kmeans_iterations, rng);
        if (run.inertia < best.inertia) best = std::move(run);
    }
    out.labels = std::move(best.labels);
    out.centres = std::move(best.centres);
    out.spread.assign(k, 0.0);
    out.counts.assign(k, 0);
    for (int i = 0; i < n; ++i) {
        const int c = out.labels[i];
        out.spread[c] += polar_distance2(pts[i], out.centres[c], w);
        out.counts[c] += 1;
    }
    for (int c = 0; c < k; ++c) out.spread[c] = out.counts[c] ? std::sqrt(out.spread[c] / out.counts[c]) : 0;

    const double merge2 = params.merge_distance * params.merge_distance;
    if (k == 2) {
        // Paper eq. 12 and step 7: the wider cluster is the object, unless the two are one motion.
        const int object = out.spread[1] > out.spread[0] ? 1 : 0;
        out.background = 1 - object;
        const bool apart = polar_distance2(out.centres[0], out.centres[1], w) >= merge2;
        if (apart && out.counts[object] >= params.min_cluster_features) out.object_clusters.push_back(object);
    } else {
        int bg = -1;
        for (int c = 0; c < k; ++c) {
            if (out.counts[c] == 0) continue;
            if (bg < 0 || out.spread[c] < out.spread[bg]) bg = c;
        }
        out.background = bg;
        for (int c = 0; c < k; ++c) {
            if (c == bg || out.counts[c] < params.min_cluster_features) continue;
            if (polar_distance2(out.centres[c], out.centres[bg], w) >= merge2)
                out.object_clusters.push_back(c);
        }
    }
    out.moving_object = !out.object_clusters.empty();
    return out;
}

}  // namespace ers::tracking
