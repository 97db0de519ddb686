#include "tracking/klt_tracker.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "tracking/lk_flow.hpp"
#include "tracking/lk_tail_sums.hpp"

namespace ers::tracking {

float lk_min_eigen_at(const cv::Mat& deriv, cv::Point p, int win, float* det) {
    CV_Assert(deriv.type() == CV_16SC2);
    // lkpyramid.cpp (LKTrackerInvoker): at an integer position the bilinear weights are (1, 0, 0, 0), so
    // each window pixel's derivative is the stored one. Its SSE loop takes 8 pixels of a row per step, in
    // two halves of 4 that accumulate into the same 4 float lanes; the row's remaining pixels go to a
    // scalar float sum; at the end the lanes are added as (0 + 2) + (1 + 3) onto the scalar sum.
    // The products are exact in float (|Scharr| <= 4080), the sums are not: hence the same order.
    const int half = (win - 1) / 2;
    const std::ptrdiff_t step = static_cast<std::ptrdiff_t>(deriv.step / sizeof(short));
    const short* base = reinterpret_cast<const short*>(deriv.data);
    cv::v_float32x4 q11 = cv::v_setzero_f32(), q12 = cv::v_setzero_f32(), q22 = cv::v_setzero_f32();
    float s11 = 0, s12 = 0, s22 = 0;
    for (int y = 0; y < win; ++y) {
        const short* row = base + static_cast<std::ptrdiff_t>(p.y - half + y) * step + 2 * (p.x - half);
        int x = 0;
        for (; x <= win - 8; x += 8) {
            cv::v_int16x8 ix, iy;
            cv::v_load_deinterleave(row + 2 * x, ix, iy);
            cv::v_int32x4 ix0, ix1, iy0, iy1;
            cv::v_expand(ix, ix0, ix1);
            cv::v_expand(iy, iy0, iy1);
            const cv::v_float32x4 fx0 = cv::v_cvt_f32(ix0), fy0 = cv::v_cvt_f32(iy0);
            const cv::v_float32x4 fx1 = cv::v_cvt_f32(ix1), fy1 = cv::v_cvt_f32(iy1);
            q22 = q22 + fy0 * fy0;  // a product, then a sum: OpenCV's v_muladd without FMA
            q12 = q12 + fx0 * fy0;
            q11 = q11 + fx0 * fx0;
            q22 = q22 + fy1 * fy1;
            q12 = q12 + fx1 * fy1;
            q11 = q11 + fx1 * fx1;
        }
        if (x < win && win >= 8) {
            // The scalar columns' products from one more (overlapping) SIMD step, summed one by one in
            // OpenCV's order (as lk_flow does).
            const int tail = win - 8;
            add_tail_tensor(row + 2 * tail, x - tail, s11, s12, s22);
            x = win;
        }
        for (; x < win; ++x) {
            const int ix = row[2 * x], iy = row[2 * x + 1];
            s11 += static_cast<float>(ix * ix);
            s12 += static_cast<float>(ix * iy);
            s22 += static_cast<float>(iy * iy);
        }
    }
    float l11[4], l12[4], l22[4];
    cv::v_store(l11, q11);
    cv::v_store(l12, q12);
    cv::v_store(l22, q22);
    s11 += (l11[0] + l11[2]) + (l11[1] + l11[3]);
    s12 += (l12[0] + l12[2]) + (l12[1] + l12[3]);
    s22 += (l22[0] + l22[2]) + (l22[1] + l22[3]);
    const float scale = 1.f / (1 << 20);
    const float a11 = s11 * scale, a12 = s12 * scale, a22 = s22 * scale;
    if (det) *det = a11 * a22 - a12 * a12;
    return (a22 + a11 - std::sqrt((a11 - a22) * (a11 - a22) + 4.f * a12 * a12)) /
           static_cast<float>(2 * win * win);
}

namespace {

/// At least `n` elements, never fewer: the top-up's regions differ in size from call to call, and a
/// resize back up would zero the regrown part (every element used is written before it is read).
template <typename T>
void grow(std::vector<T>& v, std::size_t n) {
    if (v.size() < n) v.resize(n);
}

/// goodFeaturesToTrack's selection on a score map `eig` (floor, 3x3 maxima, sort, minimum distance).
void select_corners(const cv::Mat& eig, std::vector<cv::Point2f>& corners, int max_corners, double quality,
                    double min_distance, const cv::Mat& mask, GoodFeaturesScratch& scratch);

/// cornerMinEigenVal(image, eig, 3, 3) up to float rounding: the Sobel derivatives in integers (exact),
/// the 3 x 3 sums of their products in integers (exact; the sums reflect at the image's own border, as
/// OpenCV's box filter does on the products of a sub-matrix), then OpenCV's eigenvalue formula in float on
/// those sums, scaled as OpenCV scales the derivatives (1 / (4 * 3 * 255)). Plain loops that the compiler
/// vectorises, and OpenCV's universal intrinsics for the square root.
void sobel_min_eigen(const cv::Mat& image, cv::Mat& eig, GoodFeaturesScratch& scratch) {
    const int w = image.cols, h = image.rows;
    // The source with one pixel around it: the image's own neighbours where it has them (a sub-matrix),
    // else reflected (BORDER_REFLECT_101), as Sobel reads them.
    cv::copyMakeBorder(image, scratch.padded, 1, 1, 1, 1, cv::BORDER_REFLECT_101);
    const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    grow(scratch.sums, 3 * n + 3 * static_cast<std::size_t>(w + 2));
    grow(scratch.derivs, 2 * static_cast<std::size_t>(w));
    int* const ra = scratch.sums.data() + 3 * n;  // one row of products dx^2, dx dy, dy^2, w + 2 wide
    int* const rb = ra + (w + 2);
    int* const rc = rb + (w + 2);
    short* const dx = scratch.derivs.data();
    short* const dy = dx + w;
    for (int y = 0; y < h; ++y) {
        const uchar* s0 = scratch.padded.ptr<uchar>(y);
        const uchar* s1 = scratch.padded.ptr<uchar>(y + 1);
        const uchar* s2 = scratch.padded.ptr<uchar>(y + 2);
        for (int x = 0; x < w; ++x) {
            dx[x] = static_cast<short>((s0[x + 2] - s0[x]) + 2 * (s1[x + 2] - s1[x]) + (s2[x + 2] - s2[x]));
            dy[x] =
                static_cast<short>((s2[x] - s0[x]) + 2 * (s2[x + 1] - s0[x + 1]) + (s2[x + 2] - s0[x + 2]));
        }
        for (int x = 0; x < w; ++x) {
            ra[x + 1] = dx[x] * dx[x];
            rb[x + 1] = dx[x] * dy[x];
            rc[x + 1] = dy[x] * dy[x];
        }
        // Reflect-101 at both ends of the row, then the sums of 3 along it.
        const int l = w > 1 ? 2 : 1, r = w > 1 ? w - 1 : w;
        ra[0] = ra[l], rb[0] = rb[l], rc[0] = rc[l];
        ra[w + 1] = ra[r], rb[w + 1] = rb[r], rc[w + 1] = rc[r];
        int* ha = scratch.sums.data() + static_cast<std::size_t>(y) * w;
        int* hb = ha + n;
        int* hc = hb + n;
        int x = 0;
        for (; x + 4 <= w; x += 4) {
            cv::v_store(ha + x, cv::v_load(ra + x) + cv::v_load(ra + x + 1) + cv::v_load(ra + x + 2));
            cv::v_store(hb + x, cv::v_load(rb + x) + cv::v_load(rb + x + 1) + cv::v_load(rb + x + 2));
            cv::v_store(hc + x, cv::v_load(rc + x) + cv::v_load(rc + x + 1) + cv::v_load(rc + x + 2));
        }
        for (; x < w; ++x) {
            ha[x] = ra[x] + ra[x + 1] + ra[x + 2];
            hb[x] = rb[x] + rb[x + 1] + rb[x + 2];
            hc[x] = rc[x] + rc[x + 1] + rc[x + 2];
        }
    }
    eig.create(h, w, CV_32FC1);
    const float scale = static_cast<float>(1.0 / (3060.0 * 3060.0));
    const int* pa = scratch.sums.data();
    const int* pb = pa + n;
    const int* pc = pb + n;
    for (int y = 0; y < h; ++y) {
        const std::size_t y0 = static_cast<std::size_t>(y > 0 ? y - 1 : (h > 1 ? 1 : 0)) * w;
        const std::size_t y1 = static_cast<std::size_t>(y) * w;
        const std::size_t y2 = static_cast<std::size_t>(y + 1 < h ? y + 1 : (h > 1 ? h - 2 : 0)) * w;
        float* e = eig.ptr<float>(y);
        int x = 0;
        // OpenCV's calcMinEigenVal: a, c halved; (a + c) - sqrt((a - c)^2 + b^2).
        const cv::v_float32x4 half = cv::v_setall_f32(0.5f * scale), full = cv::v_setall_f32(scale);
        for (; x + 4 <= w; x += 4) {
            const cv::v_int32x4 ia =
                cv::v_load(pa + y0 + x) + cv::v_load(pa + y1 + x) + cv::v_load(pa + y2 + x);
            const cv::v_int32x4 ib =
                cv::v_load(pb + y0 + x) + cv::v_load(pb + y1 + x) + cv::v_load(pb + y2 + x);
            const cv::v_int32x4 ic =
                cv::v_load(pc + y0 + x) + cv::v_load(pc + y1 + x) + cv::v_load(pc + y2 + x);
            const cv::v_float32x4 fa = cv::v_cvt_f32(ia) * half, fb = cv::v_cvt_f32(ib) * full,
                                  fc = cv::v_cvt_f32(ic) * half;
            const cv::v_float32x4 d = fa - fc;
            cv::v_store(e + x, (fa + fc) - cv::v_sqrt(d * d + fb * fb));
        }
        for (; x < w; ++x) {
            const float fa = static_cast<float>(pa[y0 + x] + pa[y1 + x] + pa[y2 + x]) * (0.5f * scale);
            const float fb = static_cast<float>(pb[y0 + x] + pb[y1 + x] + pb[y2 + x]) * scale;
            const float fc = static_cast<float>(pc[y0 + x] + pc[y1 + x] + pc[y2 + x]) * (0.5f * scale);
            e[x] = (fa + fc) - std::sqrt((fa - fc) * (fa - fc) + fb * fb);
        }
    }
}

}  // namespace

void good_features_fast(const cv::Mat& image, std::vector<cv::Point2f>& corners, int max_corners,
                        double quality, double min_distance, const cv::Mat& mask, int block_size,
                        GoodFeaturesScratch& scratch) {
    corners.clear();
    CV_Assert(image.type() == CV_8UC1 &&
              (mask.empty() || (mask.type() == CV_8UC1 && mask.size() == image.size())));
    if (block_size != 3 || image.rows < 3 || image.cols < 3) {
        good_features(image, corners, max_corners, quality, min_distance, mask, block_size, scratch);
        return;
    }
    sobel_min_eigen(image, scratch.eig, scratch);
    select_corners(scratch.eig, corners, max_corners, quality, min_distance, mask, scratch);
}

void good_features(const cv::Mat& image, std::vector<cv::Point2f>& corners, int max_corners, double quality,
                   double min_distance, const cv::Mat& mask, int block_size, GoodFeaturesScratch& scratch) {
    // OpenCV 4.6 featureselect.cpp, step by step.
    corners.clear();
    CV_Assert(image.type() == CV_8UC1 &&
              (mask.empty() || (mask.type() == CV_8UC1 && mask.size() == image.size())));
    if (image.rows < 3 || image.cols < 3) {
        cv::goodFeaturesToTrack(image, corners, max_corners, quality, min_distance, mask, block_size);
        return;
    }
    cv::cornerMinEigenVal(image, scratch.eig, block_size, 3);
    select_corners(scratch.eig, corners, max_corners, quality, min_distance, mask, scratch);
}

namespace {

void select_corners(const cv::Mat& eig, std::vector<cv::Point2f>& corners, int max_corners, double quality,
                    double min_distance, const cv::Mat& mask, GoodFeaturesScratch& scratch) {
    corners.clear();
    const int w = eig.cols, h = eig.rows;
    // minMaxLoc(eig, 0, &maxVal, 0, 0, mask): the largest score under the mask (0 when it hides all).
    // (The maximum of floats does not depend on the order it is taken in.)
    bool any = false;
    float max_val = -FLT_MAX;
    const cv::v_float32x4 lowest = cv::v_setall_f32(-FLT_MAX);
    const cv::v_uint32x4 none = cv::v_setzero_u32();
    cv::v_float32x4 vmax = lowest;
    for (int y = 0; y < h; ++y) {
        const float* e = eig.ptr<float>(y);
        const uchar* m = mask.empty() ? nullptr : mask.ptr<uchar>(y);
        int x = 0;
        if (!m) {
            any = any || w > 0;
            cv::v_float32x4 m1 = lowest, m2 = lowest, m3 = lowest;  // independent chains
            for (; x + 16 <= w; x += 16) {
                vmax = cv::v_max(vmax, cv::v_load(e + x));
                m1 = cv::v_max(m1, cv::v_load(e + x + 4));
                m2 = cv::v_max(m2, cv::v_load(e + x + 8));
                m3 = cv::v_max(m3, cv::v_load(e + x + 12));
            }
            vmax = cv::v_max(cv::v_max(vmax, m1), cv::v_max(m2, m3));
            for (; x + 4 <= w; x += 4) vmax = cv::v_max(vmax, cv::v_load(e + x));
            for (; x < w; ++x) max_val = std::max(max_val, e[x]);
            continue;
        }
        for (; x + 4 <= w; x += 4) {
            // v_load_expand_q reads its 4 bytes as one int: copied first, as mask rows need not be aligned.
            std::uint32_t four;
            std::memcpy(&four, m + x, sizeof four);
            const cv::v_uint32x4 on = cv::v_load_expand_q(reinterpret_cast<const uchar*>(&four)) != none;
            vmax = cv::v_max(vmax, cv::v_select(cv::v_reinterpret_as_f32(on), cv::v_load(e + x), lowest));
            any = any || cv::v_check_any(on);
        }
        for (; x < w; ++x)
            if (m[x]) max_val = std::max(max_val, e[x]), any = true;
    }
    max_val = std::max(max_val, cv::v_reduce_max(vmax));
    // threshold(eig, eig, maxVal * quality, 0, THRESH_TOZERO) (a float threshold), dilate by 3x3 (the border
    // does not count), then a candidate is a non-zero score equal to its 3x3 maximum, under the mask, not on
    // the image's outer ring.
    const float thr = static_cast<float>(static_cast<double>(any ? max_val : 0.f) * quality);
    std::vector<const float*>& cand = scratch.candidates;
    cand.clear();
    if (h < 3 || w < 3) return;
    // The floored scores (row by row), their maxima over 3 along each row, then down 3 rows: OpenCV's
    // dilation, for the pixels off the outer ring, which are the only ones it looks at.
    const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    grow(scratch.floored, 2 * n);
    float* const fl = scratch.floored.data();
    float* const hm = fl + n;
    const cv::v_float32x4 vthr = cv::v_setall_f32(thr), zero = cv::v_setzero_f32();
    for (int y = 0; y < h; ++y) {
        const float* e = eig.ptr<float>(y);
        float* f = fl + static_cast<std::size_t>(y) * w;
        int x = 0;
        for (; x + 4 <= w; x += 4) {
            const cv::v_float32x4 v = cv::v_load(e + x);
            cv::v_store(f + x, cv::v_select(v > vthr, v, zero));
        }
        for (; x < w; ++x) f[x] = e[x] > thr ? e[x] : 0.f;
        float* m = hm + static_cast<std::size_t>(y) * w;
        x = 1;
        for (; x + 4 <= w - 1; x += 4)
            cv::v_store(
                m + x, cv::v_max(cv::v_max(cv::v_load(f + x - 1), cv::v_load(f + x)), cv::v_load(f + x + 1)));
        for (; x < w - 1; ++x) m[x] = std::max(std::max(f[x - 1], f[x]), f[x + 1]);
    }
    for (int y = 1; y < h - 1; ++y) {
        const float* f = fl + static_cast<std::size_t>(y) * w;
        const float* m0 = hm + static_cast<std::size_t>(y - 1) * w;
        const float* m1 = m0 + w;
        const float* m2 = m1 + w;
        const uchar* mk = mask.empty() ? nullptr : mask.ptr<uchar>(y);
        const float* e = eig.ptr<float>(y);
        int x = 1;
        auto take = [&](int i) {
            const float v = f[i];
            if (v != 0 && v == std::max(std::max(m0[i], m1[i]), m2[i]) && (!mk || mk[i]))
                cand.push_back(e + i);
        };
        for (; x + 4 <= w - 1; x += 4) {
            const cv::v_float32x4 v = cv::v_load(f + x);
            const cv::v_float32x4 d =
                cv::v_max(cv::v_max(cv::v_load(m0 + x), cv::v_load(m1 + x)), cv::v_load(m2 + x));
            const int bits = cv::v_signmask((v != zero) & (v == d));
            if (!bits) continue;
            for (int k = 0; k < 4; ++k)
                if ((bits >> k) & 1) take(x + k);
        }
        for (; x < w - 1; ++x) take(x);
    }
    if (cand.empty()) return;
    // Strongest first; equal scores by address, highest first (OpenCV's greaterThanPtr).
    std::sort(cand.begin(), cand.end(), [](const float* a, const float* b) {
        return (*a > *b) ? true : (*a < *b) ? false : (a > b);
    });
    auto position = [&eig](const float* p) {
        const std::size_t ofs = static_cast<std::size_t>(reinterpret_cast<const uchar*>(p) - eig.ptr());
        const int y = static_cast<int>(ofs / eig.step);
        const int x = static_cast<int>((ofs - static_cast<std::size_t>(y) * eig.step) / sizeof(float));
        return cv::Point(x, y);
    };
    if (min_distance < 1) {
        for (const float* p : cand) {
            corners.emplace_back(position(p));
            if (max_corners > 0 && static_cast<int>(corners.size()) == max_corners) break;
        }
        return;
    }
    // A candidate closer than min_distance to an accepted corner is dropped: accepted corners are listed per
    // grid cell of min_distance (rounded), and the 3 x 3 cells around a candidate are searched.
    const int cell = cvRound(min_distance);
    const int gw = (w + cell - 1) / cell, gh = (h + cell - 1) / cell;
    const double d2 = min_distance * min_distance;
    scratch.grid_head.assign(static_cast<std::size_t>(gw * gh), -1);
    scratch.grid_next.clear();
    for (const float* p : cand) {
        const cv::Point q = position(p);
        const int cx = q.x / cell, cy = q.y / cell;
        bool good = true;
        for (int yy = std::max(0, cy - 1); yy <= std::min(gh - 1, cy + 1) && good; ++yy)
            for (int xx = std::max(0, cx - 1); xx <= std::min(gw - 1, cx + 1) && good; ++xx)
                for (int k = scratch.grid_head[static_cast<std::size_t>(yy * gw + xx)]; k >= 0 && good;
                     k = scratch.grid_next[static_cast<std::size_t>(k)]) {
                    const float dx = static_cast<float>(q.x) - corners[static_cast<std::size_t>(k)].x;
                    const float dy = static_cast<float>(q.y) - corners[static_cast<std::size_t>(k)].y;
                    good = !(dx * dx + dy * dy < d2);
                }
        if (!good) continue;
        int& head = scratch.grid_head[static_cast<std::size_t>(cy * gw + cx)];
        scratch.grid_next.push_back(head);
        head = static_cast<int>(corners.size());
        corners.emplace_back(static_cast<float>(q.x), static_cast<float>(q.y));
        if (max_corners > 0 && static_cast<int>(corners.size()) == max_corners) break;
    }
}

}  // namespace

KltTracker::KltTracker(const TrackerParams& params) : params_(params) {}

void KltTracker::reset() {
    prev_pyramid_.clear();
    prev_size_ = cv::Size();
    prev_points_.clear();
    prev_ids_.clear();
    prev_motion_.clear();
    prev_fresh_.clear();
    detected_last_ = 0;
    since_top_up_ = 0;
    after_top_up_ = 0;
    prev_mean_ = 0;
    pending_grey_.release();
    pending_index_.clear();
    pending_next_.clear();
}

void KltTracker::detect(const cv::Mat& grey, std::vector<cv::Point2f>& corners, std::vector<int>& ids,
                        int wanted) {
    const std::size_t first = corners.size();
    detect_corners(grey, corners, ids, wanted);
    keep_trackable(corners, ids, first);
}

void KltTracker::detect_regions(const cv::Mat& grey, std::vector<cv::Point2f>& corners, std::vector<int>& ids,
                                const std::vector<cv::Rect>& regions, int wanted) {
    // Each region's detection masked around the corners there (kept and new), its floor set by the
    // region's own strongest unmasked corner, as the masked full-frame top-up's by the frame's.
    const std::size_t first = corners.size();
    const int radius = std::max(1, static_cast<int>(params_.min_distance_px));
    const cv::Rect frame(0, 0, grey.cols, grey.rows);
    for (const cv::Rect& r0 : regions) {
        const int left = wanted - static_cast<int>(corners.size() - first);
        if (left <= 0) break;
        const cv::Rect r = r0 & frame;
        if (r.width < 8 || r.height < 8) continue;
        cv::Mat mask(r.size(), CV_8UC1, cv::Scalar(255));
        const cv::Rect near(r.x - radius, r.y - radius, r.width + 2 * radius, r.height + 2 * radius);
        for (const auto& p : corners)
            if (near.contains(cv::Point(cvRound(p.x), cvRound(p.y))))
                cv::circle(mask, cv::Point(cvRound(p.x) - r.x, cvRound(p.y) - r.y), radius, cv::Scalar(0),
                           -1);
        std::vector<cv::Point2f> local;
        find_corners(grey, r, local, left, mask);
        for (const auto& p : local) {
            corners.push_back(p + cv::Point2f(static_cast<float>(r.x), static_cast<float>(r.y)));
            ids.push_back(next_id_++);
            ++detected_last_;
        }
    }
    keep_trackable(corners, ids, first);
}

void KltTracker::find_corners(const cv::Mat& grey, cv::Rect r, std::vector<cv::Point2f>& corners, int wanted,
                              const cv::Mat& mask) {
    // Reuse mode's detections (the top-ups) may use the integer score (top_up_detector 1); the paper
    // method's every-frame detection stays goodFeaturesToTrack's (good_features: the same corners).
    if (params_.top_up_detector == 1 && pending_reuse_)
        good_features_fast(grey(r), corners, wanted, params_.quality_level, params_.min_distance_px, mask,
                           params_.block_size, scratch_);
    else
        good_features(grey(r), corners, wanted, params_.quality_level, params_.min_distance_px, mask,
                      params_.block_size, scratch_);
}

void KltTracker::keep_trackable(std::vector<cv::Point2f>& corners, std::vector<int>& ids, std::size_t first) {
    // The next frame's forward pass drops a corner whose gradient matrix over the LK window, taken on this
    // frame's level 0 at the corner, has a smaller eigenvalue (per window pixel) under lk_min_eigen: that
    // test depends on this frame and the corner only, not on the next frame. LK runs it after tracking the
    // corner through the coarser levels, so half of the top-up's weak corners cost most of a track for
    // nothing. The same test runs now on this frame's level-0 derivatives, bit for bit as LK computes it
    // (lk_min_eigen_at; detected corners sit on whole pixels; otherwise, or with an even window, LK from
    // this pyramid to itself, one iteration, as in session 5). The tracks are the same as without it.
    if (corners.size() <= first || spare_pyramid_.size() < 2) return;
    const int win = params_.lk_window_px;
#if defined(__x86_64__) || defined(__i386__)
    bool whole = win % 2 == 1;  // an odd window centred on a whole pixel: LK's weights are (1, 0, 0, 0)
#else
    bool whole = false;  // lk_min_eigen_at sums in the order of OpenCV's x86 code; elsewhere LK itself
#endif
    for (std::size_t i = first; i < corners.size() && whole; ++i)
        whole = corners[i].x == std::floor(corners[i].x) && corners[i].y == std::floor(corners[i].y);
    std::vector<uchar> status(corners.size() - first, 0);
    if (whole) {
        const cv::Mat& deriv = spare_pyramid_[1];
        const float min_eigen = static_cast<float>(params_.lk_min_eigen);
        for (std::size_t i = first; i < corners.size(); ++i) {
            float det = 0;
            const float eig = lk_min_eigen_at(
                deriv, cv::Point(static_cast<int>(corners[i].x), static_cast<int>(corners[i].y)), win, &det);
            status[i - first] = !(eig < min_eigen || det < FLT_EPSILON);
        }
    } else {
        std::vector<cv::Point2f> fresh(corners.begin() + static_cast<std::ptrdiff_t>(first), corners.end()),
            out;
        cv::calcOpticalFlowPyrLK(spare_pyramid_, spare_pyramid_, fresh, out, status, cv::noArray(),
                                 cv::Size(win, win), 0, cv::TermCriteria(cv::TermCriteria::COUNT, 1, 0), 0,
                                 params_.lk_min_eigen);
    }
    std::size_t k = first;
    for (std::size_t i = first; i < corners.size(); ++i)
        if (status[i - first]) corners[k] = corners[i], ids[k] = ids[i], ++k;
    detected_last_ -= static_cast<int>(corners.size() - k);
    corners.resize(k);
    ids.resize(k);
}

void KltTracker::detect_corners(const cv::Mat& grey, std::vector<cv::Point2f>& corners, std::vector<int>& ids,
                                int wanted) {
    if (wanted <= 0) return;
    cv::Mat mask;
    if (!corners.empty() && !params_.top_up_masked) {
        // The whole frame's corners at the full frame's quality (the strongest corner sets the floor, as
        // in a fresh detection), then only those away from the corners we keep.
        std::vector<cv::Point2f> fresh;
        good_features(grey, fresh, params_.features, params_.quality_level, params_.min_distance_px,
                      cv::Mat(), params_.block_size, scratch_);
        const float d2 = static_cast<float>(params_.min_distance_px * params_.min_distance_px);
        const std::size_t kept = corners.size();
        for (const auto& p : fresh) {
            if (static_cast<int>(corners.size() - kept) >= wanted) break;
            bool near = false;
            for (std::size_t k = 0; k < kept && !near; ++k) {
                const cv::Point2f d = corners[k] - p;
                near = d.dot(d) < d2;
            }
            if (near) continue;
            corners.push_back(p);
            ids.push_back(next_id_++);
            ++detected_last_;
        }
        // Denser corners inside the regions asked for (the movers' boxes): each region's own strongest
        // corner sets its quality floor, masked around the corners already there.
        for (const cv::Rect& r0 : dense_regions_) {
            const cv::Rect r = r0 & cv::Rect(0, 0, grey.cols, grey.rows);
            if (r.width < 8 || r.height < 8 || params_.dense_region_features <= 0) continue;
            cv::Mat mask(r.size(), CV_8UC1, cv::Scalar(255));
            const int radius = std::max(1, static_cast<int>(params_.min_distance_px));
            for (const auto& p : corners)
                if (r.contains(cv::Point(cvRound(p.x), cvRound(p.y))))
                    cv::circle(mask, cv::Point(cvRound(p.x) - r.x, cvRound(p.y) - r.y), radius, cv::Scalar(0),
                               -1);
            std::vector<cv::Point2f> local;
            good_features(grey(r), local, params_.dense_region_features, params_.quality_level,
                          params_.min_distance_px, mask, params_.block_size, scratch_);
            for (const auto& p : local) {
                corners.push_back(p + cv::Point2f(static_cast<float>(r.x), static_cast<float>(r.y)));
                ids.push_back(next_id_++);
                ++detected_last_;
            }
        }
        return;
    }
    if (!corners.empty()) {
        // Keep new corners away from the ones we keep, so the top-up fills the thin areas.
        mask = cv::Mat(grey.size(), CV_8UC1, cv::Scalar(255));
        const int radius = std::max(1, static_cast<int>(params_.min_distance_px));
        for (const auto& p : corners) cv::circle(mask, p, radius, cv::Scalar(0), -1);
    }
    std::vector<cv::Point2f> fresh;
    find_corners(grey, cv::Rect(0, 0, grey.cols, grey.rows), fresh, wanted, mask);
    detected_last_ += static_cast<int>(fresh.size());
    for (const auto& p : fresh) {
        corners.push_back(p);
        ids.push_back(next_id_++);
    }
}

std::vector<KltVector> KltTracker::track(const cv::Mat& grey, bool reuse) {
    std::vector<KltVector> out = track_forward(grey, reuse);
    std::vector<uchar> check(out.size(), 1);
    if (expected_ && params_.fb_skip_px > 0) {
        // Only the corners that do not move as expected go back: a track that lands where the background
        // model puts it is not one LK lost.
        const float skip2 = static_cast<float>(params_.fb_skip_px * params_.fb_skip_px);
        for (std::size_t k = 0; k < out.size(); ++k) {
            const cv::Point2f d = out[k].to - expected_(out[k].from);
            check[k] = d.dot(d) > skip2;
        }
    }
    const std::vector<uchar> ok = finish(check);
    std::size_t k = 0;
    for (std::size_t i = 0; i < out.size(); ++i)
        if (ok[i]) out[k++] = out[i];
    out.resize(k);
    return out;
}

std::vector<KltVector> KltTracker::track_forward(const cv::Mat& grey_in, bool reuse) {
    CV_Assert(grey_in.type() == CV_8UC1);
    detected_last_ = 0;
    cv::Mat grey = grey_in;
    if (params_.gain_compensation) {
        // Exposure changes scale the whole image: undo the gain against the previous (compensated) frame.
        const double mean = cv::mean(grey_in)[0];
        double out_mean = mean;
        if (prev_mean_ > 0 && mean > 1.0 && prev_size_ == grey_in.size()) {
            const double gain = prev_mean_ / mean;
            if (std::abs(gain - 1.0) > 0.002) {
                grey_in.convertTo(gain_buffer_, CV_8U, gain);
                grey = gain_buffer_;
                out_mean = mean * gain;
            }
        }
        prev_mean_ = out_mean;
    }
    const cv::Size win(params_.lk_window_px, params_.lk_window_px);
    // Two pyramids swap roles every frame, so their buffers are allocated once (fresh pages per frame cost
    // more than the flow itself at 320x240). They hold each level's Scharr derivatives too: LK needs them
    // for the image it tracks from, which is the previous frame in the forward pass and this frame in the
    // backward one, so each frame's derivatives are computed once instead of twice (the same numbers:
    // calcOpticalFlowPyrLK computes them the same way when a pyramid lacks them).
    cv::buildOpticalFlowPyramid(grey, spare_pyramid_, win, params_.lk_levels, true);

    pending_grey_ = grey;
    pending_reuse_ = reuse;
    pending_index_.clear();
    pending_next_.clear();
    std::vector<KltVector> out;
    if (prev_size_ == grey.size() && !prev_points_.empty()) {
        std::vector<cv::Point2f> next;
        std::vector<uchar> status;
        int flags = 0;
        if (reuse && params_.predict_flow && prev_motion_.size() == prev_points_.size()) {
            // Initial guess: each corner moves as it did in the last frame; a fresh corner as the expected
            // position says (set_expected: the last background model), else not at all.
            next.resize(prev_points_.size());
            const bool fresh_expected = expected_ && params_.predict_fresh_from_background &&
                                        prev_fresh_.size() == prev_points_.size();
            for (std::size_t i = 0; i < next.size(); ++i)
                next[i] = fresh_expected && prev_fresh_[i] ? expected_(prev_points_[i])
                                                           : prev_points_[i] + prev_motion_[i];
            flags = cv::OPTFLOW_USE_INITIAL_FLOW;
        }
        // No error output: LK then skips the extra level-0 pass that measures it (~10 % of the flow's
        // time). That pass also drops points that end a window or more outside the frame, which the
        // bounds test below drops anyway (and whose round trip would fail), so nothing changes.
        lk_flow(prev_pyramid_, spare_pyramid_, prev_points_, next, status, win, params_.lk_levels, term(),
                flags, params_.lk_min_eigen);
        const float w = static_cast<float>(grey.cols), h = static_cast<float>(grey.rows);
        out.reserve(next.size());
        pending_index_.reserve(next.size());
        pending_next_.reserve(next.size());
        for (std::size_t i = 0; i < next.size(); ++i) {
            const cv::Point2f& q = next[i];
            if (!status[i] || q.x < 0 || q.y < 0 || q.x > w - 1 || q.y > h - 1) continue;
            out.push_back({prev_points_[i], q, prev_ids_[i]});
            pending_index_.push_back(static_cast<int>(i));
            pending_next_.push_back(q);
        }
    }
    return out;
}

std::vector<uchar> KltTracker::finish(const std::vector<uchar>& check) {
    const cv::Size win(params_.lk_window_px, params_.lk_window_px);
    const std::size_t n = pending_index_.size();
    CV_Assert(check.size() == n);
    // Backward pass on the same two pyramids, started where the corner came from: a track whose forward
    // result is right stays there within a few iterations, so the finest fb_levels levels suffice; a wrong
    // one drifts away and fails the round-trip test.
    std::vector<uchar> ok(n, 1);
    std::vector<int> checked;
    std::vector<cv::Point2f> check_from, check_back;
    checked.reserve(n);
    check_from.reserve(n);
    check_back.reserve(n);
    for (std::size_t k = 0; k < n; ++k) {
        if (!check[k]) continue;
        checked.push_back(static_cast<int>(k));
        check_from.push_back(pending_next_[k]);
        check_back.push_back(prev_points_[pending_index_[k]]);
    }
    if (!checked.empty()) {
        std::vector<uchar> st;
        // (1e-4: calcOpticalFlowPyrLK's default minimum eigenvalue, which this pass has always used.)
        lk_flow(spare_pyramid_, prev_pyramid_, check_from, check_back, st, win,
                std::min(params_.fb_levels, params_.lk_levels), term(), cv::OPTFLOW_USE_INITIAL_FLOW, 1e-4);
        const float max_err2 = static_cast<float>(params_.fb_max_error_px * params_.fb_max_error_px);
        for (std::size_t j = 0; j < checked.size(); ++j) {
            const cv::Point2f d = check_back[j] - prev_points_[pending_index_[checked[j]]];
            ok[checked[j]] = st[j] && d.dot(d) <= max_err2;
        }
    }
    // Corners for the next frame: the survivors topped up (reuse), or a fresh detection.
    const cv::Mat grey = pending_grey_;
    if (pending_reuse_) {
        std::vector<cv::Point2f> kept, kept_motion;
        std::vector<int> kept_ids;
        kept.reserve(n);
        kept_ids.reserve(n);
        kept_motion.reserve(n);
        for (std::size_t k = 0; k < n; ++k) {
            if (!ok[k]) continue;
            const int i = pending_index_[k];
            kept.push_back(pending_next_[k]);
            kept_ids.push_back(prev_ids_[i]);
            kept_motion.push_back(pending_next_[k] - prev_points_[i]);
        }
        const int want = params_.features;
        ++since_top_up_;
        // With top_up_loss_fraction, a frame that kept nearly all the corners of the last top-up skips it
        // (between the every-top_up_interval ones).
        const bool thinned = params_.top_up_loss_fraction <= 0 ||
                             static_cast<double>(kept.size()) <
                                 (1.0 - params_.top_up_loss_fraction) * static_cast<double>(after_top_up_);
        const bool thin = static_cast<double>(kept.size()) < params_.top_up_fraction * want && thinned;
        if (kept.empty() || !dense_regions_.empty() || since_top_up_ >= params_.top_up_interval ||
            (thin && params_.top_up_cell_px <= 0)) {
            since_top_up_ = 0;
            detect(grey, kept, kept_ids, want - static_cast<int>(kept.size()));
            after_top_up_ = kept.size();
        } else if (thin) {
            // Between the full top-ups: only the cells that lost a corner this frame, and the regions asked
            // for (set_top_up_regions: the movers' boxes), where new corners are needed most.
            const int cell = params_.top_up_cell_px;
            const int cols = (grey.cols + cell - 1) / cell, rows = (grey.rows + cell - 1) / cell;
            std::vector<int> need(static_cast<std::size_t>(cols * rows), 0);
            std::vector<uchar> survived(prev_points_.size(), 0);
            for (std::size_t k = 0; k < n; ++k) survived[pending_index_[k]] = ok[k];
            for (std::size_t i = 0; i < prev_points_.size(); ++i) {
                if (survived[i]) continue;
                const int cx = std::clamp(static_cast<int>(prev_points_[i].x) / cell, 0, cols - 1);
                const int cy = std::clamp(static_cast<int>(prev_points_[i].y) / cell, 0, rows - 1);
                ++need[static_cast<std::size_t>(cy * cols + cx)];
            }
            std::vector<cv::Rect> regions = std::move(top_up_regions_);
            for (int cy = 0; cy < rows; ++cy)
                for (int cx = 0; cx < cols; ++cx)
                    if (need[static_cast<std::size_t>(cy * cols + cx)] >= params_.top_up_cell_min_lost)
                        regions.emplace_back(cx * cell, cy * cell, cell, cell);
            detect_regions(grey, kept, kept_ids, regions, want - static_cast<int>(kept.size()));
        }
        prev_fresh_.assign(kept.size(), 0);
        std::fill(prev_fresh_.begin() + static_cast<std::ptrdiff_t>(kept_motion.size()), prev_fresh_.end(),
                  1);
        kept_motion.resize(kept.size(), cv::Point2f(0, 0));
        prev_points_ = std::move(kept);
        prev_ids_ = std::move(kept_ids);
        prev_motion_ = std::move(kept_motion);
    } else {
        prev_points_.clear();
        prev_ids_.clear();
        prev_motion_.clear();
        detect(grey, prev_points_, prev_ids_, params_.features);
    }
    dense_regions_.clear();
    top_up_regions_.clear();
    expected_ = nullptr;
    pending_grey_.release();
    pending_index_.clear();
    pending_next_.clear();
    std::swap(prev_pyramid_, spare_pyramid_);
    prev_size_ = grey.size();
    return ok;
}

cv::TermCriteria KltTracker::term() const {
    return {cv::TermCriteria::COUNT | cv::TermCriteria::EPS, params_.lk_iterations, 0.03};
}

}  // namespace ers::tracking
