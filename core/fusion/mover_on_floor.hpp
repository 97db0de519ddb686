#pragma once
// A tracked mover placed on the floor by fusion (ObstacleFusionOutput::movers).
//   for (const MoverOnFloor& m : fusion_output.movers) if (m.in_path) ...

#include "fusion/verdict.hpp"  // kNaN

namespace ers::fusion {

/// Where a moving object stands: its box's bottom centre taken as its foot on the floor (a person's feet, a
/// cart's wheels). The walking decision stops for a mover in the corridor nearer than
/// DecisionParams::mover_stop_distance_m; the console shows the distance beside the mover's id.
struct MoverOnFloor {
    double distance_m = kNaN;  // ahead of the camera, along the heading (NaN: the foot is not on the floor
                               // in front within the ground plane's range, e.g. the box ends above the
                               // horizon). The box holds the tracker's corners, often the shadow at the
                               // feet too, so it reads nearer than the mover (docs/fusion.md "Movers").
    double lateral_m = kNaN;   // to the left of the heading (negative: right)
    bool cut_off = false;      // the box reaches the frame's bottom edge: the foot is out of view, so the
                               // object is nearer than distance_m says (an upper bound)
    bool in_path = false;      // in the walking corridor and nearer than the stop distance
};

}  // namespace ers::fusion
