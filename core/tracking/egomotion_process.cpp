// EgoMotionTracker::process() and its stages (egomotion_tracker.hpp); the background fits, the change map
// and the other free functions are in egomotion_tracker.cpp. A translation unit of its own: GCC's inlining
// budget is per unit, and with the stages beside the fits the fits lost inlining (callgrind, process()
// inclusive: +0.9 % instructions in one unit, -0.02 % in two; docs/tracking.md "Session 15").
#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <unordered_map>
#include <unordered_set>

#include "tracking/egomotion_tracker.hpp"
#include "tracking/paper_tracker.hpp"

namespace ers::tracking {

namespace {

int find_root(std::vector<int>& parent, int i) {
    while (parent[i] != i) {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    return i;
}

// Drops the objects `drop` picks, keeping det_to_obj (each detection's object index, which labels its flow
// vectors) pointing at the same objects.
template <class Drop>
void drop_objects(std::vector<TrackedObject>& objects, std::vector<int>& det_to_obj, const Drop& drop) {
    std::vector<int> remap(objects.size(), -1);
    std::vector<TrackedObject> kept;
    for (std::size_t k = 0; k < objects.size(); ++k) {
        if (drop(k)) continue;
        remap[k] = static_cast<int>(kept.size());
        kept.push_back(std::move(objects[k]));
    }
    objects = std::move(kept);
    for (int& d : det_to_obj) d = d >= 0 ? remap[d] : -1;
}
// Drops each object flagged in `still` while another object with at least as many features lies more than
// `apart_px` from its box (the still-small rules: a lone still object may be the only mover, so it stays).
void drop_still_beside_larger(std::vector<TrackedObject>& objects, std::vector<int>& det_to_obj,
                              const std::vector<uchar>& still, double apart_px) {
    const int apart = static_cast<int>(std::lround(apart_px));
    auto gap = [](const cv::Rect& a, const cv::Rect& b) {
        return std::max({a.x - (b.x + b.width), b.x - (a.x + a.width), a.y - (b.y + b.height),
                         b.y - (a.y + a.height), 0});
    };
    std::vector<uchar> drop(objects.size(), 0);
    for (std::size_t k = 0; k < objects.size(); ++k) {
        if (!still[k]) continue;
        for (std::size_t m = 0; m < objects.size() && !drop[k]; ++m)
            drop[k] = m != k && objects[m].features >= objects[k].features &&
                      gap(objects[m].bbox, objects[k].bbox) > apart;
    }
    drop_objects(objects, det_to_obj, [&](std::size_t k) { return drop[k] != 0; });
}
// The two parts of a split group, the one holding more of the object `key`'s members (key_of: corner ->
// object) first: it keeps the key, the other starts a track of its own (key < 0: as they are).
void members_first(const std::unordered_map<int, int>& key_of, int key, std::vector<int>& a,
                   std::vector<int>& b) {
    if (key < 0) return;
    auto members = [&](const std::vector<int>& part) {
        int v = 0;
        for (int i : part)
            if (auto it = key_of.find(i); it != key_of.end() && it->second == key) ++v;
        return v;
    };
    const int va = members(a), vb = members(b);
    if (vb > va) std::swap(a, b);
}
}  // namespace

// What process()'s stages hand on to each other for one frame. Per flow index (this frame's vectors): i in
// [0, n); members / merged hold flow indices per group.
struct EgoMotionTracker::Frame {
    explicit Frame(const cv::Mat& f) : frame(f) {}
    const cv::Mat& frame;  // the caller's frame (BGR or grey)
    cv::Mat grey;
    TrackResult result;
    std::vector<ObjectDetection> detections;
    std::vector<std::vector<int>> members;  // flow indices per detection
    std::vector<int> quiet;                 // carry_members: objects not reported while coasting
    std::vector<cv::Rect> group_boxes;      // this frame's groups' boxes
    std::unordered_map<int, std::vector<int>> carry_alive;  // object key -> its members alive now
    std::vector<int> carry_ids, carry_still;                // per flow index: corner id, frames still
    std::vector<cv::Point2f> carry_res;                     // ... and its residual vector
    std::vector<cv::Point2f> moving_now;                    // coast_min_moving: corners that move now
    std::vector<float> det_change;  // still_small_max_features: per detection, its corners' median change
    // track_flow
    std::vector<KltVector> vectors;
    int n = 0;
    std::vector<cv::Point2f> from, to;
    std::unordered_map<int, CornerHistory> history;  // the live corners' (history_ at the end)
    std::vector<CornerHistory*> hist;                // per flow index, into `history`
    // fit_frame_background: the change map's inputs (make_change)
    bool gyro_frame = false, median_centre = false;
    cv::Mat small;
    bool change_possible = false, change_gap2 = false;
    cv::Rect change_roi;  // the cells change_ covers
    cv::Mat blob_labels;  // change_split: the change mask's connected components (lazily)
    // compute_residuals
    std::vector<float> residual, plain, window;
    std::vector<cv::Point2f> residual_vec;
    std::vector<cv::Point2f> velocity;  // mean residual velocity over the window (px/frame)
    std::vector<float> straightness;    // |window sum| / its path length (group_straightness_frames)
    std::vector<uchar> steady;          // this frame's residual carries on the window's direction
    std::vector<uchar> edge_like;
    int wn = 0;
    double threshold = 0, window_threshold = 0;
    std::vector<double> thr_at, wthr_at;  // per corner (local_noise_radius_px, floor parallax)
    // select_movers, find_expanding
    std::vector<int> movers;
    std::vector<uchar> is_mover;
    std::vector<std::vector<int>> expanding;
    // split_groups, detect_groups
    std::vector<std::vector<int>> unsplit;
    bool split_any = false;
    std::vector<int> family;  // the unsplit group each group comes from
    std::vector<int> kept_family;
    std::unordered_set<int> confirmed_members;  // floor_group_tracked_share (lazily)
    std::vector<cv::Rect> small_boxes;          // small_persist_min_features: this frame's small groups
    // carry_groups and the splits after it
    std::vector<uchar> moving;
    std::unordered_map<int, std::vector<int>> alive;
    std::unordered_map<int, int> key_of;
    std::vector<std::vector<int>> merged;
    std::vector<int> merged_key;
    std::vector<uchar> in_group;
    std::vector<std::vector<int>> centre_part;  // change_centre: the corners its centre is of
    // associate and the late filters
    std::vector<int> det_to_obj, det_to_key;
    bool prior_frame = false;
};

void EgoMotionTracker::make_change(Frame& fs, cv::Rect roi_cells) {
    if (!fs.change_possible) return;
    fs.change_roi = roi_cells.area() > 0 ? roi_cells & cv::Rect(0, 0, fs.small.cols, fs.small.rows)
                                         : cv::Rect(0, 0, fs.small.cols, fs.small.rows);
    change_ =
        fs.change_gap2
            ? change_map(fs.small, prev2_small_, std::vector<BackgroundMotion>{background_, prev_bg_},
                         params_.change_cell_px, params_.change_radius, params_.change_min_std, roi_cells)
            : change_map(fs.small, prev_small_, background_, params_.change_cell_px, params_.change_radius,
                         params_.change_min_std, roi_cells);
}

bool EgoMotionTracker::on_change(const cv::Point2f& p) const {
    return change_at(change_, p, params_.change_cell_px, params_.change_dilate) > params_.change_min;
}

ObjectDetection EgoMotionTracker::detection_of(const Frame& fs, const std::vector<int>& g) const {
    std::vector<cv::Point2f> pts;
    for (int i : g) pts.push_back(fs.to[i]);
    TrackedObject o = object_from_points(pts, 0);
    std::vector<float> vx, vy;
    for (int i : g) {
        // The object's own motion (kalman_ego_compensation) or its image motion.
        const cv::Point2f v = params_.kalman_ego_compensation ? fs.to[i] - predict(background_, fs.from[i])
                                                              : fs.to[i] - fs.from[i];
        vx.push_back(v.x), vy.push_back(v.y);
    }
    std::nth_element(vx.begin(), vx.begin() + vx.size() / 2, vx.end());
    std::nth_element(vy.begin(), vy.begin() + vy.size() / 2, vy.end());
    if (params_.detection_medoid_centre) {
        o.centre = medoid(pts);
    } else if (fs.median_centre) {
        std::vector<float> xs, ys;
        for (const auto& p : pts) xs.push_back(p.x), ys.push_back(p.y);
        std::nth_element(xs.begin(), xs.begin() + xs.size() / 2, xs.end());
        std::nth_element(ys.begin(), ys.begin() + ys.size() / 2, ys.end());
        o.centre = {xs[xs.size() / 2], ys[ys.size() / 2]};
    }
    ObjectDetection d;
    d.centre = o.centre, d.bbox = o.bbox, d.features = o.features;
    d.velocity = cv::Point2f(vx[vx.size() / 2], vy[vy.size() / 2]);
    d.has_velocity = true;
    return d;
}

float EgoMotionTracker::shadow_share(const Frame& fs, const std::vector<cv::Point2f>& pts, int radius) const {
    const double g = params_.shadow_gain_tolerance;
    return params_.shadow_floor_warp
               ? achromatic_change(fs.frame, prev_frame_, background_, pts, radius, g)
               : achromatic_change(fs.frame, prev_frame_, background_.model, pts, radius, g);
}

bool EgoMotionTracker::not_shadow(const Frame& fs, std::vector<int>& g, int min_size) const {
    if (params_.shadow_max_achromatic >= 1.0) return true;
    std::vector<cv::Point2f> pts;
    for (int i : g) pts.push_back(fs.to[i]);
    if (fs.gyro_frame && params_.shadow_upright_aspect > 0 && !pts.empty()) {
        const cv::Rect b = cv::boundingRect(pts);
        std::vector<float> ys;
        for (const auto& q : pts) ys.push_back(q.y);
        std::nth_element(ys.begin(), ys.begin() + ys.size() / 2, ys.end());
        const bool far =
            !background_.floor ||
            floor_inverse_depth(background_, (ys[ys.size() / 2] - background_.cy) / background_.focal) <
                1.0 / params_.shadow_brightness_max_depth_m;
        if (far && b.height >= params_.shadow_upright_aspect * std::max(1, b.width)) return true;
    }
    if (shadow_share(fs, pts, 3) <= params_.shadow_max_achromatic) return true;
    const double brightness =
        fs.gyro_frame ? params_.gyro_shadow_max_brightness : params_.shadow_max_brightness;
    if (brightness > 0 && fs.frame.type() == CV_8UC3 && background_.floor) {
        // On the floor (the corners' median row below the horizon), a shadow only darkens:
        // a group brighter than the floor around it is an object (a white ball on grey).
        std::vector<float> ys;
        for (const auto& p : pts) ys.push_back(p.y);
        std::nth_element(ys.begin(), ys.begin() + ys.size() / 2, ys.end());
        const double b = (ys[ys.size() / 2] - background_.cy) / background_.focal;
        std::vector<float> rs;  // and moving clearly (a static box's parallax is slower)
        for (int i : g) rs.push_back(fs.plain[i]);
        std::nth_element(rs.begin(), rs.begin() + rs.size() / 2, rs.end());
        if (floor_inverse_depth(background_, b) > 1.0 / params_.shadow_brightness_max_depth_m &&
            rs[rs.size() / 2] > params_.shadow_brightness_min_px &&
            brighter_than_floor(fs.frame, pts, 3, brightness))
            return true;
    }
    // A moving shadow: the floor got darker (or lighter), its colour stayed. Or a person
    // grouped with their shadow: the corners whose own window changed colour are theirs.
    if (params_.shadow_rescue_max_achromatic < 0) return false;
    std::vector<int> rescued;
    for (int i : g) {
        const float a = shadow_share(fs, {fs.to[i]}, 3);
        if (a >= 0 && a <= params_.shadow_rescue_max_achromatic) rescued.push_back(i);
    }
    if (static_cast<int>(rescued.size()) < min_size) return false;
    g = std::move(rescued);
    return true;
}

bool EgoMotionTracker::small_persists(Frame& fs, const std::vector<int>& g) {
    if (params_.small_persist_min_features <= 0 || !fs.gyro_frame ||
        static_cast<int>(g.size()) < params_.small_persist_min_features)
        return false;
    std::vector<cv::Point2f> pts;
    for (int i : g) pts.push_back(fs.to[i]);
    const cv::Rect b = cv::boundingRect(pts);
    if (params_.small_persist_min_depth_m > 0 && background_.floor) {
        std::vector<float> ys;
        for (const auto& p : pts) ys.push_back(p.y);
        std::nth_element(ys.begin(), ys.begin() + ys.size() / 2, ys.end());
        if (floor_inverse_depth(background_, (ys[ys.size() / 2] - background_.cy) / background_.focal) >
            1.0 / params_.small_persist_min_depth_m)
            return false;  // on the near floor: a shadow, the floor's parallax
    }
    fs.small_boxes.push_back(b);
    for (const auto& last : small_boxes_)
        if ((last & b).area() > 0) return true;
    return false;
}

void EgoMotionTracker::keep_groups(Frame& fs, std::vector<std::vector<int>>& groups,
                                   std::vector<ObjectDetection>& out, std::vector<std::vector<int>>& kept,
                                   const std::vector<int>* fam) {
    for (std::size_t gk = 0; gk < groups.size(); ++gk) {
        auto& g = groups[gk];
        for (int i : g) diag_[i].fate = 1;  // grouped, dropped for its size
        if (static_cast<int>(g.size()) < params_.min_object_features && !small_persists(fs, g)) continue;
        if (fs.gyro_frame && params_.floor_group_min_features > 0 && background_.floor &&
            static_cast<int>(g.size()) < params_.floor_group_min_features) {
            std::vector<float> ys;
            for (int i : g) ys.push_back(fs.to[i].y);
            std::nth_element(ys.begin(), ys.begin() + ys.size() / 2, ys.end());
            int tracked = 0;
            if (params_.floor_group_tracked_share > 0) {
                if (fs.confirmed_members.empty())
                    for (const auto& [key, confirmed] : objects_.keys())
                        if (auto it = carried_.find(key); confirmed && it != carried_.end())
                            fs.confirmed_members.insert(it->second.begin(), it->second.end());
                for (int i : g) tracked += fs.confirmed_members.count(fs.vectors[i].track_id) > 0;
            }
            const bool tracked_on = params_.floor_group_tracked_share > 0 &&
                                    tracked >= params_.floor_group_tracked_share * g.size();
            if (!tracked_on &&
                floor_inverse_depth(background_, (ys[ys.size() / 2] - background_.cy) / background_.focal) >
                    1.0 / params_.floor_group_max_depth_m)
                continue;  // a small group on the near floor
        }
        for (int i : g) diag_[i].fate = 2;  // ... dropped as a shadow
        if (!not_shadow(fs, g, params_.min_object_features)) continue;
        if (params_.change_min_share > 0 && !change_.empty()) {
            // On no change: floor corners moved by the fitted translation's error, a static
            // box's parallax, a wall (the image there is the previous one, warped).
            int on = 0;
            for (int i : g) on += on_change(fs.to[i]);
            if (on < params_.change_min_share * static_cast<double>(g.size())) continue;
        }
        for (int i : g) diag_[i].fate = 3;  // a detection
        if (params_.group_min_straightness > 0) {
            // Moved consistently: LK's slips and jitter on still structure go back and forth.
            std::vector<float> st;
            for (int i : g)
                if (fs.straightness[i] >= 0) st.push_back(fs.straightness[i]);
            if (static_cast<int>(st.size()) >= params_.min_object_features) {
                std::nth_element(st.begin(), st.begin() + st.size() / 2, st.end());
                if (st[st.size() / 2] < params_.group_min_straightness) continue;
            }
        }
        std::vector<cv::Point2f> pts;
        for (int i : g) pts.push_back(fs.to[i]);
        TrackedObject o = object_from_points(pts, 0);
        if (params_.group_min_mover_share > 0) {
            // Scattered single movers among many still corners (LK slips on a repetitive texture)
            // are not an object: the group must hold that share of the corners in its box.
            int inside = 0;
            for (int i = 0; i < fs.n; ++i)
                inside += o.bbox.contains(cv::Point(cvRound(fs.to[i].x), cvRound(fs.to[i].y)));
            if (static_cast<double>(g.size()) < params_.group_min_mover_share * inside) continue;
        }
        out.push_back(detection_of(fs, g));
        kept.push_back(std::move(g));
        if (fam) fs.kept_family.push_back((*fam)[gk]);
    }
}

void EgoMotionTracker::track_flow(Frame& fs) {
    // The boxes of the last frame's movers (tentative ones too), grown by the dense-region margin:
    // denser corners there for the top-up after this frame's flow, and the partial top-ups cover them.
    auto grown_mover_boxes = [&] {
        std::vector<cv::Rect> regions;
        const int m = static_cast<int>(params_.dense_region_margin_px);
        for (const auto& b : last_boxes_)
            regions.emplace_back(b.x - m, b.y - m, b.width + 2 * m, b.height + 2 * m);
        return regions;
    };
    if (params_.dense_region_features > 0) klt_.set_dense_regions(grown_mover_boxes());
    if (params_.top_up_cell_px > 0) klt_.set_top_up_regions(grown_mover_boxes());
    if ((params_.fb_skip_px > 0 || (params_.predict_flow && params_.predict_fresh_from_background)) &&
        background_.valid) {
        // The head moves smoothly: the last model predicts where the background's corners land.
        const BackgroundMotion last = background_;
        klt_.set_expected([last](const cv::Point2f& p) { return predict(last, p); });
    }
    if (params_.fb_residual_px > 0 && params_.reuse_features) {
        // The forward-backward check only where it matters: for the tracks that this frame's
        // background model (fitted to the unchecked tracks, as below) does not explain. A track that
        // lands where the background puts it is background whether LK lost it or not; the check
        // exists to keep LK's slips from reading as movers.
        fs.vectors = klt_.track_forward(fs.grey, true);
        const BackgroundMotion pre = fit_motion(fs.vectors, fs.grey.size(), fs.result.frame);
        std::vector<uchar> check(fs.vectors.size(), 1);
        if (pre.valid) {
            const float c2 = static_cast<float>(params_.fb_residual_px * params_.fb_residual_px);
            for (std::size_t k = 0; k < fs.vectors.size(); ++k) {
                const cv::Point2f d = fs.vectors[k].to - predict(pre, fs.vectors[k].from);
                check[k] = d.dot(d) > c2;
            }
        }
        const std::vector<uchar> ok = klt_.finish(check);
        std::size_t k = 0;
        for (std::size_t i = 0; i < fs.vectors.size(); ++i)
            if (ok[i]) fs.vectors[k++] = fs.vectors[i];
        fs.vectors.resize(k);
    } else {
        fs.vectors = klt_.track(fs.grey, params_.reuse_features);
    }
    fs.n = static_cast<int>(fs.vectors.size());
    fs.result.flow.reserve(fs.n);
    fs.from.resize(fs.n), fs.to.resize(fs.n);
    for (int i = 0; i < fs.n; ++i) {
        fs.from[i] = fs.vectors[i].from;
        fs.to[i] = fs.vectors[i].to;
        fs.result.flow.push_back({fs.from[i], fs.to[i], -1, false});
    }
    // The background is fitted without the corners that were movers in the previous frame (a corner's
    // id lives as long as it is tracked), so a mover that grows to cover much of the view (a near cart,
    // a person walking up) does not become the "background" once it has more corners than the floor.
    // Each live corner's history (background frames, last residuals); corners lost are forgotten.
    fs.history.reserve(fs.n);
    fs.hist.resize(fs.n);
    for (int i = 0; i < fs.n; ++i) {
        auto it = history_.find(fs.vectors[i].track_id);
        CornerHistory& h = fs.history[fs.vectors[i].track_id];
        if (it != history_.end()) h = it->second;
        fs.hist[i] = &h;
    }
}

void EgoMotionTracker::fit_frame_background(Frame& fs) {
    background_ = oracle_ ? oracle_(fs.grey.size()) : fit_motion(fs.vectors, fs.grey.size(), fs.result.frame);
    if (params_.background_max_yaw_px > 0 && params_.background_yaw_mean_frames > 0 &&
        background_.rotation_valid) {
        // The bound's centre follows the fitted yaw slowly (a turn), not the sway.
        const double yaw = -background_.focal * background_.rotation[1];
        const double a = 1.0 / params_.background_yaw_mean_frames;
        yaw_mean_px_ += a * (std::clamp(yaw, yaw_mean_px_ - params_.background_max_yaw_px,
                                        yaw_mean_px_ + params_.background_max_yaw_px) -
                             yaw_mean_px_);
    }
    fs.gyro_frame = has_rotation_prior_ && (params_.gyro_weight > 0 || params_.gyro_pitch_weight > 0);
    fs.median_centre = params_.detection_median_centre || (fs.gyro_frame && params_.gyro_median_centre);
    // The motion-compensated change map (change_cell_px, frames with the prior): over the whole view
    // for change_min_share and change_full_frame, else only where a group needs it (make_change).
    change_.release();
    fs.change_gap2 = params_.change_gap >= 2;

    if (params_.change_cell_px > 0 && fs.gyro_frame) {
        // Only frames with the prior pay: the previous frame is downsampled here when it had none.
        fs.small = change_input(fs.grey, params_.change_cell_px);
        if (prev_small_.empty() && !prev_grey_.empty())
            prev_small_ = change_input(prev_grey_, params_.change_cell_px);
        fs.change_possible = fs.gyro_frame && background_.valid &&
                             (fs.change_gap2 ? prev_bg_.valid && prev2_small_.size() == fs.small.size()
                                             : prev_small_.size() == fs.small.size());
    }
}

void EgoMotionTracker::compute_residuals(Frame& fs) {
    // Movers: tracks that the background's motion does not explain, by more than the larger of
    // residual_min_px and residual_noise_factor times the median residual (the frame's own noise),
    // for mover_streak frames in a row (a corner's id lives as long as it is tracked).
    fs.residual.resize(fs.n), fs.plain.resize(fs.n), fs.window.assign(fs.n, -1.0f);
    fs.residual_vec.resize(fs.n);
    fs.velocity.resize(fs.n);             // mean residual velocity over the window (px/frame)
    fs.straightness.assign(fs.n, -1.0f);  // |window sum| / its path length (group_straightness_frames)
    fs.steady.assign(fs.n, 0);            // this frame's residual carries on the window's direction
    fs.edge_like.assign(fs.n, 0);
    fs.wn = params_.residual_window;
    for (int i = 0; i < fs.n; ++i) {
        const cv::Point2f r = fs.to[i] - predict(background_, fs.from[i]);
        fs.residual_vec[i] = r;
        fs.velocity[i] = r;
        fs.plain[i] = static_cast<float>(cv::norm(r));
        cv::Vec3d g;
        if (params_.residual_structure_radius > 0) {
            double isotropy = 1.0;
            g = structure_tensor(fs.grey, fs.to[i], params_.residual_structure_radius);
            fs.residual[i] = visible_residual(g, r, &isotropy);
            fs.edge_like[i] = isotropy < params_.mover_min_isotropy;
        } else {
            fs.residual[i] = fs.plain[i];
        }
        if (fs.wn > 0) {
            // The residual vectors of the last wn frames, summed: a slow mover's add up.
            CornerHistory& h = *fs.hist[i];
            h.residuals[h.head] = r;
            h.head = (h.head + 1) % fs.wn;
            h.count = std::min(h.count + 1, fs.wn);
            if (h.count >= 2) {
                cv::Point2f sum(0, 0);
                for (int k = 0; k < h.count; ++k) sum += h.residuals[k];
                if (h.count >= std::max(2, params_.group_straightness_frames)) {
                    double path = 0;
                    for (int k = 0; k < h.count; ++k) path += cv::norm(h.residuals[k]);
                    fs.straightness[i] = path > 0 ? static_cast<float>(cv::norm(sum) / path) : 0.0f;
                }
                const int vk = params_.group_coherence_frames > 0
                                   ? std::min(h.count, params_.group_coherence_frames)
                                   : h.count;
                if (vk == h.count) {
                    fs.velocity[i] = sum / static_cast<float>(h.count);
                } else {
                    cv::Point2f recent(0, 0);  // the latest vk residuals (head is the next slot)
                    for (int k = 1; k <= vk; ++k) recent += h.residuals[(h.head - k + fs.wn) % fs.wn];
                    fs.velocity[i] = recent / static_cast<float>(vk);
                }
                fs.window[i] = params_.residual_structure_radius > 0 ? visible_residual(g, sum)
                                                                     : static_cast<float>(cv::norm(sum));
                // A corner that moved and stopped (stuck on an occluder's edge, say) keeps a large
                // sum for a while: it counts only while it still moves at half its mean rate.
                const double len = cv::norm(sum);
                fs.steady[i] = len > 0 && r.dot(sum) / len >= 0.5 * len / h.count;
            }
        }
    }
    std::vector<float> sorted = fs.residual;
    std::nth_element(sorted.begin(), sorted.begin() + fs.n / 2, sorted.end());
    fs.threshold =
        std::max(params_.residual_min_px, params_.residual_noise_factor * (fs.n ? sorted[fs.n / 2] : 0.0f));
    // residual_max_px: where every corner moves (all on movers and their shadows), the median is
    // the movers' own motion; with a background from the gyro the relative threshold is capped.
    const double residual_max = fs.gyro_frame ? params_.gyro_residual_max_px : params_.residual_max_px;
    const double window_max =
        fs.gyro_frame ? params_.gyro_residual_window_max_px : params_.residual_window_max_px;
    if (residual_max > 0)
        fs.threshold = std::max(params_.residual_min_px, std::min(fs.threshold, residual_max));
    fs.window_threshold = std::numeric_limits<double>::infinity();
    if (fs.wn > 0) {
        std::vector<float> w;
        for (float v : fs.window)
            if (v >= 0) w.push_back(v);
        if (!w.empty()) {
            std::nth_element(w.begin(), w.begin() + w.size() / 2, w.end());
            fs.window_threshold =
                std::max(params_.residual_window_min_px, params_.residual_noise_factor * w[w.size() / 2]);
            if (window_max > 0)
                fs.window_threshold =
                    std::max(params_.residual_window_min_px, std::min(fs.window_threshold, window_max));
        }
    }
    // Local noise (local_noise_radius_px): the frame's median is the movers' own motion when
    // several people fill the view, and then hides a slower or farther mover. Away from the clear
    // movers (farther than the radius from every one), the thresholds come from the corners there.
    fs.thr_at.assign(fs.n, fs.threshold), fs.wthr_at.assign(fs.n, fs.window_threshold);
    if (params_.local_noise_radius_px > 0) {
        std::vector<int> strong;
        for (int i = 0; i < fs.n; ++i)
            if (!fs.edge_like[i] &&
                (fs.residual[i] > fs.threshold || (fs.window[i] > fs.window_threshold && fs.steady[i])))
                strong.push_back(i);
        if (!strong.empty()) {
            const float r2 =
                static_cast<float>(params_.local_noise_radius_px * params_.local_noise_radius_px);
            std::vector<uchar> far(fs.n, 1);
            std::vector<float> fr, fw;
            for (int i = 0; i < fs.n; ++i) {
                for (int j : strong) {
                    const cv::Point2f d = fs.to[i] - fs.to[j];
                    if (d.dot(d) <= r2) {
                        far[i] = 0;
                        break;
                    }
                }
                if (!far[i]) continue;
                fr.push_back(fs.residual[i]);
                if (fs.window[i] >= 0) fw.push_back(fs.window[i]);
            }
            if (static_cast<int>(fr.size()) >= params_.local_noise_min_corners) {
                std::nth_element(fr.begin(), fr.begin() + fr.size() / 2, fr.end());
                const double t =
                    std::max(params_.residual_min_px, params_.residual_noise_factor * fr[fr.size() / 2]);
                double wt = fs.window_threshold;
                if (!fw.empty()) {
                    std::nth_element(fw.begin(), fw.begin() + fw.size() / 2, fw.end());
                    wt = std::max(params_.residual_window_min_px,
                                  params_.residual_noise_factor * fw[fw.size() / 2]);
                }
                for (int i = 0; i < fs.n; ++i)
                    if (far[i])
                        fs.thr_at[i] = std::min(fs.threshold, t),
                        fs.wthr_at[i] = std::min(fs.window_threshold, wt);
            }
        }
    }
    const double parallax_m = fs.gyro_frame ? params_.gyro_residual_parallax_m : params_.residual_parallax_m;
    if (parallax_m > 0 && background_.floor) {
        // The floor's parallax grows towards the camera, and with it the image error of the fitted
        // translation: a floor corner's thresholds are at least the image motion that a
        // translation error of parallax_m metres per frame gives there.
        for (int i = 0; i < fs.n; ++i) {
            const double b = (fs.from[i].y - background_.cy) / background_.focal;
            const double t = parallax_m * background_.focal * floor_inverse_depth(background_, b);
            fs.thr_at[i] = std::max(fs.thr_at[i], t);
            const int c = std::max(1, fs.hist[i]->count);
            if (std::isfinite(fs.wthr_at[i])) fs.wthr_at[i] = std::max(fs.wthr_at[i], t * c);
        }
    }
}

void EgoMotionTracker::select_movers(Frame& fs) {
    std::unordered_map<int, int> streaks;
    fs.is_mover.assign(fs.n, 0);
    for (int i = 0; i < fs.n; ++i) {
        const bool now = fs.residual[i] > fs.thr_at[i], slow = fs.window[i] > fs.wthr_at[i] && fs.steady[i];
        if (!(now || slow) || fs.edge_like[i]) continue;
        if (params_.mover_min_straightness > 0 && fs.straightness[i] >= 0 &&
            fs.straightness[i] < params_.mover_min_straightness)
            continue;  // went back and forth over the window
        auto it = streak_.find(fs.vectors[i].track_id);
        const int streak = (it == streak_.end() ? 0 : it->second) + 1;
        streaks[fs.vectors[i].track_id] = streak;
        // A corner over the local thresholds only must have been over them for longer.
        const bool local_only =
            !(fs.residual[i] > fs.threshold || (fs.window[i] > fs.window_threshold && fs.steady[i]));
        const int need =
            local_only ? std::max(params_.mover_streak, params_.local_noise_streak) : params_.mover_streak;
        if (streak >= need || !params_.reuse_features) fs.movers.push_back(i), fs.is_mover[i] = 1;
    }
    streak_ = std::move(streaks);
    if (fs.gyro_frame && params_.coast_min_moving > 0) {
        const double f = params_.coast_moving_factor;
        for (int i = 0; i < fs.n; ++i)
            if (!fs.edge_like[i] &&
                (fs.residual[i] > f * fs.thr_at[i] || (fs.window[i] > f * fs.wthr_at[i] && fs.steady[i])))
                fs.moving_now.push_back(fs.to[i]);
    }
}

void EgoMotionTracker::find_expanding(Frame& fs) {
    // Approaching objects (expansion_radius_px, frames with the prior): groups of non-movers whose
    // recent mean residuals expand about a point inside them.
    if (fs.gyro_frame && params_.expansion_radius_px > 0 && fs.wn > 0) {
        const int ek = std::clamp(params_.expansion_frames, 1, fs.wn);
        std::vector<int> cand;
        std::vector<cv::Point2f> mean_r;
        for (int i = 0; i < fs.n; ++i) {
            const CornerHistory& h = *fs.hist[i];
            if (fs.is_mover[i] || fs.edge_like[i] || h.count < ek) continue;
            if (params_.expansion_min_depth_m > 0 && background_.floor &&
                floor_inverse_depth(background_, (fs.to[i].y - background_.cy) / background_.focal) >
                    1.0 / params_.expansion_min_depth_m)
                continue;
            cv::Point2f sum(0, 0);
            for (int k = 1; k <= ek; ++k) sum += h.residuals[(h.head - k + fs.wn) % fs.wn];
            cand.push_back(i), mean_r.push_back(sum / static_cast<float>(ek));
        }
        struct Fit {
            double s = 0, spread = 0, fit = 0, centre = 0;  // centre: |c - mean| / spread
            cv::Point2d c{0, 0};
        };
        // r_j = s p_j + t by least squares over the given candidates (c = -t / s).
        auto divergence = [&](const std::vector<int>& idx) {
            Fit f;
            cv::Point2d pm(0, 0), rm(0, 0);
            for (int j : idx) pm += cv::Point2d(fs.to[cand[j]]), rm += cv::Point2d(mean_r[j]);
            pm /= static_cast<double>(idx.size()), rm /= static_cast<double>(idx.size());
            double spp = 0, spr = 0, srr = 0;
            for (int j : idx) {
                const cv::Point2d dp = cv::Point2d(fs.to[cand[j]]) - pm, dr = cv::Point2d(mean_r[j]) - rm;
                spp += dp.dot(dp), spr += dp.dot(dr), srr += dr.dot(dr);
            }
            if (spp <= 0) return f;
            f.s = spr / spp;
            f.spread = std::sqrt(spp / idx.size());
            f.fit = srr > 0 ? (spr * spr / spp) / srr : 0;  // explained share of the variance
            f.centre = std::abs(f.s) > 1e-9 ? cv::norm(rm) / std::abs(f.s) / f.spread : 1e9;
            if (std::abs(f.s) > 1e-9) f.c = pm - rm / f.s;
            return f;
        };
        const int nc = static_cast<int>(cand.size());
        const float er2 = static_cast<float>(params_.expansion_radius_px * params_.expansion_radius_px);
        std::vector<std::vector<int>> hood(nc);
        std::vector<Fit> fits(nc);
        std::vector<double> scales;
        for (int a = 0; a < nc; ++a) {
            for (int b = 0; b < nc; ++b) {
                const cv::Point2f d = fs.to[cand[a]] - fs.to[cand[b]];
                if (d.dot(d) <= er2) hood[a].push_back(b);
            }
            if (static_cast<int>(hood[a].size()) < params_.expansion_min_corners) continue;
            fits[a] = divergence(hood[a]);
            scales.push_back(fits[a].s);
        }
        if (!scales.empty()) {
            std::nth_element(scales.begin(), scales.begin() + scales.size() / 2, scales.end());
            const double base = std::max(0.0, scales[scales.size() / 2]);
            auto passes = [&](const Fit& f) {
                return f.s > base + params_.expansion_min_scale &&
                       (params_.expansion_max_scale <= 0 || f.s <= params_.expansion_max_scale) &&
                       f.s * f.spread > params_.expansion_min_px && f.fit >= params_.expansion_min_fit &&
                       f.centre <= params_.expansion_centre;
            };
            std::vector<int> root(nc);
            std::iota(root.begin(), root.end(), 0);
            std::vector<uchar> in(nc, 0);
            std::vector<uchar> ok(nc, 0);
            for (int a = 0; a < nc; ++a)
                ok[a] = static_cast<int>(hood[a].size()) >= params_.expansion_min_corners && passes(fits[a]);
            for (int a = 0; a < nc; ++a) {
                if (!ok[a]) continue;
                in[a] = 1;
                for (int b : hood[a])
                    if (!params_.expansion_seeds_only || ok[b])
                        in[b] = 1, root[find_root(root, b)] = find_root(root, a);
            }
            std::unordered_map<int, std::vector<int>> groups;
            for (int a = 0; a < nc; ++a)
                if (in[a]) groups[find_root(root, a)].push_back(a);
            for (auto& [r, g] : groups) {
                if (static_cast<int>(g.size()) <
                    std::max(params_.expansion_min_corners, params_.min_object_features))
                    continue;
                Fit gf = divergence(g);
                if (!passes(gf)) continue;
                if (params_.expansion_inlier_px > 0) {
                    // Only the corners the fit explains (not the still background the
                    // neighbourhoods took in around the object), refitted.
                    std::vector<int> inl;
                    for (int a : g) {
                        const cv::Point2d pred = gf.s * (cv::Point2d(fs.to[cand[a]]) - gf.c);
                        if (cv::norm(cv::Point2d(mean_r[a]) - pred) <=
                            params_.expansion_inlier_px + 0.5 * cv::norm(pred))
                            inl.push_back(a);
                    }
                    if (static_cast<int>(inl.size()) <
                        std::max(params_.expansion_min_corners, params_.min_object_features))
                        continue;
                    g = std::move(inl);
                    gf = divergence(g);
                    if (!passes(gf)) continue;
                }
                std::vector<int> flow;
                for (int a : g) flow.push_back(cand[a]);
                std::sort(flow.begin(), flow.end());
                fs.expanding.push_back(std::move(flow));
            }
            std::sort(fs.expanding.begin(), fs.expanding.end());
        }
    }
}

void EgoMotionTracker::record_corners(Frame& fs) {
    diag_.assign(fs.n, {});
    for (int i = 0; i < fs.n; ++i) {
        diag_[i] = {fs.residual[i], fs.window[i], fs.is_mover[i] != 0};
        if (!change_.empty())
            diag_[i].change = change_at(change_, fs.to[i], params_.change_cell_px, params_.change_dilate);
    }
    diag_threshold_ = fs.threshold, diag_window_threshold_ = fs.window_threshold;
    for (int i = 0; i < fs.n; ++i) {
        if (fs.is_mover[i])
            fs.hist[i]->background_frames = 0;
        else if (fs.plain[i] <= params_.ransac_threshold_px)
            ++fs.hist[i]->background_frames;
    }
    for (int i : fs.movers) last_mover_[fs.vectors[i].track_id] = fs.result.frame;
    for (auto it = last_mover_.begin(); it != last_mover_.end();)
        it = fs.result.frame - it->second > params_.mover_memory_frames ? last_mover_.erase(it)
                                                                        : std::next(it);
}

void EgoMotionTracker::group_movers(Frame& fs) {
    // Single-linkage grouping of the movers' current positions.
    const int m = static_cast<int>(fs.movers.size());
    std::vector<int> parent(m);
    std::iota(parent.begin(), parent.end(), 0);
    const float radius2 = static_cast<float>(params_.group_radius_px * params_.group_radius_px);
    const double coherence = has_rotation_prior_ && params_.gyro_group_coherence_px > 0 &&
                                     (params_.gyro_weight > 0 || params_.gyro_pitch_weight > 0)
                                 ? params_.gyro_group_coherence_px
                                 : params_.group_coherence_px;
    for (int a = 0; a < m; ++a)
        for (int b = a + 1; b < m; ++b) {
            const cv::Point2f d = fs.to[fs.movers[a]] - fs.to[fs.movers[b]];
            if (d.dot(d) > radius2) continue;
            if (coherence > 0) {
                // Near is not enough: their motions over the last frames must agree.
                const cv::Point2f va = fs.velocity[fs.movers[a]], vb = fs.velocity[fs.movers[b]];
                const double limit =
                    std::max(coherence, params_.group_coherence_share * std::max(cv::norm(va), cv::norm(vb)));
                if (cv::norm(va - vb) > limit) continue;
            }
            parent[find_root(parent, a)] = find_root(parent, b);
        }
    std::vector<int> group_of(m, -1);
    for (int a = 0; a < m; ++a) {
        const int root = find_root(parent, a);
        if (group_of[root] < 0) {
            group_of[root] = static_cast<int>(fs.members.size());
            fs.members.emplace_back();
        }
        fs.members[group_of[root]].push_back(fs.movers[a]);
    }
}

void EgoMotionTracker::split_groups(Frame& fs) {
    // The groups before any split: their kept boxes stay the top-up regions
    // (group_split_same_top_up), so a split changes the objects, not the corners.
    if (params_.group_split_min_px > 0 && params_.group_split_same_top_up) fs.unsplit = fs.members;
    fs.family.resize(fs.members.size());  // the unsplit group each group comes from
    std::iota(fs.family.begin(), fs.family.end(), 0);
    if (params_.group_split_min_px > 0) {
        // group_split_history: on each corner's mean residual velocity over the window instead.
        const std::vector<cv::Point2f>& split_vec =
            params_.group_split_history ? fs.velocity : fs.residual_vec;
        // A group whose corners move two clearly different ways (two people crossing, a ball in
        // front of a person) is split in two by 2-means on their residual vectors, when both
        // parts are substantial and their mean motions differ by more than the larger of
        // group_split_min_px and half the larger one; repeated on the parts.
        const int min_part = params_.min_object_features;
        for (std::size_t gi = 0; gi < fs.members.size() && fs.members.size() < 64; ++gi) {
            std::vector<int>& g = fs.members[gi];
            if (static_cast<int>(g.size()) < 2 * min_part) continue;
            // Seeds: the two residuals farthest apart (from the first, the farthest; from it, the
            // farthest).
            auto farthest = [&](const cv::Point2f& c) {
                int best = g[0];
                double d = -1;
                for (int i : g)
                    if (cv::norm(split_vec[i] - c) > d) d = cv::norm(split_vec[i] - c), best = i;
                return best;
            };
            cv::Point2f c0 = split_vec[farthest(split_vec[g[0]])];
            cv::Point2f c1 = split_vec[farthest(c0)];
            std::vector<uchar> side(g.size(), 0);
            for (int it = 0; it < 8; ++it) {
                cv::Point2f s0(0, 0), s1(0, 0);
                int n0 = 0, n1 = 0;
                for (std::size_t k = 0; k < g.size(); ++k) {
                    const cv::Point2f r = split_vec[g[k]];
                    side[k] = cv::norm(r - c1) < cv::norm(r - c0);
                    if (side[k])
                        s1 += r, ++n1;
                    else
                        s0 += r, ++n0;
                }
                if (!n0 || !n1) break;
                c0 = s0 / n0, c1 = s1 / n1;
            }
            const int n1 = static_cast<int>(std::count(side.begin(), side.end(), 1));
            const int n0 = static_cast<int>(g.size()) - n1;
            const int need = std::max(min_part, static_cast<int>(params_.group_split_min_share * g.size()));
            const double sep = cv::norm(c0 - c1);
            if (n0 < need || n1 < need ||
                sep <= std::max(params_.group_split_min_px,
                                params_.group_split_relative * std::max(cv::norm(c0), cv::norm(c1))))
                continue;
            if (params_.group_split_min_angle_deg > 0) {
                // Only parts moving different ways (two people crossing, a ball rolling past a
                // cart), not a person's legs and body moving one way at different speeds.
                const double l0 = cv::norm(c0), l1 = cv::norm(c1);
                if (l0 < 1e-6 || l1 < 1e-6 ||
                    c0.dot(c1) / (l0 * l1) > std::cos(params_.group_split_min_angle_deg * CV_PI / 180.0))
                    continue;
            }
            std::vector<int> a, b;
            for (std::size_t k = 0; k < g.size(); ++k) (side[k] ? b : a).push_back(g[k]);
            fs.split_any = true;
            const double r0 = cv::norm(c0), r1 = cv::norm(c1);
            if (params_.group_split_drop_slow > 0 &&
                std::min(r0, r1) < params_.group_split_drop_slow * std::max(r0, r1)) {
                // The slow part is the floor / static corners the mover's group took in.
                g = r0 < r1 ? std::move(b) : std::move(a);
            } else {
                g = std::move(a);
                fs.members.push_back(std::move(b));
                fs.family.push_back(fs.family[gi]);
            }
            --gi;  // the part left here may split again
        }
    }
}

void EgoMotionTracker::detect_groups(Frame& fs) {
    std::vector<std::vector<int>> kept;
    if (fs.split_any && !fs.unsplit.empty()) {
        std::vector<ObjectDetection> before;
        std::vector<std::vector<int>> unused;
        keep_groups(fs, fs.unsplit, before, unused, nullptr);
        for (const auto& d : before) fs.group_boxes.push_back(d.bbox);
    }
    keep_groups(fs, fs.members, fs.detections, kept, &fs.family);
    fs.members = std::move(kept);
    const std::size_t n_detected = fs.detections.size();
    for (auto& g : fs.expanding) {
        ObjectDetection d = detection_of(fs, g);
        bool overlaps = false;
        for (std::size_t k = 0; k < n_detected && params_.expansion_skip_detected; ++k)
            overlaps |= (d.bbox & fs.detections[k].bbox).area() > 0;
        if (overlaps) continue;
        for (int i : g) diag_[i].mover = true, diag_[i].fate = 3;
        fs.detections.push_back(d);
        fs.members.push_back(std::move(g));
        fs.kept_family.push_back(-static_cast<int>(fs.members.size()));  // a family of its own
    }
    if (!(fs.split_any && !fs.unsplit.empty()))
        for (const auto& d : fs.detections) fs.group_boxes.push_back(d.bbox);
}

void EgoMotionTracker::carry_groups(Frame& fs) {
    // Objects carried by their corners (session 7). A member moves when its residual (or its
    // window sum, steadily) exceeds carry_moving_factor x this frame's mover thresholds.
    const double f = params_.carry_moving_factor;
    fs.moving.assign(fs.n, 0);
    for (int i = 0; i < fs.n; ++i) {
        const double now = params_.carry_moving_rule == 1 ? fs.threshold : f * fs.threshold;
        const double wf = params_.carry_window_factor > 0 ? params_.carry_window_factor : f;
        fs.moving[i] = fs.residual[i] > now || (fs.window[i] > wf * fs.window_threshold && fs.steady[i]);
        fs.hist[i]->still = fs.moving[i] ? 0 : fs.hist[i]->still + 1;
    }
    std::unordered_map<int, int> index_of;
    index_of.reserve(fs.n);
    for (int i = 0; i < fs.n; ++i) index_of[fs.vectors[i].track_id] = i;
    // Each object's members alive in this frame (flow indices), and corner -> object.
    for (const auto& [key, ids] : carried_) {
        auto& a = fs.alive[key];
        for (int id : ids) {
            auto it = index_of.find(id);
            if (it == index_of.end()) continue;
            a.push_back(it->second);
            fs.key_of.emplace(it->second, key);
        }
    }
    // A group holding carry_overlap of its corners from one object's members is that object's;
    // the groups of one object are merged (a person's legs and body).
    std::vector<int> group_key(fs.members.size(), -1), group_votes(fs.members.size(), 0);
    for (std::size_t gi = 0; gi < fs.members.size(); ++gi) {
        std::unordered_map<int, int> votes;
        for (int i : fs.members[gi])
            if (auto it = fs.key_of.find(i); it != fs.key_of.end()) ++votes[it->second];
        int best = -1, best_votes = 0;
        for (const auto& [key, v] : votes)
            if (v > best_votes || (v == best_votes && key < best)) best = key, best_votes = v;
        if (best_votes >= std::max(2.0, params_.carry_overlap * fs.members[gi].size()))
            group_key[gi] = best, group_votes[gi] = best_votes;
    }
    // The group with the most votes holds the key; the others of that key join it when their
    // boxes are within carry_merge_gap_px of its box, else they are groups of their own.
    auto box_of = [&](const std::vector<int>& g) {
        std::vector<cv::Point2f> pts;
        for (int i : g) pts.push_back(fs.to[i]);
        return object_from_points(pts, 0).bbox;
    };
    const int gap = static_cast<int>(params_.carry_merge_gap_px);
    auto near_box = [&](const cv::Rect& a, const cv::Rect& b) {
        const cv::Rect grown(a.x - gap, a.y - gap, a.width + 2 * gap, a.height + 2 * gap);
        return (grown & b).area() > 0;
    };
    std::vector<int> order(fs.members.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return group_votes[a] > group_votes[b]; });
    std::vector<cv::Rect> merged_box;
    std::vector<std::vector<int>> merged_family;
    auto median_residual = [&](const std::vector<int>& g) {
        std::vector<float> xs, ys;
        for (int i : g) xs.push_back(fs.residual_vec[i].x), ys.push_back(fs.residual_vec[i].y);
        std::nth_element(xs.begin(), xs.begin() + xs.size() / 2, xs.end());
        std::nth_element(ys.begin(), ys.begin() + ys.size() / 2, ys.end());
        return cv::Point2f(xs[xs.size() / 2], ys[ys.size() / 2]);
    };
    for (int gi : order) {
        int key = group_key[gi];
        auto at = key < 0 ? fs.merged_key.end() : std::find(fs.merged_key.begin(), fs.merged_key.end(), key);
        const cv::Rect box = box_of(fs.members[gi]);
        if (at != fs.merged_key.end() && params_.group_split_keep_apart && fs.split_any) {
            // Parts of one split group stay apart even when they hold one object's members.
            const std::size_t k = at - fs.merged_key.begin();
            if (std::find(merged_family[k].begin(), merged_family[k].end(), fs.kept_family[gi]) !=
                merged_family[k].end())
                at = fs.merged_key.end(), key = -1;
        }
        if (at != fs.merged_key.end() && params_.carry_fragments == 1) continue;  // dropped
        if (at != fs.merged_key.end() && params_.carry_merge_coherence_px > 0) {
            // A fragment joins only when its residual motion agrees with the object's group.
            const cv::Point2f a = median_residual(fs.merged[at - fs.merged_key.begin()]);
            const cv::Point2f b = median_residual(fs.members[gi]);
            const double limit =
                std::max(params_.carry_merge_coherence_px, 0.5 * std::max(cv::norm(a), cv::norm(b)));
            if (cv::norm(a - b) > limit) at = fs.merged_key.end(), key = -1;
        }
        if (at != fs.merged_key.end() && gap >= 0 && !near_box(merged_box[at - fs.merged_key.begin()], box))
            at = fs.merged_key.end(), key = -1;
        if (at == fs.merged_key.end()) {
            fs.merged.push_back(fs.members[gi]);
            fs.merged_key.push_back(key);
            merged_box.push_back(box);
            merged_family.push_back({fs.kept_family[gi]});
        } else {
            const std::size_t k = at - fs.merged_key.begin();
            fs.merged[k].insert(fs.merged[k].end(), fs.members[gi].begin(), fs.members[gi].end());
            merged_box[k] |= box;
            merged_family[k].push_back(fs.kept_family[gi]);
        }
    }
    // The object's members that move now but were not movers join its group.
    fs.in_group.assign(fs.n, 0);
    for (const auto& g : fs.merged)
        for (int i : g) fs.in_group[i] = 1;
    for (std::size_t k = 0; k < fs.merged.size() && params_.carry_augment; ++k) {
        if (fs.merged_key[k] < 0) continue;
        const cv::Rect box = merged_box[k];
        const cv::Rect near(box.x - gap, box.y - gap, box.width + 2 * gap, box.height + 2 * gap);
        for (int i : fs.alive[fs.merged_key[k]]) {
            if (!fs.moving[i] || fs.in_group[i]) continue;
            if (gap >= 0 && !near.contains(cv::Point(cvRound(fs.to[i].x), cvRound(fs.to[i].y)))) continue;
            if (params_.shadow_max_achromatic < 1.0 &&
                shadow_share(fs, {fs.to[i]}, 3) > params_.shadow_max_achromatic)
                continue;  // a shadow's corner
            fs.merged[k].push_back(i), fs.in_group[i] = 1;
        }
    }
    fs.centre_part.resize(fs.merged.size());  // change_centre: the corners its centre is of
}

void EgoMotionTracker::own_split(Frame& fs) {
    if (!fs.gyro_frame || params_.own_split_min_members <= 0) return;
    // carry_groups gives a group the key of the object holding most of its corners; a second object whose
    // members are in it too (a ball that rolled up to a cart) then finds no group, coasts and dies, though
    // its corners still say which are its own. Split the group between the two when the second had a group
    // of its own in each of the last own_split_min_frames frames (a person's feet or shadow split off for a
    // frame or two merge back as before) and the parts lie side by side.
    const int frame = fs.result.frame;
    const int min_part = params_.min_object_features;
    std::vector<int> confirmed;
    for (const auto& [key, c] : objects_.keys())
        if (c) confirmed.push_back(key);
    auto has_group = [&](int key) {
        return std::find(fs.merged_key.begin(), fs.merged_key.end(), key) != fs.merged_key.end();
    };
    auto median_of = [](std::vector<float>& v) {
        std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
        return v[v.size() / 2];
    };
    auto centre = [&](const std::vector<int>& part) {  // median position and window-mean motion
        std::vector<float> px, py, vx, vy;
        for (int i : part) {
            px.push_back(fs.to[i].x), py.push_back(fs.to[i].y);
            vx.push_back(fs.velocity[i].x), vy.push_back(fs.velocity[i].y);
        }
        return std::pair<cv::Point2f, cv::Point2f>{{median_of(px), median_of(py)},
                                                   {median_of(vx), median_of(vy)}};
    };
    auto x_range = [&](const std::vector<int>& part) {
        std::vector<float> xs;
        for (int i : part) xs.push_back(fs.to[i].x);
        std::sort(xs.begin(), xs.end());
        const double q = params_.own_split_x_quantile;
        const auto at = [&](double f) {
            return xs[std::min(xs.size() - 1, static_cast<std::size_t>(f * xs.size()))];
        };
        return cv::Vec2f(at(q), at(1 - q));
    };
    const std::size_t groups_before = fs.merged.size();
    for (std::size_t k = 0; k < groups_before && fs.merged.size() < 64; ++k) {
        const int key = fs.merged_key[k];
        if (key < 0) continue;
        std::unordered_map<int, int> votes;
        for (int i : fs.merged[k])
            if (auto it = fs.key_of.find(i); it != fs.key_of.end() && it->second != key) ++votes[it->second];
        // The confirmed object with the most members here that had a group of its own until last frame.
        int other = -1, best = 0;
        for (const auto& [kk, v] : votes) {
            if (v < params_.own_split_min_members || v < best || (v == best && kk > other)) continue;
            if (std::find(confirmed.begin(), confirmed.end(), kk) == confirmed.end() || has_group(kk))
                continue;
            const auto st = own_group_streak_.find(kk);
            if (st == own_group_streak_.end() || st->second.frame != frame - 1 ||
                st->second.count < params_.own_split_min_frames)
                continue;
            other = kk, best = v;
        }
        if (other < 0) continue;
        // Each object's own corners; the rest to the nearer by position and window-mean motion.
        std::vector<int> pa, pb, loose;
        for (int i : fs.merged[k]) {
            const auto it = fs.key_of.find(i);
            const int o = it == fs.key_of.end() ? -1 : it->second;
            (o == key ? pa : o == other ? pb : loose).push_back(i);
        }
        if (static_cast<int>(pa.size()) < min_part || static_cast<int>(pb.size()) < min_part) continue;
        const auto [ca, va] = centre(pa);
        const auto [cb, vb] = centre(pb);
        const double w = params_.own_split_motion_weight;
        for (int i : loose) {
            const double da = cv::norm(fs.to[i] - ca) + w * cv::norm(fs.velocity[i] - va);
            const double db = cv::norm(fs.to[i] - cb) + w * cv::norm(fs.velocity[i] - vb);
            (db < da ? pb : pa).push_back(i);
        }
        if (params_.own_split_x_quantile > 0) {
            const cv::Vec2f ra = x_range(pa), rb = x_range(pb);
            if (!(rb[1] < ra[0] || rb[0] > ra[1])) continue;
        }
        fs.merged[k] = std::move(pa);
        fs.merged.push_back(std::move(pb));
        fs.merged_key.push_back(other);
    }
    fs.centre_part.resize(fs.merged.size());
}

void EgoMotionTracker::note_own_groups(Frame& fs) {
    if (!fs.gyro_frame || params_.own_split_min_members <= 0) return;
    // The objects detected in this frame by a group of their own (not carried by their members), whichever
    // stage made the group (a motion_split part is an object's only once associated).
    const int frame = fs.result.frame;
    for (std::size_t j = 0; j < fs.detections.size() && j < fs.det_to_key.size(); ++j) {
        const int key = fs.det_to_key[j];
        if (key < 0 || fs.detections[j].carried) continue;
        own_group_streak_[key].note(frame);
    }
    forget_old(own_group_streak_, frame - 1);
}

void EgoMotionTracker::change_split(Frame& fs) {
    if ((params_.change_split || params_.change_centre) && fs.change_possible && change_.empty()) {
        // Only the cells the groups that may split cover (and the dilation's margin).
        const int cell = params_.change_cell_px, margin = params_.change_dilate + 1;
        cv::Rect roi;
        for (const auto& g : fs.merged) {
            if (static_cast<int>(g.size()) < 2 * params_.min_object_features) continue;
            std::vector<cv::Point2f> pts;
            for (int i : g) pts.push_back(fs.to[i]);
            const cv::Rect b = cv::boundingRect(pts);
            const cv::Rect c(b.x / cell - margin, b.y / cell - margin, b.width / cell + 1 + 2 * margin,
                             b.height / cell + 1 + 2 * margin);
            roi = roi.area() > 0 ? (roi | c) : c;
        }
        if (roi.area() > 0) {
            make_change(fs, roi);
            for (int i = 0; i < fs.n; ++i)
                diag_[i].change = change_at(change_, fs.to[i], cell, params_.change_dilate);
        }
    }
    if ((params_.change_split || params_.change_centre) && !change_.empty()) {
        // One group over two change blobs (a ball rolling beside a cart, two people): the
        // corners on each connected component of the change mask are a part; parts holding
        // at least change_split_min_share of the group (and min_object_features) are split
        // off, the corners on no blob go with the nearest part's median. The part holding
        // more of the object's members keeps its key, the others start tracks of their own.
        // The mask's components over the cells the map covers and the dilation's reach
        // around them (outside, the map is 0).
        const int dl = params_.change_dilate;
        const cv::Rect lab = cv::Rect(fs.change_roi.x - dl, fs.change_roi.y - dl,
                                      fs.change_roi.width + 2 * dl, fs.change_roi.height + 2 * dl) &
                             cv::Rect(0, 0, change_.cols, change_.rows);
        if (fs.blob_labels.empty()) {
            cv::Mat mask = change_(lab) > params_.change_min;
            if (dl > 0)
                cv::dilate(mask, mask,
                           cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * dl + 1, 2 * dl + 1)),
                           cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
            cv::connectedComponents(mask, fs.blob_labels, 8, CV_32S);
        }
        const int cell = params_.change_cell_px;
        auto blob_of = [&](int i) {
            const int cx = static_cast<int>(fs.to[i].x / cell) - lab.x;
            const int cy = static_cast<int>(fs.to[i].y / cell) - lab.y;
            if (cx < 0 || cy < 0 || cx >= fs.blob_labels.cols || cy >= fs.blob_labels.rows) return 0;
            return fs.blob_labels.at<int>(cy, cx);
        };
        const int min_part = params_.min_object_features;
        const std::size_t groups_before = fs.merged.size();
        for (std::size_t k = 0; k < groups_before && fs.merged.size() < 64; ++k) {
            std::vector<int>& g = fs.merged[k];
            if (static_cast<int>(g.size()) < 2 * min_part) continue;
            std::map<int, std::vector<int>> parts;
            std::vector<int> loose;
            for (int i : g) {
                const int b = blob_of(i);
                (b > 0 ? parts[b] : loose).push_back(i);
            }
            const int need =
                std::max(min_part, static_cast<int>(std::ceil(params_.change_split_min_share * g.size())));
            std::vector<std::vector<int>> big;
            std::vector<int> small_parts;
            for (auto& [b, part] : parts) {
                if (static_cast<int>(part.size()) >= need)
                    big.push_back(std::move(part));
                else
                    small_parts.insert(small_parts.end(), part.begin(), part.end());
            }
            if (big.size() >= 2 && params_.change_split_side_by_side) {
                // Only parts side by side (a ball beside a cart, people abreast), not one
                // person's parts stacked (legs, body, the feet's shadow): their corners'
                // 10-90 % x ranges must not overlap, pairwise with the largest part.
                auto range = [&](const std::vector<int>& part) {
                    std::vector<float> xs;
                    for (int i : part) xs.push_back(fs.to[i].x);
                    std::sort(xs.begin(), xs.end());
                    return cv::Vec2f(xs[xs.size() / 10], xs[(xs.size() * 9) / 10]);
                };
                std::sort(big.begin(), big.end(),
                          [](const auto& a, const auto& b) { return a.size() > b.size(); });
                const cv::Vec2f r0 = range(big[0]);
                std::vector<std::vector<int>> apart{std::move(big[0])};
                for (std::size_t q = 1; q < big.size(); ++q) {
                    const cv::Vec2f r = range(big[q]);
                    if (r[1] < r0[0] || r[0] > r0[1])
                        apart.push_back(std::move(big[q]));
                    else
                        small_parts.insert(small_parts.end(), big[q].begin(), big[q].end());
                }
                big = std::move(apart);
            }
            if (big.size() >= 2 && params_.change_split_min_aspect > 0) {
                // Only upright parts besides the largest: a shadow on the floor is wide and low.
                std::sort(big.begin(), big.end(),
                          [](const auto& a, const auto& b) { return a.size() > b.size(); });
                std::vector<std::vector<int>> upright{std::move(big[0])};
                for (std::size_t q = 1; q < big.size(); ++q) {
                    std::vector<cv::Point2f> pts;
                    for (int i : big[q]) pts.push_back(fs.to[i]);
                    const cv::Rect b = cv::boundingRect(pts);
                    if (b.height >= params_.change_split_min_aspect * b.width)
                        upright.push_back(std::move(big[q]));
                    else
                        small_parts.insert(small_parts.end(), big[q].begin(), big[q].end());
                }
                big = std::move(upright);
            }
            if (big.size() < 2) continue;
            if (params_.change_centre) {
                std::size_t largest = 0;
                for (std::size_t q = 1; q < big.size(); ++q)
                    if (big[q].size() > big[largest].size()) largest = q;
                fs.centre_part[k] = big[largest];
                continue;
            }
            loose.insert(loose.end(), small_parts.begin(), small_parts.end());
            std::vector<cv::Point2f> med(big.size());
            for (std::size_t q = 0; q < big.size(); ++q) {
                std::vector<float> xs, ys;
                for (int i : big[q]) xs.push_back(fs.to[i].x), ys.push_back(fs.to[i].y);
                std::nth_element(xs.begin(), xs.begin() + xs.size() / 2, xs.end());
                std::nth_element(ys.begin(), ys.begin() + ys.size() / 2, ys.end());
                med[q] = {xs[xs.size() / 2], ys[ys.size() / 2]};
            }
            for (int i : loose) {
                std::size_t best = 0;
                double bd = std::numeric_limits<double>::infinity();
                for (std::size_t q = 0; q < big.size(); ++q)
                    if (cv::norm(fs.to[i] - med[q]) < bd) bd = cv::norm(fs.to[i] - med[q]), best = q;
                big[best].push_back(i);
            }
            const int key = fs.merged_key[k];
            std::size_t keeper = 0;
            if (key >= 0) {
                int best_votes = -1;
                for (std::size_t q = 0; q < big.size(); ++q) {
                    int v = 0;
                    for (int i : big[q])
                        if (auto it = fs.key_of.find(i); it != fs.key_of.end() && it->second == key) ++v;
                    if (v > best_votes) best_votes = v, keeper = q;
                }
            }
            g = std::move(big[keeper]);
            for (std::size_t q = 0; q < big.size(); ++q) {
                if (q == keeper) continue;
                fs.merged.push_back(std::move(big[q]));
                fs.merged_key.push_back(-1);
            }
        }
    }
}

void EgoMotionTracker::motion_split(Frame& fs) {
    if (fs.gyro_frame && params_.motion_split_min_px > 0) {
        // Two movers side by side whose change blobs touch (a ball rolling beside a cart, a
        // ball at a person's side) are one group after change_split, centred on the larger.
        // 2-means on the corners' residual motions, started from a cut across their principal
        // direction; the parts must differ clearly in motion, lie side by side (their corners'
        // x ranges between the motion_split_x_quantile's apart: a person's legs swing under
        // the body, not beside it), keep the difference over the last frames and not be
        // moving shadows. The part holding more of the object's members keeps its key;
        // repeated on the parts. Only after the object's group passed the tests in
        // motion_split_persist_frames frames in a row: a walking person's legs, feet and
        // shadow move apart for part of a step, two objects for longer (docs/tracking.md).
        const std::vector<cv::Point2f>& mv = params_.motion_split_history ? fs.velocity : fs.residual_vec;
        const int min_part = params_.min_object_features;
        auto x_range = [&](const std::vector<int>& part) {
            std::vector<float> xs;
            for (int i : part) xs.push_back(fs.to[i].x);
            std::sort(xs.begin(), xs.end());
            const double q = params_.motion_split_x_quantile;
            const auto at = [&](double f) {
                return xs[std::min(xs.size() - 1, static_cast<std::size_t>(f * xs.size()))];
            };
            return cv::Vec2f(at(q), at(1 - q));
        };
        for (std::size_t k = 0; k < fs.merged.size() && fs.merged.size() < 64; ++k) {
            const std::vector<int>& g = fs.merged[k];
            const int gn = static_cast<int>(g.size());
            if (gn < 2 * std::max(min_part, params_.motion_split_min_features)) continue;
            cv::Point2f mean(0, 0);
            for (int i : g) mean += mv[i];
            mean /= static_cast<float>(gn);
            double sxx = 0, sxy = 0, syy = 0;
            for (int i : g) {
                const cv::Point2f d = mv[i] - mean;
                sxx += d.x * d.x, sxy += d.x * d.y, syy += d.y * d.y;
            }
            const double a = 0.5 * std::atan2(2 * sxy, sxx - syy);
            const cv::Point2f dir(static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a)));
            std::vector<uchar> side(gn);
            for (int q = 0; q < gn; ++q) side[q] = (mv[g[q]] - mean).dot(dir) > 0;
            cv::Point2f c0, c1;
            int n0 = 0, n1 = 0;
            for (int it = 0; it < 8; ++it) {
                cv::Point2f s0(0, 0), s1(0, 0);
                n0 = n1 = 0;
                for (int q = 0; q < gn; ++q)
                    if (side[q])
                        s1 += mv[g[q]], ++n1;
                    else
                        s0 += mv[g[q]], ++n0;
                if (!n0 || !n1) break;
                c0 = s0 / n0, c1 = s1 / n1;
                bool moved = false;
                for (int q = 0; q < gn; ++q) {
                    const uchar s = cv::norm(mv[g[q]] - c1) < cv::norm(mv[g[q]] - c0);
                    moved |= s != side[q], side[q] = s;
                }
                if (!moved) break;
            }
            n1 = static_cast<int>(std::count(side.begin(), side.end(), 1)), n0 = gn - n1;
            const int need = std::max(std::max(min_part, params_.motion_split_min_features),
                                      static_cast<int>(std::ceil(params_.motion_split_min_share * gn)));
            const double sep = cv::norm(c0 - c1);
            if (n0 < need || n1 < need) continue;
            if (sep <= std::max(params_.motion_split_min_px,
                                params_.motion_split_relative * std::max(cv::norm(c0), cv::norm(c1))))
                continue;
            std::vector<int> pa, pb;
            for (int q = 0; q < gn; ++q) (side[q] ? pb : pa).push_back(g[q]);
            const cv::Vec2f ra = x_range(pa), rb = x_range(pb);
            if (!(rb[1] < ra[0] || rb[0] > ra[1])) continue;
            if (params_.motion_split_frames > 0 && fs.wn > 0) {
                // Two objects keep their difference in motion; a person's parts swap it as
                // the legs swing and stand: in each of the last frames, part b's mean residual
                // must lead part a's along the split's direction by motion_split_lead_px.
                const cv::Point2f u = (c1 - c0) / static_cast<float>(sep);
                const int frames = std::min(params_.motion_split_frames, fs.wn);
                bool lead = true;
                for (int lag = 1; lag <= frames && lead; ++lag) {
                    cv::Point2f sa(0, 0), sb(0, 0);
                    int na = 0, nb = 0;
                    for (int q = 0; q < gn; ++q) {
                        const CornerHistory& h = *fs.hist[g[q]];
                        if (h.count < lag) continue;
                        const cv::Point2f r = h.residuals[(h.head - lag + fs.wn) % fs.wn];
                        if (side[q])
                            sb += r, ++nb;
                        else
                            sa += r, ++na;
                    }
                    if (na < min_part || nb < min_part) break;  // too little history left
                    lead = (sb / nb - sa / na).dot(u) > params_.motion_split_lead_px;
                }
                if (!lead) continue;
            }
            if (params_.motion_split_shadow_test) {
                // Neither part a moving shadow (a person's shadow moves unlike the body).
                std::vector<int> ca = pa, cb = pb;
                if (!not_shadow(fs, ca, need) || !not_shadow(fs, cb, need)) continue;
            }
            const int key = fs.merged_key[k];
            if (params_.motion_split_persist_frames > 1) {
                // Two objects stay two for a while; a person's parts move apart only for part
                // of a step: the object's group must have passed the tests in this many frames
                // in a row (an object's id is its key).
                if (key < 0) continue;
                // (A part left here may pass again in this frame: noted once.)
                if (motion_split_streak_[key].note(fs.result.frame) < params_.motion_split_persist_frames)
                    continue;
            }
            members_first(fs.key_of, key, pa, pb);
            if (k < fs.centre_part.size()) fs.centre_part[k].clear();
            fs.merged[k] = std::move(pa);
            fs.merged.push_back(std::move(pb));
            fs.merged_key.push_back(-1);
            --k;  // the part left here may split again
        }
        forget_old(motion_split_streak_, fs.result.frame);
    }
}

void EgoMotionTracker::floor_split(Frame& fs) {
    if (!fs.gyro_frame || params_.floor_split_min_dy_px <= 0) return;
    // Two movers at different distances stand on different image rows: a group whose corners, cut once in x,
    // have their lowest rows (the floor_split_bottom_quantile of y per part) floor_split_min_dy_px apart is
    // two objects side by side (a ball rolling in front of a person, at the person's side), when the cut
    // passes in floor_split_persist_frames frames in a row (a walking person's feet step apart briefly).
    const int need = params_.min_object_features;
    const double q = params_.floor_split_bottom_quantile;
    auto bottom = [&](const std::vector<float>& sorted) {
        return sorted[std::min(sorted.size() - 1, static_cast<std::size_t>(q * sorted.size()))];
    };
    for (std::size_t k = 0; k < fs.merged.size() && fs.merged.size() < 64; ++k) {
        std::vector<int> g = fs.merged[k];
        const int gn = static_cast<int>(g.size());
        if (gn < 2 * need) continue;
        std::sort(g.begin(), g.end(), [&](int a, int b) { return fs.to[a].x < fs.to[b].x; });
        int best_cut = -1;
        double best_dy = params_.floor_split_min_dy_px;
        // Both parts' rows kept sorted while the cut moves right (one row from the right part to the left
        // per step): each cut's quantiles and extremes are read off, not searched (session 20: the search per
        // cut cost 0.7 % of process() over 100 frames).
        std::vector<float> yl, yr;
        for (int q2 = 0; q2 < gn; ++q2) (q2 < need ? yl : yr).push_back(fs.to[g[q2]].y);
        std::sort(yl.begin(), yl.end());
        std::sort(yr.begin(), yr.end());
        for (int c = need; c <= gn - need; ++c) {
            if (c > need) {
                const float y = fs.to[g[c - 1]].y;
                yr.erase(std::lower_bound(yr.begin(), yr.end(), y));
                yl.insert(std::upper_bound(yl.begin(), yl.end(), y), y);
            }
            if (fs.to[g[c - 1]].x == fs.to[g[c]].x) continue;
            const float bl = bottom(yl), br = bottom(yr);
            const double dy = std::abs(bl - br);
            if (dy < best_dy) continue;
            if (params_.floor_split_top_test) {
                // The nearer part (its floor row lower) lies wholly below the farther one's middle row: a
                // ball before a person, not a person's body beside their raised arm (its lowest rows high).
                const bool left_near = bl > br;
                const std::vector<float>& ny = left_near ? yl : yr;
                const std::vector<float>& fy = left_near ? yr : yl;
                if (ny.front() < 0.5f * (fy.front() + fy.back())) continue;
            }
            if (params_.floor_split_max_aspect > 0) {
                // The nearer part not a flat band (the floor or a shadow beside a person's feet).
                const bool left_near = bl > br;
                float x0 = 1e9f, x1 = -1e9f, y0 = 1e9f, y1 = -1e9f;
                for (int q2 = left_near ? 0 : c; q2 < (left_near ? c : gn); ++q2) {
                    const cv::Point2f& pt = fs.to[g[q2]];
                    x0 = std::min(x0, pt.x), x1 = std::max(x1, pt.x), y0 = std::min(y0, pt.y),
                    y1 = std::max(y1, pt.y);
                }
                if (x1 - x0 > params_.floor_split_max_aspect * std::max(1.0f, y1 - y0)) continue;
            }
            best_dy = dy, best_cut = c;
        }
        if (best_cut < 0) continue;
        // The parts whole objects: where the rows differ most at a few corners (a person's leg, a hand or
        // their head's edge; the floor beside their feet), the group is one object, not cut elsewhere.
        if (std::min(best_cut, gn - best_cut) < params_.floor_split_min_part_features) continue;
        const int key = fs.merged_key[k];
        if (params_.floor_split_persist_frames > 1) {
            if (key < 0) continue;
            if (floor_split_streak_[key].note(fs.result.frame) < params_.floor_split_persist_frames) continue;
        }
        std::vector<int> pa(g.begin(), g.begin() + best_cut), pb(g.begin() + best_cut, g.end());
        if (params_.floor_split_shadow_test) {
            std::vector<int> ca = pa, cb = pb;
            if (!not_shadow(fs, ca, need) || !not_shadow(fs, cb, need)) continue;
        }
        members_first(fs.key_of, key, pa, pb);
        if (k < fs.centre_part.size()) fs.centre_part[k].clear();
        fs.merged[k] = std::move(pa);
        fs.merged.push_back(std::move(pb));
        fs.merged_key.push_back(-1);
    }
    fs.centre_part.resize(fs.merged.size());
    forget_old(floor_split_streak_, fs.result.frame);
}

void EgoMotionTracker::x_aspect_split(Frame& fs) {
    if (params_.group_split_x_aspect > 0) {
        // Two objects side by side in one group (people walking abreast, a ball by a cart):
        // the group's corners form two modes along x, farther apart than group_split_x_aspect
        // times the group's height (one upright person is narrower than that; their feet and
        // shadow lie below them, not beside them). 2-means on x; the part holding more of the
        // object's members keeps its key, the other starts a track of its own.
        const int min_part = params_.min_object_features;
        for (std::size_t k = 0; k < fs.merged.size() && fs.merged.size() < 64; ++k) {
            std::vector<int>& g = fs.merged[k];
            if (static_cast<int>(g.size()) < 2 * min_part) continue;
            std::vector<int> sorted_g = g;
            std::sort(sorted_g.begin(), sorted_g.end(),
                      [&](int a, int b) { return fs.to[a].x < fs.to[b].x; });
            const int gn = static_cast<int>(sorted_g.size());
            float y0 = fs.to[sorted_g[0]].y, y1 = y0;
            for (int i : sorted_g) y0 = std::min(y0, fs.to[i].y), y1 = std::max(y1, fs.to[i].y);
            const double height = std::max(1.0f, y1 - y0);
            // The best 2-means cut of the sorted x positions (least within-part scatter).
            std::vector<double> pre(gn + 1, 0), pre2(gn + 1, 0);
            for (int t = 0; t < gn; ++t) {
                const double x = fs.to[sorted_g[t]].x;
                pre[t + 1] = pre[t] + x, pre2[t + 1] = pre2[t] + x * x;
            }
            auto scatter = [&](int a, int b) {  // [a, b)
                const double m = b - a, sx = pre[b] - pre[a];
                return pre2[b] - pre2[a] - sx * sx / m;
            };
            const int need = std::max(min_part, static_cast<int>(params_.group_split_x_share * gn));
            int cut = -1;
            double best_cost = std::numeric_limits<double>::infinity();
            for (int t = need; t <= gn - need; ++t) {
                const double c = scatter(0, t) + scatter(t, gn);
                if (c < best_cost) best_cost = c, cut = t;
            }
            if (cut < 0) continue;
            const double ma = (pre[cut]) / cut, mb = (pre[gn] - pre[cut]) / (gn - cut);
            if (mb - ma < params_.group_split_x_aspect * height) continue;
            std::vector<int> a(sorted_g.begin(), sorted_g.begin() + cut),
                b(sorted_g.begin() + cut, sorted_g.end());
            // Both parts span most of the group's height (two objects side by side), not a
            // sliver at one side (the wall's or the floor's corners beside one object).
            auto span = [&](const std::vector<int>& part) {
                float lo = fs.to[part[0]].y, hi = lo;
                for (int i : part) lo = std::min(lo, fs.to[i].y), hi = std::max(hi, fs.to[i].y);
                return static_cast<double>(hi - lo);
            };
            if (std::min(span(a), span(b)) < params_.group_split_x_min_height * height) continue;
            members_first(fs.key_of, fs.merged_key[k], a, b);
            if (k < fs.centre_part.size()) fs.centre_part[k].clear();
            g = std::move(a);
            fs.merged.push_back(std::move(b));
            fs.merged_key.push_back(-1);
            --k;  // the part left here may split again
        }
    }
}

void EgoMotionTracker::upright_centre(Frame& fs) {
    if (params_.upright_centre_band <= 0 || !fs.gyro_frame) return;
    const int need = std::max(params_.min_object_features, params_.upright_centre_min_features);
    fs.centre_part.resize(std::max(fs.centre_part.size(), fs.merged.size()));  // the splits' new parts
    for (std::size_t k = 0; k < fs.merged.size(); ++k) {
        const std::vector<int>& g = fs.merged[k];
        if (static_cast<int>(g.size()) < need || !fs.centre_part[k].empty()) continue;
        float y0 = fs.to[g[0]].y, y1 = y0;
        for (int i : g) y0 = std::min(y0, fs.to[i].y), y1 = std::max(y1, fs.to[i].y);
        const float top = y1 - static_cast<float>(params_.upright_centre_band) * (y1 - y0);
        float lo = std::numeric_limits<float>::infinity(), hi = -lo;  // the upper corners' x range
        int upper = 0;
        for (int i : g)
            if (fs.to[i].y < top) lo = std::min(lo, fs.to[i].x), hi = std::max(hi, fs.to[i].x), ++upper;
        if (upper < params_.min_object_features) continue;
        lo -= static_cast<float>(params_.upright_centre_margin_px);
        hi += static_cast<float>(params_.upright_centre_margin_px);
        std::vector<int> part;
        for (int i : g)
            if (fs.to[i].x >= lo && fs.to[i].x <= hi) part.push_back(i);
        if (part.size() < g.size()) fs.centre_part[k] = std::move(part);
    }
}

void EgoMotionTracker::carried_detections(Frame& fs) {
    fs.detections.clear();
    for (std::size_t k = 0; k < fs.merged.size(); ++k) {
        fs.detections.push_back(detection_of(fs, fs.merged[k]));
        if (k < fs.centre_part.size() && !fs.centre_part[k].empty())
            fs.detections.back().centre = detection_of(fs, fs.centre_part[k]).centre;
        fs.detections.back().track_key = fs.merged_key[k];
    }
    // Confirmed objects without a group: carried by their moving members, or quiet (not
    // reported coasting) when most of their alive members stand still.
    for (const auto& [key, confirmed] : objects_.keys()) {
        if (!confirmed || std::find(fs.merged_key.begin(), fs.merged_key.end(), key) != fs.merged_key.end())
            continue;
        const auto& a = fs.alive[key];
        std::vector<int> mv;
        for (int i : a)
            if (fs.moving[i] && !fs.in_group[i]) mv.push_back(i);
        const int need = params_.carry_min_members;
        if (static_cast<int>(mv.size()) >= need && 2 * mv.size() >= a.size() && not_shadow(fs, mv, need)) {
            fs.detections.push_back(detection_of(fs, mv));
            fs.detections.back().track_key = key;
            fs.detections.back().carried = true;
            for (int i : mv) fs.in_group[i] = 1;
            fs.merged.push_back(std::move(mv));
        } else if (params_.carry_still && static_cast<int>(a.size()) >= need) {
            // Standing still (or momentarily slow): reported where its corners are, as a
            // coasting object (report_coasting_frames).
            std::vector<int> st;
            for (int i : a)
                if (!fs.in_group[i]) st.push_back(i);
            if (static_cast<int>(st.size()) >= need) {
                fs.detections.push_back(detection_of(fs, st));
                fs.detections.back().track_key = key;
                fs.detections.back().carried = fs.detections.back().still = true;
                for (int i : st) fs.in_group[i] = 1;
                fs.merged.push_back(std::move(st));
            }
        } else if (params_.carry_quiet && static_cast<int>(a.size()) >= need) {
            fs.quiet.push_back(key);
        }
    }
    fs.members = std::move(fs.merged);
    fs.carry_alive = std::move(fs.alive);
    fs.carry_ids.resize(fs.n);
    fs.carry_still.resize(fs.n);
    for (int i = 0; i < fs.n; ++i)
        fs.carry_ids[i] = fs.vectors[i].track_id, fs.carry_still[i] = fs.hist[i]->still;
    fs.carry_res = fs.residual_vec;
}

void EgoMotionTracker::still_small_change(Frame& fs) {
    if (params_.still_small_max_features > 0 && fs.change_possible && !fs.detections.empty()) {
        // still_small_max_features: the median change under each small detection's corners (the map
        // made, or grown, over the cells they cover).
        const int cell = params_.change_cell_px, margin = params_.change_dilate + 1;
        cv::Rect roi;
        for (std::size_t j = 0; j < fs.detections.size() && j < fs.members.size(); ++j) {
            const auto& g = fs.members[j];
            if (g.empty() || static_cast<int>(g.size()) > params_.still_small_max_features) continue;
            std::vector<cv::Point2f> pts;
            for (int i : g) pts.push_back(fs.result.flow[i].to);
            const cv::Rect b = cv::boundingRect(pts);
            const cv::Rect c(b.x / cell - margin, b.y / cell - margin, b.width / cell + 1 + 2 * margin,
                             b.height / cell + 1 + 2 * margin);
            roi = roi.area() > 0 ? (roi | c) : c;
        }
        if (roi.area() > 0) {
            roi &= cv::Rect(0, 0, fs.small.cols, fs.small.rows);
            if (change_.empty() || fs.change_roi.area() == 0) {
                make_change(fs, roi);
            } else if ((roi & fs.change_roi) != roi) {
                // Only the new cells (a cell's value does not depend on the ROI it was made in).
                const cv::Mat have = change_;
                const cv::Rect had = fs.change_roi;
                make_change(fs, roi);
                have(had).copyTo(change_(had));
                fs.change_roi = roi | had;
            }
            for (std::size_t i = 0; i < diag_.size(); ++i)
                diag_[i].change = change_at(change_, fs.result.flow[i].to, cell, params_.change_dilate);
            fs.det_change.assign(fs.detections.size(), -1.f);
            for (std::size_t j = 0; j < fs.detections.size() && j < fs.members.size(); ++j) {
                const auto& g = fs.members[j];
                if (g.empty() || static_cast<int>(g.size()) > params_.still_small_max_features) continue;
                std::vector<float> v;
                for (int i : g)
                    v.push_back(change_at(change_, fs.result.flow[i].to, cell, params_.change_dilate));
                std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
                fs.det_change[j] = v[v.size() / 2];
            }
        }
    }
}

void EgoMotionTracker::keep_previous_frames(Frame& fs) {
    if (params_.change_cell_px > 0) {
        if (fs.gyro_frame) {
            prev2_small_ = prev_small_, prev_small_ = fs.small;
            prev_bg_ = background_;
        } else {
            prev2_small_.release(), prev_small_.release();
            prev_bg_ = {};  // a chain link only with the prior
        }
        // This frame for the next one, downsampled only if that one has the prior (grey may be the
        // caller's own image: then a copy). A frame with the prior left its change_input() instead.
        if (fs.gyro_frame)
            prev_grey_.release();
        else
            prev_grey_ = fs.grey.data == fs.frame.data ? fs.grey.clone() : fs.grey;
    }
}

void EgoMotionTracker::associate(Frame& fs) {
    if (params_.kalman_ego_compensation && background_.valid && !fs.grey.empty())
        objects_.warp([this](const cv::Point2f& p) { return predict(background_, p); });
    fs.result.objects = objects_.update(fs.detections, &fs.det_to_obj, &fs.det_to_key, &fs.quiet);
}

void EgoMotionTracker::update_members(Frame& fs) {
    // Each object's members: this frame's group (or carried corners) and its earlier members still
    // alive, less those still for carry_prune_frames while the object moves and those far from the
    // members' median.
    std::unordered_map<int, std::vector<int>> next;
    // A corner in this frame's group of one object is no longer another's member.
    std::vector<uchar> taken(fs.carry_ids.size(), 0);
    for (std::size_t j = 0; j < fs.detections.size() && j < fs.members.size(); ++j)
        for (int i : fs.members[j]) taken[i] = 1;
    for (std::size_t j = 0; j < fs.detections.size() && j < fs.members.size(); ++j) {
        const int key = fs.det_to_key[j];
        if (key < 0 || fs.carry_ids.empty()) continue;
        std::vector<int> pts = fs.members[j];
        std::vector<uchar> mark = taken;
        // With carry_member_coherence_px: earlier members stay only while their residual agrees with
        // the median residual of this frame's corners (another mover's or the floor's do not).
        cv::Point2f core(0, 0);
        double core_limit = std::numeric_limits<double>::infinity();
        if (params_.carry_member_coherence_px > 0 && !fs.carry_res.empty()) {
            std::vector<float> rx, ry;
            for (int i : fs.members[j]) rx.push_back(fs.carry_res[i].x), ry.push_back(fs.carry_res[i].y);
            std::nth_element(rx.begin(), rx.begin() + rx.size() / 2, rx.end());
            std::nth_element(ry.begin(), ry.begin() + ry.size() / 2, ry.end());
            core = {rx[rx.size() / 2], ry[ry.size() / 2]};
            core_limit = std::max(params_.carry_member_coherence_px, 0.5 * cv::norm(core));
        }
        if (auto it = fs.carry_alive.find(key);
            it != fs.carry_alive.end() && (params_.carry_accumulate || fs.detections[j].carried))
            for (int i : it->second)
                if (!mark[i] && fs.carry_still[i] < params_.carry_prune_frames &&
                    (fs.carry_res.empty() || cv::norm(fs.carry_res[i] - core) <= core_limit))
                    pts.push_back(i), mark[i] = 1;
        std::vector<float> xs, ys;
        for (int i : fs.members[j])
            xs.push_back(fs.result.flow[i].to.x), ys.push_back(fs.result.flow[i].to.y);
        std::nth_element(xs.begin(), xs.begin() + xs.size() / 2, xs.end());
        std::nth_element(ys.begin(), ys.begin() + ys.size() / 2, ys.end());
        const cv::Point2f med(xs[xs.size() / 2], ys[ys.size() / 2]);
        std::vector<float> dist;
        for (int i : pts) dist.push_back(static_cast<float>(cv::norm(fs.result.flow[i].to - med)));
        std::vector<float> sorted = dist;
        std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
        const double limit =
            std::max(params_.carry_min_spread_px, params_.carry_max_spread * sorted[sorted.size() / 2]);
        auto& ids = next[key];
        for (std::size_t k = 0; k < pts.size(); ++k)
            if (dist[k] <= limit) ids.push_back(fs.carry_ids[pts[k]]);
    }
    // Objects alive without a detection keep their members.
    for (const auto& [key, confirmed] : objects_.keys()) {
        (void)confirmed;
        if (next.count(key)) continue;
        auto it = carried_.find(key);
        if (it != carried_.end()) next[key] = std::move(it->second);
    }
    carried_ = std::move(next);
}

void EgoMotionTracker::drop_coasting(Frame& fs) {
    if (params_.report_coasting_frames > 0 && !fs.grey.empty()) {
        // Coasting objects (no features this frame) only while their predicted box stays in the frame.
        const cv::Rect inside(0, 0, fs.grey.cols, fs.grey.rows);
        drop_objects(fs.result.objects, fs.det_to_obj, [&](std::size_t k) {
            const TrackedObject& o = fs.result.objects[k];
            return o.features == 0 && (o.bbox & inside) != o.bbox;
        });
    }
    if (params_.coast_min_moving > 0 && fs.prior_frame) {
        // Coasting objects only while corners still move under their predicted box (coast_min_moving).
        const int m = static_cast<int>(std::lround(params_.coast_moving_margin_px));
        drop_objects(fs.result.objects, fs.det_to_obj, [&](std::size_t k) {
            const TrackedObject& o = fs.result.objects[k];
            if (o.features != 0) return false;
            const cv::Rect r(o.bbox.x - m, o.bbox.y - m, o.bbox.width + 2 * m, o.bbox.height + 2 * m);
            int c = 0;
            for (const auto& p : fs.moving_now) c += r.contains(cv::Point(cvRound(p.x), cvRound(p.y)));
            return c < params_.coast_min_moving;
        });
    }
}

void EgoMotionTracker::drop_still_small(Frame& fs) {
    if (params_.still_small_max_features > 0 && fs.prior_frame && !fs.det_change.empty()) {
        // A small object that stayed on no change (still_small_max_features): a corner sliding where a
        // near edge crosses a far one, not a mover; reported only while another object is (apart from it).
        std::vector<uchar> still(fs.result.objects.size(), 0);
        const int win = std::clamp(params_.still_small_frames, 1, 31);
        for (std::size_t j = 0; j < fs.det_change.size() && j < fs.det_to_obj.size(); ++j) {
            const int k = fs.det_to_obj[j];
            if (k < 0 || fs.det_change[j] < 0) continue;
            const TrackedObject& o = fs.result.objects[static_cast<std::size_t>(k)];
            if (o.features <= 0 || o.features > params_.still_small_max_features) continue;
            const bool now = fs.det_change[j] < params_.still_small_max_change;
            auto& h = still_history_[o.id];
            h.bits = ((h.bits << 1) | (now ? 1u : 0u)) & ((1u << win) - 1u);
            h.count = std::min(h.count + 1, win);
            // still_small_young_age: a track reported for the first frames has no history to persist in.
            const bool young =
                params_.still_small_young_age >= 0 && o.age <= params_.still_small_young_age &&
                (params_.still_small_young_max_depth_m <= 0 ||
                 (background_.floor &&
                  floor_inverse_depth(background_, (o.centre.y - background_.cy) / background_.focal) >
                      1.0 / params_.still_small_young_max_depth_m));
            if (now && (young || (h.count >= win && std::popcount(h.bits) >= params_.still_small_min_frames)))
                still[static_cast<std::size_t>(k)] = 1;
        }
        // Forget the objects that ended (those reported now, the dropped ones too, stay).
        if (still_history_.size() > 2 * fs.result.objects.size() + 8) {
            std::unordered_map<int, StillHistory> alive;
            for (const auto& o : fs.result.objects)
                if (auto it = still_history_.find(o.id); it != still_history_.end()) alive.emplace(*it);
            still_history_ = std::move(alive);
        }
        drop_still_beside_larger(fs.result.objects, fs.det_to_obj, still, params_.still_small_apart_px);
    }
}

void EgoMotionTracker::drop_still_slow(Frame& fs) {
    if (params_.still_slow_max_residual_px > 0 && fs.prior_frame && fs.result.objects.size() >= 2 &&
        fs.residual_vec.size() == static_cast<std::size_t>(fs.n)) {
        // A young small object whose corners all stay with the background (still_slow_max_residual_px): LK
        // corners sliding on static structure that the change rule leaves (change at a parallax edge).
        const float r2 =
            static_cast<float>(params_.still_slow_max_residual_px * params_.still_slow_max_residual_px);
        std::vector<uchar> still(fs.result.objects.size(), 0);
        for (std::size_t j = 0; j < fs.members.size() && j < fs.det_to_obj.size(); ++j) {
            const int k = fs.det_to_obj[j];
            if (k < 0) continue;
            const TrackedObject& o = fs.result.objects[static_cast<std::size_t>(k)];
            const auto& g = fs.members[j];
            if (g.empty() || o.features <= 0 || o.features > params_.still_small_max_features ||
                o.age > params_.still_slow_max_age)
                continue;
            bool slow = true;
            for (int i : g) {
                const cv::Point2f r = fs.residual_vec[static_cast<std::size_t>(i)];
                slow = slow && r.x * r.x + r.y * r.y < r2;
            }
            still[static_cast<std::size_t>(k)] = slow;
        }
        drop_still_beside_larger(fs.result.objects, fs.det_to_obj, still, params_.still_small_apart_px);
    }
}

void EgoMotionTracker::drop_feet(Frame& fs) {
    if (params_.feet_below_share > 0 && fs.prior_frame && fs.result.objects.size() >= 2) {
        // An object at another's feet (feet_below_share): the person's feet or shadow, tracked apart.
        std::vector<int> feet;
        without_feet(fs.result.objects, params_, &feet);  // -1: at another's feet
        drop_objects(fs.result.objects, fs.det_to_obj, [&](std::size_t k) { return feet[k] < 0; });
    }
}

void EgoMotionTracker::drop_below_part(Frame& fs) {
    if (params_.below_part_max_dv_px <= 0 || !fs.prior_frame || fs.result.objects.size() < 2) return;
    // A flat part wholly below a larger co-moving one (below_part_max_dv_px): the feet or the shadow of a
    // person whose body or legs are another object. Every object is tested against the frame's objects
    // as reported so far (one pass, then the drops).
    const auto& objs = fs.result.objects;
    const double dv2 = params_.below_part_max_dv_px * params_.below_part_max_dv_px;
    std::vector<uchar> drop(objs.size(), 0);
    for (std::size_t b = 0; b < objs.size(); ++b) {
        const cv::Rect& B = objs[b].bbox;
        if (B.width < params_.below_part_min_aspect * B.height) continue;
        for (std::size_t a = 0; a < objs.size() && !drop[b]; ++a) {
            const cv::Rect& A = objs[a].bbox;
            if (a == b || objs[a].features <= 0 ||
                (objs[a].features <= objs[b].features && A.area() <= B.area()))
                continue;
            const cv::Point2f dv = objs[a].velocity - objs[b].velocity;
            drop[b] = A.x < B.x + B.width && B.x < A.x + A.width &&
                      B.y >= A.y + A.height - params_.below_part_tol_px && dv.x * dv.x + dv.y * dv.y <= dv2;
        }
    }
    drop_objects(fs.result.objects, fs.det_to_obj, [&](std::size_t k) { return drop[k] != 0; });
}

void EgoMotionTracker::centre_above_band(Frame& fs) {
    if (params_.band_centre_share <= 0 || !fs.prior_frame) return;
    // A near person's shadow: floor corners in the group's lowest rows reaching out beside the person, the
    // group's centre over them. The report (not the track) moves to the mean of the corners above them.
    for (std::size_t j = 0; j < fs.members.size() && j < fs.det_to_obj.size(); ++j) {
        const int k = fs.det_to_obj[j];
        const std::vector<int>& g = fs.members[j];
        if (k < 0 || static_cast<int>(g.size()) < params_.band_centre_min_features) continue;
        float y0 = fs.result.flow[g[0]].to.y, y1 = y0;
        for (int i : g) y0 = std::min(y0, fs.result.flow[i].to.y), y1 = std::max(y1, fs.result.flow[i].to.y);
        const float top = y1 - static_cast<float>(params_.band_centre_share) * (y1 - y0);
        cv::Point2f sum(0, 0);
        int upper = 0;
        float ux0 = std::numeric_limits<float>::infinity(), ux1 = -ux0, bx0 = ux0, bx1 = -ux0;
        for (int i : g) {
            const cv::Point2f& p = fs.result.flow[i].to;
            if (p.y < top)
                sum += p, ++upper, ux0 = std::min(ux0, p.x), ux1 = std::max(ux1, p.x);
            else
                bx0 = std::min(bx0, p.x), bx1 = std::max(bx1, p.x);
        }
        if (upper < params_.min_object_features || upper == static_cast<int>(g.size())) continue;
        // The band reaches past the upper corners' x range on a side, by band_centre_overhang x their width.
        if (std::max(bx1 - ux1, ux0 - bx0) < static_cast<float>(params_.band_centre_overhang) * (ux1 - ux0))
            continue;
        // ... and the centre stands over the band alone (beside every upper corner): a ball rolling low
        // beside a person in one group leaves the centre within the person's x range.
        TrackedObject& o = fs.result.objects[static_cast<std::size_t>(k)];
        if (params_.band_centre_beside && o.centre.x >= ux0 && o.centre.x <= ux1) continue;
        if (params_.band_centre_min_aspect > 0) {
            // ... and the band's part beside the upper corners lies flat (a shadow; a ball is as tall as
            // wide): its corners' x span at least band_centre_min_aspect x their row span.
            float ox0 = std::numeric_limits<float>::infinity(), ox1 = -ox0, oy0 = ox0, oy1 = -ox0;
            for (int i : g) {
                const cv::Point2f& p = fs.result.flow[i].to;
                if (p.y < top || (p.x >= ux0 && p.x <= ux1)) continue;
                ox0 = std::min(ox0, p.x), ox1 = std::max(ox1, p.x), oy0 = std::min(oy0, p.y),
                oy1 = std::max(oy1, p.y);
            }
            if (ox1 - ox0 < static_cast<float>(params_.band_centre_min_aspect) * (oy1 - oy0)) continue;
        }
        o.centre = sum / upper;
    }
}

void EgoMotionTracker::drop_remnants(Frame& fs) {
    if (params_.remnant_window_frames <= 0 || !fs.prior_frame) return;
    // A track shrunk to a few corners low in the box it had (remnant_window_frames): what a person gone
    // behind an occluder left on the floor (their shadow, their feet), not the person, who comes out as a
    // track of its own. Not reported while its groups stay that small.
    const int frame = fs.result.frame, window = params_.remnant_window_frames;
    auto& objs = fs.result.objects;
    std::vector<uchar> drop(objs.size(), 0);
    for (std::size_t k = 0; k < objs.size(); ++k) {
        const TrackedObject& o = objs[k];
        if (o.features <= 0) {
            const auto it = remnants_.find(o.id);
            drop[k] = it != remnants_.end() && it->second.old_size > 0;
            continue;
        }
        Remnant& r = remnants_[o.id];
        std::erase_if(r.seen, [&](const Remnant::Seen& s) { return s.frame < frame - window; });
        const auto peak = std::max_element(r.seen.begin(), r.seen.end(), [](const auto& a, const auto& b) {
            return a.features < b.features;
        });
        if (r.old_size == 0 && o.features <= params_.remnant_max_features && peak != r.seen.end() &&
            o.features < params_.remnant_max_share * peak->features &&
            o.bbox.y + 0.5 * o.bbox.height >=
                peak->box.y + (1.0 - params_.remnant_low_share) * peak->box.height &&
            std::abs(o.bbox.x + 0.5 * o.bbox.width - (peak->box.x + 0.5 * peak->box.width)) <=
                0.5 * peak->box.width)  // ... and within its columns: what it left there
            r.old_size = peak->features;
        if (r.old_size > 0 && (o.features > params_.remnant_max_features ||
                               o.features >= params_.remnant_max_share * r.old_size))
            r.old_size = 0;  // it grew back: the object itself again
        drop[k] = r.old_size > 0;
        r.seen.push_back({frame, o.features, o.bbox});
    }
    if (remnants_.size() > 64) {
        // Forget the tracks long gone (a track lives max_missed_frames without a detection).
        for (auto it = remnants_.begin(); it != remnants_.end();)
            it = it->second.seen.empty() ||
                         it->second.seen.back().frame < frame - params_.max_missed_frames - 2
                     ? remnants_.erase(it)
                     : std::next(it);
    }
    if (params_.remnant_alone)
        drop_objects(objs, fs.det_to_obj, [&](std::size_t k) { return drop[k] != 0; });
    else
        drop_still_beside_larger(objs, fs.det_to_obj, drop, params_.still_small_apart_px);
}

void EgoMotionTracker::centre_into_box(Frame& fs) {
    if (!params_.centre_in_box || !fs.prior_frame) return;
    // The Kalman centre kept inside the box of the features that placed it (centre_in_box); a coasting
    // object (no features) keeps its prediction.
    for (TrackedObject& o : fs.result.objects) {
        if (o.features <= 0 || o.bbox.width <= 0 || o.bbox.height <= 0) continue;
        o.centre.x =
            std::clamp(o.centre.x, static_cast<float>(o.bbox.x), static_cast<float>(o.bbox.br().x - 1));
        o.centre.y =
            std::clamp(o.centre.y, static_cast<float>(o.bbox.y), static_cast<float>(o.bbox.br().y - 1));
    }
}

void EgoMotionTracker::report_change_blobs(Frame& fs) {
    if (params_.change_blob_frames <= 0) return;
    if (!fs.result.objects.empty() || !fs.prior_frame) {
        // A frame that reports objects (or has no prior) is what a silent frame continues from.
        blob_boxes_.clear();
        for (const auto& o : fs.result.objects)
            if ((o.features > 0 || params_.change_blob_coasting) && o.age >= params_.change_blob_min_age)
                blob_boxes_.push_back({o.bbox, o.id});
        blob_age_ = blob_boxes_.empty() ? params_.change_blob_frames + 1 : 0;
        return;
    }
    // A silent frame within change_blob_frames of the last one that reported an object (a seen one, or
    // with change_blob_coasting a coasting one).
    if (++blob_age_ > params_.change_blob_frames || blob_boxes_.empty() || !fs.change_possible ||
        prev2_small_.size() != fs.small.size())
        return;
    // The map over the whole view at change_blob_cell_px, from the change map's inputs (this frame's and
    // the last one's: keep_previous_frames has moved that one to prev2_small_), averaged down by a whole
    // factor.
    const int f = std::max(1, params_.change_blob_cell_px / params_.change_cell_px);
    const int cell = f * params_.change_cell_px;
    cv::Mat cur = fs.small, prev = prev2_small_;
    if (f > 1) {
        const cv::Size size(std::max(1, fs.small.cols / f), std::max(1, fs.small.rows / f));
        cv::resize(fs.small, cur, size, 0, 0, cv::INTER_AREA);
        cv::resize(prev2_small_, prev, size, 0, 0, cv::INTER_AREA);
    }
    const cv::Mat map =
        change_map(cur, prev, background_, cell, params_.change_radius, params_.change_min_std);
    const cv::Mat mask = map > params_.change_blob_min;
    cv::Mat labels, stats, centroids;
    const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
    // The blob with the most movers (then the most cells) beside a last reported box: one report, the
    // object's continuation (its id).
    const int near = static_cast<int>(std::lround(params_.change_blob_near_px));
    int best = -1, best_id = 0, best_area = 0;
    std::vector<cv::Point2f> best_in;
    cv::Rect best_box;
    for (int l = 1; l < count; ++l) {
        const int area = stats.at<int>(l, cv::CC_STAT_AREA);
        if (area < params_.change_blob_min_cells) continue;
        const cv::Rect box(
            stats.at<int>(l, cv::CC_STAT_LEFT) * cell, stats.at<int>(l, cv::CC_STAT_TOP) * cell,
            stats.at<int>(l, cv::CC_STAT_WIDTH) * cell, stats.at<int>(l, cv::CC_STAT_HEIGHT) * cell);
        const cv::Rect grown(box.x - near, box.y - near, box.width + 2 * near, box.height + 2 * near);
        int id = 0;
        for (const auto& [b, bid] : blob_boxes_)
            if ((b & grown).area() > 0) id = bid;
        if (id == 0) continue;
        std::vector<cv::Point2f> in;
        for (int i : fs.movers)
            if (box.contains(fs.to[i])) in.push_back(fs.to[i]);
        if (static_cast<int>(in.size()) < params_.change_blob_min_movers) continue;
        const int n = static_cast<int>(in.size());
        if (best < 0 || n > static_cast<int>(best_in.size()) ||
            (n == static_cast<int>(best_in.size()) && area > best_area))
            best = l, best_id = id, best_area = area, best_in = std::move(in), best_box = box;
    }
    if (best < 0) return;
    TrackedObject o;
    o.id = best_id;
    o.bbox = best_box;
    o.features = static_cast<int>(best_in.size());
    o.age = blob_age_;
    if (!best_in.empty()) {
        // The movers' median: the blob may reach onto a wall edge beside the mover.
        std::vector<float> xs, ys;
        for (const auto& p : best_in) xs.push_back(p.x), ys.push_back(p.y);
        std::nth_element(xs.begin(), xs.begin() + xs.size() / 2, xs.end());
        std::nth_element(ys.begin(), ys.begin() + ys.size() / 2, ys.end());
        o.centre = {xs[xs.size() / 2], ys[ys.size() / 2]};
    } else {
        o.centre = {static_cast<float>((centroids.at<double>(best, 0) + 0.5) * cell),
                    static_cast<float>((centroids.at<double>(best, 1) + 0.5) * cell)};
    }
    fs.result.objects.push_back(o);
}

TrackResult EgoMotionTracker::process(const cv::Mat& frame) {
    const auto t0 = std::chrono::steady_clock::now();
    Frame fs(frame);
    fs.result.frame = frame_++;
    diag_.clear();
    fs.grey = to_grey(frame);
    if (fs.grey.empty()) {
        klt_.reset();
        streak_.clear();
        last_mover_.clear();
        history_.clear();
        prev_small_.release();
        prev2_small_.release();
        prev_grey_.release();
        blob_boxes_.clear();
    } else {
        track_flow(fs);
        fit_frame_background(fs);
        if (params_.change_min_share > 0 || params_.change_full_frame) make_change(fs, {});
        if (background_.valid) {
            compute_residuals(fs);
            select_movers(fs);
            find_expanding(fs);
            record_corners(fs);
            group_movers(fs);
            split_groups(fs);
            detect_groups(fs);
            if (params_.carry_members > 0) {
                carry_groups(fs);
                own_split(fs);
                change_split(fs);
                motion_split(fs);
                floor_split(fs);
                x_aspect_split(fs);
                upright_centre(fs);
                carried_detections(fs);
            }
        }
        history_ = std::move(fs.history);
        small_boxes_ = std::move(fs.small_boxes);
        still_small_change(fs);
        keep_previous_frames(fs);
    }
    if (params_.shadow_max_achromatic < 1.0 && frame.type() == CV_8UC3) frame.copyTo(prev_frame_);
    // The groups' boxes (before carry_members changes the detections: the corners it tops up stay those
    // of the groups).
    last_boxes_ = std::move(fs.group_boxes);
    associate(fs);
    note_own_groups(fs);
    fs.prior_frame = has_rotation_prior_ && !fs.grey.empty() && background_.valid &&
                     (params_.gyro_weight > 0 || params_.gyro_pitch_weight > 0);
    if (params_.carry_members > 0) update_members(fs);
    drop_coasting(fs);
    drop_still_small(fs);
    drop_still_slow(fs);
    drop_feet(fs);
    drop_below_part(fs);
    centre_above_band(fs);
    centre_into_box(fs);
    drop_remnants(fs);
    report_change_blobs(fs);
    for (std::size_t j = 0; j < fs.members.size(); ++j) {
        for (int i : fs.members[j]) {
            fs.result.flow[i].cluster = fs.det_to_obj[j];
            fs.result.flow[i].object = fs.det_to_obj[j] >= 0;
        }
    }
    fs.result.moving_object = !fs.result.objects.empty();
    has_rotation_prior_ = false;  // the prior was for this frame only
    fs.result.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return std::move(fs.result);
}

}  // namespace ers::tracking
