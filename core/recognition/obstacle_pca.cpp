#include "recognition/obstacle_pca.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace ers::recognition {

cv::Mat patch_vector(const cv::Mat& patch, int side, bool canonical_polarity) {
    cv::Mat row = cv::Mat::zeros(1, side * side, CV_32F);
    if (patch.empty() || side <= 0) return row;
    cv::Mat grey;
    if (patch.channels() == 3)
        cv::cvtColor(patch, grey, cv::COLOR_BGR2GRAY);
    else if (patch.channels() == 4)
        cv::cvtColor(patch, grey, cv::COLOR_BGRA2GRAY);
    else
        grey = patch;
    cv::Mat small;
    cv::resize(grey, small, cv::Size(side, side), 0, 0, grey.cols > side ? cv::INTER_AREA : cv::INTER_LINEAR);
    cv::Mat f;
    small.convertTo(f, CV_32F);
    cv::Scalar mean, stddev;
    cv::meanStdDev(f, mean, stddev);
    if (stddev[0] > 1e-3) {
        f = (f - mean[0]) / stddev[0];
        if (canonical_polarity) {
            const int q = side / 4;
            const cv::Rect centre(q, q, std::max(1, side - 2 * q), std::max(1, side - 2 * q));
            if (cv::mean(f(centre))[0] < 0) f = -f;
        }
    } else {
        f.setTo(0);
    }
    f.reshape(1, 1).copyTo(row);
    return row;
}

cv::Mat roi_vector(const cv::Mat& image, const cv::Rect& roi, int side, bool canonical_polarity) {
    cv::Rect r = roi & cv::Rect(0, 0, image.cols, image.rows);
    if (r.area() <= 0) return cv::Mat::zeros(1, side * side, CV_32F);
    return patch_vector(image(r), side, canonical_polarity);
}

Result<ObstaclePca> ObstaclePca::fit(const cv::Mat& samples, int components) {
    if (samples.empty() || samples.rows < 2 || samples.type() != CV_32F)
        return Error{"PCA needs at least 2 CV_32F sample rows", "pca"};
    int side = static_cast<int>(std::lround(std::sqrt(static_cast<double>(samples.cols))));
    if (side * side != samples.cols) return Error{"sample length is not a square side*side", "pca"};
    if (components < 1) return Error{"components must be >= 1", "pca"};
    components = std::min({components, samples.rows, samples.cols});
    ObstaclePca out;
    out.pca_ = cv::PCA(samples, cv::noArray(), cv::PCA::DATA_AS_ROW, components);
    out.side_ = side;
    return out;
}

cv::Mat ObstaclePca::project(const cv::Mat& rows) const {
    return pca_.project(rows);
}

cv::Mat ObstaclePca::back_project(const cv::Mat& coefficients) const {
    return pca_.backProject(coefficients);
}

double ObstaclePca::reconstruction_error(const cv::Mat& samples) const {
    if (samples.empty()) return 0.0;
    cv::Mat back = back_project(project(samples));
    double sq = cv::norm(samples, back, cv::NORM_L2SQR);
    return sq / static_cast<double>(samples.total());
}

Status ObstaclePca::save(const std::string& path) const {
    try {
        cv::FileStorage fs(path, cv::FileStorage::WRITE);
        if (!fs.isOpened()) return Error{"cannot write", path};
        fs << "side" << side_ << "components" << components() << "canonical_polarity" << (polarity_ ? 1 : 0);
        fs << "mean" << pca_.mean << "eigenvalues" << pca_.eigenvalues << "eigenvectors" << pca_.eigenvectors;
    } catch (const cv::Exception& e) {
        return Error{std::string("cannot write: ") + e.what(), path};
    }
    return {};
}

Result<ObstaclePca> ObstaclePca::load(const std::string& path) {
    ObstaclePca out;
    try {
        cv::FileStorage fs(path, cv::FileStorage::READ);
        if (!fs.isOpened()) return Error{"missing or unreadable PCA model", path};
        if (fs["side"].empty() || !fs["side"].isInt())
            return Error{"field 'side' missing or not an integer", path};
        out.side_ = static_cast<int>(fs["side"]);
        out.polarity_ = !fs["canonical_polarity"].empty() && static_cast<int>(fs["canonical_polarity"]) != 0;
        fs["mean"] >> out.pca_.mean;
        fs["eigenvalues"] >> out.pca_.eigenvalues;
        fs["eigenvectors"] >> out.pca_.eigenvectors;
    } catch (const cv::Exception& e) {
        return Error{std::string("malformed PCA model: ") + e.what(), path};
    }
    const int d = out.side_ * out.side_;
    if (out.side_ <= 0) return Error{"field 'side' must be > 0", path};
    if (out.pca_.mean.empty() || out.pca_.mean.rows != 1 || out.pca_.mean.cols != d ||
        out.pca_.mean.type() != CV_32F)
        return Error{"field 'mean' missing or not a 1 x side^2 float matrix", path};
    if (out.pca_.eigenvectors.empty() || out.pca_.eigenvectors.cols != d ||
        out.pca_.eigenvectors.type() != CV_32F)
        return Error{"field 'eigenvectors' missing or not a components x side^2 float matrix", path};
    return out;
}

}  // namespace ers::recognition
