#include "tracking/lk_flow.hpp"
#include "tracking/lk_tail_sums.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/video/tracking.hpp>

namespace ers::tracking {

namespace {

#if defined(__x86_64__) || defined(__i386__)
constexpr bool kSameAsOpenCv = true;  // OpenCV's x86 build runs the SSE path that this follows
#else
constexpr bool kSameAsOpenCv = false;  // NEON and others sum in another order: OpenCV's own call
#endif

constexpr int kBits = 14;                      // bilinear weights in 1/2^14 (OpenCV's W_BITS)
constexpr float kScale = 1.f / (1 << 20);      // sums of derivative products to float units
constexpr int kDeltaDeriv = 1 << (kBits - 1);  // rounding of a weighted derivative (>> 14)
constexpr int kDeltaImage = 1 << (kBits - 6);  // rounding of a weighted pixel (>> 9: 5 bits of fraction)

struct Weights {
    cv::v_int16x8 top, bottom;  // (w00, w01) and (w10, w11) repeated, for v_dotprod on zipped neighbours
};

Weights weights(float a, float b) {
    const int w00 = cvRound((1.f - a) * (1.f - b) * (1 << kBits));
    const int w01 = cvRound(a * (1.f - b) * (1 << kBits));
    const int w10 = cvRound((1.f - a) * b * (1 << kBits));
    const int w11 = (1 << kBits) - w00 - w01 - w10;
    const auto s = [](int v) { return static_cast<short>(v); };
    return {cv::v_int16x8(s(w00), s(w01), s(w00), s(w01), s(w00), s(w01), s(w00), s(w01)),
            cv::v_int16x8(s(w10), s(w11), s(w10), s(w11), s(w10), s(w11), s(w10), s(w11))};
}

/// 8 bilinear pixels of an 8-bit image from `p` on (row step `step`), with 5 bits of fraction.
cv::v_int16x8 image_at(const uchar* p, int step, const Weights& w) {
    const cv::v_int16x8 v00 = cv::v_reinterpret_as_s16(cv::v_load_expand(p));
    const cv::v_int16x8 v01 = cv::v_reinterpret_as_s16(cv::v_load_expand(p + 1));
    const cv::v_int16x8 v10 = cv::v_reinterpret_as_s16(cv::v_load_expand(p + step));
    const cv::v_int16x8 v11 = cv::v_reinterpret_as_s16(cv::v_load_expand(p + step + 1));
    cv::v_int16x8 t00, t01, t10, t11;
    cv::v_zip(v00, v01, t00, t01);
    cv::v_zip(v10, v11, t10, t11);
    const cv::v_int32x4 d = cv::v_setall_s32(kDeltaImage);
    const cv::v_int32x4 t0 = (cv::v_dotprod(t00, w.top, d) + cv::v_dotprod(t10, w.bottom)) >> (kBits - 5);
    const cv::v_int32x4 t1 = (cv::v_dotprod(t01, w.top, d) + cv::v_dotprod(t11, w.bottom)) >> (kBits - 5);
    return cv::v_pack(t0, t1);
}

/// 4 bilinear derivative pairs (Ix, Iy interleaved, CV_16SC2) from `d` on (row step `step` in shorts).
cv::v_int16x8 deriv_at(const short* d, int step, const Weights& w) {
    const cv::v_int16x8 v00 = cv::v_load(d), v01 = cv::v_load(d + 2);
    const cv::v_int16x8 v10 = cv::v_load(d + step), v11 = cv::v_load(d + step + 2);
    cv::v_int16x8 t00, t01, t10, t11;
    cv::v_zip(v00, v01, t00, t01);
    cv::v_zip(v10, v11, t10, t11);
    const cv::v_int32x4 r = cv::v_setall_s32(kDeltaDeriv);
    const cv::v_int32x4 t0 = (cv::v_dotprod(t00, w.top, r) + cv::v_dotprod(t10, w.bottom)) >> kBits;
    const cv::v_int32x4 t1 = (cv::v_dotprod(t01, w.top, r) + cv::v_dotprod(t11, w.bottom)) >> kBits;
    return cv::v_pack(t0, t1);
}

/// OpenCV's accumulation of 4 interleaved derivative pairs into the lanes of A (product, then sum).
void add_tensor(const cv::v_int16x8& pairs, cv::v_float32x4& a11, cv::v_float32x4& a12,
                cv::v_float32x4& a22) {
    const cv::v_int16x8 v = cv::v_reinterpret_as_s16(
        cv::v_interleave_pairs(cv::v_reinterpret_as_s32(cv::v_interleave_pairs(pairs))));
    cv::v_int32x4 ix, iy;
    cv::v_expand(v, ix, iy);
    const cv::v_float32x4 fx = cv::v_cvt_f32(ix), fy = cv::v_cvt_f32(iy);
    a22 = cv::v_muladd(fy, fy, a22);
    a12 = cv::v_muladd(fx, fy, a12);
    a11 = cv::v_muladd(fx, fx, a11);
}

struct Level {
    const cv::Mat* img;    // I: the image tracked from, at this level
    const cv::Mat* deriv;  // its derivatives
    const cv::Mat* next;   // J: the image tracked into
};

/// LKTrackerInvoker's body for one point at one level. `prev` is the point at this level, `next` its
/// current estimate at this level (updated in place); `win_img`, `win_deriv` hold the window. `kSide` > 0:
/// compiled for that square window (the tail loops unrolled), else `win`'s.
template <int kSide>
void track_point(const Level& lv, cv::Point2f prev, cv::Point2f& next, uchar* status, bool base, cv::Size win,
                 int max_count, double eps2, float min_eigen, short* win_img, short* win_deriv) {
    const int W = kSide > 0 ? kSide : win.width, H = kSide > 0 ? kSide : win.height;
    const cv::Point2f half((W - 1) * 0.5f, (H - 1) * 0.5f);
    const cv::Mat& I = *lv.img;
    const cv::Mat& D = *lv.deriv;
    const cv::Mat& J = *lv.next;
    prev -= half;
    const int ipx = cvFloor(prev.x), ipy = cvFloor(prev.y);
    if (ipx < -W || ipx >= D.cols || ipy < -H || ipy >= D.rows) {
        if (base) *status = 0;
        return;
    }
    const int step_i = static_cast<int>(I.step), step_j = static_cast<int>(J.step);
    const int step_d = static_cast<int>(D.step / sizeof(short));
    const int full = W & ~7;  // columns of the whole 8-pixel steps
    const int tail = W - 8;  // the last step's start, when W is no multiple of 8 (it overlaps the one before)
    const int first = full - tail;  // its first lane not yet counted

    Weights w = weights(prev.x - static_cast<float>(ipx), prev.y - static_cast<float>(ipy));
    cv::v_float32x4 q11 = cv::v_setzero_f32(), q12 = cv::v_setzero_f32(), q22 = cv::v_setzero_f32();
    float s11 = 0, s12 = 0, s22 = 0;
    for (int y = 0; y < H; ++y) {
        const uchar* src = I.ptr() + (y + ipy) * step_i + ipx;
        const short* dsrc = reinterpret_cast<const short*>(D.ptr()) + (y + ipy) * step_d + ipx * 2;
        short* wi = win_img + y * W;
        short* wd = win_deriv + y * W * 2;
        for (int x = 0; x < full; x += 8) {
            cv::v_store(wi + x, image_at(src + x, step_i, w));
            const cv::v_int16x8 d0 = deriv_at(dsrc + 2 * x, step_d, w);
            cv::v_store(wd + 2 * x, d0);
            add_tensor(d0, q11, q12, q22);
            const cv::v_int16x8 d1 = deriv_at(dsrc + 2 * x + 8, step_d, w);
            cv::v_store(wd + 2 * x + 8, d1);
            add_tensor(d1, q11, q12, q22);
        }
        if (full < W) {
            // OpenCV's scalar columns: the same integers from one more SIMD step (rewriting the overlap with
            // the values it holds), then the float sums one column at a time, as OpenCV adds them.
            cv::v_store(wi + tail, image_at(src + tail, step_i, w));
            cv::v_store(wd + 2 * tail, deriv_at(dsrc + 2 * tail, step_d, w));
            cv::v_store(wd + 2 * tail + 8, deriv_at(dsrc + 2 * tail + 8, step_d, w));
            add_tail_tensor(wd + 2 * tail, first, s11, s12, s22);
        }
    }
    s11 += cv::v_reduce_sum(q11);
    s12 += cv::v_reduce_sum(q12);
    s22 += cv::v_reduce_sum(q22);
    const float A11 = s11 * kScale, A12 = s12 * kScale, A22 = s22 * kScale;
    float det = A11 * A22 - A12 * A12;
    const float min_eig = (A22 + A11 - std::sqrt((A11 - A22) * (A11 - A22) + 4.f * A12 * A12)) / (2 * W * H);
    if (min_eig < min_eigen || det < FLT_EPSILON) {
        if (base) *status = 0;
        return;
    }
    det = 1.f / det;

    cv::Point2f pt = next - half;
    cv::Point2f prev_delta;
    alignas(16) float g1[4 * 2], g2[4 * 2];
    for (int j = 0; j < max_count; ++j) {
        const int inx = cvFloor(pt.x), iny = cvFloor(pt.y);
        if (inx < -W || inx >= J.cols || iny < -H || iny >= J.rows) {
            if (base) *status = 0;
            break;
        }
        w = weights(pt.x - static_cast<float>(inx), pt.y - static_cast<float>(iny));
        cv::v_float32x4 qb0 = cv::v_setzero_f32(), qb1 = cv::v_setzero_f32();
        float b1s = 0, b2s = 0;
        for (int y = 0; y < H; ++y) {
            const uchar* jp = J.ptr() + (y + iny) * step_j + inx;
            const short* wi = win_img + y * W;
            const short* wd = win_deriv + y * W * 2;
            for (int x = 0; x < full; x += 8) {
                const cv::v_int16x8 diff = image_at(jp + x, step_j, w) - cv::v_load(wi + x);
                cv::v_int16x8 d2, d1, v10, v11, v00, v01;
                cv::v_zip(diff, diff, d2, d1);
                cv::v_zip(cv::v_load(wd + 2 * x), cv::v_load(wd + 2 * x + 8), v10, v11);
                cv::v_zip(d2, d1, v00, v01);
                qb0 = qb0 + cv::v_cvt_f32(cv::v_dotprod(v00, v10));
                qb1 = qb1 + cv::v_cvt_f32(cv::v_dotprod(v01, v11));
            }
            if (full < W) {
                const cv::v_int16x8 diff = image_at(jp + tail, step_j, w) - cv::v_load(wi + tail);
                cv::v_int16x8 ix, iy;
                cv::v_load_deinterleave(wd + 2 * tail, ix, iy);
                cv::v_int32x4 lo, hi;
                cv::v_mul_expand(diff, ix, lo, hi);
                cv::v_store_aligned(g1, cv::v_cvt_f32(lo)), cv::v_store_aligned(g1 + 4, cv::v_cvt_f32(hi));
                cv::v_mul_expand(diff, iy, lo, hi);
                cv::v_store_aligned(g2, cv::v_cvt_f32(lo)), cv::v_store_aligned(g2 + 4, cv::v_cvt_f32(hi));
                for (int k = first; k < 8; ++k) {
                    b1s += g1[k];
                    b2s += g2[k];
                }
            }
        }
        cv::v_float32x4 qf0, qf1;
        cv::v_recombine(cv::v_interleave_pairs(qb0 + qb1), cv::v_setzero_f32(), qf0, qf1);
        b1s += cv::v_reduce_sum(qf0);
        b2s += cv::v_reduce_sum(qf1);
        const float b1 = b1s * kScale, b2 = b2s * kScale;
        const cv::Point2f delta(static_cast<float>((A12 * b2 - A22 * b1) * det),
                                static_cast<float>((A12 * b1 - A11 * b2) * det));
        pt += delta;
        next = pt + half;
        if (delta.ddot(delta) <= eps2) break;
        if (j > 0 && std::abs(delta.x + prev_delta.x) < 0.01 && std::abs(delta.y + prev_delta.y) < 0.01) {
            next -= delta * 0.5f;
            break;
        }
        prev_delta = delta;
    }
}

/// calcOpticalFlowPyrLK's reading of a pyramid: levels, and 2 Mats per level when it holds derivatives.
int pyramid_levels(const std::vector<cv::Mat>& pyr, int& step) {
    int levels = static_cast<int>(pyr.size()) - 1;
    step = 1;
    if (levels % 2 == 1 && pyr[0].channels() * 2 == pyr[1].channels() && pyr[1].depth() == CV_16S) {
        step = 2;
        levels /= 2;
    }
    return levels;
}

}  // namespace

void lk_flow(const std::vector<cv::Mat>& prev_pyr, const std::vector<cv::Mat>& next_pyr,
             const std::vector<cv::Point2f>& prev_pts, std::vector<cv::Point2f>& next_pts,
             std::vector<uchar>& status, cv::Size win, int max_level, cv::TermCriteria criteria, int flags,
             double min_eigen) {
    int step1 = 1, step2 = 1;
    const int levels1 = prev_pyr.empty() ? -1 : pyramid_levels(prev_pyr, step1);
    const int levels2 = next_pyr.empty() ? -1 : pyramid_levels(next_pyr, step2);
    const bool own = kSameAsOpenCv && win.width >= 8 && win.height > 2 && max_level >= 0 && levels1 >= 0 &&
                     levels2 >= 0 && step1 == 2 && prev_pyr[0].type() == CV_8UC1 &&
                     next_pyr[0].type() == CV_8UC1 && (flags & cv::OPTFLOW_LK_GET_MIN_EIGENVALS) == 0 &&
                     (!(flags & cv::OPTFLOW_USE_INITIAL_FLOW) || next_pts.size() == prev_pts.size());
    if (!own) {
        cv::calcOpticalFlowPyrLK(prev_pyr, next_pyr, prev_pts, next_pts, status, cv::noArray(), win,
                                 max_level, criteria, flags, min_eigen);
        return;
    }
    const std::size_t n = prev_pts.size();
    if (n == 0) {
        next_pts.clear();
        status.clear();
        return;
    }
    next_pts.resize(n);
    status.assign(n, 1);
    max_level = std::min({max_level, levels1, levels2});
    const int max_count =
        (criteria.type & cv::TermCriteria::COUNT) ? std::clamp(criteria.maxCount, 0, 100) : 30;
    double eps = (criteria.type & cv::TermCriteria::EPS) ? std::clamp(criteria.epsilon, 0., 10.) : 0.01;
    eps *= eps;
    std::vector<short> buf(static_cast<std::size_t>(win.area()) * 3);
    const bool initial = (flags & cv::OPTFLOW_USE_INITIAL_FLOW) != 0;
    for (int level = max_level; level >= 0; --level) {
        const Level lv{&prev_pyr[level * step1], &prev_pyr[level * step1 + 1], &next_pyr[level * step2]};
        CV_Assert(lv.img->size() == lv.next->size());
        const float scale = static_cast<float>(1. / (1 << level));
        for (std::size_t i = 0; i < n; ++i) {
            const cv::Point2f prev = prev_pts[i] * scale;
            cv::Point2f next =
                level == max_level ? (initial ? next_pts[i] * scale : prev) : next_pts[i] * 2.f;
            if (win == cv::Size(15, 15))  // the trackers' window
                track_point<15>(lv, prev, next, &status[i], level == 0, win, max_count, eps,
                                static_cast<float>(min_eigen), buf.data(), buf.data() + win.area());
            else
                track_point<0>(lv, prev, next, &status[i], level == 0, win, max_count, eps,
                               static_cast<float>(min_eigen), buf.data(), buf.data() + win.area());
            next_pts[i] = next;
        }
    }
}

}  // namespace ers::tracking
