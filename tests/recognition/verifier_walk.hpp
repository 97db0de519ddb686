// The verifier's walk over a frame's cascade boxes, mirrored from detect() and detection_margin() alone:
// the stream rules' tests (the verifier window, the drift rule, the wall memory) check the box each rule
// keeps against it.
#pragma once

#include <opencv2/core.hpp>

#include "recognition/obstacle_recognizer.hpp"

namespace ers::recognition::testing {

struct VerifierWalk {
    cv::Rect accepted;  // the first box the verifier accepts (recognize()'s walk); empty: none
    double accepted_margin = 0.0;
    cv::Rect best;  // the box the verifier scores highest, accepted or not; empty: no box
    double best_margin = 0.0;
};

/// Every box clipped to the frame; `skip_fallback`: the wall fallback's boxes are left out, as the window
/// and the memory leave them.
inline VerifierWalk verifier_walk(const ObstacleRecognizer& rec, const cv::Mat& grey, bool skip_fallback) {
    const cv::Rect image(0, 0, grey.cols, grey.rows);
    VerifierWalk w;
    for (const Detection& d : rec.detect(grey)) {
        const cv::Rect b = d.box & image;
        if (b.area() <= 0 || (skip_fallback && d.fallback)) continue;
        const double m = rec.detection_margin(grey, d.box);
        if (m > 0 && w.accepted.area() <= 0) w.accepted = b, w.accepted_margin = m;
        if (w.best.area() <= 0 || m > w.best_margin) w.best = b, w.best_margin = m;
    }
    return w;
}

}  // namespace ers::recognition::testing
