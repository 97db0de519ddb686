#include "fusion/obstacle_base.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace ers::fusion {

std::vector<double> vertical_gradient_profile(const cv::Mat& grey, int x0, int x1) {
    std::vector<double> profile(static_cast<std::size_t>(std::max(grey.rows, 0)), 0.0);
    x0 = std::clamp(x0, 0, grey.cols);
    x1 = std::clamp(x1, 0, grey.cols);
    if (grey.empty() || x1 <= x0 || grey.rows < 3) return profile;
    std::vector<double> sums(static_cast<std::size_t>(grey.rows), 0.0);
    for (int y = 0; y < grey.rows; ++y) {
        const std::uint8_t* row = grey.ptr<std::uint8_t>(y);
        double s = 0;
        for (int x = x0; x < x1; ++x) s += row[x];
        sums[static_cast<std::size_t>(y)] = s / (x1 - x0);
    }
    for (int y = 1; y + 1 < grey.rows; ++y)
        profile[static_cast<std::size_t>(y)] =
            0.5 * (sums[static_cast<std::size_t>(y + 1)] - sums[static_cast<std::size_t>(y - 1)]);
    return profile;
}

std::vector<double> edge_profile(const cv::Mat& frame, int x0, int x1) {
    if (frame.channels() != 3) return vertical_gradient_profile(frame, x0, x1);
    cv::Mat channels[3];
    cv::split(frame, channels);
    std::vector<double> best = vertical_gradient_profile(channels[0], x0, x1);
    for (int c = 1; c < 3; ++c) {
        const std::vector<double> p = vertical_gradient_profile(channels[c], x0, x1);
        for (std::size_t y = 0; y < best.size(); ++y)
            if (std::abs(p[y]) > std::abs(best[y])) best[y] = p[y];
    }
    return best;
}

double find_base_row(const cv::Mat& frame, const cv::Rect& roi_in, const BaseRowParams& params) {
    if (frame.empty() || roi_in.area() <= 0) return NAN;
    const cv::Rect roi = roi_in & cv::Rect(0, 0, frame.cols, frame.rows);
    if (roi.area() <= 0) return NAN;
    const int margin = static_cast<int>(roi.width * (1.0 - params.column_fraction) / 2.0);
    const int bottom = roi.y + roi.height;
    const int reach = std::max(6, static_cast<int>(roi.height * params.search_fraction));
    const int below = std::max(2, static_cast<int>(roi.height * params.below_fraction));
    const int y0 = std::max(1, bottom - reach), y1 = std::min(frame.rows - 2, bottom + below);
    if (y1 < y0) return NAN;
    // Only the searched rows (and the blur's and the gradient's reach) of the central columns are needed.
    const cv::Rect area = cv::Rect(roi.x + margin, y0 - 4, std::max(1, roi.width - 2 * margin), y1 - y0 + 9) &
                          cv::Rect(0, 0, frame.cols, frame.rows);
    cv::Mat smooth;
    cv::GaussianBlur(frame(area), smooth, cv::Size(3, 3), 0.8);
    if (!params.use_colour && smooth.channels() == 3) cv::cvtColor(smooth, smooth, cv::COLOR_BGR2GRAY);
    const std::vector<double> local = edge_profile(smooth, 0, smooth.cols);
    std::vector<double> profile(static_cast<std::size_t>(frame.rows), 0.0);
    for (int y = 1; y + 1 < smooth.rows; ++y)
        profile[static_cast<std::size_t>(area.y + y)] = local[static_cast<std::size_t>(y)];
    // The base is the LOWEST strong edge: below it lies only floor, above it the obstacle's own edges
    // (stair noses, texture) that may well be stronger.
    double strongest = 0;
    for (int y = y0; y <= y1; ++y)
        strongest = std::max(strongest, std::abs(profile[static_cast<std::size_t>(y)]));
    if (strongest < params.min_gradient) return NAN;
    int best = -1;
    for (int y = y1; y >= y0; --y) {
        const double g = std::abs(profile[static_cast<std::size_t>(y)]);
        if (g >= std::max(params.min_gradient, params.lowest_edge_fraction * strongest) &&
            g >= std::abs(profile[static_cast<std::size_t>(y - 1)]) &&
            g >= std::abs(profile[static_cast<std::size_t>(y + 1)])) {
            best = y;
            break;
        }
    }
    if (best < 0) return NAN;
    const double a = std::abs(profile[static_cast<std::size_t>(best - 1)]);
    const double b = std::abs(profile[static_cast<std::size_t>(best)]);
    const double c = std::abs(profile[static_cast<std::size_t>(best + 1)]);
    const double denom = a - 2 * b + c;
    const double offset = std::abs(denom) > 1e-9 ? 0.5 * (a - c) / denom : 0.0;
    // The gradient peak sits between the last floor row and the first obstacle row: +0.5 to pixel edges.
    return best + std::clamp(offset, -0.5, 0.5) + 0.5;
}

double find_base_row_in_box(const cv::Mat& frame, const cv::Rect& box, double top_row,
                            const BoxBaseParams& params) {
    const std::vector<double> rows = find_base_rows_in_box(frame, box, top_row, params);
    return rows.empty() ? NAN : rows.front();
}

std::vector<double> find_base_rows_in_box(const cv::Mat& frame, const cv::Rect& box_in, double top_row,
                                          const BoxBaseParams& params) {
    std::vector<double> rows;
    if (frame.empty() || box_in.area() <= 0 || frame.rows < 16) return rows;
    const cv::Rect box = box_in & cv::Rect(0, 0, frame.cols, frame.rows);
    if (box.width < 4) return rows;
    const int margin = static_cast<int>(box.width * (1.0 - params.column_fraction) / 2.0);
    const int gap = std::max(1, params.step_gap_px), w = std::max(1, params.step_rows);
    const int y0 = std::max({1 + gap + w, static_cast<int>(std::ceil(top_row)),
                             box.y + static_cast<int>(params.top_fraction * box.height)});
    const int y1 = frame.rows - 1 - std::max({1, params.bottom_margin_px, gap + w});
    if (y1 < y0) return rows;
    const bool line_test = params.line_gap_px > gap && params.line_side_px > 0;
    const int reach = line_test ? params.line_gap_px : gap;  // rows a step reads either side of its edge
    const int slack = line_test ? std::max(0, params.line_rows_px) : 0;
    const cv::Rect rows_span(0, y0 - reach - w - 2 - slack, frame.cols,
                             y1 - y0 + 2 * (reach + w + 2 + slack) + 1);
    // Per channel, the mean of each row over columns [x0, x1) (index: image row; 0 outside rows_span).
    using RowMeans = std::vector<std::vector<double>>;
    auto row_means = [&](int x0, int x1) {
        const int nc = frame.channels();
        RowMeans mean(static_cast<std::size_t>(nc),
                      std::vector<double>(static_cast<std::size_t>(frame.rows), 0.0));
        const cv::Rect area = cv::Rect(x0, rows_span.y, std::max(1, x1 - x0), rows_span.height) &
                              cv::Rect(0, 0, frame.cols, frame.rows);
        if (area.area() <= 0) return mean;
        cv::Mat smooth;
        cv::GaussianBlur(frame(area), smooth, cv::Size(3, 3), 0.8);
        for (int y = 0; y < smooth.rows; ++y) {
            const std::uint8_t* row = smooth.ptr<std::uint8_t>(y);
            for (int c = 0; c < nc; ++c) {
                double sum = 0;
                for (int x = 0; x < smooth.cols; ++x) sum += row[x * nc + c];
                mean[static_cast<std::size_t>(c)][static_cast<std::size_t>(area.y + y)] = sum / smooth.cols;
            }
        }
        return mean;
    };
    const RowMeans mean = row_means(box.x + margin, box.x + box.width - margin);
    const int nc = frame.channels();
    const int lo = std::max(0, rows_span.y) + 1, hi = std::min(frame.rows, rows_span.y + rows_span.height) -
                                                      2;  // rows whose gradient is defined
    auto gradient = [&](int y) {
        double g = 0;
        for (int c = 0; c < nc; ++c) {
            const auto& m = mean[static_cast<std::size_t>(c)];
            const double d = 0.5 * (m[static_cast<std::size_t>(y + 1)] - m[static_cast<std::size_t>(y - 1)]);
            if (std::abs(d) > std::abs(g)) g = d;
        }
        return g;
    };
    auto step_in = [&](const RowMeans& means, int y, int left_out) {
        double best = 0;
        for (const auto& m : means) {
            double above = 0, below = 0;
            for (int k = 0; k < w; ++k) {
                above += m[static_cast<std::size_t>(std::max(0, y - left_out - k))];
                below += m[static_cast<std::size_t>(std::min(frame.rows - 1, y + left_out + k))];
            }
            best = std::max(best, std::abs(below - above) / w);
        }
        return best;
    };
    auto step = [&](int y) { return step_in(mean, y, gap); };
    // A line on the floor beside the obstacle: the step vanishes when its own few rows are left out, and the
    // same step is there (within a few rows: the camera rolls) left and right of the box, wherever there is
    // room. A thin tread or nose of a distant flight is such a line too, but it ends at the flight's sides.
    std::vector<RowMeans> sides;
    if (line_test) {
        const int left0 = std::max(0, box.x - params.line_side_px),
                  right1 = std::min(frame.cols, box.br().x + params.line_side_px);
        if (box.x - left0 >= params.line_min_side_px) sides.push_back(row_means(left0, box.x));
        if (right1 - box.br().x >= params.line_min_side_px) sides.push_back(row_means(box.br().x, right1));
    }
    auto floor_line = [&](int y) {
        if (sides.empty() || step_in(mean, y, params.line_gap_px) >= params.min_step) return false;
        for (const RowMeans& side : sides) {
            bool there = false;
            for (int dy = -slack; dy <= slack && !there; ++dy)
                there = step_in(side, y + dy, gap) >= params.min_step;
            if (!there) return false;
        }
        return true;
    };
    struct Candidate {
        int y;
        double step;
    };
    std::vector<Candidate> candidates;
    double strongest = 0;
    for (int y = std::max(y0, lo + 1); y <= std::min(y1, hi - 1); ++y) {
        const double g = std::abs(gradient(y));
        if (g < params.min_gradient || g < std::abs(gradient(y - 1)) || g < std::abs(gradient(y + 1)))
            continue;
        const double s = step(y);
        if (s < params.min_step || floor_line(y)) continue;
        candidates.push_back({y, s});
        strongest = std::max(strongest, s);
    }
    std::vector<int> kept;  // the candidates strong enough, lowest first
    for (auto it = candidates.rbegin(); it != candidates.rend(); ++it)
        if (it->step >= params.lowest_step_fraction * strongest) kept.push_back(it->y);
    // The near edge of a shadow on the floor: the band up to the next candidate above is the floor below
    // it, darker by one factor in every channel.
    auto shadow_edge = [&](int y, int upper) {
        const int a0 = upper + gap, a1 = y - gap;  // the band's rows, its edges left out
        if (a1 - a0 + 1 < params.shadow_min_rows || nc != 3) return false;
        double lo_k = 1e9, hi_k = -1e9;
        for (int c = 0; c < nc; ++c) {
            const auto& m = mean[static_cast<std::size_t>(c)];
            double band = 0, floor = 0;
            for (int r = a0; r <= a1; ++r) band += m[static_cast<std::size_t>(r)];
            for (int k = 0; k < w; ++k)
                floor += m[static_cast<std::size_t>(std::min(frame.rows - 1, y + gap + k))];
            band /= a1 - a0 + 1, floor /= w;
            if (floor < params.shadow_min_level) return false;
            lo_k = std::min(lo_k, band / floor), hi_k = std::max(hi_k, band / floor);
        }
        if (!(hi_k <= params.shadow_max_ratio && hi_k - lo_k <= params.shadow_ratio_spread)) return false;
        // ... and one colour from row to row, as the floor below is (a dark riser above a shadow, one
        // band with it, holds its nose's highlight and the dark line at its foot: stairs-ahead 44).
        auto spread = [&](int r0, int r1) {
            double lo = 1e9, hi = -1e9, sum = 0;
            for (int r = r0; r <= r1; ++r) {
                double g = 0;
                for (int c = 0; c < nc; ++c)
                    g += mean[static_cast<std::size_t>(c)][static_cast<std::size_t>(r)];
                lo = std::min(lo, g), hi = std::max(hi, g), sum += g;
            }
            return (hi - lo) / std::max(1.0, sum / (r1 - r0 + 1));
        };
        const int below1 = std::min(frame.rows - 1, y + gap + w - 1);
        if (spread(a0, a1) > params.shadow_row_spread + spread(y + gap, below1)) return false;
        // ... and darker than what lies above it too (stairs-ahead 5: the lower course of a brick riser
        // has the floor's colours darker, and the course above its mortar line is darker still).
        for (int c = 0; c < nc; ++c) {
            const auto& m = mean[static_cast<std::size_t>(c)];
            double band = 0, above = 0;
            for (int r = a0; r <= a1; ++r) band += m[static_cast<std::size_t>(r)];
            for (int k = 0; k < w; ++k) above += m[static_cast<std::size_t>(std::max(0, upper - gap - k))];
            band /= a1 - a0 + 1, above /= w;
            if (above < params.shadow_min_above * band) return false;
        }
        return true;
    };
    for (std::size_t i = 0; i < kept.size(); ++i) {
        const int best = kept[i];
        if (params.shadow_max_ratio > 0 && i + 1 < kept.size() && shadow_edge(best, kept[i + 1])) continue;
        const double a = std::abs(gradient(best - 1)), b = std::abs(gradient(best)),
                     c = std::abs(gradient(best + 1));
        const double denom = a - 2 * b + c;
        const double offset = std::abs(denom) > 1e-9 ? 0.5 * (a - c) / denom : 0.0;
        rows.push_back(best + std::clamp(offset, -0.5, 0.5) + 0.5);
    }
    return rows;
}

std::vector<cv::Point2d> find_base_line(const cv::Mat& grey_in, const cv::Rect& roi_in, int bands,
                                        const BaseRowParams& params) {
    std::vector<cv::Point2d> points;
    if (grey_in.empty() || roi_in.area() <= 0 || bands < 1) return points;
    const cv::Mat& grey = grey_in;
    const cv::Rect roi = roi_in & cv::Rect(0, 0, grey.cols, grey.rows);
    if (roi.width < bands * 4) return points;
    BaseRowParams band_params = params;
    band_params.column_fraction = 0.9;
    for (int b = 0; b < bands; ++b) {
        const int x0 = roi.x + roi.width * b / bands, x1 = roi.x + roi.width * (b + 1) / bands;
        const double v = find_base_row(grey, cv::Rect(x0, roi.y, x1 - x0, roi.height), band_params);
        if (std::isfinite(v)) points.emplace_back(0.5 * (x0 + x1), v);
    }
    return points;
}

}  // namespace ers::fusion
