#pragma once
// Haar-like features (paper 2.3.2, Fig. 8; Viola & Jones 2001, Lienhart & Maydt 2002): weighted sums of
// two or three upright rectangles inside the detection window, in OpenCV's cascade convention (the first
// rectangle is the whole feature with weight -1, the others carry positive weights so that a flat patch
// gives 0). Kinds: edges (two halves), lines (three thirds), centre-surround, and the four-square diagonal.
//   auto pool = enumerate_haar_features({25, 25});            // every position and scale in the window
//   float v = pool[i].evaluate(sample.sum_ptr(), sample.step()) * sample.norm_factor;

#include <array>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "recognition/integral_image.hpp"

namespace ers::recognition {

enum class HaarKind { EdgeHorizontal, EdgeVertical, LineHorizontal, LineVertical, CentreSurround, Diagonal };

struct HaarFeature {
    struct WeightedRect {
        cv::Rect rect;  // window pixels
        float weight = 0.f;
    };
    HaarKind kind = HaarKind::EdgeHorizontal;
    std::array<WeightedRect, 3> rects{};  // unused ones have weight 0 (as OpenCV's RECT_NUM = 3)
    int count = 0;                        // rectangles in use (2 or 3)

    /// The un-normalised feature value exactly as OpenCV's HaarEvaluator::OptFeature::calc computes it (float
    /// arithmetic). `sum` is the window's integral image with row step `step` ints.
    float evaluate(const int* sum, int step) const {
        float v = rects[0].weight * rect_sum(sum, step, rects[0].rect) +
                  rects[1].weight * rect_sum(sum, step, rects[1].rect);
        if (rects[2].weight != 0.0f) v += rects[2].weight * rect_sum(sum, step, rects[2].rect);
        return v;
    }
};

/// Which kinds enumerate_haar_features makes, and the smallest cell (the unit the feature is split into).
struct HaarFeatureParams {
    bool edges = true;
    bool lines = true;
    bool centre_surround = true;
    bool diagonal = true;
    int min_cell_px = 1;       // smallest side of one cell of the feature, pixels
    int position_step_px = 1;  // step of positions (1 = all positions)
};

/// Every feature of the enabled kinds at all positions and scales inside `window`.
std::vector<HaarFeature> enumerate_haar_features(cv::Size window, const HaarFeatureParams& params = {});

/// The feature for a given kind at cell origin (x, y) with cell size (cw, ch), or count 0 if it does not fit.
HaarFeature make_haar_feature(HaarKind kind, int x, int y, int cw, int ch, cv::Size window);

const char* to_string(HaarKind k);

}  // namespace ers::recognition
