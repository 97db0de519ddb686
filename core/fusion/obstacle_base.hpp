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

/// Where the base is looked for when the ROI is the recogniser's box: the cascade's window is a context
/// square around the obstacle (about 0.55-0.70 of the truth's context square, 130-140 px at 320x240 whatever
/// the distance), so its bottom is not the obstacle's base. On the simulator (ers eval fusion --recognizer
/// --seeds 4 --dump, the frames whose base is in view) the true base row lies at 0.50-1.45 of the box's
/// height below its top (5th-95th percentile), from 60 px above the box's bottom to 60 px below it.
struct BoxBaseParams {
    double top_fraction = 0.4;     // the base is looked for below this share of the box's height ...
    int bottom_margin_px = 2;      // ... down to this far above the image's bottom
    double column_fraction = 0.6;  // central share of the box's width that is averaged
    double min_gradient = 4.0;  // weakest mean |d/dy| (grey levels per pixel, strongest channel) of an edge
    int step_gap_px = 2;        // an edge is a step between the floor and the obstacle: the mean colours of
    int step_rows = 5;          // step_rows rows above and below it (step_gap_px rows left out at the edge,
                                // so a thin line on the floor, a tile joint, is no step) ...
    double min_step = 8.0;      // ... differ by at least this (grey levels, strongest channel) ...
    double lowest_step_fraction = 0.3;  // ... and by this share of the strongest step's; the lowest one wins
    // A line across the floor (a tile joint: near the camera 4-5 px of dark grout with the same tile on both
    // sides) passes the step test above and, being the lowest, won over the obstacle's foot (slope-ahead 17:
    // a ramp at 2 m measured at 0.8 m). A candidate is such a line when its step vanishes with line_gap_px
    // rows left out at the edge and the same step lies within line_rows_px rows in the line_side_px columns
    // left and right of the box (each side with at least line_min_side_px columns in the image; none: kept).
    // A distant flight's thin tread is a line too, but it ends at the flight's sides. 0: no such test.
    int line_gap_px = 5;
    int line_side_px = 40;
    int line_min_side_px = 10;
    int line_rows_px = 3;
    // A flight lit from behind casts its shadow on the floor towards the camera: the lowest step is then the
    // shadow's near edge, not the foot (stairs-ahead 43: 6-12 px below it, the flight 7-30 % too near, and
    // the stair fits, anchored there, took the foot for hidden and made it worse). Under one white light a
    // shadow is the floor without the direct light: its colours are the floor's scaled down alike in every
    // channel. A candidate is that near edge, and no base, when there is a candidate above it and the band
    // between the two (their edges left out, at least shadow_min_rows rows) holds the floor's colours below
    // it times one factor (at most shadow_max_ratio; the channels' factors within shadow_ratio_spread of
    // each other; each channel at least shadow_min_level grey levels on the floor), is one colour from row
    // to row (its rows' spread at most shadow_row_spread of their mean more than the floor's below: a dark
    // riser merged with the shadow above it holds its nose's highlight, stairs-ahead 44), and is darker than
    // what lies above it by shadow_min_above in every channel (the lower course of a brick riser has the
    // floor's colours darker too, but the course above its mortar line is darker still: stairs-ahead 5).
    // 0: no such test, the default. Off: it gains on the seeds it was built for (`ers eval fusion
    // --recognizer`, seeds 41-48 stairs distance p90 24.5 -> 7.0 %, stairs-ahead 43 55.4 -> 2.4 %; seeds
    // 9-16 wall 1.74 -> 1.45 %, a wall's shadow; seeds 1-8 every pooled row as before), but a dark riser
    // of about the floor's hue under a lighter tread passes as a shadow too (seeds 25-32: stairs-ahead 28
    // and 29, distance p90 1.2 -> 17.6 / 11.7 %, stairs 1.71 -> 10.70 %; docs/fusion.md, session 22).
    // 0.85 with the switch (set_fusion_switch "box_shadow_test").
    double shadow_max_ratio = 0.0;
    double shadow_ratio_spread = 0.06;
    double shadow_min_level = 20.0;
    int shadow_min_rows = 3;
    double shadow_row_spread = 0.12;
    double shadow_min_above = 1.05;
};

/// The obstacle's base inside (or below) a detector's box: the lowest step edge (floor below, something else
/// above) between `top_row` (the caller's bound: the box's top_fraction, the horizon's reach) and the image's
/// bottom, over the box's central columns; sub-pixel, NaN when there is none.
double find_base_row_in_box(const cv::Mat& frame, const cv::Rect& box, double top_row,
                            const BoxBaseParams& params = {});

/// Every step edge that passes for a base there, lowest first (the first is find_base_row_in_box()'s): the
/// caller may pick the lowest one that another sensor confirms (a wall's shadow on the floor ends in a step
/// edge below its base).
std::vector<double> find_base_rows_in_box(const cv::Mat& frame, const cv::Rect& box, double top_row,
                                          const BoxBaseParams& params = {});

/// The base edge sampled across the ROI: the refined base row of each of `bands` vertical bands, as image
/// points (column at the band's centre, sub-pixel row); bands without an edge are left out.
std::vector<cv::Point2d> find_base_line(const cv::Mat& grey, const cv::Rect& roi, int bands = 5,
                                        const BaseRowParams& params = {});

}  // namespace ers::fusion
