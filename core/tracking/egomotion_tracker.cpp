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
                                double threshold, BackgroundModel model, int robust) {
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
        const int method = robust == 1   ? cv::RHO
                           : robust == 2 ? cv::LMEDS
                           : robust == 3 ? cv::USAC_FAST
                                         : cv::RANSAC;
        cv::Mat h = cv::findHomography(from, to, method, threshold, inliers, 500, 0.995);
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

cv::Vec3d structure_tensor(const cv::Mat& grey, const cv::Point2f& at, int radius) {
    const int cx = cvRound(at.x), cy = cvRound(at.y);
    const int x0 = std::max(1, cx - radius), x1 = std::min(grey.cols - 2, cx + radius);
    const int y0 = std::max(1, cy - radius), y1 = std::min(grey.rows - 2, cy + radius);
    double gxx = 0, gxy = 0, gyy = 0;
    for (int y = y0; y <= y1; ++y) {
        const uchar* up = grey.ptr<uchar>(y - 1);
        const uchar* row = grey.ptr<uchar>(y);
        const uchar* down = grey.ptr<uchar>(y + 1);
        for (int x = x0; x <= x1; ++x) {
            const double ix = row[x + 1] - row[x - 1], iy = down[x] - up[x];
            gxx += ix * ix, gxy += ix * iy, gyy += iy * iy;
        }
    }
    return {gxx, gxy, gyy};
}

float visible_residual(const cv::Vec3d& g, const cv::Point2f& r, double* isotropy) {
    const double half = 0.5 * (g[0] + g[2]);
    const double root = std::sqrt(0.25 * (g[0] - g[2]) * (g[0] - g[2]) + g[1] * g[1]);
    const double lmax = half + root;
    if (isotropy) *isotropy = lmax > 0 ? (half - root) / lmax : 0.0;
    if (lmax <= 0) return 0.0f;
    const double q = (g[0] * r.x * r.x + 2 * g[1] * r.x * r.y + g[2] * r.y * r.y) / lmax;
    return static_cast<float>(std::sqrt(std::max(0.0, q)));
}

namespace {
TrackerParams klt_params(TrackerParams p) {
    p.lk_min_eigen = p.egomotion_min_eigen;
    return p;
}
}  // namespace

EgoMotionTracker::EgoMotionTracker(const TrackerParams& params)
    : params_(params), klt_(klt_params(params)), objects_(params) {}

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
        // The background is fitted without the corners that were movers in the previous frame (a corner's
        // id lives as long as it is tracked), so a mover that grows to cover much of the view (a near cart,
        // a person walking up) does not become the "background" once it has more corners than the floor.
        std::vector<cv::Point2f> bg_from, bg_to;
        if (params_.background_excludes_movers && !streak_.empty()) {
            for (int i = 0; i < n; ++i)
                if (!streak_.count(vectors[i].track_id)) bg_from.push_back(from[i]), bg_to.push_back(to[i]);
        }
        const bool excluded = static_cast<int>(bg_from.size()) >= std::max(8, n * 3 / 10);
        background_ =
            fit_background(excluded ? bg_from : from, excluded ? bg_to : to, params_.ransac_threshold_px,
                           static_cast<BackgroundModel>(params_.background_model), params_.background_solver);
        if (background_.valid) {
            // Movers: tracks that the background's motion does not explain, by more than the larger of
            // residual_min_px and residual_noise_factor times the median residual (the frame's own noise),
            // for mover_streak frames in a row (a corner's id lives as long as it is tracked).
            std::vector<float> residual(n);
            std::vector<uchar> edge_like(n, 0);
            for (int i = 0; i < n; ++i) {
                const cv::Point2f r = to[i] - apply(background_.model, from[i]);
                if (params_.residual_structure_radius > 0) {
                    double isotropy = 1.0;
                    residual[i] = visible_residual(
                        structure_tensor(grey, to[i], params_.residual_structure_radius), r, &isotropy);
                    edge_like[i] = isotropy < params_.mover_min_isotropy;
                } else {
                    residual[i] = static_cast<float>(cv::norm(r));
                }
            }
            std::vector<float> sorted = residual;
            std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.end());
            const double threshold =
                std::max(params_.residual_min_px, params_.residual_noise_factor * (n ? sorted[n / 2] : 0.0f));
            std::unordered_map<int, int> streaks;
            std::vector<int> movers;
            for (int i = 0; i < n; ++i) {
                if (residual[i] <= threshold || edge_like[i]) continue;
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
