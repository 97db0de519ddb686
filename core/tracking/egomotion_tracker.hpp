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
};

/// Which model the background's frame-to-frame motion is fitted with (TrackerParams::background_model).
/// Rotation: the head's rotation (3 angles) and an expansion, with the focal length from the field of view:
/// 4 parameters, well conditioned when the background's corners are few or lie on a line (fit_rotation).
enum class BackgroundModel { Homography = 0, Affine = 1, Similarity = 2, Rotation = 3 };

/// Robust fit of from -> to with the given inlier threshold in pixels; the homography's solver is
/// TrackerParams::background_solver (0 RANSAC, 1 RHO, 2 LMedS, 3 USAC_FAST), followed with `refit` by a
/// least-squares fit to its inliers (twice, re-selecting the inliers at the threshold). Homography falls
/// back to affine with fewer than 8 vectors or a degenerate fit.
BackgroundMotion fit_background(const std::vector<cv::Point2f>& from, const std::vector<cv::Point2f>& to,
                                double ransac_threshold_px,
                                BackgroundModel model = BackgroundModel::Homography, int solver = 1,
                                bool refit = true, const BackgroundMotion* prior = nullptr,
                                cv::Size image = {}, double hfov_deg = 56.0);
/// The background as a small camera rotation w = (wx, wy, wz) plus an expansion sigma (forward motion), in
/// the first-order flow model of a camera with focal length f = width / (2 tan(hfov / 2)) and the principal
/// point at the image centre: RANSAC over 2-vector samples (200 at most), then two least-squares refits on
/// the inliers. Returned as the homography K (I + [w]x + sigma) K^-1.
BackgroundMotion fit_rotation(const std::vector<cv::Point2f>& from, const std::vector<cv::Point2f>& to,
                              double threshold, cv::Size image, double hfov_deg);
/// Solver 4 ("guided"): the better of two guesses (the median flow as a translation, and `prior`, the last
/// frame's model) selects inliers at 3x the threshold, then least-squares homography refits re-select them
/// at 2x and 1x. Invalid when fewer than half the vectors end up inliers (fit_background then runs RANSAC).
BackgroundMotion fit_homography_guided(const std::vector<cv::Point2f>& from,
                                       const std::vector<cv::Point2f>& to, double threshold,
                                       const BackgroundMotion* prior);
/// Where the background model moves point p.
cv::Point2f apply(const cv::Matx33d& model, const cv::Point2f& p);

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
float achromatic_change(const cv::Mat& cur, const cv::Mat& prev, const cv::Matx33d& prev_to_cur,
                        const std::vector<cv::Point2f>& points, int radius);

class EgoMotionTracker : public Tracker {
  public:
    explicit EgoMotionTracker(const TrackerParams& params);
    TrackResult process(const cv::Mat& frame) override;
    void reset() override;
    Method method() const override { return Method::EgoMotion; }
    const TrackerParams& params() const override { return params_; }
    /// The background model of the last frame (for the console and tests).
    const BackgroundMotion& background() const { return background_; }

  private:
    TrackerParams params_;
    KltTracker klt_;
    ObjectTrackSet objects_;
    BackgroundMotion background_;
    std::unordered_map<int, int> streak_;      // corner id -> consecutive frames as a mover
    cv::Mat prev_frame_;                       // last BGR frame (the shadow test)
    std::unordered_map<int, int> last_mover_;  // corner id -> last frame it was a mover
    std::vector<cv::Rect> last_boxes_;         // this frame's detections, dense top-up regions of the next
    int frame_ = 0;
};

}  // namespace ers::tracking
