#include "fusion/stair_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "fusion/camera_distance.hpp"

namespace ers::fusion {

namespace {

/// A fast projector of heading-frame points (x forward, z up, on the ROI's central column) to image rows.
struct RowProjector {
    Eigen::Matrix3d Rt;
    Eigen::Vector3d c;
    double fy, cy, fx, cx;
    double lateral;  // heading-frame y of the ROI's central column at the first riser
    double row(double x, double z) const {
        const Eigen::Vector3d p = Rt * (Eigen::Vector3d(x, lateral, z) - c);
        if (p.z() <= 1e-6) return NAN;
        return fy * p.y() / p.z() + cy;
    }
};

/// Signed vertical-gradient profile sampled every `step` rows along lines of slope `tilt` (rows per column)
/// through the central column uc, over columns [x0, x1).
struct Profile {
    double y0 = 0, step = 0.25;
    std::vector<double> value;
    double at(double y) const {
        const double f = (y - y0) / step;
        if (!(f >= 0) || f >= value.size() - 1.0) return 0.0;
        const auto i = static_cast<std::size_t>(f);
        const double a = f - i;
        return (1 - a) * value[i] + a * value[i + 1];
    }
};

Profile tilted_profile(const cv::Mat& gy, double uc, double tilt, int x0, int x1, double y0, double y1,
                       double step) {
    Profile p;
    p.y0 = y0;
    p.step = step;
    const int n = std::max(0, static_cast<int>((y1 - y0) / step) + 1);
    p.value.assign(static_cast<std::size_t>(n), 0.0);
    x0 = std::clamp(x0, 0, gy.cols - 1);
    x1 = std::clamp(x1, 0, gy.cols - 1);
    if (x1 <= x0) return p;
    for (int i = 0; i < n; ++i) {
        const double y = y0 + i * step;
        double sum = 0;
        int count = 0;
        for (int x = x0; x < x1; ++x) {
            const double yy = y + (x + 0.5 - uc) * tilt - 0.5;  // pixel centres at +0.5
            const int yi = static_cast<int>(std::floor(yy));
            if (yi < 0 || yi + 1 >= gy.rows) continue;
            const double a = yy - yi;
            sum += (1 - a) * gy.at<float>(yi, x) + a * gy.at<float>(yi + 1, x);
            ++count;
        }
        p.value[static_cast<std::size_t>(i)] = count ? sum / count : 0.0;
    }
    return p;
}

struct Fit {
    double score = -1, riser = 0, tread = 0, distance = 0;
    int edges = 0;
};

}  // namespace

StairEstimate estimate_stairs(const cv::Mat& frame, const cv::Rect& roi_in, const CameraIntrinsics& K,
                              const CameraPose& pose, double distance_m, const StairGeometryParams& P) {
    StairEstimate out;
    if (frame.empty() || !std::isfinite(distance_m) || distance_m <= 0.05) return out;
    cv::Mat grey = frame;
    if (frame.channels() == 3) cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
    const cv::Rect image(0, 0, grey.cols, grey.rows);
    const cv::Rect roi = roi_in & image;
    if (roi.width < 8 || roi.height < 8) return out;
    // Look a little beyond the ROI: the cascade's box is loose.
    const int pad_y = std::max(4, roi.height / 6);
    const cv::Rect area = cv::Rect(roi.x, roi.y - pad_y, roi.width, roi.height + 2 * pad_y) & image;

    cv::Mat blurred, gy;
    cv::GaussianBlur(grey(area), blurred, cv::Size(5, 5), 1.0);
    // Step edges as near-horizontal line segments (Canny + probabilistic Hough): their median tilt is the
    // image's roll at the stairs, and their rows the evidence the model is scored against.
    cv::Mat edges;
    cv::Canny(blurred, edges, P.canny_low, P.canny_high);
    std::vector<cv::Vec4i> lines;
    const double min_len = std::max(6.0, P.min_segment_fraction * roi.width);
    cv::HoughLinesP(edges, lines, 1, CV_PI / 180, P.hough_threshold, min_len, 3);
    std::vector<double> tilts;
    const double max_tan = std::tan(P.max_line_angle_deg * M_PI / 180.0);
    for (const auto& l : lines) {
        const double dx = l[2] - l[0], dy = l[3] - l[1];
        if (std::abs(dx) < 1 || std::abs(dy / dx) > max_tan) continue;
        tilts.push_back(dy / dx);
        out.segments.emplace_back(l[0] + area.x, l[1] + area.y, l[2] + area.x, l[3] + area.y);
    }
    double tilt = 0;
    if (!tilts.empty()) {
        std::nth_element(tilts.begin(), tilts.begin() + tilts.size() / 2, tilts.end());
        tilt = tilts[tilts.size() / 2];
    } else {
        tilt = std::tan(-pose.roll);
    }
    cv::Mat full_blur;
    cv::GaussianBlur(grey, full_blur, cv::Size(3, 3), 0.8);
    cv::Sobel(full_blur, gy, CV_32F, 0, 1, 3, 1.0 / 8.0);
    const double uc = roi.x + roi.width / 2.0;
    const int margin = roi.width / 6;
    const Profile profile = tilted_profile(gy, uc, tilt, roi.x + margin, roi.x + roi.width - margin, area.y,
                                           area.y + area.height, 0.25);
    // Profile noise level, to tell supported edges from empty rows.
    double mean_abs = 0;
    for (double v : profile.value) mean_abs += std::abs(v);
    mean_abs /= std::max<std::size_t>(1, profile.value.size());
    if (mean_abs <= 1e-6) return out;

    RowProjector proj{pose.world_from_camera().transpose(), pose.position, K.fy, K.cy, K.fx, K.cx, 0.0};
    if (auto p = point_on_horizontal_plane(K, pose, uc, roi.y + roi.height, 0.0)) proj.lateral = p->y();
    const double top = area.y, bottom = area.y + area.height;

    // Score: the edges of a flight alternate in sign (riser foot, nosing, riser foot, ...), so the signed
    // sum of the profile at the predicted rows, with alternating weights, rewards the true flight only.
    // Score: the edges of a flight alternate in sign (riser foot, nosing, riser foot, ...), so the signed
    // sum of the profile at the predicted rows, with alternating weights, rewards the true flight only. The
    // sum over the first k steps, normalised by sqrt(edges), is maximised over k (the visible steps).
    auto score = [&](double d, double r, double t, int* n_steps) {
        double sum = 0, best_score = -1;
        int n = 0;
        for (int k = 0; k < P.max_steps; ++k) {
            const double x = d + k * t;
            const double foot = proj.row(x, k * r);
            const double nose = proj.row(x, (k + 1) * r);
            if (!std::isfinite(foot) || !std::isfinite(nose) || nose < top) break;
            if (foot <= bottom) {
                sum += profile.at(foot);
                ++n;
            }
            sum -= profile.at(nose);
            ++n;
            if (k >= 1) {
                const double s = std::abs(sum) / std::sqrt(static_cast<double>(n));
                if (s > best_score) {
                    best_score = s;
                    if (n_steps) *n_steps = k + 1;
                }
            }
        }
        return best_score;
    };

    Fit best;
    const double coarse = std::max(P.grid_step_m, 0.005);
    for (double dd = -P.distance_search_m; dd <= P.distance_search_m + 1e-9; dd += 0.01) {
        const double d = distance_m + dd;
        if (d <= 0.05) continue;
        for (double r = P.min_riser_m; r <= P.max_riser_m + 1e-9; r += coarse)
            for (double t = P.min_tread_m; t <= P.max_tread_m + 1e-9; t += coarse) {
                int n = 0;
                const double s = score(d, r, t, &n);
                if (s > best.score) best = {s, r, t, d, n};
            }
    }
    if (best.score <= 0) return out;
    // Fine search around the coarse optimum.
    const Fit c = best;
    const double fine = P.grid_step_m / 2.0;
    for (double d = c.distance - 0.005; d <= c.distance + 0.005 + 1e-9; d += 0.0025)
        for (double r = c.riser - coarse; r <= c.riser + coarse + 1e-9; r += fine)
            for (double t = c.tread - coarse; t <= c.tread + coarse + 1e-9; t += fine) {
                if (r < P.min_riser_m || t < P.min_tread_m) continue;
                int n = 0;
                const double s = score(d, r, t, &n);
                if (s > best.score) best = {s, r, t, d, n};
            }
    if (best.score < 2.0 * mean_abs) return out;  // nothing like a flight of steps in the profile
    const int steps = best.edges;
    for (int k = 0; k < steps; ++k) {
        const double x = best.distance + k * best.tread;
        out.edge_rows.push_back(proj.row(x, k * best.riser));
        out.edge_rows.push_back(proj.row(x, (k + 1) * best.riser));
    }
    out.ok = steps > 0;
    out.riser_m = best.riser;
    out.tread_m = best.tread;
    out.steps = steps;
    out.distance_m = best.distance;
    out.score = best.score / mean_abs;
    (void)pad_y;
    if (auto l = point_on_vertical_plane(K, pose, roi.x, roi.y + roi.height, best.distance))
        if (auto rgt = point_on_vertical_plane(K, pose, roi.x + roi.width, roi.y + roi.height, best.distance))
            out.width_m = std::abs(l->y() - rgt->y());
    return out;
}

}  // namespace ers::fusion
