#pragma once
// Moving objects as ray-caster primitives: a walking human figure (torso, head, two arms and two legs that
// swing with the walking phase, facing the path heading), a rolling ball (its texture turns as it rolls) and
// a cart (a box body on four wheels). Issue 2's "moving objects"; the paper's pedestrians (section 3.1).
//   detail::add_mover(mover, t, geometry);   // appends its materials and primitives

#include "sim/raycast.hpp"

namespace ers::sim::detail {

/// Pose of a mover at time t: position (world xy), heading (rad), distance walked along the path (m) and
/// whether it is moving right now.
struct MoverState {
    Eigen::Vector2d xy{0, 0};
    double heading = 0.0;
    double travelled_m = 0.0;
    bool moving = false;
};

MoverState mover_state(const Mover& m, double t);

/// Appends the mover's primitives (all labelled label::kMoverBase + m.id) and materials to g.
void add_mover(const Mover& m, double t, Geometry& g);

}  // namespace ers::sim::detail
