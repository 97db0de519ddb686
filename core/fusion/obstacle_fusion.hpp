#pragma once
// One frame of fusion (paper 2.1, 2.3.4): the recogniser's ROI and class, the telemetry since the last frame
// and the camera model become distance readings (camera ground plane, ultrasonic, infrared) for the Kalman
// filter, then the geometry of the class (stairs, slope, wall), then the decision's command.
//   ObstacleFusion fusion(ObstacleFusionParams{});
//   ObstacleFusionOutput out = fusion.update(input);   // out.verdict, out.command, out.measurements

#include <deque>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "common/camera.hpp"
#include "common/telemetry.hpp"
#include "fusion/camera_distance.hpp"
#include "fusion/decision.hpp"
#include "fusion/distance_filter.hpp"
#include "fusion/mover_on_floor.hpp"
#include "fusion/obstacle_base.hpp"
#include "fusion/slope_geometry.hpp"
#include "fusion/stair_geometry.hpp"
#include "fusion/verdict.hpp"
#include "fusion/wall_geometry.hpp"

namespace ers::fusion {

/// What the ROI handed to fusion outlines.
enum class RoiKind {
    Detector,  // the recogniser's box: a context square around the obstacle (the cascade's window), whose
               // bottom is not the obstacle's base (it may lie 60 px above or below it at 320x240)
    Outline,   // the obstacle's own bounding box (the simulator's truth): its bottom is the base
};

struct ObstacleFusionParams {
    DistanceFilterParams distance;
    GroundPlaneParams ground;
    DecisionParams decision;
    BaseRowParams base;
    BoxBaseParams box_base;             // RoiKind::Detector: the base searched for in and below the box ...
    double box_max_distance_m = 4.0;    // ... no higher than the floor row this far ahead (gyro attitude)
    double box_ultrasonic_max_m = 3.0;  // RoiKind::Detector, walls: an ultrasonic echo up to this far picks
    double box_ultrasonic_tolerance = 0.1;  // the lowest base candidate within this share of it (a wall's
                                            // shadow on the floor ends in a lower step edge); none within:
                                            // the lowest (beyond ~1.9 m the cone meets the floor first, so
                                            // a shorter echo may be the floor's, a longer one is the wall's)
    double box_line_tolerance_px = 8.0;     // RoiKind::Detector: the base line across the box keeps the bands
                                            // whose base lies this near the central one (a face turned by 15
                                            // degrees, 1 m ahead: ~6 px at the box's side bands)
    bool box_out_of_view_by_track = true;   // RoiKind::Detector: the distance track's prediction puts the
                                            // foot below the image: no camera reading from the box (the
                                            // lowest edge in view is then some upper edge of the obstacle)
    /// ... but not against the image for long (slopes): while the track puts the foot below the image, a
    /// base candidate in the box that stays where a floor point would (its distance plus the walk since,
    /// by odometry, within box_floor_point_tolerance of its distance plus 2 cm) over this much walking is
    /// floor beyond the track's foot, where a ramp leaves no floor in view: the track restarts from the
    /// farthest such point. An upper edge at height z closes in h / (h - z) times faster than the walk and
    /// leaves the tolerance; a standing robot (or no cadence yet) tells nothing. Not for stairs: a low
    /// flight's noses (stairs-ahead 1, riser 3.5 cm) stay within it like floor, and a wall's range sensors
    /// carry its track. A track that started on a floor line (slope-ahead 17 without session 20's line
    /// test: a tile joint that then left the image) otherwise held the foot below the image for 168 frames,
    /// down to -0.14 m at a true 1.29 m, while the box showed the ramp's foot (with it: from frame 112 on,
    /// median 81.7 -> 0.8 %, p90 102 -> 86 %). 0: off, the default: with the line test it fires on no open-
    /// loop run of seeds 1-16 and 33-40, but in the closed loop on flights the recogniser calls a slope
    /// (stairs-ahead 6: a right track at 0.66 m restarted at 1.26 m; docs/fusion.md session 21, fus23).
    double box_floor_point_walk_m = 0.0;
    double box_floor_point_tolerance = 0.03;
    int box_floor_point_misses = 5;  // frames in a row without a candidate there end the floor point
    StairGeometryParams stairs;
    SlopeGeometryParams slope;
    WallGeometryParams wall;
    int base_margin_px = 2;       // an ROI this close to the image's bottom has its foot out of view
    int forget_after_frames = 6;  // frames without an obstacle before the distance track is dropped
    double corridor_half_width_m =
        0.2;                   // half the walking corridor (m, the simulator's 0.4 m): movers in it
                               // stop the robot, and the obstacle's distance is its nearest point in it
    int geometry_window = 15;  // geometry is the median of the last this-many frames' estimates
    int stair_fit_every = 6;   // the stair fit (5-10 ms per call at 320x240 since its hidden-riser
                               // hypotheses) runs on every k-th frame of a stairs track; the median
                               // of its estimates holds between (6 and 3 measured alike, docs/fusion.md)
    double box_camera_gate_chi2 = 9.0;  // RoiKind::Detector: a camera reading this far off the track's
    int box_camera_patience = 15;       // prediction is held back from the filter (it does not count towards
                                        // the filter's reset after 4 rejections: the lowest edge in the box
                                        // can be an upper edge for many frames, e.g. a stair nose while the
                                        // foot is just below the image) until this many frames in a row
                                        // disagreed: then the track starts afresh from the camera (0: off)
    bool keep_track_over_class_flips = true;  // the recogniser's class of one obstacle may flip for a few
                                              // frames (stairs <-> slope <-> wall): the distance track and
                                              // the geometry's window go on (a new obstacle restarts the
                                              // track by its gating, or after forget_after_frames); the
                                              // verdict gives only the current class's quantities
    /// The verdict's class is the most frequent of the recogniser's classes over the track's last this-many
    /// frames that saw it (ties in the paper's order: wall, stairs, slope; 1: this frame's class alone). At
    /// 0.3-0.8 m a slope is called wall or none on every other frame, and a wall's ultrasonic reading then
    /// pulled the slope's distance to where the beam meets the ramp.
    int track_class_window = 45;
    /// A track seen on at least `established_frames` frames is not dropped when the recogniser loses it:
    /// it stays in the verdict (Verdict::remembered) at the distance its filter carries on by odometry and
    /// the range sensors, for up to `persist_frames` frames, while the robot walks on towards it (no
    /// manoeuvre in force, heading within `persist_max_turn_deg` of where it was last seen, the predicted
    /// distance positive, an ultrasonic or infrared echo in range). Closer than ~0.8 m a ramp or a flight
    /// fills the view or leaves it at the bottom and the cascade stops firing: without this the robot walked
    /// into a slope it had seen for 200 frames (ers eval mission slope-ahead seed 3). 0: off.
    int established_frames = 30;
    int persist_frames = 90;
    double persist_max_turn_deg = 15.0;
    bool use_range_sensors = true;          // ultrasonic / infrared readings enter the filter
    bool use_camera = true;                 // the ground-plane camera reading enters the filter
    bool fit_slope_over_time = true;        // the slope's angle from a line through the echoes of the last
                                            // seconds (fit_slope()), not the median of one-reading angles
    bool locate_stairs_out_of_view = true;  // stairs whose foot left the image: their upper edges and the
                                            // measured riser / tread give the camera's distance
    double standing_rate_sd_m_s = 0.01;     // the telemetry says the robot stands (walking == false): its
                                            // closing speed is 0 +- this (m/s; 0: not used)
    double stride_m = 0.0;  // the gait's forward distance per step (metres; 0: unknown). With it, the cadence
                            // measured from the telemetry's step counter gives the closing speed while
                            // the robot walks (odometry), so the filter no longer coasts on a speed
                            // guessed from the camera alone once the obstacle's foot leaves the image
    double odometry_rate_sd_m_s = 0.012;  // that closing speed's uncertainty (stride length, sway, m/s)
    double odometry_window_s = 4.0;       // cadence from the step counter's increments over this long
    /// The verdict's distance sd is at least this share of the distance (0: the filter's own sd). The
    /// filter takes each frame's camera reading and odometry as independent, but their errors (the pose's
    /// pitch and height, the base's row, the stride) persist from frame to frame, so its own sd falls to
    /// a few millimetres (the console showed "0.89 +- 0.00 m") while the error is centimetres. Only the
    /// stated sd: the filter, its gates and the estimate are unchanged. 0.01 is from `ers eval fusion
    /// --recognizer`'s sd calibration (docs/fusion.md, session 9).
    double distance_sd_floor_relative = 0.01;
    double attitude_extrapolation_s = 0.1;  // carry the newest attitude sample to the frame's time by its
                                            // gyro rates, over at most this long (0: use it as it is)
    double stair_min_inner_edge = 1.4;      // grey levels per pixel: when the window's stair fits found the
                                            // flight's inner edges weaker than this (median), they are at the
                                            // texture's level and the verdict has no riser / tread / steps
                                            // ("no estimate"; 0: always claimed)
    int stair_anchor_agreement = 0;   // > 0: when this many last stair fits that tried both placements of
                                      // the first riser (foot on the base edge, or hidden) agreed, only
                                      // that one is tried (half the fit's cost) ...
    int stair_anchor_recheck = 3;     // ... except on every this-many-th fit, which tries both and votes.
                                      // Off by default: on 16 seeds tread p90 2.38 against 2.28 cm
    double hidden_vote_share = 0.75;  // ... when more than this share of the window's fits said so (at
                                      // 0.5, seed 21 of stairs-ahead, whose foot shows, flipped on 40 %
                                      // hidden fits: fused distance p90 6.4 -> 18 %)
    bool drop_contradicting_stair_fits = true;  // a fit whose first-riser placement contradicts the
                                                // window's (hidden while most fits saw the foot, or on
                                                // the foot while the base edge is corrected) gives no
                                                // riser / tread that frame
    bool correct_hidden_first_riser = true;     // when the window's stair fits found the first
                                                // riser's foot without an edge (StairEstimate::
                                                // first_riser_hidden), the camera's base edge is taken as the
                                                // first nose, at the riser's height, not on the floor
    /// RoiKind::Detector, stairs: the box's top lies up to ~45 px above the flight's (a context square; the
    /// flight at 2 m is 35-60 px tall), so the fit's profile held the background above the landing. The
    /// stair fit runs again on the box cut at its first fit's top nose less this many of that fit's steps
    /// (in rows: the spacing of its two top noses), when that cuts something off (negative: off). With the
    /// recogniser, stairs-ahead seeds 1-8: tread p90 2.44 -> 1.68 cm, the fit's cost about doubles
    /// (docs/fusion.md, session 16, fus19).
    double box_stair_refit_steps = 1.0;
    /// RoiKind::Detector: the patience (box_camera_patience) holds back camera readings only once the
    /// track took this many (0: from its first, as before). A track that starts on an outlier (the box's
    /// base on a wrong edge) otherwise keeps it for box_camera_patience frames against every right reading:
    /// with session 16's evidence keys a run's first box is held back, so stairs-ahead 8 started on frame
    /// 1's outlier (1.37 m, truth 1.98) and kept it 15 frames. Off: at 3 it costs wall-ahead's distance p90
    /// 1.98 -> 2.12 % on both bundles (seeds 1-8, wall-ahead 1: 1.38 -> 2.42 %; session 17).
    int box_camera_patience_after = 0;
    /// The distance track restarts inside one obstacle's track (patience run out, or the filter's readings
    /// disagreed): the geometry's window (stair fits, the ramp's echoes relative to the foot) was made at
    /// the old distance and is cleared. On since session 17 with the hold below (docs/fusion.md, fus20).
    bool clear_geometry_on_restart = true;
    /// Stairs: the verdict states riser, tread, steps and total rise only once the geometry's window holds
    /// this many stair fits' estimates (0 or 1: from the first). A robot may climb by a stated riser, so
    /// "no estimate" for a few frames beats a wrong one. Off: measured with the evidence bundle only, before
    /// the agreement below (seeds 1-8, box_camera_patience_after 3): at 5 the coverage fell 76 -> 68 % and
    /// the riser's pooled p90 tipped onto stairs-ahead 5's double-riser frames (5.64 cm).
    int stair_min_fits = 0;
    /// The same, only in a window cleared by a restart of the distance track (clear_geometry_on_restart),
    /// until the track is dropped (0: off). The first fits after a restart were made at the restarted
    /// track's first readings (evidence bundle, stairs-ahead 8: tread p90 3.91 cm with the clear alone).
    int stair_min_fits_after_restart = 5;
    /// Stairs: the verdict states riser, tread, steps and total rise only while at least this share of the
    /// window's risers lie within stair_agreement_m of their median (0: off). Two flights fit some images
    /// alike (stairs-ahead 5: riser 5 or 11 cm from fit to fit, on the truth's ROI too) and the median
    /// stated the wrong one on most frames; the robot should not climb by either. At 0.75, seeds 1-8,
    /// shipped bundle: riser p90 0.60 -> 0.22 cm, tread 1.68 -> 1.03 cm, their coverage 76 -> 66 %. Off:
    /// in the closed loop stairs-ahead 5 then never climbs (`ers eval mission --first-seed 5`: 13 / 16
    /// against 14 / 16), where the window had the right riser by the time the robot stood at the foot.
    double stair_agreement_share = 0.0;
    double stair_agreement_m = 0.01;
    /// Stairs: the verdict states the tread only while at least this share of the window's treads lie
    /// within stair_tread_agreement_m of their median (0: off; the riser, steps and rise are still stated).
    /// On stairs-ahead 50 / 54 / 56 the fits' treads scatter over 6-46 cm from fit to fit (texture fits,
    /// a hidden first riser that is not, the horizon) and the window's median states one of them. At 0.5,
    /// stairs-ahead with the recogniser, tread p90: seeds 1-8 1.68 -> 1.67 cm, 9-16 1.38 -> 1.22, 41-48
    /// 8.08 (same), 49-56 5.56 -> 4.33, held-out 57-64 9.26 -> 2.35 cm, coverage 91 -> 86 % there. On since
    /// session 22 (lead): the closed loop `ers eval mission --seeds 4 --frames 600 [--first-seed 5]` is 15 /
    /// 16 and 15 / 16 with it, as without (a climb waits for its tread: decision.cpp's unmeasured rule).
    double stair_tread_agreement_share = 0.5;
    double stair_tread_agreement_m = 0.03;
    /// A stair fit that a flight of half or twice its riser explains about as well (StairEstimate::ambiguous,
    /// stairs.rival_ratio) gives no riser / tread / steps to the verdict's window. stairs-ahead 5 (brick
    /// risers with a mortar line across each): the fit alternated between 5 x 5.2 cm and 4 x 11 cm, whose
    /// noses are the mortar lines, and the window stated 11 cm on 80 % of its frames; on seeds 1-8 every
    /// fit off by over 1 cm had a rival at >= 0.80 of its score, 33 of 722 right ones on seeds 1-16 and
    /// 25-32 too (docs/fusion.md, session 21).
    /// Off: it did not gain on the fresh seeds 41-48 (riser p90 1.02 cm either way, tread 8.08 -> 8.55 cm,
    /// coverage 96 -> 86 %), and in the closed loop stairs-ahead 5 then avoids its flight instead of climbing
    /// it (`ers eval mission --first-seed 5`: 14 / 16 against 15 / 16). While off no rival is searched.
    bool drop_ambiguous_stair_fits = false;
    /// Nor does one whose riser lies within flight_riser_above_min_m of stairs.min_riser_m (stairs-ahead
    /// 30, wood grain: 7-8 "steps" of 2.0 cm stated for a 6 x 5.2 cm flight).
    bool drop_stair_fits_on_bound = false;  // off with the above (measured only together with it)
    /// The first riser's hidden-foot vote (hidden_vote_share) corrects the base edge only once this many
    /// stair fits voted (0 or 1: from the first). One or two fits of a ramp called stairs said "hidden"
    /// and moved its distance by r / h (evidence bundle, slope-ahead 7). At 3, seeds 1-8: evidence bundle
    /// slope distance p90 2.65 -> 2.54 %; but a flight whose foot is hidden waits for its correction
    /// (stairs-ahead 7: 1.34 -> 2.71 %), shipped bundle stairs distance 3.20 -> 3.29 %: off.
    int hidden_vote_min_fits = 0;
    /// A track the recogniser calls a slope is given the stair fit too (every stair_fit_every-th frame while
    /// its foot is in view), and the verdict says stairs while the track's stair fits, whatever its class
    /// when each was made, hold one flight (window_holds_a_flight()): the image classifier cannot tell some
    /// flights from ramps (stairs-ahead 3 and 6, docs/recognition.md "What meets, what misses"), and the
    /// robot was told to climb a slope of 19 / 13 degrees and walked into the first riser. On a ramp the
    /// fits disagree on the step count from fit to fit, or their "steps" run on to the model's last (the
    /// ramp's texture goes on up: 9-10 of max_steps 10), or their riser sits on the grid's lower bound, or
    /// the inner edges are at the texture's level (seeds 1-8: no ramp frame passes, docs/mission.md,
    /// session 18). The stated riser / tread / steps still come from the stairs verdicts' own window. Costs
    /// one stair fit (3-6 ms) every stair_fit_every frames of a slope track. Off: on seeds 1-8 `ers eval
    /// mission` gains 15 -> 16 / 16 and 14 -> 15 / 16 and every fusion figure holds or improves, but on the
    /// held-out seeds 9-16 ramps pass too (slope-ahead 16: 5 steps of 5.5 cm on every fit, stated as stairs
    /// for 71 frames; slope-ahead 9: 2 "steps" of 22 cm, whose hidden-riser correction halved its distance,
    /// p90 1.40 -> 19.7 %). With the limits below, the fresh seeds 17-24 still show two ramps passing
    /// (slope-ahead 20, 22: consistent 6 / 4 steps of 4.1-4.5 cm; docs/mission.md, session 19).
    bool stairs_over_slope = false;
    int flight_min_fits = 5;               // window_holds_a_flight(): at least this many fits, ...
    double flight_steps_share = 0.7;       // ... the most frequent step count on this share of them ...
    int flight_max_steps_below_model = 3;  // ... and at least this many below stairs.max_steps (10), ...
    double flight_riser_share = 0.75;      // ... this share of the risers within stair_agreement_m of their
                                           // median, which lies at least ...
    double flight_riser_above_min_m = 0.005;  // ... this far above stairs.min_riser_m (a fit pinned to
                                              // the grid's bound measured nothing), and the median inner
                                              // edge at least stair_min_inner_edge; ...
    /// ... and no flight of fewer than this many steps (0: any), nor one whose riser exceeds this share of
    /// the camera's height (0: any). fus21's held-out ramps: slope-ahead 9's fits, and stairs-ahead 15's (a
    /// flight read wrong), held 2 "steps" of 22 cm, the ramp's foot and crest (camera 0.44 m high), and the
    /// hidden-first-riser correction then halved the ramp's distance. Used by stairs_over_slope only.
    int flight_min_steps = 3;
    double flight_max_riser_of_height = 0.5;
    /// The mirror of stairs_over_slope: a track the recogniser calls stairs is a slope while its stair fits
    /// show a ramp's signature and its slope fit holds one angle (window_holds_a_ramp()). On a ramp the
    /// stair fit matches the texture rows with a staircase whose noses lie on the surface: its "steps" run
    /// on to the model's last (slope-ahead 8: 9-10 of max_steps 10 on every fit, inner edges at the
    /// texture's level; the stair verdict had no riser to state and the robot stood at 0.59 m for the rest
    /// of the run), or its riser sits on the grid's bound (slope-ahead 7 on the truth's ROI: 2.1 cm, told
    /// to climb stairs). The flights of seeds 1-16 give 3-6 steps a fit and a median riser of 3.0 cm or
    /// more; a real flight of 9 or more visible steps would show the first signature too. The range
    /// sensors' slope fit is no cue alone: on flights it is as steady (stairs-ahead 2: 11.7-12.2 deg).
    /// On since session 19: `ers eval mission` seeds 5-8 14 -> 15 / 16 (slope-ahead 8 climbs), 1-4 and the
    /// fresh seeds 17-20 as before; `ers eval fusion --recognizer` seeds 1-8 slope distance p90 2.40 ->
    /// 2.26 %, angle 1.58 -> 1.52 deg on 47 -> 56 % of the frames, stairs rows identical; on 17-24 it fired
    /// on one ramp only (docs/mission.md, session 19, fus22).
    bool slope_over_stairs = true;
    int ramp_steps_below_model = 1;  // window_holds_a_ramp(): flight_min_fits fits or more, and
                                     // flight_steps_share of them with at least max_steps - this steps
                                     // or their median riser under min_riser_m + flight_riser_above_min_m;
    int ramp_fit_frames = 30;        // the slope fit in the plausible range (SlopeGeometryParams) on
    double ramp_angle_spread_deg = 2.0;  // each of the last this-many frames, within this of each other
};

/// What the track's stair fits say (ObstacleFusion::flight_window()), whatever its class when each was made.
struct FlightWindow {
    int fits = 0;                // fits with a riser in the window
    double riser_m = kNaN;       // their median riser ...
    int riser_agree = 0;         // ... and how many lie within stair_agreement_m of it
    int steps = 0;               // the most frequent step count (the smaller on a tie; 0: none) ...
    int steps_agree = 0;         // ... how many fits found it ...
    int step_fits = 0;           // ... of this many with a step count
    int steps_at_model_end = 0;  // fits with max_steps - ramp_steps_below_model steps or more (a ramp's)
    double inner_edge = kNaN;    // the median inner-edge strength (grey levels per pixel)
};

struct ObstacleFusionInput {
    cv::Mat frame;  // BGR or grey, the frame the ROI belongs to
    double t = 0;   // seconds
    CameraIntrinsics intrinsics;
    CameraMount mount;
    bool detected = false;
    cv::Rect roi;                          // image pixels
    RoiKind roi_kind = RoiKind::Detector;  // what `roi` outlines (the pipeline's: the recogniser's box)
    ObstacleClass cls = ObstacleClass::None;
    std::vector<Telemetry> telemetry;  // samples since the last frame (oldest first)
    const Telemetry* latest_telemetry =
        nullptr;                   // newest sample known (attitude), may be older than this frame
    std::vector<cv::Rect> movers;  // moving objects' boxes (image pixels)
    bool enabled = true;           // false: no fusion, only the decision on the class
    const CameraPose* pose_override = nullptr;  // diagnostics: this camera pose instead of the telemetry's
};

struct ObstacleFusionOutput {
    std::vector<DistanceMeasurement> measurements;  // offered to the filter this frame
    std::vector<MoverOnFloor> movers;               // one per ObstacleFusionInput::movers box, same order
    Verdict verdict;
    Command command;
    FreeSide free_side = FreeSide::Unknown;
    bool mover_in_path = false;
    // Diagnostics (evaluation, replay): this frame's own geometry before the window's median, the camera
    // pose fusion used, and the stair fit's evidence.
    ObstacleGeometry frame_geometry;
    CameraPose pose;
    bool stair_fit = false;          // the stair fit (estimate_stairs) ran on this frame
    int stair_segments = 0;          // near-horizontal segments found in the stairs ROI
    SlopeEstimate slope_fit;         // the track's fit_slope() on this frame (every class)
    double stair_score = 0;          // the stair fit's score over the profile's noise level
    double stair_rival_score = 0;    // its rival flight's (StairEstimate::rival_score)
    bool stair_ambiguous = false;    // the rival explained the edges as well: the fit's riser was not used
    double stair_distance_m = kNaN;  // first riser as the stair fit placed it (metres)
    bool stair_first_riser_hidden = false;  // the stair fit put the base edge on the first nose (this frame)
    double stair_inner_edge = 0;  // the stair fit's inner-edge strength (StairEstimate::inner_edge_grey)
    bool stair_probe = false;     // the stair fit ran on a slope track (stairs_over_slope); its flight
    double probe_riser_m = kNaN;  // (NaN / 0: none), the stair_* fields above are its too
    double probe_tread_m = kNaN;
    int probe_steps = 0;
    bool stairs_over_slope = false;      // the recogniser's track said slope, its stair fits a flight
    bool slope_over_stairs = false;      // the recogniser's track said stairs, its fits a ramp
    FlightWindow flight;                 // the track's stair fits after this frame (flight_window())
    std::vector<double> box_candidates;  // RoiKind::Detector: the box's base candidates (rows, lowest first)
    bool box_reseeded = false;      // RoiKind::Detector: the track restarted from a floor point in the box
    double box_base_row_px = kNaN;  // RoiKind::Detector: the base the box's search picked (NaN: none) ...
    bool box_out_of_view = false;   // ... and the track's prediction put the foot below the image
    double track_row_px = kNaN;     // ... at this row (the track's distance before this frame's update)
};

/// Sets a boolean switch of `p` by its field's name (the ones measured on and off from the command line:
/// "stairs_over_slope", "slope_over_stairs"; "box_floor_point": box_floor_point_walk_m 0.15 m or 0;
/// "box_line_test": box_base.line_gap_px as shipped or 0; "box_shadow_test": box_base.shadow_max_ratio 0.85
/// or 0); false: no such switch.
bool set_fusion_switch(ObstacleFusionParams& p, const std::string& name, bool on);
/// The switch names set_fusion_switch() knows, comma-separated, for help texts and error messages.
const char* fusion_switch_names();
/// Applies "NAME=on,NAME=off,..." (set_fusion_switch); the first name or value it does not know is returned
/// in `bad`, and false.
bool set_fusion_switches(ObstacleFusionParams& p, const std::string& text, std::string* bad = nullptr);

class ObstacleFusion {
  public:
    explicit ObstacleFusion(ObstacleFusionParams params = {});
    ObstacleFusionOutput update(const ObstacleFusionInput& in);
    /// The closing speed odometry gave this frame (m/s, > 0 approaching; NaN: none).
    double odometry_speed_m_s() const { return odometry_speed_; }
    void set_override(const OperatorOverride& o) { decision_.set_override(o); }
    void reset();
    const ObstacleFusionParams& params() const { return params_; }
    /// The track's stair fits, whatever its class when each was made, hold one flight (see
    /// stairs_over_slope): enough fits, agreeing on the step count and the riser, edges above the texture.
    /// `camera_height_m`: the camera's height above the floor (flight_max_riser_of_height; NaN: not checked).
    bool window_holds_a_flight(double camera_height_m = kNaN) const;
    FlightWindow flight_window() const;
    /// The track's stair fits show a ramp's signature (steps to the model's last, or a riser on the grid's
    /// bound) and its slope fit has held one plausible angle (see slope_over_stairs).
    bool window_holds_a_ramp() const;

  private:
    std::vector<MoverOnFloor> movers_on_floor(const ObstacleFusionInput& in, const CameraPose& pose) const;
    /// The stair fit on `roi` at `distance_m`, refitted on the box cut near the flight's top
    /// (box_stair_refit_steps).
    StairEstimate fit_stairs(const ObstacleFusionInput& in, const cv::Rect& roi, const CameraPose& pose,
                             double distance_m, const StairGeometryParams& sp) const;
    void push_flight(const StairEstimate& s);  // a stair fit into window_holds_a_flight()'s window
    static bool latest_walking(const ObstacleFusionInput& in);
    /// box_floor_point_walk_m: follows the box's base candidates as floor points (their distance plus the
    /// walk); the row of the farthest one seen this frame that held over the walk beyond the track's foot
    /// (NaN: none).
    void follow_floor_points(const ObstacleFusionInput& in, const CameraPose& pose, ObstacleClass cls,
                             const std::vector<double>& candidates);
    double floor_beyond_track() const;

    ObstacleFusionParams params_;
    DistanceFilter filter_;
    Decision decision_;
    ObstacleClass track_class_ = ObstacleClass::None;
    double odometry_speed_ = kNaN;
    int frames_without_ = 0;
    int track_seen_frames_ = 0;                // frames on which the recogniser saw the current track
    std::deque<ObstacleClass> track_classes_;  // its classes on the last track_class_window of them
    double last_seen_yaw_ = 0.0;               // the robot's heading when it was last seen (radians)
    double last_seen_t_ = 0.0;                 // ... and the time (seconds)
    ObstacleClass track_majority() const;
    void forget_track();
    int camera_disagreements_ = 0;  // frames in a row whose box camera reading the track held back
    int camera_readings_ = 0;       // camera readings the current track took
    // box_floor_point_walk_m: the walk so far (odometry, metres) and the box's candidates followed as floor
    // points (the sum of their distance plus the walk when seen, sightings, the walk at the first, misses).
    double walked_m_ = 0.0;
    double walked_t_ = kNaN;
    struct FloorPoint {
        double sum_m = 0.0;
        int n = 0;
        double walk_start_m = 0.0;
        int misses = 0;
        bool seen = false;  // this frame
        double row = 0.0;   // the row it was last seen at
    };
    std::vector<FloorPoint> floor_points_;
    bool reseeded_ = false;            // this frame's track restarted from such a floor point
    int stair_frames_ = 0;             // frames of the current stairs track (stair_fit_every)
    int probe_frames_ = 0;             // frames of the current slope track (stairs_over_slope)
    int stair_fits_ = 0;               // stair fits run (stair_anchor_recheck)
    bool geometry_restarted_ = false;  // the window was cleared by a restart inside this track
    int stair_min_fits() const;        // stated riser / tread need this many fits in the window
    std::deque<std::pair<double, std::uint32_t>> step_times_;  // (t, count) where the step counter rose
    std::uint32_t last_step_count_ = 0;
    bool has_step_count_ = false;
    double cadence_hz() const;  // steps per second from step_times_, NaN when unknown
    struct History {
        std::vector<double> riser, tread, width, slope, height, steps;
        std::vector<double> hidden;            // per stair fit: 1 when its first riser's foot was hidden
        std::vector<double> inner_edge;        // per stair fit: its inner edges' strength (grey levels / px)
        std::vector<SlopePoint> slope_points;  // range echoes on the ramp (fit_slope()), oldest first
        // Every stair fit of the track, whatever its class then (window_holds_a_flight()).
        std::vector<double> flight_riser, flight_steps, flight_inner_edge, flight_hidden;
        std::vector<double> ramp_angles;  // the slope fit's angle on the track's last frames (NaN: none)
        // Every stair fit's riser / tread, the ambiguous ones too (drop_ambiguous_stair_fits): where the
        // flight stands (the hidden first riser's correction, locate_stairs) takes them as before.
        std::vector<double> fit_riser, fit_tread;
        void clear() {
            fit_riser.clear(), fit_tread.clear();
            riser.clear(), tread.clear(), width.clear(), slope.clear(), height.clear(), steps.clear();
            hidden.clear(), inner_edge.clear();
            flight_riser.clear(), flight_steps.clear(), flight_inner_edge.clear(), flight_hidden.clear();
            ramp_angles.clear(), slope_points.clear();
        }
    } history_;
};

}  // namespace ers::fusion
