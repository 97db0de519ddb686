#include "tracking/track_drawing.hpp"

#include <opencv2/imgproc.hpp>
#include <string>

namespace ers::tracking {

cv::Scalar object_colour(int id) {
    static const cv::Scalar palette[] = {{0, 0, 255},   {0, 200, 255}, {255, 0, 255}, {255, 128, 0},
                                         {0, 255, 128}, {128, 0, 255}, {255, 255, 0}, {0, 128, 255}};
    if (id < 0) return {160, 160, 160};
    return palette[id % 8];
}

void draw_tracking(cv::Mat& frame, const TrackResult& result) {
    if (frame.empty() || frame.type() != CV_8UC3) return;
    for (const auto& f : result.flow) {
        const cv::Scalar colour = f.object ? cv::Scalar(0, 0, 255) : cv::Scalar(0, 200, 0);
        cv::line(frame, f.from, f.to, colour, 1, cv::LINE_AA);
        cv::circle(frame, f.to, 1, colour, -1, cv::LINE_AA);
    }
    for (const auto& o : result.objects) {
        const cv::Scalar c = object_colour(o.id);
        cv::rectangle(frame, o.bbox, c, 1);
        cv::circle(frame, o.centre, 6, c, 2, cv::LINE_AA);
        cv::putText(frame, std::to_string(o.id), o.bbox.tl() + cv::Point(2, 12), cv::FONT_HERSHEY_SIMPLEX,
                    0.4, c, 1, cv::LINE_AA);
    }
}

}  // namespace ers::tracking
