#include "common/obstacle_class.hpp"

namespace ers {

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

ObstacleClass obstacle_class_from_string(const std::string& text, bool* ok) {
    if (ok) *ok = true;
    if (text == "wall") return ObstacleClass::Wall;
    if (text == "stairs") return ObstacleClass::Stairs;
    if (text == "slope") return ObstacleClass::Slope;
    if (text != "none" && ok) *ok = false;
    return ObstacleClass::None;
}

}  // namespace ers
