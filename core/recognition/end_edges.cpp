#include "recognition/end_edges.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace ers::recognition {

std::array<EndEdges, 2> end_edges(const cv::Mat& grey, const cv::Rect& r) {
    const cv::Rect crop =
        cv::Rect(r.x - r.width / 10 - 4, r.y - 4, r.width + 2 * (r.width / 10) + 8, r.height + 8) &
        cv::Rect(0, 0, grey.cols, grey.rows);
    cv::Mat s, gx;
    cv::GaussianBlur(grey(crop).clone(), s, cv::Size(3, 3), 0.8);
    cv::Sobel(s, gx, CV_32F, 1, 0, 3);
    std::array<EndEdges, 2> out;
    for (int side = 0; side < 2; ++side) {
        EndEdges& e = out[static_cast<std::size_t>(side)];
        const int lo = side == 0 ? r.x - r.width / 10 : r.x + r.width - r.width * 35 / 100,
                  hi = side == 0 ? r.x + r.width * 35 / 100 : r.x + r.width + r.width / 10;
        const int x0 = std::max(1, lo), x1 = std::min(grey.cols - 1, hi);
        for (int y = r.y + r.height / 10; y < r.y + r.height - r.height / 10; ++y) {
            const float* row = gx.ptr<float>(y - crop.y);
            const auto p = [&](int x) { return row[x - crop.x]; };  // frame x
            int best = x0;
            for (int x = x0; x < x1; ++x)
                if (std::abs(p(x)) > std::abs(p(best))) best = x;
            double xb = best;
            if (best > x0 && best < x1 - 1) {
                const double a = std::abs(p(best - 1)), b = std::abs(p(best)), c = std::abs(p(best + 1));
                const double den = a - 2 * b + c;
                if (std::abs(den) > 1e-6) xb += 0.5 * (a - c) / den;
            }
            e.ys.push_back(y);
            e.xs.push_back(xb);
            e.ws.push_back(std::abs(p(best)));
        }
        std::vector<double> sorted = e.ws;
        std::sort(sorted.begin(), sorted.end());
        e.keep = sorted.empty() ? 0.0 : 0.5 * sorted[sorted.size() * 3 / 4];
    }
    return out;
}

}  // namespace ers::recognition
