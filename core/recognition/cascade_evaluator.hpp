#pragma once
// The cascade's own evaluator (session 11): the raw windows cv::CascadeClassifier (OpenCV 4.6's
// CascadeClassifierImpl with HaarEvaluator and predictOrderedStump) gives on a level image, exactly (same
// positions, same decisions, the same skip of the position after one the first stage rejects: the invoker's
// `if (result == 0) x += step`; a flat window, setWindow false, gives -1 and does not skip), but with many
// neighbouring windows of a row evaluated at once (AVX-512: 16, AVX2: 8) stage by stage under a lane mask.
// OpenCV's arithmetic in its order: int rect sums, float weight * float(sum) added in float, times the
// window's float varianceNormFactor (from the inner rect's sum and sum of squares, in double), compared with
// the stump's float threshold; the leaves summed in a double, compared with the stage threshold (float,
// minus 1e-5f). The file is compiled with -ffp-contract=off (no FMA).
//   CascadeEvaluator ev(haar_cascade);             // read_cascade_xml(bundle/cascade.xml)
//   CascadeLevel L; ev.prepare(level_image, 2, L);  // integral images in the evaluator's layout
//   ev.scan(L, 0, 0, L.width - 25, L.height - 25, CascadeThin::None, hits);   // OpenCV's raw windows
// The instruction set: the best the CPU has, or ERS_CASCADE_ISA=scalar|avx2|avx512 (capped by the CPU).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <mutex>
#include <opencv2/core.hpp>
#include <vector>

#include "recognition/haar_cascade.hpp"

namespace ers::recognition {

enum class CascadeIsa { Scalar = 0, Avx2 = 1, Avx512 = 2 };
/// The best instruction set this CPU runs.
CascadeIsa best_cascade_isa();
/// ERS_CASCADE_ISA (scalar / avx2 / avx512), never above best_cascade_isa(); unset: the best.
CascadeIsa cascade_isa_from_env();
const char* to_string(CascadeIsa isa);

/// A level image's integral images (sum CV_32S, squares modulo 2^32 as OpenCV's CV_32S sqsum) in the
/// evaluator's layout: step 2 keeps the even and the odd columns of each row in two planes, so the same
/// corner of neighbouring step-2 windows is one contiguous load; step 1 is the plain layout.
struct CascadeLevel {
    int width = 0, height = 0;  // level image (pixels)
    int step = 2;               // the grid step the layout serves (1 or 2)
    int stride = 0;             // ints per integral row
    int half = 0;               // step 2: ints per column plane (stride = 2 half)
    std::vector<std::int32_t> sum;
    std::vector<std::uint32_t> sqsum;
};

/// level_thin_fine's choice of a step-2 level's windows (in its grid coordinates gx = x / 2, gy = y / 2):
/// all, the checkerboard half (gx + gy even) or the even quarter (gx, gy even). A window not kept is still
/// run through the first stage (it decides whether OpenCV skips the next position).
enum class CascadeThin { None, Checker, EvenQuarter };

class CascadeEvaluator {
  public:
    CascadeEvaluator() = default;
    explicit CascadeEvaluator(const HaarCascade& cascade);

    bool empty() const { return stages_.empty(); }
    cv::Size window() const { return window_; }

    /// The integral images of `level` (CV_8UC1) for a scan at grid step `step` (1 or 2).
    void prepare(const cv::Mat& level, int step, CascadeLevel& out) const;

    /// OpenCV's scan of the positions (x0 + i step, y0 + j step) with x <= x1, y <= y1 (rows top to bottom,
    /// x ascending, the skip rule within each row starting at x0): the accepted (and kept) window origins
    /// appended to `hits` in that order. x0 must have the parity of the scan's grid (any for step 1).
    void scan(const CascadeLevel& level, int x0, int y0, int x1, int y1, CascadeThin thin,
              std::vector<cv::Point>& hits, CascadeIsa isa) const;
    void scan(const CascadeLevel& level, int x0, int y0, int x1, int y1, CascadeThin thin,
              std::vector<cv::Point>& hits) const {
        scan(level, x0, y0, x1, y1, thin, hits, isa_);
    }

    /// OpenCV's runAt on one window (scalar): 1 accepted, -k rejected by stage k (0 for the first stage), -1
    /// also for a flat window (not evaluated).
    int run_at(const CascadeLevel& level, int x, int y) const;

    CascadeIsa isa() const { return isa_; }
    void set_isa(CascadeIsa isa) { isa_ = isa; }

    struct Stump {
        int nrects = 2;
        float w[3] = {0, 0, 0};
        float threshold = 0;
        double left = 0, right = 0;
        int dx[12] = {}, dy[12] = {};  // the corners of the rects (window pixels), CALC_SUM_OFS order
    };
    struct Stage {
        int first = 0, count = 0;
        float threshold = 0;  // the stage threshold minus 1e-5f, as OpenCV stores it
    };
    /// Corner offsets (ints) of every stump for one layout (stride, half, step, x parity).
    struct Offsets {
        int stride = 0, half = 0, step = 0, parity = 0;
        std::vector<int> ofs;  // 12 per stump
        int norm[4] = {};      // the inner rect's corners
    };

  private:
    const Offsets& offsets(const CascadeLevel& l, int parity) const;

    cv::Size window_{25, 25};
    std::vector<Stump> stumps_;
    std::vector<Stage> stages_;
    double norm_area_ = 0;
    CascadeIsa isa_ = CascadeIsa::Scalar;
    struct OffsetCache {
        std::mutex mutex;
        std::vector<std::unique_ptr<Offsets>> tables;
    };
    std::shared_ptr<OffsetCache> cache_ = std::make_shared<OffsetCache>();  // copies share it (same stumps)
};

/// The rows detectMultiScale scans at one scale: y < this (window rows of the level). Its invoker cuts the
/// level's working height szw_h (level rows + 1 - window) into nstripes stripes of
/// max((szw_h / ystep + nstripes - 1) / nstripes, 1) * ystep rows, nstripes = cvCeil(szw.width / 32.) of
/// the call's first scale; the integer division can drop the last row of a step-2 level.
inline int opencv_row_limit(int szw_h, int ystep, int nstripes) {
    const int stripe = std::max((szw_h / ystep + nstripes - 1) / nstripes, 1) * ystep;
    return std::min(nstripes * stripe, szw_h);
}
inline int opencv_stripes(int szw_w) {
    return static_cast<int>(std::ceil(szw_w / 32.));
}

/// cv::CascadeClassifier::detectMultiScale's raw windows (no grouping; minNeighbors 0) of `grey` in its
/// single-thread order: the levels of detectMultiScaleNoGrouping (factors sf^i kept as float, windows within
/// [min_size, max_size]), each resized as FeatureEvaluator::setImage (INTER_LINEAR_EXACT), scanned at
/// OpenCV's step (2 below a factor of 2, else 1).
std::vector<cv::Rect> cascade_detect_raw(const CascadeEvaluator& ev, const cv::Mat& grey, double scale_factor,
                                         cv::Size min_size, cv::Size max_size, CascadeIsa isa);

}  // namespace ers::recognition
