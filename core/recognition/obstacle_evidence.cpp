#include "recognition/obstacle_evidence.hpp"

#include <algorithm>
#include <limits>
#include <vector>

#include "recognition/training_samples.hpp"

namespace ers::recognition {

double box_iou(const cv::Rect& a, const cv::Rect& b) {
    const double i = (a & b).area();
    const double u = static_cast<double>(a.area()) + static_cast<double>(b.area()) - i;
    return u > 0 ? i / u : 0.0;
}

double overlap_of_smaller(const cv::Rect& a, const cv::Rect& b) {
    const double m = std::min(a.area(), b.area());
    return m > 0 ? (a & b).area() / m : 0.0;
}

ObstacleClass ObstacleEvidence::add(const cv::Rect& box, ObstacleClass cls, int frames) {
    if (frames <= 1) {
        run_.clear();
        return cls;
    }
    if (!run_.empty() && box_iou(run_.back().box, box) < kMinIou) run_.clear();  // another obstacle
    run_.push_back({box, cls});
    while (static_cast<int>(run_.size()) > frames) run_.pop_front();
    std::vector<int> earlier;
    for (std::size_t i = 0; i + 1 < run_.size(); ++i) earlier.push_back(static_cast<int>(run_[i].cls));
    return static_cast<ObstacleClass>(majority_class(static_cast<int>(cls), earlier));
}

void ObstacleEvidence::miss() {
    if (!run_.empty()) run_.pop_front();
}

void VerifierWindow::add(const cv::Rect& box, double margin, int frames) {
    frames_.push_back({box, box.area() > 0 ? margin : 0.0});
    while (static_cast<int>(frames_.size()) > std::max(frames, 1)) frames_.pop_front();
}

double VerifierWindow::mean_margin(const cv::Rect& box) const {
    if (frames_.empty()) return 0.0;
    double sum = 0.0;
    for (const Frame& f : frames_)
        if (f.box.area() > 0 && box_iou(f.box, box) >= ObstacleEvidence::kMinIou) sum += f.margin;
    return sum / static_cast<double>(frames_.size());
}

void RecentBoxes::add(const cv::Rect& box, int frames) {
    frames_.push_back(box);
    while (static_cast<int>(frames_.size()) > std::max(frames, 1)) frames_.pop_front();
}

int WallMemory::count(const cv::Rect& box, double min_iou) const {
    int n = 0;
    for (const cv::Rect& f : frames_)
        if (f.area() > 0 && box_iou(f, box) >= min_iou) ++n;
    return n;
}

double LateralDrift::drift_px(const cv::Rect& box) const {
    double n = 0, st = 0, sx = 0, stt = 0, stx = 0;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
        const cv::Rect& f = frames_[i];
        if (f.area() <= 0 || box_iou(f, box) < ObstacleEvidence::kMinIou) continue;
        const double t = static_cast<double>(i), x = f.x + 0.5 * f.width;
        n += 1;
        st += t;
        sx += x;
        stt += t * t;
        stx += t * x;
    }
    const double var = stt - st * st / std::max(n, 1.0);
    if (n < kMinBoxes || !(var > 0)) return std::numeric_limits<double>::quiet_NaN();
    return (stx - st * sx / n) / var;
}

}  // namespace ers::recognition
