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

cv::Vec3d structure_tensor(const cv::Mat& grey, const cv::Point2f& at, int radius) {
    const int cx = cvRound(at.x), cy = cvRound(at.y);
    const int x0 = std::max(1, cx - radius), x1 = std::min(grey.cols - 2, cx + radius);
    const int y0 = std::max(1, cy - radius), y1 = std::min(grey.rows - 2, cy + radius);
    // In integers (the same sums a double adds exactly: products <= 255^2, far under 2^53), 64-bit for any
    // radius.
    std::int64_t gxx = 0, gxy = 0, gyy = 0;
    for (int y = y0; y <= y1; ++y) {
        const uchar* up = grey.ptr<uchar>(y - 1);
        const uchar* row = grey.ptr<uchar>(y);
        const uchar* down = grey.ptr<uchar>(y + 1);
        int rxx = 0, rxy = 0, ryy = 0;  // one row: at most 2^31 / 255^2 = 33025 pixels
        for (int x = x0; x <= x1; ++x) {
            const int ix = row[x + 1] - row[x - 1], iy = down[x] - up[x];
            rxx += ix * ix, rxy += ix * iy, ryy += iy * iy;
        }
        gxx += rxx, gxy += rxy, gyy += ryy;
    }
    return {static_cast<double>(gxx), static_cast<double>(gxy), static_cast<double>(gyy)};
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
    floor_split_streak_.clear();
    own_group_streak_.clear();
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
    small_boxes_.clear();
    blob_boxes_.clear();
    blob_age_ = 0;
    still_history_.clear();
    remnants_.clear();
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

}  // namespace ers::tracking
