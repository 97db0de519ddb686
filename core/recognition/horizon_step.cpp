#include "recognition/horizon_step.hpp"

#include <algorithm>
#include <vector>

namespace ers::recognition {

HorizonLine horizon_line(const CameraIntrinsics& K, const CameraPose& pose, cv::Size frame) {
    HorizonLine h;
    if (K.width <= 0 || K.height <= 0 || frame.width <= 0 || frame.height <= 0) return h;
    CameraPose heading = pose;  // the floor far ahead along the heading, as floor_row_px looks at it
    heading.position = Eigen::Vector3d(0.0, 0.0, std::max(pose.position.z(), 1e-3));
    heading.yaw = 0.0;
    constexpr double kFar = 1e4;  // metres: the floor row there is the horizon's to 0.02 px
    cv::Point2d a, b;
    for (auto [y, px] : {std::pair{-0.1 * kFar, &a}, std::pair{0.1 * kFar, &b}}) {
        const Eigen::Vector3d c = heading.world_to_camera(Eigen::Vector3d(kFar, y, 0.0));
        if (!(c.z() > 1e-6)) return h;
        *px = K.project(c);
    }
    if (std::abs(b.x - a.x) < 1e-9) return h;
    const double slope = (b.y - a.y) / (b.x - a.x);
    const double sy = static_cast<double>(frame.height) / K.height;
    h.left = (a.y + slope * (0.0 - a.x)) * sy;
    h.right = (a.y + slope * (K.width - a.x)) * sy;
    h.width = frame.width;
    return h;
}

namespace {
// The box's middle columns and the parameters in this frame's pixels.
struct StepGeometry {
    int c0 = 0, c1 = 0, band = 1, gap = 0, search = 0;
    double centre_row = NAN;  // the horizon's row at the box's middle column
};

bool step_geometry(const cv::Mat& grey, const cv::Rect& b, const HorizonLine& horizon,
                   const HorizonStepParams& params, StepGeometry& g) {
    if (!horizon.valid() || b.area() <= 0 || grey.type() != CV_8UC1) return false;
    const double k = grey.rows / 240.0;  // the parameters are for a 240-row frame
    g.band = std::max(1, static_cast<int>(std::lround(params.band_px * k)));
    g.gap = std::max(0, static_cast<int>(std::lround(params.gap_px * k)));
    g.search = std::max(0, static_cast<int>(std::lround(params.search_px * k)));
    g.centre_row = horizon.at(b.x + 0.5 * b.width);
    g.c0 = b.x + static_cast<int>(std::lround(params.side_fraction * b.width));
    g.c1 = b.x + b.width - static_cast<int>(std::lround(params.side_fraction * b.width));
    return g.c1 > g.c0;
}

// The signed median over the columns of (mean of the band above - mean of the band below) the horizon
// moved down by `shift` rows; NaN when fewer than half the columns have both bands inside the frame.
double median_step(const cv::Mat& grey, const HorizonLine& horizon, const StepGeometry& g, int shift,
                   std::vector<double>& diffs) {
    diffs.clear();
    for (int c = g.c0; c < g.c1; ++c) {
        const int v = static_cast<int>(std::lround(horizon.at(c + 0.5))) + shift;
        const int up0 = v - g.gap - g.band, up1 = v - g.gap;              // rows [up0, up1)
        const int down0 = v + g.gap + 1, down1 = v + g.gap + 1 + g.band;  // rows [down0, down1)
        if (up0 < 0 || down1 > grey.rows) continue;
        double up = 0.0, down = 0.0;
        for (int r = up0; r < up1; ++r) up += grey.at<std::uint8_t>(r, c);
        for (int r = down0; r < down1; ++r) down += grey.at<std::uint8_t>(r, c);
        diffs.push_back((up - down) / g.band);
    }
    if (diffs.size() * 2 < static_cast<std::size_t>(g.c1 - g.c0)) return NAN;
    auto mid = diffs.begin() + static_cast<std::ptrdiff_t>(diffs.size() / 2);
    std::nth_element(diffs.begin(), mid, diffs.end());
    return *mid;
}
}  // namespace

double horizon_step(const cv::Mat& grey, const cv::Rect& box, const HorizonLine& horizon,
                    const HorizonStepParams& params) {
    const cv::Rect b = box & cv::Rect(0, 0, grey.cols, grey.rows);
    StepGeometry g;
    if (!step_geometry(grey, b, horizon, params, g)) return 0.0;
    if (!(g.centre_row >= b.y && g.centre_row < b.y + b.height)) return 0.0;  // no horizon in the box
    std::vector<double> diffs;
    diffs.reserve(static_cast<std::size_t>(g.c1 - g.c0));
    double best = 0.0;
    for (int shift = -g.search; shift <= g.search; ++shift) {
        const double m = median_step(grey, horizon, g, shift, diffs);
        if (std::isfinite(m)) best = std::max(best, std::abs(m));
    }
    return best;
}

double floor_step(const cv::Mat& grey, const cv::Rect& box, const HorizonLine& horizon,
                  const HorizonStepParams& params) {
    const cv::Rect b = box & cv::Rect(0, 0, grey.cols, grey.rows);
    StepGeometry g;
    if (!step_geometry(grey, b, horizon, params, g)) return 0.0;
    // from below the horizon's own step (and its search) down to the box's bottom
    const int first = std::max(g.search + 2 * g.gap + 2 * g.band + 1,
                               static_cast<int>(std::ceil(b.y - g.centre_row)) + g.gap + g.band);
    const int last = static_cast<int>(std::floor(b.y + b.height - g.centre_row)) - g.gap - g.band - 1;
    std::vector<double> diffs;
    diffs.reserve(static_cast<std::size_t>(g.c1 - g.c0));
    double best = 0.0;
    for (int shift = first; shift <= last; ++shift) {
        const double m = median_step(grey, horizon, g, shift, diffs);
        if (std::isfinite(m)) best = std::max(best, std::abs(m));
    }
    return best;
}

double horizon_place(const cv::Rect& box, const HorizonLine& horizon) {
    if (!horizon.valid() || box.area() <= 0) return NAN;
    return (horizon.at(box.x + 0.5 * box.width) - box.y) / box.height;
}

}  // namespace ers::recognition
