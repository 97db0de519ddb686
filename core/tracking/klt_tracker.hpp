#pragma once
// Paper 2.2.3 steps 1-2: Shi-Tomasi good features to track and pyramidal Lucas-Kanade flow to the next
// frame, with a forward-backward check that drops tracks whose round trip does not come back home.
// Optionally keeps the surviving tracks as the next frame's features and tops them up only where they thin
// out (re-detection is masked around the tracks it keeps), which saves most corner detections. The flow
// is lk_flow's (calcOpticalFlowPyrLK's points bit for bit, in about half its instructions).
//   KltTracker klt(params);
//   auto flow = klt.track(grey);   // vectors from the previous frame to this one (empty on the first)
//
// Thread-safety: keeps the previous pyramid; one thread per instance.

#include <functional>
#include <opencv2/core.hpp>
#include <vector>

#include "tracking/tracker.hpp"

namespace ers::tracking {

/// A vector with the id of the corner it follows (stable while the corner is re-used across frames).
struct KltVector {
    cv::Point2f from, to;  // previous and current positions (pixels)
    int track_id = 0;      // stable id of the corner (reuse mode), else the index of the vector
};

/// The smaller eigenvalue of LK's gradient matrix per window pixel, the number that calcOpticalFlowPyrLK
/// compares with its minEigThreshold, at the integer pixel `p` of a pyramid level whose Scharr derivatives
/// are `deriv` (CV_16SC2, as buildOpticalFlowPyramid(..., true) stores them, with their border), for a
/// `win` x `win` window: the same float operations in the same order as OpenCV 4.6's x86 (SSE) path, so
/// the same bits (tests/tracking/test_klt.cpp). `det` receives the matrix's determinant (LK also drops a
/// point whose determinant is under FLT_EPSILON).
float lk_min_eigen_at(const cv::Mat& deriv, cv::Point p, int win, float* det = nullptr);

/// Buffers that good_features() re-uses between calls (no allocation once they have grown).
struct GoodFeaturesScratch {
    cv::Mat eig;
    std::vector<const float*> candidates;
    std::vector<int> grid_head, grid_next;
    std::vector<int> sums;
    std::vector<short> derivs;
    std::vector<float> floored;
    cv::Mat padded;
};

/// cv::goodFeaturesToTrack(image, corners, max_corners, quality, min_distance, mask, block_size) with the
/// Shi-Tomasi score and gradient size 3: the same corners in the same order (its cornerMinEigenVal, then its
/// floor, 3x3 maxima, sort and minimum-distance rule, re-written without its per-call allocations and
/// dilation; tests/tracking/test_klt.cpp compares the two). `corners` is replaced; an empty `mask` is none.
void good_features(const cv::Mat& image, std::vector<cv::Point2f>& corners, int max_corners, double quality,
                   double min_distance, const cv::Mat& mask, int block_size, GoodFeaturesScratch& scratch);

/// good_features with its own Shi-Tomasi score (block size 3; others: good_features): the Sobel
/// derivatives and their 3 x 3 sums in integers, the eigenvalue in float, so the score equals
/// cornerMinEigenVal's up to float rounding (not bit for bit: a near tie or a score at the floor may go
/// the other way), in a fraction of its time.
void good_features_fast(const cv::Mat& image, std::vector<cv::Point2f>& corners, int max_corners,
                        double quality, double min_distance, const cv::Mat& mask, int block_size,
                        GoodFeaturesScratch& scratch);

class KltTracker {
  public:
    explicit KltTracker(const TrackerParams& params);

    /// Flow from the previous frame given to this one; CV_8UC1 grey input. First call: no vectors.
    /// With `reuse` the surviving corners carry over; otherwise corners are re-detected every frame.
    std::vector<KltVector> track(const cv::Mat& grey, bool reuse);
    /// track() in two steps, so the caller can choose the tracks that the forward-backward check verifies
    /// (the ego-motion tracker: only those its background model does not explain). track_forward: the
    /// forward pass; the vectors that LK kept inside the frame, none checked yet. finish(check), once per
    /// track_forward, with one flag per vector returned: the backward pass for the flagged ones, then the
    /// corners for the next frame (the survivors, topped up). Returns which vectors survive (1) and go on.
    std::vector<KltVector> track_forward(const cv::Mat& grey, bool reuse);
    std::vector<uchar> finish(const std::vector<uchar>& check);
    void reset();
    /// Regions (this frame's pixels) where the next top-up adds corners at the region's own quality floor,
    /// up to TrackerParams::dense_region_features each (unmasked top-up mode); cleared by the next frame.
    void set_dense_regions(std::vector<cv::Rect> regions) { dense_regions_ = std::move(regions); }
    /// Regions (this frame's pixels) that the next partial top-up (TrackerParams::top_up_cell_px) covers
    /// besides the cells that lost corners; cleared by the next frame.
    void set_top_up_regions(std::vector<cv::Rect> regions) { top_up_regions_ = std::move(regions); }
    /// Where the next call should expect each corner (the last background model, say): the backward pass of
    /// the forward-backward check then runs only on corners whose flow misses that by more than
    /// TrackerParams::fb_skip_px (the others keep their forward result), and with predict_flow and
    /// predict_fresh_from_background LK starts the fresh corners there. Cleared by the next call.
    void set_expected(std::function<cv::Point2f(const cv::Point2f&)> expected) {
        expected_ = std::move(expected);
    }
    /// Corners detected in the last call and kept (for benchmarks and tests).
    int detected_last() const { return detected_last_; }

  private:
    /// Adds up to `wanted` fresh corners of `grey` (detect_corners), less those the next frame's LK would
    /// drop at once (keep_trackable).
    void detect(const cv::Mat& grey, std::vector<cv::Point2f>& corners, std::vector<int>& ids, int wanted);
    void detect_corners(const cv::Mat& grey, std::vector<cv::Point2f>& corners, std::vector<int>& ids,
                        int wanted);
    /// Drops the corners from index `first` on whose LK gradient matrix on this frame's pyramid fails the
    /// minimum-eigenvalue test (lk_min_eigen), which the next frame's forward pass would drop them by.
    /// Masked detections inside `regions` only, up to `wanted` corners in all, then keep_trackable.
    void detect_regions(const cv::Mat& grey, std::vector<cv::Point2f>& corners, std::vector<int>& ids,
                        const std::vector<cv::Rect>& regions, int wanted);
    void keep_trackable(std::vector<cv::Point2f>& corners, std::vector<int>& ids, std::size_t first);
    /// Up to `wanted` corners in `r` of this frame (in r's pixels; `mask` of r's size or empty):
    /// top_up_detector.
    void find_corners(const cv::Mat& grey, cv::Rect r, std::vector<cv::Point2f>& corners, int wanted,
                      const cv::Mat& mask);

    cv::TermCriteria term() const;

    TrackerParams params_;
    GoodFeaturesScratch scratch_;
    cv::Mat pending_grey_;  // between track_forward and finish: this frame
    bool pending_reuse_ = false;
    std::vector<int> pending_index_;         // ... each returned vector's index in prev_points_
    std::vector<cv::Point2f> pending_next_;  // ... and where LK put it
    std::vector<cv::Mat> prev_pyramid_, spare_pyramid_;
    cv::Mat gain_buffer_;
    cv::Size prev_size_;  // empty before the first frame
    std::vector<cv::Point2f> prev_points_;
    std::vector<int> prev_ids_;
    std::vector<cv::Point2f> prev_motion_;  // last displacement of each of prev_points_ (reuse mode)
    std::vector<uchar> prev_fresh_;         // ... 1: detected in the last frame (no displacement yet)
    std::vector<cv::Rect> dense_regions_, top_up_regions_;
    std::function<cv::Point2f(const cv::Point2f&)> expected_;
    int next_id_ = 1;
    int detected_last_ = 0;
    int since_top_up_ = 0;
    std::size_t after_top_up_ = 0;  // corners right after the last top-up
    double prev_mean_ = 0;
};

}  // namespace ers::tracking
