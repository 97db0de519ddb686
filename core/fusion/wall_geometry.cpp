#include "fusion/wall_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "fusion/camera_distance.hpp"
#include "fusion/obstacle_base.hpp"

namespace ers::fusion {

WallEstimate estimate_wall(const cv::Mat& frame, const cv::Rect& roi_in, const CameraIntrinsics& K,
                           const CameraPose& pose, double distance_m, const WallGeometryParams& params) {
    WallEstimate w;
    if (frame.empty() || !std::isfinite(distance_m) || distance_m <= 0) return w;
    const cv::Rect roi = roi_in & cv::Rect(0, 0, frame.cols, frame.rows);
    if (roi.area() <= 0) return w;
    const double uc = roi.x + roi.width / 2.0;
    if (roi.y > params.border_px) {
        cv::Mat grey = frame;
        if (frame.channels() == 3) cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
        // The top edge: the strongest horizontal edge around the ROI's top row.
        cv::Mat smooth;
        cv::GaussianBlur(grey, smooth, cv::Size(5, 5), 1.0);
        const int margin = roi.width / 5;
        const auto profile = vertical_gradient_profile(smooth, roi.x + margin, roi.x + roi.width - margin);
        const int reach = std::max(5, roi.height / 4);
        int best = -1;
        double best_g = 4.0;
        for (int y = std::max(1, roi.y - reach); y <= std::min(grey.rows - 2, roi.y + reach); ++y) {
            const double g = std::abs(profile[static_cast<std::size_t>(y)]);
            if (g > best_g) {
                best_g = g;
                best = y;
            }
        }
        if (best > params.border_px) {
            w.top_row_px = best + 0.5;
            if (auto p = point_on_vertical_plane(K, pose, uc, w.top_row_px, distance_m)) w.height_m = p->z();
        }
    }
    if (roi.x > params.border_px && roi.x + roi.width < frame.cols - params.border_px) {
        const double v = roi.y + roi.height / 2.0;
        auto left = point_on_vertical_plane(K, pose, roi.x, v, distance_m);
        auto right = point_on_vertical_plane(K, pose, roi.x + roi.width, v, distance_m);
        if (left && right) w.width_m = std::abs(left->y() - right->y());
    }
    return w;
}

}  // namespace ers::fusion
