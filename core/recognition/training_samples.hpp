#pragma once
// Training windows for the obstacle recogniser (paper 3.2.1: obstacle images "taken by rotationally and
// horizontally moving the obstacles"): a square around an obstacle's ROI with its context (the cascade needs
// edges: a window inside a plain wall is flat and never fires), cut from the frame exactly as
// cv::CascadeClassifier's pyramid would see it, and photometric / geometric augmentation so the recogniser
// is not trained for one renderer's look (brightness, contrast, gamma, blur, noise, small rotations and
// scales, shifts, horizontal flips: walls, stairs and slopes are all mirror-symmetric).
//   cv::Rect sq = context_square(roi, frame.size(), 1.1);
//   cv::Mat crop = detector_window(grey, sq, 25);   // 25x25, as the detector's pyramid level shows it

#include <cstdint>
#include <opencv2/core.hpp>
#include <random>
#include <string>
#include <vector>

namespace ers::recognition {

/// The grey frame's contrast normalisation before the cascade sees it (manifest "detection" key
/// "contrast", RecognizerParams::contrast), done identically in training (positives after augmentation,
/// background frames) and detection (detect_obstacles, on the frame as given, before any resize).
/// OpenCV's HaarEvaluator rejects every window whose grey standard deviation is <= 10, so without it a
/// dark, low-contrast wall can never fire (docs/recognition.md, "Cascade (session 5)").
///   "none"     the frame as it is (bundles without the key)
///   "equalize" cv::equalizeHist of the whole frame
///   "clahe"    cv::createCLAHE(clip 2, 4 x 4 tiles)
///   "stretch"  a linear gain k = clamp(kStretchTargetStd / the frame's std dev, 1, kStretchMaxGain) about
///              the frame's mean: low-contrast frames only; the same as lowering OpenCV's flat-window
///              gate to 10 / k for the cascade (its features are divided by the window's deviation)
/// Returns the frame itself for "none" (and for anything not CV_8UC1); an unknown name is not accepted by
/// is_contrast_mode().
cv::Mat normalise_contrast(const cv::Mat& grey, const std::string& mode);
inline constexpr double kStretchTargetStd = 32.0;
inline constexpr double kStretchMaxGain = 4.0;
bool is_contrast_mode(const std::string& mode);

/// The square (image pixels) centred on `roi`, side max(w, h) * scale, at most the frame's smaller side,
/// shifted to lie inside the frame. With base_fraction > 0 the square is centred on the roi across but
/// anchored on its BASE (bottom row) down the frame: the base lies base_fraction of the side below the
/// square's top (before the shift into the frame), so a cascade trained on such squares says where the
/// obstacle meets the floor (RecognizerParams::gate_box_fraction).
cv::Rect context_square(const cv::Rect& roi, cv::Size frame, double scale = 1.1, double base_fraction = 0.0);

/// The window x window grey crop of `square` as detectMultiScale evaluates it: the frame is resized by
/// 1 / (side / window) with INTER_LINEAR_EXACT (as FeatureEvaluator::setImage) and the window cut there.
cv::Mat detector_window(const cv::Mat& grey, const cv::Rect& square, int window);

struct AugmentParams {
    double brightness = 35.0;   // +- grey levels
    double contrast = 0.35;     // gain in [1 - c, 1 + c]
    double gamma = 0.35;        // exponent in [1 - g, 1 + g]
    double blur_sigma = 1.2;    // Gaussian blur sigma in [0, b] pixels (half of the samples)
    double noise_sigma = 8.0;   // Gaussian noise sigma in [0, n] grey levels
    double rotation_deg = 6.0;  // +- degrees about the ROI centre
    double scale = 0.15;        // square side x [1 - s, 1 + s]
    double shift = 0.12;        // centre shift +- s x side
    bool flip = true;           // horizontal flip with probability 1/2
};

/// A randomly varied copy of a grey frame and of its ROI (rotation about the ROI centre, flip, photometry).
/// The returned ROI is the (unrotated) box transformed with the frame.
struct AugmentedFrame {
    cv::Mat grey;
    cv::Rect roi;
};
AugmentedFrame augment_frame(const cv::Mat& grey, const cv::Rect& roi, const AugmentParams& params,
                             std::mt19937_64& rng);
/// The context square of an augmented frame's ROI with the random scale and shift of `params`.
cv::Rect jittered_square(const cv::Rect& roi, cv::Size frame, const AugmentParams& params,
                         std::mt19937_64& rng, double context_scale = 1.1, double base_fraction = 0.0);

/// The shifted / scaled copies of a detection box the classifier votes with (RecognizerParams::
/// classify_votes, at most 8, in this order): the box moved by 10 % of its side right, left, down, up,
/// scaled 0.85 and 1.15 about its centre, moved 10 % down-right and up-left; each kept square and inside
/// the frame. Session 6: the class of the cascade's box alone moves with a few pixels of the box (slope
/// streams called stairs where the true context square is right).
std::vector<cv::Rect> vote_boxes(const cv::Rect& box, cv::Size frame, int n);
/// The box grown (or shrunk) by `scale` about its centre, its side min(round(width x scale), the frame's
/// shorter side), moved inside the frame (RecognizerParams::classify_scale; the session-6 breakdown's
/// --classify-scale). scale 1 gives the box itself (clipped to the frame).
cv::Rect scaled_box(const cv::Rect& box, cv::Size frame, double scale);
/// The majority class of `first` (the box's own class, which wins ties) and the classes of `classes`.
int majority_class(int first, const std::vector<int>& classes);

/// The detection row gate (RecognizerParams::min_centre_row_px) learnt from obstacle ROIs: the `quantile`
/// of their context squares' centre rows (scaled to `reference_height` rows) minus `margin` x that height.
/// 0 when there are no ROIs.
int centre_row_gate(const std::vector<cv::Rect>& rois, const std::vector<cv::Size>& frames,
                    int reference_height, double quantile = 0.01, double margin = 0.05);

}  // namespace ers::recognition
