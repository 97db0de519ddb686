#include "tracking/paper_tracker.hpp"

#include <chrono>
#include <opencv2/imgproc.hpp>

#include "tracking/flow_clusterer.hpp"

namespace ers::tracking {

cv::Mat to_grey(const cv::Mat& frame) {
    if (frame.empty() || frame.depth() != CV_8U) return {};
    if (frame.channels() == 1) return frame;
    cv::Mat grey;
    if (frame.channels() == 3)
        cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
    else if (frame.channels() == 4)
        cv::cvtColor(frame, grey, cv::COLOR_BGRA2GRAY);
    return grey;
}

TrackedObject object_from_points(const std::vector<cv::Point2f>& points, int id) {
    TrackedObject o;
    o.id = id;
    o.features = static_cast<int>(points.size());
    if (points.empty()) return o;
    cv::Point2f sum(0, 0);
    float x0 = points[0].x, y0 = points[0].y, x1 = x0, y1 = y0;
    for (const auto& p : points) {
        sum += p;
        x0 = std::min(x0, p.x), y0 = std::min(y0, p.y);
        x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
    }
    o.centre = sum * (1.0f / static_cast<float>(points.size()));
    o.bbox = cv::Rect(cv::Point(static_cast<int>(std::floor(x0)), static_cast<int>(std::floor(y0))),
                      cv::Point(static_cast<int>(std::ceil(x1)) + 1, static_cast<int>(std::ceil(y1)) + 1));
    return o;
}

std::vector<TrackedObject> paper_objects(std::vector<FlowVector>& flow, const TrackerParams& params) {
    std::vector<cv::Point2f> displacements;
    displacements.reserve(flow.size());
    for (const auto& f : flow) displacements.push_back(f.to - f.from);
    FlowClusters clusters = cluster_flow(displacements, params);
    for (std::size_t i = 0; i < flow.size(); ++i) {
        flow[i].cluster = clusters.labels.empty() ? -1 : clusters.labels[i];
        flow[i].object = false;
    }
    std::vector<TrackedObject> objects;
    int rank = 1;
    for (int c : clusters.object_clusters) {
        std::vector<cv::Point2f> points;
        cv::Point2f motion(0, 0);
        for (auto& f : flow) {
            if (f.cluster != c) continue;
            f.object = true;
            points.push_back(f.to);
            motion += f.to - f.from;
        }
        TrackedObject o = object_from_points(points, rank++);
        if (o.features > 0) o.velocity = motion * (1.0f / static_cast<float>(o.features));
        objects.push_back(o);
    }
    return objects;
}

PaperTracker::PaperTracker(const TrackerParams& params) : params_(params), klt_(params) {}

void PaperTracker::reset() {
    klt_.reset();
    frame_ = 0;
}

TrackResult PaperTracker::process(const cv::Mat& frame) {
    const auto t0 = std::chrono::steady_clock::now();
    TrackResult result;
    result.frame = frame_++;
    cv::Mat grey = to_grey(frame);
    if (grey.empty()) {
        klt_.reset();
    } else {
        auto vectors = klt_.track(grey, /*reuse=*/false);
        result.flow.reserve(vectors.size());
        for (const auto& v : vectors) result.flow.push_back({v.from, v.to, -1, false});
        result.objects = paper_objects(result.flow, params_);
        result.moving_object = !result.objects.empty();
    }
    result.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return result;
}

}  // namespace ers::tracking
