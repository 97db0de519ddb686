#pragma once
// An obstacle's two ends read row by row: side_jaggedness (aligned_view.hpp) fits a line to each end's edge,
// side_steps (side_steps.hpp) reads how it moves from row to row. Both must read the same edges, so the
// search is here once.
//   const auto ends = end_edges(grey, rect);
//   for (const EndEdges& e : ends) ...  // e.xs[i] where e.ws[i] >= e.keep

#include <array>
#include <opencv2/core/mat.hpp>
#include <vector>

namespace ers::recognition {

/// One end's edge: per row of the rectangle's middle 80 %, the row, the sub-pixel x of the strongest
/// horizontal brightness step in [-0.1, 0.35] of the width from that end (left: [x - 0.1 w, x + 0.35 w)), and
/// that step's strength. Rows whose step is under `keep` (half the end's upper-quartile step) have no clear
/// edge: the side of a tread of the floor's look.
struct EndEdges {
    std::vector<double> ys, xs, ws;
    double keep = 0.0;
};

/// The left ([0]) and right ([1]) ends' edges of `rect` on a grey frame, `rect` already clipped to it and at
/// least 16 x 10 px. The blur (3 x 3, sigma 0.8) and the x derivative run on the rectangle widened by a tenth
/// on each side plus 4 px, so they see what they would see on the whole frame.
std::array<EndEdges, 2> end_edges(const cv::Mat& grey, const cv::Rect& rect);

}  // namespace ers::recognition
