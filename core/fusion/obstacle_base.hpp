#pragma once
// The image row where an obstacle meets the floor. The recogniser's ROI (paper 2.3.2) is only as tight as
// the cascade's window grid, so the row is refined to the strongest near-horizontal edge around the ROI's
// bottom: the lowest edge of comparable strength (mean vertical gradient over the ROI's central columns,
// sub-pixel by parabolic interpolation).
//   double v = find_base_row(grey, roi, {});   // NaN when no edge is found

#include <opencv2/core.hpp>

namespace ers::fusion {

struct BaseRowParams {
    double search_fraction = 0.35;  // search up to this share of the ROI's height above its bottom (>= 6 px)
    double below_fraction = 0.05;   // ... and this share below it (>= 2 px): further down lie the obstacle's
                                    // own shadow edges on the floor, which must not pass for its foot
    double column_fraction = 0.6;   // central share of the ROI's width that is averaged
    double min_gradient = 4.0;      // weakest mean |d/dy| (grey levels per pixel) accepted as an edge
    double lowest_edge_fraction = 0.35;  // the lowest edge at least this share of the strongest one wins
    bool use_colour = true;  // on a BGR frame, each row's edge is the strongest of the three channels': a
                             // grey riser on a brown floor can have the floor's luminance, not its colour
};

/// Row profile of the mean vertical gradient over columns [x0, x1) of the grey image, one value per row
/// (d/dy, positive where it gets brighter downwards). Rows outside the image read 0.
std::vector<double> vertical_gradient_profile(const cv::Mat& grey, int x0, int x1);

/// Per row, the vertical gradient of the channel (B, G or R) where it is strongest, with its sign; on a grey
/// image the same as vertical_gradient_profile().
std::vector<double> edge_profile(const cv::Mat& frame, int x0, int x1);

/// The refined base row in image pixels (sub-pixel), or NaN when no edge is strong enough. `grey` may be
/// a BGR frame (then its colour edges count, see BaseRowParams::use_colour).
double find_base_row(const cv::Mat& grey, const cv::Rect& roi, const BaseRowParams& params = {});

/// The base edge sampled across the ROI: the refined base row of each of `bands` vertical bands, as image
/// points (column at the band's centre, sub-pixel row); bands without an edge are left out.
std::vector<cv::Point2d> find_base_line(const cv::Mat& grey, const cv::Rect& roi, int bands = 5,
                                        const BaseRowParams& params = {});

}  // namespace ers::fusion
