#include "tracking/tracker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "common/camera.hpp"
#include "tracking/egomotion_tracker.hpp"
#include "tracking/paper_tracker.hpp"

namespace ers::tracking {

Tracker::~Tracker() = default;

const char* to_string(Method method) {
    switch (method) {
        case Method::Paper:
            return "paper";
        case Method::EgoMotion:
            return "egomotion";
    }
    return "paper";
}

Result<Method> method_from_string(const std::string& text) {
    if (text == "paper") return Method::Paper;
    if (text == "egomotion" || text == "ego-motion") return Method::EgoMotion;
    return Error{"unknown tracking method '" + text + "' (paper or egomotion)", "--method"};
}

Status validate(const TrackerParams& p) {
    auto bad = [](const char* field, const std::string& why) { return Error{why, field}; };
    if (p.features < 1 || p.features > 20000) return bad("features", "must be in 1..20000");
    if (p.clusters < 2 || p.clusters > 16) return bad("clusters", "must be in 2..16");
    if (p.quality_level <= 0 || p.quality_level >= 1) return bad("quality_level", "must be in (0, 1)");
    if (p.min_distance_px < 0) return bad("min_distance_px", "must be >= 0");
    if (p.block_size < 2) return bad("block_size", "must be >= 2");
    if (p.lk_window_px < 3) return bad("lk_window_px", "must be >= 3");
    if (p.lk_levels < 0 || p.lk_levels > 8) return bad("lk_levels", "must be in 0..8");
    if (p.fb_levels < 0 || p.fb_levels > 8) return bad("fb_levels", "must be in 0..8");
    if (p.fb_skip_px < 0) return bad("fb_skip_px", "must be >= 0");
    if (p.fb_residual_px < 0) return bad("fb_residual_px", "must be >= 0");
    if (p.top_up_cell_px < 0) return bad("top_up_cell_px", "must be >= 0");
    if (p.top_up_cell_min_lost < 1) return bad("top_up_cell_min_lost", "must be >= 1");
    if (p.top_up_detector < 0 || p.top_up_detector > 1) return bad("top_up_detector", "must be 0 or 1");
    if (p.top_up_loss_fraction < 0 || p.top_up_loss_fraction >= 1)
        return bad("top_up_loss_fraction", "must be in [0, 1)");
    if (p.lk_iterations < 1) return bad("lk_iterations", "must be >= 1");
    if (p.fb_max_error_px <= 0) return bad("fb_max_error_px", "must be > 0");
    if (p.angle_weight < 0) return bad("angle_weight", "must be >= 0");
    if (p.merge_distance < 0) return bad("merge_distance", "must be >= 0");
    if (p.kmeans_iterations < 1) return bad("kmeans_iterations", "must be >= 1");
    if (p.background_model < 0 || p.background_model > 4) return bad("background_model", "must be in 0..4");
    if (p.camera_height_m <= 0) return bad("camera_height_m", "must be > 0");
    if (p.camera_max_translation_m < 0) return bad("camera_max_translation_m", "must be >= 0");
    if (p.camera_hfov_deg <= 1 || p.camera_hfov_deg >= 179)
        return bad("camera_hfov_deg", "must be in (1, 179)");
    if (p.background_solver < 0 || p.background_solver > 4)
        return bad("background_solver", "must be in 0..4");
    if (p.carry_min_members < 1) return bad("carry_min_members", "must be >= 1");
    if (p.ransac_threshold_px <= 0) return bad("ransac_threshold_px", "must be > 0");
    if (p.residual_min_px <= 0) return bad("residual_min_px", "must be > 0");
    if (p.residual_noise_factor < 0) return bad("residual_noise_factor", "must be >= 0");
    if (p.residual_structure_radius < 0) return bad("residual_structure_radius", "must be >= 0");
    if (p.mover_memory_frames < 1) return bad("mover_memory_frames", "must be >= 1");
    if (p.mover_streak < 1) return bad("mover_streak", "must be >= 1");
    if (p.group_radius_px <= 0) return bad("group_radius_px", "must be > 0");
    if (p.min_object_features < 1) return bad("min_object_features", "must be >= 1");
    if (p.max_missed_frames < 0) return bad("max_missed_frames", "must be >= 0");
    if (p.confirm_frames < 1) return bad("confirm_frames", "must be >= 1");
    if (p.velocity_noise < 0) return bad("velocity_noise", "must be >= 0");
    if (p.gate_px <= 0) return bad("gate_px", "must be > 0");
    if (p.egomotion_min_eigen < 0) return bad("egomotion_min_eigen", "must be >= 0");
    if (p.egomotion_lk_levels < -1 || p.egomotion_lk_levels > 8)
        return bad("egomotion_lk_levels", "must be in -1..8");
    if (p.lk_min_eigen < 0) return bad("lk_min_eigen", "must be >= 0");
    if (p.top_up_interval < 1) return bad("top_up_interval", "must be >= 1");
    if (p.top_up_fraction < 0 || p.top_up_fraction > 1) return bad("top_up_fraction", "must be in [0, 1]");
    if (p.background_history_weight < 0) return bad("background_history_weight", "must be >= 0");
    if (p.background_history_cap < 0) return bad("background_history_cap", "must be >= 0");
    if (p.residual_window < 0 || p.residual_window > 16) return bad("residual_window", "must be in 0..16");
    if (p.change_cell_px < 0 || p.change_cell_px > 32) return bad("change_cell_px", "must be in 0..32");
    if (p.change_radius < 0 || p.change_radius > 8) return bad("change_radius", "must be in 0..8");
    if (p.change_dilate < 0 || p.change_dilate > 8) return bad("change_dilate", "must be in 0..8");
    if (p.change_blob_cell_px < 1 || p.change_blob_cell_px > 64)
        return bad("change_blob_cell_px", "must be in 1..64");
    if (p.residual_window_min_px <= 0) return bad("residual_window_min_px", "must be > 0");
    if (p.report_coasting_frames < 0) return bad("report_coasting_frames", "must be >= 0");
    if (p.group_min_mover_share < 0 || p.group_min_mover_share > 1)
        return bad("group_min_mover_share", "must be in [0, 1]");
    if (p.coast_min_hits < 1) return bad("coast_min_hits", "must be >= 1");
    if (p.part_extent_shrink < 0 || p.part_extent_shrink > 1)
        return bad("part_extent_shrink", "must be in [0, 1]");
    if (p.motion_split_x_quantile < 0 || p.motion_split_x_quantile >= 0.5)
        return bad("motion_split_x_quantile", "must be in [0, 0.5)");
    if (p.motion_split_frames < 0) return bad("motion_split_frames", "must be >= 0");
    return {};
}

Status set_param(TrackerParams& p, const std::string& name, double v) {
    const int i = static_cast<int>(std::lround(v));
#define ERS_PARAM(field, expr) \
    if (name == #field) {      \
        p.field = expr;        \
        return validate(p);    \
    }
    ERS_PARAM(features, i)
    ERS_PARAM(quality_level, v)
    ERS_PARAM(min_distance_px, v)
    ERS_PARAM(block_size, i)
    ERS_PARAM(lk_window_px, i)
    ERS_PARAM(lk_levels, i)
    ERS_PARAM(fb_max_error_px, v)
    ERS_PARAM(fb_levels, i)
    ERS_PARAM(fb_skip_px, v)
    ERS_PARAM(fb_residual_px, v)
    ERS_PARAM(top_up_loss_fraction, v)
    ERS_PARAM(top_up_cell_px, i)
    ERS_PARAM(top_up_cell_min_lost, i)
    ERS_PARAM(top_up_detector, i)
    ERS_PARAM(predict_fresh_from_background, v != 0)
    ERS_PARAM(lk_iterations, i)
    ERS_PARAM(predict_flow, v != 0)
    ERS_PARAM(lk_min_eigen, v)
    ERS_PARAM(gain_compensation, v != 0)
    ERS_PARAM(clusters, i)
    ERS_PARAM(angle_weight, v)
    ERS_PARAM(merge_distance, v)
    ERS_PARAM(min_cluster_features, i)
    ERS_PARAM(kmeans_iterations, i)
    ERS_PARAM(background_model, i)
    ERS_PARAM(background_solver, i)
    ERS_PARAM(camera_hfov_deg, v)
    ERS_PARAM(camera_height_m, v)
    ERS_PARAM(camera_pitch_deg, v)
    ERS_PARAM(camera_max_translation_m, v)
    ERS_PARAM(background_refit, v != 0)
    ERS_PARAM(ransac_threshold_px, v)
    ERS_PARAM(residual_min_px, v)
    ERS_PARAM(residual_noise_factor, v)
    ERS_PARAM(residual_structure_radius, i)
    ERS_PARAM(egomotion_min_eigen, v)
    ERS_PARAM(egomotion_lk_levels, i)
    ERS_PARAM(background_excludes_movers, v != 0)
    ERS_PARAM(mover_memory_frames, i)
    ERS_PARAM(mover_min_isotropy, v)
    ERS_PARAM(mover_streak, i)
    ERS_PARAM(group_radius_px, v)
    ERS_PARAM(min_object_features, i)
    ERS_PARAM(group_min_mover_share, v)
    ERS_PARAM(shadow_max_achromatic, v)
    ERS_PARAM(max_missed_frames, i)
    ERS_PARAM(confirm_frames, i)
    ERS_PARAM(gate_px, v)
    ERS_PARAM(report_filtered_centre, v != 0)
    ERS_PARAM(process_noise, v)
    ERS_PARAM(measurement_noise, v)
    ERS_PARAM(velocity_noise, v)
    ERS_PARAM(reuse_features, v != 0)
    ERS_PARAM(top_up_fraction, v)
    ERS_PARAM(top_up_interval, i)
    ERS_PARAM(top_up_masked, v != 0)
    ERS_PARAM(dense_region_features, i)
    ERS_PARAM(dense_region_margin_px, v)
    ERS_PARAM(background_history_weight, v)
    ERS_PARAM(background_history_cap, i)
    ERS_PARAM(residual_window, i)
    ERS_PARAM(residual_window_min_px, v)
    ERS_PARAM(report_coasting_frames, i)
    ERS_PARAM(coast_min_hits, i)
    ERS_PARAM(id_handover, v != 0)
    ERS_PARAM(coast_hidden_by_detected, v != 0)
    ERS_PARAM(hold_parts, v != 0)
    ERS_PARAM(part_extent_shrink, v)
    ERS_PARAM(part_max_box_share, v)
    ERS_PARAM(background_max_change_px, v)
    ERS_PARAM(background_prior_min_share, v)
    ERS_PARAM(background_excludes_boxes_px, v)
    ERS_PARAM(shadow_rescue_max_achromatic, v)
    ERS_PARAM(kalman_ego_compensation, v != 0)
    ERS_PARAM(group_split_min_px, v)
    ERS_PARAM(group_split_min_share, v)
    ERS_PARAM(background_cell_px, i)
    ERS_PARAM(background_max_yaw_px, v)
    ERS_PARAM(background_yaw_mean_frames, i)
    ERS_PARAM(group_split_x_aspect, v)
    ERS_PARAM(group_split_x_share, v)
    ERS_PARAM(group_split_x_min_height, v)
    ERS_PARAM(shadow_floor_warp, v != 0)
    ERS_PARAM(shadow_max_brightness, v)
    ERS_PARAM(gyro_shadow_max_brightness, v)
    ERS_PARAM(shadow_brightness_min_px, v)
    ERS_PARAM(shadow_brightness_max_depth_m, v)
    ERS_PARAM(expansion_radius_px, v)
    ERS_PARAM(expansion_frames, i)
    ERS_PARAM(expansion_min_scale, v)
    ERS_PARAM(expansion_max_scale, v)
    ERS_PARAM(expansion_min_px, v)
    ERS_PARAM(expansion_min_fit, v)
    ERS_PARAM(expansion_centre, v)
    ERS_PARAM(expansion_min_corners, i)
    ERS_PARAM(expansion_inlier_px, v)
    ERS_PARAM(expansion_seeds_only, v != 0)
    ERS_PARAM(expansion_skip_detected, v != 0)
    ERS_PARAM(expansion_min_depth_m, v)
    ERS_PARAM(residual_parallax_m, v)
    ERS_PARAM(gyro_residual_parallax_m, v)
    ERS_PARAM(shadow_gain_tolerance, v)
    ERS_PARAM(detection_medoid_centre, v != 0)
    ERS_PARAM(change_cell_px, i)
    ERS_PARAM(change_radius, i)
    ERS_PARAM(change_min, v)
    ERS_PARAM(change_min_std, v)
    ERS_PARAM(change_dilate, i)
    ERS_PARAM(change_min_share, v)
    ERS_PARAM(change_split, v != 0)
    ERS_PARAM(change_full_frame, v != 0)
    ERS_PARAM(change_centre, v != 0)
    ERS_PARAM(change_split_side_by_side, v != 0)
    ERS_PARAM(change_split_min_aspect, v)
    ERS_PARAM(change_gap, i)
    ERS_PARAM(change_split_min_share, v)
    ERS_PARAM(change_blob_frames, i)
    ERS_PARAM(change_blob_cell_px, i)
    ERS_PARAM(change_blob_min, v)
    ERS_PARAM(change_blob_min_cells, i)
    ERS_PARAM(change_blob_min_movers, i)
    ERS_PARAM(change_blob_near_px, v)
    ERS_PARAM(change_blob_coasting, v != 0)
    ERS_PARAM(change_blob_min_age, i)
    ERS_PARAM(remnant_window_frames, i)
    ERS_PARAM(remnant_max_share, v)
    ERS_PARAM(remnant_max_features, i)
    ERS_PARAM(remnant_low_share, v)
    ERS_PARAM(remnant_alone, v != 0)
    ERS_PARAM(motion_split_min_px, v)
    ERS_PARAM(motion_split_relative, v)
    ERS_PARAM(motion_split_min_share, v)
    ERS_PARAM(motion_split_history, v != 0)
    ERS_PARAM(motion_split_min_features, i)
    ERS_PARAM(motion_split_x_quantile, v)
    ERS_PARAM(motion_split_shadow_test, v != 0)
    ERS_PARAM(motion_split_frames, i)
    ERS_PARAM(motion_split_lead_px, v)
    ERS_PARAM(motion_split_persist_frames, i)
    ERS_PARAM(still_small_max_features, i)
    ERS_PARAM(still_small_max_change, v)
    ERS_PARAM(still_small_frames, i)
    ERS_PARAM(still_small_min_frames, i)
    ERS_PARAM(still_small_apart_px, v)
    ERS_PARAM(still_small_young_age, i)
    ERS_PARAM(still_small_young_max_depth_m, v)
    ERS_PARAM(upright_centre_band, v)
    ERS_PARAM(upright_centre_min_features, i)
    ERS_PARAM(upright_centre_margin_px, v)
    ERS_PARAM(still_slow_max_residual_px, v)
    ERS_PARAM(still_slow_max_age, i)
    ERS_PARAM(coast_min_moving, i)
    ERS_PARAM(coast_moving_factor, v)
    ERS_PARAM(coast_moving_margin_px, v)
    ERS_PARAM(feet_below_share, v)
    ERS_PARAM(feet_top_share, v)
    ERS_PARAM(feet_x_share, v)
    ERS_PARAM(below_part_max_dv_px, v)
    ERS_PARAM(below_part_tol_px, v)
    ERS_PARAM(below_part_min_aspect, v)
    ERS_PARAM(centre_in_box, v != 0)
    ERS_PARAM(own_split_min_members, i)
    ERS_PARAM(own_split_min_frames, i)
    ERS_PARAM(own_split_motion_weight, v)
    ERS_PARAM(own_split_x_quantile, v)
    ERS_PARAM(floor_split_min_dy_px, v)
    ERS_PARAM(floor_split_bottom_quantile, v)
    ERS_PARAM(floor_split_persist_frames, i)
    ERS_PARAM(floor_split_top_test, v != 0)
    ERS_PARAM(floor_split_shadow_test, v != 0)
    ERS_PARAM(floor_split_max_aspect, v)
    ERS_PARAM(floor_split_min_part_features, i)
    ERS_PARAM(band_centre_share, v)
    ERS_PARAM(band_centre_min_features, i)
    ERS_PARAM(band_centre_overhang, v)
    ERS_PARAM(band_centre_beside, v != 0)
    ERS_PARAM(band_centre_min_aspect, v)
    ERS_PARAM(floor_group_min_features, i)
    ERS_PARAM(floor_group_max_depth_m, v)
    ERS_PARAM(floor_group_tracked_share, v)
    ERS_PARAM(small_persist_min_features, i)
    ERS_PARAM(small_persist_min_depth_m, v)
    ERS_PARAM(shadow_upright_aspect, v)
    ERS_PARAM(feet_min_aspect, v)
    ERS_PARAM(background_max_lateral_m, v)
    ERS_PARAM(gyro_weight, v)
    ERS_PARAM(gyro_sample, i)
    ERS_PARAM(gyro_pitch_weight, v)
    ERS_PARAM(gyro_refit, v)
    ERS_PARAM(gyro_residual_max_px, v)
    ERS_PARAM(gyro_residual_window_max_px, v)
    ERS_PARAM(gyro_group_coherence_px, v)
    ERS_PARAM(gyro_median_centre, v != 0)
    ERS_PARAM(residual_max_px, v)
    ERS_PARAM(residual_window_max_px, v)
    ERS_PARAM(gyro_sigma_weight, v)
    ERS_PARAM(gyro_pitch_min_share, v)
    ERS_PARAM(background_yaw_sequential, v != 0)
    ERS_PARAM(background_yaw_min_share, v)
    ERS_PARAM(background_cell_cap, i)
    ERS_PARAM(background_veteran_frames, i)
    ERS_PARAM(carry_members, i)
    ERS_PARAM(carry_min_members, i)
    ERS_PARAM(carry_overlap, v)
    ERS_PARAM(carry_moving_factor, v)
    ERS_PARAM(carry_prune_frames, i)
    ERS_PARAM(carry_window_factor, v)
    ERS_PARAM(carry_moving_rule, i)
    ERS_PARAM(carry_max_spread, v)
    ERS_PARAM(carry_min_spread_px, v)
    ERS_PARAM(carry_report_frames, i)
    ERS_PARAM(carry_quiet, v != 0)
    ERS_PARAM(carry_member_coherence_px, v)
    ERS_PARAM(carry_restart_px, v)
    ERS_PARAM(carry_merge_coherence_px, v)
    ERS_PARAM(carry_accumulate, v != 0)
    ERS_PARAM(carry_augment, v != 0)
    ERS_PARAM(carry_fragments, i)
    ERS_PARAM(carry_merge_gap_px, v)
    ERS_PARAM(carry_min_hits, i)
    ERS_PARAM(carry_still, v != 0)
    ERS_PARAM(detection_median_centre, v != 0)
    ERS_PARAM(group_coherence_px, v)
    ERS_PARAM(group_coherence_share, v)
    ERS_PARAM(group_coherence_frames, i)
    ERS_PARAM(group_split_history, v != 0)
    ERS_PARAM(group_split_drop_slow, v)
    ERS_PARAM(group_split_relative, v)
    ERS_PARAM(group_min_straightness, v)
    ERS_PARAM(mover_min_straightness, v)
    ERS_PARAM(group_straightness_frames, i)
    ERS_PARAM(group_split_keep_apart, v != 0)
    ERS_PARAM(group_split_same_top_up, v != 0)
    ERS_PARAM(group_split_min_angle_deg, v)
    ERS_PARAM(local_noise_radius_px, v)
    ERS_PARAM(local_noise_min_corners, i)
    ERS_PARAM(local_noise_streak, i)
#undef ERS_PARAM
    return Error{"unknown tracker parameter", name};
}

Status set_params(TrackerParams& p, const std::string& list) {
    for (std::size_t pos = 0; !list.empty() && pos <= list.size();) {
        const std::size_t comma = list.find(',', pos);
        const std::string kv = list.substr(pos, comma - pos);
        const std::size_t eq = kv.find('=');
        char* end = nullptr;
        const double v = eq == std::string::npos ? 0.0 : std::strtod(kv.c_str() + eq + 1, &end);
        if (eq == std::string::npos || end == kv.c_str() + eq + 1 || *end != '\0')
            return Error{"expected name=value, got '" + kv + "'", ""};
        if (auto st = set_param(p, kv.substr(0, eq), v); !st) return st;
        if (comma == std::string::npos) break;
        pos = comma + 1;
    }
    return {};
}

cv::Matx33d gyro_rotation(const std::vector<Telemetry>& samples, double t0, double t1) {
    if (samples.empty() || !(t1 > t0)) return cv::Matx33d::eye();
    // The newest sample at or before t (else the first): its rates hold until the next sample.
    auto at = [&](double t) {
        std::size_t k = 0;
        while (k + 1 < samples.size() && samples[k + 1].t <= t) ++k;
        return k;
    };
    auto finite = [](double v) { return std::isfinite(v) ? v : 0.0; };
    const std::size_t first = at(t0);
    const Telemetry& base = samples[first];
    CameraPose a;
    const double lead = std::max(0.0, t0 - base.t);
    a.roll = finite(base.roll) + finite(base.gyro_rad_s[0]) * lead;
    a.pitch = finite(base.pitch) + finite(base.gyro_rad_s[1]) * lead;
    a.yaw = finite(base.yaw) + finite(base.gyro_rad_s[2]) * lead;
    CameraPose b = a;
    for (std::size_t k = first; k < samples.size() && samples[k].t < t1; ++k) {
        const double from = std::max(t0, k == first ? t0 : samples[k].t);
        const double to = k + 1 < samples.size() ? std::min(t1, samples[k + 1].t) : t1;
        if (to <= from) continue;
        b.roll += finite(samples[k].gyro_rad_s[0]) * (to - from);
        b.pitch += finite(samples[k].gyro_rad_s[1]) * (to - from);
        b.yaw += finite(samples[k].gyro_rad_s[2]) * (to - from);
    }
    const Eigen::Matrix3d r = b.world_from_camera().transpose() * a.world_from_camera();
    cv::Matx33d out;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) out(i, j) = r(i, j);
    return out;
}

std::unique_ptr<Tracker> make_tracker(Method method, const TrackerParams& params) {
    TrackerParams p = params;
    p.features = std::clamp(p.features, 1, 20000);
    p.clusters = std::clamp(p.clusters, 2, 16);
    if (method == Method::Paper) return std::make_unique<PaperTracker>(p);
    return std::make_unique<EgoMotionTracker>(p);
}

}  // namespace ers::tracking
