#pragma once
// A trained cascade of boosted Haar stumps (paper 2.3.2, Fig. 8): stages of decision stumps whose summed
// leaf values must reach each stage's threshold for a window to pass. It decides exactly as OpenCV's
// cv::CascadeClassifier does on the same window (same features, normalisation, float arithmetic and stage
// threshold epsilon), so the trainer can bootstrap negatives and measure rates with it, and
// cascade_xml.hpp exports it for cv::CascadeClassifier.
//   HaarCascade c = ...;                        // from HaarCascadeTrainer or read_cascade_xml()
//   bool obstacle = c.accepts(make_window_sample(crop));

#include <opencv2/core.hpp>
#include <vector>

#include "recognition/haar_feature.hpp"
#include "recognition/integral_image.hpp"

namespace ers::recognition {

/// A decision stump: value < threshold gives `left`, otherwise `right` (OpenCV's ordered stump).
struct HaarStump {
    int feature = 0;  // index into HaarCascade::features
    float threshold = 0.f;
    float left = 0.f;
    float right = 0.f;
};

struct HaarStage {
    std::vector<HaarStump> stumps;
    float threshold = 0.f;  // pass when the sum of leaf values >= threshold (minus OpenCV's 1e-5)
};

struct HaarCascade {
    cv::Size window{25, 25};
    std::vector<HaarFeature> features;  // only the features the stumps use
    std::vector<HaarStage> stages;

    /// OpenCV's CascadeClassifierImpl::Data::read subtracts this from every stage threshold.
    static constexpr float kStageThresholdEps = 1e-5f;

    /// The stage sum of `stage` for a valid sample (float leaves summed in a double, as OpenCV).
    double stage_sum(int stage, const WindowSample& s) const;
    /// Does `stage` pass the sample (sum >= threshold - kStageThresholdEps)?
    bool stage_passes(int stage, const WindowSample& s) const;
    /// 1 when every stage passes, else -k for the first failing stage k (OpenCV's runAt convention: 0 =
    /// rejected by stage 0); -1 and not evaluated when the window is flat (invalid sample), as OpenCV.
    int evaluate(const WindowSample& s) const;
    /// The same on an integral image at window origin `pt`, with its normalisation already computed.
    int evaluate(const int* sum, int step, float norm_factor) const;
    bool accepts(const WindowSample& s) const { return s.valid && evaluate(s) == 1; }

    int weak_count() const;
    bool empty() const { return stages.empty(); }
};

/// Windows of `grey` (CV_8UC1) that the cascade accepts, scanned like detectMultiScale (its pyramid and
/// steps) but without grouping: boxes in frame pixels, and the level crop (window x window grey) of each.
struct ScanHit {
    cv::Rect box;
    cv::Mat crop;
};
std::vector<ScanHit> scan_cascade(const HaarCascade& cascade, const cv::Mat& grey, double scale_factor,
                                  int max_hits = 0, int position_step = 0);

}  // namespace ers::recognition
