#include "recognition/roi_features.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace ers::recognition {

const char* to_string(RoiVectorKind k) {
    return k == RoiVectorKind::Gradients ? "gradients" : "pixels";
}

Result<RoiVectorKind> roi_vector_kind_from_string(const std::string& s) {
    if (s == "pixels" || s == "grey") return RoiVectorKind::Pixels;
    if (s == "gradients" || s == "grad" || s == "hog") return RoiVectorKind::Gradients;
    return Error{"unknown ROI vector kind '" + s + "' (pixels or gradients)", "vector"};
}

namespace {
// The vector's length without the shape descriptor.
int base_size(const RoiVectorSpec& s) {
    if (s.kind == RoiVectorKind::Pixels) return s.side * s.side;
    const int cells = s.cell > 0 ? s.side / s.cell : 0;
    const int rows = s.cell_height() > 0 ? s.side / s.cell_height() : 0;
    const int fine = s.kind == RoiVectorKind::Gradients && s.shape.fine_cell > 0
                         ? (s.side / s.shape.fine_cell) * (s.side / s.shape.fine_cell_height())
                         : 0;
    return (cells * rows + fine) * s.bins;
}
}  // namespace

cv::Rect RoiVectorShape::band_of(const cv::Rect& roi) const {
    if (band_top == 0.0 && band_bottom == 1.0) return roi;
    const int y0 = static_cast<int>(std::lround(band_top * roi.height));
    const int y1 = std::max(y0 + 1, static_cast<int>(std::lround(band_bottom * roi.height)));
    return cv::Rect(roi.x, roi.y + y0, roi.width, std::min(y1, roi.height) - y0);
}

cv::Rect RoiVectorShape::region_of(const cv::Rect& roi, cv::Size frame) const {
    cv::Rect r = roi;
    if (widen > 1.0) {
        const int w = static_cast<int>(std::lround(roi.width * widen));
        r = cv::Rect(roi.x - (w - roi.width) / 2, roi.y, w, roi.height);
    }
    r &= cv::Rect(0, 0, frame.width, frame.height);
    if (r.area() <= 0) return r;
    return band_of(r);
}

int RoiVectorSpec::size() const {
    return base_size(*this) + (shape.profile_lags > 0 ? 2 * shape.profile_lags + 1 : 0);
}

std::string RoiVectorSpec::check() const {
    if (side < 4) return "ROI side must be >= 4 pixels";
    if (kind == RoiVectorKind::Gradients) {
        if (cell < 2 || side % cell != 0) return "gradient cell must be >= 2 pixels and divide the ROI side";
        if (cell_rows < 0 || (cell_rows > 0 && (cell_rows < 2 || side % cell_rows != 0)))
            return "gradient cell rows must be >= 2 pixels and divide the ROI side";
        if (bins < 2 || bins > 36) return "gradient bins must be 2..36";
        const int fc = shape.fine_cell, fr = shape.fine_cell_rows;
        if (fc < 0 || (fc > 0 && (fc < 2 || side % fc != 0)))
            return "fine gradient cell must be >= 2 pixels and divide the ROI side";
        if (fr < 0 || (fr > 0 && (fr < 2 || side % fr != 0)))
            return "fine gradient cell rows must be >= 2 pixels and divide the ROI side";
    }
    if (!(shape.band_top >= 0.0 && shape.band_bottom <= 1.0 && shape.band_bottom - shape.band_top >= 0.1))
        return "ROI band must satisfy 0 <= top, top + 0.1 <= bottom <= 1";
    if (shape.profile_lags < 0 || shape.profile_lags > side / 2) return "profile lags must be 0..side / 2";
    if (shape.profile_lags > 0 && !(shape.profile_weight > 0.0)) return "profile weight must be > 0";
    if (!(shape.widen >= 1.0 && shape.widen <= 4.0)) return "ROI widen must be 1..4";
    return {};
}

namespace {

// One axis of INTER_AREA's table (OpenCV's computeResizeAreaTab, cn = 1): for each destination index, the
// source indices it covers, in order, with their float weights; `first[d]` .. `first[d + 1]` index them.
void area_axis(int ssize, int dsize, double scale, std::vector<int>& src, std::vector<float>& w,
               std::vector<int>& first) {
    src.clear();
    w.clear();
    first.assign(static_cast<std::size_t>(dsize) + 1, 0);
    for (int d = 0; d < dsize; ++d) {
        first[static_cast<std::size_t>(d)] = static_cast<int>(src.size());
        const double f1 = d * scale, f2 = f1 + scale;
        const double cell = std::min(scale, ssize - f1);
        int s1 = static_cast<int>(std::ceil(f1)), s2 = static_cast<int>(std::floor(f2));
        s2 = std::min(s2, ssize - 1);
        s1 = std::min(s1, s2);
        if (s1 - f1 > 1e-3) {
            src.push_back(s1 - 1);
            w.push_back(static_cast<float>((s1 - f1) / cell));
        }
        for (int k = s1; k < s2; ++k) {
            src.push_back(k);
            w.push_back(static_cast<float>(1.0 / cell));
        }
        if (f2 - s2 > 1e-3) {
            src.push_back(s2);
            w.push_back(static_cast<float>(std::min(std::min(f2 - s2, 1.0), cell) / cell));
        }
    }
    first[static_cast<std::size_t>(dsize)] = static_cast<int>(src.size());
}

}  // namespace

// OpenCV's ResizeArea_Invoker<uchar, float> arithmetic: per source row, each destination column's float sum
// of pixel x weight in table order (from 0); per destination row, the float sum of weight x row sum in table
// order, rounded to nearest even and saturated. The same operations in the same order (no fused multiply-
// add), with a source row's sums made once when two destination rows share it.
__attribute__((optimize("fp-contract=off"))) bool resize_area_exact(const cv::Mat& src, cv::Size dsize,
                                                                    cv::Mat& dst) {
    if (src.type() != CV_8UC1 || src.empty() || dsize.width <= 0 || dsize.height <= 0) return false;
    if (dsize == src.size()) return false;
    const double inv_x = static_cast<double>(dsize.width) / src.cols;
    const double inv_y = static_cast<double>(dsize.height) / src.rows;
    const double scale_x = 1.0 / inv_x, scale_y = 1.0 / inv_y;
    if (!(scale_x >= 1.0 && scale_y >= 1.0)) return false;  // INTER_AREA upsamples bilinearly
    const int ix = cv::saturate_cast<int>(scale_x), iy = cv::saturate_cast<int>(scale_y);
    if (std::abs(scale_x - ix) < DBL_EPSILON && std::abs(scale_y - iy) < DBL_EPSILON)
        return false;  // integer factors: resizeAreaFast, another arithmetic
    thread_local std::vector<int> xs, xf, ys, yf;
    thread_local std::vector<float> xw, yw, buf, sum, row;
    area_axis(src.cols, dsize.width, scale_x, xs, xw, xf);
    area_axis(src.rows, dsize.height, scale_y, ys, yw, yf);
    const int dw = dsize.width;
    buf.resize(static_cast<std::size_t>(dw));
    sum.resize(static_cast<std::size_t>(dw));
    // A destination column's source pixels are consecutive (area_axis), so its sum runs over row[x0 ..
    // x0 + kmax): its weights, then zero weights (acc + 0 * pixel = acc exactly: every term is >= 0), so
    // that every column's loop has one trip count (no mispredicted loop exits). The row carries kmax zero
    // pixels past its end for the padding to read.
    int kmax = 1;
    for (int dx = 0; dx < dw; ++dx)
        kmax = std::max(kmax, xf[static_cast<std::size_t>(dx) + 1] - xf[static_cast<std::size_t>(dx)]);
    thread_local std::vector<int> x0;
    thread_local std::vector<float> wpad;
    x0.assign(static_cast<std::size_t>(dw), 0);
    wpad.assign(static_cast<std::size_t>(dw) * kmax, 0.0f);
    for (int dx = 0; dx < dw; ++dx) {
        const int k0 = xf[static_cast<std::size_t>(dx)], k1 = xf[static_cast<std::size_t>(dx) + 1];
        x0[static_cast<std::size_t>(dx)] = k1 > k0 ? xs[static_cast<std::size_t>(k0)] : 0;
        for (int k = k0; k < k1; ++k)
            wpad[static_cast<std::size_t>(dx) * kmax + (k - k0)] = xw[static_cast<std::size_t>(k)];
    }
    row.assign(static_cast<std::size_t>(src.cols + kmax), 0.0f);
    dst.create(dsize, CV_8UC1);
    const int* x0p = x0.data();
    const float* wp = wpad.data();
    float* bp = buf.data();
    float* sp = sum.data();
    float* rp = row.data();
    int buf_row = -1;
    for (int dy = 0; dy < dsize.height; ++dy) {
        const int j0 = yf[static_cast<std::size_t>(dy)], j1 = yf[static_cast<std::size_t>(dy) + 1];
        for (int j = j0; j < j1; ++j) {
            const int sy = ys[static_cast<std::size_t>(j)];
            const float beta = yw[static_cast<std::size_t>(j)];
            if (sy != buf_row) {
                const uchar* S = src.ptr<uchar>(sy);
                for (int x = 0; x < src.cols; ++x) rp[x] = static_cast<float>(S[x]);  // exact
                for (int dx = 0; dx < dw; ++dx) {
                    const float* px = rp + x0p[dx];
                    const float* w = wp + static_cast<std::size_t>(dx) * kmax;
                    float acc = 0.0f;
                    for (int k = 0; k < kmax; ++k) acc += px[k] * w[k];
                    bp[dx] = acc;
                }
                buf_row = sy;
            }
            if (j == j0)
                for (int dx = 0; dx < dw; ++dx) sp[dx] = beta * bp[dx];
            else
                for (int dx = 0; dx < dw; ++dx) sp[dx] += beta * bp[dx];
        }
        uchar* D = dst.ptr<uchar>(dy);
        for (int dx = 0; dx < dw; ++dx) D[dx] = cv::saturate_cast<uchar>(sp[dx]);
    }
    return true;
}

namespace {

cv::Mat resized_grey(const cv::Mat& patch, int side) {
    cv::Mat grey;
    if (patch.channels() == 3)
        cv::cvtColor(patch, grey, cv::COLOR_BGR2GRAY);
    else if (patch.channels() == 4)
        cv::cvtColor(patch, grey, cv::COLOR_BGRA2GRAY);
    else
        grey = patch;
    cv::Mat small, f;
    // Session 11: INTER_AREA's arithmetic without its per-pixel table walk through memory (3x faster).
    if (!(grey.cols > side && resize_area_exact(grey, cv::Size(side, side), small)))
        cv::resize(grey, small, cv::Size(side, side), 0, 0,
                   grey.cols > side ? cv::INTER_AREA : cv::INTER_LINEAR);
    small.convertTo(f, CV_32F);
    return f;
}

void pixels_vector(const cv::Mat& f, const RoiVectorSpec& spec, cv::Mat& row) {
    cv::Scalar mean, stddev;
    cv::meanStdDev(f, mean, stddev);
    if (stddev[0] <= 1e-3) return;  // flat: zeros
    cv::Mat g = (f - mean[0]) / stddev[0];
    if (spec.canonical_polarity) {
        const int q = spec.side / 4;
        const int w = std::max(1, spec.side - 2 * q);
        if (cv::mean(g(cv::Rect(q, q, w, w)))[0] < 0) g = -g;
    }
    cv::Mat dst = row.colRange(0, spec.side * spec.side);
    g.reshape(1, 1).copyTo(dst);
}

// The vertical shape descriptor (RoiVectorShape::profile_lags) of a resized grey patch, into out[0 ..
// 2 lags]: autocorrelations of the per-row horizontal-edge energy sum |dI/dy| and of the per-row brightness
// derivative sum dI/dy at lags 1..lags (rows 1..h-2: central differences), then the share of |dI/dy| in
// |dI/dx| + |dI/dy|; all times the weight.
void profile_vector(const cv::Mat& f, int lags, float weight, float* out) {
    const int w = f.cols, h = f.rows;
    std::vector<double> e(static_cast<std::size_t>(h), 0.0), d(static_cast<std::size_t>(h), 0.0);
    double ex = 0, ey = 0;
    for (int y = 1; y + 1 < h; ++y) {
        const float* r = f.ptr<float>(y);
        const float* up = f.ptr<float>(y - 1);
        const float* dn = f.ptr<float>(y + 1);
        double se = 0, sd = 0;
        for (int x = 0; x < w; ++x) {
            const double g = static_cast<double>(dn[x]) - up[x];
            se += std::abs(g);
            sd += g;
        }
        for (int x = 1; x + 1 < w; ++x) ex += std::abs(static_cast<double>(r[x + 1]) - r[x - 1]);
        e[static_cast<std::size_t>(y)] = se;
        d[static_cast<std::size_t>(y)] = sd;
        ey += se;
    }
    auto autocorr = [&](const std::vector<double>& v, float* o) {
        const int n = h - 2;  // rows 1..h-2
        double m = 0;
        for (int y = 1; y + 1 < h; ++y) m += v[static_cast<std::size_t>(y)];
        m /= std::max(1, n);
        double var = 0;
        for (int y = 1; y + 1 < h; ++y) {
            const double c = v[static_cast<std::size_t>(y)] - m;
            var += c * c;
        }
        for (int l = 1; l <= lags; ++l) {
            double s = 0;
            for (int y = 1; y + l + 1 < h; ++y)
                s += (v[static_cast<std::size_t>(y)] - m) * (v[static_cast<std::size_t>(y + l)] - m);
            o[l - 1] = var > 1e-9 ? static_cast<float>(s / var) * weight : 0.0f;
        }
    };
    autocorr(e, out);
    autocorr(d, out + lags);
    out[2 * lags] = ex + ey > 1e-9 ? static_cast<float>(ey / (ex + ey)) * weight : 0.0f;
}

// cv::Sobel(f, gx, CV_32F, 1, 0, 1) and cv::Sobel(f, gy, CV_32F, 0, 1, 1) (kernel [-1 0 1], no smoothing,
// BORDER_REFLECT_101: zero on the first and last column / row) of a resized grey patch: f holds whole
// numbers 0..255, so each difference is exact whatever the order OpenCV sums in (+0 where equal).
void central_differences(const cv::Mat& f, cv::Mat& gx, cv::Mat& gy) {
    if (f.type() != CV_32F || f.rows < 2 || f.cols < 2) {
        cv::Sobel(f, gx, CV_32F, 1, 0, 1);
        cv::Sobel(f, gy, CV_32F, 0, 1, 1);
        return;
    }
    const int w = f.cols, h = f.rows;
    gx.create(h, w, CV_32F);
    gy.create(h, w, CV_32F);
    for (int y = 0; y < h; ++y) {
        const float* r = f.ptr<float>(y);
        const float* up = f.ptr<float>(y == 0 ? 1 : y - 1);
        const float* dn = f.ptr<float>(y == h - 1 ? h - 2 : y + 1);
        float* ox = gx.ptr<float>(y);
        float* oy = gy.ptr<float>(y);
        ox[0] = r[1] - r[1];
        for (int x = 1; x + 1 < w; ++x) ox[x] = r[x + 1] - r[x - 1];
        ox[w - 1] = r[w - 2] - r[w - 2];
        for (int x = 0; x < w; ++x) oy[x] = dn[x] - up[x];
    }
}

// Orientation histograms of the gradient (magnitude `mag`, angle `ang` in degrees) in cells of cell x
// cell_h pixels, each bin shared linearly between its two nearest orientations (unsigned: over 0..180,
// signed: 0..360), then each cell divided by the L2 norm of its 3 x 3 neighbourhood; into out[0 ..
// cells * rows * bins). Leaves out at zero when the grid holds no gradient energy.
void cell_histograms(const cv::Mat& mag, const cv::Mat& ang, int side, int cell, int cell_h, int bins,
                     bool signed_orientation, bool block_normalise, float* out) {
    // cells across, rows of cells down
    const int cells = side / cell, rows = side / cell_h;
    std::vector<float> hist(static_cast<std::size_t>(cells * rows * bins), 0.0f);
    const float range = signed_orientation ? 360.0f : 180.0f;
    const float per_bin = range / static_cast<float>(bins);
    // The cell of each column and row, once (no integer division per pixel).
    std::vector<int> cell_of(static_cast<std::size_t>(cells * cell));
    for (int x = 0; x < cells * cell; ++x) cell_of[static_cast<std::size_t>(x)] = x / cell;
    std::vector<int> row_of(static_cast<std::size_t>(rows * cell_h));
    for (int y = 0; y < rows * cell_h; ++y) row_of[static_cast<std::size_t>(y)] = y / cell_h;
    for (int y = 0; y < rows * cell_h; ++y) {
        const float* m = mag.ptr<float>(y);
        const float* a = ang.ptr<float>(y);
        float* hrow = &hist[static_cast<std::size_t>(row_of[static_cast<std::size_t>(y)] * cells * bins)];
        for (int x = 0; x < cells * cell; ++x) {
            if (m[x] <= 0.0f) continue;
            // std::fmod(a, 180) without the libm call (most of this loop's time): for a in [180, 360)
            // a - 180 is exact (Sterbenz), as fmod's result is; anything else (360, NaN) goes to fmod.
            // Signed: cartToPolar's angles are in [0, 360] already, only 360 itself folds (fmod).
            const float ax = a[x];
            const float folded = ax >= 0.0f && ax < range                             ? ax
                                 : !signed_orientation && ax >= 180.0f && ax < 360.0f ? ax - 180.0f
                                                                                      : std::fmod(ax, range);
            float t = folded / per_bin - 0.5f;  // bin centres at (b + 0.5) * per_bin
            if (t < 0) t += static_cast<float>(bins);
            int b0, b1;
            float w1;
            if (t >= 0.0f) {  // the usual case: trunc is floor, and b0 < 2 bins
                const int ti = static_cast<int>(t);
                b0 = ti < bins ? ti : ti % bins;
                b1 = b0 + 1 < bins ? b0 + 1 : (b0 + 1) % bins;
                w1 = t - static_cast<float>(ti);
            } else {
                b0 = static_cast<int>(t) % bins;
                b1 = (b0 + 1) % bins;
                w1 = t - std::floor(t);
            }
            float* h = hrow + cell_of[static_cast<std::size_t>(x)] * bins;
            h[b0] += m[x] * (1.0f - w1);
            h[b1] += m[x] * w1;
        }
    }
    std::vector<float> energy(static_cast<std::size_t>(cells * rows), 0.0f);
    double total = 0;
    for (int c = 0; c < cells * rows; ++c) {
        float e = 0;
        for (int b = 0; b < bins; ++b)
            e += hist[static_cast<std::size_t>(c * bins + b)] * hist[static_cast<std::size_t>(c * bins + b)];
        energy[static_cast<std::size_t>(c)] = e;
        total += e;
    }
    if (total <= 1e-6) return;  // flat: zeros
    // A floor under the neighbourhood norm so that a nearly flat cell among flat cells stays small
    // instead of blowing its noise up to full contrast.
    const float floor_energy = static_cast<float>(0.01 * total / (cells * rows));
    for (int cy = 0; cy < rows; ++cy)
        for (int cx = 0; cx < cells; ++cx) {
            float e = floor_energy;
            if (block_normalise) {
                for (int ny = std::max(0, cy - 1); ny <= std::min(rows - 1, cy + 1); ++ny)
                    for (int nx = std::max(0, cx - 1); nx <= std::min(cells - 1, cx + 1); ++nx)
                        e += energy[static_cast<std::size_t>(ny * cells + nx)];
            } else {
                e += static_cast<float>(total / (cells * rows)) * 9.0f;
            }
            const float k = 1.0f / std::sqrt(e);
            const int c = cy * cells + cx;
            for (int b = 0; b < bins; ++b)
                out[c * bins + b] = hist[static_cast<std::size_t>(c * bins + b)] * k;
        }
}

// The gradient vector: the coarse grid's histograms, then (spec.fine_cell > 0) the fine grid's.
void gradients_vector(const cv::Mat& f, const RoiVectorSpec& spec, cv::Mat& row) {
    cv::Mat gx, gy, mag, ang;
    central_differences(f, gx, gy);  // cv::Sobel(f, g, CV_32F, 1, 0, 1) and (0, 1, 1), bit for bit
    cv::cartToPolar(gx, gy, mag, ang, /*angleInDegrees=*/true);
    float* out = row.ptr<float>(0);
    const RoiVectorShape& sh = spec.shape;
    cell_histograms(mag, ang, spec.side, spec.cell, spec.cell_height(), spec.bins, sh.signed_orientation,
                    spec.block_normalise, out);
    if (sh.fine_cell > 0) {
        const int coarse = (spec.side / spec.cell) * (spec.side / spec.cell_height()) * spec.bins;
        cell_histograms(mag, ang, spec.side, sh.fine_cell, sh.fine_cell_height(), spec.bins,
                        sh.signed_orientation, spec.block_normalise, out + coarse);
    }
}

}  // namespace

cv::Mat patch_vector(const cv::Mat& patch, const RoiVectorSpec& spec) {
    if (patch.empty()) return cv::Mat::zeros(1, std::max(1, spec.size()), CV_32F);
    return region_vector(patch(spec.shape.band_of(cv::Rect(0, 0, patch.cols, patch.rows))), spec);
}

cv::Mat region_vector(const cv::Mat& band, const RoiVectorSpec& spec) {
    cv::Mat row = cv::Mat::zeros(1, std::max(1, spec.size()), CV_32F);
    if (band.empty() || !spec.check().empty()) return row;
    const cv::Mat f = resized_grey(band, spec.side);
    if (spec.kind == RoiVectorKind::Pixels)
        pixels_vector(f, spec, row);
    else
        gradients_vector(f, spec, row);
    if (spec.shape.profile_lags > 0)
        profile_vector(f, spec.shape.profile_lags, static_cast<float>(spec.shape.profile_weight),
                       row.ptr<float>(0) + base_size(spec));
    return row;
}

std::string StairsProfileSpec::check() const {
    if (rows < 0 || rows > 128) return "stairs profile rows must be 0..128";
    if (spectrum < 0 || spectrum > 32) return "stairs profile spectrum bins must be 0..32";
    if (!(col_lo >= 0.0 && col_hi <= 1.0 && col_hi - col_lo >= 0.05))
        return "stairs profile columns must satisfy 0 <= lo, lo + 0.05 <= hi <= 1";
    if (!(row_lo >= 0.0 && row_hi <= 1.0 && row_hi - row_lo >= 0.1))
        return "stairs profile rows must satisfy 0 <= lo, lo + 0.1 <= hi <= 1";
    if (!(side_out >= 0.0 && side_in >= 0.0 && side_out <= 1.0 && side_in <= 0.5))
        return "stairs profile side strip must satisfy 0 <= out <= 1, 0 <= in <= 0.5";
    return {};
}

namespace {
// v (n values) resampled to m values: area averaging when shrinking, linear when stretching.
void resample(const std::vector<double>& v, int m, double* out) {
    const int n = static_cast<int>(v.size());
    if (n == 0) {
        std::fill(out, out + m, 0.0);
        return;
    }
    if (n >= m) {
        const double step = static_cast<double>(n) / m;
        for (int i = 0; i < m; ++i) {
            const double a = i * step, b = (i + 1) * step;
            double s = 0;
            for (int k = static_cast<int>(a); k < n && k < static_cast<int>(std::ceil(b)); ++k) {
                const double lo = std::max(a, static_cast<double>(k)), hi = std::min(b, k + 1.0);
                if (hi > lo) s += v[static_cast<std::size_t>(k)] * (hi - lo);
            }
            out[i] = s / step;
        }
    } else {
        for (int i = 0; i < m; ++i) {
            const double x = std::clamp((i + 0.5) * n / m - 0.5, 0.0, n - 1.0);
            const int k = std::min(static_cast<int>(x), n - 2 < 0 ? 0 : n - 2);
            const double t = n > 1 ? x - k : 0.0;
            out[i] = n > 1 ? v[static_cast<std::size_t>(k)] * (1 - t) + v[static_cast<std::size_t>(k + 1)] * t
                           : v[0];
        }
    }
}
// cos and sin of 2 pi k i / 64 for k = 1..32, i = 0..63, the phase computed as spectrum_of always did (the
// same doubles: session 11 tabulates them instead of 2 x 64 x bins libm calls per spectrum).
struct DftTable {
    static constexpr int kN = 64, kBins = 32;
    double c[kBins][kN], s[kBins][kN];
    DftTable() {
        for (int k = 1; k <= kBins; ++k)
            for (int i = 0; i < kN; ++i) {
                const double ph = 2.0 * M_PI * k * i / kN;
                c[k - 1][i] = std::cos(ph);
                s[k - 1][i] = std::sin(ph);
            }
    }
};
const DftTable& dft_table() {
    static const DftTable t;
    return t;
}

// Magnitudes of bins 1..bins of the DFT of 64 resampled values (mean removed), L2-normalised.
void spectrum_of(const std::vector<double>& v, int bins, float* out) {
    constexpr int kN = DftTable::kN;
    const DftTable& tab = dft_table();
    double x[kN];
    resample(v, kN, x);
    double m = 0;
    for (double a : x) m += a;
    m /= kN;
    double total = 0;
    std::vector<double> mag(static_cast<std::size_t>(bins));
    for (int k = 1; k <= bins; ++k) {
        double re = 0, im = 0;
        const double* ck = tab.c[k - 1];
        const double* sk = tab.s[k - 1];
        for (int i = 0; i < kN; ++i) {
            re += (x[i] - m) * ck[i];
            im -= (x[i] - m) * sk[i];
        }
        mag[static_cast<std::size_t>(k - 1)] = std::sqrt(re * re + im * im);
        total += re * re + im * im;
    }
    const double norm = total > 1e-18 ? 1.0 / std::sqrt(total) : 0.0;
    for (int k = 0; k < bins; ++k) out[k] = static_cast<float>(mag[static_cast<std::size_t>(k)] * norm);
}
}  // namespace

namespace {
// The pixels the row profile reads: the box (cut to the image) between its spec's column and row shares.
cv::Rect profile_area(const cv::Rect& box, cv::Size image, const StairsProfileSpec& spec) {
    const cv::Rect b = box & cv::Rect(0, 0, image.width, image.height);
    const int x0 = b.x + static_cast<int>(std::lround(spec.col_lo * b.width));
    const int x1 = b.x + static_cast<int>(std::lround(spec.col_hi * b.width));
    const int y0 = b.y + static_cast<int>(std::lround(spec.row_lo * b.height));
    const int y1 = b.y + static_cast<int>(std::lround(spec.row_hi * b.height));
    return {x0, y0, x1 - x0, y1 - y0};
}

cv::Mat grey_region(const cv::Mat& image, const cv::Rect& r) {
    cv::Mat grey;
    if (image.channels() == 3)
        cv::cvtColor(image(r), grey, cv::COLOR_BGR2GRAY);
    else if (image.channels() == 4)
        cv::cvtColor(image(r), grey, cv::COLOR_BGRA2GRAY);
    else
        grey = image(r);
    return grey;
}

// The session-10 part of stairs_profile (a 1 x size() row, the side values left zero).
cv::Mat base_profile(const cv::Mat& image, const cv::Rect& box, const StairsProfileSpec& spec) {
    cv::Mat row = cv::Mat::zeros(1, std::max(1, spec.size()), CV_32F);
    if (!spec.enabled() || !spec.check().empty() || image.empty()) return row;
    const cv::Rect area = profile_area(box, image.size(), spec);
    const int x0 = area.x, x1 = area.x + area.width, y0 = area.y, y1 = area.y + area.height;
    if (x1 - x0 < 2 || y1 - y0 < 4) return row;
    // One row of margin above and below, for the vertical gradient.
    const cv::Mat grey = grey_region(image, cv::Rect(x0, std::max(0, y0 - 1), x1 - x0,
                                                     std::min(image.rows, y1 + 1) - std::max(0, y0 - 1)));
    const int off = y0 - std::max(0, y0 - 1);  // grey's row of y0 (0 or 1)
    const int n = y1 - y0, w = x1 - x0;
    std::vector<double> bright(static_cast<std::size_t>(n)), grad(static_cast<std::size_t>(n));
    double abs_sum = 0;
    for (int y = 0; y < n; ++y) {
        const int gy = y + off;
        const std::uint8_t* r = grey.ptr<std::uint8_t>(gy);
        const std::uint8_t* up = grey.ptr<std::uint8_t>(std::max(0, gy - 1));
        const std::uint8_t* dn = grey.ptr<std::uint8_t>(std::min(grey.rows - 1, gy + 1));
        long sb = 0, sg = 0, sa = 0;
        for (int x = 0; x < w; ++x) {
            sb += r[x];
            const int g = static_cast<int>(dn[x]) - static_cast<int>(up[x]);
            sg += g;
            sa += g < 0 ? -g : g;
        }
        bright[static_cast<std::size_t>(y)] = static_cast<double>(sb) / w;
        grad[static_cast<std::size_t>(y)] = static_cast<double>(sg) / w;
        abs_sum += static_cast<double>(sa) / w;
    }
    double mean = 0;
    for (double v : bright) mean += v;
    mean /= n;
    double var = 0;
    for (double v : bright) var += (v - mean) * (v - mean);
    var /= n;
    const double abs_mean = abs_sum / n;
    if (var < 1e-6 && abs_mean < 1e-6) return row;  // flat
    const double sd = std::sqrt(std::max(var, 1e-12));
    double m3 = 0, m4 = 0;
    for (double& v : bright) {
        v = var > 1e-6 ? (v - mean) / sd : 0.0;
        m3 += v * v * v;
        m4 += v * v * v * v;
    }
    double coh = 0;
    for (double& g : grad) {
        g = abs_mean > 1e-9 ? g / abs_mean : 0.0;
        coh += std::abs(g);
    }
    float* out = row.ptr<float>(0);
    std::vector<double> tmp(static_cast<std::size_t>(spec.rows));
    resample(bright, spec.rows, tmp.data());
    for (int i = 0; i < spec.rows; ++i) out[i] = static_cast<float>(tmp[static_cast<std::size_t>(i)]);
    resample(grad, spec.rows, tmp.data());
    for (int i = 0; i < spec.rows; ++i)
        out[spec.rows + i] = static_cast<float>(tmp[static_cast<std::size_t>(i)]);
    int at = 2 * spec.rows;
    if (spec.spectrum > 0) {
        spectrum_of(bright, spec.spectrum, out + at);
        spectrum_of(grad, spec.spectrum, out + at + spec.spectrum);
        at += 2 * spec.spectrum;
    }
    out[at] = var > 1e-6 ? static_cast<float>(m3 / n) : 0.0f;
    out[at + 1] = var > 1e-6 ? static_cast<float>(m4 / n - 3.0) : 0.0f;
    out[at + 2] = static_cast<float>(coh / n);
    return row;
}

// One end's six values (stairs_side_values) over the grey strip; `mirror`: x runs from the strip's right.
void side_values_of(const cv::Mat& grey, bool mirror, float* out) {
    std::fill(out, out + 6, 0.0f);
    const int n = grey.rows, w = grey.cols;
    if (n < 8 || w < 6) return;
    // Squared horizontal gradient per pixel, summed over 3 rows and 3 columns (the edge of a row is the
    // column where it peaks: a single strong end edge, not the strip's texture, decides it).
    std::vector<double> e(static_cast<std::size_t>(n) * w, 0.0);
    double ex_all = 0, ey_all = 0;
    for (int y = 0; y < n; ++y) {
        const std::uint8_t* r = grey.ptr<std::uint8_t>(y);
        const std::uint8_t* up = grey.ptr<std::uint8_t>(std::max(0, y - 1));
        const std::uint8_t* dn = grey.ptr<std::uint8_t>(std::min(n - 1, y + 1));
        double* ey = e.data() + static_cast<std::size_t>(y) * w;
        for (int x = 1; x + 1 < w; ++x) {
            const double g = static_cast<double>(r[x + 1]) - static_cast<double>(r[x - 1]);
            const double gy = static_cast<double>(dn[x]) - static_cast<double>(up[x]);
            ey[x] = g * g;
            ex_all += g * g;
            ey_all += gy * gy;
        }
    }
    if (ex_all + ey_all < 1e-9) return;
    for (int y = 0; y < n; ++y) {  // 3-column sums in place (h[x] = e[x - 1] + e[x] + e[x + 1])
        double* ey = e.data() + static_cast<std::size_t>(y) * w;
        double prev = 0;
        for (int x = 1; x + 1 < w; ++x) {
            const double cur = ey[x];
            ey[x] = prev + cur + ey[x + 1];
            prev = cur;
        }
    }
    std::vector<double> pos(static_cast<std::size_t>(n)), wt(static_cast<std::size_t>(n));
    for (int y = 0; y < n; ++y) {
        const double* e0 = e.data() + static_cast<std::size_t>(std::max(0, y - 1)) * w;
        const double* e1 = e.data() + static_cast<std::size_t>(y) * w;
        const double* e2 = e.data() + static_cast<std::size_t>(std::min(n - 1, y + 1)) * w;
        double best = -1;
        int at = w / 2;
        for (int x = 1; x + 1 < w; ++x) {
            const double s = (y > 0 ? e0[x] : 0.0) + e1[x] + (y + 1 < n ? e2[x] : 0.0);
            if (s > best) {
                best = s;
                at = x;
            }
        }
        pos[static_cast<std::size_t>(y)] = static_cast<double>(mirror ? (w - 1 - at) : at) / w;
        wt[static_cast<std::size_t>(y)] = std::max(best, 0.0);
    }
    // Rows whose peak is under a fifth of the strongest row's (no end edge: the floor or the wall above)
    // take no part.
    const double wmax = *std::max_element(wt.begin(), wt.end());
    for (double& c : wt)
        if (c < 0.2 * wmax) c = 0.0;
    // Weighted line pos = a + b t, t = y / n.
    double sw = 0, st = 0, sp = 0, stt = 0, stp = 0;
    for (int y = 0; y < n; ++y) {
        const double t = static_cast<double>(y) / n, c = wt[static_cast<std::size_t>(y)];
        const double p = pos[static_cast<std::size_t>(y)];
        sw += c;
        st += c * t;
        sp += c * p;
        stt += c * t * t;
        stp += c * t * p;
    }
    double a = 0.5, b = 0;
    if (sw > 1e-9) {
        const double den = sw * stt - st * st;
        b = std::abs(den) > 1e-12 ? (sw * stp - st * sp) / den : 0.0;
        a = (sp - b * st) / sw;
    }
    // The residual over the edge rows (0 elsewhere), and the edge's moves between consecutive edge rows.
    std::vector<double> res(static_cast<std::size_t>(n), 0.0), jumps;
    double rss = 0, jump_sum = 0;
    int last = -1;
    for (int y = 0; y < n; ++y) {
        if (wt[static_cast<std::size_t>(y)] <= 0.0) continue;
        const double r = pos[static_cast<std::size_t>(y)] - (a + b * static_cast<double>(y) / n);
        res[static_cast<std::size_t>(y)] = r;
        rss += wt[static_cast<std::size_t>(y)] * r * r;
        if (last >= 0) {
            jumps.push_back(std::abs(pos[static_cast<std::size_t>(y)] - pos[static_cast<std::size_t>(last)]));
            jump_sum += jumps.back();
        }
        last = y;
    }
    // The share of the edge's total movement made in its largest 10 % of moves (a stepped end moves in a
    // few jumps, a slant a little every row).
    double top_sum = 0;
    if (!jumps.empty()) {
        const int top = std::max(1, static_cast<int>(jumps.size()) / 10);
        std::nth_element(jumps.begin(), jumps.begin() + (top - 1), jumps.end(), std::greater<double>());
        std::sort(jumps.begin(), jumps.begin() + top, std::greater<double>());
        for (int k = 0; k < top; ++k) top_sum += jumps[static_cast<std::size_t>(k)];
    }
    float spec[32];
    spectrum_of(res, 32, spec);
    double peak = 0, share = 0;
    for (int k = 2; k <= 12; ++k) {
        const double m2 = static_cast<double>(spec[k - 1]) * spec[k - 1];
        peak = std::max(peak, m2);
        share += m2;
    }
    out[0] = static_cast<float>(b);
    out[1] = static_cast<float>(sw > 1e-9 ? std::sqrt(rss / sw) : 0.0);
    out[2] = static_cast<float>(peak);
    out[3] = static_cast<float>(share);
    out[4] = static_cast<float>(jump_sum > 1e-12 ? top_sum / jump_sum : 0.0);
    out[5] = static_cast<float>(ex_all / (ex_all + ey_all));
}

// The two strips of `box` (left, right), clipped to a frame of `frame` size (possibly empty).
void side_strips(const cv::Rect& box, cv::Size frame, const StairsProfileSpec& spec, cv::Rect* left,
                 cv::Rect* right) {
    const cv::Rect all(0, 0, frame.width, frame.height);
    const int y0 = box.y + static_cast<int>(std::lround(spec.row_lo * box.height));
    const int y1 = box.y + static_cast<int>(std::lround(spec.row_hi * box.height));
    const int out = static_cast<int>(std::lround(spec.side_out * box.width));
    const int in = static_cast<int>(std::lround(spec.side_in * box.width));
    *left = cv::Rect(box.x - out, y0, out + in, y1 - y0) & all;
    *right = cv::Rect(box.x + box.width - in, y0, out + in, y1 - y0) & all;
}
}  // namespace

cv::Rect stairs_side_region(const cv::Rect& box, cv::Size frame, const StairsProfileSpec& spec) {
    const cv::Rect all(0, 0, frame.width, frame.height);
    if (!spec.has_side()) return box & all;
    cv::Rect l, r;
    side_strips(box, frame, spec, &l, &r);
    cv::Rect u = l | r;
    return u.area() > 0 ? u : (box & all);
}

cv::Mat stairs_side_values(const cv::Mat& image, const cv::Rect& box, const StairsProfileSpec& spec) {
    cv::Mat row = cv::Mat::zeros(1, StairsProfileSpec::kSideValues, CV_32F);
    if (!spec.has_side() || image.empty() || box.width < 4 || box.height < 4) return row;
    cv::Rect l, r;
    side_strips(box, image.size(), spec, &l, &r);
    if (l.area() > 0) side_values_of(grey_region(image, l), false, row.ptr<float>(0));
    if (r.area() > 0) side_values_of(grey_region(image, r), true, row.ptr<float>(0) + 6);
    return row;
}

cv::Mat stairs_band_values(const cv::Mat& image, const cv::Rect& box, const StairsProfileSpec& spec) {
    cv::Mat row = cv::Mat::zeros(1, StairsProfileSpec::kBandValues, CV_32F);
    if (!spec.has_bands() || image.empty()) return row;
    const cv::Rect area = profile_area(box, image.size(), spec);
    if (area.width < 2 || area.height < 12) return row;
    const cv::Mat grey = grey_region(image, area);
    const int n = grey.rows, w = grey.cols;
    std::vector<double> br(static_cast<std::size_t>(n));
    for (int y = 0; y < n; ++y) {
        const std::uint8_t* r = grey.ptr<std::uint8_t>(y);
        long sum = 0;
        for (int x = 0; x < w; ++x) sum += r[x];
        br[static_cast<std::size_t>(y)] = static_cast<double>(sum) / w;
    }
    const auto B = [&](int y) { return br[static_cast<std::size_t>(std::clamp(y, 0, n - 1))]; };
    std::vector<double> d(static_cast<std::size_t>(n), 0.0);
    double m = 0, abs_sum = 0, dmax = 0;
    for (int y = 1; y + 1 < n; ++y) {
        d[static_cast<std::size_t>(y)] = B(y + 1) - B(y - 1);
        m += d[static_cast<std::size_t>(y)];
        abs_sum += std::abs(d[static_cast<std::size_t>(y)]);
        dmax = std::max(dmax, std::abs(d[static_cast<std::size_t>(y)]));
    }
    if (dmax < 1e-9) return row;
    const int nd = n - 2;
    m /= nd;
    double m2 = 0, m4 = 0;
    for (int y = 1; y + 1 < n; ++y) {
        const double v = d[static_cast<std::size_t>(y)] - m;
        m2 += v * v;
        m4 += v * v * v * v;
    }
    m2 /= nd;
    m4 /= nd;
    float* out = row.ptr<float>(0);
    out[0] = static_cast<float>(m2 > 1e-12 ? std::clamp(m4 / (m2 * m2) - 3.0, -3.0, 30.0) : 0.0);
    std::vector<double> a(d.begin() + 1, d.end() - 1);
    for (double& v : a) v = std::abs(v);
    const int top = std::max(1, nd / 10);
    std::nth_element(a.begin(), a.begin() + (top - 1), a.end(), std::greater<double>());
    std::sort(a.begin(), a.begin() + top, std::greater<double>());
    double top_sum = 0;
    for (int k = 0; k < top; ++k) top_sum += a[static_cast<std::size_t>(k)];
    out[1] = static_cast<float>(abs_sum > 1e-12 ? top_sum / abs_sum : 0.0);
    std::vector<int> peaks;
    std::vector<double> ratios;
    for (int y = 1; y + 1 < n; ++y) {
        const double v = std::abs(d[static_cast<std::size_t>(y)]);
        if (v < 0.3 * dmax) continue;
        bool is_max = true;
        for (int k = std::max(1, y - 3); k <= std::min(n - 2, y + 3) && is_max; ++k)
            if (k != y && (std::abs(d[static_cast<std::size_t>(k)]) > v ||
                           (std::abs(d[static_cast<std::size_t>(k)]) == v && k < y)))
                is_max = false;
        if (!is_max) continue;
        peaks.push_back(y);
        ratios.push_back(std::min(6.0, std::abs(B(y + 4) - B(y - 4)) / v));
    }
    if (!ratios.empty()) {
        std::nth_element(ratios.begin(), ratios.begin() + ratios.size() / 2, ratios.end());
        out[2] = static_cast<float>(ratios[ratios.size() / 2]);
    }
    if (peaks.size() >= 4) {
        double even = 0, odd = 0, all = 0;
        int ne = 0, no = 0;
        for (std::size_t k = 0; k + 1 < peaks.size(); ++k) {
            const double g = peaks[k + 1] - peaks[k];
            all += g;
            if (k % 2 == 0) {
                even += g;
                ++ne;
            } else {
                odd += g;
                ++no;
            }
        }
        all /= static_cast<double>(peaks.size() - 1);
        out[3] = static_cast<float>(all > 0 ? std::abs(even / ne - odd / no) / all : 0.0);
    }
    out[4] = static_cast<float>(static_cast<double>(peaks.size()) / 10.0);
    return row;
}

cv::Mat stairs_profile(const cv::Mat& image, const cv::Rect& box, const StairsProfileSpec& spec) {
    cv::Mat row = base_profile(image, box, spec);
    if (!spec.check().empty()) return row;
    int at = spec.base_size();
    if (spec.has_side()) {
        stairs_side_values(image, box, spec).copyTo(row.colRange(at, at + StairsProfileSpec::kSideValues));
        at += StairsProfileSpec::kSideValues;
    }
    if (spec.has_bands())
        stairs_band_values(image, box, spec).copyTo(row.colRange(at, at + StairsProfileSpec::kBandValues));
    return row;
}

cv::Mat roi_vector(const cv::Mat& image, const cv::Rect& roi, const RoiVectorSpec& spec) {
    const cv::Rect r = spec.shape.region_of(roi, image.size());
    if (r.area() <= 0) return cv::Mat::zeros(1, std::max(1, spec.size()), CV_32F);
    return region_vector(image(r), spec);
}

}  // namespace ers::recognition
