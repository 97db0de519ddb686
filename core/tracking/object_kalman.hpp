#pragma once
// Following moving objects over time (beyond the paper): a constant-velocity Kalman filter per object on its
// image centre, and a track set that predicts every track, assigns this frame's detections to them
// (Hungarian, gated by distance), confirms new tracks and lets unseen ones coast a few frames so ids survive
// occlusion.
//   ObjectTrackSet tracks(params);   auto reported = tracks.update(detections);
//
// Thread-safety: plain value types; one thread per instance.

#include <Eigen/Core>
#include <vector>

#include "tracking/tracker.hpp"

namespace ers::tracking {

/// State [x, y, vx, vy] in pixels and pixels per frame; one predict() per frame.
class ConstantVelocityKalman {
  public:
    /// Starts at `centre` with zero velocity. Noises: acceleration (px/frame^2)^2, measurement px^2.
    ConstantVelocityKalman(const cv::Point2f& centre, double process_noise, double measurement_noise);
    void predict();
    void update(const cv::Point2f& measured_centre);
    /// Update with the centre and a measured image velocity (px/frame, noise in (px/frame)^2): the median
    /// flow of the object's features, which stays right while an occluder eats into the object and its
    /// centroid slows down.
    void update(const cv::Point2f& measured_centre, const cv::Point2f& velocity, double velocity_noise);
    void set_velocity(const cv::Point2f& velocity);
    /// Moves the position by `d` (pixels), e.g. by the camera's own motion; covariance unchanged.
    void shift(const cv::Point2f& d);
    cv::Point2f position() const { return {static_cast<float>(x_(0)), static_cast<float>(x_(1))}; }
    cv::Point2f velocity() const { return {static_cast<float>(x_(2)), static_cast<float>(x_(3))}; }
    /// Position uncertainty (trace of the 2x2 position covariance), px^2.
    double position_variance() const { return P_(0, 0) + P_(1, 1); }

  private:
    Eigen::Vector4d x_;
    Eigen::Matrix4d P_;
    double q_, r_;
};

/// One frame's detection: a group of residual movers.
struct ObjectDetection {
    cv::Point2f centre;  // centroid of the group's features (pixels)
    cv::Rect bbox;
    int features = 0;
    cv::Point2f velocity{};     // median flow of its features (px/frame)
    bool has_velocity = false;  // ... when measured
    int track_key = -1;         // >= 0: belongs to the track with this key (ObjectTrackSet::keys()), no
                                // assignment (TrackerParams::carry_members: it holds that track's corners)
    bool carried = false;       // ... measured from the track's own corners while no group was found: the
                                // filter is updated, but it is no hit (the track counts as missed)
    bool still = false;         // ... from corners that do not move: reported as a coasting track is
};

class ObjectTrackSet {
  public:
    explicit ObjectTrackSet(const TrackerParams& params);
    /// Predicts, assigns and updates; returns the confirmed tracks that were detected in this frame, with
    /// their stable ids (the Kalman position as centre, the detection's box and feature count), then
    /// (TrackerParams::report_coasting_frames > 0) the confirmed ones missed for at most that many frames
    /// at their prediction, with the last box moved along. The
    /// assignment for each detection (index into the returned list, or -1) goes to `detection_to_object`.
    /// `detection_to_key` (may be null) gets each detection's track key; tracks whose key is in `quiet`
    /// are not reported while coasting.
    std::vector<TrackedObject> update(const std::vector<ObjectDetection>& detections,
                                      std::vector<int>* detection_to_object = nullptr,
                                      std::vector<int>* detection_to_key = nullptr,
                                      const std::vector<int>* quiet = nullptr);
    /// Keys of the live tracks (stable for a track's life, tentative tracks too) and whether confirmed.
    std::vector<std::pair<int, bool>> keys() const;
    void reset();
    /// Moves every track's position (and its last box) by where `motion` carries it: the background's
    /// image motion since the last update (TrackerParams::kalman_ego_compensation), so the filters'
    /// velocities are the objects' own motion and a coasting object follows the camera's sway.
    template <class Motion>
    void warp(const Motion& motion) {
        for (auto& t : tracks_) {
            const cv::Point2f p = t.filter.position();
            const cv::Point2f d = motion(p) - p;
            t.filter.shift(d);
            t.updated_at += d;
            t.extent += cv::Point(cvRound(d.x), cvRound(d.y));
        }
    }
    /// Tracks alive (confirmed or not, seen or coasting).
    int alive() const { return static_cast<int>(tracks_.size()); }

  private:
    struct Track {
        int id = 0;
        int key = 0;
        ConstantVelocityKalman filter;
        int hits = 0;    // frames with a detection
        int missed = 0;  // consecutive frames without one
        int age = 0;     // frames since it was created
        bool confirmed = false;
        int first_reported_age = -1;
        cv::Rect bbox;  // the last detection's box
        int features = 0;
        cv::Point2f updated_at;  // the filter's position after that detection (moved along by warp())
        bool carried = false;    // this frame's measurement came from its own corners (no group)
        bool still = false;      // ... that do not move
        bool retired = false;    // its id went to a re-formed track (id_handover): gone at the next update
        cv::Rect extent{};       // its recent boxes' union, at updated_at (TrackerParams::hold_parts)
    };
    // Moves t.extent on by the detection's own motion (its median flow; else the filter's move since its
    // last update, which a part lost or found makes jump) and joins this frame's box to it. Call after the
    // filter's update, before updated_at moves on.
    static void note_extent(Track& t, const ObjectDetection& d, double shrink);
    TrackerParams params_;
    std::vector<Track> tracks_;
    int next_id_ = 1;
    int next_key_ = 1;
};

}  // namespace ers::tracking
