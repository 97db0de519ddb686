#pragma once
// The structure-tensor sums of a window row's last columns, as OpenCV 4.6's x86 LK adds them: its SSE loop
// takes 8 pixels at a time and leaves the rest to scalar float sums, one column after another. Here those
// columns' integer products come from one more 8-pixel SIMD step that overlaps the previous one (exact in
// any order), and only the float sums are scalar, in OpenCV's order, so every float is the same.
// Shared by lk_flow (the tracking window) and lk_min_eigen_at (the corner test).
//   add_tail_tensor(row + 2 * (win - 8), x - (win - 8), s11, s12, s22);

#include <opencv2/core/hal/intrin.hpp>

namespace ers::tracking {

/// Adds Ix^2, Ix Iy, Iy^2 of the derivative pairs `pairs[first..8)` (8 interleaved (Ix, Iy) shorts pairs
/// from `pairs`) to s11, s12, s22, one pair at a time.
inline void add_tail_tensor(const short* pairs, int first, float& s11, float& s12, float& s22) {
    cv::v_int16x8 ix, iy;
    cv::v_load_deinterleave(pairs, ix, iy);
    cv::v_int32x4 lo, hi;
    alignas(16) float p11[8], p12[8], p22[8];
    cv::v_mul_expand(ix, ix, lo, hi);
    cv::v_store_aligned(p11, cv::v_cvt_f32(lo)), cv::v_store_aligned(p11 + 4, cv::v_cvt_f32(hi));
    cv::v_mul_expand(ix, iy, lo, hi);
    cv::v_store_aligned(p12, cv::v_cvt_f32(lo)), cv::v_store_aligned(p12 + 4, cv::v_cvt_f32(hi));
    cv::v_mul_expand(iy, iy, lo, hi);
    cv::v_store_aligned(p22, cv::v_cvt_f32(lo)), cv::v_store_aligned(p22 + 4, cv::v_cvt_f32(hi));
    for (int k = first; k < 8; ++k) {
        s11 += p11[k];
        s12 += p12[k];
        s22 += p22[k];
    }
}

}  // namespace ers::tracking
