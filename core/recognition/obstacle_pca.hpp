#pragma once
// Feature extraction for the obstacle classifier (paper 2.3.3, Fig. 9): the ROI is cut from the grey frame,
// resized to side x side (25x25 or 50x50), turned into a vector (its normalised grey values, or oriented-
// gradient channels: recognition/roi_features.hpp) and projected on its first principal components (25 or
// 50) learnt by PCA over the training ROIs. pca.yml records which vector it was fitted on.
//   ObstaclePca pca = ObstaclePca::fit(samples, 25, spec);    // samples: N x spec.size() rows (roi_vector)
//   cv::Mat features = pca.project(pca.vector_of(grey, roi));  // 1 x 25, CV_32F

#include <opencv2/core.hpp>
#include <string>

#include "common/result.hpp"
#include "recognition/aligned_view.hpp"
#include "recognition/roi_features.hpp"

namespace ers::recognition {

/// The ROI of a grey (CV_8UC1) or BGR frame as one CV_32F row of side*side values: clipped to the image,
/// resized with area interpolation to side x side, then shifted and scaled to zero mean and unit standard
/// deviation (a flat patch stays all zeros), so lighting and exposure do not enter the features.
/// An empty ROI after clipping gives an all-zero row.
/// canonical_polarity: the row is also negated when its centre (the middle half of each side) is darker
/// than the whole, so an obstacle darker than its surroundings and one brighter give the same vector
/// (materials and light decide which, not the obstacle's kind).
cv::Mat roi_vector(const cv::Mat& image, const cv::Rect& roi, int side, bool canonical_polarity = false);
/// The same for a patch that is already the ROI (any size).
cv::Mat patch_vector(const cv::Mat& patch, int side, bool canonical_polarity = false);

class ObstaclePca {
  public:
    ObstaclePca() = default;

    /// Learns the mean and the first `components` principal directions of `samples` (N x D, CV_32F,
    /// one roi_vector per row, N >= 2). components is clamped to min(N, D). This overload: grey-value
    /// vectors (RoiVectorKind::Pixels), side = sqrt(D).
    static Result<ObstaclePca> fit(const cv::Mat& samples, int components);
    /// The same for vectors made with `spec` (D must be spec.size()). whiten: project() divides every
    /// component by its standard deviation over the training rows (each component then weighs the same in
    /// the SVM's kernel).
    static Result<ObstaclePca> fit(const cv::Mat& samples, int components, const RoiVectorSpec& spec,
                                   bool whiten = false);

    /// Rows of D values to rows of components() values (CV_32F), whitened when the model is.
    cv::Mat project(const cv::Mat& rows) const;
    /// Components back to the input space (for the reconstruction-error check).
    cv::Mat back_project(const cv::Mat& coefficients) const;
    /// Mean squared reconstruction error per value over the rows of `samples`.
    double reconstruction_error(const cv::Mat& samples) const;

    int components() const { return pca_.eigenvectors.rows; }
    int input_size() const { return pca_.mean.cols; }
    /// The ROI side the vectors were made with (pixels).
    int side() const { return spec_.side; }
    bool empty() const { return pca_.eigenvectors.empty(); }
    /// Whether the ROI vectors are polarity-normalised (see roi_vector); saved in pca.yml.
    bool canonical_polarity() const { return spec_.canonical_polarity; }
    void set_canonical_polarity(bool on) { spec_.canonical_polarity = on; }
    bool whitened() const { return whiten_; }
    /// Turns whitening on or off for project() / back_project() (the eigenvalues stay as fitted).
    void set_whiten(bool on);
    /// What the vectors are (saved in pca.yml).
    const RoiVectorSpec& spec() const { return spec_; }
    /// roi_vector with this model's vector spec.
    cv::Mat vector_of(const cv::Mat& image, const cv::Rect& roi) const {
        return roi_vector(image, roi, spec_);
    }

    /// Session 10: stage 2's native-resolution row-profile block (roi_features.hpp StairsProfileSpec),
    /// standardised with the training rows' mean and scaled (per value) so that the block's variance is
    /// `weight` times the PCA features' (pca.yml "stairs_profile_rows", "_spectrum", "_cols", "_band",
    /// "_weight", "_mean", "_scale"; absent: no block, as every earlier bundle).
    bool has_stairs_profile() const { return profile_.enabled(); }
    const StairsProfileSpec& stairs_profile_spec() const { return profile_; }
    double stairs_profile_weight() const { return profile_weight_; }
    /// The block's values for `box` of `image` (1 x profile size, standardised and scaled), then the
    /// session-21 view's components when there is one; empty without either.
    cv::Mat stairs_features(const cv::Mat& image, const cv::Rect& box) const;
    /// Session 22: stairs_features() without the view (the row-profile block alone; empty without one),
    /// for a bundle whose view decides beside stage 2's mean instead of joining it.
    cv::Mat stairs_profile_features(const cv::Mat& image, const cv::Rect& box) const;
    /// Standardises raw blocks (rows of stairs_profile()) as stairs_features() does.
    cv::Mat scale_stairs_profile(const cv::Mat& raw) const;
    /// Sets the block and fits its standardisation: raw (N x size) blocks of the training rows, features
    /// (N x components) their PCA features (for the variance ratio).
    /// by_group: each of the block's four parts (brightness rows, gradient rows, the two spectra, the
    /// statistics) gets weight / 4 of the variance, its values keeping their relative scale (only the
    /// statistics are standardised one by one); false: every value standardised alike.
    void set_stairs_profile(const StairsProfileSpec& spec, double weight, const cv::Mat& raw,
                            const cv::Mat& features, bool by_group = false, double side_weight = 0.25);
    bool stairs_profile_by_group() const { return profile_by_group_; }
    /// Session 13: with spec.has_extra(), set_stairs_profile fits the session-10 part as without it and then
    /// calls this. Appends (or refits) the side / band values (roi_features.hpp stairs_side_values,
    /// stairs_band_values) keeping the session-10 part's standardisation bit for bit: spec must equal this
    /// model's block but for them; raw (N x spec.size()) the training rows' blocks. They are standardised one
    /// by one, together `side_weight` x the PCA features' variance (pca.yml "stairs_profile_side",
    /// "stairs_profile_bands", "stairs_profile_extra_weight").
    Status set_stairs_side(const StairsProfileSpec& spec, double side_weight, const cv::Mat& raw,
                           const cv::Mat& features);
    double stairs_side_weight() const { return profile_side_weight_; }

    /// Session 21: stage 2's obstacle-aligned view (aligned_view.hpp), its own PCA, appended after the
    /// row-profile block in stairs_features() (a member trained without it reads the prefix, so every
    /// earlier member decides bit for bit as before). Its components are multiplied by `scale` (the
    /// member's kernel sees them beside the block at a chosen weight). pca.yml "stairs_view_size",
    /// "_cell", "_bins", "_signed", "_pad", "_scale", "_mean", "_eigenvectors"; absent: none (every
    /// earlier bundle). Only a bundle with a member that reads it should carry it: it costs every box that
    /// reaches stage 2 its HOG.
    bool has_stairs_view() const { return !view_pca_.mean.empty(); }
    const AlignedViewSpec& stairs_view_spec() const { return view_; }
    int stairs_view_components() const { return has_stairs_view() ? view_pca_.eigenvectors.rows : 0; }
    /// The view's components of `box` (1 x stairs_view_components(), scaled); empty without a view.
    cv::Mat stairs_view_features(const cv::Mat& image, const cv::Rect& box) const;
    /// The same on the view's rectangle already found (view_rectangle with stairs_view_spec()'s pad /
    /// columns).
    cv::Mat stairs_view_features_of_rectangle(const cv::Mat& image, const cv::Rect& rectangle) const;
    /// Sets the view: its spec, its PCA (mean 1 x spec.size(), eigenvectors K x spec.size()) and scale.
    Status set_stairs_view(const AlignedViewSpec& spec, const cv::PCA& pca, double scale);
    /// Values stairs_features() gives: the profile block's and the view's components.
    int stairs_features_size() const { return profile_.size() + stairs_view_components(); }

    /// cv::FileStorage YAML: vector (kind, side, cell, bins, block_normalise, canonical_polarity),
    /// components, whiten, mean, eigenvalues, eigenvectors.
    Status save(const std::string& path) const;
    /// Errors name the file and the field that is missing or malformed. A pca.yml without "vector" (bundles
    /// before session 3) holds grey-value vectors.
    static Result<ObstaclePca> load(const std::string& path);

  private:
    cv::PCA pca_;
    RoiVectorSpec spec_;
    bool whiten_ = false;
    cv::Mat scale_;  // 1 x components: 1 / sqrt(eigenvalue) when whitened
    StairsProfileSpec profile_;
    double profile_weight_ = 0.0;
    bool profile_by_group_ = false;
    double profile_side_weight_ = 0.0;
    cv::Mat profile_mean_, profile_scale_;  // 1 x profile size each
    AlignedViewSpec view_;                  // session 21
    cv::PCA view_pca_;
    double view_scale_ = 1.0;
};

/// The summed variance of a feature matrix's columns (one sample a row): what the stage-2 block's extra
/// values and the aligned view are weighed against.
double features_variance(const cv::Mat& features);

}  // namespace ers::recognition
