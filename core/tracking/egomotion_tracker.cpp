#include "tracking/egomotion_tracker.hpp"

#include <algorithm>
#include <chrono>
#include <numeric>
#include <opencv2/calib3d.hpp>
#include <unordered_map>

#include "tracking/paper_tracker.hpp"

namespace ers::tracking {

cv::Point2f apply(const cv::Matx33d& m, const cv::Point2f& p) {
    const double x = m(0, 0) * p.x + m(0, 1) * p.y + m(0, 2);
    const double y = m(1, 0) * p.x + m(1, 1) * p.y + m(1, 2);
    const double w = m(2, 0) * p.x + m(2, 1) * p.y + m(2, 2);
    if (std::abs(w) < 1e-12) return p;
    return {static_cast<float>(x / w), static_cast<float>(y / w)};
}

BackgroundMotion fit_background(const std::vector<cv::Point2f>& from, const std::vector<cv::Point2f>& to,
                                double threshold, BackgroundModel model) {
    BackgroundMotion bg;
    if (from.size() < 3 || from.size() != to.size()) return bg;
    std::vector<uchar> inliers;
    if (model == BackgroundModel::Similarity) {
        cv::Mat a = cv::estimateAffinePartial2D(from, to, inliers, cv::RANSAC, threshold, 500, 0.995);
        if (a.empty()) return bg;
        a.convertTo(a, CV_64F);
        const cv::Matx23d m(a.ptr<double>());
        bg.model = cv::Matx33d(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), 0, 0, 1);
        bg.valid = true;
        bg.inliers = cv::countNonZero(inliers);
        return bg;
    }
    if (model == BackgroundModel::Homography && from.size() >= 8) {
        cv::Mat h = cv::findHomography(from, to, cv::RANSAC, threshold, inliers, 500, 0.995);
        if (!h.empty()) {
            h.convertTo(h, CV_64F);
            const cv::Matx33d m(h.ptr<double>());
            // Reject a degenerate fit (folding or wild perspective between consecutive frames).
            const double det = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
            if (det > 0.5 && det < 2.0 && std::abs(m(2, 0)) < 0.01 && std::abs(m(2, 1)) < 0.01) {
                bg.model = m;
                bg.valid = bg.homography = true;
                bg.inliers = cv::countNonZero(inliers);
                return bg;
            }
        }
    }
    inliers.clear();
    cv::Mat a = cv::estimateAffine2D(from, to, inliers, cv::RANSAC, threshold, 500, 0.995);
    if (a.empty()) return bg;
    a.convertTo(a, CV_64F);
    const cv::Matx23d m(a.ptr<double>());
    bg.model = cv::Matx33d(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), 0, 0, 1);
    bg.valid = true;
    bg.inliers = cv::countNonZero(inliers);
    return bg;
}

namespace {

int find_root(std::vector<int>& parent, int i) {
    while (parent[i] != i) {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    return i;
}

}  // namespace

EgoMotionTracker::EgoMotionTracker(const TrackerParams& params)
    : params_(params), klt_(params), objects_(params) {}

void EgoMotionTracker::reset() {
    klt_.reset();
    objects_.reset();
    background_ = {};
    streak_.clear();
    frame_ = 0;
}

TrackResult EgoMotionTracker::process(const cv::Mat& frame) {
    const auto t0 = std::chrono::steady_clock::now();
    TrackResult result;
    result.frame = frame_++;
    cv::Mat grey = to_grey(frame);
    std::vector<ObjectDetection> detections;
    std::vector<std::vector<int>> members;  // flow indices per detection
    if (grey.empty()) {
        klt_.reset();
        streak_.clear();
    } else {
        auto vectors = klt_.track(grey, params_.reuse_features);
        const int n = static_cast<int>(vectors.size());
        result.flow.reserve(n);
        std::vector<cv::Point2f> from(n), to(n);
        for (int i = 0; i < n; ++i) {
            from[i] = vectors[i].from;
            to[i] = vectors[i].to;
            result.flow.push_back({from[i], to[i], -1, false});
        }
        background_ = fit_background(from, to, params_.ransac_threshold_px,
                                     static_cast<BackgroundModel>(params_.background_model));
        if (background_.valid) {
            // Movers: tracks that the background's motion does not explain, by more than the larger of
            // residual_min_px and residual_noise_factor times the median residual (the frame's own noise),
            // for mover_streak frames in a row (a corner's id lives as long as it is tracked).
            std::vector<float> residual(n);
            for (int i = 0; i < n; ++i)
                residual[i] = static_cast<float>(cv::norm(to[i] - apply(background_.model, from[i])));
            std::vector<float> sorted = residual;
            std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.end());
            const double threshold =
                std::max(params_.residual_min_px, params_.residual_noise_factor * (n ? sorted[n / 2] : 0.0f));
            std::unordered_map<int, int> streaks;
            std::vector<int> movers;
            for (int i = 0; i < n; ++i) {
                if (residual[i] <= threshold) continue;
                auto it = streak_.find(vectors[i].track_id);
                const int streak = (it == streak_.end() ? 0 : it->second) + 1;
                streaks[vectors[i].track_id] = streak;
                if (streak >= params_.mover_streak || !params_.reuse_features) movers.push_back(i);
            }
            streak_ = std::move(streaks);
            // Single-linkage grouping of the movers' current positions.
            const int m = static_cast<int>(movers.size());
            std::vector<int> parent(m);
            std::iota(parent.begin(), parent.end(), 0);
            const float radius2 = static_cast<float>(params_.group_radius_px * params_.group_radius_px);
            for (int a = 0; a < m; ++a)
                for (int b = a + 1; b < m; ++b) {
                    const cv::Point2f d = to[movers[a]] - to[movers[b]];
                    if (d.dot(d) <= radius2) parent[find_root(parent, a)] = find_root(parent, b);
                }
            std::vector<int> group_of(m, -1);
            for (int a = 0; a < m; ++a) {
                const int root = find_root(parent, a);
                if (group_of[root] < 0) {
                    group_of[root] = static_cast<int>(members.size());
                    members.emplace_back();
                }
                members[group_of[root]].push_back(movers[a]);
            }
            std::vector<std::vector<int>> kept;
            for (auto& g : members) {
                if (static_cast<int>(g.size()) < params_.min_object_features) continue;
                std::vector<cv::Point2f> pts;
                for (int i : g) pts.push_back(to[i]);
                TrackedObject o = object_from_points(pts, 0);
                detections.push_back({o.centre, o.bbox, o.features});
                kept.push_back(std::move(g));
            }
            members = std::move(kept);
        }
    }
    std::vector<int> det_to_obj;
    result.objects = objects_.update(detections, &det_to_obj);
    for (std::size_t j = 0; j < members.size(); ++j) {
        for (int i : members[j]) {
            result.flow[i].cluster = det_to_obj[j];
            result.flow[i].object = det_to_obj[j] >= 0;
        }
    }
    result.moving_object = !result.objects.empty();
    result.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return result;
}

}  // namespace ers::tracking
