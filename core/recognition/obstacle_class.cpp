#include "recognition/obstacle_class.hpp"

namespace ers::recognition {

const char* to_string(ObstacleClass c) {
    switch (c) {
        case ObstacleClass::Wall:
            return "wall";
        case ObstacleClass::Stairs:
            return "stairs";
        case ObstacleClass::Slope:
            return "slope";
        case ObstacleClass::None:
            break;
    }
    return "none";
}

ObstacleClass obstacle_class_from_string(const std::string& s, bool* ok) {
    if (ok) *ok = true;
    if (s == "wall") return ObstacleClass::Wall;
    if (s == "stairs") return ObstacleClass::Stairs;
    if (s == "slope") return ObstacleClass::Slope;
    if (s != "none" && ok) *ok = false;
    return ObstacleClass::None;
}

}  // namespace ers::recognition
