#pragma once
// Optimal one-to-one assignment (the Hungarian / Kuhn-Munkres method, O(n^3)) for matching predicted object
// tracks to this frame's detections in the ego-motion tracker.
//   auto match = solve_assignment(cost);   // match[row] = column or -1

#include <vector>

namespace ers::tracking {

/// Minimum-cost assignment of rows to columns of a (rows x cols) cost matrix, any shape. Returns for each
/// row its column, or -1 when the row is left out (more rows than columns). Costs must be finite.
std::vector<int> solve_assignment(const std::vector<std::vector<double>>& cost);

}  // namespace ers::tracking
