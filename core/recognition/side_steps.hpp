#pragma once
// Whether an obstacle's ends are staircases (session 26, rec33, issue 4). A flight's end stands still for a
// step's rows and jumps outwards at each nosing; a ramp's end is one straight slanted line, which moves by
// about the same amount on every row. side_jaggedness (aligned_view.hpp) measures how far an end's edge is
// from a line, which a textured floor fakes on a ramp, and its line fits keep only the rows within 2 px of
// the line, which a low-riser flight's 3-4 px notches leave (900042209: the least-squares cue unmeasurable on
// 35 of 60 frames). Here each end's run of rows is read as it is: still rows against the mean widening.
//   const EndSteps e = side_steps(grey, view_region(box, grey.size(), 0.3, 0.15, 0.35));
//   if (e.left >= 0.4 && e.right >= 0.4) ...  // both ends step

#include <opencv2/core/mat.hpp>

namespace ers::recognition {

/// Each end's stepping on `rect` (an obstacle's region: the class box grown by the view's region): per row of
/// the rectangle's middle 80 %, the end's edge as side_jaggedness finds it (the sub-pixel x of the strongest
/// horizontal brightness step in [-0.1, 0.35] of the width from that end; rows whose step is under half the
/// end's upper-quartile step left out). The end's own edge is the longest run of kept rows (a single missing
/// row bridged) moving at most max_jump_px from one to the next (texture and the floor jump further); over
/// it, the moves per row d (outward > 0: the obstacle widens down the rows) and 1 - median |d| / mean
/// outward d, clipped to [-1, 1]. A straight slanted end moves by about its mean on every row (near 0); a
/// staircase stands still on most rows and widens in its jumps (900042209: 3-4 px every 8 rows, 0.5-0.7).
/// 0 for a run widening under 0.15 px per row (an upright end), -1 for a run under min_run rows or too small
/// a rectangle (under 16 x 10 px).
struct EndSteps {
    double left = -1.0;
    double right = -1.0;
};
EndSteps side_steps(const cv::Mat& grey, const cv::Rect& rect, double max_jump_px = 5.0, int min_run = 12);

}  // namespace ers::recognition
