#pragma once
// Session 21: stage 2 (stairs versus slope) on an obstacle-ALIGNED view. The cascade's box is a square of
// mostly floor and background around an obstacle a third of its height; resized to 50 x 50 a 4-step flight
// is ~3 px a step. Here the obstacle's rows are found in the box from the image alone (the band whose rows
// differ both from the floor at the box's foot and from what lies at its top), that band is resampled
// with its own aspect (e.g. 96 x 32: ~8 px a step) and described by HOG with small cells.
//   AlignedViewSpec spec;                          // 96 x 32, 8 x 4 cells, 9 unsigned bins
//   cv::Rect band = obstacle_band(grey, box);      // frame pixels, inside box
//   cv::Mat row = aligned_view_vector(grey, box, spec);   // 1 x spec.size(), CV_32F

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace ers::recognition {

struct AlignedViewSpec {
    int width = 96, height = 32;      // the band is resampled to width x height
    int cell_w = 8, cell_h = 4;       // HOG cells; blocks are 2 x 2 cells, a cell apart
    int bins = 9;                     // orientation bins over 0..180 (0..360 signed)
    bool signed_orientation = false;  // a bright-above-dark edge is not a dark-above-bright one
    /// The band's rows are padded by this fraction of its height on each side (the nosing and foot edges).
    double pad = 0.15;
    /// true: the view is also cut to the obstacle's columns (obstacle_columns); false: the box's width.
    bool align_columns = false;
    int size() const;
    /// An error text when cv::HOGDescriptor cannot take the geometry, else empty.
    std::string check() const;
};

/// The obstacle's rows inside `box` (clipped to the frame) as a rectangle of the box's width: over the box's
/// central columns [0.2, 0.8], per row the mean brightness and the mean horizontal-gradient magnitude
/// (texture), both scaled by their spread over the box; a row's score is its distance to the foot rows'
/// (bottom 12 %: the floor under the obstacle) or to the top rows' (top 12 %: background or far floor),
/// whichever is nearer, smoothed over 5 rows. The band grows from the best-scoring row of the box's middle
/// [0.2, 0.8] while rows score >= 0.4 x that (gaps of up to 3 rows bridged). A band under 0.12 of the box
/// (a flat box, or an obstacle of the floor's look) falls back to the box's rows [0.3, 0.7].
cv::Rect obstacle_band(const cv::Mat& grey, const cv::Rect& box);

/// The obstacle's columns inside `band` (obstacle_band's) of `box`: per column the mean brightness and mean
/// vertical-gradient magnitude over the band's rows against the same over a strip of floor just below it
/// (above it when the band reaches the box's foot), scaled by their spread; the span grows from the
/// best-scoring column of the middle [0.3, 0.7] while columns score >= 0.3 x that (gaps of up to 4 bridged),
/// padded by 5 % of the box width. Under 0.3 of the box wide: the band itself.
cv::Rect obstacle_columns(const cv::Mat& grey, const cv::Rect& box, const cv::Rect& band);

/// Session 23 (rec25): how far obstacle_columns' span may reach across columns that score under its share of
/// the peak. A flight of the floor's look (wood on wood) scores low over its treads and high only at its
/// shaded, notched end, 60-80 px from the middle's peak: bridging 4 px cuts that end off, and with it the
/// side outline the outline rule reads. The defaults are obstacle_columns' own (bit for bit).
struct ColumnSearch {
    double share = 0.3;  ///< columns scoring >= share x the middle's peak belong to the span
    int max_gap = 4;     ///< gaps of up to this many px are bridged ...
    /// ... or of up to this fraction of the band's width when larger (0: max_gap alone). 1: the span from
    /// the first to the last column of the band that reaches the share, whatever lies between.
    double bridge = 0.0;
    bool is_default() const { return share == 0.3 && max_gap == 4 && !(bridge > 0); }
};
cv::Rect obstacle_columns(const cv::Mat& grey, const cv::Rect& box, const cv::Rect& band,
                          const ColumnSearch& search);

/// obstacle_columns' per-column score over `band` (smoothed over 5 columns, one per column of band & box),
/// empty when no floor strip fits; a measurement hook for `ers eval view-band --profile`.
std::vector<double> obstacle_column_scores(const cv::Mat& grey, const cv::Rect& box, const cv::Rect& band);

/// Session 22: `box` grown down / up by these fractions of its height and by `side` of its width on each
/// side, clipped to a frame of `size`: the region the view rule searches the band in around the cascade's
/// box, which is narrower than the obstacle's context square and can cut off a flight's foot.
cv::Rect view_region(const cv::Rect& box, cv::Size size, double down, double up, double side);

/// Session 22 (rec21), a measured cue, not used by the recogniser: how far an obstacle's two ends are from
/// straight lines. Per row of `rect`'s middle 80 %, the sub-pixel x of the strongest horizontal brightness
/// step near its left end ([-0.1, 0.35] of its width) and near its right end; a line through each side's x(y)
/// over the rows with a clear edge (>= half the side's upper-quartile step), refitted without the rows over 2
/// px off; the kept rows' median |residual| in px, the mean of both sides. A ramp's side is one straight
/// slanted line (~0.1-0.2 px); a flight's is a staircase of notches (~0.5-1 px at the frame's resolution;
/// under a pixel, so a 64 x 24 view loses it). -1 when a side has under 4 edge rows (an end of the floor's
/// look), 0 for a rectangle under 16 x 10 px.
double side_jaggedness(const cv::Mat& grey, const cv::Rect& rect);

/// Session 23 (rec25): how each side's line is fitted. LeastSquares: side_jaggedness above (one fit, one 2 px
/// rejection, a refit). Consensus: of the clear-edge rows, the pair of rows whose line has the most rows
/// within 2 px, refitted on those; the median |residual| of those. When a rectangle's rows reach above the
/// obstacle (far floor: a strongest step anywhere), the least-squares line lies near neither the end's rows
/// nor those, under 4 rows stay and the cue is undefined (900004205: 37 of 60 frames on the cascade's
/// region); the consensus line is the end's.
enum class SideFit { LeastSquares, Consensus };
double side_jaggedness(const cv::Mat& grey, const cv::Rect& rect, SideFit fit);

/// Session 22 (rec22): the rectangle aligned_view_vector resamples: obstacle_band(grey, box) padded by `pad`
/// of its height (clipped to the box), with `align_columns` cut to obstacle_columns; empty for a box under
/// 8 x 8 px after clipping. The outline rule measures side_jaggedness on it at frame resolution.
cv::Rect view_rectangle(const cv::Mat& grey, const cv::Rect& box, double pad, bool align_columns);
/// The same with the columns found by `search` (session 23; the default search is the call above).
cv::Rect view_rectangle(const cv::Mat& grey, const cv::Rect& box, double pad, bool align_columns,
                        const ColumnSearch& search);

/// The HOG of obstacle_band(grey, box) padded by spec.pad (clipped to the box; with spec.align_columns cut to
/// obstacle_columns), resampled to spec's
/// width x height (area interpolation shrinking, linear growing), as one CV_32F row of spec.size() values;
/// a box under 8 x 8 pixels after clipping gives zeros. grey: CV_8UC1 (BGR is converted).
cv::Mat aligned_view_vector(const cv::Mat& image, const cv::Rect& box, const AlignedViewSpec& spec);
/// The same HOG on a rectangle view_rectangle already found (aligned_view_vector without the band and
/// column search): the view and outline rules share one search per frame.
cv::Mat aligned_view_of_rectangle(const cv::Mat& image, const cv::Rect& rectangle,
                                  const AlignedViewSpec& spec);

}  // namespace ers::recognition
