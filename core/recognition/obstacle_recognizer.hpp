#pragma once
// The obstacle recogniser at run time (paper 2.3, Fig. 6): the boosted Haar cascade finds the obstacle's
// region of interest in the frame (cv::CascadeClassifier::detectMultiScale; the strongest detection by
// neighbour count, then size), PCA turns the ROI into features, and the hierarchical SVM says wall (avoid)
// or climbable, then stairs or slope. No ROI means an even surface (class None).
//   auto rec = ObstacleRecognizer::load(ers::resource_path("models/obstacles"));
//   if (!rec) { std::cerr << rec.error().what() << "\n"; return 2; }
//   Recognition r = rec->recognize(frame_bgr);   // r.detected, r.roi, r.cls, r.climbable, r.score, r.ms
//
// Thread safety: recognize(), detect() and classify() may be called from several threads on one instance,
// but cv::CascadeClassifier::detectMultiScale is not safe to run concurrently on one classifier, so the
// detection step is serialised by an internal mutex. For parallel throughput load one recogniser per
// thread (loading is cheap: a few milliseconds). Copies are not allowed; instances move.

#include <algorithm>
#include <cmath>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/objdetect.hpp>
#include <optional>
#include <string>
#include <vector>

#include "common/camera.hpp"
#include "common/json.hpp"
#include "common/result.hpp"
#include "recognition/aligned_view.hpp"
#include "recognition/horizon_step.hpp"
#include "recognition/obstacle_class.hpp"
#include "recognition/obstacle_evidence.hpp"

namespace ers::recognition {

struct RecognizerParams {
    double scale_factor = 1.15;  // detectMultiScale pyramid step (> 1): smaller finds more, runs slower
    int min_neighbors = 3;       // detections that must overlap to count (OpenCV groupRectangles)
    int min_size_px = 64;  // smallest ROI side searched, image pixels (0: the cascade window); the context
                           // square of an obstacle within 3 m of the robot is larger in a 320x240 frame
    int max_size_px = 0;   // largest ROI side searched, image pixels (0: the whole frame)
    /// When > 0, the sides above are for a frame of this height: a taller frame is searched downscaled to
    /// this height (INTER_AREA; a 640x480 photograph costs what a 320x240 frame does, and its boxes are
    /// scaled back), a shorter one at its own size with the sides scaled down. 0: sides in pixels of any
    /// frame, searched at full size.
    int reference_height = 0;
    /// When > 0, a detection box whose centre row is above this row (pixels of a reference-height frame;
    /// of the frame itself when reference_height is 0) is dropped: with the camera at the robot's head,
    /// an obstacle within range lies below the horizon, and the floor meeting the far background there
    /// looks like a wall's base to a window-sized detector. `ers train --row-gate` learns it from the
    /// training obstacles. 0: no gate.
    int min_centre_row_px = 0;
    /// The base-row gate, used only when a call gives the frame's camera view (recognize(frame, view),
    /// detect(frame, view)): an obstacle within the 3 m range stands on the floor nearer than this
    /// distance, so a box whose BOTTOM row lies above the row where the floor this far ahead shows (the
    /// highest such row across the frame, with the head's pitch and roll) is far away and dropped. It is
    /// what tells the floor meeting the far background (the horizon) from a near wall's base. 0: no gate.
    double gate_distance_m = 3.5;
    /// Where in a box the gate looks for the obstacle's base: the row y + gate_box_fraction x height
    /// (1: the box's bottom; a cascade trained on squares centred on the obstacle puts its base at 0.5-0.95
    /// of the square, so only the bottom is safe for it).
    double gate_box_fraction = 1.0;
    /// The frame's contrast normalisation before detection, as the cascade was trained with it
    /// (normalise_contrast in training_samples.hpp: "none", "equalize", "clahe"); "none" for bundles
    /// whose manifest has no "contrast".
    std::string contrast = "none";
    /// The search grid of the pyramid levels. 0: OpenCV's own (detectMultiScale evaluates every pixel of
    /// a level whose scale to the searched frame is 2 or more and every second pixel below 2, so the
    /// larger windows are scanned twice as densely, relative to their size, as the smallest). 2: each
    /// level of scale >= 2 is searched alone on its own level image (the same pixels OpenCV makes), where
    /// OpenCV's grid is every second pixel, in level_phases shifts of that grid (1: a quarter of OpenCV's
    /// windows there; 2: with the grid shifted by one pixel both ways, a checkerboard, half; 4: all of
    /// them); all raw windows grouped together as OpenCV groups them. Fewer windows: min_neighbors must
    /// shrink.
    int level_step = 0;
    /// level_step 2 only for levels whose window side is at least this (reference pixels; 0: all).
    int level_step_min_px = 0;
    int level_phases = 1;
    /// With level_step 2 and level_phases 2 (or 1): the levels below scale 2 (searched by OpenCV on every
    /// second level pixel) keep only the checkerboard half (or the even quarter) of their raw windows too,
    /// so that every level keeps the same share of OpenCV's windows and the grouped box's mix of sizes
    /// stays OpenCV's (without it the smallest level weighs 2 or 4 times as much in each group and the
    /// boxes shrink). Those levels are still searched whole (no CPU saved there).
    bool level_thin_fine = false;
    /// The horizon band, used only when a call gives the frame's camera view: a window of side s whose
    /// bottom row lies u x s below the horizon (the floor row very far ahead; u < 0 above it) is searched
    /// only when band_min_u <= u <= band_max_u. Each pyramid level is then searched alone on the rows that
    /// can hold such windows (a crop of the frame, not a mask). 0: no bound on that side.
    double band_min_u = 0.0;
    double band_max_u = 0.0;
    /// Temporal search, used only by the stream calls (recognize(frame, [view,] stream)): when the last
    /// frame had an ROI, only the windows around it are searched (inside that ROI grown by track_margin x
    /// its side on each side, of sides within track_scale of its side), the whole frame only every
    /// track_every-th frame, when the last frame had none, or when the search around it finds none.
    /// Every window searched is decided exactly as in the whole-frame search (OpenCV's own level image and
    /// grid; search_around). 0: off, the whole frame every frame.
    int track_every = 0;
    double track_margin = 0.3;
    double track_scale = 1.4;
    /// The class is the majority of the ROI's and that of this many shifted / scaled copies of it
    /// (vote_boxes in training_samples.hpp, at most 8; the ROI's class wins ties; margins and score stay
    /// the ROI's). 0: the ROI's class alone.
    int classify_votes = 0;
    /// With a verifier: a detection's verifier margin is the mean over it and this many copies of it
    /// (vote_boxes, at most 8). 0: the detection's own margin.
    int verifier_votes = 0;
    /// The class is decided on the accepted detection grown by this factor about its centre
    /// (scaled_box in training_samples.hpp; the votes are copies of that box), while the verifier, the
    /// reported ROI and the score's box stay the detection. The cascade's boxes are 0.55-0.70 x the true
    /// context square the classifier mostly learns from (session 7). 1: the detection itself.
    double classify_scale = 1.0;
    /// Session 9: the class vote (classify_votes) also counts the class of the class box's vector made at
    /// each of these widen factors instead of pca.yml's (RoiVectorShape::widen; e.g. {1.3, 1.9} around a
    /// head trained at 1.6). Empty: none (manifest key "widen_votes", absent in earlier bundles).
    std::vector<double> widen_votes;
    /// Session 14, the verifier's second look: a detection the verifier rejects (its mean margin over the
    /// box and its verifier_votes vote boxes <= 0) is still accepted when the mean margin over the same
    /// boxes with the vector made at this widen factor instead of its PCA's exceeds second_look_margin.
    /// The widened vector (pca.yml widen 1.6) holds the box's sides for the classifier; on a low-contrast
    /// obstacle before a strongly textured floor that context can outweigh the obstacle (session 14: a
    /// plaster ramp on planks, -0.36 median margin at 1.6, 1.77 at 1.0), while the box alone looks like
    /// an obstacle with a margin few background boxes reach. 0: off (manifest "second_look_widen", absent
    /// in earlier bundles).
    double second_look_widen = 0.0;
    double second_look_margin = 1.4;
    /// Session 16, evidence over a stream's frames, used only by the stream calls: a frame's class is the
    /// majority of the classes of the last evidence_frames frames whose boxes follow one another
    /// (ObstacleEvidence, obstacle_evidence.hpp; this frame's class wins ties), so a stray frame on an
    /// obstacle seen right in the frames before it takes their class. Detection, ROI, margins and score stay
    /// this frame's. 0 (or 1): this frame alone (manifest "evidence_frames", absent in earlier bundles).
    int evidence_frames = 0;
    /// With evidence_frames: a box that starts a run (nothing in the evidence overlaps it: the stream's first
    /// sight of this obstacle) is reported only when its verifier margin (object_margin) exceeds this; else
    /// the frame is reported as None (frame_cls keeps its class) and the box joins the evidence, so the next
    /// frame on it is reported. An obstacle is then seen a frame later when the verifier is unsure of it,
    /// and a stray box on the floor (obstacle-free streams fire in single frames) not at all. 0: every
    /// accepted box (manifest "evidence_start_margin"; needs a verifier).
    double evidence_start_margin = 0.0;
    /// Session 23 (rec24), the verifier over a stream's frames, used only by the stream calls: an accepted
    /// box is reported only when the verifier's mean margin over the stream's last verifier_frames frames
    /// exceeds verifier_frames_margin, each frame counting the margin of its best box (the accepted one,
    /// else the rejected detection scored highest: negative) when that overlaps this box, else 0
    /// (VerifierWindow, obstacle_evidence.hpp; fewer frames at a stream's start: the mean over those).
    /// Obstacle-free floors fire on one patch frame after frame with the verifier hovering about 0
    /// (accepted by a little, rejected the next frame); the frame is then reported as None (`held`, its
    /// class in frame_cls). Before evidence_frames (a held frame is a frame without a box there). 0: off
    /// (manifest "verifier_frames" / "verifier_frames_margin", absent in earlier bundles; needs a verifier).
    int verifier_frames = 0;
    double verifier_frames_margin = 0.0;
    /// Session 23 (lead): false: a frame called wall is never held by the window. A wall first rejected
    /// and then accepted as the robot walks in was held on 19 of its frames (held-out seed 22's
    /// 900022004), where the false alarms the window holds are nearly all called slope / stairs; a missed
    /// wall is the robot's dangerous miss (manifest "verifier_frames_walls", default true as rec24's).
    bool verifier_frames_walls = true;
    /// Session 24 (rec28), used only by the stream calls: a frame called stairs or slope is held (None,
    /// `held`) when its box moved sideways faster than drift_px frame pixels per frame over the stream's
    /// last drift_frames frames (LateralDrift, obstacle_evidence.hpp: the least-squares slope of the centre
    /// column of the overlapping best boxes, at least 4 of them) and the verifier is not sure of it: the
    /// verifier window's mean margin (verifier_frames; else the frame's own margin) is at most
    /// drift_margin. People's shadows and legs and the horizon behind them cross the view; an obstacle the
    /// robot walks up to does not. A frame called wall is never held (a missed wall is the dangerous miss).
    /// The drift is not corrected for the robot's own turning (the camera view carries no yaw). 0: off
    /// (manifest "drift_frames" / "drift_px" / "drift_margin", absent in earlier bundles; needs a verifier).
    int drift_frames = 0;
    double drift_px = 1.0;
    double drift_margin = 0.5;
    /// Session 25 (rec31), used only by the stream calls with a camera view: a frame called wall is held
    /// (None, `held`) when its box shows the horizon, a brightness step of more than horizon_wall_step
    /// grey levels on the horizon row across the box's middle (horizon_step in horizon_step.hpp). A wall
    /// within range is taller than the camera (0.8-2 m against 0.45 m), so its face hides the horizon in
    /// its columns (the walls of seeds 1-4 and 29-34, 1.3-2.9 m ahead: a step of at most 21 grey levels;
    /// the obstacle-free frames called wall that show it: 41-160). It reaches false alarms called wall,
    /// which no verifier window holds (verifier_frames_walls false). Stairs and ramps are lower than the
    /// camera, so their boxes show the horizon too: climbable calls are left alone. Not shipped: walls
    /// nearer than 0.75 m fill the frame and their own texture gives steps of 30-47 (900003002,
    /// 900031000 walked 300 frames), and the wall calls on a ramp's horizon a slope mission needs are
    /// held too (docs/recognition.md, "Session 25 (rec31)"). 0: off (manifest "horizon_wall_step",
    /// absent in earlier bundles).
    double horizon_wall_step = 0.0;
    /// Session 26 (rec35), used only by the stream calls with a camera view: a frame the verifier window
    /// is not sure of, on a box where no obstacle of the eval's range sits, is held (None, `held`). The
    /// box's horizon place u (horizon_place in horizon_step.hpp) is above place_above (the box reaches up
    /// into the backdrop: the open floor's horizon) or below -place_below (the box lies on the floor under
    /// the horizon: a person's shadow, the floor's texture), and the verifier window's mean margin
    /// (verifier_frames; else the frame's own margin) is at most place_margin for a climbable call, at most
    /// place_wall_margin for a wall call. The right obstacle frames of seeds 1-4, 41 and 42 lie within u
    /// -0.12 .. 0.25 (p5-p95), their window above 0.53-0.75 (p5); the horizon's false alarms reach up to
    /// 0.32 (p90), the shadows' down to -0.37 (p10), with windows of 0.27 / 0.47 (medians; docs/
    /// recognition.md, "Session 26 (rec35)"). Walls held this way include near walls (0.55-0.8 m) in the
    /// missions, so the wall margin is not recommended. A remembered wall (wall_memory_frames) is left
    /// alone. place_margin 0: off; place_wall_margin NaN
    /// (absent): walls are never held (manifest "place_margin", "place_wall_margin", "place_above",
    /// "place_below", absent in earlier bundles).
    double place_margin = 0.0;
    double place_wall_margin = NAN;
    double place_above = 0.3;
    double place_below = 0.15;
    /// Whether the place rule holds a `cls` call whose box has horizon place `u` (NaN: no horizon, never)
    /// and whose verifier margin is `sure` (the window's when verifier_frames, else the frame's).
    bool place_holds(double u, ObstacleClass cls, double sure) const {
        const double most = cls == ObstacleClass::Wall ? place_wall_margin : place_margin;
        return place_margin > 0 && (u > place_above || u < -place_below) && sure <= most;
    }
    /// Session 22, stage 2's aligned view as a decider (needs ModelBundle::view_decider: the bundle's
    /// svm-stairs-view.yml, kept out of stage 2's mean by this key in its manifest). The four members, all
    /// on the same 50 x 50 view, are confidently wrong together on wood ramps (planks across) and low
    /// flights, so a fifth voice in their mean is outvoted. Instead a frame whose voted class is stairs or
    /// slope is decided again, once, on its class box: the view's class (its margin v > 0: stairs) wins
    /// when it differs from the vote and view_weight |v| + m s > view_threshold (m the class box's stage-2
    /// mean, 0 when stage 1 called the box a wall; s = +1 when the view says stairs, -1 slope: m on the
    /// view's side helps it, on the vote's side opposes it); view_rule_class. 0: off (manifest
    /// "view_weight", absent in earlier bundles).
    double view_weight = 0.0;
    double view_threshold = 0.0;
    /// The view's region: the class box grown down / up by these fractions of its height and by view_side
    /// of its width on each side (clipped to the frame). The cascade's box is narrower than the obstacle's
    /// context square and cuts off a flight's foot or sits above it; the band and columns are then found in
    /// the larger region (manifest "view_down", "view_up", "view_side").
    double view_down = 0.0;
    double view_up = 0.0;
    double view_side = 0.0;
    /// Session 22 (rec22), the side-outline rule: a frame voted stairs or slope (after the view rule, when
    /// that is on) is looked at once more on the view's rectangle (view_rectangle, pad 0.15, columns aligned)
    /// of its class box grown by view_down / view_up / view_side: side_jaggedness at frame resolution. A
    /// flight's ends step out riser by riser (0.6-0.8 px median on seeds 1-4, the 3-4 cm flights too), a
    /// ramp's are straight lines (0.16-0.22), which no 50 x 50 or 64 x 24 view keeps. A slope whose cue is
    /// >= outline_stairs becomes stairs; a stairs whose cue is measurable (> 0) and <= outline_slope becomes
    /// slope (outline_rule_class). 0: that half off (manifest "outline_stairs", "outline_slope", absent in
    /// earlier bundles).
    double outline_stairs = 0.0;
    double outline_slope = 0.0;
    /// The slope -> stairs half only when the class box's stage-2 mean m >= -outline_stairs_floor: a third
    /// of the slopes' frames have a jagged-looking side on the cascade's region (far floor, texture), but
    /// those the ensemble calls slope with confidence (median m -1.1 against -0.5 / -1.0 on the 3-4 cm
    /// flights). 0: no such gate (manifest "outline_stairs_floor").
    double outline_stairs_floor = 0.0;
    /// Session 24 (rec26): the two rules' slope -> stairs swaps each need the other cue not to say slope.
    /// The view rule turns a slope vote into stairs only when the outline cue is not measured straight
    /// (cue <= 0, not measurable, or cue >= view_stairs_outline): on seed 16 the wood ramp 900016107 lost
    /// 24 frames to the view (v 0.85-1.64) with its sides measured straight (cue 0.09-0.20), where the
    /// flights the view turns right measure 0.24-0.94 (seeds 1-4, 24). The outline rule turns a slope into
    /// stairs only when the view margin v > -outline_stairs_view: most slope frames it loses on seeds 15,
    /// 16, 24 have the view confidently slope (v -1.0 .. -2.3). 0: no such gate (manifest
    /// "view_stairs_outline", "outline_stairs_view", absent in earlier bundles).
    double view_stairs_outline = 0.0;
    double outline_stairs_view = 0.0;
    /// Session 25 (rec30), the straight-sides rule: a frame called stairs (after the view and outline rules)
    /// becomes slope when both cues that do not read the planks across a ramp say slope: its two ends
    /// measured straight by the consensus fit (side_jaggedness, SideFit::Consensus, on the outline rule's
    /// rectangle: 0 < cue < straight_slope px) and the view's margin v < -straight_slope_view. Ramps with
    /// lines across them (wood, bricks) are called stairs by stage 2's ensemble on the cascade's box; the
    /// least-squares cue is often not measurable on them, the consensus fit always is (seeds 1, 2, 4, 23:
    /// the ramp frames called stairs median 0.30 px, the flights called stairs p5 0.38, median 0.76). Alone,
    /// cue < 0.2 takes back 45 ramp frames there for 24 flight frames. 0: off (manifest "straight_slope",
    /// "straight_slope_view", absent in earlier bundles).
    double straight_slope = 0.0;
    double straight_slope_view = 0.75;
    /// Session 26 (rec33), the stepped-ends rule: a frame called slope (after the view, outline and
    /// straight-sides rules; not one the straight-sides rule made slope) becomes stairs when both its ends
    /// step on the class box grown by view_down / view_up / view_side (the view's region, not its band and
    /// columns, which a flight without shading bands does not give): side_steps (side_steps.hpp) >=
    /// stepped_stairs on the left and on the right end. Low-riser flights (3-4.5 cm risers, shaded as the
    /// treads) are called slope by stage 2 and by the view even on the truth's box, and their ends' notches
    /// (3-4 px at 1-2 m) are too large for the least-squares and consensus fits, which keep the rows within
    /// 2 px of one line; an end that stands still for a step's rows and then jumps is what a ramp's straight
    /// slanted end does not show (seeds 1-4, 41, 42: both >= 0.4 on 4 of 3396 right slope frames).
    /// stepped_stairs_view > 0: only when the view margin v > -stepped_stairs_view; stepped_stairs_floor > 0:
    /// only when the stage-2 mean m >= -stepped_stairs_floor. 0: off (manifest "stepped_stairs",
    /// "stepped_stairs_view", "stepped_stairs_floor", absent in earlier bundles).
    double stepped_stairs = 0.0;
    double stepped_stairs_view = 0.0;
    double stepped_stairs_floor = 0.0;
    /// Session 23 (rec25): the outline cue's view rectangle with its columns found by this search
    /// (ColumnSearch: share of the peak, gaps bridged as a fraction of the band's width) instead of
    /// obstacle_columns' own, which cuts a wood-on-wood flight's notched end off (60-80 px from the middle).
    /// Only the cue's rectangle: the view decider's features are untouched. Default: obstacle_columns' own
    /// (manifest "outline_columns_share", "outline_columns_bridge", absent in earlier bundles).
    double outline_columns_share = 0.3;
    double outline_columns_bridge = 0.0;
    /// Session 23 (rec25): the cue's line fit (side_jaggedness's SideFit); false: least squares as before
    /// (manifest "outline_consensus", absent in earlier bundles).
    bool outline_consensus = false;
    ColumnSearch outline_search() const {
        ColumnSearch s;
        s.share = outline_columns_share;
        s.bridge = outline_columns_bridge;
        return s;
    }
    /// Session 23 (rec23), the wall fallback: when no group of raw cascade windows reaches min_neighbors
    /// (after the gates), the same raw windows grouped at fallback_neighbors are detections too (marked
    /// Detection::fallback), those of side >= fallback_min_side_px (reference pixels) only (on OpenCV's plain
    /// search, level_step 0 without the band: only when no group was found at all, its raw windows then from
    /// a second search). A fallback box is accepted only when its verifier margin (detection_margin) exceeds
    /// fallback_margin and stage 1 calls its class box a wall by more than fallback_wall_margin (accepts()).
    /// Why: a wall of an unusual look (session 23: a bright noise-textured wall filling the frame's top
    /// at 2.5-2.7 m) gets 2-5 raw windows where a wall gets hundreds, so no threshold of the neighbour count
    /// keeps it and not the floor; the large groups of obstacle-free frames are floor and backdrop, which
    /// stage 1 calls climbable and the verifier accepts weakly. A missed wall is the robot's dangerous miss.
    /// 0: off (manifest "fallback_neighbors", absent in earlier bundles).
    int fallback_neighbors = 0;
    int fallback_min_side_px = 0;
    double fallback_margin = 0.0;
    double fallback_wall_margin = 0.0;
    /// Session 26 (rec34), a second pair of fallback gates: a fallback box is also accepted when its verifier
    /// margin exceeds fallback_sure_margin and stage 1 calls its class box a wall by more than
    /// fallback_sure_wall_margin (fallback_takes()). Why: a wall stage 1 is unsure of (held-out seed 42's
    /// 900042003: concrete at 2.4-2.7 m, its top out of the frame) gets fallback boxes the verifier is sure
    /// of (> 0.8 on 40 of 60 frames) whose stage-1 wall margin is mostly under fallback_wall_margin (median
    /// +0.13); on obstacle-free frames the verifier is that sure of few fallback boxes, and stage 1 calls
    /// those climbable (32 seeds: median -1.35, at most +0.29). 0: off (manifest "fallback_sure_margin",
    /// absent in earlier bundles).
    double fallback_sure_margin = 0.0;
    double fallback_sure_wall_margin = 0.0;
    /// Whether a fallback box with verifier margin `margin` and stage-1 wall margin `wall_margin` passes
    /// either pair of gates.
    bool fallback_takes(double margin, double wall_margin) const {
        if (margin > fallback_margin && wall_margin > fallback_wall_margin) return true;
        return fallback_sure_margin > 0 && margin > fallback_sure_margin &&
               wall_margin > fallback_sure_wall_margin;
    }
    /// The stage-1 wall margin a fallback box must exceed to pass either pair (asked before the verifier).
    double fallback_wall_floor() const {
        return fallback_sure_margin > 0 ? std::min(fallback_wall_margin, fallback_sure_wall_margin)
                                        : fallback_wall_margin;
    }
    /// Session 25 (rec29), used only by the stream calls: a frame whose boxes the verifier all rejected
    /// takes its best rejected box (the verifier window's) as a wall when the stream called a box
    /// overlapping it (IoU >= wall_memory_iou) a wall on at least wall_memory_count of its last
    /// wall_memory_frames frames, the verifier's margin on it is above -wall_memory_margin, stage 1 calls
    /// its class box a wall by more than wall_memory_wall_margin and the class vote says wall (WallMemory,
    /// obstacle_evidence.hpp; the frames it keeps are not counted as calls). Why: a plain bright wall
    /// filling the frame's top (held-out seed 34's 900034001: noise texture L1.00 at 2.3-2.5 m) sits on the
    /// verifier's boundary, accepted on one frame and rejected on the next, while stage 1 calls it a wall
    /// throughout; an obstacle-free frame is rarely called wall three times on one place. A missed wall is
    /// the robot's dangerous miss. 0: off (manifest "wall_memory_frames", absent in earlier bundles; needs a
    /// verifier).
    int wall_memory_frames = 0;
    int wall_memory_count = 3;
    double wall_memory_iou = 0.7;
    double wall_memory_margin = 0.5;
    double wall_memory_wall_margin = 0.5;

    /// {"scale_factor", "min_neighbors", "min_size_px", "max_size_px", "reference_height",
    /// "min_centre_row_px", "gate_distance_m", "gate_box_fraction", "contrast", "level_step",
    /// "level_step_min_px", "level_phases", "level_thin_fine", "band_min_u", "band_max_u", "track_every",
    /// "track_margin", "track_scale", "classify_votes",
    /// "verifier_votes", "classify_scale"}, "widen_votes" when not empty, "second_look_widen" and
    /// "second_look_margin" when the second look is on, "evidence_frames" and "evidence_start_margin" when
    /// evidence_frames > 0, "verifier_frames" and "verifier_frames_margin" when verifier_frames > 0 (and
    /// "verifier_frames_walls" when false),
    /// "view_weight", "view_threshold", "view_down", "view_up" and "view_side" when view_weight > 0 (the
    /// three region keys also when an outline key is on), "outline_stairs" / "outline_slope" /
    /// "outline_stairs_floor", "view_stairs_outline" and "outline_stairs_view" when > 0,
    /// "straight_slope" and "straight_slope_view" when straight_slope > 0, "stepped_stairs",
    /// "stepped_stairs_view" and "stepped_stairs_floor" when stepped_stairs > 0,
    /// "outline_columns_share" / "outline_columns_bridge" when not the default search, "outline_consensus"
    /// when true, "fallback_neighbors", "fallback_min_side_px", "fallback_margin" and "fallback_wall_margin"
    /// when fallback_neighbors > 0 ("fallback_sure_margin" and "fallback_sure_wall_margin" also when
    /// fallback_sure_margin > 0), "wall_memory_frames" / "_count" / "_iou" / "_margin" / "_wall_margin"
    /// when wall_memory_frames > 0
    Json to_json() const;
    /// Reads the keys of to_json(); missing keys keep this struct's defaults.
    static RecognizerParams from_json(const Json& j);
};

/// Session 22, the view rule's decision (RecognizerParams::view_weight): `voted` (stairs or slope; any
/// other class is returned as it is) against the view's margin v (> 0 stairs) and the class box's
/// stage-2 mean m (> 0 stairs): the view's class when it differs from voted and weight |v| + m s >
/// threshold (s = +1 when the view says stairs, -1 slope: m of the view's side helps it), else voted.
ObstacleClass view_rule_class(ObstacleClass voted, double box_margin, double view_margin, double weight,
                              double threshold);

/// Session 24 (rec26), the gate on the view rule's slope -> stairs (RecognizerParams::view_stairs_outline):
/// `ruled` (view_rule_class's call on `voted`) unless it turned a slope vote into stairs while the outline
/// cue is measurable (> 0) and below `min_cue` (> 0; 0: no gate); then `voted`.
ObstacleClass view_stairs_gate(ObstacleClass voted, ObstacleClass ruled, double cue, double min_cue);

/// Session 22 (rec22), the outline rule's decision (RecognizerParams::outline_stairs / outline_slope):
/// `cls` (stairs or slope; any other class is returned as it is) against the side jaggedness `cue` (px; <= 0:
/// not measurable): slope -> stairs when to_stairs > 0 and cue >= to_stairs, stairs -> slope when to_slope >
/// 0 and 0 < cue <= to_slope, else cls. floor > 0: slope -> stairs only when box_margin (the class box's
/// stage-2 mean, > 0 stairs) >= -floor. view_floor > 0 (session 24, RecognizerParams::outline_stairs_view):
/// slope -> stairs only when view_margin (the view rule's, > 0 stairs; 0: not asked) > -view_floor.
ObstacleClass outline_rule_class(ObstacleClass cls, double cue, double to_stairs, double to_slope,
                                 double box_margin = 0.0, double floor = 0.0, double view_margin = 0.0,
                                 double view_floor = 0.0);

/// Session 25 (rec30), the straight-sides rule's decision (RecognizerParams::straight_slope): slope when
/// `cls` is stairs, max_cue > 0, the consensus-fit side jaggedness `cue` is measured (> 0) and below
/// max_cue, and the view margin (> 0 stairs; 0: not asked) is below -view_floor; else cls.
ObstacleClass straight_sides_class(ObstacleClass cls, double cue, double view_margin, double max_cue,
                                   double view_floor);

/// Session 26 (rec33), the stepped-ends rule's decision (RecognizerParams::stepped_stairs): stairs when
/// `cls` is slope, min_steps > 0, both ends' stepping (side_steps; -1: not measurable) is >= min_steps, the
/// view margin (> 0 stairs) is above -view_floor (view_floor 0: no gate) and the stage-2 mean is >=
/// -margin_floor (margin_floor 0: no gate); else cls.
ObstacleClass stepped_ends_class(ObstacleClass cls, double left, double right, double view_margin,
                                 double box_margin, double min_steps, double view_floor, double margin_floor);

/// The camera's view of the floor for one frame: what the robot knows from its head's attitude estimate
/// (gyro) and mounting (see fusion::camera_pose). Only the pose's height (position.z), pitch and roll are
/// used (heading frame: x forward, yaw 0). The intrinsics are those of the frame; a frame of another size
/// than intrinsics.height is taken as the same view scaled.
struct CameraView {
    CameraIntrinsics intrinsics;
    CameraPose pose;
};

/// The highest image row (smallest v, pixels of K's image) at which the floor `distance_m` ahead of the
/// camera (horizontal, along the heading) appears anywhere across the image's width; with roll the floor
/// line is tilted and its higher end counts. NaN when that floor line is not in front of the camera.
double floor_row_px(const CameraIntrinsics& K, const CameraPose& pose, double distance_m);

/// One cascade detection in frame pixels, with the number of raw windows grouped into it.
struct Detection {
    cv::Rect box;
    int neighbours = 0;
    bool fallback = false;  // session 23: a group below min_neighbors (RecognizerParams::fallback_neighbors)
};

/// The recogniser's answer for one frame (the JSON object of `ers recognize`, see to_json()).
struct Recognition {
    bool detected = false;  // the cascade found an obstacle ROI
    cv::Rect roi;           // image pixels of the input frame (x, y, w, h); empty when not detected
    ObstacleClass cls = ObstacleClass::None;  // None = even surface (no ROI)
    bool climbable = false;                   // stairs or slope (is_climbable(cls))
    double score = 0.0;            // confidence of the last SVM stage used (|decision value|); 0 when none
    double wall_margin = 0.0;      // stage-1 decision value, > 0 towards wall
    double stairs_margin = 0.0;    // stage-2 decision value, > 0 towards stairs (0 for a wall)
    int neighbours = 0;            // grouped cascade windows behind the ROI
    int candidates = 0;            // cascade detections the verifier was asked about (0 without a verifier)
    double object_margin = 0.0;    // verifier decision value of the ROI, > 0 towards obstacle (0: none);
                                   // accepted by the second look: its mean margin - second_look_margin
    bool second_look = false;      // the verifier accepted the ROI on its second look only
    double gate_row = -1.0;        // base-row gate used (frame pixels; -1: none)
    bool searched_around = false;  // the stream call searched only around the last ROI (track_every)
    ObstacleClass frame_cls = ObstacleClass::None;  // this frame's own class (cls unless evidence_frames)
    int evidence = 0;   // frames cls was decided over (evidence_frames; 0: this frame alone)
    bool held = false;  // a run's first box below evidence_start_margin, or a box whose verifier_frames
                        // mean margin is not above verifier_frames_margin: reported as None (not detected)
    double window_margin = 0.0;  // verifier_frames: the window's mean margin on the ROI (0: not asked)
    double view_margin =
        0.0;  // session 22: the view rule's margin on the class box (> 0 stairs; 0: not asked)
    bool view_overruled = false;     // session 22: the view rule changed the voted class
    double outline = 0.0;            // session 22 (rec22): the outline rule's cue (0: not asked / measurable)
    bool outline_overruled = false;  // the outline rule changed the class
    bool remembered = false;         // session 25: a rejected box taken as a wall (wall_memory_frames)
    double straight = 0.0;           // session 25 (rec30): the consensus cue read (0: not asked / measurable)
    bool straight_overruled = false;  // the straight-sides rule changed the class
    double steps_left = -1.0;  // session 26 (rec33): the ends' stepping read (-1: not asked / measurable)
    double steps_right = -1.0;
    bool stepped_overruled = false;  // the stepped-ends rule changed the class
    double ms = 0.0;                 // wall-clock time of this call, milliseconds
};

/// What the stream calls (ObstacleRecognizer::recognize(frame, [view,] stream)) keep from one frame to the
/// next of one stream: the last ROI, how long ago the whole frame was searched and the evidence of the last
/// frames' classes (evidence_frames). One per stream; reset() (or a fresh one) when a new stream starts.
struct RecognizerStream {
    bool has_roi = false;
    cv::Rect roi;        // the last frame's ROI, frame pixels
    int since_full = 0;  // frames since the last whole-frame search
    ObstacleEvidence evidence;
    VerifierWindow verifier;  // the last frames' best boxes and verifier margins (verifier_frames)
    LateralDrift drift;       // the last frames' best boxes (drift_frames)
    WallMemory walls;         // the last frames' boxes called wall (wall_memory_frames)
    void reset() { *this = RecognizerStream{}; }
};

/// The part of a frame the cascade searches around a known ROI: windows lying inside `region` (frame
/// pixels) whose side is within [min_side, max_side] (frame pixels; 0: no bound).
struct SearchRegion {
    cv::Rect region;
    double min_side = 0.0;
    double max_side = 0.0;
};
/// The search region params' temporal search uses around `roi` in a frame of `frame` size.
SearchRegion search_region_around(const cv::Rect& roi, cv::Size frame, const RecognizerParams& params);

/// The image the cascade searches for a grey frame (contrast-normalised as the bundle was trained; a frame
/// taller than params.reference_height resized to it, so a 640x480 frame costs what a 320x240 one does; a
/// smaller one searched at its own size with the window sides scaled down) and the two scales between them.
struct SearchImage {
    cv::Mat normalised;  // the contrast-normalised frame, frame size
    cv::Mat image;       // what detectMultiScale searches
    double back = 1.0;   // searched pixels -> frame pixels
    double k = 1.0;      // reference pixels -> searched pixels
};
SearchImage search_image(const cv::Mat& frame_grey, const RecognizerParams& params);

/// Runs `cascade` on a grey frame with `params`; detections strongest first (neighbours, then area).
/// When min_base_row_px > 0, boxes whose base row (y + params.gate_box_fraction x height, frame pixels)
/// is above it are dropped
/// (after grouping: min_neighbors counts as without the gate). Not safe to call concurrently with the same
/// cascade object.
/// horizon_row_px (frame pixels; NaN: unknown) places params' horizon band.
std::vector<Detection> detect_obstacles(cv::CascadeClassifier& cascade, const cv::Mat& grey,
                                        const RecognizerParams& params, double min_base_row_px = 0.0,
                                        double horizon_row_px = NAN);
/// The same search restricted to the windows of `around` (the temporal search): each pyramid level that
/// has windows of those sides is made as detectMultiScale makes it (the searched image resized to
/// round(size / scale), linear) and only its crop holding the windows inside the region is searched, on
/// OpenCV's grid of that level (every second level pixel below scale 2, every pixel from 2); the raw
/// windows are grouped as detectMultiScale groups them. A region holding the whole frame gives
/// detect_obstacles' detections (params.level_step and the horizon band are not used here).
std::vector<Detection> detect_obstacles(cv::CascadeClassifier& cascade, const cv::Mat& grey,
                                        const RecognizerParams& params, const SearchRegion& around,
                                        double min_base_row_px = 0.0);

/// cv::groupRectangles(rects, weights, group_threshold, eps) exactly (the same boxes and weights in the
/// same order: OpenCV's partition numbers the classes by first appearance in index order, which any
/// connected-components pass reproduces), but the similar pairs are found on the rects sorted by x instead
/// of by testing all N^2 pairs (session 10: 0.5-1 ms a frame on obstacle scenes with 18 neighbours).
void group_rectangles(std::vector<cv::Rect>& rects, std::vector<int>& weights, int group_threshold,
                      double eps);

/// The base-row gate for a frame of `frame` size seen with `view` (frame pixels): floor_row_px at
/// params.gate_distance_m, scaled to the frame; -1 when there is no gate (gate_distance_m <= 0, or that
/// floor is not in view: then nothing is dropped).
double base_row_gate(const RecognizerParams& params, cv::Size frame, const CameraView& view);

/// {"ms", "detected", "roi": [x, y, w, h], "class", "climbable", "score"}; the caller adds "file" or
/// "frame". roi is null when nothing was detected.
Json to_json(const Recognition& r);

class ObstacleRecognizer {
  public:
    /// Loads cascade.xml, pca.yml, svm-wall.yml, svm-stairs.yml and manifest.json from `bundle_dir`.
    /// A missing or malformed file gives an error whose `where` is that file. Without `params` the
    /// detection settings are the ones the bundle was trained with (manifest "detection"; defaults when
    /// the manifest has none).
    /// Detection is OpenCV's (cv::CascadeClassifier::detectMultiScale), as issue 4 asks. ERS_CASCADE=own
    /// switches the searches to the project's CascadeEvaluator (cascade_evaluator.hpp: the same raw windows,
    /// several at once with SIMD; ~6x faster on obstacle frames), an opt-in measured in docs/recognition.md.
    static Result<ObstacleRecognizer> load(const std::string& bundle_dir,
                                           const std::optional<RecognizerParams>& params = std::nullopt);

    ObstacleRecognizer(ObstacleRecognizer&&) noexcept;
    ObstacleRecognizer& operator=(ObstacleRecognizer&&) noexcept;
    ~ObstacleRecognizer();

    /// Detects and classifies. `frame`: CV_8UC3 BGR or CV_8UC1 grey, any size (the paper's is 320x240).
    /// An empty frame gives a None recognition. With a verifier (svm-object.yml in the bundle) the
    /// detections are tried strongest first and the first one the verifier calls an obstacle is
    /// classified; when it accepts none there is no ROI (None, an even surface).
    Recognition recognize(const cv::Mat& frame) const;
    /// The same with the frame's camera view (the pose from the robot's attitude estimate): detections
    /// whose base lies above the floor row at params().gate_distance_m are dropped (base_row_gate).
    Recognition recognize(const cv::Mat& frame, const CameraView& view) const;
    /// One frame of a stream (video, simulation, camera) with params().track_every's temporal search:
    /// `stream` carries the last ROI from frame to frame (see RecognizerStream), and with
    /// params().evidence_frames the class is decided over the stream's last frames. With track_every 0 and
    /// evidence_frames 0 the answer is recognize(frame[, view])'s.
    Recognition recognize(const cv::Mat& frame, RecognizerStream& stream) const;
    Recognition recognize(const cv::Mat& frame, const CameraView& view, RecognizerStream& stream) const;
    /// Cascade detections only, strongest first (neighbours, then area).
    std::vector<Detection> detect(const cv::Mat& frame) const;
    std::vector<Detection> detect(const cv::Mat& frame, const CameraView& view) const;
    /// The verifier's decision value for an ROI (> 0: obstacle, <= 0: background); +1 without a verifier.
    double object_margin(const cv::Mat& frame, const cv::Rect& roi) const;
    /// The same with the verifier's vector made at widen factor `widen` instead of its PCA's
    /// (RoiVectorShape::widen; the features still projected with that PCA).
    double object_margin(const cv::Mat& frame, const cv::Rect& roi, double widen) const;
    /// The verifier's call on one detection box as recognize() makes it (frame pixels): the mean margin over
    /// the box and its params().verifier_votes vote boxes, and when that is <= 0, the second look's mean
    /// margin minus second_look_margin if that is > 0 (then *second_look is set). > 0: accepted. +1 without
    /// a verifier.
    double detection_margin(const cv::Mat& frame, const cv::Rect& box, bool* second_look = nullptr) const;
    /// Session 23 (rec23): whether recognize() takes detection `d` with verifier margin `margin`
    /// (detection_margin; 1 without a verifier) and stage-1 margin `wall_margin` of its class box
    /// (classify(frame, scaled_box(d.box, classify_scale))'s, before the class vote): margin > 0, and for a
    /// fallback box margin > fallback_margin and wall_margin > fallback_wall_margin, or (session 26, when on)
    /// margin > fallback_sure_margin and wall_margin > fallback_sure_wall_margin.
    bool accepts(const Detection& d, double margin, double wall_margin) const;
    /// Session 25 (rec29): `box` (frame pixels) classified as recognize() classifies an accepted box (the
    /// class box scaled by classify_scale, then the class vote; the rules change only climbable classes),
    /// for the wall memory (RecognizerParams::wall_memory_frames): its class when stage 1 calls the class
    /// box a wall by more than wall_memory_wall_margin, else None (wall_margin is set either way).
    Recognition remembered_wall(const cv::Mat& frame, const cv::Rect& box) const;
    /// True when the bundle has svm-object.yml and it is in use (set_use_verifier).
    bool has_verifier() const;
    /// Turns an available verifier off (false: the strongest detection is classified, as without one).
    void set_use_verifier(bool use);
    /// PCA + hierarchical SVM on a given ROI (image pixels; clipped to the frame); `detected` is true.
    Recognition classify(const cv::Mat& frame, const cv::Rect& roi) const;
    /// Session 22: true when the view rule is on (params().view_weight > 0 and the bundle's view decider).
    bool has_view_rule() const;
    /// True when the bundle has a view decider (whatever params().view_weight is).
    bool has_view_decider() const;
    /// The view decider's margin (> 0: stairs) on `box` grown down / up by these fractions of its height
    /// and by `side` of its width on each side (clipped to the frame); 0 without a view decider.
    double view_margin(const cv::Mat& frame, const cv::Rect& box, double down, double up,
                       double side = 0.0) const;
    /// The view rule (RecognizerParams::view_weight) on `r`, a class box's voted Recognition (its cls the
    /// vote's, its stairs_margin the box's own): r unchanged unless the rule is on and r.cls is stairs or
    /// slope; then view_margin (on class_box grown by view_down / view_up) and view_overruled are set and
    /// cls / climbable are the rule's. recognize() calls it after the class vote.
    Recognition apply_view_rule(const cv::Mat& frame, const cv::Rect& class_box, Recognition r) const;
    /// Session 22 (rec22): true when an outline key is on (params().outline_stairs or outline_slope > 0).
    bool has_outline_rule() const;
    /// side_jaggedness on view_rectangle (pad 0.15, columns aligned) of `box` grown by down / up / side.
    double outline_cue(const cv::Mat& frame, const cv::Rect& box, double down, double up, double side) const;
    /// The same with the view rectangle's columns found by `search` (session 23; the call above uses
    /// params().outline_search()).
    double outline_cue(const cv::Mat& frame, const cv::Rect& box, double down, double up, double side,
                       const ColumnSearch& search, SideFit fit = SideFit::LeastSquares) const;
    /// The outline rule on `r` (after apply_view_rule): r unchanged unless the rule is on and r.cls is stairs
    /// or slope; then outline and outline_overruled are set and cls / climbable are the rule's. Then the
    /// straight-sides rule (session 25, params().straight_slope > 0) on a stairs call: straight and
    /// straight_overruled set, cls / climbable the rule's. Then the stepped-ends rule (session 26,
    /// params().stepped_stairs > 0) on a slope call: steps_left / steps_right and stepped_overruled set.
    Recognition apply_outline_rule(const cv::Mat& frame, const cv::Rect& class_box, Recognition r) const;

    const RecognizerParams& params() const;
    /// The detector in use: "opencv" (detectMultiScale, the default) or "own" (ERS_CASCADE=own).
    const char* detector() const;
    void set_params(const RecognizerParams& params);
    int window() const;      // cascade window side, pixels (25 or 30)
    int roi_side() const;    // PCA input side, pixels (25 or 50)
    int components() const;  // PCA components (25 or 50)
    const std::string& bundle_dir() const;
    const Json& manifest() const;

  private:
    struct Impl;
    explicit ObstacleRecognizer(std::unique_ptr<Impl> impl);
    struct Gates {
        double base_row = -1.0;  // base_row_gate (frame pixels; <= 0: none)
        double horizon = NAN;    // horizon row for the band (frame pixels; NaN: none)
        HorizonLine line;  // the horizon across the frame, horizon_wall_step / place_margin (invalid: none)
    };
    Gates gates_of(const cv::Mat& frame, const CameraView& view) const;
    // The decision rules' parts: the view's margin on a rectangle already found, and a rule's call on `r`
    // given its margin / cue; apply_rules is recognize()'s view rule then outline rule, one band search.
    double view_margin_of_rectangle(const cv::Mat& frame, const cv::Rect& rectangle) const;
    // cue: the outline cue of the same rectangle, for view_stairs_outline (0: not measured)
    Recognition with_view_margin(Recognition r, double margin, double cue = 0.0) const;
    Recognition with_outline_cue(Recognition r, double cue) const;
    // Session 25: the straight-sides rule on `r` with the consensus cue of `rectangle` (measured only when
    // the rule is on and r is called stairs)
    Recognition with_straight_sides(Recognition r, const cv::Mat& frame, const cv::Rect& rectangle) const;
    // Session 26: the stepped-ends rule on `r` with the ends' stepping of `region` (the class box grown by
    // the view's region; measured only when the rule is on and r is called slope)
    Recognition with_stepped_ends(Recognition r, const cv::Mat& frame, const cv::Rect& region) const;
    Recognition apply_rules(const cv::Mat& frame, const cv::Rect& class_box, Recognition r) const;
    /// The detection the verifier scored highest when it accepted none (box empty: no detection).
    struct Rejected {
        cv::Rect box;
        double margin = 0.0;
    };
    Recognition recognize_gated(const cv::Mat& frame, const Gates& gates,
                                const SearchRegion* around = nullptr, Rejected* rejected = nullptr) const;
    Recognition recognize_stream(const cv::Mat& frame, const Gates& gates, RecognizerStream& stream) const;
    std::vector<Detection> detect_gated(const cv::Mat& frame, const Gates& gates,
                                        const SearchRegion* around = nullptr) const;
    std::unique_ptr<Impl> impl_;
};

}  // namespace ers::recognition
