#pragma once
// Evidence over a stream's frames (session 16, issue 4): the robot sees one obstacle over many frames as it
// walks up, and a frame the classifier gets wrong on an obstacle it gets right in the frames around it is
// usually a stray one. ObstacleEvidence keeps the classes of the last frames whose boxes follow one another
// (each overlaps the one before it) and decides a frame's class as their majority, so a stray frame inside
// a run takes the run's class while a new obstacle (a box that does not overlap) starts afresh. Causal: only
// earlier frames and this one count.
//   ObstacleEvidence ev;                                   // one per stream, frames in order
//   cls = detected ? ev.add(roi, cls, 5) : (ev.miss(), ObstacleClass::None);
//
// The classes, not the SVMs' decision values, are accumulated: each frame's class is already the vote of the
// box and its shifted / scaled copies (classify_votes), which is worth more than one box's margins (session
// 16 replayed a running mean of the box's stage-1 / stage-2 margins: it lost 7-10 points on slope / stairs
// where the class majority gained).

#include <deque>
#include <opencv2/core/types.hpp>

#include "recognition/obstacle_class.hpp"

namespace ers::recognition {

class ObstacleEvidence {
  public:
    /// A box continues the run when its intersection over union with the run's last box is at least this.
    /// Consecutive boxes on one obstacle overlap by 0.77 or more in 99 % of the simulated frames (the
    /// camera sways with the gait); 0.1-0.7 gave the same decisions on seeds 1-4.
    static constexpr double kMinIou = 0.3;

    /// One frame with a box: `box` (frame pixels) and this frame's own class (wall, stairs or slope).
    /// Returns the majority of the classes of the run's last `frames` frames, this one included (this
    /// frame's class wins ties). frames <= 1: this frame's class (nothing kept).
    ObstacleClass add(const cv::Rect& box, ObstacleClass cls, int frames);
    /// One frame without a box: the evidence decays (the run's oldest frame is forgotten), so an obstacle
    /// lost for a frame or two keeps its run, and a run lost for longer is gone.
    void miss();
    /// Frames in the run (at most the last `frames` of add()).
    int size() const { return static_cast<int>(run_.size()); }
    void reset() { run_.clear(); }

  private:
    struct Frame {
        cv::Rect box;
        ObstacleClass cls = ObstacleClass::None;
    };
    std::deque<Frame> run_;  // oldest first
};

/// Session 23 (rec24, issue 4): the verifier's margins over a stream's last frames. On an obstacle-free
/// floor the cascade often fires on the same patch frame after frame (texture, the horizon, a box at the
/// side) and the verifier's mean margin there hovers about 0: accepted on some frames by a little, rejected
/// on the others. A real obstacle's box is accepted frame after frame. So each frame's best box (the
/// accepted detection, else the rejected one the verifier scored highest) is kept with its margin, rejected
/// ones' negative margins too, and a box is reported only when the mean margin over the kept frames of
/// the boxes that overlap it exceeds a threshold (RecognizerParams::verifier_frames). Causal: only earlier
/// frames and this one count.
class VerifierWindow {
  public:
    /// One frame: `box` (frame pixels; empty when the cascade found nothing) and the verifier's margin on
    /// it; only the last `frames` frames are kept.
    void add(const cv::Rect& box, double margin, int frames);
    /// The mean over the kept frames of the margins of the boxes that overlap `box` by IoU >=
    /// ObstacleEvidence::kMinIou; a frame whose box does not (or that had none) counts 0. Fewer frames
    /// than `frames` at a stream's start: the mean over those. 0 when nothing is kept.
    double mean_margin(const cv::Rect& box) const;
    int size() const { return static_cast<int>(frames_.size()); }
    void reset() { frames_.clear(); }

  private:
    struct Frame {
        cv::Rect box;
        double margin = 0.0;
    };
    std::deque<Frame> frames_;  // oldest first
};

/// One box per frame over a stream's last frames (empty rects for frames without one): what the stream rules
/// that look back at their boxes (LateralDrift, WallMemory) keep.
class RecentBoxes {
  public:
    /// One frame: `box` (frame pixels; empty when the frame had none); only the last `frames` are kept.
    void add(const cv::Rect& box, int frames);
    int size() const { return static_cast<int>(frames_.size()); }
    void reset() { frames_.clear(); }

  protected:
    std::deque<cv::Rect> frames_;  // oldest first
};

/// Session 24 (rec28, issue 4): how fast a box moves sideways over a stream's last frames. The obstacle-free
/// streams' false alarms that the verifier accepts frame after frame are mostly people's long shadows and
/// legs and the horizon behind them, which cross the view with the people; a wall, a flight or a ramp the
/// robot walks up stays where it is (the camera's sway moves it back and forth, not one way). Each frame's
/// best box (the verifier window's) is kept; the drift of a box is the least-squares slope of the centre
/// column of the kept boxes that overlap it against their frame index. Causal: earlier frames and this one.
class LateralDrift : public RecentBoxes {
  public:
    /// Fewest overlapping boxes the slope is fitted to; with fewer, drift_px() is NaN.
    static constexpr int kMinBoxes = 4;
    /// The centre column's slope, frame pixels per frame (signed), over the kept boxes that overlap `box`
    /// by IoU >= ObstacleEvidence::kMinIou; NaN when fewer than kMinBoxes do.
    double drift_px(const cv::Rect& box) const;
};

/// Session 25 (rec29, issue 4): where a stream called a wall over its last frames. A plain wall the verifier
/// is unsure of is accepted on some frames and rejected on the next ones, at the same place; the wall memory
/// (RecognizerParams::wall_memory_frames) takes such a rejected box back as a wall when the stream called
/// walls there before. Causal: earlier frames only (the caller asks before adding this frame).
class WallMemory : public RecentBoxes {
  public:
    /// (add(): the box the frame was called a wall on; empty when it was not called a wall.)
    /// How many kept frames were called a wall on a box overlapping `box` by IoU >= `min_iou`.
    int count(const cv::Rect& box, double min_iou) const;
};

/// Intersection over union of two boxes (0 when either is empty).
double box_iou(const cv::Rect& a, const cv::Rect& b);
/// The share of the smaller box that lies in both (0 when either is empty): a detection "covers" the truth
/// when either holds most of the other, whatever their sizes.
double overlap_of_smaller(const cv::Rect& a, const cv::Rect& b);

}  // namespace ers::recognition
