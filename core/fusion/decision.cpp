#include "fusion/decision.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ers::fusion {

const char* to_string(Action a) {
    switch (a) {
        case Action::Walk:
            return "walk";
        case Action::Stop:
            return "stop";
        case Action::AvoidLeft:
            return "avoid_left";
        case Action::AvoidRight:
            return "avoid_right";
        case Action::ClimbStairs:
            return "climb_stairs";
        case Action::ClimbSlope:
            return "climb_slope";
    }
    return "walk";
}

std::optional<Action> action_from_string(const std::string& text) {
    for (Action a : {Action::Walk, Action::Stop, Action::AvoidLeft, Action::AvoidRight, Action::ClimbStairs,
                     Action::ClimbSlope})
        if (text == to_string(a)) return a;
    return std::nullopt;
}

Decision::Decision(DecisionParams params) : params_(params) {}

void Decision::reset() {
    current_ = Command{};
    candidate_ = Action::Walk;
    candidate_frames_ = 0;
    quiet_frames_ = 0;
    issued_frames_ = 0;
    current_class_ = ObstacleClass::None;
    last_free_side_ = FreeSide::Unknown;
    mover_in_path_ = false;
    mover_distance_m_ = kNaN;
    recent_.clear();
    blocked_stop_ = false;
    range_near_samples_ = 0;
    range_stop_ = false;
    range_holding_ = false;
    range_held_frames_ = 0;
    range_m_ = kNaN;
    unmeasured_frames_ = 0;
}

void Decision::observe_range(double nearest_m) {
    range_m_ = nearest_m;
    if (params_.range_stop_m <= 0) return;
    const bool near = std::isfinite(nearest_m) && nearest_m < params_.range_stop_m;
    range_near_samples_ = near ? range_near_samples_ + 1 : 0;
    if (range_near_samples_ >= std::max(1, params_.range_stop_samples)) range_stop_ = true;
    // No echo at all is clear too: the sensors' range ends far beyond the release distance.
    if (range_stop_ && !(std::isfinite(nearest_m) && nearest_m <= params_.range_release_m))
        range_stop_ = false;
}

Verdict Decision::voted(const Verdict& newest) const {
    if (recent_.empty()) return newest;
    int votes[4] = {0, 0, 0, 0};
    for (const Verdict& v : recent_) ++votes[static_cast<int>(v.cls)];
    const int obstacles = votes[1] + votes[2] + votes[3];
    if (obstacles == 0 || obstacles < params_.class_min_share * static_cast<double>(recent_.size())) {
        Verdict none = newest;
        none.cls = ObstacleClass::None;
        none.climbable = false;
        none.distance = FusedDistance{};
        return none;
    }
    ObstacleClass best = ObstacleClass::Wall;  // the paper's order breaks ties: wall, stairs, slope
    for (ObstacleClass c : {ObstacleClass::Stairs, ObstacleClass::Slope})
        if (votes[static_cast<int>(c)] > votes[static_cast<int>(best)]) best = c;
    // The newest verdict of that class carries the distance and geometry (other classes' distances come from
    // other sources: the range sensors see a wall, not a flight).
    for (auto it = recent_.rbegin(); it != recent_.rend(); ++it)
        if (it->cls == best && it->distance.valid) return *it;
    for (auto it = recent_.rbegin(); it != recent_.rend(); ++it)
        if (it->cls == best) return *it;
    return newest;
}

Action Decision::propose(const Verdict& v, FreeSide free_side, bool mover_in_path) const {
    const double d = v.distance.valid ? v.distance.distance_m : kNaN;
    if (mover_in_path && params_.stop_for_movers) return Action::Stop;
    if (v.cls == ObstacleClass::None || !std::isfinite(d)) return Action::Walk;
    // Distance hysteresis: an obstacle already acted on stays in force until it is clearly farther away.
    const bool acting = current_.action != Action::Walk && current_.action != Action::Stop;
    const double limit = acting ? params_.release_distance_m : params_.act_distance_m;
    if (d > limit) return Action::Walk;
    // The paper's order: a wall (not climbable) first, then stairs or slope.
    if (v.cls == ObstacleClass::Wall) {
        if (d < params_.stop_distance_m && !acting) return Action::Stop;
        if (free_side == FreeSide::Unknown) free_side = last_free_side_;
        return free_side == FreeSide::Right ? Action::AvoidRight : Action::AvoidLeft;
    }
    if (v.cls == ObstacleClass::Stairs) return Action::ClimbStairs;
    return Action::ClimbSlope;
}

Command Decision::make_command(Action a, const Verdict& v) const {
    Command c;
    c.action = a;
    c.distance_m = v.distance.valid ? v.distance.distance_m : kNaN;
    char buf[96];
    if (a == Action::ClimbStairs) {
        c.riser_m = v.geometry.riser_m;
        c.tread_m = v.geometry.tread_m;
        c.steps = v.geometry.steps;
        std::snprintf(buf, sizeof buf, "stairs at %.2f m", c.distance_m);
    } else if (a == Action::ClimbSlope) {
        c.slope_deg = v.geometry.slope_deg;
        std::snprintf(buf, sizeof buf, "slope at %.2f m", c.distance_m);
    } else if ((a == Action::AvoidLeft || a == Action::AvoidRight) && is_climbable(v.cls)) {
        // unmeasured_patience_frames: the climb that never got its geometry.
        std::snprintf(buf, sizeof buf, "%s at %.2f m: geometry not measured, turning away", to_string(v.cls),
                      c.distance_m);
    } else if (a == Action::AvoidLeft || a == Action::AvoidRight) {
        std::snprintf(buf, sizeof buf, "wall at %.2f m", c.distance_m);
    } else if (a == Action::Stop && mover_in_path_ && params_.stop_for_movers) {
        if (std::isfinite(mover_distance_m_))
            std::snprintf(buf, sizeof buf, "moving object in the path at %.2f m", mover_distance_m_);
        else
            std::snprintf(buf, sizeof buf, "moving object in the path");
    } else if (a == Action::Stop && is_climbable(v.cls) && std::isfinite(c.distance_m) &&
               c.distance_m <= params_.act_distance_m) {
        std::snprintf(buf, sizeof buf, "%s at %.2f m: geometry not measured", to_string(v.cls), c.distance_m);
    } else if (a == Action::Stop) {
        std::snprintf(buf, sizeof buf, "blocked");
    } else if (a == Action::Walk && v.cls != ObstacleClass::None) {
        // The operator sees the obstacle in the recognition panel: say why the robot walks on anyway.
        if (std::isfinite(c.distance_m))
            std::snprintf(buf, sizeof buf, "%s at %.2f m, not near yet", to_string(v.cls), c.distance_m);
        else
            std::snprintf(buf, sizeof buf, "%s seen, distance not measured", to_string(v.cls));
    } else {
        std::snprintf(buf, sizeof buf, "path clear");
    }
    c.reason = buf;
    return c;
}

std::optional<Command> Decision::when_blocked(const Verdict& v) {
    const bool avoiding = current_.action == Action::AvoidLeft || current_.action == Action::AvoidRight;
    const bool advancing = current_.action == Action::Walk || current_.action == Action::ClimbStairs ||
                           current_.action == Action::ClimbSlope;
    // issued_frames_ + 1: this frame counts, as it does in update().
    if (!advancing && !(avoiding && issued_frames_ + 1 >= params_.blocked_settle_frames)) return std::nullopt;
    candidate_frames_ = 0;
    quiet_frames_ = 0;
    issued_frames_ = 0;
    current_class_ = ObstacleClass::Wall;
    if (avoiding && current_.renewal >= params_.avoid_max_renewals) {
        blocked_stop_ = true;
        current_ = make_command(Action::Stop, v);
        current_.reason = "blocked after every turn: stopped for the operator";
        return current_;
    }
    if (avoiding) {
        ++current_.renewal;
    } else {
        const Action a = last_free_side_ == FreeSide::Right ? Action::AvoidRight : Action::AvoidLeft;
        current_ = make_command(a, v);
    }
    current_.distance_m = kNaN;  // against it: the verdict's distance is what missed it
    current_.reason = "blocked: the robot stopped against something ahead";
    return current_;
}

Command Decision::update(const Verdict& verdict_in, FreeSide free_side, bool mover_in_path,
                         double mover_distance_m, bool robot_blocked) {
    if (free_side != FreeSide::Unknown) last_free_side_ = free_side;
    mover_in_path_ = mover_in_path;
    mover_distance_m_ = mover_distance_m;
    recent_.push_back(verdict_in);  // also under an override, so the vote is current when it is lifted
    while (static_cast<int>(recent_.size()) > std::max(1, params_.class_window)) recent_.pop_front();
    // Overrides win at once, in this order, and leave the hysteresis state untouched underneath.
    if (override_.emergency_stop) {
        Command c;
        c.action = Action::Stop;
        c.reason = "emergency stop";
        c.manual = true;
        return c;
    }
    if (override_.manual) {
        Command c = make_command(override_.manual_action, verdict_in);
        c.reason = "manual";
        c.manual = true;
        return c;
    }
    if (blocked_stop_) return current_;
    if (robot_blocked && params_.avoid_when_blocked)
        if (auto c = when_blocked(verdict_in)) return *c;
    Verdict verdict = override_.forced_class ? verdict_in : voted(verdict_in);
    if (override_.forced_class) {
        verdict.cls = *override_.forced_class;
        verdict.forced = true;
        verdict.climbable = verdict.cls == ObstacleClass::Stairs || verdict.cls == ObstacleClass::Slope;
    }
    Action proposed = propose(verdict, free_side, mover_in_path);
    const bool acting = current_.action != Action::Walk && current_.action != Action::Stop;
    if (acting && proposed == Action::Walk && !verdict.forced) {
        // Released only by the same obstacle seen clearly farther away, or by a long enough quiet spell.
        const bool same_class_far = verdict.cls == current_class_ && verdict.distance.valid;
        // An avoid's turn is not cut short: half-way round, the wall seen askew reads farther than it is
        // (wall-ahead seed 3: 0.89 m for 0.57 m released the avoid after 19 frames, the robot walked on).
        const bool turning =
            (current_.action == Action::AvoidLeft || current_.action == Action::AvoidRight) &&
            issued_frames_ < params_.avoid_renew_frames;
        const bool quiet = !same_class_far && ++quiet_frames_ < params_.release_frames;
        if (turning || quiet) proposed = current_.action;
    } else if (acting && proposed != Action::Stop && !verdict.forced) {
        // A manoeuvre in force is seen through: at the foot of a flight the riser fills the view and reads as
        // a wall, on a ramp its surface as stairs, and turning away there (or changing climbs) is worse than
        // finishing. Only a release (above) or a stop ends it.
        proposed = current_.action;
        quiet_frames_ = 0;
    } else {
        quiet_frames_ = 0;
    }
    // A new climb needs its geometry: a robot cannot climb what it was given no riser, tread and count or
    // angle for (ers-robot-sim refuses such a command, as a real controller would): it stops in front until
    // the geometry is measured, or the operator takes over. A forced verdict is the operator's call and goes
    // through.
    const ObstacleGeometry& g = verdict.geometry;
    bool unmeasured = false;  // the climb this frame asks for waits for its geometry
    if (!verdict.forced && proposed != current_.action &&
        ((proposed == Action::ClimbStairs && !(g.riser_m > 0 && g.tread_m > 0 && g.steps > 0)) ||
         (proposed == Action::ClimbSlope && !(g.slope_deg > 0)))) {
        proposed = Action::Stop;
        unmeasured = true;
    }
    const bool immediate = override_.forced_class.has_value() || params_.hold_frames <= 1;
    ++issued_frames_;
    if (proposed == current_.action) {
        candidate_frames_ = 0;
        // Refresh distances and geometry from a verdict about the same obstacle only.
        if (verdict.cls == current_class_ || current_.action == Action::Walk ||
            current_.action == Action::Stop) {
            const int renewal = current_.renewal;
            current_ = make_command(proposed, verdict);
            current_.renewal = renewal;
            current_class_ = verdict.cls;
        }
        // The turn is done and the wall is not seen clear (that would have released the avoid): still
        // ahead and near, or not recognised at all (once: a wall seen askew often is not), so turn once more.
        const bool avoiding = proposed == Action::AvoidLeft || proposed == Action::AvoidRight;
        const bool wall_near = verdict.cls == ObstacleClass::Wall && verdict.distance.valid &&
                               verdict.distance.distance_m <= params_.act_distance_m;
        const bool unseen = verdict.cls == ObstacleClass::None && current_.renewal == 0;
        if (avoiding && params_.avoid_renew_frames > 0 && issued_frames_ >= params_.avoid_renew_frames &&
            current_.renewal < params_.avoid_max_renewals && (wall_near || unseen)) {
            ++current_.renewal;
            issued_frames_ = 0;
            quiet_frames_ = 0;  // the renewed turn is seen through before a release
        }
    } else {
        if (proposed == candidate_) {
            ++candidate_frames_;
        } else {
            candidate_ = proposed;
            candidate_frames_ = 1;
        }
        if (immediate || candidate_frames_ >= params_.hold_frames) {
            current_ = make_command(proposed, verdict);
            current_class_ = verdict.cls;
            candidate_frames_ = 0;
            issued_frames_ = 0;
        } else if (current_.action != Action::Walk) {
            // Keep the current command but let its figures follow the newest verdict of the same class.
            if (verdict.distance.valid) current_.distance_m = verdict.distance.distance_m;
        }
    }
    // Waited long enough for a geometry that does not come (unmeasured_patience_frames): turn away.
    unmeasured_frames_ = unmeasured && current_.action == Action::Stop ? unmeasured_frames_ + 1 : 0;
    if (params_.unmeasured_patience_frames > 0 && unmeasured_frames_ >= params_.unmeasured_patience_frames) {
        const Action a = last_free_side_ == FreeSide::Right ? Action::AvoidRight : Action::AvoidLeft;
        const std::string waited = current_.reason;
        current_ = make_command(a, verdict);
        current_class_ = verdict.cls;
        char buf[128];
        std::snprintf(buf, sizeof buf, "%s for %d frames: turning away", waited.c_str(), unmeasured_frames_);
        current_.reason = buf;
        candidate_frames_ = 0;
        issued_frames_ = 0;
        quiet_frames_ = 0;
        unmeasured_frames_ = 0;
    }
    if (range_stop_ &&
        (current_.action == Action::Walk || (range_holding_ && current_.action == Action::Stop))) {
        candidate_frames_ = 0;
        issued_frames_ = 0;
        char buf[112];
        if (params_.range_stop_patience_frames > 0 &&
            ++range_held_frames_ >= params_.range_stop_patience_frames) {
            const Action a = last_free_side_ == FreeSide::Right ? Action::AvoidRight : Action::AvoidLeft;
            current_ = make_command(a, verdict);
            current_class_ = ObstacleClass::Wall;
            std::snprintf(buf, sizeof buf, "range sensors: something %.2f m ahead for %d frames", range_m_,
                          range_held_frames_);
            range_holding_ = false;
            range_held_frames_ = 0;
        } else {
            current_ = make_command(Action::Stop, verdict);
            current_class_ = verdict.cls;
            std::snprintf(buf, sizeof buf, "range sensors: something %.2f m ahead", range_m_);
            range_holding_ = true;
        }
        current_.distance_m = range_m_;
        current_.reason = buf;
    } else {
        range_holding_ = false;
        range_held_frames_ = 0;
    }
    return current_;
}

}  // namespace ers::fusion
