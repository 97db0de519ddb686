#pragma once
// Stair geometry from one frame (paper 2.1: "the distance to the stairs, the height and width of a stair"):
// the step edges inside the ROI (near-horizontal line segments, cv::HoughLinesP on Canny edges) are matched
// to the edges a flight of (riser, tread) steps would show from the camera's pose and the fused distance to
// its first riser; the best (riser, tread) by a grid search plus a Gauss-Newton refinement wins.
//   StairEstimate s = estimate_stairs(grey, roi, K, pose, fused_distance_m, {});

#include <cmath>
#include <opencv2/core.hpp>
#include <vector>

#include "common/camera.hpp"

namespace ers::fusion {

/// Where the stair fit places the first riser: at the base edge's floor point (its foot), below the base
/// edge's ray (the foot has no edge, the base edge was the first nose), or both.
enum class StairAnchors { Both, FootOnly, HiddenFootOnly };

struct StairGeometryParams {
    double min_riser_m = 0.02, max_riser_m = 0.25;  // search range of the riser height (metres)
    double min_tread_m = 0.06, max_tread_m = 0.50;  // search range of the tread depth (metres)
    double grid_step_m = 0.002;                     // grid resolution (metres)
    double coarse_step_m = 0.005;  // the first, coarse grid's riser / tread step (at least grid_step_m); a
                                   // fine grid at grid_step_m / 2 then covers +- one coarse step
    double coarse_far_m = 1.5;     // beyond this distance the riser / tread grid steps grow as d and d^2 (at
                                   // most 2x / 3x: the same steps in pixels; 0: fixed steps)
    int max_steps = 10;            // steps modelled
    double max_line_angle_deg = 12.0;        // segments steeper than this (in the image) are not steps
    double canny_low = 30, canny_high = 90;  // Canny thresholds (grey levels)
    int hough_threshold = 12;                // HoughLinesP accumulator threshold
    double min_segment_fraction = 0.15;      // shortest segment kept, as a share of the ROI width
    double edge_sigma_px = 1.0;              // width of an edge in the row profile (pixels)
    double distance_search_m = 0.02;         // the first riser may sit +- this from the fused distance
    double coarse_distance_step_m = 0.02;    // ... searched in steps of this on the coarse grid (the fine
                                             // search then covers +- 5 mm around the coarse optimum)
    int min_located_edges = 3;               // locate_stairs(): fewest edges in view to trust
    double attitude_sd_rad = 0.006;          // locate_stairs(): the pitch's uncertainty (radians)
    double height_sd_m = 0.009;              // locate_stairs(): the camera height's (gait bob, metres)
    bool use_colour = true;  // on a BGR frame, score the B, G and R profiles each (a riser and a tread that
                             // share their luminance still differ in colour)
    double edge_cap_quantile = 0.8;  // each profile is clipped at this quantile of its |value| (0: not
                                     // clipped), so every step edge counts alike and the flight's strong
                                     // foot and far landing edge cannot outvote its weaker inner edges
    bool hidden_first_riser = true;  // also try flights whose first riser's foot shows no edge (floor and
                                     // riser of one colour): the base edge is then the first nose
    double edge_interaction_sigma_px = 1.0;  // the edge profile's blur (pixels, 1 sd): each edge is looked
                                             // for where its blurred peak lies, pushed away by its
                                             // neighbours of opposite sign (0: at the edge itself)
    double rival_ratio = 0.8;  // a fit whose rival flight of half or twice its riser (any tread, the same
                               // first riser) scores at least this share of its score is ambiguous
                               // (StairEstimate::ambiguous; 0: no rival is searched)
    double rival_span = 0.1;   // ... the rival's riser searched within +- this share of it
    bool free_first_foot_sign = false;  // the first riser's foot (floor against riser) counts with its own
                                        // sign per channel, not as the other feet (tread against riser): a
                                        // floor lighter than the riser under treads darker than it
                                        // (stairs-ahead 54) puts the foot at a nose's sign, and the true
                                        // flight lost it to one with its first nose there (hidden foot).
                                        // Off: held-out 57-64 riser / tread p90 4.09 / 9.26 -> 0.49 / 1.42
                                        // cm, but seeds 1-8 tread 1.68 -> 3.26 cm (fus26)
    StairAnchors anchors = StairAnchors::Both;  // which of the two the fit tries (the caller may try only
                                                // the one its recent fits agreed on: half the cost)
};

struct StairEstimate {
    bool ok = false;
    double riser_m = 0, tread_m = 0;
    int steps = 0;                    // steps whose edges are inside the ROI and the image
    double width_m = 0;               // across the heading, from the ROI's width at the first riser
    double distance_m = 0;            // first riser, as refined by the fit
    bool first_riser_hidden = false;  // the fit placed the first riser's foot below the base edge's ray
                                      // (the base edge given was its first nose)
    double score = 0;                 // share of the predicted edges that found a matching segment
    double inner_edge_grey = 0;       // median |vertical gradient| at the flight's inner edges (all but
                                      // its first foot and last nose), strongest channel, in grey levels
                                      // per pixel (a clipped value counts as its cap)
    bool ambiguous = false;           // a flight of half or twice the riser explains the edges about
                                      // as well (rival_ratio): either may be it, state neither
    double rival_score = 0;           // that rival's score (as score; searched up to the first one
                                      // within rival_ratio)
    double rival_riser_m = 0;         // ... and its riser
    std::vector<cv::Vec4f> segments;  // near-horizontal segments used (x1, y1, x2, y2), image pixels
    std::vector<double> edge_rows;    // predicted edge rows of the fitted flight (image pixels, ROI centre)
};

/// Where a flight of known (riser, tread) stands: its first riser's distance, from the step edges in view.
struct StairLocation {
    bool ok = false;
    double distance_m = 0;  // horizontal distance to the first riser (metres)
    double sd_m = 0;   // one standard deviation (metres): edge width and attitude, through the lowest edge
    double score = 0;  // the fit's score over the profile's noise level
    int edges = 0;     // edges in view that the fit used
};

/// `grey`: CV_8UC1 or BGR frame; `roi`: the recogniser's stairs ROI; `pose`: camera pose in the heading
/// frame (camera_pose()); `distance_m`: fused horizontal distance to the first riser (metres).
StairEstimate estimate_stairs(const cv::Mat& frame, const cv::Rect& roi, const CameraIntrinsics& K,
                              const CameraPose& pose, double distance_m,
                              const StairGeometryParams& params = {});

/// The first riser's distance of a flight whose riser and tread are known (earlier frames' estimates), from
/// the edges in view: nearer than ~0.7 m the flight's foot leaves the image, but its upper noses and riser
/// feet stay in view down to ~0.3 m and fix where it stands. Searches predicted_distance_m +- search_m (keep
/// it under half a tread: one tread further the flight looks much alike). ok == false when no flight fits.
StairLocation locate_stairs(const cv::Mat& frame, const cv::Rect& roi, const CameraIntrinsics& K,
                            const CameraPose& pose, double predicted_distance_m, double search_m,
                            double riser_m, double tread_m, const StairGeometryParams& params = {});

/// Diagnostics (`ers eval fusion --dump`): where a given flight's edges are predicted and where the frame's
/// (unclipped) profile peaks near them.
struct StairEdgeCheck {
    bool nose = false;      // a nose (else a riser's foot)
    double row = 0;         // predicted row (image pixels, on the ROI's central column)
    double peak_row = NAN;  // the strongest channel's |profile| maximum within +-3 px (sub-pixel)
    double strength = 0;    // |gradient| there, grey levels per pixel
};
std::vector<StairEdgeCheck> check_stair_edges(const cv::Mat& frame, const cv::Rect& roi,
                                              const CameraIntrinsics& K, const CameraPose& pose,
                                              double distance_m, double riser_m, double tread_m,
                                              const StairGeometryParams& params = {});
/// The stair fit's score (over the profile's noise level, as StairEstimate::score) of one given flight;
/// `steps` gets its visible steps. NaN when the frame gives no evidence.
double stair_flight_score(const cv::Mat& frame, const cv::Rect& roi, const CameraIntrinsics& K,
                          const CameraPose& pose, double distance_m, double riser_m, double tread_m,
                          const StairGeometryParams& params = {}, int* steps = nullptr);
/// The clipped, scaled edge profiles the fit scores (one per channel), sampled from row y0 every `step`.
struct StairProfiles {
    double y0 = 0, step = 0.25;
    std::vector<std::vector<double>> values;
};
StairProfiles stair_profiles(const cv::Mat& frame, const cv::Rect& roi, const CameraIntrinsics& K,
                             const CameraPose& pose, const StairGeometryParams& params = {});

}  // namespace ers::fusion
