#pragma once
// The paper's moving-object detector (section 2.2.3, Fig. 5): good features, pyramidal LK flow with a
// forward-backward check, polar K-means (flow_clusterer.hpp), the wider cluster as the object and its
// features' centroid as the object's centre. Corners are re-detected on every frame, as in the paper.
//   PaperTracker t(TrackerParams{.features = 300});  auto r = t.process(frame);
//
// Thread-safety: one thread per instance (it keeps the previous frame).

#include "tracking/klt_tracker.hpp"
#include "tracking/tracker.hpp"

namespace ers::tracking {

class PaperTracker : public Tracker {
  public:
    explicit PaperTracker(const TrackerParams& params);
    TrackResult process(const cv::Mat& frame) override;
    void reset() override;
    Method method() const override { return Method::Paper; }
    const TrackerParams& params() const override { return params_; }

  private:
    TrackerParams params_;
    KltTracker klt_;
    int frame_ = 0;
};

/// Grey CV_8UC1 view or conversion of a CV_8UC1 / CV_8UC3 (BGR) / CV_8UC4 frame; empty for anything else.
cv::Mat to_grey(const cv::Mat& frame);

/// Paper steps 3-8 on a flow field: clusters the vectors (labels each FlowVector's cluster and object flag)
/// and returns the object(s), ids 1.. in cluster order, centre = centroid of the object cluster's positions.
std::vector<TrackedObject> paper_objects(std::vector<FlowVector>& flow, const TrackerParams& params);

/// Object from a set of image positions: centroid, bounding box, count.
TrackedObject object_from_points(const std::vector<cv::Point2f>& points, int id);

}  // namespace ers::tracking
