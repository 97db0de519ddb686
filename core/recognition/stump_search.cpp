#include "recognition/stump_search.hpp"

#include <algorithm>
#include <cmath>

namespace ers::recognition {

StumpSplit best_stump(const float* sorted, const std::uint16_t* order, int n, const BoostWeight* weights,
                      double w_total, double wy_total, double wpos_total, BoostType boost) {
    StumpSplit best;
    double wl = 0, wyl = 0;
    // Gentle: err = w_total - (wyl^2 / wl + wyr^2 / wr) beats best.error only when the two ratios sum to
    // more than w_total - best.error; a margin of 1e-9 w_total is far above the rounding of either side.
    const double margin = 1e-9 * w_total;
    double need = w_total - best.error - margin;
    for (int k = 0; k + 1 < n; ++k) {
        const BoostWeight& s = weights[order[k]];
        wl += s.w;
        wyl += s.wy;
        const float v0 = sorted[k], v1 = sorted[k + 1];
        if (!(v0 < v1)) continue;
        const double wr = w_total - wl, wyr = wy_total - wyl;
        if (wl <= 1e-300 || wr <= 1e-300) continue;
        double err;
        float left, right;
        if (boost == BoostType::Gentle) {
            if (wyl * wyl * wr + wyr * wyr * wl < need * wl * wr) continue;
            err = w_total - (wyl * wyl / wl + wyr * wyr / wr);
            left = static_cast<float>(wyl / wl);
            right = static_cast<float>(wyr / wr);
        } else {
            const double wpl = 0.5 * (wl + wyl), wnl = 0.5 * (wl - wyl);  // positive / negative weight left
            const double wpr = wpos_total - wpl, wnr = (w_total - wpos_total) - wnl;
            const double e1 = wpl + wnr;  // left says negative, right positive
            const double e2 = wnl + wpr;  // left positive, right negative
            err = std::min(e1, e2) / w_total;
            const double e = std::clamp(err, 1e-10, 1 - 1e-10);
            const float alpha = static_cast<float>(0.5 * std::log((1 - e) / e));
            left = e1 <= e2 ? -alpha : alpha;
            right = -left;
        }
        if (err < best.error) {
            best.error = err;
            need = w_total - best.error - margin;
            float thr = 0.5f * (v0 + v1);
            if (!(thr > v0)) thr = v1;  // adjacent floats: keep v0 < thr <= v1
            best.threshold = thr;
            best.left = left;
            best.right = right;
        }
    }
    return best;
}

}  // namespace ers::recognition
