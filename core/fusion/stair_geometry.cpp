#include "fusion/stair_geometry.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "fusion/camera_distance.hpp"

namespace ers::fusion {

namespace {

/// A fast projector of heading-frame points (x forward, z up, on the ROI's central column) to image rows:
/// the camera-frame point is x a + z b + e, so a row costs a few multiplications and one division.
struct RowProjector {
    double ay = 0, az = 0, by = 0, bz = 0, ey = 0, ez = 0;  // y and z components of a, b, e
    double fy = 0, cy = 0;
    RowProjector() = default;
    RowProjector(const Eigen::Matrix3d& Rt, const Eigen::Vector3d& c, double fy_, double cy_, double lateral)
        : fy(fy_), cy(cy_) {
        const Eigen::Vector3d a = Rt.col(0), b = Rt.col(2), e = Rt * (Eigen::Vector3d(0, lateral, 0) - c);
        ay = a.y(), az = a.z(), by = b.y(), bz = b.z(), ey = e.y(), ez = e.z();
    }
    double row(double x, double z) const {
        const double pz = x * az + z * bz + ez;
        if (pz <= 1e-6) return NAN;
        return fy * (x * ay + z * by + ey) / pz + cy;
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

/// Clips the profile at the q-quantile of its |value| and scales it to [-1, 1] (the cap it was divided by
/// in `cap_out`, 1 when not scaled); returns its mean |value| afterwards. q <= 0: left as it is (the mean
/// |value| is returned all the same).
double clip_profile(Profile& p, double q, double* cap_out) {
    if (p.value.empty()) return 0.0;
    *cap_out = 1.0;
    if (q > 0) {
        std::vector<double> a(p.value.size());
        for (std::size_t i = 0; i < a.size(); ++i) a[i] = std::abs(p.value[i]);
        const auto k = static_cast<std::size_t>(std::clamp(q, 0.0, 1.0) * (a.size() - 1));
        std::nth_element(a.begin(), a.begin() + k, a.end());
        const double cap = a[k];
        if (cap > 1e-6) {
            for (double& v : p.value) v = std::clamp(v / cap, -1.0, 1.0);
            *cap_out = cap;
        }
    }
    double mean_abs = 0;
    for (double v : p.value) mean_abs += std::abs(v);
    return mean_abs / p.value.size();
}

Profile tilted_profile(const cv::Mat& gy, cv::Point origin, double uc, double tilt, int x0, int x1, double y0,
                       double y1, double step) {
    // gy covers image pixels from `origin` on (the band the gradient was computed over).
    Profile p;
    p.y0 = y0;
    p.step = step;
    const int n = std::max(0, static_cast<int>((y1 - y0) / step) + 1);
    p.value.assign(static_cast<std::size_t>(n), 0.0);
    x0 = std::clamp(x0, origin.x, origin.x + gy.cols - 1);
    x1 = std::clamp(x1, origin.x, origin.x + gy.cols - 1);
    if (x1 <= x0) return p;
    // Columns whose row offset along the tilt, (x + 0.5 - uc) tilt, rounds to the same 1/8 pixel share their
    // interpolation weights: their rows are summed first and sampled once (a run of columns for a small
    // tilt; the offsets inside a run spread +-1/16 px around its own, which blurs but does not shift).
    constexpr double kQuantum = 8.0;
    struct Run {
        long q;
        int xa, cols;
    };
    std::vector<Run> runs;
    for (int xa = x0; xa < x1;) {
        const long q = std::lround((xa + 0.5 - uc) * tilt * kQuantum);
        int xb = xa + 1;
        while (xb < x1 && std::lround((xb + 0.5 - uc) * tilt * kQuantum) == q) ++xb;
        runs.push_back({q, xa, xb - xa});
        xa = xb;
    }
    const int rows = gy.rows;
    auto run_sum = [&](const Run& run, int yi) {
        const float* r = gy.ptr<float>(yi) + (run.xa - origin.x);
        double sum = 0;
        for (int c = 0; c < run.cols; ++c) sum += r[c];
        return sum;
    };
    // Sample i of a run with offset q / 8 px interpolates the run's row sums at y0 + i step + q / 8 - 0.5
    // (pixel centres at +0.5); only samples whose two rows are inside gy count.
    auto sample_runs = [&](int i, double* total, int* count) {
        for (const Run& run : runs) {
            const double yy = y0 + i * step + (run.q / kQuantum - 0.5 - origin.y);
            const int yi = static_cast<int>(std::floor(yy));
            if (yi < 0 || yi + 1 >= rows) continue;
            const double a = yy - yi;
            *total += (1 - a) * run_sum(run, yi) + a * run_sum(run, yi + 1);
            *count += run.cols;
        }
    };
    // With many runs (a tilted flight) the runs' row sums are first spread onto one 1/8 px grid (run q's
    // row yi at 8 yi - q): a sample is then the linear interpolation kernel over that grid (15 taps), the
    // same weights as interpolating every run on its own. Needs samples on the 1/8 px grid.
    const double y8 = (y0 - 0.5 - origin.y) * kQuantum, s8 = step * kQuantum;
    const bool on_grid = y8 == std::floor(y8) && s8 == std::floor(s8) && s8 > 0;
    if (runs.size() < 8 || !on_grid || rows < 2) {
        std::vector<double> sums(static_cast<std::size_t>(rows));
        std::vector<double> total(static_cast<std::size_t>(n), 0.0);
        std::vector<int> count(static_cast<std::size_t>(n), 0);
        for (const Run& run : runs) {
            for (int yi = 0; yi < rows; ++yi) sums[static_cast<std::size_t>(yi)] = run_sum(run, yi);
            const double offset = run.q / kQuantum - 0.5 - origin.y;  // pixel centres at +0.5
            for (int i = 0; i < n; ++i) {
                const double yy = y0 + i * step + offset;
                const int yi = static_cast<int>(std::floor(yy));
                if (yi < 0 || yi + 1 >= rows) continue;
                const double a = yy - yi;
                total[static_cast<std::size_t>(i)] +=
                    (1 - a) * sums[static_cast<std::size_t>(yi)] + a * sums[static_cast<std::size_t>(yi + 1)];
                count[static_cast<std::size_t>(i)] += run.cols;
            }
        }
        for (int i = 0; i < n; ++i)
            if (count[static_cast<std::size_t>(i)] > 0)
                p.value[static_cast<std::size_t>(i)] =
                    total[static_cast<std::size_t>(i)] / count[static_cast<std::size_t>(i)];
        return p;
    }
    long qmin = runs.front().q, qmax = runs.front().q;
    for (const Run& run : runs) qmin = std::min(qmin, run.q), qmax = std::max(qmax, run.q);
    const long jmin = -qmax, jmax = 8L * (rows - 1) - qmin;  // grid positions 8 yi - q
    std::vector<double> grid(static_cast<std::size_t>(jmax - jmin + 1), 0.0);
    for (const Run& run : runs)
        for (int yi = 0; yi < rows; ++yi)
            grid[static_cast<std::size_t>(8L * yi - run.q - jmin)] += run_sum(run, yi);
    const int all_cols = x1 - x0;
    auto floor8 = [](long v) { return v >= 0 ? v / 8 : -((-v + 7) / 8); };
    const long Y8 = std::lround(y8), S8 = std::lround(s8);
    for (int i = 0; i < n; ++i) {
        const long P = Y8 + i * S8;  // the sample's row (times 8) before the run's offset
        double total = 0;
        int count = 0;
        // Every run's two rows inside gy: the kernel over the grid; else run by run.
        if (floor8(P + qmin) >= 0 && floor8(P + qmax) + 1 <= rows - 1) {
            for (long dj = -7; dj <= 7; ++dj) {
                const long j = P + dj;
                if (j < jmin || j > jmax) continue;
                total += grid[static_cast<std::size_t>(j - jmin)] * ((8 - std::abs(dj)) / 8.0);
            }
            count = all_cols;
        } else {
            sample_runs(i, &total, &count);
        }
        if (count > 0) p.value[static_cast<std::size_t>(i)] = total / count;
    }
    return p;
}

struct Fit {
    double score = -1, riser = 0, tread = 0, distance = 0;
    int edges = 0;
};

/// What a frame shows of a flight: the signed edge profile along the steps' tilt, and the projector of
/// heading-frame points on the ROI's central column to image rows.
struct Evidence {
    bool ok = false;
    std::vector<Profile> profiles;  // one per channel scored (grey, or B, G, R)
    RowProjector proj;
    double top = 0, bottom = 0;  // rows of the searched area
    double mean_abs = 0;         // the profiles' mean |value| summed over channels (their noise level)
    std::vector<double> caps;    // per profile: the |gradient| it was clipped at (grey levels per pixel)
    std::vector<double> packed;  // the profiles interleaved (3 values per sample, 0 for a missing channel)
    double packed_y0 = 0, packed_inv_step = 4.0;
    std::size_t packed_n = 0;
    /// The channels' values at row y, summed into acc[0..2] with weight w (+1 foot, -1 nose).
    void add_at(double y, double w, double* acc) const {
        const double f = (y - packed_y0) * packed_inv_step;
        if (!(f >= 0) || f >= packed_n - 1.0) return;
        const auto i = static_cast<std::size_t>(f);
        const double a = (f - i) * w, b = w - a;
        const double* v = packed.data() + 3 * i;
        acc[0] += b * v[0] + a * v[3];
        acc[1] += b * v[1] + a * v[4];
        acc[2] += b * v[2] + a * v[5];
    }
    int max_steps = 0;
    bool free_first_foot = false;     // StairGeometryParams::free_first_foot_sign
    double interaction_sigma = 0;     // the profile's blur (pixels, 1 sd); 0: edges do not interact
    std::vector<double> interaction;  // peak shift over sigma, per 1/16 of (separation / sigma)
    double interaction_scale = 0;     // 16 / interaction_sigma: table entries per pixel of separation
    double sqrt_n[2 * 32 + 2] = {};   // sqrt(n) for the score's normalisation by the edges counted
    double row(double x, double z) const { return proj.row(x, z); }
    /// How far an edge's profile peak moves away from a neighbouring edge of opposite sign `u` rows off
    /// (signed: away from it).
    double interaction_shift(double u) const {
        const double a = std::abs(u) * interaction_scale;
        const auto i = static_cast<std::size_t>(a);
        if (i + 1 >= interaction.size()) return 0.0;
        const double f = a - i;
        const double v = ((1 - f) * interaction[i] + f * interaction[i + 1]) * interaction_sigma;
        return u > 0 ? v : -v;
    }
};

/// The peak of g(y) - g(y - u) (unit Gaussians) near y = 0 lies at y = -shift(u); the table holds shift(u)
/// for u = 0, 1/16, ... 6 (sigmas). Below ~1 sigma the two peaks merge; the shift is held at its value there.
const std::vector<double>& interaction_table() {
    static const std::vector<double> table = [] {
        std::vector<double> t;
        for (int i = 0; i <= 6 * 16; ++i) {
            const double u = std::max(1.0, i / 16.0);
            double best = -1e9, at = 0;
            for (double y = -3.0; y <= u / 2; y += 0.001) {
                const double f = std::exp(-0.5 * y * y) - std::exp(-0.5 * (y - u) * (y - u));
                if (f > best) best = f, at = y;
            }
            t.push_back(-at);
        }
        t.back() = 0.0;
        return t;
    }();
    return table;
}

Evidence gather_evidence(const cv::Mat& frame, const cv::Rect& roi_in, const CameraIntrinsics& K,
                         const CameraPose& pose, const StairGeometryParams& P,
                         std::vector<cv::Vec4f>* segments) {
    Evidence ev;
    ev.max_steps = P.max_steps;
    ev.free_first_foot = P.free_first_foot_sign;
    ev.interaction_sigma = P.edge_interaction_sigma_px;
    if (ev.interaction_sigma > 0) ev.interaction = interaction_table();
    if (ev.interaction_sigma > 0) ev.interaction_scale = 16.0 / ev.interaction_sigma;
    for (int i = 0; i < static_cast<int>(std::size(ev.sqrt_n)); ++i)
        ev.sqrt_n[i] = std::sqrt(static_cast<double>(i));
    if (frame.empty()) return ev;
    const cv::Rect image(0, 0, frame.cols, frame.rows);
    const cv::Rect roi = roi_in & image;
    if (roi.width < 8 || roi.height < 8) return ev;
    // Look a little beyond the ROI: the cascade's box is loose.
    const int pad_y = std::max(4, roi.height / 6);
    const cv::Rect area = cv::Rect(roi.x, roi.y - pad_y, roi.width, roi.height + 2 * pad_y) & image;
    // Only the rows the profile can reach are converted: the area and the steepest tilt's reach.
    const int max_reach =
        static_cast<int>(std::ceil(std::tan(P.max_line_angle_deg * M_PI / 180.0) * roi.width / 2.0)) + 4;
    const cv::Rect region =
        cv::Rect(roi.x, area.y - max_reach, roi.width, area.height + 2 * max_reach) & image;
    cv::Mat grey_region;
    if (frame.channels() == 3)
        cv::cvtColor(frame(region), grey_region, cv::COLOR_BGR2GRAY);
    else
        grey_region = frame(region);
    const auto local = [&](const cv::Rect& r) { return r - region.tl(); };

    cv::Mat blurred;
    cv::GaussianBlur(grey_region(local(area)), blurred, cv::Size(5, 5), 1.0);
    // Step edges as near-horizontal line segments (Canny + probabilistic Hough): their median tilt is the
    // image's roll at the stairs.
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
        if (segments) segments->emplace_back(l[0] + area.x, l[1] + area.y, l[2] + area.x, l[3] + area.y);
    }
    double tilt = 0;
    if (!tilts.empty()) {
        std::nth_element(tilts.begin(), tilts.begin() + tilts.size() / 2, tilts.end());
        tilt = tilts[tilts.size() / 2];
    } else {
        tilt = std::tan(-pose.roll);
    }
    // The vertical gradient only where the profile samples it (the area and the tilt's reach).
    const double uc = roi.x + roi.width / 2.0;
    const int margin = roi.width / 6;
    const int reach = std::min(max_reach, static_cast<int>(std::ceil(std::abs(tilt) * roi.width / 2.0)) + 4);
    const cv::Rect band = cv::Rect(roi.x, area.y - reach, roi.width, area.height + 2 * reach) & region;
    std::vector<cv::Mat> planes;
    if (P.use_colour && frame.channels() == 3)
        cv::split(frame(band), planes);
    else
        planes.push_back(grey_region(local(band)));
    for (const cv::Mat& plane : planes) {
        cv::Mat band_blur, band_gy;
        cv::GaussianBlur(plane, band_blur, cv::Size(3, 3), 0.8);
        cv::Sobel(band_blur, band_gy, CV_32F, 0, 1, 3, 1.0 / 8.0);
        ev.profiles.push_back(tilted_profile(band_gy, band.tl(), uc, tilt, roi.x + margin,
                                             roi.x + roi.width - margin, area.y, area.y + area.height, 0.25));
        double cap = 1.0;
        ev.mean_abs += clip_profile(ev.profiles.back(), P.edge_cap_quantile, &cap);
        ev.caps.push_back(cap);
    }
    if (ev.mean_abs <= 1e-6) return ev;
    ev.packed_n = ev.profiles.front().value.size();
    ev.packed_y0 = ev.profiles.front().y0;
    ev.packed_inv_step = 1.0 / ev.profiles.front().step;
    ev.packed.assign(3 * ev.packed_n, 0.0);
    for (std::size_t c = 0; c < std::min<std::size_t>(3, ev.profiles.size()); ++c)
        for (std::size_t i = 0; i < ev.packed_n; ++i) ev.packed[3 * i + c] = ev.profiles[c].value[i];
    double lateral = 0.0;  // heading-frame y of the ROI's central column at the first riser
    if (auto p = point_on_horizontal_plane(K, pose, uc, roi.y + roi.height, 0.0)) lateral = p->y();
    ev.proj = RowProjector(pose.world_from_camera().transpose(), pose.position, K.fy, K.cy, lateral);
    ev.top = area.y;
    ev.bottom = area.y + area.height;
    ev.ok = true;
    return ev;
}

/// The edges of a flight alternate in sign (riser foot, nosing, riser foot, ...), so the signed sum of the
/// profile at the predicted rows, with alternating weights, rewards the true flight only; with colour, each
/// channel's sum counts on its own (a riser may be bluer and darker-red than its tread). The sum over the
/// first k steps, normalised by sqrt(edges), is maximised over k (the visible steps). Edges below the area
/// (the foot out of view) are left out.
double flight_score(const Evidence& ev, double d, double r, double t, int* n_steps, int* n_edges = nullptr) {
    double sum[3] = {0, 0, 0}, best_score = -1;
    // Edge rows from the bottom up: foot 0, nose 0, foot 1, nose 1, ... (one foot beyond the last nose
    // in view: it is that nose's neighbour across the tread).
    constexpr int kMaxSteps = 32, kMaxEdges = 2 * kMaxSteps + 1;
    const int steps = std::min(ev.max_steps, kMaxSteps);
    double rows[kMaxEdges];
    int m = 0;
    for (int k = 0; k <= steps && m + 2 <= kMaxEdges; ++k) {
        const double x = d + k * t;
        const double foot = ev.row(x, k * r);
        if (!std::isfinite(foot)) break;
        rows[m++] = foot;
        if (k == steps) break;
        const double nose = ev.row(x, (k + 1) * r);
        if (!std::isfinite(nose) || nose < ev.top) break;
        rows[m++] = nose;
    }
    // Where the blurred profile peaks: neighbouring edges of opposite sign closer than ~3 sigma push each
    // other's peaks apart (a 2 px tread shows as ~2.5 px), so each edge is looked for where its peak is.
    // The shift is odd in the separation, so each neighbouring pair is looked up once.
    double at[kMaxEdges];
    for (int i = 0; i < m; ++i) at[i] = rows[i];
    if (ev.interaction_sigma > 0)
        for (int i = 0; i + 1 < m; ++i) {
            const double s = ev.interaction_shift(rows[i] - rows[i + 1]);
            at[i] += s;
            at[i + 1] -= s;
        }
    int n = 0;
    double first[3] = {0, 0, 0};  // the first foot's own sum (free_first_foot)
    for (int k = 0; 2 * k + 1 < m; ++k) {
        const double foot = rows[2 * k], nose = rows[2 * k + 1];
        if (foot <= ev.bottom) {
            ev.add_at(at[2 * k], 1.0, k == 0 && ev.free_first_foot ? first : sum);
            ++n;
        }
        if (nose <= ev.bottom) {
            ev.add_at(at[2 * k + 1], -1.0, sum);
            ++n;
        }
        if (k >= 1 && n > 0) {
            const double s = (std::abs(sum[0]) + std::abs(sum[1]) + std::abs(sum[2]) + std::abs(first[0]) +
                              std::abs(first[1]) + std::abs(first[2])) /
                             ev.sqrt_n[n];
            if (s > best_score) {
                best_score = s;
                if (n_steps) *n_steps = k + 1;
                if (n_edges) *n_edges = n;
            }
        }
    }
    return best_score;
}

/// An upper bound of flight_score() over every tread in [ta, tb] (riser r, first riser at d), for pruning
/// the grid search exactly: each edge sweeps the rows between its rows at ta and tb (a row is monotonic in
/// the distance), widened by the largest peak shift a neighbour closer than the shift table's reach can add;
/// over that span channel c's signed contribution lies between the range minimum and maximum of +-value_c
/// (sparse tables). Edges that may count add to the sums, only those that count for every tread to the
/// sqrt(edges) divisor.
struct BoundTable {
    // levels[l][6 i + 2 c] / [6 i + 2 c + 1]: max / -min of channel c over samples i .. i + 2^l - 1
    std::vector<std::vector<double>> levels;
    double y0 = 0, inv_step = 4.0, shift = 0, reach = 0;
    int n = 0;
    explicit BoundTable(const Evidence& ev) {
        n = static_cast<int>(ev.packed_n);
        y0 = ev.packed_y0;
        inv_step = ev.packed_inv_step;
        for (double v : ev.interaction) shift = std::max(shift, std::abs(v));
        shift = ev.interaction_sigma > 0 ? shift * ev.interaction_sigma + 1e-6 : 0.0;
        reach = ev.interaction_sigma > 0
                    ? (ev.interaction.size() - 1.0) / ev.interaction_scale * (1 + 1e-9) + 1e-9
                    : 0.0;
        std::vector<double> base(static_cast<std::size_t>(6 * n));
        for (int i = 0; i < n; ++i)
            for (int c = 0; c < 3; ++c) {
                base[static_cast<std::size_t>(6 * i + 2 * c)] =
                    ev.packed[static_cast<std::size_t>(3 * i + c)];
                base[static_cast<std::size_t>(6 * i + 2 * c + 1)] =
                    -ev.packed[static_cast<std::size_t>(3 * i + c)];
            }
        levels.push_back(std::move(base));
        for (int w = 1; 2 * w <= n; w *= 2) {
            const std::vector<double>& prev = levels.back();
            std::vector<double> next(static_cast<std::size_t>(6 * (n - 2 * w + 1)));
            for (std::size_t i = 0; i < next.size(); ++i) next[i] = std::max(prev[i], prev[i + 6 * w]);
            levels.push_back(std::move(next));
        }
    }
    /// Adds to up[c] the largest and to down[c] the smallest (negated) contribution w value_c (w = +1 foot,
    /// -1 nose) that add_at() can make for a row in [a, b]; `maybe_zero`: the edge may not count at all.
    void add(double a, double b, double w, bool maybe_zero, double* up, double* down) const {
        const double fa = (a - y0) * inv_step, fb = (b - y0) * inv_step;
        // add_at() reads samples floor(f) and floor(f) + 1 for 0 <= f < n - 1, else adds nothing.
        if (!(fa >= 0) || fb >= n - 1.0) maybe_zero = true;
        const int i0 = static_cast<int>(std::max(0.0, std::floor(fa)));
        const int i1 = static_cast<int>(std::min<double>(n - 1, std::floor(fb) + 1));
        if (i1 < i0) return;  // nothing read: adds 0
        const int l = std::bit_width(static_cast<unsigned>(i1 - i0 + 1)) - 1;
        const double* p = levels[static_cast<std::size_t>(l)].data() + 6 * i0;
        const double* q = levels[static_cast<std::size_t>(l)].data() + 6 * (i1 - (1 << l) + 1);
        const int sw = w > 0 ? 0 : 1;  // w value's maximum: value's (foot) or -value's (nose)
        const double floor0 = maybe_zero ? 0.0 : -std::numeric_limits<double>::infinity();
        for (int c = 0; c < 3; ++c) {
            up[c] += std::max({p[2 * c + sw], q[2 * c + sw], floor0});
            down[c] += std::max({p[2 * c + 1 - sw], q[2 * c + 1 - sw], floor0});
        }
    }
};

/// Whether some tread in [ta, tb] may score above `threshold` (at or above it with `or_equal`): false only
/// when the bound over the whole block stays below. Stops at the first prefix whose bound reaches it.
bool flight_may_beat(const Evidence& ev, const BoundTable& B, double d, double r, double ta, double tb,
                     double threshold, bool or_equal) {
    const RowProjector& P = ev.proj;
    const int steps = std::min(ev.max_steps, 32);
    constexpr int kMaxEdges = 2 * 32;
    double lo[kMaxEdges], hi[kMaxEdges];
    int m = 0;
    auto beats = [&](double bound) {
        bound = bound * (1 + 1e-9) + 1e-12;
        return or_equal ? bound >= threshold : bound > threshold;
    };
    auto edge = [&](double x0, double x1, double z) {
        const double p0 = x0 * P.az + z * P.bz + P.ez, p1 = x1 * P.az + z * P.bz + P.ez;
        if (!(p0 > 1e-6) || !(p1 > 1e-6)) return false;
        const double r0 = P.fy * (x0 * P.ay + z * P.by + P.ey) / p0 + P.cy;
        const double r1 = P.fy * (x1 * P.ay + z * P.by + P.ey) / p1 + P.cy;
        if (!std::isfinite(r0) || !std::isfinite(r1)) return false;
        lo[m] = std::min(r0, r1), hi[m] = std::max(r0, r1);
        ++m;
        return true;
    };
    double up[3] = {0, 0, 0}, down[3] = {0, 0, 0};
    int n_sure = 0, done = 0;
    // Edge e is bounded once its upper neighbour's rows are known (or the flight ends at it).
    auto process = [&](int e) {
        // Neighbours whose rows may come within the shift table's reach push this edge's peak.
        double widen = 0;
        if (B.shift > 0) {
            if (e > 0 && std::max(lo[e] - hi[e - 1], lo[e - 1] - hi[e]) < B.reach) widen += B.shift;
            if (e + 1 >= m || std::max(lo[e] - hi[e + 1], lo[e + 1] - hi[e]) < B.reach) widen += B.shift;
        }
        if (lo[e] <= ev.bottom) {
            if (e == 0 && ev.free_first_foot) {
                // Either sign: its largest magnitude adds to both bounds.
                double u[3] = {0, 0, 0}, dn[3] = {0, 0, 0};
                B.add(lo[e] - widen, hi[e] + widen, 1.0, hi[e] > ev.bottom, u, dn);
                for (int c = 0; c < 3; ++c) {
                    up[c] += std::max(u[c], dn[c]);
                    down[c] += std::max(u[c], dn[c]);
                }
            } else {
                B.add(lo[e] - widen, hi[e] + widen, e % 2 == 0 ? 1.0 : -1.0, hi[e] > ev.bottom, up, down);
            }
        }
        if (hi[e] <= ev.bottom) ++n_sure;
        if (e % 2 == 1 && e >= 3) {
            double sum = 0;
            for (int c = 0; c < 3; ++c) sum += std::max(up[c], down[c]);
            if (beats(sum / std::sqrt(static_cast<double>(std::max(1, n_sure))))) return true;
        }
        return false;
    };
    for (int k = 0;; ++k) {
        bool end = k >= steps;
        if (!end) {
            const double x0 = d + k * ta, x1 = d + k * tb;
            // The first step does not move with the tread: a flight without it scores nothing (-1).
            if (!edge(x0, x1, k * r) || !edge(x0, x1, (k + 1) * r)) return k == 0 ? beats(0.0) : true;
            if (hi[m - 1] < ev.top) {  // this nose is above the area for every tread: the flight ends
                m -= 2;
                end = true;
            }
        }
        for (const int upto = end ? m : m - 1; done < upto; ++done)
            if (process(done)) return true;
        if (end) return false;
    }
}

}  // namespace

StairEstimate estimate_stairs(const cv::Mat& frame, const cv::Rect& roi_in, const CameraIntrinsics& K,
                              const CameraPose& pose, double distance_m, const StairGeometryParams& P) {
    StairEstimate out;
    if (frame.empty() || !std::isfinite(distance_m) || distance_m <= 0.05) return out;
    const Evidence ev = gather_evidence(frame, roi_in, K, pose, P, &out.segments);
    if (!ev.ok) return out;
    const cv::Rect roi = roi_in & cv::Rect(0, 0, frame.cols, frame.rows);
    auto score = [&](double d, double r, double t, int* n_steps) {
        return flight_score(ev, d, r, t, n_steps);
    };
    const double mean_abs = ev.mean_abs;
    const auto& proj = ev.proj;
    const double coarse = std::max(P.grid_step_m, P.coarse_step_m);
    // Farther than coarse_far_m a millimetre of riser or tread moves the edges by fewer pixels (riser: as
    // 1 / d, tread: as 1 / d^2), so the grid steps grow alike (at most 2x and 3x): the same step in pixels.
    const double far_scale = P.coarse_far_m > 0 ? std::max(1.0, distance_m / P.coarse_far_m) : 1.0;
    const double scale_r = std::min(far_scale, 2.0), scale_t = std::min(far_scale * far_scale, 3.0);
    const double h = pose.position.z();
    // Coarse grid over (d, r, t) for one anchor: (a) the distance given is the first riser's foot; (b) that
    // foot has no edge (floor and riser of one colour) and the base edge was the first nose, at height r on
    // the same ray, so the first riser stands nearer by r / h.
    // Exact pruning of the coarse grid: the fit that wins is the best score, the first in the grid's order
    // (riser, distance, tread) among equal ones, whatever order the points are scored in. A sparse pass
    // (every 4th riser, every 8th tread) first finds a good score; then the tread loop of every (riser,
    // distance) is searched by halving blocks of treads, and a block whose bound (flight_may_beat) is below
    // the best score so far is skipped: none of its fits could win.
    const BoundTable bounds(ev);
    std::vector<double> treads, risers;
    auto coarse_search = [&](bool hidden_foot, double step_r, double step_t) {
        Fit f;
        long f_index = -1;  // the best fit's place in the grid's order
        treads.clear();
        risers.clear();
        for (double t = P.min_tread_m; t <= P.max_tread_m + 1e-9; t += step_t) treads.push_back(t);
        for (double r = P.min_riser_m; r <= P.max_riser_m + 1e-9; r += step_r) {
            if (hidden_foot && !(h > r)) break;
            risers.push_back(r);
        }
        const long nt = static_cast<long>(treads.size());
        long n_dd = 0;
        for (double dd = -P.distance_search_m; dd <= P.distance_search_m + 1e-9;
             dd += P.coarse_distance_step_m)
            ++n_dd;
        constexpr int kSparseR = 4, kSparseT = 8;
        auto consider = [&](double d, double r, std::size_t j, long index) {
            int n = 0;
            const double s = score(d, r, treads[j], &n);
            if (s > f.score || (s == f.score && index < f_index))
                f = {s, r, treads[j], d, n}, f_index = index;
        };
        for (int pass = 0; pass < 2; ++pass) {
            for (std::size_t ir = 0; ir < risers.size(); ++ir) {
                const double r = risers[ir];
                const double anchor = hidden_foot ? distance_m * (h - r) / h : distance_m;
                long id = 0;
                for (double dd = -P.distance_search_m; dd <= P.distance_search_m + 1e-9;
                     dd += P.coarse_distance_step_m, ++id) {
                    const double d = anchor + dd;
                    if (d <= 0.05) continue;
                    const bool sparse_r = ir % kSparseR == 0;
                    if (pass == 0 && !sparse_r) continue;
                    // A flight needs its second step's nose in view, and a longer tread only lifts it
                    // further towards the horizon (2 r below the camera).
                    std::size_t end = 0;
                    while (end < treads.size() && !(2 * r < h && ev.row(d + treads[end], 2 * r) < ev.top))
                        ++end;
                    const long base = (static_cast<long>(ir) * n_dd + id) * nt;
                    if (pass == 0) {
                        for (std::size_t j = 0; j < end; j += kSparseT)
                            consider(d, r, j, base + static_cast<long>(j));
                        continue;
                    }
                    auto search = [&](auto& self, std::size_t j0, std::size_t j1) -> void {
                        if (j1 - j0 > 2) {
                            if (!flight_may_beat(ev, bounds, d, r, treads[j0], treads[j1 - 1], f.score, true))
                                return;
                            const std::size_t mid = (j0 + j1) / 2;
                            self(self, j0, mid);
                            self(self, mid, j1);
                            return;
                        }
                        for (std::size_t j = j0; j < j1; ++j)
                            if (!(sparse_r && j % kSparseT == 0))
                                consider(d, r, j, base + static_cast<long>(j));
                    };
                    if (end > 0) search(search, 0, end);
                }
            }
        }
        return f;
    };
    // Fine search around a coarse optimum.
    // Fine search around a coarse optimum; its tread loop pruned like the coarse grid's (in order, so a
    // block that cannot beat the best so far is skipped).
    std::vector<double> fine_treads;
    auto refine = [&](const Fit& c, double span_r, double span_t) {
        Fit f = c;
        const double fine_r = P.grid_step_m / 2.0 * scale_r, fine_t = P.grid_step_m / 2.0 * scale_t;
        fine_treads.clear();
        for (double t = c.tread - span_t; t <= c.tread + span_t + 1e-9; t += fine_t)
            if (!(t < P.min_tread_m)) fine_treads.push_back(t);
        for (double d = c.distance - 0.005; d <= c.distance + 0.005 + 1e-9; d += 0.0025)
            for (double r = c.riser - span_r; r <= c.riser + span_r + 1e-9; r += fine_r) {
                if (r < P.min_riser_m) continue;
                auto search = [&](auto& self, std::size_t j0, std::size_t j1) -> void {
                    if (j1 - j0 > 2) {
                        if (!flight_may_beat(ev, bounds, d, r, fine_treads[j0], fine_treads[j1 - 1], f.score,
                                             false))
                            return;
                        const std::size_t mid = (j0 + j1) / 2;
                        self(self, j0, mid);
                        self(self, mid, j1);
                        return;
                    }
                    for (std::size_t j = j0; j < j1; ++j) {
                        int n = 0;
                        const double s = score(d, r, fine_treads[j], &n);
                        if (s > f.score) f = {s, r, fine_treads[j], d, n};
                    }
                };
                if (!fine_treads.empty()) search(search, 0, fine_treads.size());
            }
        return f;
    };
    Fit best;
    bool hidden = false;  // the best flight's first riser foot is below the base edge's ray
    if (P.anchors != StairAnchors::HiddenFootOnly) {
        best = coarse_search(false, coarse * scale_r, coarse * scale_t);
        if (best.score > 0) best = refine(best, coarse * scale_r, coarse * scale_t);
    }
    if (P.hidden_first_riser && P.anchors != StairAnchors::FootOnly) {
        Fit b = coarse_search(true, coarse * scale_r, coarse * scale_t);
        if (b.score > 0) {
            b = refine(b, coarse * scale_r, coarse * scale_t);
            if (b.score > best.score) best = b, hidden = true;
        }
    }
    if (best.score <= 0) return out;
    if (best.score < 2.0 * mean_abs) return out;  // nothing like a flight of steps in the profile
    // The rival flights: half and twice the riser, any tread, the first riser where the best fit put it.
    // A line across every riser (a brick course's mortar, wood grain) gives both the same edges: the
    // flight of twice the riser takes the lines for its noses, the one of half the riser the lines for
    // every other edge (stairs-ahead 5 and 30). Stops at the first rival within rival_ratio of the best.
    if (P.rival_ratio > 0) {
        const double threshold = P.rival_ratio * best.score;
        double rival = -1;
        std::vector<double> all_treads;
        for (double t = P.min_tread_m; t <= P.max_tread_m + 1e-9; t += P.grid_step_m * scale_t)
            all_treads.push_back(t);
        for (const double factor : {0.5, 2.0}) {
            const double rc = factor * best.riser, span = std::max(P.grid_step_m, P.rival_span * rc);
            for (double r = rc - span; r <= rc + span + 1e-9 && rival < threshold; r += P.grid_step_m) {
                if (r < P.min_riser_m || r > P.max_riser_m) continue;
                for (double dd = -0.01; dd <= 0.01 + 1e-9 && rival < threshold; dd += 0.005) {
                    const double d = best.distance + dd;
                    if (d <= 0.05) continue;
                    auto search = [&](auto& self, std::size_t j0, std::size_t j1) -> void {
                        if (rival >= threshold) return;
                        if (j1 - j0 > 2) {
                            if (!flight_may_beat(ev, bounds, d, r, all_treads[j0], all_treads[j1 - 1],
                                                 threshold, true))
                                return;
                            const std::size_t mid = (j0 + j1) / 2;
                            self(self, j0, mid);
                            self(self, mid, j1);
                            return;
                        }
                        for (std::size_t j = j0; j < j1 && rival < threshold; ++j) {
                            int n = 0;
                            const double sc = score(d, r, all_treads[j], &n);
                            if (sc > rival) rival = sc, out.rival_riser_m = r;
                        }
                    };
                    search(search, 0, all_treads.size());
                }
            }
        }
        out.rival_score = rival > 0 ? rival / mean_abs : 0.0;
        out.ambiguous = rival >= threshold;
    }
    const int steps = best.edges;
    for (int k = 0; k < steps; ++k) {
        const double x = best.distance + k * best.tread;
        out.edge_rows.push_back(proj.row(x, k * best.riser));
        out.edge_rows.push_back(proj.row(x, (k + 1) * best.riser));
    }
    // How strong the flight's inner edges are (all but its first and last, which meet the floor and the
    // background): the strongest channel's |vertical gradient| there, median over those edges.
    std::vector<double> inner;
    for (std::size_t e = 1; e + 1 < out.edge_rows.size(); ++e) {
        const double y = out.edge_rows[e];
        if (!std::isfinite(y) || y < ev.top || y > ev.bottom) continue;
        double g = 0;
        for (std::size_t c = 0; c < ev.profiles.size(); ++c)
            g = std::max(g, std::min(1.0, std::abs(ev.profiles[c].at(y))) * ev.caps[c]);
        inner.push_back(g);
    }
    if (!inner.empty()) {
        std::nth_element(inner.begin(), inner.begin() + inner.size() / 2, inner.end());
        out.inner_edge_grey = inner[inner.size() / 2];
    }
    out.ok = steps > 0;
    out.riser_m = best.riser;
    out.tread_m = best.tread;
    out.steps = steps;
    out.distance_m = best.distance;
    out.first_riser_hidden = hidden;
    out.score = best.score / mean_abs;
    if (auto l = point_on_vertical_plane(K, pose, roi.x, roi.y + roi.height, best.distance))
        if (auto rgt = point_on_vertical_plane(K, pose, roi.x + roi.width, roi.y + roi.height, best.distance))
            out.width_m = std::abs(l->y() - rgt->y());
    return out;
}

StairLocation locate_stairs(const cv::Mat& frame, const cv::Rect& roi, const CameraIntrinsics& K,
                            const CameraPose& pose, double predicted_distance_m, double search_m,
                            double riser_m, double tread_m, const StairGeometryParams& P) {
    StairLocation out;
    if (frame.empty() || !std::isfinite(predicted_distance_m) || !(riser_m > 0) || !(tread_m > 0) ||
        !(search_m > 0))
        return out;
    const Evidence ev = gather_evidence(frame, roi, K, pose, P, nullptr);
    if (!ev.ok) return out;
    double best_score = -1, best_d = kNaN;
    auto consider = [&](double d) {
        if (d <= 0.05) return;
        int steps = 0;
        const double s = flight_score(ev, d, riser_m, tread_m, &steps);
        if (s > best_score) best_score = s, best_d = d;
    };
    for (double d = predicted_distance_m - search_m; d <= predicted_distance_m + search_m + 1e-9; d += 0.002)
        consider(d);
    if (!std::isfinite(best_d)) return out;
    const double coarse_d = best_d;
    for (double d = coarse_d - 0.002; d <= coarse_d + 0.002 + 1e-9; d += 0.0005) consider(d);
    int steps = 0, edges = 0;
    flight_score(ev, best_d, riser_m, tread_m, &steps, &edges);
    // A flight pinned at the window's edge was not found inside it.
    if (best_score < 2.0 * ev.mean_abs || edges < P.min_located_edges ||
        std::abs(best_d - predicted_distance_m) > search_m - 0.003)
        return out;
    // Uncertainty: a row error (the edge's width over the edges seen, and the attitude's) moves the lowest
    // edge in view; its rows per metre of distance turn that into metres.
    double rows_per_m = 0, rows_per_m_height = 0;
    for (int k = 0; k < steps; ++k) {
        const double x = best_d + k * tread_m;
        for (const double z : {k * riser_m, (k + 1) * riser_m}) {
            const double v = ev.row(x, z);
            if (std::isfinite(v) && v <= ev.bottom) {
                rows_per_m = std::abs(ev.row(x + 1e-3, z) - v) / 1e-3;
                // A camera higher by dh sees the edge as if it were dh lower.
                rows_per_m_height = std::abs(ev.row(x, z - 1e-3) - v) / 1e-3;
                break;
            }
        }
        if (rows_per_m > 0) break;
    }
    if (!(rows_per_m > 0)) return out;
    const double row_sd = P.edge_sigma_px / std::sqrt(static_cast<double>(edges));
    const double attitude_row_sd = K.fy * P.attitude_sd_rad;
    out.ok = true;
    out.distance_m = best_d;
    const double height_row_sd = rows_per_m_height * P.height_sd_m;
    out.sd_m =
        std::sqrt(row_sd * row_sd + attitude_row_sd * attitude_row_sd + height_row_sd * height_row_sd) /
        rows_per_m;
    out.score = best_score / ev.mean_abs;
    out.edges = edges;
    return out;
}

}  // namespace ers::fusion

namespace ers::fusion {

std::vector<StairEdgeCheck> check_stair_edges(const cv::Mat& frame, const cv::Rect& roi,
                                              const CameraIntrinsics& K, const CameraPose& pose,
                                              double distance_m, double riser_m, double tread_m,
                                              const StairGeometryParams& params) {
    std::vector<StairEdgeCheck> out;
    StairGeometryParams P = params;
    P.edge_cap_quantile = 0;  // peaks of the raw gradient
    const Evidence ev = gather_evidence(frame, roi, K, pose, P, nullptr);
    if (!ev.ok) return out;
    for (int k = 0; k < ev.max_steps; ++k) {
        for (int e = 0; e < 2; ++e) {
            StairEdgeCheck c;
            c.nose = e == 1;
            c.row = ev.row(distance_m + k * tread_m, (k + e) * riser_m);
            if (!std::isfinite(c.row) || c.row < ev.top) return out;
            if (c.row > ev.bottom) continue;
            double best = 0;
            for (const Profile& p : ev.profiles) {
                for (double y = c.row - 3; y <= c.row + 3 + 1e-9; y += p.step) {
                    const double v = std::abs(p.at(y));
                    if (v > best) {
                        best = v;
                        const double a = std::abs(p.at(y - p.step)), b = std::abs(p.at(y + p.step));
                        const double den = a - 2 * v + b;
                        c.peak_row = y + (den < 0 ? 0.5 * (a - b) / den * p.step : 0.0);
                    }
                }
            }
            c.strength = best;
            out.push_back(c);
        }
    }
    return out;
}

double stair_flight_score(const cv::Mat& frame, const cv::Rect& roi, const CameraIntrinsics& K,
                          const CameraPose& pose, double distance_m, double riser_m, double tread_m,
                          const StairGeometryParams& params, int* steps) {
    const Evidence ev = gather_evidence(frame, roi, K, pose, params, nullptr);
    if (!ev.ok) return kNaN;
    int n = 0;
    const double s = flight_score(ev, distance_m, riser_m, tread_m, &n);
    if (steps) *steps = n;
    return s / ev.mean_abs;
}

StairProfiles stair_profiles(const cv::Mat& frame, const cv::Rect& roi, const CameraIntrinsics& K,
                             const CameraPose& pose, const StairGeometryParams& params) {
    StairProfiles out;
    const Evidence ev = gather_evidence(frame, roi, K, pose, params, nullptr);
    if (!ev.ok) return out;
    out.y0 = ev.profiles.front().y0;
    out.step = ev.profiles.front().step;
    for (const Profile& p : ev.profiles) out.values.push_back(p.value);
    return out;
}

}  // namespace ers::fusion
