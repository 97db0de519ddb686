#pragma once
// The horizon inside a box (session 25, rec31, issue 4). The simulated floor is an endless plane under a
// plain backdrop, so on an open floor the horizon is a straight brightness step across the whole frame
// (backdrop above, far floor below), and the cascade fires on it: a box with the step near its top and
// plain floor below looks, to a window-sized detector, like a wall's face above its base. Where the box
// sits against the camera view does not tell it from an obstacle (the cascade places both at the same
// rows for their size), but what lies on the horizon row does: a wall within range is taller than the
// camera (0.8-2 m against 0.45 m), so its face hides the horizon in its columns, and a flight's far wall
// hides it behind the flight. A box whose middle columns show one clear step on the horizon row has the
// open floor and the backdrop there, not a wall.
//   const HorizonLine h = horizon_line(view.intrinsics, view.pose, frame.size());
//   if (horizon_step(grey, box, h) > 12) ...   // grey levels: the backdrop meets the floor in the box

#include <cmath>
#include <opencv2/core/mat.hpp>

#include "common/camera.hpp"

namespace ers::recognition {

/// The horizon (the image of the floor infinitely far ahead) as a line across a frame: its row at the
/// frame's left edge (x = 0) and right edge (x = width), in that frame's pixels. NaN rows: unknown.
struct HorizonLine {
    double left = NAN;
    double right = NAN;
    double width = 0.0;  // the frame's width the rows are for
    bool valid() const { return std::isfinite(left) && std::isfinite(right) && width > 0; }
    /// The row at column x (linear between the two edges).
    double at(double x) const { return left + (right - left) * x / width; }
};

/// The horizon of a camera view, scaled to a frame of `frame` size (the view's intrinsics may be for
/// another resolution). Invalid when the floor far ahead is not in front of the camera.
HorizonLine horizon_line(const CameraIntrinsics& K, const CameraPose& pose, cv::Size frame);

/// How the step is measured: per column of the box's middle (columns [x + side_fraction x w, x + (1 -
/// side_fraction) x w)), the mean of `band_px` rows above the horizon row minus that of `band_px` rows
/// below it (each band `gap_px` away from the row, where the step's own blur is); the signed differences'
/// median over the columns (one step with one sign across the box; texture averages out); its largest
/// magnitude over the horizon shifted by -search_px..search_px rows (the attitude estimate's error).
/// Pixels of a 240-row frame; scaled to the frame's height.
struct HorizonStepParams {
    int band_px = 4;
    int gap_px = 1;
    int search_px = 3;
    double side_fraction = 0.2;
};

/// The horizon's brightness step inside `box` of a grey (CV_8UC1) frame, in grey levels (>= 0). 0 when
/// the line is invalid, the box is empty or the horizon row is not inside the box at its middle column.
double horizon_step(const cv::Mat& grey, const cv::Rect& box, const HorizonLine& horizon,
                    const HorizonStepParams& params = {});

/// The largest such step on the rows of the box below the horizon (lines parallel to it, from below the
/// horizon's own step and search to the box's bottom; the whole box when the horizon is above it): an
/// obstacle's top edge, a tread's or a shadow's edge. Plain floor, whose brightness changes slowly with
/// distance, gives a small one. 0 when the line is invalid or the box is empty.
double floor_step(const cv::Mat& grey, const cv::Rect& box, const HorizonLine& horizon,
                  const HorizonStepParams& params = {});

/// Where the horizon lies in `box` (session 26, rec35): (horizon row at the box's centre column - the
/// box's top row) / its side. 0: the horizon on the top edge; > 0 below it (the box reaches up into the
/// backdrop); < 0 the whole box under the horizon, on the floor. The obstacles the eval's streams box
/// right 1.3-3 m ahead lie within -0.12 .. 0.25 (p5-p95; the cascade places a box of the size it finds at
/// the rows such an obstacle has). NaN when the line is invalid or the box is empty.
double horizon_place(const cv::Rect& box, const HorizonLine& horizon);

}  // namespace ers::recognition
