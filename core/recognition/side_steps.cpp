#include "recognition/side_steps.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "recognition/end_edges.hpp"

namespace ers::recognition {

namespace {

// One end's edge per row, NaN where the row's step is not clear (under the end's keep).
std::vector<double> kept_edge(const EndEdges& e) {
    std::vector<double> xs = e.xs;
    for (std::size_t i = 0; i < xs.size(); ++i)
        if (!(e.ws[i] >= e.keep) || !(e.ws[i] > 0)) xs[i] = NAN;
    return xs;
}

// One end's stepping on its own edge: the longest run of kept rows (one row missing at a time bridged) whose
// edge moves at most max_jump_px from one kept row to the next (texture, the floor: larger moves); in it the
// moves d per row (outward > 0: the left end's x falls down the rows, the right end's grows) and 1 - median
// |d| / the mean outward move, clipped to [-1, 1]: a staircase stands still on most rows and widens in its
// jumps, a straight slanted end moves by about its mean on every row. 0 when the run widens under 0.15 px per
// row (upright), -1 when it has fewer than min_run rows.
double end_stepping(const std::vector<double>& xs, int side, double max_jump_px, int min_run) {
    std::vector<int> k;  // the kept rows
    for (std::size_t i = 0; i < xs.size(); ++i)
        if (std::isfinite(xs[i])) k.push_back(static_cast<int>(i));
    int best_lo = -1, best_hi = -1;
    for (std::size_t j = 0; j < k.size();) {
        std::size_t e = j;
        while (e + 1 < k.size() && k[e + 1] - k[e] <= 2 &&
               std::abs(xs[static_cast<std::size_t>(k[e + 1])] - xs[static_cast<std::size_t>(k[e])]) <=
                   max_jump_px)
            ++e;
        if (k[e] - k[j] > best_hi - best_lo) best_lo = k[j], best_hi = k[e];
        j = e + 1;
    }
    if (best_lo < 0 || best_hi - best_lo < min_run) return -1.0;
    std::vector<double> a;
    double outward = 0;
    int prev = best_lo;
    for (int i = best_lo + 1; i <= best_hi; ++i) {
        if (!std::isfinite(xs[static_cast<std::size_t>(i)])) continue;
        const double m = xs[static_cast<std::size_t>(i)] - xs[static_cast<std::size_t>(prev)];
        const double rows = i - prev;
        outward += side == 0 ? -m : m;
        for (int q = 0; q < static_cast<int>(rows); ++q) a.push_back(std::abs(m) / rows);
        prev = i;
    }
    const double rate = outward / static_cast<double>(best_hi - best_lo);
    if (rate < 0.15) return 0.0;
    std::nth_element(a.begin(), a.begin() + static_cast<long>(a.size() / 2), a.end());
    return std::clamp(1.0 - a[a.size() / 2] / rate, -1.0, 1.0);
}

}  // namespace

EndSteps side_steps(const cv::Mat& image, const cv::Rect& r0, double max_jump_px, int min_run) {
    cv::Mat grey = image;
    if (image.channels() != 1) cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
    const cv::Rect r = r0 & cv::Rect(0, 0, grey.cols, grey.rows);
    if (r.height < 10 || r.width < 16) return {};
    const std::array<EndEdges, 2> ends = end_edges(grey, r);  // side_jaggedness's edges
    EndSteps e;
    e.left = end_stepping(kept_edge(ends[0]), 0, max_jump_px, min_run);
    e.right = end_stepping(kept_edge(ends[1]), 1, max_jump_px, min_run);
    return e;
}

}  // namespace ers::recognition
