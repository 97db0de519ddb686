#include "recognition/obstacle_pca.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <utility>
#include <vector>

#include "common/opencv_error.hpp"

namespace ers::recognition {

cv::Mat patch_vector(const cv::Mat& patch, int side, bool canonical_polarity) {
    RoiVectorSpec spec;
    spec.side = side;
    spec.canonical_polarity = canonical_polarity;
    if (side <= 0) return cv::Mat::zeros(1, std::max(1, side * side), CV_32F);
    return patch_vector(patch, spec);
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
    RoiVectorSpec spec;
    spec.side = side;
    return fit(samples, components, spec, false);
}

Result<ObstaclePca> ObstaclePca::fit(const cv::Mat& samples, int components, const RoiVectorSpec& spec,
                                     bool whiten) {
    if (samples.empty() || samples.rows < 2 || samples.type() != CV_32F)
        return Error{"PCA needs at least 2 CV_32F sample rows", "pca"};
    if (std::string e = spec.check(); !e.empty()) return Error{e, "pca"};
    if (samples.cols != spec.size())
        return Error{"sample length " + std::to_string(samples.cols) + " is not the vector's " +
                         std::to_string(spec.size()),
                     "pca"};
    if (components < 1) return Error{"components must be >= 1", "pca"};
    components = std::min({components, samples.rows, samples.cols});
    ObstaclePca out;
    out.pca_ = cv::PCA(samples, cv::noArray(), cv::PCA::DATA_AS_ROW, components);
    out.spec_ = spec;
    out.set_whiten(whiten);
    return out;
}

void ObstaclePca::set_whiten(bool on) {
    whiten_ = on;
    scale_.release();
    if (!on || pca_.eigenvalues.empty()) return;
    scale_.create(1, components(), CV_32F);
    for (int i = 0; i < components(); ++i)
        scale_.at<float>(0, i) = 1.0f / std::sqrt(std::max(pca_.eigenvalues.at<float>(i), 1e-12f));
}

cv::Mat ObstaclePca::project(const cv::Mat& rows) const {
    cv::Mat p = pca_.project(rows);
    if (whiten_ && !scale_.empty())
        for (int r = 0; r < p.rows; ++r) p.row(r) = p.row(r).mul(scale_);
    return p;
}

cv::Mat ObstaclePca::back_project(const cv::Mat& coefficients) const {
    if (!whiten_ || scale_.empty()) return pca_.backProject(coefficients);
    cv::Mat c = coefficients.clone();
    for (int r = 0; r < c.rows; ++r) c.row(r) = c.row(r) / scale_;
    return pca_.backProject(c);
}

double ObstaclePca::reconstruction_error(const cv::Mat& samples) const {
    if (samples.empty()) return 0.0;
    cv::Mat back = back_project(project(samples));
    double sq = cv::norm(samples, back, cv::NORM_L2SQR);
    return sq / static_cast<double>(samples.total());
}

cv::Mat ObstaclePca::scale_stairs_profile(const cv::Mat& raw) const {
    if (!profile_.enabled() || raw.empty()) return {};
    cv::Mat out(raw.rows, raw.cols, CV_32F);
    for (int r = 0; r < raw.rows; ++r) {
        const float* a = raw.ptr<float>(r);
        const float* m = profile_mean_.ptr<float>(0);
        const float* k = profile_scale_.ptr<float>(0);
        float* o = out.ptr<float>(r);
        for (int c = 0; c < raw.cols; ++c) o[c] = (a[c] - m[c]) * k[c];
    }
    return out;
}

cv::Mat ObstaclePca::stairs_features(const cv::Mat& image, const cv::Rect& box) const {
    if (!has_stairs_view()) {
        if (!profile_.enabled()) return {};
        return scale_stairs_profile(stairs_profile(image, box, profile_));
    }
    cv::Mat view = stairs_view_features(image, box);
    if (!profile_.enabled()) return view;
    cv::Mat out;
    cv::hconcat(scale_stairs_profile(stairs_profile(image, box, profile_)), view, out);
    return out;
}

cv::Mat ObstaclePca::stairs_profile_features(const cv::Mat& image, const cv::Rect& box) const {
    if (!profile_.enabled()) return {};
    return scale_stairs_profile(stairs_profile(image, box, profile_));
}

cv::Mat ObstaclePca::stairs_view_features(const cv::Mat& image, const cv::Rect& box) const {
    if (!has_stairs_view()) return {};
    cv::Mat p = view_pca_.project(aligned_view_vector(image, box, view_));
    if (view_scale_ != 1.0) p *= view_scale_;
    return p;
}

cv::Mat ObstaclePca::stairs_view_features_of_rectangle(const cv::Mat& image,
                                                       const cv::Rect& rectangle) const {
    if (!has_stairs_view()) return {};
    cv::Mat p = view_pca_.project(aligned_view_of_rectangle(image, rectangle, view_));
    if (view_scale_ != 1.0) p *= view_scale_;
    return p;
}

Status ObstaclePca::set_stairs_view(const AlignedViewSpec& spec, const cv::PCA& pca, double scale) {
    if (std::string e = spec.check(); !e.empty()) return Error{e, "stairs_view"};
    const int d = spec.size();
    if (pca.mean.rows != 1 || pca.mean.cols != d || pca.mean.type() != CV_32F || pca.eigenvectors.empty() ||
        pca.eigenvectors.cols != d || pca.eigenvectors.type() != CV_32F)
        return Error{"the view's PCA must have a 1 x " + std::to_string(d) + " mean and K x " +
                         std::to_string(d) + " eigenvectors (float)",
                     "stairs_view"};
    view_ = spec;
    view_pca_ = cv::PCA();
    view_pca_.mean = pca.mean.clone();
    view_pca_.eigenvectors = pca.eigenvectors.clone();
    view_pca_.eigenvalues = pca.eigenvalues.clone();
    view_scale_ = scale;
    return {};
}

double features_variance(const cv::Mat& features) {
    double v = 0;
    for (int c = 0; c < features.cols; ++c) {
        cv::Scalar m, sd;
        cv::meanStdDev(features.col(c), m, sd);
        v += sd[0] * sd[0];
    }
    return v;
}

Status ObstaclePca::set_stairs_side(const StairsProfileSpec& spec, double side_weight, const cv::Mat& raw,
                                    const cv::Mat& features) {
    const StairsProfileSpec& k = profile_;
    if (!spec.has_extra() || !k.enabled() || k.rows != spec.rows || k.spectrum != spec.spectrum ||
        k.col_lo != spec.col_lo || k.col_hi != spec.col_hi || k.row_lo != spec.row_lo ||
        k.row_hi != spec.row_hi)
        return Error{"the session-13 values need the same stairs profile block without them",
                     "stairs_profile"};
    if (raw.cols != spec.size() || raw.type() != CV_32F)
        return Error{"raw blocks must be N x " + std::to_string(spec.size()), "stairs_profile"};
    const int nb = spec.base_size(), n = spec.size();
    cv::Mat mean = cv::Mat::zeros(1, n, CV_32F), scale = cv::Mat::zeros(1, n, CV_32F);
    profile_mean_.colRange(0, nb).copyTo(mean.colRange(0, nb));
    profile_scale_.colRange(0, nb).copyTo(scale.colRange(0, nb));
    const double per_value = std::sqrt(side_weight * features_variance(features) / (n - nb));
    for (int c = nb; c < n; ++c) {
        cv::Scalar m, sd;
        cv::meanStdDev(raw.col(c), m, sd);
        mean.at<float>(0, c) = static_cast<float>(m[0]);
        scale.at<float>(0, c) = sd[0] > 1e-6 ? static_cast<float>(per_value / sd[0]) : 0.0f;
    }
    profile_ = spec;
    profile_side_weight_ = side_weight;
    profile_mean_ = mean;
    profile_scale_ = scale;
    return {};
}

void ObstaclePca::set_stairs_profile(const StairsProfileSpec& spec, double weight, const cv::Mat& raw,
                                     const cv::Mat& features, bool by_group, double side_weight) {
    if (spec.has_extra()) {  // session 13: the session-10 part as without the side / band values, then them
        const StairsProfileSpec base = spec.base();
        set_stairs_profile(base, weight,
                           raw.cols == spec.size() ? cv::Mat(raw.colRange(0, base.size())) : raw, features,
                           by_group);
        if (raw.rows >= 2 && raw.cols == spec.size()) (void)set_stairs_side(spec, side_weight, raw, features);
        return;
    }
    profile_side_weight_ = 0.0;
    profile_ = spec;
    profile_weight_ = weight;
    profile_by_group_ = by_group;
    const int n = spec.size();
    profile_mean_ = cv::Mat::zeros(1, std::max(1, n), CV_32F);
    profile_scale_ = cv::Mat::zeros(1, std::max(1, n), CV_32F);
    if (!spec.enabled() || raw.rows < 2 || raw.cols != n) return;
    double feature_var = 0;
    for (int c = 0; c < features.cols; ++c) {
        cv::Scalar m, sd;
        cv::meanStdDev(features.col(c), m, sd);
        feature_var += sd[0] * sd[0];
    }
    const double per_value = std::sqrt(weight * feature_var / n);
    std::vector<double> sds(static_cast<std::size_t>(n));
    for (int c = 0; c < n; ++c) {
        cv::Scalar m, sd;
        cv::meanStdDev(raw.col(c), m, sd);
        profile_mean_.at<float>(0, c) = static_cast<float>(m[0]);
        sds[static_cast<std::size_t>(c)] = sd[0];
        profile_scale_.at<float>(0, c) = sd[0] > 1e-6 ? static_cast<float>(per_value / sd[0]) : 0.0f;
    }
    if (!by_group) return;
    // Parts [begin, end): brightness rows, gradient rows, spectra, statistics (standardised each).
    const int r = spec.rows, k = 2 * spec.spectrum;
    const int parts[4][2] = {{0, r}, {r, 2 * r}, {2 * r, 2 * r + k}, {2 * r + k, n}};
    const int n_parts = k > 0 ? 4 : 3;
    for (const auto& part : parts) {
        if (part[1] <= part[0]) continue;
        const bool stats = part[0] == 2 * r + k;
        double var = 0;
        for (int c = part[0]; c < part[1]; ++c)
            var += stats ? (sds[static_cast<std::size_t>(c)] > 1e-6 ? 1.0 : 0.0)
                         : sds[static_cast<std::size_t>(c)] * sds[static_cast<std::size_t>(c)];
        const double g = var > 1e-12 ? std::sqrt(weight * feature_var / n_parts / var) : 0.0;
        for (int c = part[0]; c < part[1]; ++c) {
            const double sd = sds[static_cast<std::size_t>(c)];
            profile_scale_.at<float>(0, c) =
                static_cast<float>(stats ? (sd > 1e-6 ? g / sd : 0.0) : (sd > 1e-6 ? g : 0.0));
        }
    }
}

Status ObstaclePca::save(const std::string& path) const {
    try {
        cv::FileStorage fs(path, cv::FileStorage::WRITE);
        if (!fs.isOpened()) return Error{"cannot write", path};
        fs << "vector" << to_string(spec_.kind) << "side" << spec_.side << "components" << components()
           << "canonical_polarity" << (spec_.canonical_polarity ? 1 : 0);
        if (spec_.kind == RoiVectorKind::Gradients)
            fs << "cell" << spec_.cell << "bins" << spec_.bins << "block_normalise"
               << (spec_.block_normalise ? 1 : 0);
        if (spec_.kind == RoiVectorKind::Gradients && spec_.cell_rows > 0 && spec_.cell_rows != spec_.cell)
            fs << "cell_rows" << spec_.cell_rows;  // absent: square cells (every earlier bundle)
        if (spec_.shape.band_top != 0.0 || spec_.shape.band_bottom != 1.0)
            fs << "band_top" << spec_.shape.band_top << "band_bottom" << spec_.shape.band_bottom;
        if (spec_.shape.widen != 1.0) fs << "widen" << spec_.shape.widen;
        if (spec_.shape.profile_lags > 0)
            fs << "profile_lags" << spec_.shape.profile_lags << "profile_weight"
               << spec_.shape.profile_weight;
        // Session 9 keys (absent: unsigned orientation, no fine grid, as every earlier bundle).
        if (spec_.shape.signed_orientation) fs << "signed" << 1;
        if (spec_.shape.fine_cell > 0) fs << "fine_cell" << spec_.shape.fine_cell;
        if (spec_.shape.fine_cell > 0 && spec_.shape.fine_cell_rows > 0 &&
            spec_.shape.fine_cell_rows != spec_.shape.fine_cell)
            fs << "fine_cell_rows" << spec_.shape.fine_cell_rows;
        if (profile_.enabled())  // session 10 (absent: no stage-2 profile block)
            fs << "stairs_profile_rows" << profile_.rows << "stairs_profile_spectrum" << profile_.spectrum
               << "stairs_profile_cols" << std::vector<double>{profile_.col_lo, profile_.col_hi}
               << "stairs_profile_band" << std::vector<double>{profile_.row_lo, profile_.row_hi}
               << "stairs_profile_weight" << profile_weight_ << "stairs_profile_scaling"
               << (profile_by_group_ ? "groups" : "values") << "stairs_profile_mean" << profile_mean_
               << "stairs_profile_scale" << profile_scale_;
        if (profile_.has_side())  // session 13 (absent: no side values)
            fs << "stairs_profile_side" << std::vector<double>{profile_.side_out, profile_.side_in};
        if (profile_.has_bands()) fs << "stairs_profile_bands" << 1;  // session 13 (absent: none)
        if (profile_.has_extra()) fs << "stairs_profile_extra_weight" << profile_side_weight_;
        if (has_stairs_view() && view_.align_columns) fs << "stairs_view_columns" << 1;
        if (has_stairs_view())  // session 21 (absent: no aligned view)
            fs << "stairs_view_size" << std::vector<int>{view_.width, view_.height} << "stairs_view_cell"
               << std::vector<int>{view_.cell_w, view_.cell_h} << "stairs_view_bins" << view_.bins
               << "stairs_view_signed" << (view_.signed_orientation ? 1 : 0) << "stairs_view_pad" << view_.pad
               << "stairs_view_scale" << view_scale_ << "stairs_view_mean" << view_pca_.mean
               << "stairs_view_eigenvectors" << view_pca_.eigenvectors;
        fs << "whiten" << (whiten_ ? 1 : 0);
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
        if (!fs["vector"].empty()) {
            if (!fs["vector"].isString()) return Error{"field 'vector' is not a string", path};
            auto kind = roi_vector_kind_from_string(static_cast<std::string>(fs["vector"]));
            if (!kind) return Error{"field 'vector': " + kind.error().message, path};
            out.spec_.kind = *kind;
        }
        out.spec_.side = static_cast<int>(fs["side"]);
        auto flag = [&](const char* key, bool fallback) {
            return fs[key].empty() ? fallback : static_cast<int>(fs[key]) != 0;
        };
        out.spec_.canonical_polarity = flag("canonical_polarity", false);
        if (out.spec_.kind == RoiVectorKind::Gradients) {
            if (fs["cell"].empty() || !fs["cell"].isInt() || fs["bins"].empty() || !fs["bins"].isInt())
                return Error{"fields 'cell' and 'bins' missing or not integers (gradient vectors)", path};
            out.spec_.cell = static_cast<int>(fs["cell"]);
            out.spec_.bins = static_cast<int>(fs["bins"]);
            out.spec_.block_normalise = flag("block_normalise", true);
            if (!fs["cell_rows"].empty()) {
                if (!fs["cell_rows"].isInt()) return Error{"field 'cell_rows' is not an integer", path};
                out.spec_.cell_rows = static_cast<int>(fs["cell_rows"]);
            }
        }
        // Session 8 keys (absent: the whole ROI, no shape descriptor, as every earlier bundle).
        auto real = [&](const char* key, double& v) {
            if (fs[key].empty()) return true;
            if (!fs[key].isReal() && !fs[key].isInt()) return false;
            v = static_cast<double>(fs[key]);
            return true;
        };
        if (!real("band_top", out.spec_.shape.band_top) ||
            !real("band_bottom", out.spec_.shape.band_bottom) ||
            !real("profile_weight", out.spec_.shape.profile_weight) || !real("widen", out.spec_.shape.widen))
            return Error{"fields 'band_top', 'band_bottom', 'profile_weight', 'widen' must be numbers", path};
        if (!fs["profile_lags"].empty()) {
            if (!fs["profile_lags"].isInt()) return Error{"field 'profile_lags' is not an integer", path};
            out.spec_.shape.profile_lags = static_cast<int>(fs["profile_lags"]);
        }
        out.spec_.shape.signed_orientation = flag("signed", false);
        for (auto [key, v] : {std::pair<const char*, int*>{"fine_cell", &out.spec_.shape.fine_cell},
                              {"fine_cell_rows", &out.spec_.shape.fine_cell_rows}})
            if (!fs[key].empty()) {
                if (!fs[key].isInt())
                    return Error{std::string("field '") + key + "' is not an integer", path};
                *v = static_cast<int>(fs[key]);
            }
        if (!fs["stairs_profile_rows"].empty()) {  // session 10
            StairsProfileSpec ps;
            if (!fs["stairs_profile_rows"].isInt() || fs["stairs_profile_spectrum"].empty() ||
                !fs["stairs_profile_spectrum"].isInt())
                return Error{"fields 'stairs_profile_rows' / 'stairs_profile_spectrum' must be integers",
                             path};
            ps.rows = static_cast<int>(fs["stairs_profile_rows"]);
            ps.spectrum = static_cast<int>(fs["stairs_profile_spectrum"]);
            std::vector<double> cols, band;
            fs["stairs_profile_cols"] >> cols;
            fs["stairs_profile_band"] >> band;
            if (cols.size() != 2 || band.size() != 2)
                return Error{"fields 'stairs_profile_cols' / 'stairs_profile_band' must be 2 numbers", path};
            ps.col_lo = cols[0];
            ps.col_hi = cols[1];
            ps.row_lo = band[0];
            ps.row_hi = band[1];
            if (!fs["stairs_profile_side"].empty()) {  // session 13
                std::vector<double> side;
                fs["stairs_profile_side"] >> side;
                if (side.size() != 2) return Error{"field 'stairs_profile_side' must be 2 numbers", path};
                ps.side_out = side[0];
                ps.side_in = side[1];
            }
            ps.bands = !fs["stairs_profile_bands"].empty() && fs["stairs_profile_bands"].isInt() &&
                       static_cast<int>(fs["stairs_profile_bands"]) != 0;
            if (ps.has_extra() && !real("stairs_profile_extra_weight", out.profile_side_weight_))
                return Error{"field 'stairs_profile_extra_weight' must be a number", path};
            if (std::string e = ps.check(); !e.empty()) return Error{"bad stairs profile: " + e, path};
            out.profile_ = ps;
            if (!real("stairs_profile_weight", out.profile_weight_))
                return Error{"field 'stairs_profile_weight' must be a number", path};
            out.profile_by_group_ = !fs["stairs_profile_scaling"].empty() &&
                                    fs["stairs_profile_scaling"].isString() &&
                                    static_cast<std::string>(fs["stairs_profile_scaling"]) == "groups";
            fs["stairs_profile_mean"] >> out.profile_mean_;
            fs["stairs_profile_scale"] >> out.profile_scale_;
            for (const cv::Mat* m : {&out.profile_mean_, &out.profile_scale_})
                if (m->rows != 1 || m->cols != ps.size() || m->type() != CV_32F)
                    return Error{"fields 'stairs_profile_mean' / 'stairs_profile_scale' must be 1 x " +
                                     std::to_string(ps.size()) + " float matrices",
                                 path};
        }
        if (!fs["stairs_view_size"].empty()) {  // session 21
            AlignedViewSpec vs;
            std::vector<int> size, cell;
            fs["stairs_view_size"] >> size;
            fs["stairs_view_cell"] >> cell;
            if (size.size() != 2 || cell.size() != 2 || !fs["stairs_view_bins"].isInt())
                return Error{
                    "fields 'stairs_view_size' / 'stairs_view_cell' must be 2 integers and "
                    "'stairs_view_bins' an integer",
                    path};
            vs.width = size[0];
            vs.height = size[1];
            vs.cell_w = cell[0];
            vs.cell_h = cell[1];
            vs.bins = static_cast<int>(fs["stairs_view_bins"]);
            vs.signed_orientation = flag("stairs_view_signed", false);
            vs.align_columns = flag("stairs_view_columns", false);
            double scale = 1.0;
            if (!real("stairs_view_pad", vs.pad) || !real("stairs_view_scale", scale))
                return Error{"fields 'stairs_view_pad' / 'stairs_view_scale' must be numbers", path};
            cv::PCA vp;
            fs["stairs_view_mean"] >> vp.mean;
            fs["stairs_view_eigenvectors"] >> vp.eigenvectors;
            if (auto st = out.set_stairs_view(vs, vp, scale); !st)
                return Error{"bad aligned view: " + st.error().message, path};
        }
        out.whiten_ = flag("whiten", false);
        fs["mean"] >> out.pca_.mean;
        fs["eigenvalues"] >> out.pca_.eigenvalues;
        fs["eigenvectors"] >> out.pca_.eigenvectors;
    } catch (const cv::Exception& e) {
        return Error{"malformed PCA model: " + opencv_error_text(e), path};
    }
    if (std::string e = out.spec_.check(); !e.empty()) return Error{"bad vector fields: " + e, path};
    const int d = out.spec_.size();
    if (out.pca_.mean.empty() || out.pca_.mean.rows != 1 || out.pca_.mean.cols != d ||
        out.pca_.mean.type() != CV_32F)
        return Error{"field 'mean' missing or not a 1 x " + std::to_string(d) + " float matrix", path};
    if (out.pca_.eigenvectors.empty() || out.pca_.eigenvectors.cols != d ||
        out.pca_.eigenvectors.type() != CV_32F)
        return Error{
            "field 'eigenvectors' missing or not a components x " + std::to_string(d) + " float matrix",
            path};
    if (out.whiten_ && (out.pca_.eigenvalues.total() < static_cast<std::size_t>(out.components()) ||
                        out.pca_.eigenvalues.type() != CV_32F))
        return Error{"field 'eigenvalues' missing or too short for a whitened model", path};
    out.set_whiten(out.whiten_);
    return out;
}

}  // namespace ers::recognition
