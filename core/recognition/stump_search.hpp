#pragma once
// The boosting round's inner loop (haar_cascade_trainer.hpp): the best decision stump on one Haar feature.
// Samples are visited in the feature's sorted order with running sums of the weights left of the split;
// every split between two distinct values is a candidate. Gentle AdaBoost scores a split by its weighted
// squared error, Discrete by its weighted misclassification.
//
// Most candidates lose by far, and the Gentle error needs two divisions per candidate: the search first asks
// a division-free question (both sides of the comparison times wl * wr > 0, with a margin far above its
// rounding error) and divides only for the candidates that may win. The stump found is the one the plain
// search finds, bit for bit (test_stump_search.cpp), so a cascade trained before is trained again.

#include <cstdint>

#include "recognition/haar_cascade_trainer.hpp"

namespace ers::recognition {

/// A sample's boosting weight and that weight times its label (+1 / -1), side by side: the search reads
/// both for each sample, in the feature's sorted order.
struct BoostWeight {
    double w = 0, wy = 0;
};

/// Samples with value < threshold vote `left`, the others `right`.
struct StumpSplit {
    int pool_index = -1;  // the feature (set by the caller; -1: no split found)
    float threshold = 0, left = 0, right = 0;
    double error = 1e300;
};

/// The best split of one feature. `sorted` holds the n samples' values in ascending order, sample order[k]
/// having value sorted[k]; w_total, wy_total and wpos_total are the sums of w, of wy and of the positives' w.
StumpSplit best_stump(const float* sorted, const std::uint16_t* order, int n, const BoostWeight* weights,
                      double w_total, double wy_total, double wpos_total, BoostType boost);

}  // namespace ers::recognition
