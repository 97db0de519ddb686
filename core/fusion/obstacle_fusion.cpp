#include "fusion/obstacle_fusion.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <opencv2/imgproc.hpp>

namespace ers::fusion {

bool set_fusion_switch(ObstacleFusionParams& p, const std::string& name, bool on) {
    if (name == "stairs_over_slope") return p.stairs_over_slope = on, true;
    if (name == "slope_over_stairs") return p.slope_over_stairs = on, true;
    if (name == "box_floor_point") return p.box_floor_point_walk_m = on ? 0.15 : 0.0, true;
    // The box base's floor-line test (BoxBaseParams::line_gap_px; off: the search before session 20).
    if (name == "box_line_test") return p.box_base.line_gap_px = on ? BoxBaseParams{}.line_gap_px : 0, true;
    // The box base's shadow test (BoxBaseParams::shadow_max_ratio; off: 0, the default and the search
    // before session 22).
    if (name == "box_shadow_test") return p.box_base.shadow_max_ratio = on ? 0.85 : 0.0, true;
    if (name == "drop_ambiguous_stair_fits") return p.drop_ambiguous_stair_fits = on, true;
    if (name == "drop_stair_fits_on_bound") return p.drop_stair_fits_on_bound = on, true;
    if (name == "stair_foot_sign") return p.stairs.free_first_foot_sign = on, true;
    if (name == "tread_agreement") return p.stair_tread_agreement_share = on ? 0.5 : 0.0, true;
    return false;
}

const char* fusion_switch_names() {
    return "stairs_over_slope, slope_over_stairs, box_line_test, box_shadow_test, box_floor_point, "
           "drop_ambiguous_stair_fits, drop_stair_fits_on_bound, tread_agreement, "
           "stair_foot_sign";
}

bool set_fusion_switches(ObstacleFusionParams& p, const std::string& text, std::string* bad) {
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find(',', start);
        if (end == std::string::npos) end = text.size();
        const std::string item = text.substr(start, end - start);
        start = end + 1;
        if (item.empty()) continue;
        const std::size_t eq = item.find('=');
        const std::string name = item.substr(0, eq),
                          value = eq == std::string::npos ? "" : item.substr(eq + 1);
        const bool known_value = value == "on" || value == "off";
        if (!known_value || !set_fusion_switch(p, name, value == "on")) {
            if (bad) *bad = item;
            return false;
        }
    }
    return true;
}

ObstacleFusion::ObstacleFusion(ObstacleFusionParams params)
    : params_(params), filter_(params.distance), decision_(params.decision) {}

void ObstacleFusion::reset() {
    forget_track();
    decision_.reset();
    frames_without_ = 0;
    stair_fits_ = 0;
    step_times_.clear();
    has_step_count_ = false;
    odometry_speed_ = kNaN;
    walked_t_ = kNaN;
}

void ObstacleFusion::forget_track() {
    filter_.reset();
    camera_disagreements_ = 0;
    camera_readings_ = 0;
    floor_points_.clear();
    history_.clear();
    stair_frames_ = 0;
    probe_frames_ = 0;
    geometry_restarted_ = false;
    track_class_ = ObstacleClass::None;
    track_seen_frames_ = 0;
    track_classes_.clear();
}

ObstacleClass ObstacleFusion::track_majority() const {
    int wall = 0, stairs = 0, slope = 0;
    for (ObstacleClass c : track_classes_) {
        wall += c == ObstacleClass::Wall;
        stairs += c == ObstacleClass::Stairs;
        slope += c == ObstacleClass::Slope;
    }
    if (wall == 0 && stairs == 0 && slope == 0) return ObstacleClass::None;
    if (wall >= stairs && wall >= slope) return ObstacleClass::Wall;
    return stairs >= slope ? ObstacleClass::Stairs : ObstacleClass::Slope;
}

int ObstacleFusion::stair_min_fits() const {
    return std::max(params_.stair_min_fits, geometry_restarted_ ? params_.stair_min_fits_after_restart : 0);
}

double ObstacleFusion::cadence_hz() const {
    if (step_times_.size() < 3) return kNaN;
    const double dt = step_times_.back().first - step_times_.front().first;
    const double steps = static_cast<double>(step_times_.back().second - step_times_.front().second);
    return dt > 0.5 && steps > 0 ? steps / dt : kNaN;
}

namespace {
/// Appends a finite value (keeping the last `window`) and returns the median of what is kept (NaN if none).
double push_median(std::vector<double>& h, double value, int window) {
    if (std::isfinite(value)) {
        h.push_back(value);
        if (static_cast<int>(h.size()) > window) h.erase(h.begin());
    }
    if (h.empty()) return kNaN;
    std::vector<double> sorted = h;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    return sorted[sorted.size() / 2];
}
}  // namespace

void ObstacleFusion::push_flight(const StairEstimate& s) {
    const int n = params_.geometry_window;
    // As in the stair window (drop_contradicting_stair_fits): a fit that placed the first riser against
    // the window's vote (hidden while most saw the foot, or on the foot while most said hidden) is an
    // outlier; it votes, its flight does not count (stairs-ahead 6: such fits found 5 steps, the others 3).
    auto& votes = history_.flight_hidden;
    if (!votes.empty() && params_.drop_contradicting_stair_fits) {
        const double share =
            std::accumulate(votes.begin(), votes.end(), 0.0) / static_cast<double>(votes.size());
        const bool against = s.first_riser_hidden ? share < 0.5 : share > params_.hidden_vote_share;
        push_median(votes, s.first_riser_hidden ? 1.0 : 0.0, n);
        if (against) return;
    } else {
        push_median(votes, s.first_riser_hidden ? 1.0 : 0.0, n);
    }
    push_median(history_.flight_riser, s.riser_m, n);
    push_median(history_.flight_steps, s.steps > 0 ? s.steps : kNaN, n);
    push_median(history_.flight_inner_edge, s.inner_edge_grey, n);
}

FlightWindow ObstacleFusion::flight_window() const {
    FlightWindow w;
    const auto& risers = history_.flight_riser;
    const auto& steps = history_.flight_steps;
    w.fits = static_cast<int>(risers.size());
    if (risers.empty() || steps.empty()) return w;
    auto median = [](std::vector<double> v) {
        std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
        return v[v.size() / 2];
    };
    if (!history_.flight_inner_edge.empty()) w.inner_edge = median(history_.flight_inner_edge);
    w.riser_m = median(risers);
    int agree = 0;
    for (double r : risers) agree += std::abs(r - w.riser_m) <= params_.stair_agreement_m;
    w.riser_agree = agree;
    // The most frequent step count (the smaller on a tie).
    std::vector<double> sorted = steps;
    std::sort(sorted.begin(), sorted.end());
    std::size_t best = 0;
    for (std::size_t i = 0; i < sorted.size();) {
        std::size_t j = i;
        while (j < sorted.size() && sorted[j] == sorted[i]) ++j;
        if (j - i > best) best = j - i, w.steps = static_cast<int>(sorted[i]);
        i = j;
    }
    w.steps_agree = static_cast<int>(best);
    const double ramp_steps = params_.stairs.max_steps - params_.ramp_steps_below_model;
    w.steps_at_model_end = static_cast<int>(
        std::count_if(sorted.begin(), sorted.end(), [&](double n) { return n >= ramp_steps; }));
    w.step_fits = static_cast<int>(sorted.size());
    return w;
}

bool ObstacleFusion::window_holds_a_flight(double camera_height_m) const {
    const FlightWindow w = flight_window();
    if (w.fits < std::max(1, params_.flight_min_fits) || w.steps == 0) return false;
    if (w.steps < params_.flight_min_steps) return false;
    if (params_.flight_max_riser_of_height > 0 && std::isfinite(camera_height_m) &&
        w.riser_m > params_.flight_max_riser_of_height * camera_height_m)
        return false;
    if (params_.stair_min_inner_edge > 0 && !(w.inner_edge >= params_.stair_min_inner_edge)) return false;
    if (w.riser_m < params_.stairs.min_riser_m + params_.flight_riser_above_min_m) return false;
    if (w.riser_agree < params_.flight_riser_share * static_cast<double>(w.fits)) return false;
    return static_cast<double>(w.steps_agree) >=
               params_.flight_steps_share * static_cast<double>(w.step_fits) &&
           w.steps <= params_.stairs.max_steps - params_.flight_max_steps_below_model;
}

bool ObstacleFusion::window_holds_a_ramp() const {
    const FlightWindow w = flight_window();
    if (w.fits < std::max(1, params_.flight_min_fits) || w.step_fits == 0) return false;
    // A ramp's signatures in its stair fits (fus21's): "steps" that run on to the model's last, or a riser
    // pinned to the grid's bound.
    const bool runs_on = static_cast<double>(w.steps_at_model_end) >=
                         params_.flight_steps_share * static_cast<double>(w.step_fits);
    const bool riser_on_bound = w.riser_m < params_.stairs.min_riser_m + params_.flight_riser_above_min_m;
    if (!runs_on && !riser_on_bound) return false;
    const auto& a = history_.ramp_angles;
    const int k = std::max(1, params_.ramp_fit_frames);
    if (static_cast<int>(a.size()) < k) return false;
    double lo = 1e9, hi = -1e9;
    for (auto it = a.end() - k; it != a.end(); ++it) {
        if (!std::isfinite(*it)) return false;
        lo = std::min(lo, *it), hi = std::max(hi, *it);
    }
    return hi - lo <= params_.ramp_angle_spread_deg;
}

std::vector<MoverOnFloor> ObstacleFusion::movers_on_floor(const ObstacleFusionInput& in,
                                                          const CameraPose& pose) const {
    std::vector<MoverOnFloor> out;
    out.reserve(in.movers.size());
    for (const cv::Rect& box : in.movers) {
        MoverOnFloor m;
        const auto foot =
            point_on_horizontal_plane(in.intrinsics, pose, box.x + box.width / 2.0, box.y + box.height, 0.0);
        // Beyond the ground plane's range (6 m) a row is worth metres, and a box ending there is more
        // often a mover's upper part tracked alone (its foot hidden) than a foot: not placed.
        if (foot && foot->x() > 0 && foot->x() <= params_.ground.max_distance_m) {
            m.distance_m = foot->x();
            m.lateral_m = foot->y();
            m.in_path = m.distance_m < params_.decision.mover_stop_distance_m &&
                        std::abs(m.lateral_m) < params_.corridor_half_width_m;
        }
        m.cut_off = box.y + box.height >= (in.frame.empty() ? in.intrinsics.height : in.frame.rows) - 2;
        out.push_back(m);
    }
    return out;
}

StairEstimate ObstacleFusion::fit_stairs(const ObstacleFusionInput& in, const cv::Rect& roi,
                                         const CameraPose& pose, double distance_m,
                                         const StairGeometryParams& sp) const {
    StairEstimate s = estimate_stairs(in.frame, roi, in.intrinsics, pose, distance_m, sp);
    if (in.roi_kind == RoiKind::Detector && params_.box_stair_refit_steps >= 0 && s.ok &&
        s.edge_rows.size() >= 4) {
        // The box reaches above the flight: fit again on the box cut near the flight's top.
        const std::size_t n = s.edge_rows.size();
        const double top_nose = s.edge_rows[n - 1], step_px = s.edge_rows[n - 3] - top_nose;
        const int bottom = roi.y + roi.height;
        const double cut_row = top_nose - params_.box_stair_refit_steps * step_px;
        const int top = std::isfinite(cut_row) && cut_row > roi.y && cut_row < bottom
                            ? static_cast<int>(std::floor(cut_row))
                            : roi.y;  // no finite row inside the box: nothing to cut
        if (top > roi.y && bottom - top >= 8) {
            const cv::Rect cut(roi.x, top, roi.width, bottom - top);
            const StairEstimate again = estimate_stairs(in.frame, cut, in.intrinsics, pose, distance_m, sp);
            if (again.ok) s = again;
        }
    }
    return s;
}

bool ObstacleFusion::latest_walking(const ObstacleFusionInput& in) {
    const Telemetry* latest = in.telemetry.empty() ? in.latest_telemetry : &in.telemetry.back();
    return latest && latest->walking;
}

void ObstacleFusion::follow_floor_points(const ObstacleFusionInput& in, const CameraPose& pose,
                                         ObstacleClass cls, const std::vector<double>& candidates) {
    for (FloorPoint& p : floor_points_) p.seen = false;  // floor_beyond_track() looks at this frame's only
    // Slopes only: a wall's range sensors carry its track, and a low flight's noses (stairs-ahead 1: a
    // riser of 3.5 cm) stay within the tolerance over the walk like floor. Standing (or no cadence yet): no
    // walk to test against.
    if (params_.box_floor_point_walk_m <= 0 || cls != ObstacleClass::Slope || params_.stride_m <= 0 ||
        !latest_walking(in) || !std::isfinite(cadence_hz()))
        return;
    // Every candidate is followed as a floor point: it joins the nearest one within the tolerance, or
    // starts its own; one not seen for box_floor_point_misses frames ends.
    auto& points = floor_points_;
    const double column = in.roi.x + in.roi.width / 2.0;
    for (const double row : candidates) {
        const double d = ground_plane_distance(in.intrinsics, pose, column, row, params_.ground).distance_m;
        if (!std::isfinite(d)) continue;
        const double key = d + walked_m_;  // a floor point's distance plus the walk stays the same
        FloorPoint* best = nullptr;
        double best_err = params_.box_floor_point_tolerance * d + 0.02;
        for (FloorPoint& p : points) {
            const double err = std::abs(key - p.sum_m / p.n);
            if (!p.seen && err <= best_err) best = &p, best_err = err;
        }
        if (!best) {
            points.push_back({0.0, 0, walked_m_, 0, false, row});
            best = &points.back();
        }
        best->sum_m += key, ++best->n, best->misses = 0, best->seen = true, best->row = row;
    }
    points.erase(std::remove_if(points.begin(), points.end(),
                                [&](FloorPoint& p) {
                                    if (!p.seen) ++p.misses;
                                    return p.misses > params_.box_floor_point_misses;
                                }),
                 points.end());
    if (points.size() > 16) points.erase(points.begin(), points.end() - 16);
}

double ObstacleFusion::floor_beyond_track() const {
    // A ramp leaves no floor in view beyond its foot: the farthest floor point seen this frame
    // that held over the walk is the nearest the foot can be (nearer ones may be lines on the floor in
    // front of it).
    double row = NAN, farthest = filter_.estimate().distance_m + 0.1;
    for (const FloorPoint& p : floor_points_) {
        const double d = p.sum_m / p.n - walked_m_;
        if (p.seen && walked_m_ - p.walk_start_m >= params_.box_floor_point_walk_m && d > farthest)
            row = p.row, farthest = d;
    }
    return row;
}

ObstacleFusionOutput ObstacleFusion::update(const ObstacleFusionInput& in) {
    ObstacleFusionOutput out;
    Verdict& v = out.verdict;
    // present: the recogniser sees the obstacle this frame; reported: the verdict has one (seen, or an
    // established track carried on, see persist_frames).
    const bool present = in.detected && in.cls != ObstacleClass::None && in.roi.area() > 0;
    v.cls = present ? in.cls : ObstacleClass::None;
    v.climbable = v.cls == ObstacleClass::Stairs || v.cls == ObstacleClass::Slope;
    const CameraPose pose =
        in.pose_override ? *in.pose_override
                         : camera_pose(in.mount, in.latest_telemetry, in.t, params_.attitude_extrapolation_s);
    out.pose = pose;
    cv::Rect roi = in.roi & cv::Rect(0, 0, in.frame.cols, in.frame.rows);

    // Odometry: the times at which the step counter rose while walking give the cadence.
    for (const Telemetry& sample : in.telemetry) {
        if (!sample.walking) step_times_.clear();
        if (has_step_count_ && sample.walking && sample.step_count > last_step_count_)
            step_times_.emplace_back(sample.t, sample.step_count);
        last_step_count_ = sample.step_count;
        has_step_count_ = true;
    }
    while (!step_times_.empty() && step_times_.front().first < in.t - params_.odometry_window_s)
        step_times_.pop_front();
    odometry_speed_ = kNaN;
    reseeded_ = false;
    // The walk so far by odometry (box_floor_point_walk_m): stride x cadence while walking.
    if (std::isfinite(walked_t_) && latest_walking(in) && params_.stride_m > 0) {
        const double cadence = cadence_hz();
        if (std::isfinite(cadence)) walked_m_ += params_.stride_m * cadence * (in.t - walked_t_);
    }
    walked_t_ = in.t;

    if (!in.enabled) {
        out.movers = movers_on_floor(in, pose);  // shown, not acted on: fusion is off
        for (MoverOnFloor& m : out.movers) m.in_path = false;
        out.command = decision_.update(v, FreeSide::Unknown, false);
        return out;
    }
    const Telemetry* latest = in.telemetry.empty() ? in.latest_telemetry : &in.telemetry.back();
    // The geometry converts only the pixels it looks at (the ROI's rows), not the whole frame.
    const bool have_frame = !in.frame.empty();

    bool remembered = false;
    if (present) {
        if (in.cls != track_class_) {
            if (!params_.keep_track_over_class_flips || track_class_ == ObstacleClass::None) forget_track();
            track_class_ = in.cls;
        }
        frames_without_ = 0;
        ++track_seen_frames_;
        track_classes_.push_back(in.cls);
        while (static_cast<int>(track_classes_.size()) > std::max(1, params_.track_class_window))
            track_classes_.pop_front();
        if (latest) last_seen_yaw_ = latest->yaw;
        last_seen_t_ = in.t;
    } else {
        ++frames_without_;
        const Action acting = decision_.current().action;
        const bool walking_on = acting == Action::Walk || acting == Action::Stop;
        const bool heading_kept =
            !latest || std::abs(std::remainder(latest->yaw - last_seen_yaw_, 2.0 * M_PI)) <=
                           params_.persist_max_turn_deg * M_PI / 180.0;
        // Something must still answer the range sensors: a false alarm on open floor has no echo.
        const bool echo = latest && (params_.distance.ultrasonic.in_range(latest->ultrasonic_m) ||
                                     params_.distance.infrared.in_range(latest->infrared_m));
        remembered = params_.persist_frames > 0 && echo && track_seen_frames_ >= params_.established_frames &&
                     frames_without_ <= params_.persist_frames && filter_.initialised() && walking_on &&
                     heading_kept && filter_.predict(in.t).distance_m > 0.0;
        if (!remembered && frames_without_ > params_.forget_after_frames) forget_track();
    }
    const bool reported = present || remembered;
    // The class fusion works with: the track's majority over its recent sightings.
    ObstacleClass cls = !reported                        ? ObstacleClass::None
                        : params_.track_class_window > 1 ? track_majority()
                                                         : in.cls;
    // The recogniser's slope whose stair window holds a flight (the fits of this track's earlier frames).
    if (cls == ObstacleClass::Slope && params_.stairs_over_slope &&
        window_holds_a_flight(pose.position.z())) {
        cls = ObstacleClass::Stairs;
        out.stairs_over_slope = true;
    }
    // The recogniser's stairs whose stair fits found a ramp's texture and whose slope fit holds one angle.
    if (!out.stairs_over_slope && cls == ObstacleClass::Stairs && params_.slope_over_stairs &&
        window_holds_a_ramp()) {
        cls = ObstacleClass::Slope;
        out.slope_over_stairs = true;
    }
    v.cls = cls;
    v.climbable = cls == ObstacleClass::Stairs || cls == ObstacleClass::Slope;
    v.remembered = remembered;

    // Stairs whose first riser's foot has no edge (nearly all recent stair fits said so): the base edge is
    // the first nose, at the riser's height on the base row's ray, nearer than that ray's floor point by r /
    // h.
    double base_scale = 1.0;
    double hidden_share = kNaN;  // share of the window's stair fits that found the first riser's foot hidden
    if (present && cls == ObstacleClass::Stairs && !history_.hidden.empty()) {
        double votes = 0;
        for (double h : history_.hidden) votes += h;
        hidden_share = votes / static_cast<double>(history_.hidden.size());
        const double riser = push_median(history_.fit_riser, kNaN, params_.geometry_window);
        const double h = pose.position.z();
        const bool enough = static_cast<int>(history_.hidden.size()) >= params_.hidden_vote_min_fits;
        if (params_.correct_hidden_first_riser && enough && hidden_share > params_.hidden_vote_share &&
            std::isfinite(riser) && riser < h)
            base_scale = (h - riser) / h;
    }
    double base_row = NAN;
    // Nearer than about 0.7 m the obstacle's foot drops out of the bottom of the image: then the camera has
    // no reading (the filter carries the distance on by its closing speed and the range sensors).
    bool base_visible = roi.y + roi.height < in.frame.rows - params_.base_margin_px;
    double box_base = NAN;  // RoiKind::Detector: the base found in and below the recogniser's box
    const bool detector_roi = in.roi_kind == RoiKind::Detector;
    if (detector_roi && present && have_frame && roi.area() > 0) {
        // The box is a context square, not the obstacle's outline: the base is the lowest step edge (floor
        // below it) from the box's upper part down to the image's bottom, no higher than the floor at
        // box_max_distance_m. The geometry then works on the box cut at that base, as on an outline.
        const double far_row =
            image_row_of(in.intrinsics, pose, Eigen::Vector3d(params_.box_max_distance_m, 0.0, 0.0));
        const std::vector<double> candidates =
            find_base_rows_in_box(in.frame, roi, std::isfinite(far_row) ? far_row : 0.0, params_.box_base);
        if (!candidates.empty()) box_base = candidates.front();
        out.box_candidates = candidates;
        follow_floor_points(in, pose, cls, candidates);
        // A wall's face answers the ultrasonic sensor: the base is the lowest candidate it confirms (none:
        // the lowest, the echo may have come off the floor).
        const RangeSensorModel& us = params_.distance.ultrasonic;
        if (cls == ObstacleClass::Wall && params_.use_range_sensors && latest &&
            us.in_range(latest->ultrasonic_m) && latest->ultrasonic_m <= params_.box_ultrasonic_max_m &&
            !candidates.empty()) {
            const double echo = latest->ultrasonic_m + us.offset_m;
            for (const double row : candidates) {
                const double d =
                    ground_plane_distance(in.intrinsics, pose, roi.x + roi.width / 2.0, row, params_.ground)
                        .distance_m;
                if (std::isfinite(d) && std::abs(d - echo) <= params_.box_ultrasonic_tolerance * echo) {
                    box_base = row;
                    break;
                }
            }
        }
        base_visible = std::isfinite(box_base);
        if (base_visible && params_.box_out_of_view_by_track && filter_.initialised()) {
            // The track says the foot is below the image: the lowest edge in view is one of the obstacle's.
            const double row =
                image_row_of(in.intrinsics, pose, Eigen::Vector3d(filter_.estimate().distance_m, 0.0, 0.0));
            out.track_row_px = row;
            if (std::isfinite(row) && row > in.frame.rows + 2.0) base_visible = false;
            out.box_out_of_view = !base_visible;
            if (!base_visible && params_.box_floor_point_walk_m > 0) {
                const double floor_row = floor_beyond_track();
                if (std::isfinite(floor_row)) {
                    // Floor in view beyond the track's foot: the track is wrong, it restarts from there.
                    filter_.reset();
                    camera_disagreements_ = 0;
                    camera_readings_ = 0;
                    reseeded_ = true;
                    box_base = floor_row;
                    base_visible = true;
                }
            }
        }
        out.box_reseeded = reseeded_;
        out.box_base_row_px = box_base;
        if (std::isfinite(box_base)) {
            const int bottom = std::min(in.frame.rows, static_cast<int>(std::ceil(box_base)) + 1);
            const int top = std::min(roi.y, bottom - 8);
            roi = cv::Rect(roi.x, std::max(0, top), roi.width, bottom - std::max(0, top));
        }
    }
    if (present && have_frame && base_visible) {
        base_row = detector_roi ? box_base : find_base_row(in.frame, roi, params_.base);
        if (!std::isfinite(base_row)) base_row = roi.y + roi.height;
        if (params_.use_camera) {
            DistanceMeasurement m =
                ground_plane_distance(in.intrinsics, pose, roi.x + roi.width / 2.0, base_row, params_.ground);
            // The obstacle's distance is that of its nearest point inside the walking corridor: fit the base
            // edge's floor points x = a + b y across the ROI and take the nearer end within the corridor.
            const auto line = find_base_line(in.frame, roi, 5, params_.base);
            std::vector<Eigen::Vector2d> floor;
            for (const auto& p : line) {
                // The recogniser's box is wider than the obstacle: its side bands may see other edges.
                if (detector_roi && std::abs(p.y - base_row) > params_.box_line_tolerance_px) continue;
                if (auto q = point_on_horizontal_plane(in.intrinsics, pose, p.x, p.y, 0.0))
                    if (q->x() > 0) floor.emplace_back(q->x(), q->y());
            }
            if (floor.size() >= 3 && std::isfinite(m.distance_m)) {
                double sy = 0, sx = 0, syy = 0, sxy = 0, ymin = 1e9, ymax = -1e9;
                for (const auto& f : floor) {
                    sx += f.x(), sy += f.y(), syy += f.y() * f.y(), sxy += f.x() * f.y();
                    ymin = std::min(ymin, f.y()), ymax = std::max(ymax, f.y());
                }
                const double n = static_cast<double>(floor.size());
                const double den = n * syy - sy * sy;
                if (den > 1e-9) {
                    const double b = (n * sxy - sx * sy) / den, a = (sx - b * sy) / n;
                    // Only a gently turned face (|b| < 0.6, about 30 degrees) is trusted to extrapolate.
                    if (std::abs(b) < 0.6) {
                        const double half = params_.corridor_half_width_m;
                        const double y0 = std::max(-half, ymin), y1 = std::min(half, ymax);
                        if (y0 <= y1) {
                            const double near = std::min(a + b * y0, a + b * y1);
                            if (std::abs(near - m.distance_m) < 0.25 * m.distance_m) m.distance_m = near;
                        }
                    }
                }
            }
            m.distance_m *= base_scale;
            m.sd_m *= base_scale;
            out.measurements.push_back(m);
        }
    } else if (present && have_frame && cls == ObstacleClass::Stairs && params_.use_camera &&
               params_.locate_stairs_out_of_view && filter_.initialised()) {
        // The flight's foot is below the image, its upper edges are not: with the riser and tread measured
        // while the foot was in view, they place the flight (the distance no longer coasts on the filter's
        // closing speed alone).
        const double riser = push_median(history_.fit_riser, kNaN, params_.geometry_window);
        const double tread = push_median(history_.fit_tread, kNaN, params_.geometry_window);
        if (std::isfinite(riser) && std::isfinite(tread)) {
            const FusedDistance predicted = filter_.predict(in.t);
            const double search = std::clamp(3.0 * predicted.sd_m, 0.03, 0.45 * tread);
            const StairLocation loc = locate_stairs(in.frame, roi, in.intrinsics, pose, predicted.distance_m,
                                                    search, riser, tread, params_.stairs);
            if (loc.ok) {
                out.measurements.push_back({DistanceSource::Camera, loc.distance_m, loc.sd_m});
                out.stair_distance_m = loc.distance_m;
                out.stair_score = loc.score;
            }
        }
    }
    // The range sensors look straight ahead at their own height: they see a wall's face, but on stairs and
    // slopes they meet a higher step or the ramp's surface, so there they feed the geometry, not the
    // distance.
    if (params_.use_range_sensors && (!reported || cls == ObstacleClass::Wall)) {
        for (const Telemetry& s : in.telemetry) {
            out.measurements.push_back({DistanceSource::Ultrasonic, s.ultrasonic_m, kNaN});
            out.measurements.push_back({DistanceSource::Infrared, s.infrared_m, kNaN});
        }
    }
    if (reported) {
        // A standing robot (its gait stopped, or it bumped into the obstacle) does not close in: without
        // this the filter would coast on at its last closing speed whenever the camera loses the foot.
        if (latest && !latest->walking && params_.standing_rate_sd_m_s > 0) {
            filter_.observe_rate(in.t, 0.0, params_.standing_rate_sd_m_s);
        } else if (latest && latest->walking && params_.stride_m > 0 && filter_.initialised()) {
            // The robot walks along its heading, the distance is measured along it: it closes in at
            // stride x cadence.
            const double cadence = cadence_hz();
            if (std::isfinite(cadence)) {
                odometry_speed_ = params_.stride_m * cadence;
                filter_.observe_rate(in.t, -odometry_speed_, params_.odometry_rate_sd_m_s);
            }
        }
        std::vector<DistanceMeasurement> readings = out.measurements;
        bool held_back = false;
        bool restarted = false;  // the patience ran out: the track starts afresh from the camera
        if (detector_roi && params_.box_camera_patience > 0 && filter_.initialised() &&
            camera_readings_ >= params_.box_camera_patience_after) {
            // The box's camera reading that disagrees with the track is held back for a while (see
            // box_camera_patience); a reading that agrees ends the streak.
            const FusedDistance predicted = filter_.predict(in.t);
            bool disagrees = false, agrees = false;
            for (const DistanceMeasurement& m : readings) {
                if (m.source != DistanceSource::Camera || !std::isfinite(m.distance_m)) continue;
                const double sd = std::isfinite(m.sd_m) ? m.sd_m : filter_.model(m.source).sd(m.distance_m);
                const double e = m.distance_m - predicted.distance_m;
                const bool off =
                    e * e > params_.box_camera_gate_chi2 * (predicted.sd_m * predicted.sd_m + sd * sd);
                disagrees = disagrees || off;
                agrees = agrees || !off;
            }
            if (agrees) camera_disagreements_ = 0;
            if (disagrees && !agrees) {
                if (++camera_disagreements_ < params_.box_camera_patience) {
                    held_back = true;
                    readings.erase(std::remove_if(readings.begin(), readings.end(),
                                                  [](const DistanceMeasurement& m) {
                                                      return m.source == DistanceSource::Camera;
                                                  }),
                                   readings.end());
                } else {
                    filter_.reset();
                    camera_disagreements_ = 0;
                    camera_readings_ = 0;
                    restarted = true;
                }
            }
        }
        const int starts = filter_.starts();
        const bool was_initialised = filter_.initialised();
        v.distance = filter_.update(in.t, readings);
        if (params_.clear_geometry_on_restart && filter_.starts() != starts &&
            (was_initialised || restarted || reseeded_)) {
            history_.clear();
            geometry_restarted_ = true;
        }
        if (v.distance.used & static_cast<std::uint8_t>(DistanceSource::Camera)) ++camera_readings_;
        if (held_back) v.distance.rejected |= static_cast<std::uint8_t>(DistanceSource::Camera);
        if (v.distance.valid && params_.distance_sd_floor_relative > 0)
            v.distance.sd_m =
                std::hypot(v.distance.sd_m, params_.distance_sd_floor_relative * v.distance.distance_m);
        // The filter takes each frame's odometry as a fresh measurement of the closing speed, so its own sd
        // hardly grows while nothing sees the obstacle: the verdict owns up to the dead reckoning.
        if (remembered && !v.distance.used)
            v.distance.sd_m =
                std::hypot(v.distance.sd_m, params_.odometry_rate_sd_m_s * (in.t - last_seen_t_));
    } else {
        v.distance = FusedDistance{};
    }

    ObstacleGeometry g;
    g.base_row_px = base_row;
    double fit_riser = kNaN, fit_tread = kNaN;  // this frame's stair fit, stated or not
    bool unsure_fit = false;                    // ... and it was not stated (ambiguous, on the bound)
    const double d = v.distance.valid ? v.distance.distance_m : kNaN;
    if (reported && std::isfinite(d) && have_frame) {
        // The image's geometry needs this frame's ROI; the range sensors' (a slope's angle) does not.
        if (present && cls == ObstacleClass::Stairs && base_visible &&
            stair_frames_++ % std::max(1, params_.stair_fit_every) == 0) {
            // The fit is anchored on the base edge's floor point (its own hypotheses say which edge it is).
            // Both placements of the first riser (its foot on the base edge, or hidden below the base
            // edge's ray) while the recent fits disagree, and every `stair_anchor_recheck`-th fit; only the
            // one they agreed on otherwise (the fit's cost halves).
            StairGeometryParams sp = params_.stairs;
            if (!params_.drop_ambiguous_stair_fits) sp.rival_ratio = 0;  // no rival searched for nothing
            const auto& votes = history_.hidden;
            const int recent = std::min<int>(static_cast<int>(votes.size()), params_.stair_anchor_agreement);
            if (recent >= params_.stair_anchor_agreement && recent > 0 &&
                stair_fits_++ % std::max(1, params_.stair_anchor_recheck) != 0) {
                const double sum = std::accumulate(votes.end() - recent, votes.end(), 0.0);
                if (sum == 0) sp.anchors = StairAnchors::FootOnly;
                if (sum == recent) sp.anchors = StairAnchors::HiddenFootOnly;
            }
            const StairEstimate s = fit_stairs(in, roi, pose, d / base_scale, sp);
            out.stair_fit = true;
            out.stair_segments = static_cast<int>(s.segments.size());
            out.stair_score = s.score;
            out.stair_rival_score = s.rival_score;
            out.stair_ambiguous = s.ambiguous;
            if (s.ok) {
                out.stair_distance_m = s.distance_m;
                out.stair_first_riser_hidden = s.first_riser_hidden;
                out.stair_inner_edge = s.inner_edge_grey;
                push_median(history_.inner_edge, s.inner_edge_grey, params_.geometry_window);
                push_flight(s);
                // Only a fit that tried both placements votes (one that tried one would vote for it).
                if (sp.anchors == StairAnchors::Both) {
                    history_.hidden.push_back(s.first_riser_hidden ? 1.0 : 0.0);
                    if (static_cast<int>(history_.hidden.size()) > params_.geometry_window)
                        history_.hidden.erase(history_.hidden.begin());
                }
                // A fit that placed the first riser against the window's verdict is an outlier, its riser
                // and tread do not enter the median: hidden while most fits saw the foot, or on the foot
                // while the window corrects the base edge for a hidden one.
                const bool against =
                    std::isfinite(hidden_share) &&
                    (s.first_riser_hidden ? hidden_share < 0.5 : hidden_share > params_.hidden_vote_share);
                // Nor does a fit that a flight of half or twice its riser explains as well (the lines
                // across a brick or wooden riser), or one whose riser sits on the grid's lower bound (it
                // measured nothing): "no estimate" beats a riser off by a whole step.
                const bool unsure =
                    (params_.drop_ambiguous_stair_fits && s.ambiguous) ||
                    (params_.drop_stair_fits_on_bound &&
                     s.riser_m < params_.stairs.min_riser_m + params_.flight_riser_above_min_m);
                if (!against || !params_.drop_contradicting_stair_fits) {
                    fit_riser = s.riser_m;
                    fit_tread = s.tread_m;
                    if (!unsure) {
                        g.riser_m = s.riser_m;
                        g.tread_m = s.tread_m;
                        g.steps = s.steps;
                    }
                    unsure_fit = unsure;
                }
                g.width_m = s.width_m;
            }
        } else if (cls == ObstacleClass::Slope) {
            if (present && base_visible && params_.stairs_over_slope &&
                probe_frames_++ % std::max(1, params_.stair_fit_every) == 0) {
                // The recogniser says ramp; the stair fit says whether the image holds a flight's edges.
                // Its riser / tread / steps enter the window (the verdict states them only for stairs).
                StairGeometryParams sp = params_.stairs;
                sp.rival_ratio = 0;  // the probe's fits do not state a riser
                const StairEstimate p = fit_stairs(in, roi, pose, d, sp);
                out.stair_probe = true;
                out.stair_score = p.score;
                if (p.ok) {
                    out.stair_distance_m = p.distance_m;
                    out.stair_first_riser_hidden = p.first_riser_hidden;
                    out.stair_inner_edge = p.inner_edge_grey;
                    out.probe_riser_m = p.riser_m;
                    out.probe_tread_m = p.tread_m;
                    out.probe_steps = p.steps;
                    push_flight(p);
                }
            }
            const SlopeEstimate s = estimate_slope(d, latest ? latest->ultrasonic_m : kNaN,
                                                   latest ? latest->infrared_m : kNaN, params_.slope);
            if (s.ok) g.slope_deg = s.angle_deg;
        } else if (present && cls == ObstacleClass::Wall) {
            const WallEstimate w = estimate_wall(in.frame, roi, in.intrinsics, pose, d, params_.wall);
            g.height_m = w.height_m;
            g.width_m = w.width_m;
        }
        // The echoes on the ramp, kept for fit_slope(); on every frame of the track when its class may
        // flip (a slope called a wall on some frames, at some phase of the gait's sway, would bias the fit).
        if (cls == ObstacleClass::Slope || params_.keep_track_over_class_flips) {
            const SlopeGeometryParams& sp = params_.slope;
            auto& points = history_.slope_points;
            for (const Telemetry& sample : in.telemetry) {
                // The foot's distance when the sample was taken (the robot has walked on since).
                const double foot = d - v.distance.rate_m_s * (in.t - sample.t);
                auto add = [&](std::optional<SlopePoint> q) {
                    if (!q) return;
                    q->t = sample.t;
                    points.push_back(*q);
                };
                add(slope_hit_point(foot, sample.ultrasonic_m, sp.ultrasonic_height_m,
                                    0.5 * sp.ultrasonic_cone_deg * M_PI / 180.0, sp.ultrasonic_offset_m));
                if (params_.distance.infrared.in_range(sample.infrared_m))
                    add(slope_hit_point(foot, sample.infrared_m, sp.infrared_height_m,
                                        sp.infrared_tilt_deg * M_PI / 180.0, sp.infrared_offset_m));
            }
            while (!points.empty() && points.front().t < in.t - sp.fit_window_s) points.erase(points.begin());
        }
    }
    out.frame_geometry = g;
    if (reported) {
        const int n = params_.geometry_window;
        push_median(history_.fit_riser, fit_riser, n);
        push_median(history_.fit_tread, fit_tread, n);
        // An unsure fit ages the stated window as a fit would: the values it holds are the stated ones
        // among the recent fits, not the last ones stated however long ago (stairs-ahead 5 on the truth's
        // ROI: the fits beyond 2 m said 10.6 cm, every later one was ambiguous, and 10.6 stood).
        if (unsure_fit)
            for (auto* h : {&history_.riser, &history_.tread, &history_.steps})
                if (!h->empty()) h->erase(h->begin());
        v.geometry.riser_m = push_median(history_.riser, g.riser_m, n);
        v.geometry.tread_m = push_median(history_.tread, g.tread_m, n);
        v.geometry.width_m = push_median(history_.width, g.width_m, n);
        v.geometry.slope_deg = push_median(history_.slope, g.slope_deg, n);
        if (params_.fit_slope_over_time) {
            // On every class's track: the slope fit on a track called stairs is evidence too (diagnostics).
            const SlopeEstimate fit = fit_slope(history_.slope_points, params_.slope);
            out.slope_fit = fit;
            auto& angles = history_.ramp_angles;
            angles.push_back(fit.ok ? fit.angle_deg : kNaN);
            if (static_cast<int>(angles.size()) > std::max(1, params_.ramp_fit_frames))
                angles.erase(angles.begin());
            if (cls == ObstacleClass::Slope)
                v.geometry.slope_deg =
                    fit.ok ? fit.angle_deg : kNaN;  // one reading's angle is worse than none
        }
        v.geometry.height_m = push_median(history_.height, g.height_m, n);
        const double steps = push_median(history_.steps, g.steps > 0 ? g.steps : kNaN, n);
        v.geometry.steps = std::isfinite(steps) ? static_cast<int>(steps) : 0;
        v.geometry.base_row_px = g.base_row_px;
        // A flight whose inner edges are at the texture's level: the fit found texture, not steps.
        if (cls == ObstacleClass::Stairs && params_.stair_min_inner_edge > 0 &&
            push_median(history_.inner_edge, kNaN, n) < params_.stair_min_inner_edge) {
            v.geometry.riser_m = v.geometry.tread_m = v.geometry.height_m = kNaN;
            v.geometry.steps = 0;
        }
        // The window's fits disagree on the riser: no flight is stated (stair_agreement_share).
        if (cls == ObstacleClass::Stairs && params_.stair_agreement_share > 0 &&
            std::isfinite(v.geometry.riser_m)) {
            int agree = 0;
            for (double r : history_.riser)
                agree += std::abs(r - v.geometry.riser_m) <= params_.stair_agreement_m;
            if (agree < params_.stair_agreement_share * static_cast<double>(history_.riser.size())) {
                v.geometry.riser_m = v.geometry.tread_m = v.geometry.height_m = kNaN;
                v.geometry.steps = 0;
            }
        }
        // The window's fits disagree on the tread: its median is one of them, not a measurement
        // (stair_tread_agreement_share).
        if (cls == ObstacleClass::Stairs && params_.stair_tread_agreement_share > 0 &&
            std::isfinite(v.geometry.tread_m)) {
            int agree = 0;
            for (double t : history_.tread)
                agree += std::abs(t - v.geometry.tread_m) <= params_.stair_tread_agreement_m;
            if (agree < params_.stair_tread_agreement_share * static_cast<double>(history_.tread.size()))
                v.geometry.tread_m = kNaN;
        }
        // Too few fits in the window: one fit's error would be stated (stair_min_fits).
        if (cls == ObstacleClass::Stairs && static_cast<int>(history_.riser.size()) < stair_min_fits()) {
            v.geometry.riser_m = v.geometry.tread_m = v.geometry.height_m = kNaN;
            v.geometry.steps = 0;
        }
        // The window may hold another class's estimates (keep_track_over_class_flips): only this class's.
        if (cls != ObstacleClass::Stairs) {
            v.geometry.riser_m = v.geometry.tread_m = kNaN;
            v.geometry.steps = 0;
        }
        if (cls != ObstacleClass::Slope) v.geometry.slope_deg = kNaN;
        if (cls != ObstacleClass::Wall) v.geometry.height_m = kNaN;
        if (cls == ObstacleClass::Slope) v.geometry.width_m = kNaN;
        if (cls == ObstacleClass::Stairs && std::isfinite(v.geometry.riser_m) && v.geometry.steps > 0)
            v.geometry.height_m = v.geometry.riser_m * v.geometry.steps;
    } else {
        v.geometry = ObstacleGeometry{};
    }

    // Which side is free: away from the side the obstacle's ROI leans to.
    if (present) {
        const double centre = roi.x + roi.width / 2.0;
        out.free_side = centre > in.intrinsics.cx ? FreeSide::Left : FreeSide::Right;
    }
    out.flight = flight_window();
    out.movers = movers_on_floor(in, pose);
    double nearest_in_path = kNaN;
    for (const MoverOnFloor& m : out.movers)
        if (m.in_path && (std::isnan(nearest_in_path) || m.distance_m < nearest_in_path))
            nearest_in_path = m.distance_m;
    out.mover_in_path = std::isfinite(nearest_in_path);
    for (const Telemetry& s : in.telemetry) {
        const auto& d = params_.distance;
        const double us = d.ultrasonic.in_range(s.ultrasonic_m) ? s.ultrasonic_m : kNaN;
        const double ir = d.infrared.in_range(s.infrared_m) ? s.infrared_m : kNaN;
        decision_.observe_range(std::isnan(us) ? ir : std::isnan(ir) ? us : std::min(us, ir));
    }
    out.command =
        decision_.update(v, out.free_side, out.mover_in_path, nearest_in_path, latest && latest->blocked);
    return out;
}

}  // namespace ers::fusion
