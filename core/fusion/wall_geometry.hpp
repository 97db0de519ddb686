#pragma once
// Wall height and width where visible (issue 5): the wall's face is the vertical plane at the fused distance;
// its top edge (the strongest horizontal edge near the ROI's top, when the ROI does not touch the image's
// top) and its side edges lift to metres on that plane.
//   WallEstimate w = estimate_wall(grey, roi, K, pose, fused_distance_m);

#include <opencv2/core.hpp>

#include "common/camera.hpp"

namespace ers::fusion {

struct WallEstimate {
    double height_m = std::numeric_limits<double>::quiet_NaN();  // NaN: the top is out of view
    double width_m = std::numeric_limits<double>::quiet_NaN();   // NaN: a side runs out of the image
    double top_row_px = std::numeric_limits<double>::quiet_NaN();
};

struct WallGeometryParams {
    int border_px = 2;  // an ROI edge this close to the image border is "out of view"
};

WallEstimate estimate_wall(const cv::Mat& frame, const cv::Rect& roi, const CameraIntrinsics& K,
                           const CameraPose& pose, double distance_m, const WallGeometryParams& params = {});

}  // namespace ers::fusion
