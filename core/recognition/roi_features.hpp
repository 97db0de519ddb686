#pragma once
// The obstacle classifier's ROI vector (paper 2.3.3: the ROI resized to 25x25 or 50x50 before PCA), in one
// of two kinds: the normalised grey values themselves (side x side values, the paper's), or oriented-
// gradient channels of the same resized ROI (cells x cells x bins values, HOG-like), which keep the shape
// of the obstacle's edges (a wall's top edge, the stairs' repeated step edges, a ramp's slanted sides) and
// drop most of the surface texture, lighting and polarity that the grey values carry.
//   RoiVectorSpec spec{.kind = RoiVectorKind::Gradients, .side = 50};
//   cv::Mat row = roi_vector(grey, roi, spec);   // 1 x spec.size(), CV_32F

#include <opencv2/core.hpp>
#include <string>

#include "common/result.hpp"

namespace ers::recognition {

enum class RoiVectorKind {
    Pixels,     // side x side grey values, zero mean, unit variance (optionally polarity-normalised)
    Gradients,  // oriented gradient energy per cell, (side / cell)^2 x bins values (see RoiVectorSpec)
};
/// "pixels", "gradients".
const char* to_string(RoiVectorKind k);
/// Accepts "pixels" / "grey", "gradients" / "grad" / "hog".
Result<RoiVectorKind> roi_vector_kind_from_string(const std::string& s);

/// Where in the ROI the vector looks, and what it appends (sessions 8 and 9; the defaults are the vector of
/// every earlier bundle, and pca.yml omits them).
struct RoiVectorShape {
    /// The vector is made of the ROI's rows [band_top, band_bottom) (fractions of its height), resized
    /// anisotropically to side x side: the cascade's square boxes hold a wide, low obstacle in about rows
    /// 0.27..0.71 (the context square in 0.35..0.65), so a band gives it more of the cell rows.
    double band_top = 0.0;
    double band_bottom = 1.0;
    /// > 1: the box is first grown by this factor horizontally about its centre (clipped to the frame;
    /// roi_vector only, a bare patch has no outside): the cascade's boxes cut a wide obstacle's ends off
    /// (its sides reach -0.33..1.29 of the box width, median), and the sides are what tell a ramp's
    /// straight slant from a flight's stepped outline.
    double widen = 1.0;
    /// > 0: appends 2 x profile_lags + 1 values, a vertical shape descriptor of the (band of the) resized
    /// ROI: the normalised autocorrelation at lags 1..profile_lags of the per-row horizontal-edge energy and
    /// of the per-row brightness derivative (stairs: edges and tread / riser shading repeating with the
    /// step; a ramp: a smooth ramp plus texture), and the horizontal-edge share of the gradient energy.
    /// Shift-invariant vertically: the same wherever the obstacle sits in the box.
    int profile_lags = 0;
    double profile_weight = 1.0;  // the descriptor's values are multiplied by this before PCA
    /// Session 9, gradient vectors only:
    /// Gradients: the bins span 0..360 degrees (a gradient and its reverse in different bins: a
    /// bright-above-dark edge is not a dark-above-bright one), e.g. 18 bins; false: unsigned, 0..180
    /// (pca.yml key "signed", absent in every earlier bundle).
    bool signed_orientation = false;
    /// Gradients: > 0 appends a second, finer grid of cells of this width (and fine_cell_rows height; 0:
    /// square) over the same resized ROI, block-normalised on its own grid, before PCA: the coarse cells
    /// keep the obstacle's outline, the fine ones the spacing of step edges (pca.yml "fine_cell",
    /// "fine_cell_rows"; absent: none).
    int fine_cell = 0;
    int fine_cell_rows = 0;
    bool is_default() const {
        return band_top == 0.0 && band_bottom == 1.0 && profile_lags == 0 && widen == 1.0 &&
               !signed_orientation && fine_cell == 0 && fine_cell_rows == 0;
    }
    /// The fine grid's cell height (fine_cell_rows, or fine_cell when 0); 0 without a fine grid.
    int fine_cell_height() const {
        return fine_cell <= 0 ? 0 : (fine_cell_rows > 0 ? fine_cell_rows : fine_cell);
    }
    /// The band's rows of an ROI (clipped to it; at least one row).
    cv::Rect band_of(const cv::Rect& roi) const;
    /// The part of a frame of `frame` size the vector of `roi` is made of: roi widened, clipped to the
    /// frame, then its band.
    cv::Rect region_of(const cv::Rect& roi, cv::Size frame) const;
};

/// How an ROI becomes the classifier's vector.
struct RoiVectorSpec {
    RoiVectorKind kind = RoiVectorKind::Pixels;
    int side = 25;                    // the ROI is resized to side x side pixels (25 or 50; >= 4)
    bool canonical_polarity = false;  // pixels: negate when the centre is darker than the whole
    int cell = 5;                     // gradients: cell side in pixels of the resized ROI (divides side)
    /// Gradients: cell height in pixels (divides side); 0: `cell` (square cells). Shorter cells resolve
    /// the rows of a wide, low obstacle (the stairs' nosings, a ramp's top and foot edges) that a
    /// context square (1.1 x the longer edge) squeezes into one or two rows of square cells.
    int cell_rows = 0;
    int bins = 9;  // gradients: orientation bins over 0..180 degrees (0..360 with shape.signed_orientation)
    /// Gradients: each cell's histogram is divided by the L2 norm of the 3 x 3 cells around it (local
    /// contrast normalisation), so a dim part of the obstacle and a brightly lit one weigh the same.
    bool block_normalise = true;
    RoiVectorShape shape;  // band of the ROI, appended shape descriptor (defaults: none)

    /// Length of the vector: side^2 for pixels, (side / cell) * (side / cell height) * bins for gradients
    /// (plus the same for the fine grid), plus 2 x shape.profile_lags + 1 with the shape descriptor.
    int size() const;
    /// Gradients: the cell height in pixels (cell_rows, or cell when 0).
    int cell_height() const { return cell_rows > 0 ? cell_rows : cell; }
    /// An error text when the spec cannot make vectors (bad side, cell or bins), else empty.
    std::string check() const;
};

/// Session 10: stage 2's row-profile block (stairs versus slope), made at the frame's NATIVE resolution over
/// the box itself (not widened, not resized to side x side): a 5-step flight in a 150-px box is ~3 px a step
/// once the box is resized to 50 rows, below the 10-px gradient cells, but ~17 px a step in the frame. Over
/// the box's central columns [col_lo, col_hi) and rows [row_lo, row_hi), per row: the mean brightness
/// (z-scored over the rows) and the mean signed vertical gradient (I(y+1) - I(y-1), divided by the region's
/// mean |dI/dy|: coherent horizontal edges near +-1, texture near 0); each resampled to `rows` values
/// (position-dependent), and the magnitude spectrum (bins 1..spectrum of the profiles resampled to 64 rows,
/// each spectrum L2-normalised: period- and shift-invariant: a flight is a step pattern of shaded bands, a
/// planked ramp thin seams on one shade), then 3 statistics of the native brightness profile (skewness,
/// kurtosis - 3, mean |gradient coherence|). It assumes light from above: treads and risers are told by
/// their shading rows, which a light from the side or below changes (docs/recognition.md, Session 10).
/// Raw values; ObstaclePca standardises and weighs them (pca.yml "stairs_profile_*").
struct StairsProfileSpec {
    int rows = 0;      // 0: no block (every earlier bundle)
    int spectrum = 0;  // spectrum bins per profile (0..32)
    double col_lo = 0.25, col_hi = 0.75;
    double row_lo = 0.0, row_hi = 1.0;
    /// Session 13: > 0 appends kSideValues values after the block above (stairs_side_values: the box's two
    /// ends, a flight's stepped outline against a ramp's straight slant), read over a strip from side_out x
    /// the box width outside each side edge to side_in x it inside (clipped to the frame), the block's rows.
    /// pca.yml "stairs_profile_side" [out, in]; absent: none (every earlier bundle).
    static constexpr int kSideValues = 12;
    double side_out = 0.0, side_in = 0.0;
    /// Session 13: true appends kBandValues values after those (stairs_band_values: the native row
    /// profile's edges, a flight's sharp steps between flat bands against seams and smooth grain) (pca.yml
    /// "stairs_profile_bands" 1; absent: none).
    static constexpr int kBandValues = 5;
    bool bands = false;
    bool enabled() const { return rows > 0; }
    bool has_side() const { return rows > 0 && side_out + side_in > 0.0; }
    bool has_bands() const { return rows > 0 && bands; }
    /// Values after the session-10 part (side values, band values).
    bool has_extra() const { return has_side() || has_bands(); }
    /// The session-10 part's length (what a member trained without the session-13 values reads).
    int base_size() const { return rows > 0 ? 2 * rows + 2 * spectrum + 3 : 0; }
    int size() const {
        return base_size() + (has_side() ? kSideValues : 0) + (has_bands() ? kBandValues : 0);
    }
    /// The same block without the session-13 values.
    StairsProfileSpec base() const {
        StairsProfileSpec b = *this;
        b.side_out = b.side_in = 0.0;
        b.bands = false;
        return b;
    }
    /// An error text when the spec cannot make a block, else empty.
    std::string check() const;
};
/// The block of `box` (clipped to the frame; grey CV_8UC1 or BGR) as one 1 x spec.size() CV_32F row; a
/// box under 4 x 4 pixels or a flat one gives zeros.
cv::Mat stairs_profile(const cv::Mat& image, const cv::Rect& box, const StairsProfileSpec& spec);
/// Session 13: the side values alone (1 x kSideValues CV_32F; zeros without spec.has_side()). Per end (left,
/// then right mirrored so that x runs inwards), over its strip: per row the column where the squared
/// horizontal gradient summed over 3 x 3 pixels peaks (the end's edge), rows whose peak is under 0.2 x the
/// strongest row's left out, a line fitted to the rest weighted by their peaks, and (1) the line's slope
/// (strip widths per box height), (2) the weighted RMS residual (strip widths), (3) the largest and (4) the
/// summed share of the residual's spectrum in bins 2..12 of 64 (a stepped outline is a sawtooth about the
/// line, a straight slant leaves noise), (5) the share of the edge's total movement made in its largest 10 %
/// of moves (steps jump, a slant moves every row), (6) the horizontal-gradient share of the strip's gradient
/// energy. stairs_profile appends them; training calls this on its widened patch (stairs_side_region).
cv::Mat stairs_side_values(const cv::Mat& image, const cv::Rect& box, const StairsProfileSpec& spec);
/// The part of a frame of `frame` size that stairs_side_values reads for `box` (both strips' bounding box,
/// clipped); the box itself without side values.
cv::Rect stairs_side_region(const cv::Rect& box, cv::Size frame, const StairsProfileSpec& spec);
/// Session 13: the band values alone (1 x kBandValues CV_32F; zeros without spec.has_bands()), over the
/// block's region (the box's central columns, its rows) at native resolution: with b(y) the rows' mean
/// brightness and d(y) = b(y + 1) - b(y - 1), (1) the excess kurtosis of d (sparse sharp edges against
/// smooth grain, clamped to -3..30), (2) the share of sum |d| in its largest 10 % of rows, and over d's
/// peaks (|d| a maximum within +-3 rows and >= 0.3 x the largest): (3) the median of |b(y + 4) - b(y - 4)| /
/// |d(y)| (a step between two flat bands ~1, a thin seam on one shade ~0, a smooth band > 2; clamped to
/// 0..6), (4) the asymmetry of the gaps between consecutive peaks, |mean(even gaps) - mean(odd gaps)| /
/// mean(gap) (tread and riser bands of different heights), (5) the peaks' number / 10.
cv::Mat stairs_band_values(const cv::Mat& image, const cv::Rect& box, const StairsProfileSpec& spec);

/// Session 11: cv::resize(src, dst, dsize, 0, 0, cv::INTER_AREA) bit for bit for a CV_8UC1 src shrunk by
/// non-integer factors (both >= 1), about 3x faster; false (dst untouched) for anything else (another type,
/// an integer factor, upsampling, the same size), which cv::resize then does.
bool resize_area_exact(const cv::Mat& src, cv::Size dsize, cv::Mat& dst);

/// The ROI of a grey (CV_8UC1) or BGR frame as one CV_32F row of spec.size() values; the ROI is clipped
/// to the image and resized with area interpolation to side x side. An empty ROI after clipping, or a flat
/// one, gives an all-zero row.
cv::Mat roi_vector(const cv::Mat& image, const cv::Rect& roi, const RoiVectorSpec& spec);
/// The vector of a patch that is already the spec's region (shape.region_of: no widening or band applied).
cv::Mat region_vector(const cv::Mat& region, const RoiVectorSpec& spec);
/// The same for a patch that is already the ROI (any size; its band is taken, widen does not apply).
cv::Mat patch_vector(const cv::Mat& patch, const RoiVectorSpec& spec);

}  // namespace ers::recognition
