#pragma once
// Beyond the paper: a moving-object tracker for a swaying camera. The background's image motion between two
// frames is fitted to the tracks, by default as a small camera rotation plus an expansion (fit_rotation:
// 4 parameters, well conditioned when the background's corners are few and nearly collinear, as in the
// simulated scenes, where an 8-parameter homography also fits part of the movers; docs/tracking.md), or
// as a RANSAC homography / affine / similarity map; each track's residual after compensating it marks
// the movers; movers are grouped spatially into any number of objects, and the objects are followed over
// time by constant-velocity Kalman filters with Hungarian assignment (object_kalman.hpp), so ids are stable
// and survive a few frames of occlusion. Tracks are re-used across frames and topped up where they thin out.
//
// Why a homography (when chosen) and not an affine map: the walking camera's frame-to-frame motion is
// dominated by rotation (roll, pitch, yaw sway of the head) and the floor and walls are planes. A pure
// rotation, and any motion over a plane, maps the image by an exact homography whatever the depth; an affine
// map cannot express the perspective (keystone) part of a pitch or yaw at a 56 degree field of view, which
// leaves up to ~1 px of residual at the image corners and false movers. With fewer than 8 usable tracks or a
// degenerate fit, an affine map (estimateAffine2D) is the fallback.
//   EgoMotionTracker t(TrackerParams{});  for (auto& o : t.process(frame).objects) use(o.id, o.centre);
//
// Thread-safety: one thread per instance.

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>
#include <limits>
#include <unordered_map>

#include "tracking/klt_tracker.hpp"
#include "tracking/object_kalman.hpp"
#include "tracking/tracker.hpp"

namespace ers::tracking {

/// Background motion fitted to a set of flow vectors.
struct BackgroundMotion {
    cv::Matx33d model = cv::Matx33d::eye();  // previous -> current image, homogeneous pixels
    bool valid = false;
    bool homography = false;  // false: the affine fallback (or nothing when !valid)
    int inliers = 0;
    cv::Vec4d rotation{0, 0, 0, 0};  // rotation model only: (wx, wy, wz, sigma) per frame
    bool rotation_valid = false;
    // Floor model only (BackgroundModel::RotationFloor): the camera's translation over the floor
    // t = T / f (normalised, per frame), added to `model`'s rotation flow as the floor's parallax below
    // the horizon (see predict()).
    bool floor = false;
    cv::Vec3d translation{0, 0, 0};
    double focal = 1, cx = 0, cy = 0;                  // pixels
    double floor_sin = 0, floor_cos = 1, floor_h = 1;  // camera pitch (down) and height (m)
};

/// Camera geometry the floor model needs: the floor plane in camera coordinates.
struct FloorGeometry {
    double height_m = 0.45;           // camera above the floor (ers::CameraMount's default)
    double pitch_deg = 12.0;          // downward
    double max_translation_m = 0.01;  // per frame: samples implying a faster camera are rejected
    int cell_px = 0;   // > 0: RANSAC support = the inliers counted at most cell_cap per grid cell of this
    int cell_cap = 1;  // size, then all inliers
    // > 0: the head's yaw is bounded: samples whose horizontal rotation flow at the image centre (f wy,
    // pixels per frame) differs from yaw_centre_px by more than this are skipped (when at least one
    // sample within the bound explains 3 vectors; else unbounded as before).
    double max_yaw_px = 0;
    double yaw_centre_px = 0;
    // With yaw_sequential: RANSAC unbounded first; when its model is outside the yaw bound, the best
    // model within the bound among the vectors it leaves (at least yaw_min_inliers and yaw_min_share of
    // all) is the background instead.
    bool yaw_sequential = false;
    int yaw_min_inliers = 6;
    double yaw_min_share = 0.1;
    double max_lateral_m = 0;  // > 0: samples moving the camera sideways (|t_x|) faster than this are refused
    // Rotation prior (Tracker::set_rotation_prior, e.g. from the gyro; TrackerParams::gyro_weight): when
    // a weight is > 0, every least-squares solve (samples and refits) pulls that rotation coefficient
    // (wx pitch, wy yaw, wz roll) to rotation_prior_w's with this many vectors' worth of weight (sigma and
    // the translation stay free), and the RANSAC samples take rotation_prior_sample vectors instead of 4:
    // with the rotation known, 2 background vectors fix the rest, so a background of 20 corners among 80
    // movers is sampled in ~1 of 16 draws instead of ~1 of 256.
    cv::Vec3d rotation_prior_weight{0, 0, 0};
    cv::Vec3d rotation_prior_w{0, 0, 0};
    int rotation_prior_sample = 2;
    double rotation_prior_refit = 1;         // the refits on the inliers use this times the weights
    double rotation_prior_sigma_weight = 0;  // with a prior: sigma (expansion) pulled to 0 with this weight
};

/// The first-order rotation (wx, wy, wz) of the rotation models (fit_rotation: flow / f = rotation_rows . w)
/// for a camera rotation R (camera frame x right, y down, z forward; a ray d of the previous frame is R d
/// in the next one): the antisymmetric part of R.
cv::Vec3d rotation_coefficients(const cv::Matx33d& R);

/// Temporal prior of the rotation model (TrackerParams::background_max_change_px): hypotheses whose flow
/// differs from `w` by more than `max_change_px` anywhere on a 3x3 grid over the image are skipped, unless
/// none of them keeps `min_share` of the unconstrained best support.
struct RotationPrior {
    cv::Vec4d w{0, 0, 0, 0};
    double max_change_px = 2.0;
    double min_share = 0.2;
};

/// Which model the background's frame-to-frame motion is fitted with (TrackerParams::background_model).
/// Rotation: the head's rotation (3 angles) and an expansion, with the focal length from the field of view:
/// 4 parameters, well conditioned when the background's corners are few or lie on a line (fit_rotation).
/// RotationFloor (session 4): the rotation model plus the camera's translation, which moves the floor
/// (below the horizon, depth from the camera's height and pitch) by a plane's parallax: 7 parameters.
enum class BackgroundModel { Homography = 0, Affine = 1, Similarity = 2, Rotation = 3, RotationFloor = 4 };

/// Robust fit of from -> to with the given inlier threshold in pixels; the homography's solver is
/// TrackerParams::background_solver (0 RANSAC, 1 RHO, 2 LMedS, 3 USAC_FAST), followed with `refit` by a
/// least-squares fit to its inliers (twice, re-selecting the inliers at the threshold). Homography falls
/// back to affine with fewer than 8 vectors or a degenerate fit.
BackgroundMotion fit_background(const std::vector<cv::Point2f>& from, const std::vector<cv::Point2f>& to,
                                double ransac_threshold_px,
                                BackgroundModel model = BackgroundModel::Homography, int solver = 1,
                                bool refit = true, const BackgroundMotion* prior = nullptr,
                                cv::Size image = {}, double hfov_deg = 56.0,
                                const std::vector<float>* weights = nullptr,
                                const RotationPrior* rotation_prior = nullptr);
/// The background as a small camera rotation w = (wx, wy, wz) plus an expansion sigma (forward motion), in
/// the first-order flow model of a camera with focal length f = width / (2 tan(hfov / 2)) and the principal
/// point at the image centre: RANSAC over 2-vector samples (200 at most), then two least-squares refits on
/// the inliers. Returned as the homography K (I + [w]x + sigma) K^-1. With `weights` (one per vector), a
/// sample's support is the sum of its inliers' weights instead of their count (BackgroundMotion::inliers
/// stays the count); only the rotation model uses them.
BackgroundMotion fit_rotation(const std::vector<cv::Point2f>& from, const std::vector<cv::Point2f>& to,
                              double threshold, cv::Size image, double hfov_deg,
                              const std::vector<float>* weights = nullptr,
                              const RotationPrior* prior = nullptr);
/// Solver 4 ("guided"): the better of two guesses (the median flow as a translation, and `prior`, the last
/// frame's model) selects inliers at 3x the threshold, then least-squares homography refits re-select them
/// at 2x and 1x. Invalid when fewer than half the vectors end up inliers (fit_background then runs RANSAC).
BackgroundMotion fit_homography_guided(const std::vector<cv::Point2f>& from,
                                       const std::vector<cv::Point2f>& to, double threshold,
                                       const BackgroundMotion* prior);
/// Where the background model moves point p.
cv::Point2f apply(const cv::Matx33d& model, const cv::Point2f& p);
/// Where the background moves point p: `apply(bg.model, p)` plus, for the floor model, the floor's
/// parallax at p (zero above the horizon: there the background counts as far).
cv::Point2f predict(const BackgroundMotion& bg, const cv::Point2f& p);
/// The rotation + floor model (BackgroundModel::RotationFloor): RANSAC over 4-vector samples (200 at most,
/// deterministic; the translation is ridge-regularised, so a floor without corners gives the rotation
/// model), two least-squares refits on the inliers. With `prior` as fit_rotation.
BackgroundMotion fit_rotation_floor(const std::vector<cv::Point2f>& from, const std::vector<cv::Point2f>& to,
                                    double threshold, cv::Size image, double hfov_deg,
                                    const FloorGeometry& floor, const RotationPrior* prior = nullptr);

/// Structure tensor (sum of gradient outer products: gxx, gxy, gyy) of `grey` in a (2 radius + 1)^2 window
/// around `at`.
cv::Vec3d structure_tensor(const cv::Mat& grey, const cv::Point2f& at, int radius);
/// The part of a track's residual `r` that the image can confirm where structure tensor `g` was taken:
/// sqrt(r^T G r / lambda_max(G)). At a corner it is |r|; on a straight edge only the component across the
/// edge counts, because LK cannot measure motion along an edge (the aperture problem: tracks on the
/// horizon slide along it). `isotropy` (may be null) gets lambda_min / lambda_max (0 edge .. 1 corner).
float visible_residual(const cv::Vec3d& g, const cv::Point2f& r, double* isotropy = nullptr);

/// Moving-shadow test: of the pixels in (2 radius + 1)^2 windows around `points` (this frame, BGR) whose
/// brightness changed by 15 %+ against the previous frame carried by the background model, the share whose
/// colour (chromaticity b, g, r over their sum) stayed within 0.04: a shadow only scales the floor's shade,
/// an object replaces its colour. -1 when too few pixels changed or the frames are not BGR.
/// With gain_tolerance > 0 (TrackerParams::shadow_gain_tolerance) a changed pixel counts only when its
/// brightness gain (log of this frame's sum over the previous one's) also lies within that of the median
/// gain of the pixels changing the same way: a shadow scales every floor pixel it reaches by one factor.
float achromatic_change(const cv::Mat& cur, const cv::Mat& prev, const cv::Matx33d& prev_to_cur,
                        const std::vector<cv::Point2f>& points, int radius, double gain_tolerance = 0);
/// The same with the pixels' previous positions from `back` (this frame -> previous frame).
float achromatic_change(const cv::Mat& cur, const cv::Mat& prev,
                        const std::function<cv::Point2f(const cv::Point2f&)>& back,
                        const std::vector<cv::Point2f>& points, int radius, double gain_tolerance = 0);
/// The same through the background model's inverse, the floor's parallax included (floor model: a
/// shadow on the floor is compared with the floor where it was, not only where the rotation put it).
float achromatic_change(const cv::Mat& cur, const cv::Mat& prev, const BackgroundMotion& bg,
                        const std::vector<cv::Point2f>& points, int radius, double gain_tolerance = 0);
/// Whether the 90th percentile of the brightness (b + g + r) in the (2 radius + 1)^2 windows around
/// `points` exceeds `factor` times the median brightness of a ring around their box (what surrounds
/// them: a moving shadow's is the lit floor): a shadow only darkens the floor, so a group brighter than
/// its surroundings is an object (TrackerParams::shadow_max_brightness).
bool brighter_than_floor(const cv::Mat& bgr, const std::vector<cv::Point2f>& points, int radius,
                         double factor);
/// cv::solve(A, b, x, DECOMP_CHOLESKY) for a small symmetric positive-definite system, without its Mat
/// wrappers and copies (the RANSAC loops solve ~175 of them per frame): the same operations in the same
/// order as OpenCV's hal::Cholesky64f (CholImpl), so x is bit-identical; false (x = 0) when not positive
/// definite, as cv::solve.
template <int N>
inline bool cholesky_solve(cv::Matx<double, N, N> L, const cv::Vec<double, N>& rhs, cv::Vec<double, N>& x) {
    x = rhs;
    double s;
    for (int i = 0; i < N; ++i) {
        int j = 0;
        for (; j < i; ++j) {
            s = L(i, j);
            for (int k = 0; k < j; ++k) s -= L(i, k) * L(j, k);
            L(i, j) = s * L(j, j);
        }
        s = L(i, i);
        for (int k = 0; k < j; ++k) {
            const double t = L(i, k);
            s -= t * t;
        }
        if (s < std::numeric_limits<double>::epsilon()) {
            x = cv::Vec<double, N>::all(0);
            return false;
        }
        L(i, i) = 1. / std::sqrt(s);
    }
    for (int i = 0; i < N; ++i) {
        s = x[i];
        for (int k = 0; k < i; ++k) s -= L(i, k) * x[k];
        x[i] = s * L(i, i);
    }
    for (int i = N - 1; i >= 0; --i) {
        s = x[i];
        for (int k = N - 1; k > i; --k) s -= L(k, i) * x[k];
        x[i] = s * L(i, i);
    }
    return true;
}

/// The objects less those at another's feet (TrackerParams::feet_below_share, feet_top_share, feet_x_share,
/// feet_min_aspect; nothing dropped when feet_below_share <= 0); `remap` (may be null) gets each input's
/// index in the result, or -1.
std::vector<TrackedObject> without_feet(const std::vector<TrackedObject>& objects,
                                        const TrackerParams& params, std::vector<int>* remap = nullptr);
/// `grey` (CV_8UC1) downsampled by `cell` (INTER_AREA) as CV_32F: the change map's input.
cv::Mat change_input(const cv::Mat& grey, int cell);
/// Motion-compensated change (TrackerParams::change_cell_px): `prev` and `cur` are change_input()s of two
/// consecutive frames; `prev` is warped onto `cur` where the background model puts each cell back
/// (predict_inverse, in full-resolution pixels), and each cell gets 1 - the zero-mean normalised
/// correlation of the two over (2 radius + 1)^2 cells: ~0 for the same texture up to a gain and an offset
/// (the static scene, a shadow over it), up to 2 where a mover replaced it. 0 where both sides are flat
/// (local std below min_std: no evidence) or the cell was out of the previous view. CV_32F, cur's size.
/// With `roi` (cells, non-empty): only the cells inside it (the rest 0).
cv::Mat change_map(const cv::Mat& cur, const cv::Mat& prev, const BackgroundMotion& bg, int cell, int radius,
                   double min_std, cv::Rect roi = {});
/// The same against an earlier frame: `chain` holds the background models from `cur` back to `prev`
/// (this frame's first), applied in turn.
cv::Mat change_map(const cv::Mat& cur, const cv::Mat& prev, const std::vector<BackgroundMotion>& chain,
                   int cell, int radius, double min_std, cv::Rect roi = {});
/// The largest change_map value within `dilate` cells of the full-resolution point p.
float change_at(const cv::Mat& change, const cv::Point2f& p, int cell, int dilate);
/// The point of `pts` with the least summed distance to the others ({0, 0} when empty).
cv::Point2f medoid(const std::vector<cv::Point2f>& pts);
/// 1 / depth of the floor seen along normalised ray (a, b), times the camera height: 0 above the horizon.
inline double floor_inverse_depth(const BackgroundMotion& bg, double b) {
    return std::max(0.0, b * bg.floor_cos + bg.floor_sin) / bg.floor_h;
}
/// Where the background point now at q was in the previous frame (predict's inverse).
cv::Point2f predict_inverse(const BackgroundMotion& bg, const cv::Point2f& q);

class EgoMotionTracker : public Tracker {
  public:
    explicit EgoMotionTracker(const TrackerParams& params);
    TrackResult process(const cv::Mat& frame) override;
    void reset() override;
    Method method() const override { return Method::EgoMotion; }
    const TrackerParams& params() const override { return params_; }
    /// The background model of the last frame (for the console and tests).
    const BackgroundMotion& background() const { return background_; }
    /// Per flow vector of the last result (diagnostics): its visible residual, its window sum's visible
    /// part (-1 without a window), whether it was a mover; and the frame's two mover thresholds.
    struct CornerDiag {
        float residual = -1, window = -1;
        bool mover = false;
        int fate = 0;       // movers: 1 in a group too small, 2 in a group dropped as a shadow, 3 detected
        float change = -1;  // change_at() with change_dilate (-1: no change map this frame)
    };
    const std::vector<CornerDiag>& corner_diag() const { return diag_; }
    double mover_threshold() const { return diag_threshold_; }
    /// Diagnostics only (ers eval tracking --oracle-background): when set, each frame's background model
    /// is this function's (called with the frame size) instead of the one fitted to the tracks.
    void set_background_oracle(std::function<BackgroundMotion(cv::Size)> oracle) {
        oracle_ = std::move(oracle);
    }
    double window_threshold() const { return diag_window_threshold_; }
    /// The last frame's change map (change_map; empty when change_cell_px is 0 or it had no prior).
    const cv::Mat& change() const { return change_; }
    void set_rotation_prior(const cv::Matx33d& R) override {
        rotation_prior_ = R, has_rotation_prior_ = true;
    }

  private:
    /// The background's motion fitted to `vectors` (without the recent movers' corners), for this frame.
    BackgroundMotion fit_motion(const std::vector<KltVector>& vectors, cv::Size size, int frame) const;

    // process() in stages, in the order it calls them; Frame (egomotion_process.cpp) is what they hand on.
    // Each stage is a mechanism of docs/tracking.md's sessions, with its TrackerParams switches inside it.
    struct Frame;
    /// LK on the re-used tracks (topped up denser in the last movers' boxes), the forward-backward check
    /// only where the background does not explain a track (LK's slips must not read as movers), each live
    /// corner's history.
    void track_flow(Frame& fs);
    /// The background's motion (without the recent movers' corners) and the change map's inputs.
    void fit_frame_background(Frame& fs);
    /// Residuals after the background, their window sums (a slow mover's add up) and the mover thresholds:
    /// the frame's noise, capped; local away from clear movers; raised by the floor's parallax.
    void compute_residuals(Frame& fs);
    /// Movers: over the thresholds for mover_streak frames in a row (one frame's LK error is no mover).
    void select_movers(Frame& fs);
    /// Approaching objects (expansion_radius_px): their corners expand about a point instead of moving.
    void find_expanding(Frame& fs);
    /// Diagnostics per corner, background frames and last_mover_ (the next fit leaves recent movers out).
    void record_corners(Frame& fs);
    /// Single-linkage grouping of the movers, near and moving alike (coherence).
    void group_movers(Frame& fs);
    /// group_split_min_px: a group moving two clearly different ways split by 2-means on residuals.
    void split_groups(Frame& fs);
    /// The groups that are detections (keep_groups), then the approaching objects; the top-up boxes.
    void detect_groups(Frame& fs);
    /// Size, near-floor, shadow, change, straightness and mover-share tests: what is not an object.
    void keep_groups(Frame& fs, std::vector<std::vector<int>>& groups, std::vector<ObjectDetection>& out,
                     std::vector<std::vector<int>>& kept, const std::vector<int>* fam);
    /// carry_members (session 7): groups take their object's key from its members and merge by key (a
    /// person's legs and body); members that move join.
    void carry_groups(Frame& fs);
    /// own_split_min_members (session 19): a group holding two objects' members that were apart before is
    /// split between them, each keeping its own corners.
    void own_split(Frame& fs);
    /// floor_split_min_dy_px (session 19): a group whose two x parts stand on rows far apart is two objects.
    void floor_split(Frame& fs);
    /// change_split (session 11): a group over two change blobs side by side is two objects.
    void change_split(Frame& fs);
    /// motion_split_min_px (session 14): two movers whose blobs touch, apart by motion over several frames.
    void motion_split(Frame& fs);
    /// group_split_x_aspect: a group with two modes along x wider apart than it is tall.
    void x_aspect_split(Frame& fs);
    /// upright_centre_band (session 16): a group's centre from its upright part, not the floor beside it.
    void upright_centre(Frame& fs);
    /// The detections of the merged groups; confirmed objects without a group carried by their moving
    /// members, reported still, or quiet.
    void carried_detections(Frame& fs);
    /// still_small_max_features (session 13): the median change under each small detection's corners.
    void still_small_change(Frame& fs);
    /// This frame's change_input / grey / background for the next frame's change map.
    void keep_previous_frames(Frame& fs);
    /// The Kalman tracks (Hungarian association, coasting) updated with the detections.
    void associate(Frame& fs);
    /// own_split_min_members: which objects had a group of their own in this frame.
    void note_own_groups(Frame& fs);
    /// carry_members: each object's members for the next frame (pruned of still and far corners).
    void update_members(Frame& fs);
    /// Coasting objects only inside the view and while corners move under them (coast_min_moving).
    void drop_coasting(Frame& fs);
    /// A small object that stayed on no change is static structure (still_small_max_features).
    void drop_still_small(Frame& fs);
    /// A young small object none of whose corners moves is static structure (still_slow_max_residual_px).
    void drop_still_slow(Frame& fs);
    /// An object at another's feet is its feet or shadow (feet_below_share).
    void drop_feet(Frame& fs);
    /// A flat object below a larger one that moves with it is that one's feet or shadow
    /// (below_part_max_dv_px).
    void drop_below_part(Frame& fs);
    /// A track shrunk to a small group low in its recent box is the shadow or feet a person left behind an
    /// occluder, not reported while it stays small (remnant_window_frames).
    void drop_remnants(Frame& fs);
    /// A large object reported at its corners above its lowest (shadow) rows (band_centre_share).
    void centre_above_band(Frame& fs);
    /// A seen object's reported centre within its features' box (centre_in_box).
    void centre_into_box(Frame& fs);
    /// A silent frame just after objects were reported: the change blob with movers on their boxes
    /// (change_blob_frames).
    void report_change_blobs(Frame& fs);
    // Helpers of several stages.
    /// The change map over these cells (all with an empty rect), on frames where it can be made.
    void make_change(Frame& fs, cv::Rect roi_cells);
    bool on_change(const cv::Point2f& p) const;  // the change map over change_min there
    /// A detection from flow indices: centre, box, median own motion as velocity.
    ObjectDetection detection_of(const Frame& fs, const std::vector<int>& g) const;
    /// achromatic_change around the points (the moving-shadow test's measure).
    float shadow_share(const Frame& fs, const std::vector<cv::Point2f>& pts, int radius) const;
    /// The moving-shadow test of a group (false: drop it; it may keep only its rescued corners).
    bool not_shadow(const Frame& fs, std::vector<int>& g, int min_size) const;
    /// small_persist_min_features (session 17): a small group where last frame had one is kept.
    bool small_persists(Frame& fs, const std::vector<int>& g);

    TrackerParams params_;
    KltTracker klt_;
    ObjectTrackSet objects_;
    BackgroundMotion background_;
    std::unordered_map<int, int> streak_;      // corner id -> consecutive frames as a mover
    cv::Mat prev_frame_;                       // last BGR frame (the shadow test)
    cv::Mat prev_small_;                       // last change_input() (change_cell_px)
    cv::Mat prev2_small_;                      // the one before (change_gap 2)
    cv::Mat prev_grey_;                        // last grey frame (its change_input() when needed)
    BackgroundMotion prev_bg_;                 // the last frame's background (change_gap 2)
    cv::Mat change_;                           // this frame's change map
    std::unordered_map<int, int> last_mover_;  // corner id -> last frame it was a mover
    std::vector<cv::Rect> last_boxes_;         // this frame's detections, dense top-up regions of the next
    struct CornerHistory {
        int background_frames = 0;  // frames as a background inlier since it was last a mover
        cv::Point2f residuals[16];  // last residual vectors (ring, TrackerParams::residual_window)
        int count = 0, head = 0;
        int still = 0;  // carry_members: consecutive frames it did not move
    };
    std::vector<cv::Rect> small_boxes_;  // small_persist_min_features: last frame's small groups' boxes
    // change_blob_frames: the boxes (and ids) of the seen objects of the last frame that reported any,
    // and the frames since.
    std::vector<std::pair<cv::Rect, int>> blob_boxes_;
    int blob_age_ = 0;
    std::unordered_map<int, std::vector<int>> carried_;  // object key -> member corner ids
    std::unordered_map<int, CornerHistory> history_;     // corner id -> its history (live corners only)
    struct StillHistory {
        unsigned bits = 0;  // still_small_max_features: the last frames' "on no change" flags (bit 0: now)
        int count = 0;
    };
    std::unordered_map<int, StillHistory> still_history_;  // object id -> its small detections' flags
    struct Remnant {
        struct Seen {
            int frame = 0, features = 0;
            cv::Rect box;
        };
        std::vector<Seen> seen;  // remnant_window_frames: the object's last frames with features
        int old_size = 0;        // > 0: shrunk to a remnant; the group size it shrank from
    };
    std::unordered_map<int, Remnant> remnants_;  // object id -> (remnant_window_frames)
    struct SplitStreak {
        int frame = -2,
            count = 0;  // the last frame noted (e.g. a group passed a split's tests), frames in a row
        /// Notes frame `f` (again in the same frame: no change); the frames in a row up to it.
        int note(int f) {
            if (frame != f) count = frame == f - 1 ? count + 1 : 1;
            frame = f;
            return count;
        }
    };
    /// Once `streaks` holds more than 64 keys, forgets those last noted before frame `keep_from` (ids of
    /// objects long gone).
    static void forget_old(std::unordered_map<int, SplitStreak>& streaks, int keep_from) {
        if (streaks.size() <= 64) return;
        for (auto it = streaks.begin(); it != streaks.end();)
            it = it->second.frame < keep_from ? streaks.erase(it) : std::next(it);
    }
    std::unordered_map<int, SplitStreak> motion_split_streak_;  // object key -> (motion_split_persist_frames)
    std::unordered_map<int, SplitStreak> floor_split_streak_;   // object key -> (floor_split_persist_frames)
    std::unordered_map<int, SplitStreak> own_group_streak_;  // object key -> frames in a row with a group of
                                                             // its own (own_split_min_members)
    int frame_ = 0;
    std::vector<CornerDiag> diag_;
    double diag_threshold_ = 0, diag_window_threshold_ = 0;
    double yaw_mean_px_ = 0;
    cv::Matx33d rotation_prior_ = cv::Matx33d::eye();  // set_rotation_prior, for the next process() only
    bool has_rotation_prior_ = false;
    std::function<BackgroundMotion(cv::Size)>
        oracle_;  // background_max_yaw_px: running mean of the fitted yaw flow (f wy)
};

}  // namespace ers::tracking
