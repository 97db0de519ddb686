#pragma once
// What an obstacle ahead is (paper 2.3.4, Fig. 11): a wall (not climbable: avoid), or a climbable obstacle
// that is stairs or a slope; None is an even surface. One type for the ground truth, the recogniser and
// fusion.
//   ObstacleClass c = obstacle_class_from_string("stairs");  bool up = is_climbable(c);

#include <string>

namespace ers {

enum class ObstacleClass { None, Wall, Stairs, Slope };

/// "none", "wall", "stairs", "slope" (the names used in JSON streams and in ground truth).
const char* to_string(ObstacleClass c);
/// The inverse of to_string; anything else gives None and sets *ok to false when given.
ObstacleClass obstacle_class_from_string(const std::string& s, bool* ok = nullptr);
/// Stairs and slopes are climbable; a wall is not; None (even surface) has nothing to climb (false).
inline bool is_climbable(ObstacleClass c) {
    return c == ObstacleClass::Stairs || c == ObstacleClass::Slope;
}

}  // namespace ers
