#pragma once
// Pyramidal Lucas-Kanade on pyramids that cv::buildOpticalFlowPyramid(..., true) built (each level's Scharr
// derivatives stored): cv::calcOpticalFlowPyrLK's result bit for bit, in about half its instructions.
//   lk_flow(prev_pyr, next_pyr, from, to, status, cv::Size(15, 15), 1, term, 0, 3e-3);
//
// Why: LK is ~70 % of the ego-motion tracker's instructions. OpenCV 4.6's x86 code takes each window row 8
// pixels at a time in SSE and the rest (7 of 15) one by one, and those scalar pixels (three bilinear
// interpolations each) are most of its cost. Here the last columns go through one more 8-pixel SIMD step,
// overlapping the previous one, for their integer interpolations (exact in any order); only their float
// sums stay scalar, in OpenCV's order, so every float is the same. Elsewhere (another CPU, an error output,
// a window under 8 columns, a pyramid without derivatives) it calls calcOpticalFlowPyrLK itself.
// The arithmetic (fixed-point weights, rounding, the order of the sums, the stopping rules) is that of
// OpenCV's LKTrackerInvoker (modules/video/src/lkpyramid.cpp, Apache-2.0), which it must equal.

#include <opencv2/core.hpp>
#include <vector>

namespace ers::tracking {

/// cv::calcOpticalFlowPyrLK(prev_pyr, next_pyr, prev_pts, next_pts, status, cv::noArray(), win, max_level,
/// criteria, flags, min_eigen) for one-channel 8-bit pyramids; `next_pts` is the initial guess with
/// cv::OPTFLOW_USE_INITIAL_FLOW (same size as `prev_pts`), else replaced. Thread-safe.
void lk_flow(const std::vector<cv::Mat>& prev_pyr, const std::vector<cv::Mat>& next_pyr,
             const std::vector<cv::Point2f>& prev_pts, std::vector<cv::Point2f>& next_pts,
             std::vector<uchar>& status, cv::Size win, int max_level, cv::TermCriteria criteria, int flags,
             double min_eigen);

}  // namespace ers::tracking
