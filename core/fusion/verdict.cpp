#include "fusion/verdict.hpp"

namespace ers::fusion {

const char* to_string(DistanceSource s) {
    switch (s) {
        case DistanceSource::Camera:
            return "camera";
        case DistanceSource::Ultrasonic:
            return "ultrasonic";
        case DistanceSource::Infrared:
            return "infrared";
    }
    return "unknown";
}

}  // namespace ers::fusion
