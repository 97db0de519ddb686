#include "tracking/egomotion_tracker.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <numeric>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <unordered_map>
#include <unordered_set>

#include "tracking/paper_tracker.hpp"

namespace ers::tracking {

cv::Point2f apply(const cv::Matx33d& m, const cv::Point2f& p) {
    const double x = m(0, 0) * p.x + m(0, 1) * p.y + m(0, 2);
    const double y = m(1, 0) * p.x + m(1, 1) * p.y + m(1, 2);
    const double w = m(2, 0) * p.x + m(2, 1) * p.y + m(2, 2);
    if (std::abs(w) < 1e-12) return p;
    return {static_cast<float>(x / w), static_cast<float>(y / w)};
}

namespace {

bool plausible(const cv::Matx33d& m) {
    const double det = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
    return det > 0.5 && det < 2.0 && std::abs(m(2, 0)) < 0.01 && std::abs(m(2, 1)) < 0.01;
}

int select_inliers(const std::vector<cv::Point2f>& from, const std::vector<cv::Point2f>& to,
                   const cv::Matx33d& m, double threshold, std::vector<uchar>& inliers) {
    const double t2 = threshold * threshold;
    int count = 0;
    inliers.resize(from.size());
    for (std::size_t i = 0; i < from.size(); ++i) {
        const cv::Point2f d = to[i] - apply(m, from[i]);
        inliers[i] = d.dot(d) <= t2;
        count += inliers[i];
    }
    return count;
}

}  // namespace

BackgroundMotion fit_homography_guided(const std::vector<cv::Point2f>& from,
                                       const std::vector<cv::Point2f>& to, double threshold,
                                       const BackgroundMotion* prior) {
    BackgroundMotion bg;
    const int n = static_cast<int>(from.size());
    if (n < 8 || to.size() != from.size()) return bg;
    // Guesses: the median flow as a translation, and the previous frame's model (the head's motion is
    // smooth).
    std::vector<float> dx(n), dy(n);
    for (int i = 0; i < n; ++i) dx[i] = to[i].x - from[i].x, dy[i] = to[i].y - from[i].y;
    std::nth_element(dx.begin(), dx.begin() + n / 2, dx.end());
    std::nth_element(dy.begin(), dy.begin() + n / 2, dy.end());
    std::vector<cv::Matx33d> guesses{cv::Matx33d(1, 0, dx[n / 2], 0, 1, dy[n / 2], 0, 0, 1)};
    if (prior && prior->valid) guesses.push_back(prior->model);
    const double wide = 3.0 * threshold;
    std::vector<uchar> inliers, best_inliers;
    int best = -1;
    cv::Matx33d model;
    for (const auto& g : guesses) {
        const int c = select_inliers(from, to, g, wide, inliers);
        if (c > best) best = c, best_inliers = inliers, model = g;
    }
    // Least-squares refits on the inliers with a shrinking threshold: 3t, 2t, t, t.
    const double thresholds[] = {2.0 * threshold, threshold, threshold};
    for (double t : thresholds) {
        std::vector<cv::Point2f> in_from, in_to;
        for (int i = 0; i < n; ++i)
            if (best_inliers[i]) in_from.push_back(from[i]), in_to.push_back(to[i]);
        if (in_from.size() < 8) return bg;
        cv::Mat h = cv::findHomography(in_from, in_to, 0);
        if (h.empty()) return bg;
        h.convertTo(h, CV_64F);
        model = cv::Matx33d(h.ptr<double>());
        if (!plausible(model)) return bg;
        best = select_inliers(from, to, model, t, best_inliers);
    }
    // A consistent majority: else the guesses were wrong (a jolt) and a blind search must decide.
    if (best < std::max(8, n / 2)) return bg;
    bg.model = model;
    bg.valid = bg.homography = true;
    bg.inliers = best;
    return bg;
}

namespace {

/// Rows of the linear rotation + expansion flow model at normalised point (a, b): flow / f =
/// [a b, -(1 + a^2), b, a] . w (x), [1 + b^2, -a b, -a, b] . w (y), w = (wx, wy, wz, sigma).
void rotation_rows(double a, double b, double* rx, double* ry) {
    rx[0] = a * b, rx[1] = -(1 + a * a), rx[2] = b, rx[3] = a;
    ry[0] = 1 + b * b, ry[1] = -a * b, ry[2] = -a, ry[3] = b;
}

/// Least-squares w from the selected vectors (normalised coordinates); false when singular.
bool solve_rotation(const std::vector<cv::Point2d>& a, const std::vector<cv::Point2d>& d,
                    const std::vector<int>& use, cv::Vec4d& w) {
    cv::Matx44d ata = cv::Matx44d::zeros();
    cv::Vec4d atb(0, 0, 0, 0);
    double rx[4], ry[4];
    for (int i : use) {
        rotation_rows(a[i].x, a[i].y, rx, ry);
        for (int r = 0; r < 4; ++r) {
            for (int c = 0; c < 4; ++c) ata(r, c) += rx[r] * rx[c] + ry[r] * ry[c];
            atb[r] += rx[r] * d[i].x + ry[r] * d[i].y;
        }
    }
    return cholesky_solve(ata, atb, w);
}

/// True when rotation coefficients `w` (the first four of a model) move no point of a 3x3 grid over the
/// image (half-extents ga, gb, normalised) more than prior.max_change_px from the prior's model.
bool near_rotation_prior(const double* w, const RotationPrior* prior, double ga, double gb, double f) {
    if (!prior) return true;
    const double limit2 = (prior->max_change_px / f) * (prior->max_change_px / f);
    double rx[4], ry[4];
    for (int gy = -1; gy <= 1; ++gy)
        for (int gx = -1; gx <= 1; ++gx) {
            rotation_rows(gx * ga, gy * gb, rx, ry);
            double ex = 0, ey = 0;
            for (int k = 0; k < 4; ++k)
                ex += rx[k] * (w[k] - prior->w[k]), ey += ry[k] * (w[k] - prior->w[k]);
            if (ex * ex + ey * ey > limit2) return false;
        }
    return true;
}

cv::Matx33d rotation_homography(const cv::Vec4d& w, double f, double cx, double cy) {
    // H = K (I + [w]x + sigma diag(1, 1, 0)) K^-1, to first order the flow model above.
    const cv::Matx33d k(f, 0, cx, 0, f, cy, 0, 0, 1), k_inv(1 / f, 0, -cx / f, 0, 1 / f, -cy / f, 0, 0, 1);
    const cv::Matx33d m(1 + w[3], w[2], -w[1], -w[2], 1 + w[3], w[0], w[1], -w[0], 1);
    return k * m * k_inv;
}

}  // namespace

BackgroundMotion fit_rotation(const std::vector<cv::Point2f>& from, const std::vector<cv::Point2f>& to,
                              double threshold, cv::Size image, double hfov_deg,
                              const std::vector<float>* weights, const RotationPrior* prior) {
    BackgroundMotion bg;
    const int n = static_cast<int>(from.size());
    if (n < 3 || to.size() != from.size() || image.width <= 0) return bg;
    const double f = 0.5 * image.width / std::tan(0.5 * hfov_deg * CV_PI / 180.0);
    const double cx = 0.5 * (image.width - 1), cy = 0.5 * (image.height - 1);
    std::vector<cv::Point2d> a(n), d(n);
    for (int i = 0; i < n; ++i) {
        a[i] = {(from[i].x - cx) / f, (from[i].y - cy) / f};
        d[i] = {(to[i].x - from[i].x) / f, (to[i].y - from[i].y) / f};
    }
    const double t2 = (threshold / f) * (threshold / f);
    const bool weighted = weights && static_cast<int>(weights->size()) == n;
    double total = n;
    if (weighted) total = std::accumulate(weights->begin(), weights->end(), 0.0);
    // Track i is explained by the model w within the threshold.
    auto inlier = [&](int i, const cv::Vec4d& w) {
        double rx[4], ry[4];
        rotation_rows(a[i].x, a[i].y, rx, ry);
        double ex = d[i].x, ey = d[i].y;
        for (int k = 0; k < 4; ++k) ex -= rx[k] * w[k], ey -= ry[k] * w[k];
        return ex * ex + ey * ey <= t2;
    };
    auto support = [&](const cv::Vec4d& w) {
        double c = 0;
        for (int i = 0; i < n; ++i)
            if (inlier(i, w)) c += weighted ? (*weights)[i] : 1.0;
        return c;
    };
    auto count = [&](const cv::Vec4d& w, std::vector<int>* in) {
        int c = 0;
        for (int i = 0; i < n; ++i) {
            if (inlier(i, w)) {
                ++c;
                if (in) in->push_back(i);
            }
        }
        return c;
    };
    // RANSAC over 2-vector samples (4 equations, 4 unknowns), deterministic sampling.
    cv::RNG rng(0x5eed);
    // The prior's test: the flow difference to the prior's model on a 3x3 grid, in pixels.
    const double ga = 0.5 * image.width / f, gb = 0.5 * image.height / f;
    auto near_prior = [&](const cv::Vec4d& w) { return near_rotation_prior(w.val, prior, ga, gb, f); };
    double best = -1, best_near = -1;
    cv::Vec4d best_w, best_near_w;
    const int iterations = std::min(200, n * (n - 1) / 2);
    for (int it = 0; it < iterations; ++it) {
        const int i = rng.uniform(0, n);
        int j = rng.uniform(0, n - 1);
        if (j >= i) ++j;
        cv::Vec4d w;
        if (!solve_rotation(a, d, {i, j}, w)) continue;
        const double c = support(w);
        if (c > best) best = c, best_w = w;
        if (prior && c > best_near && near_prior(w)) best_near = c, best_near_w = w;
        if (best >= 0.9 * total && (!prior || best_near == best)) break;
    }
    if (prior && best_near >= std::max(3.0, prior->min_share * best)) best = best_near, best_w = best_near_w;
    if (best < 0 || count(best_w, nullptr) < 3) return bg;
    for (int pass = 0; pass < 2; ++pass) {
        std::vector<int> in;
        count(best_w, &in);
        cv::Vec4d w;
        if (in.size() < 3 || !solve_rotation(a, d, in, w)) break;
        best_w = w;
    }
    bg.model = rotation_homography(best_w, f, cx, cy);
    bg.rotation = best_w;
    bg.rotation_valid = true;
    bg.valid = true;
    bg.homography = true;
    bg.inliers = count(best_w, nullptr);
    return bg;
}

namespace {

/// 1 / depth of the floor seen along normalised ray (a, b), times the camera height: 0 above the horizon.
double floor_inverse_depth(const BackgroundMotion& bg, double b) {
    return std::max(0.0, b * bg.floor_cos + bg.floor_sin) / bg.floor_h;
}

/// Rows of the 7-parameter model (wx, wy, wz, sigma, tx, ty, tz) at normalised (a, b) with floor inverse
/// depth rho: the rotation rows plus rho (-tx + a tz, -ty + b tz).
void floor_rows(double a, double b, double rho, double* rx, double* ry) {
    rotation_rows(a, b, rx, ry);
    rx[4] = -rho, rx[5] = 0, rx[6] = rho * a;
    ry[4] = 0, ry[5] = -rho, ry[6] = rho * b;
}

}  // namespace

cv::Vec3d rotation_coefficients(const cv::Matx33d& R) {
    // rotation_homography's matrix is, to first order, R itself: R(1,2) = wx, R(2,0) = wy, R(0,1) = wz.
    return {0.5 * (R(1, 2) - R(2, 1)), 0.5 * (R(2, 0) - R(0, 2)), 0.5 * (R(0, 1) - R(1, 0))};
}

cv::Point2f predict(const BackgroundMotion& bg, const cv::Point2f& p) {
    const cv::Point2f q = apply(bg.model, p);
    if (!bg.floor) return q;
    const double a = (p.x - bg.cx) / bg.focal, b = (p.y - bg.cy) / bg.focal;
    const double rho = floor_inverse_depth(bg, b);
    if (rho <= 0) return q;
    const cv::Vec3d& t = bg.translation;
    return {q.x + static_cast<float>(bg.focal * rho * (-t[0] + a * t[2])),
            q.y + static_cast<float>(bg.focal * rho * (-t[1] + b * t[2]))};
}

BackgroundMotion fit_rotation_floor(const std::vector<cv::Point2f>& from, const std::vector<cv::Point2f>& to,
                                    double threshold, cv::Size image, double hfov_deg,
                                    const FloorGeometry& floor, const RotationPrior* prior) {
    BackgroundMotion bg;
    const int n = static_cast<int>(from.size());
    if (n < 4 || to.size() != from.size() || image.width <= 0) return bg;
    const double f = 0.5 * image.width / std::tan(0.5 * hfov_deg * CV_PI / 180.0);
    bg.focal = f;
    bg.cx = 0.5 * (image.width - 1), bg.cy = 0.5 * (image.height - 1);
    bg.floor_sin = std::sin(floor.pitch_deg * CV_PI / 180.0);
    bg.floor_cos = std::cos(floor.pitch_deg * CV_PI / 180.0);
    bg.floor_h = std::max(0.05, floor.height_m);
    using Vec7 = cv::Vec<double, 7>;
    using Mat7 = cv::Matx<double, 7, 7>;
    std::vector<double> rx(7 * n), ry(7 * n), dx(n), dy(n);
    for (int i = 0; i < n; ++i) {
        const double a = (from[i].x - bg.cx) / f, b = (from[i].y - bg.cy) / f;
        floor_rows(a, b, floor_inverse_depth(bg, b), &rx[7 * i], &ry[7 * i]);
        dx[i] = (to[i].x - from[i].x) / f, dy[i] = (to[i].y - from[i].y) / f;
    }
    // Ridge on the translation: a few corners' worth of "no translation", so samples without floor corners
    // still solve (as the rotation model) and the translation stays small unless the floor shows it.
    const double ridge = 0.02;
    const cv::Vec3d prior_weight = floor.rotation_prior_weight;
    const bool with_prior = prior_weight[0] > 0 || prior_weight[1] > 0 || prior_weight[2] > 0;
    const int sample_size = with_prior ? std::clamp(floor.rotation_prior_sample, 1, 4) : 4;
    bool refitting =
        false;  // the refits on the inliers pull to the prior with rotation_prior_refit x its weight
    auto solve = [&](const std::vector<int>& use, Vec7& p) {
        Mat7 ata = Mat7::zeros();
        Vec7 atb = Vec7::all(0);
        for (int i : use) {
            const double* x = &rx[7 * i];
            const double* y = &ry[7 * i];
            for (int r = 0; r < 7; ++r) {
                for (int c = 0; c < 7; ++c) ata(r, c) += x[r] * x[c] + y[r] * y[c];
                atb[r] += x[r] * dx[i] + y[r] * dy[i];
            }
        }
        for (int k = 4; k < 7; ++k) ata(k, k) += ridge;
        const double scale = refitting ? floor.rotation_prior_refit : 1.0;
        if (with_prior) ata(3, 3) += scale * floor.rotation_prior_sigma_weight;
        for (int k = 0; k < 3; ++k)
            ata(k, k) += scale * prior_weight[k],
                atb[k] += scale * prior_weight[k] * floor.rotation_prior_w[k];
        return cholesky_solve(ata, atb, p);
    };
    const double t2 = (threshold / f) * (threshold / f);
    auto error2 = [&](const Vec7& p, int i) {
        double ex = dx[i], ey = dy[i];
        for (int k = 0; k < 7; ++k) ex -= rx[7 * i + k] * p[k], ey -= ry[7 * i + k] * p[k];
        return ex * ex + ey * ey;
    };
    // error2 for every vector at once, from the rows stored by coefficient (the same operations in the
    // same order per vector, so the same values; the loop over the vectors vectorises).
    std::vector<double> soa(14 * static_cast<std::size_t>(n)), e2(n);
    for (int i = 0; i < n; ++i)
        for (int k = 0; k < 7; ++k) soa[k * n + i] = rx[7 * i + k], soa[(7 + k) * n + i] = ry[7 * i + k];
    auto errors2 = [&](const Vec7& p) {
        const double* X = soa.data();
        const double* Y = X + 7 * static_cast<std::size_t>(n);
        const double p0 = p[0], p1 = p[1], p2 = p[2], p3 = p[3], p4 = p[4], p5 = p[5], p6 = p[6];
        for (int i = 0; i < n; ++i) {
            double ex = dx[i], ey = dy[i];
            ex -= X[i] * p0, ey -= Y[i] * p0;
            ex -= X[n + i] * p1, ey -= Y[n + i] * p1;
            ex -= X[2 * n + i] * p2, ey -= Y[2 * n + i] * p2;
            ex -= X[3 * n + i] * p3, ey -= Y[3 * n + i] * p3;
            ex -= X[4 * n + i] * p4, ey -= Y[4 * n + i] * p4;
            ex -= X[5 * n + i] * p5, ey -= Y[5 * n + i] * p5;
            ex -= X[6 * n + i] * p6, ey -= Y[6 * n + i] * p6;
            e2[i] = ex * ex + ey * ey;
        }
    };
    auto count = [&](const Vec7& p, std::vector<int>* in) {
        int c = 0;
        errors2(p);
        for (int i = 0; i < n; ++i)
            if (e2[i] <= t2) {
                ++c;
                if (in) in->push_back(i);
            }
        return c;
    };
    const double ga = 0.5 * image.width / f, gb = 0.5 * image.height / f;
    auto near_prior = [&](const Vec7& p) { return near_rotation_prior(p.val, prior, ga, gb, f); };
    // The camera cannot move faster than it walks: a sample whose floor moves faster is a mover on it.
    auto plausible_translation = [&](const Vec7& p) {
        if (floor.max_lateral_m > 0 && std::abs(p[4]) > floor.max_lateral_m) return false;
        return p[4] * p[4] + p[5] * p[5] + p[6] * p[6] <= floor.max_translation_m * floor.max_translation_m;
    };
    // Support of a sample: its inlier count, or with floor.cell_px the number of grid cells holding an
    // inlier first (count second): the background spreads over the view, a near person covers a few
    // cells however many corners it has.
    std::vector<int> cell_of;
    int cells = 0;
    if (floor.cell_px > 0) {
        const int cols = (image.width + floor.cell_px - 1) / floor.cell_px;
        cells = cols * ((image.height + floor.cell_px - 1) / floor.cell_px);
        cell_of.resize(n);
        for (int i = 0; i < n; ++i) {
            const int cx = std::clamp(static_cast<int>(from[i].x) / floor.cell_px, 0, cols - 1);
            const int cy = std::clamp(static_cast<int>(from[i].y) / floor.cell_px, 0, cells / cols - 1);
            cell_of[i] = cy * cols + cx;
        }
    }
    std::vector<int> covered(cells);
    const int cap = std::max(1, floor.cell_cap);
    auto support = [&](const Vec7& p, int& c) {
        if (cells == 0) return c = count(p, nullptr);
        std::fill(covered.begin(), covered.end(), 0);
        c = 0;
        int k = 0;
        errors2(p);
        for (int i = 0; i < n; ++i)
            if (e2[i] <= t2) {
                ++c;
                k += covered[cell_of[i]]++ < cap;
            }
        return k * (n + 1) + c;
    };
    cv::RNG rng(0x5eed);
    int best = -1, best_near = -1, best_count = 0, best_near_count = 0, wild_count = 0;
    Vec7 best_p = Vec7::all(0), best_near_p, wild_p = Vec7::all(0);
    const int iterations = 200;
    for (int it = 0; it < iterations; ++it) {
        std::vector<int> sample;
        while (static_cast<int>(sample.size()) < std::min(sample_size, n)) {
            const int k = rng.uniform(0, n);
            if (std::find(sample.begin(), sample.end(), k) == sample.end()) sample.push_back(k);
        }
        Vec7 p;
        if (!solve(sample, p) || !plausible_translation(p)) continue;
        if (floor.max_yaw_px > 0 && !floor.yaw_sequential &&
            std::abs(-f * p[1] - floor.yaw_centre_px) > floor.max_yaw_px) {
            // Outside the yaw bound: kept only as the fallback when no sample within it explains 3.
            const int c = count(p, nullptr);
            if (c > wild_count) wild_count = c, wild_p = p;
            continue;
        }
        int cnt = 0;
        const int c = support(p, cnt);
        if (c > best) best = c, best_p = p, best_count = cnt;
        if (prior && c > best_near && near_prior(p)) best_near = c, best_near_p = p, best_near_count = cnt;
        if (best_count >= 0.9 * n && (!prior || best_near == best)) break;
    }
    if (prior && best_near_count >= std::max(3.0, prior->min_share * best_count))
        best_count = best_near_count, best_p = best_near_p;
    if (best_count < 3 && wild_count >= 3) best_count = wild_count, best_p = wild_p;
    bool prior_only = false;
    if (best_count < 3 && with_prior) {
        // Nothing in view moves like the prior's rotation allows (every corner on a mover or its
        // shadow): the background is the prior's rotation alone, so the movers still show.
        best_p = Vec7::all(0);
        for (int k = 0; k < 3; ++k) best_p[k] = floor.rotation_prior_w[k];
        best_count = 3, prior_only = true;
    }
    if (best_count < 3) return bg;
    refitting = true;
    for (int pass = 0; pass < 2 && !prior_only; ++pass) {
        std::vector<int> in;
        count(best_p, &in);
        Vec7 p;
        if (static_cast<int>(in.size()) < std::min(sample_size, 4) || !solve(in, p) ||
            !plausible_translation(p))
            break;
        if (floor.max_yaw_px > 0 && std::abs(-f * p[1] - floor.yaw_centre_px) > floor.max_yaw_px &&
            std::abs(-f * best_p[1] - floor.yaw_centre_px) <= floor.max_yaw_px)
            break;  // the refit left the yaw bound
        best_p = p;
    }
    const cv::Vec4d w(best_p[0], best_p[1], best_p[2], best_p[3]);
    bg.model = rotation_homography(w, f, bg.cx, bg.cy);
    bg.rotation = w;
    bg.rotation_valid = true;
    bg.translation = cv::Vec3d(best_p[4], best_p[5], best_p[6]);
    bg.floor = true;
    bg.valid = bg.homography = true;
    bg.inliers = count(best_p, nullptr);
    if (floor.max_yaw_px > 0 && floor.yaw_sequential &&
        std::abs(-f * best_p[1] - floor.yaw_centre_px) > floor.max_yaw_px) {
        // The largest consistent set moves the way no head turns (a crowd or a cart moving one way):
        // the background is the best set within the bound among the vectors that set leaves.
        std::vector<cv::Point2f> rest_from, rest_to;
        for (int i = 0; i < n; ++i)
            if (error2(best_p, i) > t2) rest_from.push_back(from[i]), rest_to.push_back(to[i]);
        FloorGeometry bounded = floor;
        bounded.yaw_sequential = false;
        BackgroundMotion second =
            fit_rotation_floor(rest_from, rest_to, threshold, image, hfov_deg, bounded, prior);
        if (second.valid && std::abs(-f * second.rotation[1] - floor.yaw_centre_px) <= floor.max_yaw_px &&
            second.inliers >= std::max(static_cast<double>(floor.yaw_min_inliers), floor.yaw_min_share * n)) {
            const double tt = threshold * threshold;
            int c = 0;
            for (int i = 0; i < n; ++i) {
                const cv::Point2f d = to[i] - predict(second, from[i]);
                c += d.dot(d) <= tt;
            }
            second.inliers = c;
            return second;
        }
    }
    return bg;
}

BackgroundMotion fit_background(const std::vector<cv::Point2f>& from, const std::vector<cv::Point2f>& to,
                                double threshold, BackgroundModel model, int robust, bool refit,
                                const BackgroundMotion* prior, cv::Size image, double hfov_deg,
                                const std::vector<float>* weights, const RotationPrior* rotation_prior) {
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
    if (model == BackgroundModel::Rotation)
        return fit_rotation(from, to, threshold, image, hfov_deg, weights, rotation_prior);
    if (model == BackgroundModel::Homography && from.size() >= 8 && robust == 4) {
        bg = fit_homography_guided(from, to, threshold, prior);
        if (bg.valid) return bg;
        robust = 0;  // no consistent majority near the guesses: RANSAC's blind search
    }
    if (model == BackgroundModel::Homography && from.size() >= 8) {
        const int method = robust == 1   ? cv::RHO
                           : robust == 2 ? cv::LMEDS
                           : robust == 3 ? cv::USAC_FAST
                                         : cv::RANSAC;
        cv::Mat h = cv::findHomography(from, to, method, threshold, inliers, 500, 0.995);
        if (!h.empty() && refit) {
            // Least-squares refit on the inliers, then once more on the inliers of the refit: the robust
            // solver's model comes from a minimal sample (RHO's especially varies from frame to frame),
            // the refit from every consistent track.
            h.convertTo(h, CV_64F);
            for (int pass = 0; pass < 2; ++pass) {
                std::vector<cv::Point2f> in_from, in_to;
                for (std::size_t i = 0; i < from.size(); ++i)
                    if (inliers[i]) in_from.push_back(from[i]), in_to.push_back(to[i]);
                if (in_from.size() < 8) break;
                cv::Mat ls = cv::findHomography(in_from, in_to, 0);
                if (ls.empty()) break;
                ls.convertTo(h, CV_64F);
                const cv::Matx33d m(h.ptr<double>());
                const double t2 = threshold * threshold;
                for (std::size_t i = 0; i < from.size(); ++i) {
                    const cv::Point2f d = to[i] - apply(m, from[i]);
                    inliers[i] = d.dot(d) <= t2;
                }
            }
        }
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

float achromatic_change(const cv::Mat& cur, const cv::Mat& prev, const cv::Matx33d& prev_to_cur,
                        const std::vector<cv::Point2f>& points, int radius, double gain_tolerance) {
    const cv::Matx33d back = prev_to_cur.inv();
    return achromatic_change(
        cur, prev, [&back](const cv::Point2f& q) { return apply(back, q); }, points, radius, gain_tolerance);
}

cv::Point2f predict_inverse(const BackgroundMotion& bg, const cv::Point2f& q) {
    cv::Point2f p = apply(bg.model.inv(), q);
    if (!bg.floor) return p;
    // The floor's parallax depends on the previous position: fixed-point steps (the motion is small).
    for (int k = 0; k < 3; ++k) p += q - predict(bg, p);
    return p;
}

float achromatic_change(const cv::Mat& cur, const cv::Mat& prev, const BackgroundMotion& bg,
                        const std::vector<cv::Point2f>& points, int radius, double gain_tolerance) {
    if (!bg.floor) return achromatic_change(cur, prev, bg.model, points, radius, gain_tolerance);
    return achromatic_change(
        cur, prev, [&bg](const cv::Point2f& q) { return predict_inverse(bg, q); }, points, radius,
        gain_tolerance);
}

float achromatic_change(const cv::Mat& cur, const cv::Mat& prev,
                        const std::function<cv::Point2f(const cv::Point2f&)>& back,
                        const std::vector<cv::Point2f>& points, int radius, double gain_tolerance) {
    if (cur.type() != CV_8UC3 || prev.type() != CV_8UC3 || cur.size() != prev.size() || points.empty())
        return -1.0f;
    int changed = 0, achromatic = 0;
    std::vector<float> darker, lighter;  // gain_tolerance: log gains of the achromatic changed pixels
    for (const auto& p : points) {
        const int cx = cvRound(p.x), cy = cvRound(p.y);
        for (int y = std::max(0, cy - radius); y <= std::min(cur.rows - 1, cy + radius); ++y) {
            const cv::Vec3b* row = cur.ptr<cv::Vec3b>(y);
            for (int x = std::max(0, cx - radius); x <= std::min(cur.cols - 1, cx + radius); ++x) {
                const cv::Point2f q = back(cv::Point2f(static_cast<float>(x), static_cast<float>(y)));
                const int px = cvRound(q.x), py = cvRound(q.y);
                if (px < 0 || py < 0 || px >= prev.cols || py >= prev.rows) continue;
                const cv::Vec3b c = row[x], o = prev.at<cv::Vec3b>(py, px);
                const int sc = c[0] + c[1] + c[2], so = o[0] + o[1] + o[2];
                if (sc < 30 || so < 30) continue;                           // too dark to tell a colour
                if (std::abs(sc - so) < 0.15 * std::max(sc, so)) continue;  // not a clear brightness change
                ++changed;
                float d = 0;
                for (int k = 0; k < 3; ++k)
                    d = std::max(d, std::abs(static_cast<float>(c[k]) / sc - static_cast<float>(o[k]) / so));
                if (d >= 0.04f) continue;
                if (gain_tolerance > 0)
                    (sc < so ? darker : lighter).push_back(std::log(static_cast<float>(sc) / so));
                else
                    ++achromatic;
            }
        }
    }
    if (gain_tolerance > 0) {
        // A shadow scales the floor by one factor (the light's share it blocks): the pixels it reaches
        // darken by that factor, those it leaves brighten by its inverse, whatever the floor's texture. An
        // object over a floor of its own colour changes them by as many factors as its texture has shades.
        for (auto* v : {&darker, &lighter}) {
            if (v->empty()) continue;
            std::nth_element(v->begin(), v->begin() + v->size() / 2, v->end());
            const float m = (*v)[v->size() / 2];
            for (float g : *v) achromatic += std::abs(g - m) <= gain_tolerance;
        }
    }
    return changed < 8 ? -1.0f : static_cast<float>(achromatic) / changed;
}

bool brighter_than_floor(const cv::Mat& bgr, const std::vector<cv::Point2f>& points, int radius,
                         double factor) {
    if (bgr.type() != CV_8UC3 || points.empty()) return false;
    auto brightness = [&](int x, int y) {
        const cv::Vec3b c = bgr.at<cv::Vec3b>(y, x);
        return c[0] + c[1] + c[2];
    };
    // The surroundings' brightness: the median over a ring around the corners' box (as wide as half the
    // box, at least 8 px): a shadow's box holds the shadow, the ring the lit floor around it.
    float x0 = points[0].x, y0 = points[0].y, x1 = x0, y1 = y0;
    for (const auto& p : points)
        x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
    const cv::Rect box(cvFloor(x0), cvFloor(y0), cvFloor(x1) - cvFloor(x0) + 1,
                       cvFloor(y1) - cvFloor(y0) + 1);
    const int m = std::max(8, std::max(box.width, box.height) / 2);
    const cv::Rect grown = cv::Rect(box.x - m, box.y - m, box.width + 2 * m, box.height + 2 * m) &
                           cv::Rect(0, 0, bgr.cols, bgr.rows);
    std::vector<int> ring;
    for (int y = grown.y; y < grown.y + grown.height; y += 2)
        for (int x = grown.x; x < grown.x + grown.width; x += 2)
            if (!box.contains(cv::Point(x, y))) ring.push_back(brightness(x, y));
    if (ring.size() < 16) return false;
    std::nth_element(ring.begin(), ring.begin() + ring.size() / 2, ring.end());
    const double ref = ring[ring.size() / 2];
    std::vector<int> v;
    for (const auto& p : points) {
        const int cx = cvRound(p.x), cy = cvRound(p.y);
        for (int y = std::max(0, cy - radius); y <= std::min(bgr.rows - 1, cy + radius); ++y)
            for (int x = std::max(0, cx - radius); x <= std::min(bgr.cols - 1, cx + radius); ++x)
                v.push_back(brightness(x, y));
    }
    if (v.empty()) return false;
    const std::size_t k = v.size() * 9 / 10;
    std::nth_element(v.begin(), v.begin() + k, v.end());
    return v[k] > factor * ref;
}

cv::Mat change_input(const cv::Mat& grey, int cell) {
    cv::Mat small, out;
    if (grey.empty() || cell < 1) return out;
    const cv::Size size(std::max(1, grey.cols / cell), std::max(1, grey.rows / cell));
    if (grey.type() == CV_8UC1 && size.width * cell == grey.cols && size.height * cell == grey.rows &&
        cell >= 3 && cell <= 16) {
        // A whole number of cells: INTER_AREA is the cell's mean, rounded to 8 bits as OpenCV's
        // resizeAreaFast_ rounds it (saturate_cast<uchar>(sum * (1.f / area)); cell 2 has a SIMD path
        // that rounds halves up, so it stays with cv::resize), so the result is
        // cv::resize's (test EgoMotionChange.ChangeInputIsOpenCVsAreaResize), without its generic
        // offset-table loop, and straight to float.
        out.create(size, CV_32F);
        const float scale = 1.f / static_cast<float>(cell * cell);
        if (cell == 4 && grey.cols % 8 == 0 && std::endian::native == std::endian::little) {
            // The default cell, eight pixels at a time: the byte pairs' sums in 16-bit lanes of a 64-bit
            // word, summed over the cell's four rows (<= 2040 per lane), then each cell's two pairs.
            constexpr std::uint64_t lanes = 0x00FF00FF00FF00FFull;
            std::vector<std::uint64_t> acc(grey.cols / 8);
            for (int y = 0; y < size.height; ++y) {
                std::fill(acc.begin(), acc.end(), 0);
                for (int r = 0; r < 4; ++r) {
                    const uchar* g = grey.ptr<uchar>(y * 4 + r);
                    for (std::size_t w = 0; w < acc.size(); ++w) {
                        std::uint64_t v;
                        std::memcpy(&v, g + 8 * w, 8);
                        acc[w] += (v & lanes) + ((v >> 8) & lanes);
                    }
                }
                float* o = out.ptr<float>(y);
                for (std::size_t w = 0; w < acc.size(); ++w) {
                    const std::uint64_t a = acc[w] + (acc[w] >> 16);
                    o[2 * w] = cv::saturate_cast<uchar>(static_cast<int>(a & 0xFFFF) * scale);
                    o[2 * w + 1] = cv::saturate_cast<uchar>(static_cast<int>((a >> 32) & 0xFFFF) * scale);
                }
            }
            return out;
        }
        std::vector<int> cols(grey.cols);  // the cell rows' column sums
        for (int y = 0; y < size.height; ++y) {
            std::fill(cols.begin(), cols.end(), 0);
            for (int r = 0; r < cell; ++r) {
                const uchar* g = grey.ptr<uchar>(y * cell + r);
                for (int x = 0; x < grey.cols; ++x) cols[x] += g[x];
            }
            float* o = out.ptr<float>(y);
            for (int x = 0; x < size.width; ++x) {
                int sum = 0;
                for (int k = 0; k < cell; ++k) sum += cols[x * cell + k];
                o[x] = cv::saturate_cast<uchar>(sum * scale);
            }
        }
        return out;
    }
    cv::resize(grey, small, size, 0, 0, cv::INTER_AREA);
    small.convertTo(out, CV_32F);
    return out;
}

cv::Mat change_map(const cv::Mat& cur, const cv::Mat& prev, const BackgroundMotion& bg, int cell, int radius,
                   double min_std, cv::Rect roi) {
    return change_map(cur, prev, std::vector<BackgroundMotion>{bg}, cell, radius, min_std, roi);
}

cv::Mat change_map(const cv::Mat& cur, const cv::Mat& prev, const std::vector<BackgroundMotion>& chain,
                   int cell, int radius, double min_std, cv::Rect roi) {
    cv::Mat out = cv::Mat::zeros(cur.size(), CV_32F);
    bool valid = !chain.empty();
    for (const auto& bg : chain) valid = valid && bg.valid;
    if (cur.empty() || prev.size() != cur.size() || cur.type() != CV_32F || prev.type() != CV_32F || !valid ||
        cell < 1)
        return out;
    const cv::Rect all(0, 0, cur.cols, cur.rows);
    roi = roi.area() > 0 ? roi & all : all;
    if (roi.area() <= 0) return out;
    // The cells computed: the ROI and the windows' margin around it.
    const cv::Rect R =
        cv::Rect(roi.x - radius, roi.y - radius, roi.width + 2 * radius, roi.height + 2 * radius) & all;
    // Where each cell's centre was in the previous frame (full-resolution pixels, then cells).
    cv::Mat mx(R.size(), CV_32F), my(R.size(), CV_32F);
    std::vector<cv::Matx33d> inv;
    for (const auto& bg : chain) inv.push_back(bg.model.inv());
    const float c = static_cast<float>(cell);
    for (int y = 0; y < R.height; ++y) {
        float* px = mx.ptr<float>(y);
        float* py = my.ptr<float>(y);
        for (int x = 0; x < R.width; ++x) {
            cv::Point2f p((x + R.x + 0.5f) * c - 0.5f, (y + R.y + 0.5f) * c - 0.5f);
            for (std::size_t m = 0; m < chain.size(); ++m) {
                const cv::Point2f q = p;
                p = apply(inv[m], q);
                if (chain[m].floor)
                    for (int k = 0; k < 2; ++k) p += q - predict(chain[m], p);
            }
            px[x] = (p.x + 0.5f) / c - 0.5f, py[x] = (p.y + 0.5f) / c - 0.5f;
        }
    }
    cv::Mat warped;
    cv::remap(prev, warped, mx, my, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(-1e6));
    const cv::Mat a_img = cur(R);
    // Cells that came from outside the previous view compare with themselves (no evidence).
    for (int y = 0; y < R.height; ++y) {
        float* w = warped.ptr<float>(y);
        const float* a = a_img.ptr<float>(y);
        const float* px = mx.ptr<float>(y);
        const float* py = my.ptr<float>(y);
        for (int x = 0; x < R.width; ++x)
            if (px[x] < 0 || py[x] < 0 || px[x] > cur.cols - 1 || py[x] > cur.rows - 1 || w[x] < -1e5f)
                w[x] = a[x];
    }
    const cv::Size k(2 * radius + 1, 2 * radius + 1);
    cv::Mat ma, mb, maa, mbb, mab;
    cv::boxFilter(a_img, ma, CV_32F, k, cv::Point(-1, -1), true, cv::BORDER_REPLICATE);
    cv::boxFilter(warped, mb, CV_32F, k, cv::Point(-1, -1), true, cv::BORDER_REPLICATE);
    cv::boxFilter(a_img.mul(a_img), maa, CV_32F, k, cv::Point(-1, -1), true, cv::BORDER_REPLICATE);
    cv::boxFilter(warped.mul(warped), mbb, CV_32F, k, cv::Point(-1, -1), true, cv::BORDER_REPLICATE);
    cv::boxFilter(a_img.mul(warped), mab, CV_32F, k, cv::Point(-1, -1), true, cv::BORDER_REPLICATE);
    const float v_min = static_cast<float>(min_std * min_std);
    for (int y = roi.y; y < roi.y + roi.height; ++y) {
        float* o = out.ptr<float>(y);
        const int ly = y - R.y;
        const float *pa = ma.ptr<float>(ly), *pb = mb.ptr<float>(ly), *paa = maa.ptr<float>(ly),
                    *pbb = mbb.ptr<float>(ly), *pab = mab.ptr<float>(ly);
        for (int x = roi.x; x < roi.x + roi.width; ++x) {
            const int lx = x - R.x;
            const float a = pa[lx], b = pb[lx];
            const float va = std::max(0.0f, paa[lx] - a * a);
            const float vb = std::max(0.0f, pbb[lx] - b * b);
            if (std::max(va, vb) < v_min) continue;  // flat on both sides
            const float cov = pab[lx] - a * b;
            o[x] = 1.0f - cov / std::sqrt((va + 1.0f) * (vb + 1.0f));
        }
    }
    return out;
}

float change_at(const cv::Mat& change, const cv::Point2f& p, int cell, int dilate) {
    if (change.empty() || cell < 1) return -1.0f;
    const int cx = std::clamp(static_cast<int>(p.x / cell), 0, change.cols - 1);
    const int cy = std::clamp(static_cast<int>(p.y / cell), 0, change.rows - 1);
    float best = 0;
    for (int y = std::max(0, cy - dilate); y <= std::min(change.rows - 1, cy + dilate); ++y)
        for (int x = std::max(0, cx - dilate); x <= std::min(change.cols - 1, cx + dilate); ++x)
            best = std::max(best, change.at<float>(y, x));
    return best;
}

std::vector<TrackedObject> without_feet(const std::vector<TrackedObject>& objs, const TrackerParams& p,
                                        std::vector<int>* remap) {
    std::vector<TrackedObject> kept;
    if (remap) remap->assign(objs.size(), -1);
    for (std::size_t b = 0; b < objs.size(); ++b) {
        const cv::Rect& B = objs[b].bbox;
        bool feet = false;
        for (std::size_t a = 0; a < objs.size() && !feet && p.feet_below_share > 0; ++a) {
            const cv::Rect& A = objs[a].bbox;
            if (a == b || B.height >= A.height || B.area() >= A.area() ||
                A.height < p.feet_min_aspect * A.width)
                continue;
            const cv::Point2f c = objs[b].centre;
            const double mx = p.feet_x_share * A.width;
            feet = c.x >= A.x - mx && c.x <= A.x + A.width + mx && c.y >= A.y + p.feet_top_share * A.height &&
                   c.y <= A.y + A.height + p.feet_below_share * A.height;
        }
        if (feet) continue;
        if (remap) (*remap)[b] = static_cast<int>(kept.size());
        kept.push_back(objs[b]);
    }
    return kept;
}

cv::Point2f medoid(const std::vector<cv::Point2f>& pts) {
    if (pts.empty()) return {0, 0};
    std::size_t best = 0;
    double best_sum = std::numeric_limits<double>::infinity();
    for (std::size_t a = 0; a < pts.size(); ++a) {
        double sum = 0;
        for (std::size_t b = 0; b < pts.size() && sum < best_sum; ++b) sum += cv::norm(pts[a] - pts[b]);
        if (sum < best_sum) best_sum = sum, best = a;
    }
    return pts[best];
}

namespace {
TrackerParams klt_params(TrackerParams p) {
    p.lk_min_eigen = p.egomotion_min_eigen;
    if (p.egomotion_lk_levels >= 0) p.lk_levels = p.egomotion_lk_levels;
    return p;
}
}  // namespace

EgoMotionTracker::EgoMotionTracker(const TrackerParams& params)
    : params_(params), klt_(klt_params(params)), objects_(params) {}

void EgoMotionTracker::reset() {
    motion_split_streak_.clear();
    klt_.reset();
    objects_.reset();
    background_ = {};
    streak_.clear();
    prev_frame_.release();
    prev_small_.release();
    prev2_small_.release();
    prev_grey_.release();
    prev_bg_ = {};
    change_.release();
    last_boxes_.clear();
    last_mover_.clear();
    history_.clear();
    carried_.clear();
    still_history_.clear();
    yaw_mean_px_ = 0;
    has_rotation_prior_ = false;
    frame_ = 0;
}

BackgroundMotion EgoMotionTracker::fit_motion(const std::vector<KltVector>& vectors, cv::Size size,
                                              int frame) const {
    // The background is fitted without the corners that were movers in the previous frame (a corner's id
    // lives as long as it is tracked), so a mover that grows to cover much of the view (a near cart, a
    // person walking up) does not become the "background" once it has more corners than the floor.
    const int n = static_cast<int>(vectors.size());
    std::vector<cv::Point2f> from(n), to(n);
    for (int i = 0; i < n; ++i) from[i] = vectors[i].from, to[i] = vectors[i].to;
    const bool use_weights = params_.background_history_weight > 0;
    auto weight_of = [&](int i) {
        auto it = history_.find(vectors[i].track_id);
        const int frames = it == history_.end() ? 0 : it->second.background_frames;
        return static_cast<float>(1.0 + params_.background_history_weight *
                                            std::min(frames, params_.background_history_cap));
    };
    std::vector<cv::Point2f> bg_from, bg_to;
    std::vector<float> bg_weights, all_weights;
    const bool by_boxes = params_.background_excludes_boxes_px >= 0 && !last_boxes_.empty();
    if (params_.background_excludes_movers && (!last_mover_.empty() || by_boxes)) {
        const int margin = static_cast<int>(std::lround(std::max(0.0, params_.background_excludes_boxes_px)));
        for (int i = 0; i < n; ++i) {
            auto it = last_mover_.find(vectors[i].track_id);
            bool recent = it != last_mover_.end() && frame - it->second <= params_.mover_memory_frames;
            for (std::size_t b = 0; by_boxes && !recent && b < last_boxes_.size(); ++b) {
                const cv::Rect& r = last_boxes_[b];
                recent = from[i].x >= r.x - margin && from[i].y >= r.y - margin &&
                         from[i].x < r.x + r.width + margin && from[i].y < r.y + r.height + margin;
            }
            if (!recent) {
                bg_from.push_back(from[i]), bg_to.push_back(to[i]);
                if (use_weights) bg_weights.push_back(weight_of(i));
            }
        }
    }
    if (use_weights)
        for (int i = 0; i < n; ++i) all_weights.push_back(weight_of(i));
    const bool excluded = static_cast<int>(bg_from.size()) >= std::max(8, n * 3 / 10);
    RotationPrior prior;
    prior.max_change_px = params_.background_max_change_px;
    prior.min_share = params_.background_prior_min_share;
    const bool use_prior = params_.background_max_change_px > 0 && background_.rotation_valid;
    if (use_prior) prior.w = background_.rotation;
    if (params_.background_model == static_cast<int>(BackgroundModel::RotationFloor)) {
        FloorGeometry floor;
        floor.height_m = params_.camera_height_m;
        floor.pitch_deg = params_.camera_pitch_deg;
        floor.max_translation_m = params_.camera_max_translation_m;
        floor.cell_px = params_.background_cell_px;
        floor.cell_cap = params_.background_cell_cap;
        floor.max_yaw_px = params_.background_max_yaw_px;
        floor.max_lateral_m = params_.background_max_lateral_m;
        floor.yaw_sequential = params_.background_yaw_sequential;
        floor.yaw_min_share = params_.background_yaw_min_share;
        floor.yaw_centre_px = params_.background_yaw_mean_frames > 0 ? yaw_mean_px_ : 0.0;
        if (has_rotation_prior_ && (params_.gyro_weight > 0 || params_.gyro_pitch_weight > 0)) {
            floor.rotation_prior_weight =
                cv::Vec3d(params_.gyro_pitch_weight, params_.gyro_weight, params_.gyro_weight);
            floor.rotation_prior_w = rotation_coefficients(rotation_prior_);
            floor.rotation_prior_sample = params_.gyro_sample;
            floor.rotation_prior_refit = params_.gyro_refit;
            floor.rotation_prior_sigma_weight = params_.gyro_sigma_weight;
        }
        BackgroundMotion bg =
            fit_rotation_floor(excluded ? bg_from : from, excluded ? bg_to : to, params_.ransac_threshold_px,
                               size, params_.camera_hfov_deg, floor, use_prior ? &prior : nullptr);
        if (floor.rotation_prior_weight[0] > 0 && params_.gyro_pitch_min_share > 0) {
            // The gyro's pitch misses or smears the heel strikes' jolts (a 20 Hz point sample of a ~60 ms
            // pulse): when the fit with the gyro's pitch explains far fewer vectors than one with the
            // pitch free, the pitch is free for this frame.
            FloorGeometry free_pitch = floor;
            free_pitch.rotation_prior_weight[0] = 0;
            BackgroundMotion alt = fit_rotation_floor(
                excluded ? bg_from : from, excluded ? bg_to : to, params_.ransac_threshold_px, size,
                params_.camera_hfov_deg, free_pitch, use_prior ? &prior : nullptr);
            if (alt.valid && (!bg.valid || bg.inliers < params_.gyro_pitch_min_share * alt.inliers)) bg = alt;
        }
        if (params_.background_veteran_frames > 0 && bg.valid) {
            // The corners that were background inliers in that many frames since they were last movers
            // ("veterans"): if the fit explains fewer than half of them, it took a mover's fresh corners
            // (a near person walking in, with more corners than the untextured floor) for the
            // background; the veterans' own fit then wins.
            std::vector<cv::Point2f> v_from, v_to;
            for (int i = 0; i < n; ++i) {
                auto it = history_.find(vectors[i].track_id);
                if (it != history_.end() && it->second.background_frames >= params_.background_veteran_frames)
                    v_from.push_back(from[i]), v_to.push_back(to[i]);
            }
            const double t2 = params_.ransac_threshold_px * params_.ransac_threshold_px;
            auto explained = [&](const BackgroundMotion& m) {
                int c = 0;
                for (std::size_t k = 0; k < v_from.size(); ++k) {
                    const cv::Point2f d = v_to[k] - predict(m, v_from[k]);
                    c += d.dot(d) <= t2;
                }
                return c;
            };
            const int nv = static_cast<int>(v_from.size());
            if (nv >= 8 && explained(bg) < nv / 2) {
                BackgroundMotion vet = fit_rotation_floor(v_from, v_to, params_.ransac_threshold_px, size,
                                                          params_.camera_hfov_deg, floor, nullptr);
                if (vet.valid && explained(vet) >= 0.7 * nv) bg = vet;
            }
        }
        return bg;
    } else {
        return fit_background(
            excluded ? bg_from : from, excluded ? bg_to : to, params_.ransac_threshold_px,
            static_cast<BackgroundModel>(params_.background_model), params_.background_solver,
            params_.background_refit, &background_, size, params_.camera_hfov_deg,
            use_weights ? (excluded ? &bg_weights : &all_weights) : nullptr, use_prior ? &prior : nullptr);
    }
}

TrackResult EgoMotionTracker::process(const cv::Mat& frame) {
    const auto t0 = std::chrono::steady_clock::now();
    TrackResult result;
    result.frame = frame_++;
    diag_.clear();
    cv::Mat grey = to_grey(frame);
    std::vector<ObjectDetection> detections;
    std::vector<std::vector<int>> members;  // flow indices per detection
    std::vector<int> quiet;                 // carry_members: objects not reported while coasting
    std::vector<cv::Rect> group_boxes;      // this frame's groups' boxes
    std::unordered_map<int, std::vector<int>> carry_alive;  // object key -> its members alive now
    std::vector<int> carry_ids, carry_still;                // per flow index: corner id, frames still
    std::vector<cv::Point2f> carry_res;                     // ... and its residual vector
    std::vector<cv::Point2f> moving_now;                    // coast_min_moving: corners that move now
    std::vector<float> det_change;  // still_small_max_features: per detection, its corners' median change
    if (grey.empty()) {
        klt_.reset();
        streak_.clear();
        last_mover_.clear();
        history_.clear();
        prev_small_.release();
        prev2_small_.release();
        prev_grey_.release();
    } else {
        // The boxes of the last frame's movers (tentative ones too), grown by the dense-region margin:
        // denser corners there for the top-up after this frame's flow, and the partial top-ups cover them.
        auto grown_mover_boxes = [&] {
            std::vector<cv::Rect> regions;
            const int m = static_cast<int>(params_.dense_region_margin_px);
            for (const auto& b : last_boxes_)
                regions.emplace_back(b.x - m, b.y - m, b.width + 2 * m, b.height + 2 * m);
            return regions;
        };
        if (params_.dense_region_features > 0) klt_.set_dense_regions(grown_mover_boxes());
        if (params_.top_up_cell_px > 0) klt_.set_top_up_regions(grown_mover_boxes());
        if ((params_.fb_skip_px > 0 || (params_.predict_flow && params_.predict_fresh_from_background)) &&
            background_.valid) {
            // The head moves smoothly: the last model predicts where the background's corners land.
            const BackgroundMotion last = background_;
            klt_.set_expected([last](const cv::Point2f& p) { return predict(last, p); });
        }
        std::vector<KltVector> vectors;
        if (params_.fb_residual_px > 0 && params_.reuse_features) {
            // The forward-backward check only where it matters: for the tracks that this frame's
            // background model (fitted to the unchecked tracks, as below) does not explain. A track that
            // lands where the background puts it is background whether LK lost it or not; the check
            // exists to keep LK's slips from reading as movers.
            vectors = klt_.track_forward(grey, true);
            const BackgroundMotion pre = fit_motion(vectors, grey.size(), result.frame);
            std::vector<uchar> check(vectors.size(), 1);
            if (pre.valid) {
                const float c2 = static_cast<float>(params_.fb_residual_px * params_.fb_residual_px);
                for (std::size_t k = 0; k < vectors.size(); ++k) {
                    const cv::Point2f d = vectors[k].to - predict(pre, vectors[k].from);
                    check[k] = d.dot(d) > c2;
                }
            }
            const std::vector<uchar> ok = klt_.finish(check);
            std::size_t k = 0;
            for (std::size_t i = 0; i < vectors.size(); ++i)
                if (ok[i]) vectors[k++] = vectors[i];
            vectors.resize(k);
        } else {
            vectors = klt_.track(grey, params_.reuse_features);
        }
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
        // Each live corner's history (background frames, last residuals); corners lost are forgotten.
        std::unordered_map<int, CornerHistory> history;
        history.reserve(n);
        std::vector<CornerHistory*> hist(n);
        for (int i = 0; i < n; ++i) {
            auto it = history_.find(vectors[i].track_id);
            CornerHistory& h = history[vectors[i].track_id];
            if (it != history_.end()) h = it->second;
            hist[i] = &h;
        }
        background_ = oracle_ ? oracle_(grey.size()) : fit_motion(vectors, grey.size(), result.frame);
        if (params_.background_max_yaw_px > 0 && params_.background_yaw_mean_frames > 0 &&
            background_.rotation_valid) {
            // The bound's centre follows the fitted yaw slowly (a turn), not the sway.
            const double yaw = -background_.focal * background_.rotation[1];
            const double a = 1.0 / params_.background_yaw_mean_frames;
            yaw_mean_px_ += a * (std::clamp(yaw, yaw_mean_px_ - params_.background_max_yaw_px,
                                            yaw_mean_px_ + params_.background_max_yaw_px) -
                                 yaw_mean_px_);
        }
        const bool gyro_frame =
            has_rotation_prior_ && (params_.gyro_weight > 0 || params_.gyro_pitch_weight > 0);
        const bool median_centre =
            params_.detection_median_centre || (gyro_frame && params_.gyro_median_centre);
        // The motion-compensated change map (change_cell_px, frames with the prior): over the whole view
        // for change_min_share and change_full_frame, else only where a group needs it (make_change).
        cv::Mat small;
        change_.release();
        bool change_possible = false;
        const bool change_gap2 = params_.change_gap >= 2;
        cv::Rect change_roi;  // the cells change_ covers
        if (params_.change_cell_px > 0 && gyro_frame) {
            // Only frames with the prior pay: the previous frame is downsampled here when it had none.
            small = change_input(grey, params_.change_cell_px);
            if (prev_small_.empty() && !prev_grey_.empty())
                prev_small_ = change_input(prev_grey_, params_.change_cell_px);
            change_possible = gyro_frame && background_.valid &&
                              (change_gap2 ? prev_bg_.valid && prev2_small_.size() == small.size()
                                           : prev_small_.size() == small.size());
        }
        auto make_change = [&](cv::Rect roi_cells) {
            if (!change_possible) return;
            change_roi = roi_cells.area() > 0 ? roi_cells & cv::Rect(0, 0, small.cols, small.rows)
                                              : cv::Rect(0, 0, small.cols, small.rows);
            change_ = change_gap2 ? change_map(small, prev2_small_,
                                               std::vector<BackgroundMotion>{background_, prev_bg_},
                                               params_.change_cell_px, params_.change_radius,
                                               params_.change_min_std, roi_cells)
                                  : change_map(small, prev_small_, background_, params_.change_cell_px,
                                               params_.change_radius, params_.change_min_std, roi_cells);
        };
        if (params_.change_min_share > 0 || params_.change_full_frame) make_change({});
        cv::Mat blob_labels;  // change_split: the change mask's connected components (lazily)
        auto on_change = [&](const cv::Point2f& p) {
            return change_at(change_, p, params_.change_cell_px, params_.change_dilate) > params_.change_min;
        };
        if (background_.valid) {
            // A detection from a set of flow indices: centre (centroid, or median with
            // detection_median_centre), box, and the median of their motions as its velocity.
            auto detection_of = [&](const std::vector<int>& g) {
                std::vector<cv::Point2f> pts;
                for (int i : g) pts.push_back(to[i]);
                TrackedObject o = object_from_points(pts, 0);
                std::vector<float> vx, vy;
                for (int i : g) {
                    // The object's own motion (kalman_ego_compensation) or its image motion.
                    const cv::Point2f v = params_.kalman_ego_compensation
                                              ? to[i] - predict(background_, from[i])
                                              : to[i] - from[i];
                    vx.push_back(v.x), vy.push_back(v.y);
                }
                std::nth_element(vx.begin(), vx.begin() + vx.size() / 2, vx.end());
                std::nth_element(vy.begin(), vy.begin() + vy.size() / 2, vy.end());
                if (params_.detection_medoid_centre) {
                    o.centre = medoid(pts);
                } else if (median_centre) {
                    std::vector<float> xs, ys;
                    for (const auto& p : pts) xs.push_back(p.x), ys.push_back(p.y);
                    std::nth_element(xs.begin(), xs.begin() + xs.size() / 2, xs.end());
                    std::nth_element(ys.begin(), ys.begin() + ys.size() / 2, ys.end());
                    o.centre = {xs[xs.size() / 2], ys[ys.size() / 2]};
                }
                ObjectDetection d;
                d.centre = o.centre, d.bbox = o.bbox, d.features = o.features;
                d.velocity = cv::Point2f(vx[vx.size() / 2], vy[vy.size() / 2]);
                d.has_velocity = true;
                return d;
            };
            // Movers: tracks that the background's motion does not explain, by more than the larger of
            // residual_min_px and residual_noise_factor times the median residual (the frame's own noise),
            // for mover_streak frames in a row (a corner's id lives as long as it is tracked).
            std::vector<float> residual(n), plain(n), window(n, -1.0f);
            std::vector<cv::Point2f> residual_vec(n);
            std::vector<cv::Point2f> velocity(n);  // mean residual velocity over the window (px/frame)
            std::vector<float> straightness(
                n, -1.0f);                    // |window sum| / its path length (group_straightness_frames)
            std::vector<uchar> steady(n, 0);  // this frame's residual carries on the window's direction
            std::vector<uchar> edge_like(n, 0);
            const int wn = params_.residual_window;
            for (int i = 0; i < n; ++i) {
                const cv::Point2f r = to[i] - predict(background_, from[i]);
                residual_vec[i] = r;
                velocity[i] = r;
                plain[i] = static_cast<float>(cv::norm(r));
                cv::Vec3d g;
                if (params_.residual_structure_radius > 0) {
                    double isotropy = 1.0;
                    g = structure_tensor(grey, to[i], params_.residual_structure_radius);
                    residual[i] = visible_residual(g, r, &isotropy);
                    edge_like[i] = isotropy < params_.mover_min_isotropy;
                } else {
                    residual[i] = plain[i];
                }
                if (wn > 0) {
                    // The residual vectors of the last wn frames, summed: a slow mover's add up.
                    CornerHistory& h = *hist[i];
                    h.residuals[h.head] = r;
                    h.head = (h.head + 1) % wn;
                    h.count = std::min(h.count + 1, wn);
                    if (h.count >= 2) {
                        cv::Point2f sum(0, 0);
                        for (int k = 0; k < h.count; ++k) sum += h.residuals[k];
                        if (h.count >= std::max(2, params_.group_straightness_frames)) {
                            double path = 0;
                            for (int k = 0; k < h.count; ++k) path += cv::norm(h.residuals[k]);
                            straightness[i] = path > 0 ? static_cast<float>(cv::norm(sum) / path) : 0.0f;
                        }
                        const int vk = params_.group_coherence_frames > 0
                                           ? std::min(h.count, params_.group_coherence_frames)
                                           : h.count;
                        if (vk == h.count) {
                            velocity[i] = sum / static_cast<float>(h.count);
                        } else {
                            cv::Point2f recent(0, 0);  // the latest vk residuals (head is the next slot)
                            for (int k = 1; k <= vk; ++k) recent += h.residuals[(h.head - k + wn) % wn];
                            velocity[i] = recent / static_cast<float>(vk);
                        }
                        window[i] = params_.residual_structure_radius > 0 ? visible_residual(g, sum)
                                                                          : static_cast<float>(cv::norm(sum));
                        // A corner that moved and stopped (stuck on an occluder's edge, say) keeps a large
                        // sum for a while: it counts only while it still moves at half its mean rate.
                        const double len = cv::norm(sum);
                        steady[i] = len > 0 && r.dot(sum) / len >= 0.5 * len / h.count;
                    }
                }
            }
            std::vector<float> sorted = residual;
            std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.end());
            double threshold =
                std::max(params_.residual_min_px, params_.residual_noise_factor * (n ? sorted[n / 2] : 0.0f));
            // residual_max_px: where every corner moves (all on movers and their shadows), the median is
            // the movers' own motion; with a background from the gyro the relative threshold is capped.
            const double residual_max = gyro_frame ? params_.gyro_residual_max_px : params_.residual_max_px;
            const double window_max =
                gyro_frame ? params_.gyro_residual_window_max_px : params_.residual_window_max_px;
            if (residual_max > 0)
                threshold = std::max(params_.residual_min_px, std::min(threshold, residual_max));
            double window_threshold = std::numeric_limits<double>::infinity();
            if (wn > 0) {
                std::vector<float> w;
                for (float v : window)
                    if (v >= 0) w.push_back(v);
                if (!w.empty()) {
                    std::nth_element(w.begin(), w.begin() + w.size() / 2, w.end());
                    window_threshold = std::max(params_.residual_window_min_px,
                                                params_.residual_noise_factor * w[w.size() / 2]);
                    if (window_max > 0)
                        window_threshold =
                            std::max(params_.residual_window_min_px, std::min(window_threshold, window_max));
                }
            }
            // Local noise (local_noise_radius_px): the frame's median is the movers' own motion when
            // several people fill the view, and then hides a slower or farther mover. Away from the clear
            // movers (farther than the radius from every one), the thresholds come from the corners there.
            std::vector<double> thr_at(n, threshold), wthr_at(n, window_threshold);
            if (params_.local_noise_radius_px > 0) {
                std::vector<int> strong;
                for (int i = 0; i < n; ++i)
                    if (!edge_like[i] &&
                        (residual[i] > threshold || (window[i] > window_threshold && steady[i])))
                        strong.push_back(i);
                if (!strong.empty()) {
                    const float r2 =
                        static_cast<float>(params_.local_noise_radius_px * params_.local_noise_radius_px);
                    std::vector<uchar> far(n, 1);
                    std::vector<float> fr, fw;
                    for (int i = 0; i < n; ++i) {
                        for (int j : strong) {
                            const cv::Point2f d = to[i] - to[j];
                            if (d.dot(d) <= r2) {
                                far[i] = 0;
                                break;
                            }
                        }
                        if (!far[i]) continue;
                        fr.push_back(residual[i]);
                        if (window[i] >= 0) fw.push_back(window[i]);
                    }
                    if (static_cast<int>(fr.size()) >= params_.local_noise_min_corners) {
                        std::nth_element(fr.begin(), fr.begin() + fr.size() / 2, fr.end());
                        const double t = std::max(params_.residual_min_px,
                                                  params_.residual_noise_factor * fr[fr.size() / 2]);
                        double wt = window_threshold;
                        if (!fw.empty()) {
                            std::nth_element(fw.begin(), fw.begin() + fw.size() / 2, fw.end());
                            wt = std::max(params_.residual_window_min_px,
                                          params_.residual_noise_factor * fw[fw.size() / 2]);
                        }
                        for (int i = 0; i < n; ++i)
                            if (far[i])
                                thr_at[i] = std::min(threshold, t),
                                wthr_at[i] = std::min(window_threshold, wt);
                    }
                }
            }
            const double parallax_m =
                gyro_frame ? params_.gyro_residual_parallax_m : params_.residual_parallax_m;
            if (parallax_m > 0 && background_.floor) {
                // The floor's parallax grows towards the camera, and with it the image error of the fitted
                // translation: a floor corner's thresholds are at least the image motion that a
                // translation error of parallax_m metres per frame gives there.
                for (int i = 0; i < n; ++i) {
                    const double b = (from[i].y - background_.cy) / background_.focal;
                    const double t = parallax_m * background_.focal * floor_inverse_depth(background_, b);
                    thr_at[i] = std::max(thr_at[i], t);
                    const int c = std::max(1, hist[i]->count);
                    if (std::isfinite(wthr_at[i])) wthr_at[i] = std::max(wthr_at[i], t * c);
                }
            }
            std::unordered_map<int, int> streaks;
            std::vector<int> movers;
            std::vector<uchar> is_mover(n, 0);
            for (int i = 0; i < n; ++i) {
                const bool now = residual[i] > thr_at[i], slow = window[i] > wthr_at[i] && steady[i];
                if (!(now || slow) || edge_like[i]) continue;
                if (params_.mover_min_straightness > 0 && straightness[i] >= 0 &&
                    straightness[i] < params_.mover_min_straightness)
                    continue;  // went back and forth over the window
                auto it = streak_.find(vectors[i].track_id);
                const int streak = (it == streak_.end() ? 0 : it->second) + 1;
                streaks[vectors[i].track_id] = streak;
                // A corner over the local thresholds only must have been over them for longer.
                const bool local_only =
                    !(residual[i] > threshold || (window[i] > window_threshold && steady[i]));
                const int need = local_only ? std::max(params_.mover_streak, params_.local_noise_streak)
                                            : params_.mover_streak;
                if (streak >= need || !params_.reuse_features) movers.push_back(i), is_mover[i] = 1;
            }
            streak_ = std::move(streaks);
            if (gyro_frame && params_.coast_min_moving > 0) {
                const double f = params_.coast_moving_factor;
                for (int i = 0; i < n; ++i)
                    if (!edge_like[i] &&
                        (residual[i] > f * thr_at[i] || (window[i] > f * wthr_at[i] && steady[i])))
                        moving_now.push_back(to[i]);
            }
            // Approaching objects (expansion_radius_px, frames with the prior): groups of non-movers whose
            // recent mean residuals expand about a point inside them.
            std::vector<std::vector<int>> expanding;
            if (gyro_frame && params_.expansion_radius_px > 0 && wn > 0) {
                const int ek = std::clamp(params_.expansion_frames, 1, wn);
                std::vector<int> cand;
                std::vector<cv::Point2f> mean_r;
                for (int i = 0; i < n; ++i) {
                    const CornerHistory& h = *hist[i];
                    if (is_mover[i] || edge_like[i] || h.count < ek) continue;
                    if (params_.expansion_min_depth_m > 0 && background_.floor &&
                        floor_inverse_depth(background_, (to[i].y - background_.cy) / background_.focal) >
                            1.0 / params_.expansion_min_depth_m)
                        continue;
                    cv::Point2f sum(0, 0);
                    for (int k = 1; k <= ek; ++k) sum += h.residuals[(h.head - k + wn) % wn];
                    cand.push_back(i), mean_r.push_back(sum / static_cast<float>(ek));
                }
                struct Fit {
                    double s = 0, spread = 0, fit = 0, centre = 0;  // centre: |c - mean| / spread
                    cv::Point2d c{0, 0};
                };
                // r_j = s p_j + t by least squares over the given candidates (c = -t / s).
                auto divergence = [&](const std::vector<int>& idx) {
                    Fit f;
                    cv::Point2d pm(0, 0), rm(0, 0);
                    for (int j : idx) pm += cv::Point2d(to[cand[j]]), rm += cv::Point2d(mean_r[j]);
                    pm /= static_cast<double>(idx.size()), rm /= static_cast<double>(idx.size());
                    double spp = 0, spr = 0, srr = 0;
                    for (int j : idx) {
                        const cv::Point2d dp = cv::Point2d(to[cand[j]]) - pm,
                                          dr = cv::Point2d(mean_r[j]) - rm;
                        spp += dp.dot(dp), spr += dp.dot(dr), srr += dr.dot(dr);
                    }
                    if (spp <= 0) return f;
                    f.s = spr / spp;
                    f.spread = std::sqrt(spp / idx.size());
                    f.fit = srr > 0 ? (spr * spr / spp) / srr : 0;  // explained share of the variance
                    f.centre = std::abs(f.s) > 1e-9 ? cv::norm(rm) / std::abs(f.s) / f.spread : 1e9;
                    if (std::abs(f.s) > 1e-9) f.c = pm - rm / f.s;
                    return f;
                };
                const int nc = static_cast<int>(cand.size());
                const float er2 =
                    static_cast<float>(params_.expansion_radius_px * params_.expansion_radius_px);
                std::vector<std::vector<int>> hood(nc);
                std::vector<Fit> fits(nc);
                std::vector<double> scales;
                for (int a = 0; a < nc; ++a) {
                    for (int b = 0; b < nc; ++b) {
                        const cv::Point2f d = to[cand[a]] - to[cand[b]];
                        if (d.dot(d) <= er2) hood[a].push_back(b);
                    }
                    if (static_cast<int>(hood[a].size()) < params_.expansion_min_corners) continue;
                    fits[a] = divergence(hood[a]);
                    scales.push_back(fits[a].s);
                }
                if (!scales.empty()) {
                    std::nth_element(scales.begin(), scales.begin() + scales.size() / 2, scales.end());
                    const double base = std::max(0.0, scales[scales.size() / 2]);
                    auto passes = [&](const Fit& f) {
                        return f.s > base + params_.expansion_min_scale &&
                               (params_.expansion_max_scale <= 0 || f.s <= params_.expansion_max_scale) &&
                               f.s * f.spread > params_.expansion_min_px &&
                               f.fit >= params_.expansion_min_fit && f.centre <= params_.expansion_centre;
                    };
                    std::vector<int> root(nc);
                    std::iota(root.begin(), root.end(), 0);
                    std::vector<uchar> in(nc, 0);
                    std::vector<uchar> ok(nc, 0);
                    for (int a = 0; a < nc; ++a)
                        ok[a] = static_cast<int>(hood[a].size()) >= params_.expansion_min_corners &&
                                passes(fits[a]);
                    for (int a = 0; a < nc; ++a) {
                        if (!ok[a]) continue;
                        in[a] = 1;
                        for (int b : hood[a])
                            if (!params_.expansion_seeds_only || ok[b])
                                in[b] = 1, root[find_root(root, b)] = find_root(root, a);
                    }
                    std::unordered_map<int, std::vector<int>> groups;
                    for (int a = 0; a < nc; ++a)
                        if (in[a]) groups[find_root(root, a)].push_back(a);
                    for (auto& [r, g] : groups) {
                        if (static_cast<int>(g.size()) <
                            std::max(params_.expansion_min_corners, params_.min_object_features))
                            continue;
                        Fit gf = divergence(g);
                        if (!passes(gf)) continue;
                        if (params_.expansion_inlier_px > 0) {
                            // Only the corners the fit explains (not the still background the
                            // neighbourhoods took in around the object), refitted.
                            std::vector<int> inl;
                            for (int a : g) {
                                const cv::Point2d pred = gf.s * (cv::Point2d(to[cand[a]]) - gf.c);
                                if (cv::norm(cv::Point2d(mean_r[a]) - pred) <=
                                    params_.expansion_inlier_px + 0.5 * cv::norm(pred))
                                    inl.push_back(a);
                            }
                            if (static_cast<int>(inl.size()) <
                                std::max(params_.expansion_min_corners, params_.min_object_features))
                                continue;
                            g = std::move(inl);
                            gf = divergence(g);
                            if (!passes(gf)) continue;
                        }
                        std::vector<int> flow;
                        for (int a : g) flow.push_back(cand[a]);
                        std::sort(flow.begin(), flow.end());
                        expanding.push_back(std::move(flow));
                    }
                    std::sort(expanding.begin(), expanding.end());
                }
            }
            diag_.assign(n, {});
            for (int i = 0; i < n; ++i) {
                diag_[i] = {residual[i], window[i], is_mover[i] != 0};
                if (!change_.empty())
                    diag_[i].change =
                        change_at(change_, to[i], params_.change_cell_px, params_.change_dilate);
            }
            diag_threshold_ = threshold, diag_window_threshold_ = window_threshold;
            for (int i = 0; i < n; ++i) {
                if (is_mover[i])
                    hist[i]->background_frames = 0;
                else if (plain[i] <= params_.ransac_threshold_px)
                    ++hist[i]->background_frames;
            }
            for (int i : movers) last_mover_[vectors[i].track_id] = result.frame;
            for (auto it = last_mover_.begin(); it != last_mover_.end();)
                it = result.frame - it->second > params_.mover_memory_frames ? last_mover_.erase(it)
                                                                             : std::next(it);
            // Single-linkage grouping of the movers' current positions.
            const int m = static_cast<int>(movers.size());
            std::vector<int> parent(m);
            std::iota(parent.begin(), parent.end(), 0);
            const float radius2 = static_cast<float>(params_.group_radius_px * params_.group_radius_px);
            const double coherence = has_rotation_prior_ && params_.gyro_group_coherence_px > 0 &&
                                             (params_.gyro_weight > 0 || params_.gyro_pitch_weight > 0)
                                         ? params_.gyro_group_coherence_px
                                         : params_.group_coherence_px;
            for (int a = 0; a < m; ++a)
                for (int b = a + 1; b < m; ++b) {
                    const cv::Point2f d = to[movers[a]] - to[movers[b]];
                    if (d.dot(d) > radius2) continue;
                    if (coherence > 0) {
                        // Near is not enough: their motions over the last frames must agree.
                        const cv::Point2f va = velocity[movers[a]], vb = velocity[movers[b]];
                        const double limit = std::max(
                            coherence, params_.group_coherence_share * std::max(cv::norm(va), cv::norm(vb)));
                        if (cv::norm(va - vb) > limit) continue;
                    }
                    parent[find_root(parent, a)] = find_root(parent, b);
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
            // The groups before any split: their kept boxes stay the top-up regions
            // (group_split_same_top_up), so a split changes the objects, not the corners.
            std::vector<std::vector<int>> unsplit;
            bool split_any = false;
            if (params_.group_split_min_px > 0 && params_.group_split_same_top_up) unsplit = members;
            std::vector<int> family(members.size());  // the unsplit group each group comes from
            std::iota(family.begin(), family.end(), 0);
            if (params_.group_split_min_px > 0) {
                // group_split_history: on each corner's mean residual velocity over the window instead.
                const std::vector<cv::Point2f>& split_vec =
                    params_.group_split_history ? velocity : residual_vec;
                // A group whose corners move two clearly different ways (two people crossing, a ball in
                // front of a person) is split in two by 2-means on their residual vectors, when both
                // parts are substantial and their mean motions differ by more than the larger of
                // group_split_min_px and half the larger one; repeated on the parts.
                const int min_part = params_.min_object_features;
                for (std::size_t gi = 0; gi < members.size() && members.size() < 64; ++gi) {
                    std::vector<int>& g = members[gi];
                    if (static_cast<int>(g.size()) < 2 * min_part) continue;
                    // Seeds: the two residuals farthest apart (from the first, the farthest; from it, the
                    // farthest).
                    auto farthest = [&](const cv::Point2f& c) {
                        int best = g[0];
                        double d = -1;
                        for (int i : g)
                            if (cv::norm(split_vec[i] - c) > d) d = cv::norm(split_vec[i] - c), best = i;
                        return best;
                    };
                    cv::Point2f c0 = split_vec[farthest(split_vec[g[0]])];
                    cv::Point2f c1 = split_vec[farthest(c0)];
                    std::vector<uchar> side(g.size(), 0);
                    for (int it = 0; it < 8; ++it) {
                        cv::Point2f s0(0, 0), s1(0, 0);
                        int n0 = 0, n1 = 0;
                        for (std::size_t k = 0; k < g.size(); ++k) {
                            const cv::Point2f r = split_vec[g[k]];
                            side[k] = cv::norm(r - c1) < cv::norm(r - c0);
                            if (side[k])
                                s1 += r, ++n1;
                            else
                                s0 += r, ++n0;
                        }
                        if (!n0 || !n1) break;
                        c0 = s0 / n0, c1 = s1 / n1;
                    }
                    const int n1 = static_cast<int>(std::count(side.begin(), side.end(), 1));
                    const int n0 = static_cast<int>(g.size()) - n1;
                    const int need =
                        std::max(min_part, static_cast<int>(params_.group_split_min_share * g.size()));
                    const double sep = cv::norm(c0 - c1);
                    if (n0 < need || n1 < need ||
                        sep <= std::max(params_.group_split_min_px,
                                        params_.group_split_relative * std::max(cv::norm(c0), cv::norm(c1))))
                        continue;
                    if (params_.group_split_min_angle_deg > 0) {
                        // Only parts moving different ways (two people crossing, a ball rolling past a
                        // cart), not a person's legs and body moving one way at different speeds.
                        const double l0 = cv::norm(c0), l1 = cv::norm(c1);
                        if (l0 < 1e-6 || l1 < 1e-6 ||
                            c0.dot(c1) / (l0 * l1) >
                                std::cos(params_.group_split_min_angle_deg * CV_PI / 180.0))
                            continue;
                    }
                    std::vector<int> a, b;
                    for (std::size_t k = 0; k < g.size(); ++k) (side[k] ? b : a).push_back(g[k]);
                    split_any = true;
                    const double r0 = cv::norm(c0), r1 = cv::norm(c1);
                    if (params_.group_split_drop_slow > 0 &&
                        std::min(r0, r1) < params_.group_split_drop_slow * std::max(r0, r1)) {
                        // The slow part is the floor / static corners the mover's group took in.
                        g = r0 < r1 ? std::move(b) : std::move(a);
                    } else {
                        g = std::move(a);
                        members.push_back(std::move(b));
                        family.push_back(family[gi]);
                    }
                    --gi;  // the part left here may split again
                }
            }
            std::vector<std::vector<int>> kept;
            auto shadow_share = [&](const std::vector<cv::Point2f>& pts, int radius) {
                const double g = params_.shadow_gain_tolerance;
                return params_.shadow_floor_warp
                           ? achromatic_change(frame, prev_frame_, background_, pts, radius, g)
                           : achromatic_change(frame, prev_frame_, background_.model, pts, radius, g);
            };
            // The moving-shadow test of a group (false: drop it; it may keep only its rescued corners).
            auto not_shadow = [&](std::vector<int>& g, int min_size) {
                if (params_.shadow_max_achromatic >= 1.0) return true;
                std::vector<cv::Point2f> pts;
                for (int i : g) pts.push_back(to[i]);
                if (gyro_frame && params_.shadow_upright_aspect > 0 && !pts.empty()) {
                    const cv::Rect b = cv::boundingRect(pts);
                    std::vector<float> ys;
                    for (const auto& q : pts) ys.push_back(q.y);
                    std::nth_element(ys.begin(), ys.begin() + ys.size() / 2, ys.end());
                    const bool far = !background_.floor ||
                                     floor_inverse_depth(background_, (ys[ys.size() / 2] - background_.cy) /
                                                                          background_.focal) <
                                         1.0 / params_.shadow_brightness_max_depth_m;
                    if (far && b.height >= params_.shadow_upright_aspect * std::max(1, b.width)) return true;
                }
                if (shadow_share(pts, 3) <= params_.shadow_max_achromatic) return true;
                const double brightness =
                    gyro_frame ? params_.gyro_shadow_max_brightness : params_.shadow_max_brightness;
                if (brightness > 0 && frame.type() == CV_8UC3 && background_.floor) {
                    // On the floor (the corners' median row below the horizon), a shadow only darkens:
                    // a group brighter than the floor around it is an object (a white ball on grey).
                    std::vector<float> ys;
                    for (const auto& p : pts) ys.push_back(p.y);
                    std::nth_element(ys.begin(), ys.begin() + ys.size() / 2, ys.end());
                    const double b = (ys[ys.size() / 2] - background_.cy) / background_.focal;
                    std::vector<float> rs;  // and moving clearly (a static box's parallax is slower)
                    for (int i : g) rs.push_back(plain[i]);
                    std::nth_element(rs.begin(), rs.begin() + rs.size() / 2, rs.end());
                    if (floor_inverse_depth(background_, b) > 1.0 / params_.shadow_brightness_max_depth_m &&
                        rs[rs.size() / 2] > params_.shadow_brightness_min_px &&
                        brighter_than_floor(frame, pts, 3, brightness))
                        return true;
                }
                // A moving shadow: the floor got darker (or lighter), its colour stayed. Or a person
                // grouped with their shadow: the corners whose own window changed colour are theirs.
                if (params_.shadow_rescue_max_achromatic < 0) return false;
                std::vector<int> rescued;
                for (int i : g) {
                    const float a = shadow_share({to[i]}, 3);
                    if (a >= 0 && a <= params_.shadow_rescue_max_achromatic) rescued.push_back(i);
                }
                if (static_cast<int>(rescued.size()) < min_size) return false;
                g = std::move(rescued);
                return true;
            };
            // The groups that are detections: big enough, not a moving shadow (or their rescued corners).
            std::vector<int> kept_family;
            std::unordered_set<int> confirmed_members;  // floor_group_tracked_share (lazily)
            auto keep_groups = [&](std::vector<std::vector<int>>& groups, std::vector<ObjectDetection>& out,
                                   std::vector<std::vector<int>>& kept, const std::vector<int>* fam) {
                for (std::size_t gk = 0; gk < groups.size(); ++gk) {
                    auto& g = groups[gk];
                    for (int i : g) diag_[i].fate = 1;  // grouped, dropped for its size
                    if (static_cast<int>(g.size()) < params_.min_object_features) continue;
                    if (gyro_frame && params_.floor_group_min_features > 0 && background_.floor &&
                        static_cast<int>(g.size()) < params_.floor_group_min_features) {
                        std::vector<float> ys;
                        for (int i : g) ys.push_back(to[i].y);
                        std::nth_element(ys.begin(), ys.begin() + ys.size() / 2, ys.end());
                        int tracked = 0;
                        if (params_.floor_group_tracked_share > 0) {
                            if (confirmed_members.empty())
                                for (const auto& [key, confirmed] : objects_.keys())
                                    if (auto it = carried_.find(key); confirmed && it != carried_.end())
                                        confirmed_members.insert(it->second.begin(), it->second.end());
                            for (int i : g) tracked += confirmed_members.count(vectors[i].track_id) > 0;
                        }
                        const bool tracked_on = params_.floor_group_tracked_share > 0 &&
                                                tracked >= params_.floor_group_tracked_share * g.size();
                        if (!tracked_on &&
                            floor_inverse_depth(background_,
                                                (ys[ys.size() / 2] - background_.cy) / background_.focal) >
                                1.0 / params_.floor_group_max_depth_m)
                            continue;  // a small group on the near floor
                    }
                    for (int i : g) diag_[i].fate = 2;  // ... dropped as a shadow
                    if (!not_shadow(g, params_.min_object_features)) continue;
                    if (params_.change_min_share > 0 && !change_.empty()) {
                        // On no change: floor corners moved by the fitted translation's error, a static
                        // box's parallax, a wall (the image there is the previous one, warped).
                        int on = 0;
                        for (int i : g) on += on_change(to[i]);
                        if (on < params_.change_min_share * static_cast<double>(g.size())) continue;
                    }
                    for (int i : g) diag_[i].fate = 3;  // a detection
                    if (params_.group_min_straightness > 0) {
                        // Moved consistently: LK's slips and jitter on still structure go back and forth.
                        std::vector<float> st;
                        for (int i : g)
                            if (straightness[i] >= 0) st.push_back(straightness[i]);
                        if (static_cast<int>(st.size()) >= params_.min_object_features) {
                            std::nth_element(st.begin(), st.begin() + st.size() / 2, st.end());
                            if (st[st.size() / 2] < params_.group_min_straightness) continue;
                        }
                    }
                    std::vector<cv::Point2f> pts;
                    for (int i : g) pts.push_back(to[i]);
                    TrackedObject o = object_from_points(pts, 0);
                    if (params_.group_min_mover_share > 0) {
                        // Scattered single movers among many still corners (LK slips on a repetitive texture)
                        // are not an object: the group must hold that share of the corners in its box.
                        int inside = 0;
                        for (int i = 0; i < n; ++i)
                            inside += o.bbox.contains(cv::Point(cvRound(to[i].x), cvRound(to[i].y)));
                        if (static_cast<double>(g.size()) < params_.group_min_mover_share * inside) continue;
                    }
                    out.push_back(detection_of(g));
                    kept.push_back(std::move(g));
                    if (fam) kept_family.push_back((*fam)[gk]);
                }
            };
            if (split_any && !unsplit.empty()) {
                std::vector<ObjectDetection> before;
                std::vector<std::vector<int>> unused;
                keep_groups(unsplit, before, unused, nullptr);
                for (const auto& d : before) group_boxes.push_back(d.bbox);
            }
            keep_groups(members, detections, kept, &family);
            members = std::move(kept);
            const std::size_t n_detected = detections.size();
            for (auto& g : expanding) {
                ObjectDetection d = detection_of(g);
                bool overlaps = false;
                for (std::size_t k = 0; k < n_detected && params_.expansion_skip_detected; ++k)
                    overlaps |= (d.bbox & detections[k].bbox).area() > 0;
                if (overlaps) continue;
                for (int i : g) diag_[i].mover = true, diag_[i].fate = 3;
                detections.push_back(d);
                members.push_back(std::move(g));
                kept_family.push_back(-static_cast<int>(members.size()));  // a family of its own
            }
            if (!(split_any && !unsplit.empty()))
                for (const auto& d : detections) group_boxes.push_back(d.bbox);
            if (params_.carry_members > 0) {
                // Objects carried by their corners (session 7). A member moves when its residual (or its
                // window sum, steadily) exceeds carry_moving_factor x this frame's mover thresholds.
                const double f = params_.carry_moving_factor;
                std::vector<uchar> moving(n, 0);
                for (int i = 0; i < n; ++i) {
                    const double now = params_.carry_moving_rule == 1 ? threshold : f * threshold;
                    const double wf = params_.carry_window_factor > 0 ? params_.carry_window_factor : f;
                    moving[i] = residual[i] > now || (window[i] > wf * window_threshold && steady[i]);
                    hist[i]->still = moving[i] ? 0 : hist[i]->still + 1;
                }
                std::unordered_map<int, int> index_of;
                index_of.reserve(n);
                for (int i = 0; i < n; ++i) index_of[vectors[i].track_id] = i;
                // Each object's members alive in this frame (flow indices), and corner -> object.
                std::unordered_map<int, std::vector<int>> alive;
                std::unordered_map<int, int> key_of;
                for (const auto& [key, ids] : carried_) {
                    auto& a = alive[key];
                    for (int id : ids) {
                        auto it = index_of.find(id);
                        if (it == index_of.end()) continue;
                        a.push_back(it->second);
                        key_of.emplace(it->second, key);
                    }
                }
                // A group holding carry_overlap of its corners from one object's members is that object's;
                // the groups of one object are merged (a person's legs and body).
                std::vector<int> group_key(members.size(), -1), group_votes(members.size(), 0);
                for (std::size_t gi = 0; gi < members.size(); ++gi) {
                    std::unordered_map<int, int> votes;
                    for (int i : members[gi])
                        if (auto it = key_of.find(i); it != key_of.end()) ++votes[it->second];
                    int best = -1, best_votes = 0;
                    for (const auto& [key, v] : votes)
                        if (v > best_votes || (v == best_votes && key < best)) best = key, best_votes = v;
                    if (best_votes >= std::max(2.0, params_.carry_overlap * members[gi].size()))
                        group_key[gi] = best, group_votes[gi] = best_votes;
                }
                // The group with the most votes holds the key; the others of that key join it when their
                // boxes are within carry_merge_gap_px of its box, else they are groups of their own.
                auto box_of = [&](const std::vector<int>& g) {
                    std::vector<cv::Point2f> pts;
                    for (int i : g) pts.push_back(to[i]);
                    return object_from_points(pts, 0).bbox;
                };
                const int gap = static_cast<int>(params_.carry_merge_gap_px);
                auto near_box = [&](const cv::Rect& a, const cv::Rect& b) {
                    const cv::Rect grown(a.x - gap, a.y - gap, a.width + 2 * gap, a.height + 2 * gap);
                    return (grown & b).area() > 0;
                };
                std::vector<std::vector<int>> merged;
                std::vector<int> merged_key;
                std::vector<int> order(members.size());
                std::iota(order.begin(), order.end(), 0);
                std::stable_sort(order.begin(), order.end(),
                                 [&](int a, int b) { return group_votes[a] > group_votes[b]; });
                std::vector<cv::Rect> merged_box;
                std::vector<std::vector<int>> merged_family;
                auto median_residual = [&](const std::vector<int>& g) {
                    std::vector<float> xs, ys;
                    for (int i : g) xs.push_back(residual_vec[i].x), ys.push_back(residual_vec[i].y);
                    std::nth_element(xs.begin(), xs.begin() + xs.size() / 2, xs.end());
                    std::nth_element(ys.begin(), ys.begin() + ys.size() / 2, ys.end());
                    return cv::Point2f(xs[xs.size() / 2], ys[ys.size() / 2]);
                };
                for (int gi : order) {
                    int key = group_key[gi];
                    auto at =
                        key < 0 ? merged_key.end() : std::find(merged_key.begin(), merged_key.end(), key);
                    const cv::Rect box = box_of(members[gi]);
                    if (at != merged_key.end() && params_.group_split_keep_apart && split_any) {
                        // Parts of one split group stay apart even when they hold one object's members.
                        const std::size_t k = at - merged_key.begin();
                        if (std::find(merged_family[k].begin(), merged_family[k].end(), kept_family[gi]) !=
                            merged_family[k].end())
                            at = merged_key.end(), key = -1;
                    }
                    if (at != merged_key.end() && params_.carry_fragments == 1) continue;  // dropped
                    if (at != merged_key.end() && params_.carry_merge_coherence_px > 0) {
                        // A fragment joins only when its residual motion agrees with the object's group.
                        const cv::Point2f a = median_residual(merged[at - merged_key.begin()]);
                        const cv::Point2f b = median_residual(members[gi]);
                        const double limit = std::max(params_.carry_merge_coherence_px,
                                                      0.5 * std::max(cv::norm(a), cv::norm(b)));
                        if (cv::norm(a - b) > limit) at = merged_key.end(), key = -1;
                    }
                    if (at != merged_key.end() && gap >= 0 &&
                        !near_box(merged_box[at - merged_key.begin()], box))
                        at = merged_key.end(), key = -1;
                    if (at == merged_key.end()) {
                        merged.push_back(members[gi]);
                        merged_key.push_back(key);
                        merged_box.push_back(box);
                        merged_family.push_back({kept_family[gi]});
                    } else {
                        const std::size_t k = at - merged_key.begin();
                        merged[k].insert(merged[k].end(), members[gi].begin(), members[gi].end());
                        merged_box[k] |= box;
                        merged_family[k].push_back(kept_family[gi]);
                    }
                }
                // The object's members that move now but were not movers join its group.
                std::vector<uchar> in_group(n, 0);
                for (const auto& g : merged)
                    for (int i : g) in_group[i] = 1;
                for (std::size_t k = 0; k < merged.size() && params_.carry_augment; ++k) {
                    if (merged_key[k] < 0) continue;
                    const cv::Rect box = merged_box[k];
                    const cv::Rect near(box.x - gap, box.y - gap, box.width + 2 * gap, box.height + 2 * gap);
                    for (int i : alive[merged_key[k]]) {
                        if (!moving[i] || in_group[i]) continue;
                        if (gap >= 0 && !near.contains(cv::Point(cvRound(to[i].x), cvRound(to[i].y))))
                            continue;
                        if (params_.shadow_max_achromatic < 1.0 &&
                            shadow_share({to[i]}, 3) > params_.shadow_max_achromatic)
                            continue;  // a shadow's corner
                        merged[k].push_back(i), in_group[i] = 1;
                    }
                }
                std::vector<std::vector<int>> centre_part(
                    merged.size());  // change_centre: the corners its centre is of
                if ((params_.change_split || params_.change_centre) && change_possible && change_.empty()) {
                    // Only the cells the groups that may split cover (and the dilation's margin).
                    const int cell = params_.change_cell_px, margin = params_.change_dilate + 1;
                    cv::Rect roi;
                    for (const auto& g : merged) {
                        if (static_cast<int>(g.size()) < 2 * params_.min_object_features) continue;
                        std::vector<cv::Point2f> pts;
                        for (int i : g) pts.push_back(to[i]);
                        const cv::Rect b = cv::boundingRect(pts);
                        const cv::Rect c(b.x / cell - margin, b.y / cell - margin,
                                         b.width / cell + 1 + 2 * margin, b.height / cell + 1 + 2 * margin);
                        roi = roi.area() > 0 ? (roi | c) : c;
                    }
                    if (roi.area() > 0) {
                        make_change(roi);
                        for (int i = 0; i < n; ++i)
                            diag_[i].change = change_at(change_, to[i], cell, params_.change_dilate);
                    }
                }
                if ((params_.change_split || params_.change_centre) && !change_.empty()) {
                    // One group over two change blobs (a ball rolling beside a cart, two people): the
                    // corners on each connected component of the change mask are a part; parts holding
                    // at least change_split_min_share of the group (and min_object_features) are split
                    // off, the corners on no blob go with the nearest part's median. The part holding
                    // more of the object's members keeps its key, the others start tracks of their own.
                    // The mask's components over the cells the map covers and the dilation's reach
                    // around them (outside, the map is 0).
                    const int dl = params_.change_dilate;
                    const cv::Rect lab = cv::Rect(change_roi.x - dl, change_roi.y - dl,
                                                  change_roi.width + 2 * dl, change_roi.height + 2 * dl) &
                                         cv::Rect(0, 0, change_.cols, change_.rows);
                    if (blob_labels.empty()) {
                        cv::Mat mask = change_(lab) > params_.change_min;
                        if (dl > 0)
                            cv::dilate(
                                mask, mask,
                                cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * dl + 1, 2 * dl + 1)),
                                cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
                        cv::connectedComponents(mask, blob_labels, 8, CV_32S);
                    }
                    const int cell = params_.change_cell_px;
                    auto blob_of = [&](int i) {
                        const int cx = static_cast<int>(to[i].x / cell) - lab.x;
                        const int cy = static_cast<int>(to[i].y / cell) - lab.y;
                        if (cx < 0 || cy < 0 || cx >= blob_labels.cols || cy >= blob_labels.rows) return 0;
                        return blob_labels.at<int>(cy, cx);
                    };
                    const int min_part = params_.min_object_features;
                    const std::size_t groups_before = merged.size();
                    for (std::size_t k = 0; k < groups_before && merged.size() < 64; ++k) {
                        std::vector<int>& g = merged[k];
                        if (static_cast<int>(g.size()) < 2 * min_part) continue;
                        std::map<int, std::vector<int>> parts;
                        std::vector<int> loose;
                        for (int i : g) {
                            const int b = blob_of(i);
                            (b > 0 ? parts[b] : loose).push_back(i);
                        }
                        const int need = std::max(
                            min_part, static_cast<int>(std::ceil(params_.change_split_min_share * g.size())));
                        std::vector<std::vector<int>> big;
                        std::vector<int> small_parts;
                        for (auto& [b, part] : parts) {
                            if (static_cast<int>(part.size()) >= need)
                                big.push_back(std::move(part));
                            else
                                small_parts.insert(small_parts.end(), part.begin(), part.end());
                        }
                        if (big.size() >= 2 && params_.change_split_side_by_side) {
                            // Only parts side by side (a ball beside a cart, people abreast), not one
                            // person's parts stacked (legs, body, the feet's shadow): their corners'
                            // 10-90 % x ranges must not overlap, pairwise with the largest part.
                            auto range = [&](const std::vector<int>& part) {
                                std::vector<float> xs;
                                for (int i : part) xs.push_back(to[i].x);
                                std::sort(xs.begin(), xs.end());
                                return cv::Vec2f(xs[xs.size() / 10], xs[(xs.size() * 9) / 10]);
                            };
                            std::sort(big.begin(), big.end(),
                                      [](const auto& a, const auto& b) { return a.size() > b.size(); });
                            const cv::Vec2f r0 = range(big[0]);
                            std::vector<std::vector<int>> apart{std::move(big[0])};
                            for (std::size_t q = 1; q < big.size(); ++q) {
                                const cv::Vec2f r = range(big[q]);
                                if (r[1] < r0[0] || r[0] > r0[1])
                                    apart.push_back(std::move(big[q]));
                                else
                                    small_parts.insert(small_parts.end(), big[q].begin(), big[q].end());
                            }
                            big = std::move(apart);
                        }
                        if (big.size() >= 2 && params_.change_split_min_aspect > 0) {
                            // Only upright parts besides the largest: a shadow on the floor is wide and low.
                            std::sort(big.begin(), big.end(),
                                      [](const auto& a, const auto& b) { return a.size() > b.size(); });
                            std::vector<std::vector<int>> upright{std::move(big[0])};
                            for (std::size_t q = 1; q < big.size(); ++q) {
                                std::vector<cv::Point2f> pts;
                                for (int i : big[q]) pts.push_back(to[i]);
                                const cv::Rect b = cv::boundingRect(pts);
                                if (b.height >= params_.change_split_min_aspect * b.width)
                                    upright.push_back(std::move(big[q]));
                                else
                                    small_parts.insert(small_parts.end(), big[q].begin(), big[q].end());
                            }
                            big = std::move(upright);
                        }
                        if (big.size() < 2) continue;
                        if (params_.change_centre) {
                            std::size_t largest = 0;
                            for (std::size_t q = 1; q < big.size(); ++q)
                                if (big[q].size() > big[largest].size()) largest = q;
                            centre_part[k] = big[largest];
                            continue;
                        }
                        loose.insert(loose.end(), small_parts.begin(), small_parts.end());
                        std::vector<cv::Point2f> med(big.size());
                        for (std::size_t q = 0; q < big.size(); ++q) {
                            std::vector<float> xs, ys;
                            for (int i : big[q]) xs.push_back(to[i].x), ys.push_back(to[i].y);
                            std::nth_element(xs.begin(), xs.begin() + xs.size() / 2, xs.end());
                            std::nth_element(ys.begin(), ys.begin() + ys.size() / 2, ys.end());
                            med[q] = {xs[xs.size() / 2], ys[ys.size() / 2]};
                        }
                        for (int i : loose) {
                            std::size_t best = 0;
                            double bd = std::numeric_limits<double>::infinity();
                            for (std::size_t q = 0; q < big.size(); ++q)
                                if (cv::norm(to[i] - med[q]) < bd) bd = cv::norm(to[i] - med[q]), best = q;
                            big[best].push_back(i);
                        }
                        const int key = merged_key[k];
                        std::size_t keeper = 0;
                        if (key >= 0) {
                            int best_votes = -1;
                            for (std::size_t q = 0; q < big.size(); ++q) {
                                int v = 0;
                                for (int i : big[q])
                                    if (auto it = key_of.find(i); it != key_of.end() && it->second == key)
                                        ++v;
                                if (v > best_votes) best_votes = v, keeper = q;
                            }
                        }
                        g = std::move(big[keeper]);
                        for (std::size_t q = 0; q < big.size(); ++q) {
                            if (q == keeper) continue;
                            merged.push_back(std::move(big[q]));
                            merged_key.push_back(-1);
                        }
                    }
                }
                if (gyro_frame && params_.motion_split_min_px > 0) {
                    // Two movers side by side whose change blobs touch (a ball rolling beside a cart, a
                    // ball at a person's side) are one group after change_split, centred on the larger.
                    // 2-means on the corners' residual motions, started from a cut across their principal
                    // direction; the parts must differ clearly in motion, lie side by side (their corners'
                    // x ranges between the motion_split_x_quantile's apart: a person's legs swing under
                    // the body, not beside it), keep the difference over the last frames and not be
                    // moving shadows. The part holding more of the object's members keeps its key;
                    // repeated on the parts. Only after the object's group passed the tests in
                    // motion_split_persist_frames frames in a row: a walking person's legs, feet and
                    // shadow move apart for part of a step, two objects for longer (docs/tracking.md).
                    const std::vector<cv::Point2f>& mv =
                        params_.motion_split_history ? velocity : residual_vec;
                    const int min_part = params_.min_object_features;
                    auto x_range = [&](const std::vector<int>& part) {
                        std::vector<float> xs;
                        for (int i : part) xs.push_back(to[i].x);
                        std::sort(xs.begin(), xs.end());
                        const double q = params_.motion_split_x_quantile;
                        const auto at = [&](double f) {
                            return xs[std::min(xs.size() - 1, static_cast<std::size_t>(f * xs.size()))];
                        };
                        return cv::Vec2f(at(q), at(1 - q));
                    };
                    for (std::size_t k = 0; k < merged.size() && merged.size() < 64; ++k) {
                        const std::vector<int>& g = merged[k];
                        const int gn = static_cast<int>(g.size());
                        if (gn < 2 * std::max(min_part, params_.motion_split_min_features)) continue;
                        cv::Point2f mean(0, 0);
                        for (int i : g) mean += mv[i];
                        mean /= static_cast<float>(gn);
                        double sxx = 0, sxy = 0, syy = 0;
                        for (int i : g) {
                            const cv::Point2f d = mv[i] - mean;
                            sxx += d.x * d.x, sxy += d.x * d.y, syy += d.y * d.y;
                        }
                        const double a = 0.5 * std::atan2(2 * sxy, sxx - syy);
                        const cv::Point2f dir(static_cast<float>(std::cos(a)),
                                              static_cast<float>(std::sin(a)));
                        std::vector<uchar> side(gn);
                        for (int q = 0; q < gn; ++q) side[q] = (mv[g[q]] - mean).dot(dir) > 0;
                        cv::Point2f c0, c1;
                        int n0 = 0, n1 = 0;
                        for (int it = 0; it < 8; ++it) {
                            cv::Point2f s0(0, 0), s1(0, 0);
                            n0 = n1 = 0;
                            for (int q = 0; q < gn; ++q)
                                if (side[q])
                                    s1 += mv[g[q]], ++n1;
                                else
                                    s0 += mv[g[q]], ++n0;
                            if (!n0 || !n1) break;
                            c0 = s0 / n0, c1 = s1 / n1;
                            bool moved = false;
                            for (int q = 0; q < gn; ++q) {
                                const uchar s = cv::norm(mv[g[q]] - c1) < cv::norm(mv[g[q]] - c0);
                                moved |= s != side[q], side[q] = s;
                            }
                            if (!moved) break;
                        }
                        n1 = static_cast<int>(std::count(side.begin(), side.end(), 1)), n0 = gn - n1;
                        const int need =
                            std::max(std::max(min_part, params_.motion_split_min_features),
                                     static_cast<int>(std::ceil(params_.motion_split_min_share * gn)));
                        const double sep = cv::norm(c0 - c1);
                        if (n0 < need || n1 < need) continue;
                        if (sep <=
                            std::max(params_.motion_split_min_px,
                                     params_.motion_split_relative * std::max(cv::norm(c0), cv::norm(c1))))
                            continue;
                        std::vector<int> pa, pb;
                        for (int q = 0; q < gn; ++q) (side[q] ? pb : pa).push_back(g[q]);
                        const cv::Vec2f ra = x_range(pa), rb = x_range(pb);
                        if (!(rb[1] < ra[0] || rb[0] > ra[1])) continue;
                        if (params_.motion_split_frames > 0 && wn > 0) {
                            // Two objects keep their difference in motion; a person's parts swap it as
                            // the legs swing and stand: in each of the last frames, part b's mean residual
                            // must lead part a's along the split's direction by motion_split_lead_px.
                            const cv::Point2f u = (c1 - c0) / static_cast<float>(sep);
                            const int frames = std::min(params_.motion_split_frames, wn);
                            bool lead = true;
                            for (int lag = 1; lag <= frames && lead; ++lag) {
                                cv::Point2f sa(0, 0), sb(0, 0);
                                int na = 0, nb = 0;
                                for (int q = 0; q < gn; ++q) {
                                    const CornerHistory& h = *hist[g[q]];
                                    if (h.count < lag) continue;
                                    const cv::Point2f r = h.residuals[(h.head - lag + wn) % wn];
                                    if (side[q])
                                        sb += r, ++nb;
                                    else
                                        sa += r, ++na;
                                }
                                if (na < min_part || nb < min_part) break;  // too little history left
                                lead = (sb / nb - sa / na).dot(u) > params_.motion_split_lead_px;
                            }
                            if (!lead) continue;
                        }
                        if (params_.motion_split_shadow_test) {
                            // Neither part a moving shadow (a person's shadow moves unlike the body).
                            std::vector<int> ca = pa, cb = pb;
                            if (!not_shadow(ca, need) || !not_shadow(cb, need)) continue;
                        }
                        const int key = merged_key[k];
                        if (params_.motion_split_persist_frames > 1) {
                            // Two objects stay two for a while; a person's parts move apart only for part
                            // of a step: the object's group must have passed the tests in this many frames
                            // in a row (an object's id is its key).
                            if (key < 0) continue;
                            auto& st = motion_split_streak_[key];
                            if (st.frame != result.frame)  // (a part left here may pass again)
                                st.count = st.frame == result.frame - 1 ? st.count + 1 : 1;
                            st.frame = result.frame;
                            if (st.count < params_.motion_split_persist_frames) continue;
                        }
                        if (key >= 0) {
                            int va = 0, vb = 0;
                            for (int i : pa)
                                if (auto it = key_of.find(i); it != key_of.end() && it->second == key) ++va;
                            for (int i : pb)
                                if (auto it = key_of.find(i); it != key_of.end() && it->second == key) ++vb;
                            if (vb > va) std::swap(pa, pb);
                        }
                        if (k < centre_part.size()) centre_part[k].clear();
                        merged[k] = std::move(pa);
                        merged.push_back(std::move(pb));
                        merged_key.push_back(-1);
                        --k;  // the part left here may split again
                    }
                    if (motion_split_streak_.size() > 64)
                        for (auto it = motion_split_streak_.begin(); it != motion_split_streak_.end();)
                            it = it->second.frame < result.frame ? motion_split_streak_.erase(it)
                                                                 : std::next(it);
                }
                if (params_.group_split_x_aspect > 0) {
                    // Two objects side by side in one group (people walking abreast, a ball by a cart):
                    // the group's corners form two modes along x, farther apart than group_split_x_aspect
                    // times the group's height (one upright person is narrower than that; their feet and
                    // shadow lie below them, not beside them). 2-means on x; the part holding more of the
                    // object's members keeps its key, the other starts a track of its own.
                    const int min_part = params_.min_object_features;
                    for (std::size_t k = 0; k < merged.size() && merged.size() < 64; ++k) {
                        std::vector<int>& g = merged[k];
                        if (static_cast<int>(g.size()) < 2 * min_part) continue;
                        std::vector<int> sorted_g = g;
                        std::sort(sorted_g.begin(), sorted_g.end(),
                                  [&](int a, int b) { return to[a].x < to[b].x; });
                        const int gn = static_cast<int>(sorted_g.size());
                        float y0 = to[sorted_g[0]].y, y1 = y0;
                        for (int i : sorted_g) y0 = std::min(y0, to[i].y), y1 = std::max(y1, to[i].y);
                        const double height = std::max(1.0f, y1 - y0);
                        // The best 2-means cut of the sorted x positions (least within-part scatter).
                        std::vector<double> pre(gn + 1, 0), pre2(gn + 1, 0);
                        for (int t = 0; t < gn; ++t) {
                            const double x = to[sorted_g[t]].x;
                            pre[t + 1] = pre[t] + x, pre2[t + 1] = pre2[t] + x * x;
                        }
                        auto scatter = [&](int a, int b) {  // [a, b)
                            const double m = b - a, sx = pre[b] - pre[a];
                            return pre2[b] - pre2[a] - sx * sx / m;
                        };
                        const int need =
                            std::max(min_part, static_cast<int>(params_.group_split_x_share * gn));
                        int cut = -1;
                        double best_cost = std::numeric_limits<double>::infinity();
                        for (int t = need; t <= gn - need; ++t) {
                            const double c = scatter(0, t) + scatter(t, gn);
                            if (c < best_cost) best_cost = c, cut = t;
                        }
                        if (cut < 0) continue;
                        const double ma = (pre[cut]) / cut, mb = (pre[gn] - pre[cut]) / (gn - cut);
                        if (mb - ma < params_.group_split_x_aspect * height) continue;
                        std::vector<int> a(sorted_g.begin(), sorted_g.begin() + cut),
                            b(sorted_g.begin() + cut, sorted_g.end());
                        // Both parts span most of the group's height (two objects side by side), not a
                        // sliver at one side (the wall's or the floor's corners beside one object).
                        auto span = [&](const std::vector<int>& part) {
                            float lo = to[part[0]].y, hi = lo;
                            for (int i : part) lo = std::min(lo, to[i].y), hi = std::max(hi, to[i].y);
                            return static_cast<double>(hi - lo);
                        };
                        if (std::min(span(a), span(b)) < params_.group_split_x_min_height * height) continue;
                        int key = merged_key[k], votes_a = 0, votes_b = 0;
                        if (key >= 0) {
                            for (int i : a)
                                if (auto it = key_of.find(i); it != key_of.end() && it->second == key)
                                    ++votes_a;
                            for (int i : b)
                                if (auto it = key_of.find(i); it != key_of.end() && it->second == key)
                                    ++votes_b;
                        }
                        if (votes_b > votes_a) std::swap(a, b);
                        if (k < centre_part.size()) centre_part[k].clear();
                        g = std::move(a);
                        merged.push_back(std::move(b));
                        merged_key.push_back(-1);
                        --k;  // the part left here may split again
                    }
                }
                detections.clear();
                for (std::size_t k = 0; k < merged.size(); ++k) {
                    detections.push_back(detection_of(merged[k]));
                    if (k < centre_part.size() && !centre_part[k].empty())
                        detections.back().centre = detection_of(centre_part[k]).centre;
                    detections.back().track_key = merged_key[k];
                }
                // Confirmed objects without a group: carried by their moving members, or quiet (not
                // reported coasting) when most of their alive members stand still.
                for (const auto& [key, confirmed] : objects_.keys()) {
                    if (!confirmed ||
                        std::find(merged_key.begin(), merged_key.end(), key) != merged_key.end())
                        continue;
                    const auto& a = alive[key];
                    std::vector<int> mv;
                    for (int i : a)
                        if (moving[i] && !in_group[i]) mv.push_back(i);
                    const int need = params_.carry_min_members;
                    if (static_cast<int>(mv.size()) >= need && 2 * mv.size() >= a.size() &&
                        not_shadow(mv, need)) {
                        detections.push_back(detection_of(mv));
                        detections.back().track_key = key;
                        detections.back().carried = true;
                        for (int i : mv) in_group[i] = 1;
                        merged.push_back(std::move(mv));
                    } else if (params_.carry_still && static_cast<int>(a.size()) >= need) {
                        // Standing still (or momentarily slow): reported where its corners are, as a
                        // coasting object (report_coasting_frames).
                        std::vector<int> st;
                        for (int i : a)
                            if (!in_group[i]) st.push_back(i);
                        if (static_cast<int>(st.size()) >= need) {
                            detections.push_back(detection_of(st));
                            detections.back().track_key = key;
                            detections.back().carried = detections.back().still = true;
                            for (int i : st) in_group[i] = 1;
                            merged.push_back(std::move(st));
                        }
                    } else if (params_.carry_quiet && static_cast<int>(a.size()) >= need) {
                        quiet.push_back(key);
                    }
                }
                members = std::move(merged);
                carry_alive = std::move(alive);
                carry_ids.resize(n);
                carry_still.resize(n);
                for (int i = 0; i < n; ++i)
                    carry_ids[i] = vectors[i].track_id, carry_still[i] = hist[i]->still;
                carry_res = residual_vec;
            }
        }
        history_ = std::move(history);
        if (params_.still_small_max_features > 0 && change_possible && !detections.empty()) {
            // still_small_max_features: the median change under each small detection's corners (the map
            // made, or grown, over the cells they cover).
            const int cell = params_.change_cell_px, margin = params_.change_dilate + 1;
            cv::Rect roi;
            for (std::size_t j = 0; j < detections.size() && j < members.size(); ++j) {
                const auto& g = members[j];
                if (g.empty() || static_cast<int>(g.size()) > params_.still_small_max_features) continue;
                std::vector<cv::Point2f> pts;
                for (int i : g) pts.push_back(result.flow[i].to);
                const cv::Rect b = cv::boundingRect(pts);
                const cv::Rect c(b.x / cell - margin, b.y / cell - margin, b.width / cell + 1 + 2 * margin,
                                 b.height / cell + 1 + 2 * margin);
                roi = roi.area() > 0 ? (roi | c) : c;
            }
            if (roi.area() > 0) {
                roi &= cv::Rect(0, 0, small.cols, small.rows);
                if (change_.empty() || change_roi.area() == 0) {
                    make_change(roi);
                } else if ((roi & change_roi) != roi) {
                    // Only the new cells (a cell's value does not depend on the ROI it was made in).
                    const cv::Mat have = change_;
                    const cv::Rect had = change_roi;
                    make_change(roi);
                    have(had).copyTo(change_(had));
                    change_roi = roi | had;
                }
                for (std::size_t i = 0; i < diag_.size(); ++i)
                    diag_[i].change = change_at(change_, result.flow[i].to, cell, params_.change_dilate);
                det_change.assign(detections.size(), -1.f);
                for (std::size_t j = 0; j < detections.size() && j < members.size(); ++j) {
                    const auto& g = members[j];
                    if (g.empty() || static_cast<int>(g.size()) > params_.still_small_max_features) continue;
                    std::vector<float> v;
                    for (int i : g)
                        v.push_back(change_at(change_, result.flow[i].to, cell, params_.change_dilate));
                    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
                    det_change[j] = v[v.size() / 2];
                }
            }
        }
        if (params_.change_cell_px > 0) {
            if (gyro_frame) {
                prev2_small_ = prev_small_, prev_small_ = small;
                prev_bg_ = background_;
            } else {
                prev2_small_.release(), prev_small_.release();
                prev_bg_ = {};  // a chain link only with the prior
            }
            // This frame for the next one, downsampled only if that one has the prior (grey may be the
            // caller's own image: then a copy). A frame with the prior left its change_input() instead.
            if (gyro_frame)
                prev_grey_.release();
            else
                prev_grey_ = grey.data == frame.data ? grey.clone() : grey;
        }
    }
    if (params_.shadow_max_achromatic < 1.0 && frame.type() == CV_8UC3) frame.copyTo(prev_frame_);
    // The groups' boxes (before carry_members changes the detections: the corners it tops up stay those
    // of the groups).
    last_boxes_ = std::move(group_boxes);
    std::vector<int> det_to_obj;
    if (params_.kalman_ego_compensation && background_.valid && !grey.empty())
        objects_.warp([this](const cv::Point2f& p) { return predict(background_, p); });
    std::vector<int> det_to_key;
    result.objects = objects_.update(detections, &det_to_obj, &det_to_key, &quiet);
    if (params_.carry_members > 0) {
        // Each object's members: this frame's group (or carried corners) and its earlier members still
        // alive, less those still for carry_prune_frames while the object moves and those far from the
        // members' median.
        std::unordered_map<int, std::vector<int>> next;
        // A corner in this frame's group of one object is no longer another's member.
        std::vector<uchar> taken(carry_ids.size(), 0);
        for (std::size_t j = 0; j < detections.size() && j < members.size(); ++j)
            for (int i : members[j]) taken[i] = 1;
        for (std::size_t j = 0; j < detections.size() && j < members.size(); ++j) {
            const int key = det_to_key[j];
            if (key < 0 || carry_ids.empty()) continue;
            std::vector<int> pts = members[j];
            std::vector<uchar> mark = taken;
            // With carry_member_coherence_px: earlier members stay only while their residual agrees with
            // the median residual of this frame's corners (another mover's or the floor's do not).
            cv::Point2f core(0, 0);
            double core_limit = std::numeric_limits<double>::infinity();
            if (params_.carry_member_coherence_px > 0 && !carry_res.empty()) {
                std::vector<float> rx, ry;
                for (int i : members[j]) rx.push_back(carry_res[i].x), ry.push_back(carry_res[i].y);
                std::nth_element(rx.begin(), rx.begin() + rx.size() / 2, rx.end());
                std::nth_element(ry.begin(), ry.begin() + ry.size() / 2, ry.end());
                core = {rx[rx.size() / 2], ry[ry.size() / 2]};
                core_limit = std::max(params_.carry_member_coherence_px, 0.5 * cv::norm(core));
            }
            if (auto it = carry_alive.find(key);
                it != carry_alive.end() && (params_.carry_accumulate || detections[j].carried))
                for (int i : it->second)
                    if (!mark[i] && carry_still[i] < params_.carry_prune_frames &&
                        (carry_res.empty() || cv::norm(carry_res[i] - core) <= core_limit))
                        pts.push_back(i), mark[i] = 1;
            std::vector<float> xs, ys;
            for (int i : members[j]) xs.push_back(result.flow[i].to.x), ys.push_back(result.flow[i].to.y);
            std::nth_element(xs.begin(), xs.begin() + xs.size() / 2, xs.end());
            std::nth_element(ys.begin(), ys.begin() + ys.size() / 2, ys.end());
            const cv::Point2f med(xs[xs.size() / 2], ys[ys.size() / 2]);
            std::vector<float> dist;
            for (int i : pts) dist.push_back(static_cast<float>(cv::norm(result.flow[i].to - med)));
            std::vector<float> sorted = dist;
            std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
            const double limit =
                std::max(params_.carry_min_spread_px, params_.carry_max_spread * sorted[sorted.size() / 2]);
            auto& ids = next[key];
            for (std::size_t k = 0; k < pts.size(); ++k)
                if (dist[k] <= limit) ids.push_back(carry_ids[pts[k]]);
        }
        // Objects alive without a detection keep their members.
        for (const auto& [key, confirmed] : objects_.keys()) {
            (void)confirmed;
            if (next.count(key)) continue;
            auto it = carried_.find(key);
            if (it != carried_.end()) next[key] = std::move(it->second);
        }
        carried_ = std::move(next);
    }
    // Drops the objects `drop` picks, keeping det_to_obj (each detection's object index, which labels its
    // flow vectors) pointing at the same objects.
    auto drop_objects = [&](const auto& drop) {
        std::vector<int> remap(result.objects.size(), -1);
        std::vector<TrackedObject> kept;
        for (std::size_t k = 0; k < result.objects.size(); ++k) {
            if (drop(k)) continue;
            remap[k] = static_cast<int>(kept.size());
            kept.push_back(std::move(result.objects[k]));
        }
        result.objects = std::move(kept);
        for (int& d : det_to_obj) d = d >= 0 ? remap[d] : -1;
    };
    if (params_.report_coasting_frames > 0 && !grey.empty()) {
        // Coasting objects (no features this frame) only while their predicted box stays in the frame.
        const cv::Rect inside(0, 0, grey.cols, grey.rows);
        drop_objects([&](std::size_t k) {
            const TrackedObject& o = result.objects[k];
            return o.features == 0 && (o.bbox & inside) != o.bbox;
        });
    }
    const bool prior_frame = has_rotation_prior_ && !grey.empty() && background_.valid &&
                             (params_.gyro_weight > 0 || params_.gyro_pitch_weight > 0);
    if (params_.coast_min_moving > 0 && prior_frame) {
        // Coasting objects only while corners still move under their predicted box (coast_min_moving).
        const int m = static_cast<int>(std::lround(params_.coast_moving_margin_px));
        drop_objects([&](std::size_t k) {
            const TrackedObject& o = result.objects[k];
            if (o.features != 0) return false;
            const cv::Rect r(o.bbox.x - m, o.bbox.y - m, o.bbox.width + 2 * m, o.bbox.height + 2 * m);
            int c = 0;
            for (const auto& p : moving_now) c += r.contains(cv::Point(cvRound(p.x), cvRound(p.y)));
            return c < params_.coast_min_moving;
        });
    }
    if (params_.still_small_max_features > 0 && prior_frame && !det_change.empty()) {
        // A small object that stayed on no change (still_small_max_features): a corner sliding where a
        // near edge crosses a far one, not a mover; reported only while another object is (apart from it).
        std::vector<uchar> still(result.objects.size(), 0);
        const int win = std::clamp(params_.still_small_frames, 1, 31);
        for (std::size_t j = 0; j < det_change.size() && j < det_to_obj.size(); ++j) {
            const int k = det_to_obj[j];
            if (k < 0 || det_change[j] < 0) continue;
            const TrackedObject& o = result.objects[static_cast<std::size_t>(k)];
            if (o.features <= 0 || o.features > params_.still_small_max_features) continue;
            const bool now = det_change[j] < params_.still_small_max_change;
            auto& h = still_history_[o.id];
            h.bits = ((h.bits << 1) | (now ? 1u : 0u)) & ((1u << win) - 1u);
            h.count = std::min(h.count + 1, win);
            if (now && h.count >= win && std::popcount(h.bits) >= params_.still_small_min_frames)
                still[static_cast<std::size_t>(k)] = 1;
        }
        const int apart = static_cast<int>(std::lround(params_.still_small_apart_px));
        auto gap = [](const cv::Rect& a, const cv::Rect& b) {
            return std::max({a.x - (b.x + b.width), b.x - (a.x + a.width), a.y - (b.y + b.height),
                             b.y - (a.y + a.height), 0});
        };
        std::vector<uchar> drop(result.objects.size(), 0);
        for (std::size_t k = 0; k < result.objects.size(); ++k) {
            if (!still[k]) continue;
            const TrackedObject& o = result.objects[k];
            for (std::size_t m = 0; m < result.objects.size() && !drop[k]; ++m)
                drop[k] = m != k && result.objects[m].features >= o.features &&
                          gap(result.objects[m].bbox, o.bbox) > apart;
        }
        // Forget the objects that ended (those reported now, the dropped ones too, stay).
        if (still_history_.size() > 2 * result.objects.size() + 8) {
            std::unordered_map<int, StillHistory> alive;
            for (const auto& o : result.objects)
                if (auto it = still_history_.find(o.id); it != still_history_.end()) alive.emplace(*it);
            still_history_ = std::move(alive);
        }
        drop_objects([&](std::size_t k) { return drop[k] != 0; });
    }
    if (params_.feet_below_share > 0 && prior_frame && result.objects.size() >= 2) {
        // An object at another's feet (feet_below_share): the person's feet or shadow, tracked apart.
        std::vector<int> feet;
        without_feet(result.objects, params_, &feet);  // -1: at another's feet
        drop_objects([&](std::size_t k) { return feet[k] < 0; });
    }
    for (std::size_t j = 0; j < members.size(); ++j) {
        for (int i : members[j]) {
            result.flow[i].cluster = det_to_obj[j];
            result.flow[i].object = det_to_obj[j] >= 0;
        }
    }
    result.moving_object = !result.objects.empty();
    has_rotation_prior_ = false;  // the prior was for this frame only
    result.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return result;
}

}  // namespace ers::tracking
