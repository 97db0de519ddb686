#pragma once
// What the recogniser says an obstacle is (paper 2.3.4, Fig. 11): the project-wide ers::ObstacleClass, named
// in the recogniser's namespace as well.
//   ObstacleClass c = obstacle_class_from_string("stairs");  bool up = is_climbable(c);

#include "common/obstacle_class.hpp"

namespace ers::recognition {

using ers::is_climbable;
using ers::obstacle_class_from_string;
using ers::ObstacleClass;  // one type across ground truth, recognition and fusion (common/obstacle_class.hpp)
using ers::to_string;

}  // namespace ers::recognition
