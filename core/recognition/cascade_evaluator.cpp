#include "recognition/cascade_evaluator.hpp"

// GCC 12 warns on the _mm512_undefined_* inside its own AVX-512 intrinsics (a known false positive).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <opencv2/imgproc.hpp>
#include <string>

// Compiled with -ffp-contract=off (core/recognition/CMakeLists.txt): every float / double operation below is
// rounded on its own, as in OpenCV's scalar evaluator.

namespace ers::recognition {

CascadeIsa best_cascade_isa() {
#if defined(__x86_64__)
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
        __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl"))
        return CascadeIsa::Avx512;
    if (__builtin_cpu_supports("avx2")) return CascadeIsa::Avx2;
#endif
    return CascadeIsa::Scalar;
}

CascadeIsa cascade_isa_from_env() {
    const CascadeIsa best = best_cascade_isa();
    const char* e = std::getenv("ERS_CASCADE_ISA");
    if (!e) return best;
    const std::string s(e);
    CascadeIsa want = best;
    if (s == "scalar") want = CascadeIsa::Scalar;
    if (s == "avx2") want = CascadeIsa::Avx2;
    if (s == "avx512") want = CascadeIsa::Avx512;
    return static_cast<int>(want) <= static_cast<int>(best) ? want : best;
}

const char* to_string(CascadeIsa isa) {
    switch (isa) {
        case CascadeIsa::Scalar:
            return "scalar";
        case CascadeIsa::Avx2:
            return "avx2";
        case CascadeIsa::Avx512:
            return "avx512";
    }
    return "?";
}

CascadeEvaluator::CascadeEvaluator(const HaarCascade& c) : window_(c.window) {
    const cv::Rect nr = norm_rect(c.window);
    norm_area_ = nr.area();
    for (const HaarStage& s : c.stages) {
        Stage st;
        st.first = static_cast<int>(stumps_.size());
        st.count = static_cast<int>(s.stumps.size());
        st.threshold = s.threshold - HaarCascade::kStageThresholdEps;  // float, as OpenCV's Data::read
        stages_.push_back(st);
        for (const HaarStump& h : s.stumps) {
            const HaarFeature& f = c.features[static_cast<std::size_t>(h.feature)];
            Stump u;
            for (int r = 0; r < 3; ++r) {
                const cv::Rect& q = f.rects[static_cast<std::size_t>(r)].rect;
                u.w[r] = f.rects[static_cast<std::size_t>(r)].weight;
                // CALC_SUM_OFS: p0[0] - p0[w] - p2[0] + p2[w].
                const int xs[4] = {q.x, q.x + q.width, q.x, q.x + q.width};
                const int ys[4] = {q.y, q.y, q.y + q.height, q.y + q.height};
                for (int k = 0; k < 4; ++k) {
                    u.dx[r * 4 + k] = u.w[r] != 0.f || r < 2 ? xs[k] : 0;
                    u.dy[r * 4 + k] = u.w[r] != 0.f || r < 2 ? ys[k] : 0;
                }
            }
            u.nrects = u.w[2] != 0.f ? 3 : 2;
            u.threshold = h.threshold;
            u.left = h.left;
            u.right = h.right;
            stumps_.push_back(u);
        }
    }
    isa_ = cascade_isa_from_env();
}

namespace {
int layout_offset(int dx, int dy, int stride, int half, int step, int parity) {
    if (step == 1) return dy * stride + dx;
    return dy * stride + ((parity + dx) & 1) * half + ((parity + dx) >> 1);
}
}  // namespace

const CascadeEvaluator::Offsets& CascadeEvaluator::offsets(const CascadeLevel& l, int parity) const {
    std::lock_guard<std::mutex> lock(cache_->mutex);
    for (const auto& o : cache_->tables)
        if (o->stride == l.stride && o->half == l.half && o->step == l.step && o->parity == parity) return *o;
    auto o = std::make_unique<Offsets>();
    o->stride = l.stride;
    o->half = l.half;
    o->step = l.step;
    o->parity = parity;
    o->ofs.resize(stumps_.size() * 12);
    for (std::size_t s = 0; s < stumps_.size(); ++s)
        for (int k = 0; k < 12; ++k)
            o->ofs[s * 12 + static_cast<std::size_t>(k)] =
                layout_offset(stumps_[s].dx[k], stumps_[s].dy[k], l.stride, l.half, l.step, parity);
    const cv::Rect nr = norm_rect(window_);
    const int xs[4] = {nr.x, nr.x + nr.width, nr.x, nr.x + nr.width};
    const int ys[4] = {nr.y, nr.y, nr.y + nr.height, nr.y + nr.height};
    for (int k = 0; k < 4; ++k) o->norm[k] = layout_offset(xs[k], ys[k], l.stride, l.half, l.step, parity);
    cache_->tables.push_back(std::move(o));
    return *cache_->tables.back();
}

void CascadeEvaluator::prepare(const cv::Mat& level, int step, CascadeLevel& out) const {
    CV_Assert(level.type() == CV_8UC1 && (step == 1 || step == 2));
    const int W = level.cols, H = level.rows;
    out.width = W;
    out.height = H;
    out.step = step;
    // Strides rounded up so that few layouts (offset tables) exist; the padding absorbs a vector's lanes
    // past the last position of a row.
    if (step == 2) {
        out.half = ((W + 2) / 2 + 16 + 31) / 32 * 32;
        out.stride = 2 * out.half;
    } else {
        out.half = 0;
        out.stride = (W + 1 + 32 + 63) / 64 * 64;
    }
    const std::size_t n = static_cast<std::size_t>(H + 1) * static_cast<std::size_t>(out.stride) +
                          2 * static_cast<std::size_t>(out.stride) + 64;
    out.sum.assign(n, 0);
    out.sqsum.assign(n, 0);
    auto at = [&](int r, int c) {
        return static_cast<std::size_t>(r) * static_cast<std::size_t>(out.stride) +
               static_cast<std::size_t>(step == 1 ? c : (c & 1) * out.half + (c >> 1));
    };
    std::vector<std::int32_t> prev_s(static_cast<std::size_t>(W + 1), 0), cur_s(prev_s.size());
    std::vector<std::uint32_t> prev_q(static_cast<std::size_t>(W + 1), 0), cur_q(prev_q.size());
    for (int r = 1; r <= H; ++r) {
        const std::uint8_t* p = level.ptr<std::uint8_t>(r - 1);
        std::int32_t rs = 0;
        std::uint32_t rq = 0;
        cur_s[0] = 0;
        cur_q[0] = 0;
        for (int c = 1; c <= W; ++c) {
            const std::uint32_t v = p[c - 1];
            rs += static_cast<std::int32_t>(v);
            rq += v * v;
            cur_s[static_cast<std::size_t>(c)] = prev_s[static_cast<std::size_t>(c)] + rs;
            cur_q[static_cast<std::size_t>(c)] = prev_q[static_cast<std::size_t>(c)] + rq;
        }
        for (int c = 0; c <= W; ++c) {
            out.sum[at(r, c)] = cur_s[static_cast<std::size_t>(c)];
            out.sqsum[at(r, c)] = cur_q[static_cast<std::size_t>(c)];
        }
        std::swap(prev_s, cur_s);
        std::swap(prev_q, cur_q);
    }
}

namespace {

struct RowCtx {
    const std::int32_t* s = nullptr;   // integral at the row's first position
    const std::uint32_t* q = nullptr;  // squares, same layout
    const int* ofs = nullptr;          // 12 per stump
    const int* norm = nullptr;         // 4
    const CascadeEvaluator::Stump* stumps = nullptr;
    const CascadeEvaluator::Stage* stages = nullptr;
    int nstages = 0;
    double area = 0;
};

inline int rsum(const std::int32_t* p, const int* o) {
    return p[o[0]] - p[o[1]] - p[o[2]] + p[o[3]];
}

// OpenCV's setWindow: the window's float varianceNormFactor and whether it is evaluated.
inline bool norm_scalar(const RowCtx& c, const std::int32_t* s, const std::uint32_t* q, float& factor) {
    const int valsum = rsum(s, c.norm);
    const unsigned valsqsum = q[c.norm[0]] - q[c.norm[1]] - q[c.norm[2]] + q[c.norm[3]];
    double nf = c.area * valsqsum - static_cast<double>(valsum) * valsum;
    if (nf > 0.) {
        nf = std::sqrt(nf);
        factor = static_cast<float>(1. / nf);
        return c.area * factor < 1e-1;
    }
    factor = 1.f;
    return false;
}

inline bool stage_scalar(const RowCtx& c, const std::int32_t* s, int k, float factor) {
    const CascadeEvaluator::Stage& st = c.stages[k];
    double tmp = 0;
    for (int i = st.first; i < st.first + st.count; ++i) {
        const CascadeEvaluator::Stump& u = c.stumps[i];
        const int* o = c.ofs + 12 * i;
        float ret = u.w[0] * static_cast<float>(rsum(s, o)) + u.w[1] * static_cast<float>(rsum(s, o + 4));
        if (u.w[2] != 0.0f) ret += u.w[2] * static_cast<float>(rsum(s, o + 8));
        const float value = ret * factor;
        tmp += value < u.threshold ? u.left : u.right;
    }
    return !(tmp < st.threshold);
}

// runAt: 1, -k (k = the failing stage), -1 for a flat window; stops after `stages` stages (a window not kept
// needs only the first: 1 then means "passed it").
inline int run_scalar(const RowCtx& c, const std::int32_t* s, const std::uint32_t* q, int stages) {
    float factor = 1.f;
    if (!norm_scalar(c, s, q, factor)) return -1;
    for (int k = 0; k < stages; ++k)
        if (!stage_scalar(c, s, k, factor)) return -k;
    return 1;
}

void scan_row_scalar(const RowCtx& c, int n, int pos_step, std::uint32_t keep_even, std::uint32_t keep_odd,
                     int x0, int step, int y, std::vector<cv::Point>& hits) {
    for (int i = 0; i < n; ++i) {
        const bool keep = (i & 1) ? keep_odd : keep_even;
        const int r = run_scalar(c, c.s + i * pos_step, c.q + i * pos_step, keep ? c.nstages : 1);
        if (keep && r == 1) hits.emplace_back(x0 + i * step, y);
        if (r == 0) ++i;  // OpenCV: if (result == 0) x += step
    }
}

// The evaluated positions of a chunk: position i is skipped when i - 1 was evaluated and its result was 0.
inline std::uint32_t chain(std::uint32_t zero, int lanes, bool& carry) {
    std::uint32_t ev = 0;
    bool skip = carry;
    for (int i = 0; i < lanes; ++i) {
        if (!skip) {
            ev |= 1u << i;
            skip = (zero >> i) & 1u;
        } else {
            skip = false;
        }
    }
    carry = skip;
    return ev;
}

#if defined(__x86_64__)

#define ERS_T512 \
    __attribute__((target("avx512f,avx512dq,avx512bw,avx512vl,avx2"), optimize("fp-contract=off")))
#define ERS_T256 __attribute__((target("avx2"), optimize("fp-contract=off")))

ERS_T512 inline __m512i rs512(const std::int32_t* p, const int* o) {
    const __m512i a = _mm512_loadu_si512(p + o[0]), b = _mm512_loadu_si512(p + o[1]);
    const __m512i d = _mm512_loadu_si512(p + o[2]), e = _mm512_loadu_si512(p + o[3]);
    return _mm512_add_epi32(_mm512_sub_epi32(_mm512_sub_epi32(a, b), d), e);
}

ERS_T512 inline __mmask16 stage512(const RowCtx& c, const std::int32_t* s, int k, __m512 factor) {
    const CascadeEvaluator::Stage& st = c.stages[k];
    __m512d lo = _mm512_setzero_pd(), hi = _mm512_setzero_pd();
    for (int i = st.first; i < st.first + st.count; ++i) {
        const CascadeEvaluator::Stump& u = c.stumps[i];
        const int* o = c.ofs + 12 * i;
        __m512 v = _mm512_add_ps(_mm512_mul_ps(_mm512_set1_ps(u.w[0]), _mm512_cvtepi32_ps(rs512(s, o))),
                                 _mm512_mul_ps(_mm512_set1_ps(u.w[1]), _mm512_cvtepi32_ps(rs512(s, o + 4))));
        if (u.nrects == 3)
            v = _mm512_add_ps(v, _mm512_mul_ps(_mm512_set1_ps(u.w[2]), _mm512_cvtepi32_ps(rs512(s, o + 8))));
        v = _mm512_mul_ps(v, factor);
        const __mmask16 m = _mm512_cmp_ps_mask(v, _mm512_set1_ps(u.threshold), _CMP_LT_OQ);
        const __m512d L = _mm512_set1_pd(u.left), R = _mm512_set1_pd(u.right);
        lo = _mm512_add_pd(lo, _mm512_mask_blend_pd(static_cast<__mmask8>(m), R, L));
        hi = _mm512_add_pd(hi, _mm512_mask_blend_pd(static_cast<__mmask8>(m >> 8), R, L));
    }
    const __m512d t = _mm512_set1_pd(static_cast<double>(st.threshold));
    const unsigned fail = static_cast<unsigned>(_mm512_cmp_pd_mask(lo, t, _CMP_LT_OQ)) |
                          (static_cast<unsigned>(_mm512_cmp_pd_mask(hi, t, _CMP_LT_OQ)) << 8);
    return static_cast<__mmask16>(~fail);
}

ERS_T512 void scan_row_512(const RowCtx& c, int n, std::uint32_t keep_even, std::uint32_t keep_odd, int x0,
                           int step, int y, std::vector<cv::Point>& hits) {
    const std::uint32_t keep16 = (keep_even ? 0x5555u : 0u) | (keep_odd ? 0xAAAAu : 0u);
    const __m512d area = _mm512_set1_pd(c.area);
    bool carry = false;
    for (int i0 = 0; i0 < n; i0 += 16) {
        const int lanes = std::min(16, n - i0);
        const std::uint32_t lanemask = lanes == 16 ? 0xFFFFu : (1u << lanes) - 1u;
        const std::int32_t* s = c.s + i0;
        const std::int32_t* q = reinterpret_cast<const std::int32_t*>(c.q + i0);
        const __m512i sv = rs512(s, c.norm), qv = rs512(q, c.norm);
        const __m512d s_lo = _mm512_cvtepi32_pd(_mm512_castsi512_si256(sv));
        const __m512d s_hi = _mm512_cvtepi32_pd(_mm512_extracti64x4_epi64(sv, 1));
        const __m512d q_lo = _mm512_cvtepu32_pd(_mm512_castsi512_si256(qv));
        const __m512d q_hi = _mm512_cvtepu32_pd(_mm512_extracti64x4_epi64(qv, 1));
        __m512d nf_lo = _mm512_sub_pd(_mm512_mul_pd(area, q_lo), _mm512_mul_pd(s_lo, s_lo));
        __m512d nf_hi = _mm512_sub_pd(_mm512_mul_pd(area, q_hi), _mm512_mul_pd(s_hi, s_hi));
        const __mmask8 pos_lo = _mm512_cmp_pd_mask(nf_lo, _mm512_setzero_pd(), _CMP_GT_OQ);
        const __mmask8 pos_hi = _mm512_cmp_pd_mask(nf_hi, _mm512_setzero_pd(), _CMP_GT_OQ);
        const __m256 f_lo = _mm512_cvtpd_ps(_mm512_div_pd(_mm512_set1_pd(1.0), _mm512_sqrt_pd(nf_lo)));
        const __m256 f_hi = _mm512_cvtpd_ps(_mm512_div_pd(_mm512_set1_pd(1.0), _mm512_sqrt_pd(nf_hi)));
        const __mmask8 ok_lo = _mm512_mask_cmp_pd_mask(pos_lo, _mm512_mul_pd(area, _mm512_cvtps_pd(f_lo)),
                                                       _mm512_set1_pd(1e-1), _CMP_LT_OQ);
        const __mmask8 ok_hi = _mm512_mask_cmp_pd_mask(pos_hi, _mm512_mul_pd(area, _mm512_cvtps_pd(f_hi)),
                                                       _mm512_set1_pd(1e-1), _CMP_LT_OQ);
        const std::uint32_t valid =
            (static_cast<std::uint32_t>(ok_lo) | (static_cast<std::uint32_t>(ok_hi) << 8)) & lanemask;
        const __m512 factor = _mm512_insertf32x8(_mm512_castps256_ps512(f_lo), f_hi, 1);
        std::uint32_t pass0 = 0;
        if (valid) pass0 = stage512(c, s, 0, factor);
        const std::uint32_t ev = chain(valid & ~pass0, lanes, carry);
        std::uint32_t active = ev & valid & pass0 & keep16;
        for (int k = 1; k < c.nstages && active; ++k) active &= stage512(c, s, k, factor);
        while (active) {
            const int i = __builtin_ctz(active);
            active &= active - 1;
            hits.emplace_back(x0 + (i0 + i) * step, y);
        }
    }
}

ERS_T256 inline __m256i rs256(const std::int32_t* p, const int* o) {
    const __m256i a = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p + o[0]));
    const __m256i b = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p + o[1]));
    const __m256i d = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p + o[2]));
    const __m256i e = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p + o[3]));
    return _mm256_add_epi32(_mm256_sub_epi32(_mm256_sub_epi32(a, b), d), e);
}

ERS_T256 inline std::uint32_t stage256(const RowCtx& c, const std::int32_t* s, int k, __m256 factor) {
    const CascadeEvaluator::Stage& st = c.stages[k];
    __m256d lo = _mm256_setzero_pd(), hi = _mm256_setzero_pd();
    for (int i = st.first; i < st.first + st.count; ++i) {
        const CascadeEvaluator::Stump& u = c.stumps[i];
        const int* o = c.ofs + 12 * i;
        __m256 v = _mm256_add_ps(_mm256_mul_ps(_mm256_set1_ps(u.w[0]), _mm256_cvtepi32_ps(rs256(s, o))),
                                 _mm256_mul_ps(_mm256_set1_ps(u.w[1]), _mm256_cvtepi32_ps(rs256(s, o + 4))));
        if (u.nrects == 3)
            v = _mm256_add_ps(v, _mm256_mul_ps(_mm256_set1_ps(u.w[2]), _mm256_cvtepi32_ps(rs256(s, o + 8))));
        v = _mm256_mul_ps(v, factor);
        // value < threshold compared in double: both are exact there, so the same decision as in float.
        const __m256d t = _mm256_set1_pd(static_cast<double>(u.threshold));
        const __m256d L = _mm256_set1_pd(u.left), R = _mm256_set1_pd(u.right);
        const __m256d v_lo = _mm256_cvtps_pd(_mm256_castps256_ps128(v));
        const __m256d v_hi = _mm256_cvtps_pd(_mm256_extractf128_ps(v, 1));
        lo = _mm256_add_pd(lo, _mm256_blendv_pd(R, L, _mm256_cmp_pd(v_lo, t, _CMP_LT_OQ)));
        hi = _mm256_add_pd(hi, _mm256_blendv_pd(R, L, _mm256_cmp_pd(v_hi, t, _CMP_LT_OQ)));
    }
    const __m256d t = _mm256_set1_pd(static_cast<double>(st.threshold));
    const unsigned fail = static_cast<unsigned>(_mm256_movemask_pd(_mm256_cmp_pd(lo, t, _CMP_LT_OQ))) |
                          (static_cast<unsigned>(_mm256_movemask_pd(_mm256_cmp_pd(hi, t, _CMP_LT_OQ))) << 4);
    return ~fail & 0xFFu;
}

ERS_T256 void scan_row_256(const RowCtx& c, int n, std::uint32_t keep_even, std::uint32_t keep_odd, int x0,
                           int step, int y, std::vector<cv::Point>& hits) {
    const std::uint32_t keep8 = (keep_even ? 0x55u : 0u) | (keep_odd ? 0xAAu : 0u);
    const __m256d area = _mm256_set1_pd(c.area);
    bool carry = false;
    for (int i0 = 0; i0 < n; i0 += 8) {
        const int lanes = std::min(8, n - i0);
        const std::uint32_t lanemask = (1u << lanes) - 1u;
        const std::int32_t* s = c.s + i0;
        const std::int32_t* q = reinterpret_cast<const std::int32_t*>(c.q + i0);
        const __m256i sv = rs256(s, c.norm), qv = rs256(q, c.norm);
        // The window's square sum is below 2^31 (23 x 23 x 255^2), so its CV_32S value converts as signed.
        const __m256d s_lo = _mm256_cvtepi32_pd(_mm256_castsi256_si128(sv));
        const __m256d s_hi = _mm256_cvtepi32_pd(_mm256_extracti128_si256(sv, 1));
        const __m256d q_lo = _mm256_cvtepi32_pd(_mm256_castsi256_si128(qv));
        const __m256d q_hi = _mm256_cvtepi32_pd(_mm256_extracti128_si256(qv, 1));
        const __m256d nf_lo = _mm256_sub_pd(_mm256_mul_pd(area, q_lo), _mm256_mul_pd(s_lo, s_lo));
        const __m256d nf_hi = _mm256_sub_pd(_mm256_mul_pd(area, q_hi), _mm256_mul_pd(s_hi, s_hi));
        const __m256d zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0), tenth = _mm256_set1_pd(1e-1);
        const __m128 f_lo = _mm256_cvtpd_ps(_mm256_div_pd(one, _mm256_sqrt_pd(nf_lo)));
        const __m128 f_hi = _mm256_cvtpd_ps(_mm256_div_pd(one, _mm256_sqrt_pd(nf_hi)));
        const __m256d ok_lo =
            _mm256_and_pd(_mm256_cmp_pd(nf_lo, zero, _CMP_GT_OQ),
                          _mm256_cmp_pd(_mm256_mul_pd(area, _mm256_cvtps_pd(f_lo)), tenth, _CMP_LT_OQ));
        const __m256d ok_hi =
            _mm256_and_pd(_mm256_cmp_pd(nf_hi, zero, _CMP_GT_OQ),
                          _mm256_cmp_pd(_mm256_mul_pd(area, _mm256_cvtps_pd(f_hi)), tenth, _CMP_LT_OQ));
        const std::uint32_t valid = (static_cast<std::uint32_t>(_mm256_movemask_pd(ok_lo)) |
                                     (static_cast<std::uint32_t>(_mm256_movemask_pd(ok_hi)) << 4)) &
                                    lanemask;
        const __m256 factor = _mm256_insertf128_ps(_mm256_castps128_ps256(f_lo), f_hi, 1);
        std::uint32_t pass0 = 0;
        if (valid) pass0 = stage256(c, s, 0, factor);
        const std::uint32_t ev = chain(valid & ~pass0, lanes, carry);
        std::uint32_t active = ev & valid & pass0 & keep8;
        for (int k = 1; k < c.nstages && active; ++k) active &= stage256(c, s, k, factor);
        while (active) {
            const int i = __builtin_ctz(active);
            active &= active - 1;
            hits.emplace_back(x0 + (i0 + i) * step, y);
        }
    }
}
#endif

}  // namespace

void CascadeEvaluator::scan(const CascadeLevel& l, int x0, int y0, int x1, int y1, CascadeThin thin,
                            std::vector<cv::Point>& hits, CascadeIsa isa) const {
    if (stages_.empty() || x0 > x1 || y0 > y1) return;
    const int step = l.step;
    CV_Assert(x0 >= 0 && y0 >= 0 && x1 + window_.width <= l.width && y1 + window_.height <= l.height);
    const int parity = step == 2 ? (x0 & 1) : 0;
    const Offsets& o = offsets(l, parity);
    RowCtx c;
    c.ofs = o.ofs.data();
    c.norm = o.norm;
    c.stumps = stumps_.data();
    c.stages = stages_.data();
    c.nstages = static_cast<int>(stages_.size());
    c.area = norm_area_;
    const int n = (x1 - x0) / step + 1;
    for (int y = y0; y <= y1; y += step) {
        const std::size_t base = static_cast<std::size_t>(y) * static_cast<std::size_t>(l.stride) +
                                 static_cast<std::size_t>(step == 2 ? x0 >> 1 : x0);
        c.s = l.sum.data() + base;
        c.q = l.sqsum.data() + base;
        // Which lanes (position parity within the row) are kept; positions at x0 + i step, gx = x / 2.
        bool keep_even = true, keep_odd = true;
        if (thin != CascadeThin::None && step == 2) {
            const int gx0 = x0 / 2, gy = y / 2;
            if (thin == CascadeThin::Checker) {
                keep_even = (gx0 + gy) % 2 == 0;
                keep_odd = !keep_even;
            } else {
                keep_even = gy % 2 == 0 && gx0 % 2 == 0;
                keep_odd = gy % 2 == 0 && gx0 % 2 != 0;
            }
        }
#if defined(__x86_64__)
        if (isa == CascadeIsa::Avx512) {
            scan_row_512(c, n, keep_even, keep_odd, x0, step, y, hits);
            continue;
        }
        if (isa == CascadeIsa::Avx2) {
            scan_row_256(c, n, keep_even, keep_odd, x0, step, y, hits);
            continue;
        }
#endif
        scan_row_scalar(c, n, 1, keep_even, keep_odd, x0, step, y, hits);
    }
}

int CascadeEvaluator::run_at(const CascadeLevel& l, int x, int y) const {
    if (x < 0 || y < 0 || x + window_.width >= l.width + 1 || y + window_.height >= l.height + 1) return -1;
    const Offsets& o = offsets(l, l.step == 2 ? (x & 1) : 0);
    RowCtx c;
    c.ofs = o.ofs.data();
    c.norm = o.norm;
    c.stumps = stumps_.data();
    c.stages = stages_.data();
    c.nstages = static_cast<int>(stages_.size());
    c.area = norm_area_;
    const std::size_t base = static_cast<std::size_t>(y) * static_cast<std::size_t>(l.stride) +
                             static_cast<std::size_t>(l.step == 2 ? x >> 1 : x);
    return run_scalar(c, l.sum.data() + base, l.sqsum.data() + base, c.nstages);
}

std::vector<cv::Rect> cascade_detect_raw(const CascadeEvaluator& ev, const cv::Mat& grey, double scale_factor,
                                         cv::Size min_size, cv::Size max_size, CascadeIsa isa) {
    std::vector<cv::Rect> out;
    CV_Assert(grey.type() == CV_8UC1 && scale_factor > 1.0);
    const cv::Size win = ev.window(), img = grey.size();
    if (max_size.width == 0 || max_size.height == 0) max_size = img;
    CascadeLevel L;
    cv::Mat level;
    std::vector<cv::Point> hits;
    int nstripes = 0;  // from the first scale searched
    for (double factor = 1;; factor *= scale_factor) {
        const cv::Size ws(cvRound(win.width * factor), cvRound(win.height * factor));
        if (ws.width > max_size.width || ws.height > max_size.height || ws.width > img.width ||
            ws.height > img.height)
            break;
        if (ws.width < min_size.width || ws.height < min_size.height) continue;
        const float f = static_cast<float>(factor);
        const cv::Size sz(cvRound(img.width / f), cvRound(img.height / f));
        if (sz == img)
            level = grey;
        else
            cv::resize(grey, level, sz, 0, 0, cv::INTER_LINEAR_EXACT);
        const int step = f >= 2 ? 1 : 2;
        const int x1 = sz.width - win.width, y1 = sz.height - win.height;
        if (x1 < 0 || y1 < 0) continue;
        if (nstripes == 0) nstripes = opencv_stripes(x1 + 1);
        const int y_end = opencv_row_limit(y1 + 1, step, nstripes);
        ev.prepare(level, step, L);
        hits.clear();
        ev.scan(L, 0, 0, x1, y_end - 1, CascadeThin::None, hits, isa);
        const cv::Size box(cvRound(win.width * f), cvRound(win.height * f));
        for (const cv::Point& p : hits)
            out.emplace_back(cvRound(static_cast<float>(p.x) * f), cvRound(static_cast<float>(p.y) * f),
                             box.width, box.height);
    }
    return out;
}

}  // namespace ers::recognition

#pragma GCC diagnostic pop
