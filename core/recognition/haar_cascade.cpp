#include "recognition/haar_cascade.hpp"

namespace ers::recognition {

double HaarCascade::stage_sum(int stage, const WindowSample& s) const {
    double sum = 0.0;  // as OpenCV: float leaves summed in a double
    const int* p = s.sum_ptr();
    const int step = s.step();
    for (const HaarStump& st : stages[static_cast<std::size_t>(stage)].stumps) {
        const float v = features[static_cast<std::size_t>(st.feature)].evaluate(p, step) * s.norm_factor;
        sum += v < st.threshold ? st.left : st.right;
    }
    return sum;
}

bool HaarCascade::stage_passes(int stage, const WindowSample& s) const {
    return !(stage_sum(stage, s) < stages[static_cast<std::size_t>(stage)].threshold - kStageThresholdEps);
}

int HaarCascade::evaluate(const int* sum, int step, float norm_factor) const {
    for (std::size_t k = 0; k < stages.size(); ++k) {
        // OpenCV accumulates in a double `tmp` over float leaves and compares with a float threshold.
        double total = 0;
        for (const HaarStump& st : stages[k].stumps) {
            const float v = features[static_cast<std::size_t>(st.feature)].evaluate(sum, step) * norm_factor;
            total += v < st.threshold ? st.left : st.right;
        }
        if (total < stages[k].threshold - kStageThresholdEps) return -static_cast<int>(k);
    }
    return 1;
}

int HaarCascade::evaluate(const WindowSample& s) const {
    if (!s.valid) return -1;
    return evaluate(s.sum_ptr(), s.step(), s.norm_factor);
}

int HaarCascade::weak_count() const {
    int n = 0;
    for (const auto& s : stages) n += static_cast<int>(s.stumps.size());
    return n;
}

std::vector<ScanHit> scan_cascade(const HaarCascade& cascade, const cv::Mat& grey, double scale_factor,
                                  int max_hits, int position_step) {
    std::vector<ScanHit> hits;
    const cv::Size w = cascade.window;
    const cv::Rect nr = norm_rect(w);
    const double area = nr.area();
    for (const PyramidLevel& l : build_pyramid(grey, w, scale_factor)) {
        const int* sum = l.sum.ptr<int>();
        const int step = static_cast<int>(l.sum.step1());
        const double* sq = l.sqsum.ptr<double>();
        const int qstep = static_cast<int>(l.sqsum.step1());
        const int ystep = position_step > 0 ? position_step : l.ystep;
        for (int y = 0; y + w.height < l.sum.rows; y += ystep) {
            for (int x = 0; x + w.width < l.sum.cols; x += ystep) {
                const int* p = sum + y * step + x;
                const int s = rect_sum(p, step, nr);
                const double* q = sq + y * qstep + x;
                const double qs = q[nr.y * qstep + nr.x] - q[nr.y * qstep + nr.x + nr.width] -
                                  q[(nr.y + nr.height) * qstep + nr.x] +
                                  q[(nr.y + nr.height) * qstep + nr.x + nr.width];
                bool ok = false;
                const float nf = window_norm_factor(s, static_cast<unsigned>(qs), area, &ok);
                if (!ok) continue;
                if (cascade.evaluate(p, step, nf) != 1) continue;
                ScanHit h;
                h.box = cv::Rect(cvRound(x * l.scale), cvRound(y * l.scale), cvRound(w.width * l.scale),
                                 cvRound(w.height * l.scale));
                h.crop = l.image(cv::Rect(x, y, w.width, w.height)).clone();
                hits.push_back(std::move(h));
                if (max_hits > 0 && static_cast<int>(hits.size()) >= max_hits) return hits;
            }
        }
    }
    return hits;
}

}  // namespace ers::recognition
