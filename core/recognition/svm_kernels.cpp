#include "recognition/svm_kernels.hpp"

#include <immintrin.h>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include <sys/mman.h>

namespace ers::recognition {

const char* to_string(SvmPath p) {
    switch (p) {
        case SvmPath::Exact:
            return "exact";
        case SvmPath::Fast:
            return "fast";
        case SvmPath::Avx512:
            return "avx512";
        case SvmPath::Avx2:
            return "avx2";
        case SvmPath::Scalar:
            break;
    }
    return "scalar";
}

Result<SvmPath> svm_path_from_string(const std::string& s) {
    for (SvmPath p : {SvmPath::Exact, SvmPath::Fast, SvmPath::Avx512, SvmPath::Avx2, SvmPath::Scalar})
        if (s == to_string(p)) return p;
    return Error{"unknown SVM path '" + s + "' (exact, fast, avx512, avx2 or scalar)", "ERS_SVM_PATH"};
}

namespace {
std::atomic<int>& default_path_store() {
    static std::atomic<int> p{[] {
        if (const char* e = std::getenv("ERS_SVM_PATH"); e && *e)
            if (auto r = svm_path_from_string(e)) return static_cast<int>(*r);
        return static_cast<int>(kDefaultSvmPath);
    }()};
    return p;
}
}  // namespace

SvmPath default_svm_path() {
    return static_cast<SvmPath>(default_path_store().load());
}

void set_default_svm_path(SvmPath p) {
    default_path_store().store(static_cast<int>(p));
}

SvmPath resolve_svm_path(SvmPath p) {
    if (p == SvmPath::Exact || p == SvmPath::Scalar) return p;
    const bool avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("fma");
    const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    if ((p == SvmPath::Fast || p == SvmPath::Avx512) && avx512) return SvmPath::Avx512;
    if (avx2) return SvmPath::Avx2;
    return SvmPath::Scalar;
}

namespace {

constexpr int G = RbfDotKernel::kGroup;

// Cephes' expf (x in [-87, 0] here: the exponent of an RBF kernel, clamped): x = n ln2 + r, |r| <= ln2 / 2,
// a degree-7 polynomial in r, times 2^n built in the exponent bits. Relative error ~1e-7.
constexpr float kExpLo = -87.0f;
constexpr float kLog2e = 1.44269504088896341f, kC1 = 0.693359375f, kC2 = -2.12194440e-4f;
constexpr float kP0 = 1.9875691500e-4f, kP1 = 1.3981999507e-3f, kP2 = 8.3334519073e-3f,
                kP3 = 4.1665795894e-2f, kP4 = 1.6666665459e-1f, kP5 = 5.0000001201e-1f;

// GCC 12 warns on its own headers' _mm512_undefined_* placeholders (a known false positive).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"

__attribute__((target("avx512f,fma"), always_inline)) inline __m512 exp_512(__m512 x) {
    x = _mm512_max_ps(x, _mm512_set1_ps(kExpLo));
    const __m512 fx = _mm512_roundscale_ps(_mm512_mul_ps(x, _mm512_set1_ps(kLog2e)),
                                           _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
    __m512 r = _mm512_fnmadd_ps(fx, _mm512_set1_ps(kC1), x);
    r = _mm512_fnmadd_ps(fx, _mm512_set1_ps(kC2), r);
    __m512 p = _mm512_set1_ps(kP0);
    p = _mm512_fmadd_ps(p, r, _mm512_set1_ps(kP1));
    p = _mm512_fmadd_ps(p, r, _mm512_set1_ps(kP2));
    p = _mm512_fmadd_ps(p, r, _mm512_set1_ps(kP3));
    p = _mm512_fmadd_ps(p, r, _mm512_set1_ps(kP4));
    p = _mm512_fmadd_ps(p, r, _mm512_set1_ps(kP5));
    p = _mm512_fmadd_ps(p, _mm512_mul_ps(r, r), _mm512_add_ps(r, _mm512_set1_ps(1.0f)));
    const __m512i n = _mm512_slli_epi32(_mm512_add_epi32(_mm512_cvtps_epi32(fx), _mm512_set1_epi32(127)), 23);
    return _mm512_mul_ps(p, _mm512_castsi512_ps(n));
}

// 16 kernel values of one group's lanes (dot products s, norms at nrm) into the double sums.
__attribute__((target("avx512f,fma"), always_inline)) inline void finish_512(__m512 s, const float* nrm,
                                                                             const double* alpha, __m512 xx,
                                                                             __m512 ng, __m512d& acc0,
                                                                             __m512d& acc1) {
    __m512 dist = _mm512_add_ps(_mm512_fmadd_ps(s, _mm512_set1_ps(-2.0f), xx), _mm512_loadu_ps(nrm));
    dist = _mm512_max_ps(dist, _mm512_setzero_ps());
    const __m512 k = exp_512(_mm512_mul_ps(dist, ng));
    const __m512d lo = _mm512_cvtps_pd(_mm512_castps512_ps256(k));
    const __m512d hi = _mm512_cvtps_pd(_mm256_castpd_ps(_mm512_extractf64x4_pd(_mm512_castps_pd(k), 1)));
    acc0 = _mm512_fmadd_pd(lo, _mm512_loadu_pd(alpha), acc0);
    acc1 = _mm512_fmadd_pd(hi, _mm512_loadu_pd(alpha + 8), acc1);
}

// R rows at once over groups of 32 support vectors (each group's values are read once for all R rows): per
// row two sums of 16 lanes over the d variables in order, so a row's value does not depend on R.
template <int R>
__attribute__((target("avx512f,fma"))) void rbf_dot_512(int groups, int d, const float* svg,
                                                        const float* norms, const double* alpha,
                                                        const float* const* x, const float* xx,
                                                        float neg_gamma, double* out) {
    __m512d acc0[R], acc1[R];
    __m512 vxx[R];
    for (int r = 0; r < R; ++r) {
        acc0[r] = _mm512_setzero_pd();
        acc1[r] = _mm512_setzero_pd();
        vxx[r] = _mm512_set1_ps(xx[r]);
    }
    const __m512 ng = _mm512_set1_ps(neg_gamma);
    for (int g = 0; g < groups; ++g) {
        const float* p = svg + static_cast<std::size_t>(g) * d * G;
        __m512 s0[R], s1[R];
        for (int r = 0; r < R; ++r) s0[r] = s1[r] = _mm512_setzero_ps();
        for (int k = 0; k < d; ++k, p += G) {
            const __m512 l0 = _mm512_loadu_ps(p), l1 = _mm512_loadu_ps(p + 16);
            for (int r = 0; r < R; ++r) {
                const __m512 xk = _mm512_set1_ps(x[r][k]);
                s0[r] = _mm512_fmadd_ps(l0, xk, s0[r]);
                s1[r] = _mm512_fmadd_ps(l1, xk, s1[r]);
            }
        }
        const float* nrm = norms + static_cast<std::size_t>(g) * G;
        const double* al = alpha + static_cast<std::size_t>(g) * G;
        for (int r = 0; r < R; ++r) {
            finish_512(s0[r], nrm, al, vxx[r], ng, acc0[r], acc1[r]);
            finish_512(s1[r], nrm + 16, al + 16, vxx[r], ng, acc0[r], acc1[r]);
        }
    }
    for (int r = 0; r < R; ++r) out[r] = _mm512_reduce_add_pd(_mm512_add_pd(acc0[r], acc1[r]));
}

#pragma GCC diagnostic pop

__attribute__((target("avx2,fma"), always_inline)) inline __m256 exp_256(__m256 x) {
    x = _mm256_max_ps(x, _mm256_set1_ps(kExpLo));
    const __m256 fx = _mm256_round_ps(_mm256_mul_ps(x, _mm256_set1_ps(kLog2e)),
                                      _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
    __m256 r = _mm256_fnmadd_ps(fx, _mm256_set1_ps(kC1), x);
    r = _mm256_fnmadd_ps(fx, _mm256_set1_ps(kC2), r);
    __m256 p = _mm256_set1_ps(kP0);
    p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(kP1));
    p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(kP2));
    p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(kP3));
    p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(kP4));
    p = _mm256_fmadd_ps(p, r, _mm256_set1_ps(kP5));
    p = _mm256_fmadd_ps(p, _mm256_mul_ps(r, r), _mm256_add_ps(r, _mm256_set1_ps(1.0f)));
    const __m256i n = _mm256_slli_epi32(_mm256_add_epi32(_mm256_cvtps_epi32(fx), _mm256_set1_epi32(127)), 23);
    return _mm256_mul_ps(p, _mm256_castsi256_ps(n));
}

__attribute__((target("avx2,fma"), always_inline)) inline void finish_256(__m256 s, const float* nrm,
                                                                          const double* alpha, __m256 xx,
                                                                          __m256 ng, __m256d& acc0,
                                                                          __m256d& acc1) {
    __m256 dist = _mm256_add_ps(_mm256_fmadd_ps(s, _mm256_set1_ps(-2.0f), xx), _mm256_loadu_ps(nrm));
    dist = _mm256_max_ps(dist, _mm256_setzero_ps());
    const __m256 k = exp_256(_mm256_mul_ps(dist, ng));
    acc0 = _mm256_fmadd_pd(_mm256_cvtps_pd(_mm256_castps256_ps128(k)), _mm256_loadu_pd(alpha), acc0);
    acc1 = _mm256_fmadd_pd(_mm256_cvtps_pd(_mm256_extractf128_ps(k, 1)), _mm256_loadu_pd(alpha + 4), acc1);
}

__attribute__((target("avx2,fma"))) double rbf_dot_256(int groups, int d, const float* svg,
                                                       const float* norms, const double* alpha,
                                                       const float* x, float xx, float neg_gamma) {
    __m256d acc0 = _mm256_setzero_pd(), acc1 = _mm256_setzero_pd();
    const __m256 vxx = _mm256_set1_ps(xx), ng = _mm256_set1_ps(neg_gamma);
    for (int g = 0; g < groups; ++g) {
        const float* p = svg + static_cast<std::size_t>(g) * d * G;
        __m256 a0 = _mm256_setzero_ps(), a1 = a0, a2 = a0, a3 = a0;
        for (int k = 0; k < d; ++k, p += G) {
            const __m256 xk = _mm256_set1_ps(x[k]);
            a0 = _mm256_fmadd_ps(_mm256_loadu_ps(p), xk, a0);
            a1 = _mm256_fmadd_ps(_mm256_loadu_ps(p + 8), xk, a1);
            a2 = _mm256_fmadd_ps(_mm256_loadu_ps(p + 16), xk, a2);
            a3 = _mm256_fmadd_ps(_mm256_loadu_ps(p + 24), xk, a3);
        }
        const std::size_t o = static_cast<std::size_t>(g) * G;
        finish_256(a0, norms + o, alpha + o, vxx, ng, acc0, acc1);
        finish_256(a1, norms + o + 8, alpha + o + 8, vxx, ng, acc0, acc1);
        finish_256(a2, norms + o + 16, alpha + o + 16, vxx, ng, acc0, acc1);
        finish_256(a3, norms + o + 24, alpha + o + 24, vxx, ng, acc0, acc1);
    }
    const __m256d a = _mm256_add_pd(acc0, acc1);
    const __m128d s = _mm_add_pd(_mm256_castpd256_pd128(a), _mm256_extractf128_pd(a, 1));
    return _mm_cvtsd_f64(_mm_add_sd(s, _mm_unpackhi_pd(s, s)));
}

double rbf_dot_scalar(int groups, int d, const float* svg, const float* norms, const double* alpha,
                      const float* x, float xx, float neg_gamma) {
    double sum = 0.0;
    float s[G];
    for (int g = 0; g < groups; ++g) {
        const float* p = svg + static_cast<std::size_t>(g) * d * G;
        std::fill(s, s + G, 0.0f);
        for (int k = 0; k < d; ++k, p += G)
            for (int j = 0; j < G; ++j) s[j] += p[j] * x[k];
        const std::size_t o = static_cast<std::size_t>(g) * G;
        for (int j = 0; j < G; ++j) {
            const float dist = std::max(0.0f, xx - 2.0f * s[j] + norms[o + j]);
            sum += alpha[o + j] * static_cast<double>(std::exp(std::max(kExpLo, dist * neg_gamma)));
        }
    }
    return sum;
}

}  // namespace

RbfDotKernel::RbfDotKernel(const cv::Mat& sv, const std::vector<double>& alpha, double gamma, double rho,
                           SvmPath path) {
    if (sv.empty() || sv.type() != CV_32F || static_cast<int>(alpha.size()) != sv.rows) return;
    path_ = resolve_svm_path(path == SvmPath::Exact ? SvmPath::Fast : path);
    n_ = sv.rows;
    d_ = sv.cols;
    groups_ = (n_ + G - 1) / G;
    neg_gamma_ = static_cast<float>(-gamma);
    rho_ = rho;
    const std::size_t count = static_cast<std::size_t>(groups_) * d_ * G, bytes = count * sizeof(float);
    constexpr std::size_t kHuge = std::size_t{2} << 20;
    float* buf = nullptr;
    if (bytes >= kHuge / 2) {
        const std::size_t rounded = (bytes + kHuge - 1) / kHuge * kHuge;
        buf = static_cast<float*>(std::aligned_alloc(kHuge, rounded));
        if (buf) madvise(buf, rounded, MADV_HUGEPAGE);  // a hint: without it, 4-KB pages
    } else {
        buf = static_cast<float*>(std::aligned_alloc(64, (bytes + 63) / 64 * 64));
    }
    if (!buf) {
        n_ = d_ = groups_ = 0;
        return;
    }
    std::memset(buf, 0, bytes);
    svg_ = std::shared_ptr<float>(buf, [](float* f) { std::free(f); });
    norms_.assign(static_cast<std::size_t>(groups_) * G, 0.0f);
    alpha_.assign(static_cast<std::size_t>(groups_) * G, 0.0);
    for (int j = 0; j < n_; ++j) {
        const float* r = sv.ptr<float>(j);
        double nn = 0.0;
        for (int k = 0; k < d_; ++k) {
            buf[(static_cast<std::size_t>(j / G) * d_ + k) * G + j % G] = r[k];
            nn += static_cast<double>(r[k]) * r[k];
        }
        norms_[static_cast<std::size_t>(j)] = static_cast<float>(nn);
        alpha_[static_cast<std::size_t>(j)] = alpha[static_cast<std::size_t>(j)];
    }
}

float RbfDotKernel::operator()(const float* x) const {
    float out = 0.0f;
    margins(&x, 1, &out);
    return out;
}

void RbfDotKernel::margins(const float* const* x, int rows, float* out) const {
    if (n_ == 0) {
        std::fill(out, out + std::max(0, rows), 0.0f);
        return;
    }
    constexpr int kMaxRows = 8;
    for (int r0 = 0; r0 < rows; r0 += kMaxRows) {
        const int m = std::min(kMaxRows, rows - r0);
        float fxx[kMaxRows];
        double sum[kMaxRows];
        for (int r = 0; r < m; ++r) {
            double xx = 0.0;
            for (int k = 0; k < d_; ++k) xx += static_cast<double>(x[r0 + r][k]) * x[r0 + r][k];
            fxx[r] = static_cast<float>(xx);
        }
        const float* const* xr = x + r0;
        const float* sv = svg_.get();
        const float* nr = norms_.data();
        const double* al = alpha_.data();
        switch (path_) {
            case SvmPath::Avx512:
                switch (m) {
#define ERS_ROWS(M)                                                        \
    case M:                                                                \
        rbf_dot_512<M>(groups_, d_, sv, nr, al, xr, fxx, neg_gamma_, sum); \
        break;
                    ERS_ROWS(1)
                    ERS_ROWS(2)
                    ERS_ROWS(3)
                    ERS_ROWS(4)
                    ERS_ROWS(5)
                    ERS_ROWS(6)
                    ERS_ROWS(7)
                    ERS_ROWS(8)
#undef ERS_ROWS
                }
                break;
            case SvmPath::Avx2:
                for (int r = 0; r < m; ++r)
                    sum[r] = rbf_dot_256(groups_, d_, sv, nr, al, xr[r], fxx[r], neg_gamma_);
                break;
            default:
                for (int r = 0; r < m; ++r)
                    sum[r] = rbf_dot_scalar(groups_, d_, sv, nr, al, xr[r], fxx[r], neg_gamma_);
                break;
        }
        for (int r = 0; r < m; ++r) out[r0 + r] = static_cast<float>(sum[r] - rho_);
    }
}

}  // namespace ers::recognition
