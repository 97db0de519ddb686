#pragma once
// The moving-object tracker's common interface: one grey or BGR frame in, the flow field and the moving
// objects found in it out. Two methods stand behind it: the paper's modified optical flow (section 2.2:
// K-means on the polar flow vectors, larger spread = object) and an ego-motion tracker beyond the paper
// (background motion by a rotation model or a RANSAC homography, residual movers grouped and followed by a
// Kalman filter).
//   auto tracker = make_tracker(Method::EgoMotion, TrackerParams{});
//   while (source.read(frame)) for (auto& o : tracker->process(frame).objects) draw(o.centre);
//
// Thread-safety: a Tracker keeps the previous frame and its tracks; one instance must be driven by one
// thread at a time. Distinct instances share nothing and may run in parallel.

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "common/result.hpp"
#include "common/telemetry.hpp"

namespace ers::tracking {

enum class Method {
    Paper,      // section 2.2: polar K-means, larger standard deviation = object, merge rule
    EgoMotion,  // beyond the paper: background homography, residual grouping, Kalman + assignment
};

const char* to_string(Method method);  // "paper", "egomotion"
/// "paper" or "egomotion" (also "ego-motion"); anything else is an Error naming the text.
Result<Method> method_from_string(const std::string& text);

/// Every knob of both methods, with the paper's values where it gives them. Pixels are pixels of the frame
/// given to process(); angles in radians; "per frame" means between two consecutive process() calls.
struct TrackerParams {
    // --- Features and flow (both methods) ---
    int features = 300;            // Shi-Tomasi corners to track (paper Table 1: 200 / 300 / 400)
    double quality_level = 0.01;   // goodFeaturesToTrack quality, relative to the strongest corner
    double min_distance_px = 5.0;  // minimum spacing between corners
    int block_size = 3;            // corner detector's window (pixels)
    int lk_window_px = 15;         // Lucas-Kanade window side
    int lk_levels = 3;             // pyramid levels above the base image
    double fb_max_error_px = 1.0;  // forward-backward check: drop a track whose round trip misses by more
    int fb_levels = 3;             // pyramid levels of the backward pass, started at the corner's origin
                                   // (0 is 20 % faster, measured a few points less accurate)
    double fb_skip_px = 0;         // egomotion: no backward pass for a corner whose flow lands within this
                                   // of where the last frame's background model puts it (0 = check all)
    double fb_residual_px = 0;     // egomotion: the backward pass only for the tracks whose forward flow
                                   // misses this frame's background model (fitted to the unchecked
                                   // tracks) by more than this (0 = check all)
    int lk_iterations = 20;        // LK iterations per level at most
    bool predict_flow = true;      // reuse mode (egomotion): start LK at the corner's last displacement
                                   // (session 5 default, with egomotion_lk_levels; was false)
    bool predict_fresh_from_background = false;  // egomotion, predict_flow: a corner detected in the last
                                                 // frame starts where the last background model puts it
    double lk_min_eigen = 1e-3;  // LK drops a point whose gradient matrix's smaller eigenvalue (per pixel
                                 // of the window, OpenCV's minEigThreshold) is below this: flat floor
    bool gain_compensation =
        true;  // scale each frame's grey levels to the previous frame's mean first, so
               // an exposure change is not read as motion (LK assumes constant brightness)
    // --- Paper method (section 2.2.3) ---
    int clusters = 2;              // K-means k (paper: 2; more clusters can hold more objects)
    double angle_weight = 1.0;     // weight of the direction term of the (r, theta) distance, which is the
                                   // arc length at the pair's mean speed (flow_clusterer.hpp); 1 = arc
    double merge_distance = 1.0;   // cluster centres closer than this in that (r, theta) metric are one
                                   // motion: no moving object (paper step 7's threshold)
    int min_cluster_features = 3;  // a cluster with fewer vectors cannot be an object
    int kmeans_iterations = 20;    // Lloyd iterations (deterministic farthest-point seeding)
    // --- Ego-motion method ---
    // Background model: 4 rotation + floor (session 4 default: model 3 plus the camera's translation,
    // which moves the floor below the horizon by a plane's parallax; depth from camera_height_m and
    // camera_pitch_deg), 3 rotation (the head's 3 rotation angles + an expansion, focal length from the
    // field of view; well conditioned with the few, nearly collinear background corners of the simulated
    // scenes, where the 8-parameter homography also fits part of a mover), 0 homography, 1 affine,
    // 2 similarity (egomotion_tracker.hpp). Measured: rotation 84.95 % / 55.9 % on session 3's walking
    // quick run, homography with the same thresholds 69.7 % / 41.3 %; session 4 figures in docs/tracking.md.
    int background_model = 4;
    double camera_hfov_deg = 56.0;   // horizontal field of view (the rotation model's focal length)
    double camera_height_m = 0.45;   // camera above the floor, and its downward pitch (degrees): where the
    double camera_pitch_deg = 12.0;  // floor is, for background_model 4 (ers::CameraMount's defaults)
    double camera_max_translation_m = 0.01;  // background_model 4: the camera's largest move per frame (m;
                                             // the simulated gait's is ~0.006 at 30 fps)
    // Homography solver: 0 RANSAC, 1 RHO, 2 LMedS, 3 USAC_FAST, 4 guided (median-flow / last-model guesses
    // and least-squares refits, egomotion_tracker.hpp). RHO drifts the synthetic swaying test's object
    // by 9-35 px, so RANSAC stays the homography's default.
    int background_solver = 0;
    bool background_refit = false;     // least-squares refit of the homography on its inliers (measured:
                                       // 3.5 points less accurate with RANSAC on the quick run)
    double ransac_threshold_px = 0.7;  // background model inlier threshold (reprojection error)
    double residual_min_px = 0.5;  // a track whose motion differs from the background's by more is a mover
    double residual_noise_factor = 2.0;      // ... and more than this times the frame's median residual
    int residual_structure_radius = 7;       // residual measured across the local edge only (aperture
                                             // problem, egomotion_tracker.hpp visible_residual); 0 = plain
    double mover_min_isotropy = 0.1;         // corners more edge-like than this (lambda_min / lambda_max of
                                             // that window) are never movers
    int egomotion_lk_levels = 1;             // lk_levels of this method's KLT (-1 = lk_levels): with
                                             // predict_flow a re-used corner starts at its last
                                             // displacement, so 2 levels suffice (session 5; was 3)
    double egomotion_min_eigen = 3e-3;       // lk_min_eigen of this method's KLT: flatter corners are dropped
                                             // (measured: fewer false movers, no empty-frame false alarm)
    bool background_excludes_movers = true;  // fit the background without last frame's mover corners
    int mover_memory_frames = 1;             // ... without the corners that were movers in the last this
                                             // many frames (1: the last frame only)
    int mover_streak = 1;                // a corner must be a mover this many frames in a row (reuse mode)
    double group_radius_px = 40.0;       // movers closer than this join one object (single linkage)
    int min_object_features = 4;         // smaller groups are dropped as noise
    double group_min_mover_share = 0.0;  // ... and groups that hold less than this share of the corners
                                         // inside their box (scattered LK slips on a repetitive texture)
    double shadow_max_achromatic = 0.7;  // a group whose changed pixels kept their colour in a larger share
                                         // is a moving shadow, not reported (BGR input only; 1 = off)
    int max_missed_frames = 8;           // a Kalman track survives this many frames without a detection
    int confirm_frames = 2;              // detections needed before an object is reported
    double gate_px = 40.0;               // assignment gate: max distance between prediction and detection
    bool report_filtered_centre = true;  // report the Kalman position (true) or this frame's centroid
    double process_noise = 4.0;          // Kalman acceleration noise (px/frame^2)^2
    double measurement_noise = 4.0;      // Kalman centre measurement noise (px^2)
    double velocity_noise = 0.25;  // Kalman velocity measurement noise ((px/frame)^2): the median flow of
                                   // an object's features is measured too (0 = centre only)
    bool reuse_features = true;    // keep tracks across frames and top them up, instead of re-detecting
    double top_up_fraction = 0.8;  // re-detect in thin areas when fewer than this share of `features`
    int top_up_interval = 5;       // ... and at least every this many frames (new objects need corners;
                                   // session 5 default with top_up_cell_px; was 3)
    int top_up_cell_px = 80;       // > 0: between the every-top_up_interval full top-ups, a thin frame tops
                                   // up only in the cells of this size that lost a corner and in the last
                                   // frame's object boxes (egomotion), not the whole frame (0 = whole
                                   // frame; session 5 default 80, was 0)
    int top_up_cell_min_lost = 1;  // ... cells that lost at least this many corners
    int top_up_detector = 1;       // reuse mode's masked detections: 1 good_features_fast (its
                                   // Shi-Tomasi score in integers, equal to goodFeaturesToTrack's up to
                                   // float rounding, ~2x faster; session 6 default), 0 goodFeaturesToTrack
    double top_up_loss_fraction = 0;  // between those, top up only when more than this share of the
                                      // corners of the last top-up is lost (0 = every thin frame)
    bool top_up_masked = true;        // top up by a detection masked around the kept corners (its quality
                                      // floor is relative to the strongest corner left unmasked, so it adds
                                      // weak corners); false: the full frame's detection, minus those near
                                      // kept corners
    int dense_region_features = 0;    // unmasked top-up: up to this many more corners in each box of the
                                      // last frame's objects (grown by dense_region_margin_px), at the box's
                                      // own quality floor, so movers keep enough tracks
    double dense_region_margin_px = 10.0;
    // --- Session 4 (egomotion; docs/tracking.md) ---
    double background_history_weight = 0.0;  // RANSAC inlier weight of a corner: 1 + this x the frames
                                             // (up to background_history_cap) it has been a background
                                             // inlier, so the long-seen background outvotes a large
                                             // mover's fresh corners (0 = every corner counts 1)
    int background_history_cap = 10;
    int residual_window = 8;              // also sum each corner's residual vectors over the last this many
                                          // frames (0 = off): a slow mover's residuals add up, noise does not
    double residual_window_min_px = 1.5;  // ... and call it a mover when that sum's visible part exceeds
                                          // this (and residual_noise_factor x the frame's median sum)
    int report_coasting_frames = 3;       // also report a confirmed object this many frames after its last
                                          // detection, at the Kalman prediction (0 = detected objects only)
    int coast_min_hits = 5;               // ... when it was detected in at least this many frames, and its
                                          // predicted box is still inside the frame
    // Session 10 (ids of one object; docs/tracking.md): a person's group often re-forms (the legs' group
    // lost, the body's found) as a new track while the old one coasts beside it, and the id changes.
    bool id_handover = true;  // a track confirmed while a confirmed one coasts where it is (the new box
                              // holds the old prediction) takes the old id, and the old track ends
    bool coast_hidden_by_detected = false;  // a coasting object is not reported when its predicted centre is
                                            // inside an object detected in this frame (one thing, two ids;
                                            // off: it also hides a person coasting behind another, and
                                            // trades recall for accuracy, docs/tracking.md session 10)
    bool hold_parts = true;  // a new track inside the recent extent of an object detected in this frame (the
                             // union of its boxes, each side shrinking 10 % a frame towards the newest)
                             // is not confirmed while it stays there: the object's other part (the feet
                             // below a pole that hides the body), not a second object
    double part_extent_shrink = 0.1;       // ... the share of the way each side moves back per frame
    double part_max_box_share = 0.5;       // ... while the object's box in this frame covers less than this
                                           // share of its extent (it lost parts: a whole one holds nothing)
    double background_max_change_px = -1;  // rotation model: prefer the best sample whose flow differs
                                           // from the last frame's model by at most this anywhere on the
                                           // image (the head turns smoothly; a big near mover's corners
                                           // outnumber the background's), unless it keeps less than
                                           // background_prior_min_share of the best support (-1 = off)
    double background_prior_min_share = 0.2;
    double background_excludes_boxes_px = -1;  // fit the background also without the corners inside the
                                               // last frame's object boxes grown by this margin (-1 = off):
                                               // a mover's freshly detected corners have no mover history
    // --- Session 6 (egomotion accuracy; docs/tracking.md "Session 6: accuracy") ---
    double shadow_rescue_max_achromatic = 0.3;  // a group the shadow test drops is kept as its corners
                                                // whose own 7x7 window's share is at most this (their
                                                // colour changed: a person grouped with their shadow at
                                                // the feet; textured clothes moving over themselves keep
                                                // their colour too, so the group's share can be a
                                                // shadow's; session 6 default; -1 = off, as before)
    bool kalman_ego_compensation = false;       // move each object track by the background's motion
                                                // before its prediction, and measure its velocity as
                                                // the median residual flow (the object's own motion)
    double group_split_min_px = 0;              // > 0: a group is split in two (2-means on the residual
    double group_split_min_share = 0.25;        // vectors) when the parts' mean motions differ by more than
                                                // this (px) and half the larger, and each part holds this
                                                // share of the group (and min_object_features); 0 = off
    int background_cell_px = 0;                 // > 0 (floor model): a RANSAC sample's support is the
                                                // number of grid cells of this size holding an inlier (then
                                                // the count): the background spreads over the view, a near
                                                // person with more corners covers a few cells (0 = count)
    int background_cell_cap = 1;                // ... counting at most this many inliers per cell
    int background_veteran_frames = 5;          // > 0 (floor model): when the fit explains fewer than
                                                // half the corners that were background inliers in this
                                                // many frames since they were last movers (at least 8 of
                                                // them), their own fit is used if it explains 70 % of
                                                // them: a near person's fresh corners outnumbered the
                                                // floor's (session 6 default; 0 = off, as before)
    // --- Session 7 (egomotion accuracy: objects carried by their corners; docs/tracking.md) ---
    int carry_members = 1;  // > 0 (session 7 default): an object keeps the ids of the corners that made it
                            // (members); a group holding carry_overlap of its corners from one
                            // object's members is that object's (groups of one object are
                            // merged), and an object missed this frame is reported where its
                            // moving members are (median, their box) instead of at the
                            // Kalman prediction; 0 = off (as before)
    int carry_min_members = 3;             // ... when at least this many of its members are alive and moving
    double carry_overlap = 0.3;            // ... share of a group's corners that must be one object's members
    double carry_merge_gap_px = -1;        // >= 0: groups of one object merge (and its moving members join
                                           // a group) only within this gap of the best group's box
    bool carry_accumulate = true;          // a detected object keeps its earlier members (false: its
                                           // members are its latest group's corners)
    bool carry_augment = true;             // an object's moving members join its group
    double carry_merge_coherence_px = 0;   // > 0: a fragment merges only when its median residual is
                                           // within max(this, half the larger) of the group's
    double carry_member_coherence_px = 0;  // > 0: an earlier member stays only while its residual is
                                           // within max(this, half its size) of the median residual of
                                           // the object's corners in this frame
    double carry_restart_px = 0;           // > 0: a track whose corners' detection lies farther than this
                                           // from its prediction restarts its filter there
    int carry_fragments = 0;               // the other groups of one object: 0 merged, 1 dropped
    double carry_moving_factor = 0.5;      // a member moves when its residual exceeds this times the frame's
                                           // mover threshold (or its window sum this times the window's)
    double carry_window_factor = 0;        // > 0: the window's test at this factor instead
    int carry_moving_rule = 0;             // 1: a member moves now only above the full mover threshold (the
                                           // window's test stays at carry_moving_factor)
    int carry_prune_frames = 3;     // a member that did not move in this many frames in a row is dropped
    double carry_max_spread = 3.0;  // ... and one farther from the members' median than this times
                                    // their median distance (at least carry_min_spread_px)
    double carry_min_spread_px = 20.0;
    int carry_report_frames = 8;  // a carried object is reported this many frames after its last
                                  // detection at most
    int carry_min_hits = 5;       // ... and when it was detected in at least this many frames
    bool carry_quiet = false;     // an object whose alive members (>= carry_min_members) mostly do
                                  // not move is not reported while coasting (it stopped, or was LK's
                                  // slips on still structure)
    bool carry_still = false;     // an object whose alive members mostly do not move is reported
                                  // while coasting (report_coasting_frames, coast_min_hits) where its
                                  // members are (median, box), not at the Kalman prediction
    bool detection_median_centre = false;  // a group's centre is its corners' median, not their centroid
    // --- Session 8 (egomotion accuracy: grouping on each corner's motion history; docs/tracking.md) ---
    double group_coherence_px = 0;  // > 0: two movers within group_radius_px link only when their mean
                                    // residual velocities over the window (residual_window; px/frame)
                                    // differ by at most max(this, group_coherence_share x the larger):
                                    // a person and the floor / static corners beside them, or two
                                    // people side by side, are then separate groups (0 = off)
    double group_coherence_share = 0.5;
    bool group_split_history = false;      // group_split_min_px splits on those mean velocities, not on this
                                           // frame's residual vectors
    double group_split_relative = 0.5;     // ... and by more than this times the larger mean motion
    double group_split_min_angle_deg = 0;  // > 0: ... and only when their mean motions' directions differ
                                           // by at least this (degrees)
    bool group_split_same_top_up = true;   // the next frame's top-up regions stay the unsplit groups'
                                           // boxes (a split changes the objects, not the corners)
    bool group_split_keep_apart = false;   // carry_members: the parts of a split group are not merged
                                           // again for holding one object's members
    double group_min_straightness = 0.3;   // > 0 (session 8 default): a group is dropped when the median
                                           // over its corners (those with group_straightness_frames of
                                           // history) of |window sum| / the window's path length (sum of
                                           // the residuals' lengths) is below this: its corners went back
                                           // and forth (LK's slips and jitter on still structure), not
                                           // one way (0 = off, as before)
    int group_straightness_frames = 3;     // ... corners with at least this many frames of history count
                                           // (a group with fewer than min_object_features such is kept)
    double mover_min_straightness = 0;     // > 0: a corner is no mover when that ratio of its own is below
                                           // this (0 = off)
    double group_split_drop_slow = 0;      // > 0: of a split group's two parts, the one whose mean motion is
                                           // below this times the other's is dropped (not a group)
    double local_noise_radius_px = 0;      // > 0: corners farther than this from every mover found with the
                                           // frame's thresholds get thresholds from the median residual (and
                                           // window sum) of those far corners alone, when lower (0 = off)
    int local_noise_min_corners = 12;      // ... when at least this many corners are that far
    int local_noise_streak = 1;      // ... and a corner over those lower thresholds only is a mover after
                                     // this many frames in a row over them (LK's noise on still
                                     // structure does not last; a slow mover's motion does)
    int group_coherence_frames = 0;  // > 0: the mean velocity over at most this many of the window's
                                     // latest frames (0 = the whole window)
    // --- Session 9 (egomotion accuracy: the background's yaw is bounded; docs/tracking.md) ---
    double background_max_yaw_px = 0;  // > 0 (floor model): RANSAC samples whose yaw (the horizontal
                                       // rotation flow at the image centre, px per frame) differs by more
                                       // than this from the running mean of the fitted yaw are skipped:
                                       // the walking head's yaw sways by ~1.3 px per frame, a crowd's or a
                                       // cart's corners moving one way look like a yaw of 3-6 px (0 = off)
    // Rotation prior (Tracker::set_rotation_prior, e.g. the gyro's: gyro_rotation), floor model only:
    // the fitted yaw and roll (gyro_weight) and pitch (gyro_pitch_weight) are pulled to the prior's with
    // this many vectors' worth of weight (0: that axis free; both 0: prior ignored), and RANSAC draws
    // gyro_sample vectors per sample instead of 4 (FloorGeometry). The pitch is free by default: the
    // simulated gait's heel strikes jump the pitch within a frame, which a 20 Hz gyro sample misses or
    // holds for 50 ms (docs/tracking.md, "Session 9: a gyro prior").
    double gyro_weight = 1000;
    double gyro_pitch_weight = 0;
    // Frames with the prior use these instead of residual_max_px, residual_window_max_px and (when > 0)
    // group_coherence_px: with the background from the gyro, where every corner moves the frame's median
    // residual is the movers' (session 9's oracle runs); frames without it are unchanged.
    double gyro_residual_max_px = 1.2;  // session 10 (1.0 in session 9): seeds 1 / 21 / 61 +1.5 / 0 / +1.0
    double gyro_residual_window_max_px = 3.0;
    double gyro_group_coherence_px = 1.0;
    bool gyro_median_centre = true;   // frames with the prior: detection_median_centre (session 10: +1.7 to
                                      // +3.4 points on seeds 1 / 21 / 61 with it, -1 to -1.8 without it)
    double gyro_pitch_min_share = 0;  // > 0 with gyro_pitch_weight: a second fit with the pitch free wins
                                      // when the gyro-pitch fit explains fewer than this share of its vectors
    int gyro_sample = 2;
    double gyro_refit = 0;       // the least-squares refits on the inliers use gyro_refit x those weights (0:
                                 // the prior picks the inliers, they alone fit the model: the 20 Hz gyro's
                                 // rates lag the sway by 0.2-1 px per frame)
    double residual_max_px = 0;  // > 0: residual_noise_factor's threshold is at most this (px),
    double residual_window_max_px = 0;    // and the window's at most this (session 9, with the gyro prior)
    double gyro_sigma_weight = 1000;      // with the prior: the expansion pulled to 0 with this weight (same
                                          // units; else a near mover's sideways motion reads as a zoom)
    double background_max_lateral_m = 0;  // > 0 (floor model): samples moving the camera sideways faster
                                          // than this (m per frame; the simulated gait's sway peaks at
                                          // ~0.003) are refused, so the floor's parallax cannot take up
                                          // what the yaw bound refuses (0 = off)
    bool background_yaw_sequential = false;  // background_max_yaw_px: instead of skipping the samples
                                             // outside the bound, fit unbounded first and, when that
                                             // model is outside it, fit the vectors it leaves (within
                                             // the bound; kept with background_yaw_min_share of all)
    double background_yaw_min_share = 0.1;
    int background_yaw_mean_frames = 30;  // ... that mean's time constant in frames (0: the bound is
                                          // about a yaw of 0)
    double group_split_x_aspect = 0;      // > 0 (carry_members): a group whose corners form two modes along x
                                          // (best 2-means cut of their x) whose means lie farther apart than
                                          // this times the group's height is two objects (0 = off)
    double group_split_x_share = 0.2;     // ... each part holding at least this share of the corners (and
                                          // min_object_features)
    double group_split_x_min_height = 0;  // ... and each part's corners spanning at least this share of
                                          // the group's height
    // Session 10. The shadow test (shadow_max_achromatic) compares each pixel with the previous frame
    // where the background model puts it back: with the floor's parallax (floor model), not only the
    // rotation's homography (a walking camera's floor moves by a few px more than the rotation).
    bool shadow_floor_warp = false;
    // > 0: the shadow test also asks the changed pixels' brightness gains to agree within this (log
    // units; achromatic_change): a shadow scales the floor by one factor, a grey object over a grey floor
    // does not (0 = off: colour only).
    double shadow_gain_tolerance = 0;
    // > 0: a group the shadow test would drop is kept when its windows' 90th-percentile brightness exceeds
    // this times its surroundings' (a ring around its box): a shadow only darkens (0 = off).
    double shadow_max_brightness = 0;
    double gyro_shadow_max_brightness = 1.25;  // frames with the prior: the same (session 10: seeds 1 / 21
                                               // / 61 +0.3 / +3.2 / -0.6 points, recall +0.7 / +7.7 / +2.0;
                                               // image-only it lost 0 / 0.8 / 0.6)
    double shadow_brightness_min_px = 2;       // ... and only when its corners' median residual exceeds
                                               // this (a static box's parallax is slower)
    // Frames with the prior, > 0 (session 10b, issue 3's "towards"): an approaching object expands about
    // a point inside itself, so its residuals are small near that point and grow outward (a residual
    // threshold misses it). Over the corners that are not movers, each one's neighbourhood within this
    // radius (px) gets a least-squares divergence fit r_j = s (p_j - c) to the corners' mean residuals
    // over the last expansion_frames frames; neighbourhoods whose s exceeds the frame's median local s by
    // expansion_min_scale, whose rim moves by expansion_min_px (s x rms spread), which the fit explains
    // (expansion_min_fit of the residuals' variance) and whose centre c lies within expansion_centre x
    // the rms spread of their mean position are joined into groups, refitted, and reported (0 = off).
    double expansion_radius_px = 0;  // 30: seeds 1 / 21 / 61 +0.2 / +1.4 / 0, held out 41 / 81 0 / -2.6
    int expansion_frames = 8;
    double expansion_min_scale = 0.004;  // per frame
    double expansion_max_scale = 0;      // > 0: and at most this (near static structure expands faster)
    double expansion_min_px = 0.08;      // px per frame
    double expansion_min_fit = 0.35;
    double expansion_centre = 1.0;
    int expansion_min_corners = 10;  // per neighbourhood and group
    double expansion_inlier_px = 0;  // > 0: a group keeps the corners within this (+ half the predicted
                                     // motion) of its fit, refitted
    bool expansion_seeds_only =
        false;  // groups of the passing neighbourhoods' own corners, not all they hold
    bool expansion_skip_detected = false;  // no expanding group overlapping a detection's box
    double expansion_min_depth_m = 4;      // > 0 (floor model): only corners where the floor is farther than
                                       // this (or above the horizon): the fitted floor's error expands too
    double shadow_brightness_max_depth_m = 4;  // ... and the floor at its median row is nearer than this
                                               // (not a wall's edge against the sky at the horizon)
    // > 0 (floor model): a corner's mover thresholds are at least the floor's image motion there for a
    // camera translation of this many metres per frame (f / depth x this; the fitted translation's
    // error shows most near the feet; 0 = off).
    double residual_parallax_m = 0;
    double gyro_residual_parallax_m = 0.004;  // frames with the prior: the same (session 10: seeds 1 / 21 /
                                              // 61 +1.0 / +1.3 / +0.1 points; image-only it lost 0.7 / 4.5)
    // A group's centre is its medoid: the corner with the least summed distance to the others (a corner
    // of the group, so on the mover that holds most of them; a centroid or a coordinate-wise median of a
    // group spanning two movers, or a mover and its shadow, falls between them). Overrides
    // detection_median_centre.
    bool detection_medoid_centre = false;
    // Session 11, frames with the prior, change_cell_px > 0: a motion-compensated change map. The previous
    // grey frame, downsampled by this factor (cells of change_cell_px^2 pixels, INTER_AREA), is warped onto
    // this one's by the background model (rotation and the floor's parallax: predict_inverse) and compared
    // cell by cell with a zero-mean normalised correlation over (2 change_radius + 1)^2 cells (change_map):
    // a shadow scales the floor (a gain change: correlation ~1), a mover replaces the texture. A cell is
    // changed when 1 - correlation exceeds change_min and either side's local std exceeds change_min_std
    // (grey levels; flat on both sides: no evidence, unchanged). 0 = off.
    int change_cell_px = 4;  // session 11 default (with change_split): see change_split
    int change_gap = 1;      // 2: against the frame before the last (two models chained; slow movers)
    int change_radius = 1;
    double change_min = 0.3;
    double change_min_std = 2.0;
    int change_dilate = 1;           // a corner is on change when a changed cell lies within this many cells
    bool change_full_frame = false;  // the map over the whole view in every frame (diagnostics: --diag's chg)
    // > 0: a group (a detection) with fewer than this share of its corners on change is dropped (floor
    // corners moved by the fitted translation's error, a static box's parallax, walls).
    double change_min_share = 0;
    // With the change map: a group (after carry_members' merge) whose corners lie on two or more
    // connected components of the change mask (> change_min, dilated by change_dilate cells), each
    // holding change_split_min_share of its corners, is split into them (a ball beside a cart).
    bool change_split = true;    // session 11: seeds 1 / 21 / 61 -0.3 / +0.4 / +0.2 points, recall +0.1 /
                                 // +0.3 / +2.6; held out 41 / 81 +2.6 / +2.1, recall +5.9 / +6.4
    bool change_centre = false;  // instead: the group stays whole, its centre is its largest part's median
    double change_split_min_share = 0.15;
    bool change_split_side_by_side = true;  // ... only parts whose x ranges do not overlap
    double change_split_min_aspect =
        1.0;  // > 0: ... and parts (but the largest) at least this tall per width
    // Session 19, frames with the prior and the change map, > 0: change blobs as detections. A frame that
    // reports no object within this many frames of one that reported any makes the change map over the
    // whole view at change_blob_cell_px (the change map's inputs averaged down by a whole factor; session
    // 11's warp and correlation), cuts it at change_blob_min into connected blobs of at least
    // change_blob_min_cells cells and reports the one holding the most residual movers (at least
    // change_blob_min_movers; then the largest) among those within change_blob_near_px of a box that
    // frame reported (a coasting object's predicted box too with change_blob_coasting), at its movers'
    // median, with that object's id: a track that the shadow or size tests ended while its mover still
    // changes the image (an approaching person, a person entering at the view's edge). A blob anywhere
    // else is no evidence: a walking camera's map lights up the horizon, near pillars, walls and shadow
    // edges in every frame, empty ones too (session 19: no rule over a blob's run of frames, movers, size
    // or strength kept the empty frames). Session 19 at 2: seeds 1 / 21 / 61 +0.6 / +0.4 / +0.1 points,
    // recall +0.6 / +0.4 / +0.1; held out 41 / 81 / 101 -0.7 / -0.1 / +0.1 (false tracks continued into
    // empty frames), so off. Session 20 (lead), at 2 with change_blob_min_age 3 on the merged tracker,
    // walking 300: seeds 1 / 21 / 61 +0.55 / +0.44 / +0.11, and on ten seeds used only for judging (41 to
    // 241) +1.67 points summed: five gain (+0.23 .. +0.77), three are unchanged, 41 and 181 lose 0.33 / 0.22
    // (empty frames: a blob carries an object that has just left); recall up or equal on every seed. On.
    // 0 = off.
    int change_blob_frames = 2;
    int change_blob_cell_px = 4;
    double change_blob_min = 0.3;
    int change_blob_min_cells = 4;
    int change_blob_min_movers = 1;
    double change_blob_near_px = 0;
    bool change_blob_coasting = true;  // ... a coasting object's (predicted) box counts too
    // ... and only an object reported for at least this many frames before (TrackedObject::age; held out
    // 41 / 81, session 19: 5 of the 8 empty frames lost continued an object in its first frame; the tuning
    // seeds' gains all continue objects of age 4+). Judged with change_blob_frames, session 20.
    int change_blob_min_age = 3;
    // Session 20 (trk26), frames with the prior, > 0: an object whose group shrank to under
    // remnant_max_share of the most corners it had in the last this many frames (and to
    // remnant_max_features or fewer), low in the box it had then (its box's centre in that box's lowest
    // remnant_low_share of rows, or below) and within its columns, is not reported while its groups stay
    // that small (its coasting frames too) and another object with as many corners is reported apart from
    // it (still_small_apart_px; remnant_alone: also without one): a person gone behind an occluder whose
    // track kept the shadow or the feet they left on the floor (seed 1 `occluded` 78-82). Report-only: the
    // track is not changed. Session 20 default 5: seeds 1 / 21 / 61 +0.55 / +0.11 / +0.11 points, recall
    // unchanged; fresh seeds 181 / 201 unchanged (docs/tracking.md).
    int remnant_window_frames = 5;
    double remnant_max_share = 0.25;
    int remnant_max_features = 12;
    double remnant_low_share = 0.2;
    bool remnant_alone = false;  // ... also when no larger object is reported apart from it (else only then)
    // Session 14, frames with the prior (carry_members), > 0: a group whose corners move two clearly
    // different ways side by side is split in two (a ball rolling beside a cart, a ball at a person's
    // side: their change blobs touch, so change_split keeps them whole and the group's centre lies on the
    // larger). 2-means on the corners' residual motions (motion_split_history: their mean over the
    // residual window, else this frame's); split when both parts hold motion_split_min_share of the group
    // and motion_split_min_features (and min_object_features), their mean motions differ by more than
    // the larger of this (pixels per frame) and motion_split_relative x the larger mean, their corners'
    // x ranges between the motion_split_x_quantile and 1 - it do not overlap (a person's legs swing under
    // the body, not beside it), in each of the last motion_split_frames frames (0: not tested) the one
    // part's mean residual led the other's along the split's direction by motion_split_lead_px, with
    // motion_split_shadow_test neither part is a moving shadow, and the object's group passed all this in
    // motion_split_persist_frames frames in a row (two objects stay two; a walking person's legs, feet
    // and shadow move apart for part of a step only). Repeated on the parts. 0 = off.
    double motion_split_min_px = 1.0;      // session 14: seeds 1 / 21 / 61 0 / +0.2 / 0 points, recall +1.6 /
    double motion_split_relative = 0.25;   // -0.1 / +0.1 (without persistence: recall +0.9 to +3.7, accuracy
    double motion_split_min_share = 0.15;  // -0.3 to -2.9 on seed 1)
    bool motion_split_history = true;
    int motion_split_min_features = 8;
    double motion_split_x_quantile = 0.25;
    bool motion_split_shadow_test = true;
    int motion_split_frames = 8;
    double motion_split_lead_px = 0.5;
    int motion_split_persist_frames = 4;
    // Session 19, frames with the prior (carry_members), > 0: ownership over time. A group that holds at
    // least this many members of a second confirmed object, one that had a group of its own in each of the
    // last own_split_min_frames frames (two objects that were apart: a ball that rolled up to a cart, or
    // that motion_split split off), is split between the two instead of the one with more members taking
    // it and the other coasting out: each object keeps its own members, the other corners go to the
    // nearer object by position plus own_split_motion_weight (px per px/frame) x the distance between their
    // window-mean residual motion and the object's. Both parts need min_object_features; with
    // own_split_x_quantile > 0 their corners' x ranges between that quantile and 1 - it must not overlap.
    // 0 = off.
    // Session 19 (6, 0.1): seeds 1 / 21 / 61 +0.2 / +0.1 / +0.3 points, recall +3.5 / +0.4 / +0.4 (rolling's
    // ball beside the cart); held out 41 / 81 / 101 0 / +0.6 / 0, recall +0.3 / +0.7 / 0. Without the x
    // test seed 1 is 95.50 (-0.4 against main: a person's feet, split off for a few frames, kept apart).
    int own_split_min_members = 6;
    int own_split_min_frames = 3;
    double own_split_motion_weight = 10;
    double own_split_x_quantile = 0.1;
    // Session 19 (trk25), frames with the prior (carry_members), > 0: floor contact. Two movers at different
    // distances stand on different image rows (a ball rolling before a person, whose motions in the image
    // agree): a group cut once in x whose parts' lowest rows (floor_split_bottom_quantile of their corners'
    // y) lie this many px apart, in floor_split_persist_frames frames in a row, is two objects. 0 = off.
    // Session 19 (25 with the tests below): seeds 1 / 21 / 61 0 / 0 / -0.2 points, recall +2.7 / +0.5 / 0
    // (seed 1 `several`'s ball +24 frames); fresh 141 / 161 +0.1 / -0.1, recall 0 / -0.1: off. Session 20
    // (with floor_split_min_part_features 12): +0.1 / 0 / 0, recall +2.8 / +0.5 / 0; fresh 221 / 241 0 /
    // +0.1, recall 0 / +0.1: on (spent 121 -0.7: a floor patch beside a far person at the view's edge).
    double floor_split_min_dy_px = 25;
    double floor_split_bottom_quantile = 0.9;
    int floor_split_persist_frames = 3;
    bool floor_split_top_test = true;     // the nearer part wholly below the farther one's middle row (not a
                                          // body beside its raised arm)
    bool floor_split_shadow_test = true;  // neither part a moving shadow (not_shadow)
    double floor_split_max_aspect = 1.0;  // > 0: the nearer part's corners' box at most this wide per height
                                          // (not a band of floor or shadow at the feet)
    // Session 20 (trk27): the parts whole objects. A group whose best cut leaves either part under this many
    // corners is not split (a person's leg, hand or head's edge, a patch of floor beside the feet; a ball
    // before a person has 16-56). Seeds 1 / 21 / 61 with dy 25: 0 -> 12 +0.1 / 0 / +0.2 points (the same at
    // 16-24; 8-10 lose seed 61's `several` 88-99). 0 = off.
    int floor_split_min_part_features = 12;
    // Session 13, frames with the prior and the change map, > 0: a reported object of at most this many
    // features whose corners' median change (change_at, change_dilate) is under still_small_max_change is
    // not reported (a corner sliding where a near edge crosses a far one: a pillar's edge on the horizon,
    // a box's end; the static scene's own LK slips). The map is made over such detections' cells too.
    // Only when the track's detection was also on no change in still_small_min_frames of its last
    // still_small_frames small detections (a static slip persists; a slow mover's parts flicker) and
    // another reported object with at least as many features lies more than still_small_apart_px from its
    // box (so the frame still reports a mover; parts of one object lie within it).
    int still_small_max_features =
        16;  // session 13: seeds 1 / 21 / 61 +0.2 / +0.1 / +1.4 points, recall 0 / -0.2 / -0.1
    double still_small_max_change = 0.5;
    int still_small_frames = 5;
    int still_small_min_frames = 4;
    double still_small_apart_px = 20;
    // Session 15, >= 0: ... also an object reported for at most this many frames (TrackedObject::age) on
    // this frame's flag alone (a static slip's track is young and has no history to persist in; a slow
    // mover's flickers on an old track), when its centre lies on the floor nearer than
    // still_small_young_max_depth_m (> 0; the young true movers dropped without it were heads against the
    // sky and people at the view's edge). -1 = off. Seeds 1 / 21 / 61 +0.2 / +0.2 / +1.7 points, recall
    // -0.1 / 0 / -0.1.
    int still_small_young_age = 4;
    double still_small_young_max_depth_m = 8;
    // Session 16, frames with the prior (carry_members), > 0: a group of at least upright_centre_min_features
    // corners is centred on its upright part: the corners within the x range of those above its lowest
    // upright_centre_band share of its height. A shadow or the floor beside a mover's feet lies low and to
    // its side, and pulls the centre out of the mover's box. 0 = off. The candidate 0.3 (margin 3): seeds
    // 1 / 21 / 61 +0.2 / +0.1 / +0.4 points, recall +0.3 / 0 / -0.1; held out 41 / 81 0 / -0.3 points,
    // recall +0.2 / +0.3 (no accuracy gain held out: off).
    double upright_centre_band = 0;
    int upright_centre_min_features = 16;
    double upright_centre_margin_px = 3;  // ... the x range grown by this each side
    // Session 16, frames with the prior, > 0: a reported object of at most still_small_max_features
    // features, reported for at most still_slow_max_age frames, none of whose corners moves more than this
    // (px, after the background's motion) is not reported while another object at least as large lies more
    // than still_small_apart_px from its box. The static slips the change rule leaves: a box's top edge
    // against the sky or its end at the view's edge, where the motion-compensated difference shows change
    // (parallax at the edge) but the LK corners move under a pixel or so; a true mover's corners do not
    // all stay that still (its parts over the floor included). 0 = off.
    double still_slow_max_residual_px =
        1.5;  // session 16: seeds 1 / 21 / 61 +0.1 / +0.2 / +0.9 points, recall 0 / 0 / -0.2
    int still_slow_max_age = 16;
    // Session 12, frames with the prior: a coasting object (no features this frame) is reported only while
    // its predicted box (grown by coast_moving_margin_px) holds at least this many corners that move now
    // (residual over coast_moving_factor x their mover threshold, or their window sum steadily over its
    // threshold): a person hidden behind another still moves under the box, a vanished shadow or floor
    // group leaves still floor there. 0 = off.
    int coast_min_moving = 1;          // session 12: seeds 1 / 21 / 61 +0.7 / +0.2 / +1.1 points, recall 0 /
    double coast_moving_factor = 0.3;  // 0 / -0.1
    double coast_moving_margin_px = 0;
    // Session 12, frames with the prior: a reported object at another's feet is not reported: its centre
    // lies within the other's x range (grown by feet_x_share of its width each side), below feet_top_share
    // of the other's height and at most feet_below_share of it below the other's bottom, and it is
    // smaller (a person's feet or shadow tracked apart from the person). 0 = off.
    double feet_below_share = 0.3;  // session 12: seeds 1 / 21 / 61 +0.8 / +1.2 / +0.7 points, recall -0.6 /
    double feet_top_share = 0.8;    // 0 / -0.2 (feet_min_aspect 1.5: +0.4 / +0.5 / 0, recall 0)
    double feet_x_share = 0;
    // Session 12, frames with the prior, > 0: a group at least this many times taller than wide is no
    // moving shadow (the shadow test is skipped: a floor shadow lies wide and low; a far person's group
    // is upright). 0 = off.
    double shadow_upright_aspect = 0;
    // Session 12, frames with the prior, > 0: a group whose corners' median row shows the floor nearer
    // than floor_group_max_depth_m needs at least this many corners (floor groups: shadows, the fitted
    // translation's error near the feet, are small). 0 = off.
    int floor_group_min_features = 0;
    double floor_group_max_depth_m = 3;
    double floor_group_tracked_share = 0;  // > 0: ... unless this share of its corners are a confirmed
                                           // object's members (carry_members: a tracked ball rolls on)
    double feet_min_aspect = 0;  // ... and the other is upright: height >= this x width (one person)
    // Session 17, frames with the prior, > 0: a reported object that lies flat (width >=
    // below_part_min_aspect x height) wholly below another one (its top at most below_part_tol_px above the
    // other's bottom), their x ranges overlapping, is not reported while the two move together (Kalman
    // velocities within this, px per frame) and the other is larger (more features or a larger box): a
    // person's feet or shadow tracked as a part of its own under the person's body or legs, whose centre lies
    // below the person's box. The feet rule above misses them when the upper part is itself only a part of
    // the person (its height is small). 0 = off.
    double below_part_max_dv_px = 6;  // session 17: seeds 1 / 21 / 61 +0.3 / +0.5 / +0.5 points, recall 0;
                                      // held out 41 / 81 +0.5 / +0.3, recall -0.2 / 0
    double below_part_tol_px = 10;
    double below_part_min_aspect = 1.0;
    // Session 17, frames with the prior: an object seen in this frame is reported with its Kalman centre
    // moved into the box of this frame's features (report_filtered_centre): the filter runs on past the
    // box where the object's centroid stops (a mover leaving the view: its visible part shrinks to the
    // edge while the filter keeps its velocity, and reports a centre beyond the image). false = off.
    bool centre_in_box = true;  // session 17: seed 61 +0.6 points, recall +0.2 (1, 21: 0); held out 41
                                // +0.3, recall +0.1 (81: 0)
    // Session 18, frames with the prior, > 0: a reported object of at least band_centre_min_features corners
    // is reported (not tracked) at the mean of its corners above its lowest rows (this share of its
    // corners' row span) when the corners in those rows reach past the upper ones' x range on a side (by
    // band_centre_overhang x the upper ones' width) and its centre lies beside the upper ones' x range: a
    // near person's shadow lies on the floor at the group's lowest rows and reaches out beside the person,
    // and the group's centre falls over the shadow, outside the person's box. 0 = off.
    // Session 18 at 0.35: seeds 1 / 21 / 61 0 / +0.2 / +1.1 points, recall +0.1 / +0.1 / +0.2, but held out
    // 41 / 81 0 / 0, recall -0.8 / 0 (a ball rolling low beside a person, in the person's group, is such a
    // band too), so off.
    double band_centre_share = 0;
    int band_centre_min_features = 16;
    double band_centre_overhang = 1;
    bool band_centre_beside = true;
    double band_centre_min_aspect = 0;  // > 0: ... and the band's corners beside the upper ones lie flat
                                        // (x span >= this x row span; a ball is as tall as wide)
    // Session 17, frames with the prior, > 0: a group of at least this many corners but fewer than
    // min_object_features is kept when last frame's group of that kind overlapped its box (persistence
    // instead of the per-frame size: a person entering at the view's edge shows a few corners in a row of
    // frames), unless its corners' median row shows the floor nearer than small_persist_min_depth_m (a
    // shadow's or the floor's small groups persist too). 0 = off.
    int small_persist_min_features = 3;    // session 17: seeds 1 / 21 / 61 0 / +0.1 / 0 points, recall 0 /
    double small_persist_min_depth_m = 8;  // +0.2 / 0; held out 41 +0.1 / +0.1, 81 0 / 0 (0 = no depth test)
};

/// One optical-flow vector from the previous frame to this one, with the clustering's verdict.
struct FlowVector {
    cv::Point2f from;     // previous frame position (pixels)
    cv::Point2f to;       // this frame's position (pixels)
    int cluster = -1;     // paper: K-means cluster index; egomotion: object index in TrackResult::objects,
                          // or -1 for background / unassigned
    bool object = false;  // true when the vector belongs to a reported moving object
};

/// A moving object as reported for this frame.
struct TrackedObject {
    int id = 0;            // stable across frames for the egomotion method; paper: cluster rank (1..)
    cv::Point2f centre;    // centroid of its features' positions (pixels)
    cv::Rect bbox;         // bounding box of its features (pixels)
    int features = 0;      // flow vectors supporting it in this frame
    cv::Point2f velocity;  // image velocity (pixels per frame); egomotion: the Kalman estimate
    int age = 0;           // frames since first reported (0 = new this frame)
    bool carried = false;  // egomotion, carry_members: placed by its own corners, not by a group
};

struct TrackResult {
    int frame = 0;                       // 0-based count of process() calls since construction / reset()
    double ms = 0.0;                     // wall time spent in process() for this frame
    std::vector<FlowVector> flow;        // every surviving vector with its label (the console draws them)
    std::vector<TrackedObject> objects;  // moving objects found in this frame
    bool moving_object = false;          // whether any moving object exists (objects non-empty)
};

class Tracker {
  public:
    virtual ~Tracker();
    /// Processes the next frame (CV_8UC1 or CV_8UC3 BGR, any size; a size change restarts the tracks).
    /// The first frame has no flow and reports no object. An empty or blank frame reports nothing.
    virtual TrackResult process(const cv::Mat& frame) = 0;
    /// Forgets the previous frame and every track; the next frame counts as frame 0.
    virtual void reset() = 0;
    virtual Method method() const = 0;
    virtual const TrackerParams& params() const = 0;
    /// Optional input for the next process() call only: the camera's rotation from the previous frame to
    /// that one (camera frame x right, y down, z forward; a ray d of the previous frame is R d in the next),
    /// e.g. from the gyro (gyro_rotation). The egomotion method uses it as a prior on its background's
    /// rotation (TrackerParams::gyro_weight); without it, or for the paper method, nothing changes.
    virtual void set_rotation_prior(const cv::Matx33d& R) { (void)R; }
};

/// The camera's rotation from time t0 to t1 (as set_rotation_prior takes it) from the gyro as the robot
/// reports it (Telemetry::gyro_rad_s: the head's roll, pitch, yaw rates with their bias and noise): each
/// sample's rates held from its time to the next sample's (zero-order hold; samples in time order, only
/// those up to t1 used, the first one before it), integrated over [t0, t1] and applied to the attitude
/// estimate (Telemetry::roll / pitch) of the newest sample at or before t0, carried to t0 by its rates.
/// Identity without samples.
cv::Matx33d gyro_rotation(const std::vector<Telemetry>& samples, double t0, double t1);

/// Checks the parameters (features > 0, clusters >= 2, ...); an Error names the first bad field.
Status validate(const TrackerParams& params);

/// Sets one field by its name as written above ("residual_min_px", "features", "reuse_features" as 0/1 ...),
/// for command-line overrides (`--set name=value`). Unknown names are an Error naming them.
Status set_param(TrackerParams& params, const std::string& name, double value);
/// set_param for each item of "name=value,name=value" (an empty list sets nothing); an Error names the
/// first malformed item or unknown name.
Status set_params(TrackerParams& params, const std::string& list);

/// The tracker for `method`. Parameters are assumed valid (see validate()); bad values are clamped.
std::unique_ptr<Tracker> make_tracker(Method method, const TrackerParams& params = {});

}  // namespace ers::tracking
