#include "fusion/obstacle_fusion.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace ers::fusion {

ObstacleFusion::ObstacleFusion(ObstacleFusionParams params)
    : params_(params), filter_(params.distance), decision_(params.decision) {}

void ObstacleFusion::reset() {
    filter_.reset();
    decision_.reset();
    track_class_ = ObstacleClass::None;
    frames_without_ = 0;
    has_smoothed_ = false;
    smoothed_ = ObstacleGeometry{};
}

namespace {
double smooth(double old_value, double new_value, double w, bool has_old) {
    if (!std::isfinite(new_value)) return has_old ? old_value : new_value;
    if (!has_old || !std::isfinite(old_value)) return new_value;
    return (1.0 - w) * old_value + w * new_value;
}
}  // namespace

ObstacleFusionOutput ObstacleFusion::update(const ObstacleFusionInput& in) {
    ObstacleFusionOutput out;
    Verdict& v = out.verdict;
    const bool present = in.detected && in.cls != ObstacleClass::None && in.roi.area() > 0;
    v.cls = present ? in.cls : ObstacleClass::None;
    v.climbable = v.cls == ObstacleClass::Stairs || v.cls == ObstacleClass::Slope;
    const CameraPose pose = camera_pose(in.mount, in.latest_telemetry);
    const cv::Rect roi = in.roi & cv::Rect(0, 0, in.frame.cols, in.frame.rows);

    if (!in.enabled) {
        out.command = decision_.update(v, FreeSide::Unknown, false);
        return out;
    }
    cv::Mat grey;
    if (!in.frame.empty()) {
        if (in.frame.channels() == 3)
            cv::cvtColor(in.frame, grey, cv::COLOR_BGR2GRAY);
        else
            grey = in.frame;
    }

    if (present) {
        if (in.cls != track_class_) {
            filter_.reset();
            has_smoothed_ = false;
            smoothed_ = ObstacleGeometry{};
            track_class_ = in.cls;
        }
        frames_without_ = 0;
    } else if (++frames_without_ > params_.forget_after_frames) {
        filter_.reset();
        has_smoothed_ = false;
        smoothed_ = ObstacleGeometry{};
        track_class_ = ObstacleClass::None;
    }

    double base_row = NAN;
    if (present && !grey.empty()) {
        base_row = find_base_row(grey, roi, params_.base);
        if (!std::isfinite(base_row)) base_row = roi.y + roi.height;
        if (params_.use_camera) {
            DistanceMeasurement m =
                ground_plane_distance(in.intrinsics, pose, roi.x + roi.width / 2.0, base_row, params_.ground);
            out.measurements.push_back(m);
        }
    }
    // The range sensors look straight ahead at their own height: they see a wall's face, but on stairs and
    // slopes they meet a higher step or the ramp's surface, so there they feed the geometry, not the
    // distance.
    const Telemetry* latest = in.telemetry.empty() ? in.latest_telemetry : &in.telemetry.back();
    if (params_.use_range_sensors && (!present || in.cls == ObstacleClass::Wall)) {
        for (const Telemetry& s : in.telemetry) {
            out.measurements.push_back({DistanceSource::Ultrasonic, s.ultrasonic_m, kNaN});
            out.measurements.push_back({DistanceSource::Infrared, s.infrared_m, kNaN});
        }
    }
    if (present) {
        v.distance = filter_.update(in.t, out.measurements);
    } else {
        v.distance = FusedDistance{};
    }

    ObstacleGeometry g;
    g.base_row_px = base_row;
    const double d = v.distance.valid ? v.distance.distance_m : kNaN;
    if (present && std::isfinite(d) && !grey.empty()) {
        if (in.cls == ObstacleClass::Stairs) {
            const StairEstimate s = estimate_stairs(grey, roi, in.intrinsics, pose, d, params_.stairs);
            if (s.ok) {
                g.riser_m = s.riser_m;
                g.tread_m = s.tread_m;
                g.steps = s.steps;
                g.width_m = s.width_m;
            }
        } else if (in.cls == ObstacleClass::Slope) {
            const SlopeEstimate s = estimate_slope(d, latest ? latest->ultrasonic_m : kNaN,
                                                   latest ? latest->infrared_m : kNaN, params_.slope);
            if (s.ok) g.slope_deg = s.angle_deg;
        } else if (in.cls == ObstacleClass::Wall) {
            const WallEstimate w = estimate_wall(grey, roi, in.intrinsics, pose, d, params_.wall);
            g.height_m = w.height_m;
            g.width_m = w.width_m;
        }
    }
    const double w = params_.geometry_smoothing;
    smoothed_.riser_m = smooth(smoothed_.riser_m, g.riser_m, w, has_smoothed_);
    smoothed_.tread_m = smooth(smoothed_.tread_m, g.tread_m, w, has_smoothed_);
    smoothed_.width_m = smooth(smoothed_.width_m, g.width_m, w, has_smoothed_);
    smoothed_.slope_deg = smooth(smoothed_.slope_deg, g.slope_deg, w, has_smoothed_);
    smoothed_.height_m = smooth(smoothed_.height_m, g.height_m, w, has_smoothed_);
    if (g.steps > 0) smoothed_.steps = g.steps;
    smoothed_.base_row_px = g.base_row_px;
    if (present) has_smoothed_ = true;
    if (present) {
        v.geometry = smoothed_;
        if (in.cls == ObstacleClass::Stairs && std::isfinite(v.geometry.riser_m) && v.geometry.steps > 0)
            v.geometry.height_m = v.geometry.riser_m * v.geometry.steps;
    } else {
        v.geometry = ObstacleGeometry{};
    }

    // Which side is free: away from the side the obstacle's ROI leans to.
    if (present) {
        const double centre = roi.x + roi.width / 2.0;
        out.free_side = centre > in.intrinsics.cx ? FreeSide::Left : FreeSide::Right;
    }
    for (const cv::Rect& box : in.movers) {
        const auto foot =
            point_on_horizontal_plane(in.intrinsics, pose, box.x + box.width / 2.0, box.y + box.height, 0.0);
        if (foot && foot->x() > 0 && foot->x() < params_.decision.mover_stop_distance_m &&
            std::abs(foot->y()) < params_.corridor_half_width_m)
            out.mover_in_path = true;
    }
    out.command = decision_.update(v, out.free_side, out.mover_in_path);
    return out;
}

}  // namespace ers::fusion
