#include "tracking/object_kalman.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "tracking/hungarian.hpp"

namespace ers::tracking {

ConstantVelocityKalman::ConstantVelocityKalman(const cv::Point2f& c, double q, double r) : q_(q), r_(r) {
    x_ << c.x, c.y, 0, 0;
    P_.setZero();
    P_(0, 0) = P_(1, 1) = r;
    P_(2, 2) = P_(3, 3) = 25.0;  // unknown velocity: +-5 px/frame
}

void ConstantVelocityKalman::predict() {
    Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
    F(0, 2) = F(1, 3) = 1.0;
    // Discrete white-noise acceleration model, dt = 1 frame.
    Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
    Q(0, 0) = Q(1, 1) = q_ / 4.0;
    Q(0, 2) = Q(2, 0) = Q(1, 3) = Q(3, 1) = q_ / 2.0;
    Q(2, 2) = Q(3, 3) = q_;
    x_ = F * x_;
    P_ = F * P_ * F.transpose() + Q;
}

void ConstantVelocityKalman::update(const cv::Point2f& z) {
    Eigen::Matrix<double, 2, 4> H = Eigen::Matrix<double, 2, 4>::Zero();
    H(0, 0) = H(1, 1) = 1.0;
    const Eigen::Vector2d y = Eigen::Vector2d(z.x, z.y) - H * x_;
    const Eigen::Matrix2d S = H * P_ * H.transpose() + Eigen::Matrix2d::Identity() * r_;
    const Eigen::Matrix<double, 4, 2> K = P_ * H.transpose() * S.inverse();
    x_ += K * y;
    P_ = (Eigen::Matrix4d::Identity() - K * H) * P_;
}

void ConstantVelocityKalman::update(const cv::Point2f& z, const cv::Point2f& v, double velocity_noise) {
    const Eigen::Vector4d y = Eigen::Vector4d(z.x, z.y, v.x, v.y) - x_;
    Eigen::Matrix4d S = P_;
    S(0, 0) += r_, S(1, 1) += r_, S(2, 2) += velocity_noise, S(3, 3) += velocity_noise;
    const Eigen::Matrix4d K = P_ * S.inverse();
    x_ += K * y;
    P_ = (Eigen::Matrix4d::Identity() - K) * P_;
}

void ConstantVelocityKalman::set_velocity(const cv::Point2f& v) {
    x_(2) = v.x, x_(3) = v.y;
}

void ConstantVelocityKalman::shift(const cv::Point2f& d) {
    x_(0) += d.x, x_(1) += d.y;
}

ObjectTrackSet::ObjectTrackSet(const TrackerParams& params) : params_(params) {}

void ObjectTrackSet::note_extent(Track& t, const ObjectDetection& det, double shrink) {
    const cv::Rect& b = det.bbox;
    const cv::Point2f d = det.has_velocity ? det.velocity : t.filter.position() - t.updated_at;
    const cv::Rect u = t.extent.area() > 0 ? (t.extent + cv::Point(cvRound(d.x), cvRound(d.y))) | b : b;
    // Each side part of the way back to the newest box: a part lost long ago stops widening the extent.
    auto toward = [shrink](int from, int to) { return from + cvRound(shrink * (to - from)); };
    t.extent = cv::Rect(cv::Point(toward(u.x, b.x), toward(u.y, b.y)),
                        cv::Point(toward(u.br().x, b.br().x), toward(u.br().y, b.br().y)));
}

void ObjectTrackSet::reset() {
    tracks_.clear();
    next_id_ = 1;
}

std::vector<std::pair<int, bool>> ObjectTrackSet::keys() const {
    std::vector<std::pair<int, bool>> out;
    for (const auto& t : tracks_)
        if (!t.retired) out.emplace_back(t.key, t.confirmed);
    return out;
}

std::vector<TrackedObject> ObjectTrackSet::update(const std::vector<ObjectDetection>& detections,
                                                  std::vector<int>* detection_to_object,
                                                  std::vector<int>* detection_to_key,
                                                  const std::vector<int>* quiet) {
    std::erase_if(tracks_, [](const Track& t) { return t.retired; });
    for (auto& t : tracks_) {
        t.filter.predict();
        ++t.age;
        t.carried = t.still = false;
    }
    // Detections that name their track (carry_members) skip the assignment.
    std::vector<int> forced(detections.size(), -1);
    std::vector<uchar> claimed(tracks_.size(), 0);
    for (std::size_t j = 0; j < detections.size(); ++j) {
        if (detections[j].track_key < 0) continue;
        for (std::size_t i = 0; i < tracks_.size(); ++i)
            if (tracks_[i].key == detections[j].track_key && !claimed[i]) {
                forced[j] = static_cast<int>(i), claimed[i] = 1;
                break;
            }
    }
    // Cost: distance from prediction to detection; pairs beyond the gate cost a large constant and are
    // rejected after the assignment.
    const double gate = params_.gate_px;
    const double big = 1e6;
    std::vector<std::vector<double>> cost(tracks_.size(), std::vector<double>(detections.size(), big));
    for (std::size_t i = 0; i < tracks_.size(); ++i) {
        const cv::Point2f p = tracks_[i].filter.position();
        // Coasting tracks grow their gate with their uncertainty.
        const double g = gate + std::sqrt(tracks_[i].filter.position_variance()) * 0.5;
        for (std::size_t j = 0; j < detections.size(); ++j) {
            if (claimed[i] || forced[j] >= 0 || detections[j].carried) continue;
            const cv::Point2f d = detections[j].centre - p;
            const double dist = std::hypot(d.x, d.y);
            if (dist <= g) cost[i][j] = dist;
        }
    }
    std::vector<int> match = solve_assignment(cost);
    if (match.size() < tracks_.size()) match.assign(tracks_.size(), -1);
    for (std::size_t i = 0; i < tracks_.size(); ++i)
        if (claimed[i]) match[i] = -1;
    for (std::size_t j = 0; j < detections.size(); ++j)
        if (forced[j] >= 0) match[forced[j]] = static_cast<int>(j), cost[forced[j]][j] = 0;
    std::vector<int> det_track(detections.size(), -1);
    auto forced_by = [&](std::size_t i, int j) { return forced[j] == static_cast<int>(i); };
    for (std::size_t i = 0; i < tracks_.size(); ++i) {
        const int j = match[i];
        if (j >= 0 && cost[i][j] < big && detections[j].carried) {
            // Measured from the track's own corners: followed, but not a hit.
            det_track[j] = static_cast<int>(i);
            if (detections[j].has_velocity && params_.velocity_noise > 0)
                tracks_[i].filter.update(detections[j].centre, detections[j].velocity,
                                         params_.velocity_noise);
            else
                tracks_[i].filter.update(detections[j].centre);
            tracks_[i].missed += 1;
            tracks_[i].carried = true;
            tracks_[i].still = detections[j].still;
            note_extent(tracks_[i], detections[j], params_.part_extent_shrink);
            tracks_[i].bbox = detections[j].bbox;
            tracks_[i].features = detections[j].features;
            tracks_[i].updated_at = tracks_[i].filter.position();
        } else if (j >= 0 && cost[i][j] < big) {
            det_track[j] = static_cast<int>(i);
            const cv::Point2f jump = detections[j].centre - tracks_[i].filter.position();
            if (forced_by(i, j) && params_.carry_restart_px > 0 &&
                std::hypot(jump.x, jump.y) > params_.carry_restart_px) {
                // A detection named by its corners far from the prediction (a fragment joined, a
                // group re-formed): the filter restarts there instead of averaging the two.
                tracks_[i].filter = ConstantVelocityKalman(detections[j].centre, params_.process_noise,
                                                           params_.measurement_noise);
                if (detections[j].has_velocity) tracks_[i].filter.set_velocity(detections[j].velocity);
            } else if (detections[j].has_velocity && params_.velocity_noise > 0)
                tracks_[i].filter.update(detections[j].centre, detections[j].velocity,
                                         params_.velocity_noise);
            else
                tracks_[i].filter.update(detections[j].centre);
            tracks_[i].hits += 1;
            tracks_[i].missed = 0;
            note_extent(tracks_[i], detections[j], params_.part_extent_shrink);
            tracks_[i].bbox = detections[j].bbox;
            tracks_[i].features = detections[j].features;
            tracks_[i].updated_at = tracks_[i].filter.position();
        } else {
            tracks_[i].missed += 1;
        }
    }
    // Drop tracks unseen too long (tentative ones at their first miss).
    std::vector<Track> kept;
    std::vector<int> remap(tracks_.size(), -1);
    for (std::size_t i = 0; i < tracks_.size(); ++i) {
        const Track& t = tracks_[i];
        const bool drop = t.confirmed ? t.missed > params_.max_missed_frames : t.missed > 0;
        if (drop) {
            for (auto& dt : det_track)
                if (dt == static_cast<int>(i)) dt = -2;  // its carried detection dies with it
            continue;
        }
        remap[i] = static_cast<int>(kept.size());
        kept.push_back(t);
    }
    tracks_ = std::move(kept);
    for (auto& dt : det_track)
        if (dt >= 0) dt = remap[dt];
    // New tentative tracks for unmatched detections (not for carried ones: their track is gone).
    for (std::size_t j = 0; j < detections.size(); ++j) {
        if (det_track[j] >= 0 || det_track[j] == -2 || detections[j].carried) {
            if (det_track[j] == -2) det_track[j] = -1;
            continue;
        }
        Track t{
            0,
            next_key_++,
            ConstantVelocityKalman(detections[j].centre, params_.process_noise, params_.measurement_noise),
            1,
            0,
            0,
            false,
            -1,
            detections[j].bbox,
            detections[j].features,
            detections[j].centre};
        t.extent = detections[j].bbox;
        if (detections[j].has_velocity && params_.velocity_noise > 0)
            t.filter.set_velocity(detections[j].velocity);
        det_track[j] = static_cast<int>(tracks_.size());
        tracks_.push_back(t);
    }
    // Report confirmed tracks seen in this frame.
    std::vector<TrackedObject> out;
    if (detection_to_object) detection_to_object->assign(detections.size(), -1);
    if (detection_to_key) detection_to_key->assign(detections.size(), -1);
    for (std::size_t j = 0; j < detections.size(); ++j) {
        if (det_track[j] < 0) continue;
        Track& t = tracks_[det_track[j]];
        if (detection_to_key) (*detection_to_key)[j] = t.key;
        if (t.carried &&
            (!t.confirmed || t.missed > params_.carry_report_frames || t.hits < params_.carry_min_hits))
            continue;
        if (t.carried && t.still &&
            (t.missed > params_.report_coasting_frames || t.hits < params_.coast_min_hits))
            continue;
        if (!t.confirmed && t.hits >= params_.confirm_frames && params_.hold_parts) {
            // Inside the recent extent of an object seen in this frame: its other part, held back.
            const cv::Point c(cvRound(detections[j].centre.x), cvRound(detections[j].centre.y));
            const bool part = std::any_of(tracks_.begin(), tracks_.end(), [&](const Track& u) {
                return &u != &t && u.confirmed && !u.retired && u.missed == 0 &&
                       u.bbox.area() < params_.part_max_box_share * u.extent.area() && u.extent.contains(c);
            });
            if (part) continue;
        }
        if (!t.confirmed && t.hits >= params_.confirm_frames) {
            // id_handover: a confirmed track missed in this frame whose prediction the new box holds is
            // the same object, re-formed (its legs' group lost, its body's found). The new track goes on
            // with its id and age (the longest-reported such track's); the old one ends here.
            Track* predecessor = nullptr;
            if (params_.id_handover) {
                const cv::Rect& box = detections[j].bbox;
                for (Track& u : tracks_) {
                    const cv::Point p(cvRound(u.filter.position().x), cvRound(u.filter.position().y));
                    if (&u != &t && u.confirmed && !u.retired && u.missed >= 1 && !u.carried &&
                        box.contains(p) &&
                        (!predecessor ||
                         u.age - u.first_reported_age > predecessor->age - predecessor->first_reported_age))
                        predecessor = &u;
                }
            }
            t.confirmed = true;
            t.id = predecessor ? predecessor->id : next_id_++;
            t.first_reported_age =
                predecessor ? t.age - (predecessor->age - predecessor->first_reported_age) : t.age;
            if (predecessor) predecessor->retired = true;
        }
        if (!t.confirmed) continue;
        TrackedObject o;
        o.id = t.id;
        o.centre = params_.report_filtered_centre && !t.carried ? t.filter.position() : detections[j].centre;
        o.bbox = detections[j].bbox;
        o.features = detections[j].features;
        o.velocity = t.filter.velocity();
        o.age = t.age - t.first_reported_age;
        o.carried = t.carried;
        if (detection_to_object) (*detection_to_object)[j] = static_cast<int>(out.size());
        out.push_back(o);
    }
    const std::ptrdiff_t detected = static_cast<std::ptrdiff_t>(out.size());
    if (params_.report_coasting_frames > 0) {
        for (const Track& t : tracks_) {
            if (!t.confirmed || t.carried || t.missed < 1 || t.missed > params_.report_coasting_frames ||
                t.hits < params_.coast_min_hits)
                continue;
            if (quiet && std::find(quiet->begin(), quiet->end(), t.key) != quiet->end()) continue;
            if (t.retired) continue;
            const cv::Point centre(cvRound(t.filter.position().x), cvRound(t.filter.position().y));
            if (params_.coast_hidden_by_detected &&
                std::any_of(out.begin(), out.begin() + detected,
                            [&](const TrackedObject& d) { return d.bbox.contains(centre); }))
                continue;
            TrackedObject o;
            o.id = t.id;
            o.centre = t.filter.position();
            // The last box moved as the filter moved since (with warp(): the camera's motion too).
            const cv::Point2f shift = t.filter.position() - t.updated_at;
            o.bbox = t.bbox + cv::Point(cvRound(shift.x), cvRound(shift.y));
            o.features = 0;  // nothing seen in this frame
            o.velocity = t.filter.velocity();
            o.age = t.age - t.first_reported_age;
            out.push_back(o);
        }
    }
    return out;
}

}  // namespace ers::tracking
