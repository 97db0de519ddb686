#pragma once
// Feature extraction for the obstacle classifier (paper 2.3.3, Fig. 9): the ROI is cut from the grey frame,
// resized to side x side (25x25 = 625 or 50x50 = 2500 values), normalised for brightness and contrast, and
// projected on its first principal components (25 or 50) learnt by PCA over the training ROIs.
//   ObstaclePca pca = ObstaclePca::fit(samples, 25);    // samples: N x side^2 rows from roi_vector()
//   cv::Mat features = pca.project(roi_vector(grey, roi, 25));  // 1 x 25, CV_32F

#include <opencv2/core.hpp>
#include <string>

#include "common/result.hpp"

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
    /// one roi_vector per row, N >= 2). components is clamped to min(N, D).
    static Result<ObstaclePca> fit(const cv::Mat& samples, int components);

    /// Rows of D values to rows of components() values (CV_32F).
    cv::Mat project(const cv::Mat& rows) const;
    /// Components back to the input space (for the reconstruction-error check).
    cv::Mat back_project(const cv::Mat& coefficients) const;
    /// Mean squared reconstruction error per value over the rows of `samples`.
    double reconstruction_error(const cv::Mat& samples) const;

    int components() const { return pca_.eigenvectors.rows; }
    int input_size() const { return pca_.mean.cols; }
    /// The ROI side the vectors were made with (sqrt of input_size()).
    int side() const { return side_; }
    bool empty() const { return pca_.eigenvectors.empty(); }
    /// Whether the ROI vectors are polarity-normalised (see roi_vector); saved in pca.yml.
    bool canonical_polarity() const { return polarity_; }
    void set_canonical_polarity(bool on) { polarity_ = on; }
    /// roi_vector with this model's side and polarity.
    cv::Mat vector_of(const cv::Mat& image, const cv::Rect& roi) const {
        return roi_vector(image, roi, side_, polarity_);
    }

    /// cv::FileStorage YAML: side, components, mean, eigenvalues, eigenvectors.
    Status save(const std::string& path) const;
    /// Errors name the file and the field that is missing or malformed.
    static Result<ObstaclePca> load(const std::string& path);

  private:
    cv::PCA pca_;
    int side_ = 0;
    bool polarity_ = false;
};

}  // namespace ers::recognition
