#include "recognition/aligned_view.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>
#include <optional>
#include <utility>
#include <vector>

#include "recognition/end_edges.hpp"

namespace ers::recognition {

namespace {

cv::HOGDescriptor hog_of(const AlignedViewSpec& s) {
    const cv::Size cell(s.cell_w, s.cell_h);
    return cv::HOGDescriptor(cv::Size(s.width, s.height), cell * 2, cell, cell, s.bins, 1, -1,
                             cv::HOGDescriptor::L2Hys, 0.2, false, cv::HOGDescriptor::DEFAULT_NLEVELS,
                             s.signed_orientation);
}

cv::Mat grey_of(const cv::Mat& image) {
    if (image.channels() == 1) return image;
    cv::Mat g;
    cv::cvtColor(image, g, cv::COLOR_BGR2GRAY);
    return g;
}

// A 5-tap moving mean (fewer taps at the ends).
std::vector<double> smoothed(const std::vector<double>& raw) {
    const int n = static_cast<int>(raw.size());
    std::vector<double> o(raw.size());
    for (int i = 0; i < n; ++i) {
        double s = 0;
        int c = 0;
        for (int d = -2; d <= 2; ++d)
            if (i + d >= 0 && i + d < n) s += raw[static_cast<std::size_t>(i + d)], ++c;
        o[static_cast<std::size_t>(i)] = s / c;
    }
    return o;
}

// The run around the strongest value in [lo, hi): grown both ways while values reach share x that peak,
// across gaps of at most max_gap; first and last index, or none when the peak is (nearly) zero.
std::optional<std::pair<int, int>> strongest_run(const std::vector<double>& o, int lo, int hi, double share,
                                                 int max_gap) {
    const int n = static_cast<int>(o.size());
    int best = lo;
    for (int i = lo; i < hi; ++i)
        if (o[static_cast<std::size_t>(i)] > o[static_cast<std::size_t>(best)]) best = i;
    const double peak = o[static_cast<std::size_t>(best)];
    if (peak <= 1e-3) return std::nullopt;
    const double t = share * peak;
    auto grow = [&](int dir) {
        int edge = best, gap = 0;
        for (int i = best + dir; i >= 0 && i < n; i += dir) {
            if (o[static_cast<std::size_t>(i)] >= t) {
                edge = i;
                gap = 0;
            } else if (++gap > max_gap) {
                break;
            }
        }
        return edge;
    };
    return std::make_pair(grow(-1), grow(+1));
}

}  // namespace

std::string AlignedViewSpec::check() const {
    if (width < 16 || height < 8 || cell_w < 2 || cell_h < 2 || bins < 2)
        return "aligned view: width >= 16, height >= 8, cells >= 2 px, bins >= 2";
    if (width % cell_w != 0 || height % cell_h != 0) return "aligned view: cells must divide the view";
    if (pad < 0.0 || pad > 1.0) return "aligned view: pad in 0..1";
    return {};
}

int AlignedViewSpec::size() const {
    if (!check().empty()) return 0;
    return static_cast<int>(hog_of(*this).getDescriptorSize());
}

cv::Rect obstacle_band(const cv::Mat& image, const cv::Rect& box) {
    const cv::Mat grey = grey_of(image);
    const cv::Rect b = box & cv::Rect(0, 0, grey.cols, grey.rows);
    if (b.width < 8 || b.height < 8) return b;
    const cv::Rect fallback(b.x, b.y + static_cast<int>(std::lround(0.3 * b.height)), b.width,
                            std::max(1, static_cast<int>(std::lround(0.4 * b.height))));
    const int c0 = b.x + static_cast<int>(0.2 * b.width),
              c1 = b.x + static_cast<int>(std::ceil(0.8 * b.width));
    const int n = b.height;
    std::vector<double> m(static_cast<std::size_t>(n)), g(static_cast<std::size_t>(n));
    for (int y = 0; y < n; ++y) {
        const uchar* p = grey.ptr<uchar>(b.y + y);
        double sm = 0, sg = 0;
        for (int x = c0; x < c1; ++x) {
            sm += p[x];
            const int xl = std::max(x - 1, 0), xr = std::min(x + 1, grey.cols - 1);
            sg += std::abs(static_cast<int>(p[xr]) - static_cast<int>(p[xl]));
        }
        const double w = std::max(1, c1 - c0);
        m[static_cast<std::size_t>(y)] = sm / w;
        g[static_cast<std::size_t>(y)] = sg / w;
    }
    auto spread = [](const std::vector<double>& v) {
        double mu = 0, s2 = 0;
        for (double x : v) mu += x;
        mu /= static_cast<double>(v.size());
        for (double x : v) s2 += (x - mu) * (x - mu);
        return std::sqrt(s2 / static_cast<double>(v.size())) + 1e-6;
    };
    const double sm = spread(m), sg = spread(g);
    const int k = std::max(2, static_cast<int>(std::lround(0.12 * n)));
    auto mean_rows = [&](const std::vector<double>& v, int lo, int hi) {
        double s = 0;
        for (int y = lo; y < hi; ++y) s += v[static_cast<std::size_t>(y)];
        return s / std::max(1, hi - lo);
    };
    const double mb = mean_rows(m, n - k, n), gb = mean_rows(g, n - k, n);
    const double mt = mean_rows(m, 0, k), gt = mean_rows(g, 0, k);
    std::vector<double> raw(static_cast<std::size_t>(n));
    for (int y = 0; y < n; ++y) {
        const double dm_b = (m[static_cast<std::size_t>(y)] - mb) / sm,
                     dg_b = (g[static_cast<std::size_t>(y)] - gb) / sg;
        const double dm_t = (m[static_cast<std::size_t>(y)] - mt) / sm,
                     dg_t = (g[static_cast<std::size_t>(y)] - gt) / sg;
        raw[static_cast<std::size_t>(y)] = std::min(std::hypot(dm_b, dg_b), std::hypot(dm_t, dg_t));
    }
    const std::vector<double> o = smoothed(raw);
    const auto run =
        strongest_run(o, static_cast<int>(0.2 * n), static_cast<int>(std::ceil(0.8 * n)), 0.4, 3);
    if (!run) return fallback;
    const auto [top, bottom] = *run;
    if (bottom - top + 1 < 0.12 * n) return fallback;
    return {b.x, b.y + top, b.width, bottom - top + 1};
}

std::vector<double> obstacle_column_scores(const cv::Mat& image, const cv::Rect& box, const cv::Rect& band) {
    const cv::Mat grey = grey_of(image);
    const cv::Rect b = box & cv::Rect(0, 0, grey.cols, grey.rows);
    const cv::Rect bd = band & b;
    if (bd.width < 8 || bd.height < 2) return {};
    const int strip = std::max(3, bd.height / 3);
    cv::Rect floor(bd.x, bd.y + bd.height + 2, bd.width, strip);
    floor &= b;
    if (floor.height < 3) floor = cv::Rect(bd.x, bd.y - 2 - strip, bd.width, strip) & b;
    if (floor.height < 3) return {};
    const int n = bd.width;
    auto column_stats = [&](const cv::Rect& r, std::vector<double>& m, std::vector<double>& g) {
        m.assign(static_cast<std::size_t>(n), 0.0);
        g.assign(static_cast<std::size_t>(n), 0.0);
        for (int y = r.y; y < r.y + r.height; ++y) {
            const uchar* p = grey.ptr<uchar>(y);
            const uchar* up = grey.ptr<uchar>(std::max(y - 1, 0));
            const uchar* dn = grey.ptr<uchar>(std::min(y + 1, grey.rows - 1));
            for (int x = 0; x < n; ++x) {
                m[static_cast<std::size_t>(x)] += p[bd.x + x];
                g[static_cast<std::size_t>(x)] += std::abs(static_cast<int>(dn[bd.x + x]) - up[bd.x + x]);
            }
        }
        for (int x = 0; x < n; ++x) {
            m[static_cast<std::size_t>(x)] /= r.height;
            g[static_cast<std::size_t>(x)] /= r.height;
        }
    };
    std::vector<double> mb, gb, mf, gf;
    column_stats(bd, mb, gb);
    column_stats(floor, mf, gf);
    auto spread = [](const std::vector<double>& v) {
        double mu = 0, s2 = 0;
        for (double x : v) mu += x;
        mu /= static_cast<double>(v.size());
        for (double x : v) s2 += (x - mu) * (x - mu);
        return std::sqrt(s2 / static_cast<double>(v.size())) + 1.0;
    };
    std::vector<double> all_m = mb, all_g = gb;
    all_m.insert(all_m.end(), mf.begin(), mf.end());
    all_g.insert(all_g.end(), gf.begin(), gf.end());
    const double sm = spread(all_m), sg = spread(all_g);
    std::vector<double> raw(static_cast<std::size_t>(n));
    for (int x = 0; x < n; ++x) {
        const auto i = static_cast<std::size_t>(x);
        raw[i] = std::abs(mb[i] - mf[i]) / sm + std::abs(gb[i] - gf[i]) / sg;
    }
    return smoothed(raw);
}

cv::Rect obstacle_columns(const cv::Mat& image, const cv::Rect& box, const cv::Rect& band) {
    return obstacle_columns(image, box, band, ColumnSearch{});
}

cv::Rect obstacle_columns(const cv::Mat& image, const cv::Rect& box, const cv::Rect& band,
                          const ColumnSearch& search) {
    const cv::Mat grey = grey_of(image);
    const cv::Rect b = box & cv::Rect(0, 0, grey.cols, grey.rows);
    const cv::Rect bd = band & b;
    const std::vector<double> o = obstacle_column_scores(grey, b, bd);
    if (o.empty()) return bd;
    const int n = static_cast<int>(o.size());
    const int gap = std::max(search.max_gap, static_cast<int>(search.bridge * n));
    const auto run =
        strongest_run(o, static_cast<int>(0.3 * n), static_cast<int>(std::ceil(0.7 * n)), search.share, gap);
    if (!run) return bd;
    const auto [left, right] = *run;
    if (right - left + 1 < 0.3 * b.width) return bd;
    const int pad = static_cast<int>(std::lround(0.05 * b.width));
    return cv::Rect(bd.x + left - pad, bd.y, right - left + 1 + 2 * pad, bd.height) & b;
}

cv::Rect view_rectangle(const cv::Mat& image, const cv::Rect& box, double pad, bool align_columns) {
    return view_rectangle(image, box, pad, align_columns, ColumnSearch{});
}

cv::Rect view_rectangle(const cv::Mat& image, const cv::Rect& box, double pad, bool align_columns,
                        const ColumnSearch& search) {
    const cv::Mat grey = grey_of(image);
    const cv::Rect b = box & cv::Rect(0, 0, grey.cols, grey.rows);
    if (b.width < 8 || b.height < 8) return {};
    const cv::Rect band = obstacle_band(grey, b);
    const int p = static_cast<int>(std::lround(pad * band.height));
    cv::Rect r = cv::Rect(band.x, band.y - p, band.width, band.height + 2 * p) & b;
    if (align_columns) {
        const cv::Rect cols = obstacle_columns(grey, b, band, search);
        r = cv::Rect(cols.x, r.y, cols.width, r.height) & b;
    }
    return r;
}

cv::Mat aligned_view_vector(const cv::Mat& image, const cv::Rect& box, const AlignedViewSpec& spec) {
    const cv::Mat grey = grey_of(image);
    return aligned_view_of_rectangle(grey, view_rectangle(grey, box, spec.pad, spec.align_columns), spec);
}

cv::Mat aligned_view_of_rectangle(const cv::Mat& image, const cv::Rect& rectangle,
                                  const AlignedViewSpec& spec) {
    const int size = spec.size();
    cv::Mat out = cv::Mat::zeros(1, std::max(size, 1), CV_32F);
    if (size <= 0) return out;
    const cv::Mat grey = grey_of(image);
    const cv::Rect r = rectangle & cv::Rect(0, 0, grey.cols, grey.rows);
    if (r.width < 2 || r.height < 2) return out;
    cv::Mat view;
    const bool shrink = r.width >= spec.width && r.height >= spec.height;
    cv::resize(grey(r), view, cv::Size(spec.width, spec.height), 0, 0,
               shrink ? cv::INTER_AREA : cv::INTER_LINEAR);
    std::vector<float> d;
    hog_of(spec).compute(view, d);
    if (static_cast<int>(d.size()) != size) return out;
    std::copy(d.begin(), d.end(), out.ptr<float>(0));
    return out;
}

namespace {

// Session 23 (rec25): one side's median |residual| about the line most of its clear-edge rows `idx` lie on:
// of all pairs of those rows, the line through the pair with the most rows within 2 px (ties: the smaller sum
// of residuals), refitted by least squares on those rows. -1 when under 4 rows agree.
double consensus_side(const std::vector<double>& ys, const std::vector<double>& xs,
                      const std::vector<std::size_t>& idx) {
    if (idx.size() < 4) return -1.0;
    int best_n = 0;
    double best_sum = 1e18, bs = 0, bx = 0, by = 0;
    for (std::size_t a = 0; a < idx.size(); ++a)
        for (std::size_t b = a + 1; b < idx.size(); ++b) {
            const double dy = ys[idx[b]] - ys[idx[a]];
            if (dy == 0) continue;
            const double slope = (xs[idx[b]] - xs[idx[a]]) / dy;
            int n = 0;
            double sum = 0;
            for (std::size_t i : idx) {
                const double e = std::abs(xs[i] - (xs[idx[a]] + slope * (ys[i] - ys[idx[a]])));
                if (e <= 2.0) ++n, sum += e;
            }
            if (n > best_n || (n == best_n && sum < best_sum))
                best_n = n, best_sum = sum, bs = slope, bx = xs[idx[a]], by = ys[idx[a]];
        }
    if (best_n < 4) return -1.0;
    std::vector<std::size_t> in;
    double my = 0, mx = 0;
    for (std::size_t i : idx)
        if (std::abs(xs[i] - (bx + bs * (ys[i] - by))) <= 2.0) in.push_back(i), my += ys[i], mx += xs[i];
    my /= static_cast<double>(in.size());
    mx /= static_cast<double>(in.size());
    double syy = 0, sxy = 0;
    for (std::size_t i : in) syy += (ys[i] - my) * (ys[i] - my), sxy += (ys[i] - my) * (xs[i] - mx);
    const double b = syy > 0 ? sxy / syy : 0.0;
    std::vector<double> res;
    for (std::size_t i : in) res.push_back(std::abs(xs[i] - (mx + b * (ys[i] - my))));
    std::nth_element(res.begin(), res.begin() + static_cast<long>(res.size() / 2), res.end());
    return res[res.size() / 2];
}

}  // namespace

double side_jaggedness(const cv::Mat& image, const cv::Rect& r0) {
    return side_jaggedness(image, r0, SideFit::LeastSquares);
}

double side_jaggedness(const cv::Mat& image, const cv::Rect& r0, SideFit fit) {
    const cv::Mat grey = grey_of(image);
    const cv::Rect r = r0 & cv::Rect(0, 0, grey.cols, grey.rows);
    if (r.height < 10 || r.width < 16) return 0.0;
    const std::array<EndEdges, 2> ends = end_edges(grey, r);
    double total = 0;
    for (const EndEdges& e : ends) {
        const std::vector<double>&ys = e.ys, &xs = e.xs, &ws = e.ws;
        // Rows without a clear edge are left out (below e.keep); the line is fitted twice, the second time
        // without the rows over 2 px off the first; the cue is the median |residual| of the kept rows.
        const double keep = e.keep;
        if (fit == SideFit::Consensus) {
            std::vector<std::size_t> idx;
            for (std::size_t i = 0; i < ys.size(); ++i)
                if (ws[i] >= keep) idx.push_back(i);
            const double side_cue = consensus_side(ys, xs, idx);
            if (side_cue < 0) return -1.0;
            total += side_cue;
            continue;
        }
        std::vector<char> use(ys.size());
        for (std::size_t i = 0; i < ys.size(); ++i) use[i] = ws[i] >= keep;
        std::vector<double> res(ys.size(), 0.0);
        for (int pass = 0; pass < 2; ++pass) {
            double n = 0, my = 0, mx = 0;
            for (std::size_t i = 0; i < ys.size(); ++i)
                if (use[i]) n += 1, my += ys[i], mx += xs[i];
            if (n < 4) return -1.0;
            my /= n;
            mx /= n;
            double syy = 0, sxy = 0;
            for (std::size_t i = 0; i < ys.size(); ++i)
                if (use[i]) syy += (ys[i] - my) * (ys[i] - my), sxy += (ys[i] - my) * (xs[i] - mx);
            const double b = syy > 0 ? sxy / syy : 0.0;
            for (std::size_t i = 0; i < ys.size(); ++i) res[i] = std::abs(xs[i] - (mx + b * (ys[i] - my)));
            if (pass == 0)
                for (std::size_t i = 0; i < ys.size(); ++i) use[i] = use[i] && res[i] <= 2.0;
        }
        std::vector<double> kept;
        for (std::size_t i = 0; i < ys.size(); ++i)
            if (use[i]) kept.push_back(res[i]);
        std::nth_element(kept.begin(), kept.begin() + static_cast<long>(kept.size() / 2), kept.end());
        total += kept[kept.size() / 2];
    }
    return total / 2;
}

cv::Rect view_region(const cv::Rect& box, cv::Size size, double down, double up, double side) {
    const int y0 = box.y - static_cast<int>(std::lround(up * box.height));
    const int y1 = box.y + box.height + static_cast<int>(std::lround(down * box.height));
    const int dx = static_cast<int>(std::lround(side * box.width));
    return cv::Rect(box.x - dx, y0, box.width + 2 * dx, y1 - y0) & cv::Rect(0, 0, size.width, size.height);
}

}  // namespace ers::recognition
