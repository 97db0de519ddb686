#pragma once
// Drawing a TrackResult onto a frame (paper Fig. 12-14: the flow field, and the moving objects' centres
// marked with coloured circles). Used by `ers track --annotate`; the console may draw its own.
//   draw_tracking(frame_bgr, tracker->process(frame));

#include <opencv2/core.hpp>

#include "tracking/tracker.hpp"

namespace ers::tracking {

/// Colour (BGR) used for object `id` (stable per id) and for flow cluster `cluster` (-1: grey).
cv::Scalar object_colour(int id);

/// Draws every flow vector (background thin, object vectors in their object's colour), each object's
/// bounding box, a circle at its centre and its id. `frame` must be CV_8UC3.
void draw_tracking(cv::Mat& frame, const TrackResult& result);

}  // namespace ers::tracking
