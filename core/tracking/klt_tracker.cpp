#include "tracking/klt_tracker.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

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
    float l11[4] = {0, 0, 0, 0}, l12[4] = {0, 0, 0, 0}, l22[4] = {0, 0, 0, 0};
    float s11 = 0, s12 = 0, s22 = 0;
    for (int y = 0; y < win; ++y) {
        const short* row = base + static_cast<std::ptrdiff_t>(p.y - half + y) * step + 2 * (p.x - half);
        int x = 0;
        for (; x <= win - 8; x += 8)
            for (int h = 0; h < 8; h += 4)
                for (int k = 0; k < 4; ++k) {
                    const float fx = row[2 * (x + h + k)], fy = row[2 * (x + h + k) + 1];
                    l22[k] += fy * fy;
                    l12[k] += fx * fy;
                    l11[k] += fx * fx;
                }
        for (; x < win; ++x) {
            const int ix = row[2 * x], iy = row[2 * x + 1];
            s11 += static_cast<float>(ix * ix);
            s12 += static_cast<float>(ix * iy);
            s22 += static_cast<float>(iy * iy);
        }
    }
    s11 += (l11[0] + l11[2]) + (l11[1] + l11[3]);
    s12 += (l12[0] + l12[2]) + (l12[1] + l12[3]);
    s22 += (l22[0] + l22[2]) + (l22[1] + l22[3]);
    const float scale = 1.f / (1 << 20);
    const float a11 = s11 * scale, a12 = s12 * scale, a22 = s22 * scale;
    if (det) *det = a11 * a22 - a12 * a12;
    return (a22 + a11 - std::sqrt((a11 - a22) * (a11 - a22) + 4.f * a12 * a12)) /
           static_cast<float>(2 * win * win);
}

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
        cv::goodFeaturesToTrack(grey(r), local, left, params_.quality_level, params_.min_distance_px, mask,
                                params_.block_size);
        for (const auto& p : local) {
            corners.push_back(p + cv::Point2f(static_cast<float>(r.x), static_cast<float>(r.y)));
            ids.push_back(next_id_++);
            ++detected_last_;
        }
    }
    keep_trackable(corners, ids, first);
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
    bool whole = win % 2 == 1;  // an odd window centred on a whole pixel: LK's weights are (1, 0, 0, 0)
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
        std::vector<float> err;
        cv::calcOpticalFlowPyrLK(spare_pyramid_, spare_pyramid_, fresh, out, status, err, cv::Size(win, win),
                                 0, cv::TermCriteria(cv::TermCriteria::COUNT, 1, 0), 0, params_.lk_min_eigen);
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
        cv::goodFeaturesToTrack(grey, fresh, params_.features, params_.quality_level, params_.min_distance_px,
                                cv::noArray(), params_.block_size);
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
            cv::goodFeaturesToTrack(grey(r), local, params_.dense_region_features, params_.quality_level,
                                    params_.min_distance_px, mask, params_.block_size);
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
    cv::goodFeaturesToTrack(grey, fresh, wanted, params_.quality_level, params_.min_distance_px, mask,
                            params_.block_size);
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
        std::vector<float> err;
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
        cv::calcOpticalFlowPyrLK(prev_pyramid_, spare_pyramid_, prev_points_, next, status, err, win,
                                 params_.lk_levels, term(), flags, params_.lk_min_eigen);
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
        std::vector<float> err;
        cv::calcOpticalFlowPyrLK(spare_pyramid_, prev_pyramid_, check_from, check_back, st, err, win,
                                 std::min(params_.fb_levels, params_.lk_levels), term(),
                                 cv::OPTFLOW_USE_INITIAL_FLOW);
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
