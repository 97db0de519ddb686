#include "recognition/obstacle_recognizer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <mutex>
#include <opencv2/imgproc.hpp>

#include "recognition/aligned_view.hpp"
#include "recognition/cascade_evaluator.hpp"
#include "recognition/cascade_xml.hpp"
#include "recognition/model_bundle.hpp"
#include "recognition/side_steps.hpp"
#include "recognition/training_samples.hpp"

namespace ers::recognition {

Json to_json(const Recognition& r) {
    Json o = Json::object();
    o["ms"] = r.ms;
    o["detected"] = r.detected;
    o["roi"] = r.detected ? Json::array({r.roi.x, r.roi.y, r.roi.width, r.roi.height}) : Json();
    o["class"] = to_string(r.cls);
    o["climbable"] = r.climbable;
    o["score"] = r.score;
    return o;
}

Json RecognizerParams::to_json() const {
    Json o = Json::object();
    o["scale_factor"] = scale_factor;
    o["min_neighbors"] = min_neighbors;
    o["min_size_px"] = min_size_px;
    o["max_size_px"] = max_size_px;
    o["reference_height"] = reference_height;
    o["min_centre_row_px"] = min_centre_row_px;
    o["gate_distance_m"] = gate_distance_m;
    o["gate_box_fraction"] = gate_box_fraction;
    o["contrast"] = contrast;
    o["level_step"] = level_step;
    o["level_step_min_px"] = level_step_min_px;
    o["level_phases"] = level_phases;
    o["level_thin_fine"] = level_thin_fine;
    o["band_min_u"] = band_min_u;
    o["band_max_u"] = band_max_u;
    o["track_every"] = track_every;
    o["track_margin"] = track_margin;
    o["track_scale"] = track_scale;
    o["classify_votes"] = classify_votes;
    o["verifier_votes"] = verifier_votes;
    o["classify_scale"] = classify_scale;
    if (!widen_votes.empty()) {
        Json w = Json::array();
        for (double v : widen_votes) w.push_back(v);
        o["widen_votes"] = w;
    }
    if (second_look_widen > 0) {
        o["second_look_widen"] = second_look_widen;
        o["second_look_margin"] = second_look_margin;
    }
    if (evidence_frames > 0) {
        o["evidence_frames"] = evidence_frames;
        o["evidence_start_margin"] = evidence_start_margin;
    }
    if (verifier_frames > 0) {
        o["verifier_frames"] = verifier_frames;
        o["verifier_frames_margin"] = verifier_frames_margin;
        if (!verifier_frames_walls) o["verifier_frames_walls"] = false;
    }
    if (drift_frames > 0) {
        o["drift_frames"] = drift_frames;
        o["drift_px"] = drift_px;
        o["drift_margin"] = drift_margin;
    }
    if (horizon_wall_step > 0) o["horizon_wall_step"] = horizon_wall_step;
    if (place_margin > 0) {
        o["place_margin"] = place_margin;
        if (std::isfinite(place_wall_margin)) o["place_wall_margin"] = place_wall_margin;
        o["place_above"] = place_above;
        o["place_below"] = place_below;
    }
    if (view_weight > 0) {
        o["view_weight"] = view_weight;
        o["view_threshold"] = view_threshold;
    }
    if (view_weight > 0 || outline_stairs > 0 || outline_slope > 0) {
        o["view_down"] = view_down;
        o["view_up"] = view_up;
        o["view_side"] = view_side;
    }
    if (outline_stairs > 0) o["outline_stairs"] = outline_stairs;
    if (outline_slope > 0) o["outline_slope"] = outline_slope;
    if (outline_stairs_floor > 0) o["outline_stairs_floor"] = outline_stairs_floor;
    if (view_stairs_outline > 0) o["view_stairs_outline"] = view_stairs_outline;
    if (outline_stairs_view > 0) o["outline_stairs_view"] = outline_stairs_view;
    if (stepped_stairs > 0) {
        o["stepped_stairs"] = stepped_stairs;
        o["stepped_stairs_view"] = stepped_stairs_view;
        o["stepped_stairs_floor"] = stepped_stairs_floor;
    }
    if (straight_slope > 0) {
        o["straight_slope"] = straight_slope;
        o["straight_slope_view"] = straight_slope_view;
    }
    if (outline_consensus) o["outline_consensus"] = true;
    if (!outline_search().is_default()) {
        o["outline_columns_share"] = outline_columns_share;
        o["outline_columns_bridge"] = outline_columns_bridge;
    }
    if (fallback_neighbors > 0) {
        o["fallback_neighbors"] = fallback_neighbors;
        o["fallback_min_side_px"] = fallback_min_side_px;
        o["fallback_margin"] = fallback_margin;
        o["fallback_wall_margin"] = fallback_wall_margin;
        if (fallback_sure_margin > 0) {
            o["fallback_sure_margin"] = fallback_sure_margin;
            o["fallback_sure_wall_margin"] = fallback_sure_wall_margin;
        }
    }
    if (wall_memory_frames > 0) {
        o["wall_memory_frames"] = wall_memory_frames;
        o["wall_memory_count"] = wall_memory_count;
        o["wall_memory_iou"] = wall_memory_iou;
        o["wall_memory_margin"] = wall_memory_margin;
        o["wall_memory_wall_margin"] = wall_memory_wall_margin;
    }
    return o;
}

RecognizerParams RecognizerParams::from_json(const Json& j) {
    RecognizerParams p;
    if (!j.is_object()) return p;
    p.scale_factor = j.at("scale_factor").as_number(p.scale_factor);
    p.min_neighbors = static_cast<int>(j.at("min_neighbors").as_number(p.min_neighbors));
    p.min_size_px = static_cast<int>(j.at("min_size_px").as_number(p.min_size_px));
    p.max_size_px = static_cast<int>(j.at("max_size_px").as_number(p.max_size_px));
    p.reference_height = static_cast<int>(j.at("reference_height").as_number(p.reference_height));
    p.min_centre_row_px = static_cast<int>(j.at("min_centre_row_px").as_number(p.min_centre_row_px));
    p.gate_distance_m = j.at("gate_distance_m").as_number(p.gate_distance_m);
    p.gate_box_fraction = j.at("gate_box_fraction").as_number(p.gate_box_fraction);
    if (j.at("contrast").is_string()) p.contrast = j.at("contrast").as_string();
    p.level_step = static_cast<int>(j.at("level_step").as_number(p.level_step));
    p.level_step_min_px = static_cast<int>(j.at("level_step_min_px").as_number(p.level_step_min_px));
    p.level_phases = static_cast<int>(j.at("level_phases").as_number(p.level_phases));
    if (j.at("level_thin_fine").is_bool()) p.level_thin_fine = j.at("level_thin_fine").as_bool();
    p.band_min_u = j.at("band_min_u").as_number(p.band_min_u);
    p.band_max_u = j.at("band_max_u").as_number(p.band_max_u);
    p.track_every = static_cast<int>(j.at("track_every").as_number(p.track_every));
    p.track_margin = j.at("track_margin").as_number(p.track_margin);
    p.track_scale = j.at("track_scale").as_number(p.track_scale);
    p.classify_votes = static_cast<int>(j.at("classify_votes").as_number(p.classify_votes));
    p.verifier_votes = static_cast<int>(j.at("verifier_votes").as_number(p.verifier_votes));
    p.classify_scale = j.at("classify_scale").as_number(p.classify_scale);
    if (!(p.classify_scale > 0)) p.classify_scale = 1.0;
    if (const Json& w = j.at("widen_votes"); w.is_array())
        for (std::size_t i = 0; i < w.size(); ++i)
            if (const double v = w[i].as_number(0.0); v >= 1.0 && v <= 4.0) p.widen_votes.push_back(v);
    p.second_look_widen = j.at("second_look_widen").as_number(p.second_look_widen);
    if (!(p.second_look_widen >= 1.0 && p.second_look_widen <= 4.0)) p.second_look_widen = 0.0;
    p.second_look_margin = j.at("second_look_margin").as_number(p.second_look_margin);
    p.evidence_frames = std::max(0, static_cast<int>(j.at("evidence_frames").as_number(p.evidence_frames)));
    p.evidence_start_margin = j.at("evidence_start_margin").as_number(p.evidence_start_margin);
    p.verifier_frames = std::max(0, static_cast<int>(j.at("verifier_frames").as_number(p.verifier_frames)));
    p.verifier_frames_margin = j.at("verifier_frames_margin").as_number(p.verifier_frames_margin);
    if (j.at("verifier_frames_walls").is_bool())
        p.verifier_frames_walls = j.at("verifier_frames_walls").as_bool();
    p.drift_frames = std::max(0, static_cast<int>(j.at("drift_frames").as_number(p.drift_frames)));
    p.drift_px = j.at("drift_px").as_number(p.drift_px);
    p.drift_margin = j.at("drift_margin").as_number(p.drift_margin);
    p.horizon_wall_step = std::max(0.0, j.at("horizon_wall_step").as_number(p.horizon_wall_step));
    p.place_margin = std::max(0.0, j.at("place_margin").as_number(p.place_margin));
    p.place_wall_margin = j.at("place_wall_margin").as_number(p.place_wall_margin);
    p.place_above = j.at("place_above").as_number(p.place_above);
    p.place_below = j.at("place_below").as_number(p.place_below);
    p.view_weight = std::max(0.0, j.at("view_weight").as_number(p.view_weight));
    p.view_threshold = j.at("view_threshold").as_number(p.view_threshold);
    p.view_down = std::clamp(j.at("view_down").as_number(p.view_down), 0.0, 2.0);
    p.view_up = std::clamp(j.at("view_up").as_number(p.view_up), 0.0, 2.0);
    p.view_side = std::clamp(j.at("view_side").as_number(p.view_side), 0.0, 2.0);
    p.outline_stairs = std::max(0.0, j.at("outline_stairs").as_number(p.outline_stairs));
    p.outline_slope = std::max(0.0, j.at("outline_slope").as_number(p.outline_slope));
    p.outline_stairs_floor = std::max(0.0, j.at("outline_stairs_floor").as_number(p.outline_stairs_floor));
    p.view_stairs_outline = std::max(0.0, j.at("view_stairs_outline").as_number(p.view_stairs_outline));
    p.outline_stairs_view = std::max(0.0, j.at("outline_stairs_view").as_number(p.outline_stairs_view));
    p.straight_slope = std::max(0.0, j.at("straight_slope").as_number(p.straight_slope));
    p.straight_slope_view = std::max(0.0, j.at("straight_slope_view").as_number(p.straight_slope_view));
    p.stepped_stairs = std::max(0.0, j.at("stepped_stairs").as_number(p.stepped_stairs));
    p.stepped_stairs_view = std::max(0.0, j.at("stepped_stairs_view").as_number(p.stepped_stairs_view));
    p.stepped_stairs_floor = std::max(0.0, j.at("stepped_stairs_floor").as_number(p.stepped_stairs_floor));
    if (j.at("outline_consensus").is_bool()) p.outline_consensus = j.at("outline_consensus").as_bool();
    p.outline_columns_share =
        std::clamp(j.at("outline_columns_share").as_number(p.outline_columns_share), 0.01, 1.0);
    p.outline_columns_bridge =
        std::clamp(j.at("outline_columns_bridge").as_number(p.outline_columns_bridge), 0.0, 1.0);
    p.fallback_neighbors = std::max(0, static_cast<int>(j.at("fallback_neighbors").as_number(0)));
    p.fallback_min_side_px = std::max(0, static_cast<int>(j.at("fallback_min_side_px").as_number(0)));
    p.fallback_margin = j.at("fallback_margin").as_number(p.fallback_margin);
    p.fallback_wall_margin = j.at("fallback_wall_margin").as_number(p.fallback_wall_margin);
    p.fallback_sure_margin = std::max(0.0, j.at("fallback_sure_margin").as_number(0));
    p.fallback_sure_wall_margin = j.at("fallback_sure_wall_margin").as_number(p.fallback_sure_wall_margin);
    p.wall_memory_frames = std::max(0, static_cast<int>(j.at("wall_memory_frames").as_number(0)));
    p.wall_memory_count =
        std::max(1, static_cast<int>(j.at("wall_memory_count").as_number(p.wall_memory_count)));
    p.wall_memory_iou = j.at("wall_memory_iou").as_number(p.wall_memory_iou);
    p.wall_memory_margin = j.at("wall_memory_margin").as_number(p.wall_memory_margin);
    p.wall_memory_wall_margin = j.at("wall_memory_wall_margin").as_number(p.wall_memory_wall_margin);
    return p;
}

namespace {
// The own evaluator's buffers (one level's integral images, the hits of one scan).
struct OwnCascadeWork {
    CascadeLevel level;
    std::vector<cv::Point> hits;
};
struct OwnCascade {
    const CascadeEvaluator* ev = nullptr;
    OwnCascadeWork* work = nullptr;
};
}  // namespace

struct ObstacleRecognizer::Impl {
    ModelBundle bundle;
    RecognizerParams params;
    bool use_verifier = true;
    SvmMargin verifier;               // bundle.verifier's predict(RAW_OUTPUT), bit for bit
    SvmMargin view;                   // session 22: bundle.view_decider's, likewise
    mutable std::mutex detect_mutex;  // guards bundle.cascade (detectMultiScale is not reentrant)
    // The cascade's own evaluator (session 11): the same raw windows as detectMultiScale, several at once.
    // Used by the searches only with ERS_CASCADE=own: issue 4 asks for OpenCV's detection, so
    // detectMultiScale is the default and this is the measured opt-in.
    CascadeEvaluator own;
    bool use_own = false;
    mutable OwnCascadeWork own_work;  // under detect_mutex
};

ObstacleRecognizer::ObstacleRecognizer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ObstacleRecognizer::ObstacleRecognizer(ObstacleRecognizer&&) noexcept = default;
ObstacleRecognizer& ObstacleRecognizer::operator=(ObstacleRecognizer&&) noexcept = default;
ObstacleRecognizer::~ObstacleRecognizer() = default;

Result<ObstacleRecognizer> ObstacleRecognizer::load(const std::string& bundle_dir,
                                                    const std::optional<RecognizerParams>& params) {
    auto bundle = ModelBundle::load(bundle_dir);
    if (!bundle) return bundle.error();
    auto impl = std::make_unique<Impl>();
    impl->bundle = std::move(*bundle);
    if (!impl->bundle.verifier.empty()) impl->verifier = SvmMargin(impl->bundle.verifier);
    if (!impl->bundle.view_decider.empty()) impl->view = SvmMargin(impl->bundle.view_decider);
    impl->params = params ? *params : RecognizerParams::from_json(impl->bundle.manifest.at("detection"));
    const char* which = std::getenv("ERS_CASCADE");
    if (which && std::string(which) == "own") {
        if (auto haar = read_cascade_xml(bundle_path(bundle_dir, bundle_file::kCascade));
            haar && haar->window == impl->bundle.cascade.getOriginalWindowSize()) {
            impl->own = CascadeEvaluator(*haar);
            impl->use_own = !impl->own.empty();
        }
    }
    return ObstacleRecognizer(std::move(impl));
}

namespace {
cv::Mat to_grey(const cv::Mat& frame) {
    if (frame.channels() == 1) return frame;
    cv::Mat g;
    cv::cvtColor(frame, g, frame.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
    return g;
}
}  // namespace

double floor_row_px(const CameraIntrinsics& K, const CameraPose& pose, double distance_m) {
    if (!(distance_m > 0) || !(pose.position.z() > 0)) return NAN;
    CameraPose heading = pose;  // the floor below the camera, looking along +x
    heading.position = Eigen::Vector3d(0.0, 0.0, pose.position.z());
    heading.yaw = 0.0;
    auto project = [&](double y, cv::Point2d& px) {
        const Eigen::Vector3d c = heading.world_to_camera(Eigen::Vector3d(distance_m, y, 0.0));
        if (!(c.z() > 1e-6)) return false;
        px = K.project(c);
        return true;
    };
    cv::Point2d a, b;  // two points of the floor line x = distance_m
    if (!project(-0.5, a) || !project(0.5, b)) return NAN;
    if (std::abs(b.x - a.x) < 1e-9) return std::min(a.y, b.y);
    const double slope = (b.y - a.y) / (b.x - a.x);
    const double v_left = a.y + slope * (0.0 - a.x);
    const double v_right = a.y + slope * (K.width - a.x);
    return std::min(v_left, v_right);
}

double base_row_gate(const RecognizerParams& params, cv::Size frame, const CameraView& view) {
    if (!(params.gate_distance_m > 0) || frame.height <= 0 || view.intrinsics.height <= 0) return -1.0;
    const double v = floor_row_px(view.intrinsics, view.pose, params.gate_distance_m);
    if (!std::isfinite(v)) return -1.0;
    return v * frame.height / view.intrinsics.height;
}

void group_rectangles(std::vector<cv::Rect>& rects, std::vector<int>& weights, int group_threshold,
                      double eps) {
    // OpenCV 4.6 objdetect/src/cascadedetect.cpp groupRectangles(rectList, groupThreshold, eps, &weights, 0).
    if (group_threshold <= 0 || rects.empty()) {
        weights.assign(rects.size(), 1);
        return;
    }
    const int n = static_cast<int>(rects.size());
    const cv::SimilarRects similar(eps);
    // The components of the "similar" graph (cv::partition's), pairs found through the x order: similar
    // rects have |x1 - x2| <= eps (min w + min h) / 2 <= eps (w1 + h1) / 2.
    std::vector<int> parent(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) parent[static_cast<std::size_t>(i)] = i;
    auto find = [&](int i) {
        while (parent[static_cast<std::size_t>(i)] != i) {
            parent[static_cast<std::size_t>(i)] =
                parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
            i = parent[static_cast<std::size_t>(i)];
        }
        return i;
    };
    std::vector<int> order(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = i;
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        return rects[static_cast<std::size_t>(a)].x < rects[static_cast<std::size_t>(b)].x;
    });
    std::vector<cv::Rect> sorted(static_cast<std::size_t>(n));  // rects in x order, contiguous
    int max_side = 0;
    for (int a = 0; a < n; ++a) {
        const cv::Rect& r = rects[static_cast<std::size_t>(order[static_cast<std::size_t>(a)])];
        sorted[static_cast<std::size_t>(a)] = r;
        max_side = std::max({max_side, std::abs(r.width), std::abs(r.height)});
    }
    // SimilarRects on integers: delta = eps * (min w + min h) * 0.5 and every difference is an integer d, so
    // |d| <= delta exactly when |d| <= floor(delta), tabulated per min w + min h (the same double product).
    const bool tabulate = max_side < 4096 && std::isfinite(eps);
    std::vector<int> floor_delta;
    if (tabulate) {
        floor_delta.resize(static_cast<std::size_t>(2 * max_side + 1));
        for (std::size_t k = 0; k < floor_delta.size(); ++k)
            floor_delta[k] = static_cast<int>(std::floor(eps * static_cast<int>(k) * 0.5));
    }
    for (int a = 0; a < n; ++a) {
        const cv::Rect ri = sorted[static_cast<std::size_t>(a)];
        const double reach = ri.x + eps * (ri.width + ri.height) * 0.5;
        // rj.x > reach for an integer rj.x is rj.x > floor(reach).
        const int reach_px = std::isfinite(reach) && std::abs(reach) < 1e9
                                 ? static_cast<int>(std::floor(reach))
                             : reach > 0 ? std::numeric_limits<int>::max()
                                         : std::numeric_limits<int>::min();
        int root_a = -1;  // find(order[a]), kept up to date through this a's unions
        for (int b = a + 1; b < n; ++b) {
            const cv::Rect& rj = sorted[static_cast<std::size_t>(b)];
            if (rj.x > reach_px) break;
            bool sim = false;
            const int mw = std::min(ri.width, rj.width), mh = std::min(ri.height, rj.height);
            if (tabulate && mw >= 0 && mh >= 0) {
                const int d = floor_delta[static_cast<std::size_t>(mw + mh)];
                sim = std::abs(ri.x - rj.x) <= d && std::abs(ri.y - rj.y) <= d &&
                      std::abs(ri.x + ri.width - rj.x - rj.width) <= d &&
                      std::abs(ri.y + ri.height - rj.y - rj.height) <= d;
            } else {
                sim = similar(ri, rj);
            }
            if (!sim) continue;
            if (root_a < 0) root_a = find(order[static_cast<std::size_t>(a)]);
            const int y = find(order[static_cast<std::size_t>(b)]);
            if (root_a != y) {
                parent[static_cast<std::size_t>(std::max(root_a, y))] = std::min(root_a, y);
                root_a = std::min(root_a, y);
            }
        }
    }
    // Classes numbered by first appearance in index order (partition's final pass).
    std::vector<int> label_of_root(static_cast<std::size_t>(n), -1), labels(static_cast<std::size_t>(n));
    int nclasses = 0;
    for (int i = 0; i < n; ++i) {
        int& l = label_of_root[static_cast<std::size_t>(find(i))];
        if (l < 0) l = nclasses++;
        labels[static_cast<std::size_t>(i)] = l;
    }
    std::vector<cv::Rect> rrects(static_cast<std::size_t>(nclasses));
    std::vector<int> rweights(static_cast<std::size_t>(nclasses), 0);
    for (int i = 0; i < n; ++i) {
        const auto c = static_cast<std::size_t>(labels[static_cast<std::size_t>(i)]);
        const cv::Rect& r = rects[static_cast<std::size_t>(i)];
        rrects[c].x += r.x;
        rrects[c].y += r.y;
        rrects[c].width += r.width;
        rrects[c].height += r.height;
        rweights[c]++;
    }
    for (int i = 0; i < nclasses; ++i) {
        const cv::Rect r = rrects[static_cast<std::size_t>(i)];
        const float s = 1.f / static_cast<float>(rweights[static_cast<std::size_t>(i)]);
        rrects[static_cast<std::size_t>(i)] =
            cv::Rect(cv::saturate_cast<int>(static_cast<float>(r.x) * s),
                     cv::saturate_cast<int>(static_cast<float>(r.y) * s),
                     cv::saturate_cast<int>(static_cast<float>(r.width) * s),
                     cv::saturate_cast<int>(static_cast<float>(r.height) * s));
    }
    rects.clear();
    weights.clear();
    for (int i = 0; i < nclasses; ++i) {
        const cv::Rect r1 = rrects[static_cast<std::size_t>(i)];
        const int n1 = rweights[static_cast<std::size_t>(i)];
        if (n1 <= group_threshold) continue;
        // Drop small rectangles inside large ones.
        int j = 0;
        for (; j < nclasses; ++j) {
            const int n2 = rweights[static_cast<std::size_t>(j)];
            if (j == i || n2 <= group_threshold) continue;
            const cv::Rect r2 = rrects[static_cast<std::size_t>(j)];
            const int dx = cv::saturate_cast<int>(r2.width * eps);
            const int dy = cv::saturate_cast<int>(r2.height * eps);
            if (r1.x >= r2.x - dx && r1.y >= r2.y - dy && r1.x + r1.width <= r2.x + r2.width + dx &&
                r1.y + r1.height <= r2.y + r2.height + dy && (n2 > std::max(3, n1) || n1 < 3))
                break;
        }
        if (j == nclasses) {
            rects.push_back(r1);
            weights.push_back(n1);
        }
    }
}

namespace {
// detectMultiScale with params.level_step and the horizon band (see RecognizerParams; horizon in pixels of
// `img`, NaN: no band): grouped boxes and their raw-window counts.
void search_cascade(cv::CascadeClassifier& cascade, const cv::Mat& img, const RecognizerParams& p,
                    int min_side, int max_side, int step_min_side, double horizon,
                    std::vector<cv::Rect>& boxes, std::vector<int>& neighbours, const OwnCascade* own,
                    std::vector<cv::Rect>* raw_out = nullptr) {
    const double sf = std::max(1.01, p.scale_factor);
    const int min_neighbors = std::max(0, p.min_neighbors);
    const bool band = std::isfinite(horizon) && (p.band_min_u != 0.0 || p.band_max_u != 0.0);
    if (p.level_step != 2 && !band && own) {
        // detectMultiScale: its raw windows, grouped, then clipObjects (boxes cut to the image, empty
        // dropped).
        boxes = cascade_detect_raw(*own->ev, img, sf, cv::Size(min_side, min_side),
                                   cv::Size(max_side, max_side), own->ev->isa());
        if (raw_out) *raw_out = boxes;
        group_rectangles(boxes, neighbours, min_neighbors, 0.2);
        const cv::Rect image(0, 0, img.cols, img.rows);
        std::size_t j = 0;
        for (std::size_t i = 0; i < boxes.size(); ++i) {
            const cv::Rect r = boxes[i] & image;
            if (r.area() <= 0) continue;
            boxes[j] = r;
            neighbours[j] = neighbours[i];
            ++j;
        }
        boxes.resize(j);
        neighbours.resize(j);
        return;
    }
    if (p.level_step != 2 && !band) {
        cascade.detectMultiScale(img, boxes, neighbours, sf, min_neighbors, 0, cv::Size(min_side, min_side),
                                 cv::Size(max_side, max_side));
        // The fallback's raw windows (0 neighbours: ungrouped, clipped) from a second search, only when no
        // group was found at all (the boxes above stay detectMultiScale's own).
        if (raw_out && boxes.empty())
            cascade.detectMultiScale(img, *raw_out, sf, 0, 0, cv::Size(min_side, min_side),
                                     cv::Size(max_side, max_side));
        return;
    }
    // The levels OpenCV would search (CascadeClassifierImpl::detectMultiScaleNoGrouping): factors sf^i
    // whose window fits the image and lies within [min_side, max_side]; its grid step is 1 from a
    // (float) factor of 2 up, 2 below. Each level is searched alone here.
    const cv::Size win = cascade.getOriginalWindowSize();
    double below2 = 1.0;  // the largest sf^i below 2
    while (static_cast<float>(below2 * sf) < 2.0f) below2 *= sf;
    std::vector<cv::Rect> raw, level;
    for (double f = 1.0;; f *= sf) {
        const cv::Size ws(cvRound(win.width * f), cvRound(win.height * f));
        if (ws.width > img.cols || ws.height > img.rows) break;
        if (max_side > 0 && (ws.width > max_side || ws.height > max_side)) break;
        if (ws.width < min_side || ws.height < min_side) continue;
        // level_step 2: this level's own image (OpenCV's: the frame resized to cvRound(size / f), linear),
        // searched at scale 1, where OpenCV's grid step is 2 level pixels; level_phases 2 adds the grid
        // shifted by (1, 1) (a checkerboard: half of OpenCV's windows), 4 all four shifts.
        const bool coarse = p.level_step == 2 && static_cast<float>(f) >= 2.0f && ws.width >= step_min_side;
        // OpenCV keeps the level's factor as a float (its level size, grid and raw boxes come from it) and
        // resizes with INTER_LINEAR_EXACT (FeatureEvaluator::setImage).
        const float sc = static_cast<float>(f);
        const double q = coarse ? sc : 1.0;  // searched image pixels -> img pixels
        const double fl = f / q;             // the level's scale to the image searched
        cv::Mat src = img;
        if (coarse)
            cv::resize(img, src, cv::Size(cvRound(img.cols / sc), cvRound(img.rows / sc)), 0, 0,
                       cv::INTER_LINEAR_EXACT);
        const cv::Size side(cvRound(win.width * fl), cvRound(win.height * fl));
        // The rows whose windows have their bottom within the band: top y in [lo, hi] (pixels of src).
        int r0 = 0, r1 = src.rows;
        if (band) {
            const double h = horizon / q, s = side.height;
            const double lo = p.band_min_u != 0.0 ? h + (p.band_min_u - 1.0) * s : -1e9;
            const double hi = p.band_max_u != 0.0 ? h + (p.band_max_u - 1.0) * s : 1e9;
            if (hi < 0 || lo > src.rows - s) continue;
            // Start on the level's own grid (step 1 or 2 level pixels = fl or 2 fl image rows).
            const double grid = (static_cast<float>(fl) >= 2.0f ? 1.0 : 2.0) * fl;
            r0 = std::max(0, static_cast<int>(std::floor(std::max(0.0, lo) / grid) * grid));
            r1 = std::min(src.rows, static_cast<int>(std::ceil(hi + s)) + 2);
            if (r1 - r0 < side.height + 1) continue;
        }
        static const cv::Point kPhases[] = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};
        const int phases = coarse ? std::clamp(p.level_phases, 1, 4) : 1;
        for (int ph = 0; ph < phases; ++ph) {
            const cv::Point o = kPhases[ph];
            if (src.cols - o.x < side.width + 1 || r1 - r0 - o.y < side.height + 1) continue;
            const cv::Mat crop = src(cv::Rect(o.x, r0 + o.y, src.cols - o.x, r1 - r0 - o.y));
            if (own) {
                // detectMultiScale(crop, sf, 0 neighbours, side, side): its raw windows, then clipObjects.
                level = cascade_detect_raw(*own->ev, crop, sf, side, side, own->ev->isa());
                std::erase_if(level, [&](cv::Rect& b) {
                    b &= cv::Rect(0, 0, crop.cols, crop.rows);
                    return b.area() <= 0;
                });
            } else {
                cascade.detectMultiScale(crop, level, sf, 0, 0, side, side);
            }
            for (const cv::Rect& b : level)
                raw.emplace_back(cvRound((b.x + o.x) * q), cvRound((b.y + r0 + o.y) * q),
                                 cvRound(b.width * q), cvRound(b.height * q));
        }
    }
    if (raw_out) *raw_out = raw;
    group_rectangles(raw, neighbours, min_neighbors, 0.2);  // detectMultiScale's GROUP_EPS
    boxes = std::move(raw);
}

// detectMultiScale's windows of `img` that lie inside `region` with sides in [side_lo, side_hi] (pixels of
// img), found level by level on crops of OpenCV's own level images and grouped as detectMultiScale groups
// them: the temporal search (detect_obstacles with a SearchRegion) and params.level_step (a coarse level:
// one of scale >= 2 and side >= step_min_side searched on every second level pixel, in level_phases
// shifts of that grid).
void search_around(cv::CascadeClassifier& cascade, const cv::Mat& img, const RecognizerParams& p,
                   int min_side, int max_side, const cv::Rect2d& region, double side_lo, double side_hi,
                   int step_min_side, std::vector<cv::Rect>& boxes, std::vector<int>& neighbours,
                   OwnCascade* own, std::vector<cv::Rect>* raw_out = nullptr) {
    const double sf = std::max(1.01, p.scale_factor);
    const cv::Size win = cascade.getOriginalWindowSize();
    const cv::Size max_win = max_side > 0 ? cv::Size(max_side, max_side) : img.size();
    const cv::Rect image(0, 0, img.cols, img.rows);
    std::vector<cv::Rect> raw, hits;
    cv::Mat level, up;
    // The levels of CascadeClassifierImpl::detectMultiScaleNoGrouping: factors sf^i (kept as float) whose
    // window fits the image and lies within [min_side, max_side].
    for (double factor = 1.0;; factor *= sf) {
        const cv::Size ws(cvRound(win.width * factor), cvRound(win.height * factor));
        if (ws.width > img.cols || ws.height > img.rows) break;
        if (ws.width > max_win.width || ws.height > max_win.height) break;
        if (ws.width < min_side || ws.height < min_side) continue;
        const float sc = static_cast<float>(factor);
        // OpenCV's raw box of level position (x, y): (cvRound(x * sc), cvRound(y * sc)) and this size.
        const cv::Size box(cvRound(win.width * sc), cvRound(win.height * sc));
        if (box.width < side_lo || box.width > side_hi) continue;
        // Its level image (FeatureEvaluator::setImage: the image resized to round(size / sc), bit-exact
        // linear: OpenCV 4 resizes with INTER_LINEAR_EXACT, as build_pyramid does) and grid: every second
        // level pixel below scale 2, every pixel from 2 (FeatureEvaluator::ScaleData).
        const cv::Size sz(cvRound(img.cols / sc), cvRound(img.rows / sc));
        const bool coarse = p.level_step == 2 && sc >= 2 && ws.width >= step_min_side;
        const int step = sc >= 2 && !coarse ? 1 : 2;
        const int x_last = sz.width - win.width, y_last = sz.height - win.height;
        if (x_last < 0 || y_last < 0) continue;
        // The grid positions whose box lies inside the region.
        int x0 = std::max(0, static_cast<int>(std::ceil(region.x / sc)));
        int y0 = std::max(0, static_cast<int>(std::ceil(region.y / sc)));
        const int x1 =
            std::min(x_last, static_cast<int>(std::floor((region.x + region.width - box.width) / sc)));
        const int y1 =
            std::min(y_last, static_cast<int>(std::floor((region.y + region.height - box.height) / sc)));
        x0 -= x0 % step;
        y0 -= y0 % step;
        if (x0 > x1 || y0 > y1) continue;
        if (sz == img.size())
            level = img;
        else
            cv::resize(img, level, sz, 0, 0, cv::INTER_LINEAR_EXACT);
        // detectMultiScale searches a crop at scale 1 on its grid of step 2 (positions x0 + 0, 2, 4, ...;
        // x0 even); a step-1 level is searched at scale 2 in the crop enlarged twice by pixel repetition,
        // whose level image (halved again) is the crop itself, scanned at step 1. Either way OpenCV's
        // evaluator decides each window on the same pixels, and skips the position after a first-stage
        // rejection as it does in the whole level. A coarse level: step 2 in level_phases grid shifts.
        static const cv::Point kPhases[] = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};
        const int phases = coarse ? std::clamp(p.level_phases, 1, 4) : 1;
        const bool thin =
            p.level_thin_fine && p.level_step == 2 && (p.level_phases == 1 || p.level_phases == 2) && sc < 2;
        if (own) own->ev->prepare(level, step, own->work->level);
        for (int ph = 0; ph < phases; ++ph) {
            const cv::Point o = kPhases[ph];
            const int cx = x0 + o.x, cy = y0 + o.y;
            if (cx > x1 || cy > y1) continue;
            if (own) {
                // The crop's detectMultiScale, on the level's integral image: positions (cx, cy) + step k up
                // to (x1, y1), its rows cut by its stripes (one scale: the crop's own working size), the
                // windows level_thin_fine drops run through the first stage only (they decide the skip).
                const int y_end = cy + opencv_row_limit(y1 - cy + 1, step, opencv_stripes(x1 - cx + 1));
                const CascadeThin t = !thin                 ? CascadeThin::None
                                      : p.level_phases == 2 ? CascadeThin::Checker
                                                            : CascadeThin::EvenQuarter;
                std::vector<cv::Point>& found = own->work->hits;
                found.clear();
                own->ev->scan(own->work->level, cx, cy, x1, y_end - 1, t, found);
                for (const cv::Point& h : found)
                    raw.emplace_back(cvRound(static_cast<float>(h.x) * sc),
                                     cvRound(static_cast<float>(h.y) * sc), box.width, box.height);
                continue;
            }
            const cv::Mat crop = level(cv::Rect(cx, cy, x1 - cx + win.width, y1 - cy + win.height));
            if (step == 2) {
                cascade.detectMultiScale(crop, hits, sf, 0, 0, win, win);
                for (const cv::Rect& h : hits) {
                    // level_thin_fine: of a fine level's (step-2) grid the share the coarse levels keep of
                    // theirs: its checkerboard half (level_phases 2) or its even quarter (1).
                    const int gx = (cx + h.x) / 2, gy = (cy + h.y) / 2;
                    if (thin && (p.level_phases == 2 ? (gx + gy) % 2 != 0 : gx % 2 != 0 || gy % 2 != 0))
                        continue;
                    raw.emplace_back(cvRound(static_cast<float>(cx + h.x) * sc),
                                     cvRound(static_cast<float>(cy + h.y) * sc), box.width, box.height);
                }
            } else {
                cv::resize(crop, up, cv::Size(crop.cols * 2, crop.rows * 2), 0, 0, cv::INTER_NEAREST);
                cascade.detectMultiScale(up, hits, 2.0, 0, 0, win * 2, win * 2);
                for (const cv::Rect& h : hits)
                    raw.emplace_back(cvRound(static_cast<float>(cx + h.x / 2) * sc),
                                     cvRound(static_cast<float>(cy + h.y / 2) * sc), box.width, box.height);
            }
        }
    }
    if (raw_out) *raw_out = raw;
    group_rectangles(raw, neighbours, std::max(0, p.min_neighbors), 0.2);  // detectMultiScale's GROUP_EPS
    for (cv::Rect& b : raw) b &= image;  // as detectMultiScale clips its (grouped) boxes to the image
    boxes = std::move(raw);
}
}  // namespace

SearchImage search_image(const cv::Mat& frame_grey, const RecognizerParams& p) {
    SearchImage si;
    si.normalised = normalise_contrast(frame_grey, p.contrast);  // as the cascade was trained
    si.image = si.normalised;
    const int rows = frame_grey.rows;
    if (p.reference_height > 0 && rows > p.reference_height) {
        si.back = static_cast<double>(rows) / p.reference_height;
        const int cols = std::max(1, static_cast<int>(std::lround(frame_grey.cols / si.back)));
        cv::Mat resized;  // a new buffer: si.image still shares si.normalised's (or the caller's) pixels
        cv::resize(si.normalised, resized, cv::Size(cols, p.reference_height), 0, 0, cv::INTER_AREA);
        si.image = resized;
    } else if (p.reference_height > 0) {
        si.k = static_cast<double>(rows) / p.reference_height;
    }
    return si;
}

namespace {
std::vector<Detection> detect_in(cv::CascadeClassifier& cascade, const cv::Mat& frame_grey,
                                 const RecognizerParams& p, double min_base_row_px, double horizon_row_px,
                                 const SearchRegion* around, OwnCascade* own = nullptr) {
    std::vector<Detection> out;
    if (frame_grey.empty() || cascade.empty()) return out;
    const SearchImage si = search_image(frame_grey, p);
    const cv::Mat& searched = si.image;
    const double back = si.back, k = si.k;
    std::vector<cv::Rect> boxes;
    std::vector<int> neighbours;
    const int min_side = p.min_size_px > 0 ? static_cast<int>(std::lround(p.min_size_px * k)) : 0;
    const int max_side = p.max_size_px > 0 ? static_cast<int>(std::lround(p.max_size_px * k)) : 0;
    const int step_min_side = static_cast<int>(std::lround(p.level_step_min_px * k));
    const bool band = std::isfinite(horizon_row_px) && (p.band_min_u != 0.0 || p.band_max_u != 0.0);
    // Session 23: the raw windows, kept for the fallback grouping (only when it can be wanted).
    const bool fallback = p.fallback_neighbors > 0 && p.fallback_neighbors < p.min_neighbors;
    std::vector<cv::Rect> raw;
    std::vector<cv::Rect>* raw_out = fallback ? &raw : nullptr;
    if (around) {
        const cv::Rect2d region(around->region.x / back, around->region.y / back, around->region.width / back,
                                around->region.height / back);
        search_around(cascade, searched, p, min_side, max_side, region, around->min_side / back,
                      around->max_side > 0 ? around->max_side / back : 1e9, step_min_side, boxes, neighbours,
                      own, raw_out);
    } else if (p.level_step == 2 && !band) {
        search_around(cascade, searched, p, min_side, max_side,
                      cv::Rect2d(0, 0, searched.cols, searched.rows), 0.0, 1e9, step_min_side, boxes,
                      neighbours, own, raw_out);
    } else {
        search_cascade(cascade, searched, p, min_side, max_side, step_min_side, horizon_row_px / back, boxes,
                       neighbours, own, raw_out);
    }
    out.reserve(boxes.size());
    const cv::Rect frame(0, 0, frame_grey.cols, frame_grey.rows);
    const double gate = p.min_centre_row_px * k;      // searched pixels
    const double base_gate = min_base_row_px / back;  // searched pixels
    auto keep = [&](const std::vector<cv::Rect>& bs, const std::vector<int>& ns, bool fb, double min_w) {
        for (std::size_t i = 0; i < bs.size(); ++i) {
            cv::Rect b = bs[i];
            if (b.width < min_w) continue;
            if (gate > 0 && b.y + 0.5 * b.height < gate) continue;
            if (base_gate > 0 && b.y + p.gate_box_fraction * b.height < base_gate) continue;
            if (back != 1.0) {
                b = cv::Rect(static_cast<int>(std::lround(b.x * back)),
                             static_cast<int>(std::lround(b.y * back)),
                             static_cast<int>(std::lround(b.width * back)),
                             static_cast<int>(std::lround(b.height * back))) &
                    frame;
            }
            out.push_back({b, i < ns.size() ? ns[i] : 0, fb});
        }
    };
    keep(boxes, neighbours, false, 0.0);
    if (out.empty() && fallback && !raw.empty()) {
        // No group reached min_neighbors (or the gates dropped them): the same raw windows at the lower
        // threshold, large ones only, clipped as the searches clip their boxes.
        std::vector<int> fn;
        group_rectangles(raw, fn, p.fallback_neighbors, 0.2);
        const cv::Rect image(0, 0, searched.cols, searched.rows);
        for (cv::Rect& b : raw) b &= image;
        keep(raw, fn, true, std::max(1.0, p.fallback_min_side_px * k));
    }
    std::stable_sort(out.begin(), out.end(), [](const Detection& a, const Detection& b) {
        if (a.neighbours != b.neighbours) return a.neighbours > b.neighbours;
        return a.box.area() > b.box.area();
    });
    return out;
}
}  // namespace

std::vector<Detection> detect_obstacles(cv::CascadeClassifier& cascade, const cv::Mat& frame_grey,
                                        const RecognizerParams& p, double min_base_row_px,
                                        double horizon_row_px) {
    return detect_in(cascade, frame_grey, p, min_base_row_px, horizon_row_px, nullptr);
}

std::vector<Detection> detect_obstacles(cv::CascadeClassifier& cascade, const cv::Mat& frame_grey,
                                        const RecognizerParams& p, const SearchRegion& around,
                                        double min_base_row_px) {
    return detect_in(cascade, frame_grey, p, min_base_row_px, NAN, &around);
}

SearchRegion search_region_around(const cv::Rect& roi, cv::Size frame, const RecognizerParams& p) {
    (void)frame;
    SearchRegion sr;
    const double side = std::max(roi.width, roi.height);
    const double m = std::max(0.0, p.track_margin) * side;
    sr.region = cv::Rect(static_cast<int>(std::floor(roi.x - m)), static_cast<int>(std::floor(roi.y - m)),
                         static_cast<int>(std::ceil(roi.width + 2 * m)),
                         static_cast<int>(std::ceil(roi.height + 2 * m)));
    const double q = std::max(1.0, p.track_scale);
    sr.min_side = side / q;
    sr.max_side = side * q;
    return sr;
}

std::vector<Detection> ObstacleRecognizer::detect(const cv::Mat& frame) const {
    return detect_gated(frame, Gates{});
}

std::vector<Detection> ObstacleRecognizer::detect(const cv::Mat& frame, const CameraView& view) const {
    return detect_gated(frame, gates_of(frame, view));
}

ObstacleRecognizer::Gates ObstacleRecognizer::gates_of(const cv::Mat& frame, const CameraView& view) const {
    Gates g;
    g.base_row = base_row_gate(impl_->params, frame.size(), view);
    const RecognizerParams& p = impl_->params;
    if ((p.band_min_u != 0.0 || p.band_max_u != 0.0) && view.intrinsics.height > 0) {
        const double v = floor_row_px(view.intrinsics, view.pose, 1e4);  // the horizon
        if (std::isfinite(v)) g.horizon = v * frame.rows / view.intrinsics.height;
    }
    if (p.horizon_wall_step > 0 || p.place_margin > 0)
        g.line = horizon_line(view.intrinsics, view.pose, frame.size());
    return g;
}

std::vector<Detection> ObstacleRecognizer::detect_gated(const cv::Mat& frame, const Gates& gates,
                                                        const SearchRegion* around) const {
    if (frame.empty()) return {};
    cv::Mat grey = to_grey(frame);
    std::lock_guard<std::mutex> lock(impl_->detect_mutex);
    OwnCascade own{&impl_->own, &impl_->own_work};
    return detect_in(impl_->bundle.cascade, grey, impl_->params, gates.base_row, gates.horizon, around,
                     impl_->use_own ? &own : nullptr);
}

namespace {
// The Recognition of a clipped ROI (reported as `roi`) that the hierarchical SVM decided d.
Recognition recognition_of(const HierarchicalSvm::Decision& d, const cv::Rect& roi) {
    Recognition r;
    r.detected = true;
    r.roi = roi;
    r.cls = d.cls;
    r.frame_cls = d.cls;
    r.climbable = is_climbable(d.cls);
    r.score = d.score();
    r.wall_margin = d.wall_margin;
    r.stairs_margin = d.stairs_margin;
    return r;
}

// The hierarchical SVM's answer for the PCA features of a clipped ROI (reported as `roi`); the features were
// made of `box` of `frame`, over which stage 2's row-profile block (session 10) is made when it has one.
Recognition classify_features(const ModelBundle& b, const cv::Mat& features, const cv::Rect& roi,
                              const cv::Mat& frame, const cv::Rect& box) {
    return recognition_of(b.svm.predict(features, [&]() { return b.stage2_block(frame, box); }), roi);
}

// The verifier's decision value for the PCA features of an ROI (see object_margin).
double verifier_margin_of(double raw) {
    return raw > 0 ? std::max(raw, 1e-9) : -std::abs(raw);
}
double verifier_margin(const SvmMargin& verifier, const cv::Mat& features) {
    // One kernel sum: OpenCV's two-class label is the smaller one (0 = obstacle) exactly when the decision
    // value is > 0 (as HierarchicalSvm::predict reads its stages), so the label is read off the margin
    // instead of a second predict() over every support vector.
    return verifier_margin_of(verifier(features));
}
// The second look (RecognizerParams::second_look_widen): the mean verifier margin over `box` and its vote
// boxes `votes` (frame pixels, inside `image`) with the vector made at widen factor `widen`, in one margins
// call; a box outside the frame counts 0, as in the first look.
double second_look_mean(const SvmMargin& verifier, const ObstaclePca& vp, const cv::Mat& grey,
                        const cv::Rect& box, const std::vector<cv::Rect>& votes, double widen) {
    RoiVectorSpec spec = vp.spec();
    spec.shape.widen = widen;
    const cv::Rect image(0, 0, grey.cols, grey.rows);
    std::vector<cv::Mat> rows{vp.project(roi_vector(grey, box, spec))};
    for (const cv::Rect& v : votes)
        if (const cv::Rect vr = v & image; vr.area() > 0)
            rows.push_back(vp.project(roi_vector(grey, vr, spec)));
    std::vector<float> raw(rows.size());
    verifier.margins(rows, raw.data());
    double m = 0;
    for (float r : raw) m += verifier_margin_of(r);
    return m / static_cast<double>(votes.size() + 1);
}
// The verifier's decision on a first-look mean margin `m`: a rejected box (m <= 0) gets the second look
// when the parameters ask for one; returns its margin less second_look_margin when that accepts (and sets
// *second), else m. recognize() and detection_margin() both decide through this.
double with_second_look(double m, const RecognizerParams& p, const SvmMargin& verifier, const ObstaclePca& vp,
                        const cv::Mat& grey, const cv::Rect& box, const std::vector<cv::Rect>& votes,
                        bool* second) {
    *second = false;
    if (m > 0 || !(p.second_look_widen > 0)) return m;
    const double m2 =
        second_look_mean(verifier, vp, grey, box, votes, p.second_look_widen) - p.second_look_margin;
    if (!(m2 > 0)) return m;
    *second = true;
    return m2;
}
}  // namespace

Recognition ObstacleRecognizer::classify(const cv::Mat& frame, const cv::Rect& roi) const {
    const ModelBundle& b = impl_->bundle;
    const cv::Rect r = roi & cv::Rect(0, 0, frame.cols, frame.rows);
    return classify_features(b, b.pca.project(b.pca.vector_of(frame, r)), r, frame, r);
}

ObstacleClass view_rule_class(ObstacleClass voted, double box_margin, double view_margin, double weight,
                              double threshold) {
    if (!is_climbable(voted) || !(weight > 0) || view_margin == 0) return voted;
    const ObstacleClass view = view_margin > 0 ? ObstacleClass::Stairs : ObstacleClass::Slope;
    if (view == voted) return voted;
    const double side = view_margin > 0 ? 1.0 : -1.0;  // box_margin on the view's side helps it
    return weight * std::abs(view_margin) + side * box_margin > threshold ? view : voted;
}

ObstacleClass view_stairs_gate(ObstacleClass voted, ObstacleClass ruled, double cue, double min_cue) {
    const bool to_stairs = voted == ObstacleClass::Slope && ruled == ObstacleClass::Stairs;
    return to_stairs && min_cue > 0 && cue > 0 && cue < min_cue ? voted : ruled;
}

bool ObstacleRecognizer::has_view_rule() const {
    return impl_->params.view_weight > 0 && !impl_->view.empty();
}

bool ObstacleRecognizer::has_view_decider() const {
    return !impl_->view.empty();
}

double ObstacleRecognizer::view_margin(const cv::Mat& frame, const cv::Rect& box, double down, double up,
                                       double side) const {
    if (impl_->view.empty()) return 0.0;
    const cv::Rect region = view_region(box, frame.size(), down, up, side);
    if (region.area() <= 0) return 0.0;
    const cv::Mat f = impl_->bundle.pca.stairs_view_features(frame, region);
    return f.empty() ? 0.0 : static_cast<double>(impl_->view(f));
}

double ObstacleRecognizer::view_margin_of_rectangle(const cv::Mat& frame, const cv::Rect& rectangle) const {
    if (impl_->view.empty()) return 0.0;
    const cv::Mat f = impl_->bundle.pca.stairs_view_features_of_rectangle(frame, rectangle);
    return f.empty() ? 0.0 : static_cast<double>(impl_->view(f));
}

Recognition ObstacleRecognizer::with_view_margin(Recognition r, double margin, double cue) const {
    const RecognizerParams& p = impl_->params;
    r.view_margin = margin;
    const ObstacleClass c = view_stairs_gate(
        r.cls, view_rule_class(r.cls, r.stairs_margin, margin, p.view_weight, p.view_threshold), cue,
        p.view_stairs_outline);
    r.view_overruled = c != r.cls;
    r.cls = c;
    r.climbable = is_climbable(c);
    return r;
}

Recognition ObstacleRecognizer::apply_view_rule(const cv::Mat& frame, const cv::Rect& class_box,
                                                Recognition r) const {
    if (!has_view_rule() || !r.detected || !is_climbable(r.cls)) return r;
    const RecognizerParams& p = impl_->params;
    const double cue =
        p.view_stairs_outline > 0 ? outline_cue(frame, class_box, p.view_down, p.view_up, p.view_side) : 0.0;
    return with_view_margin(r, view_margin(frame, class_box, p.view_down, p.view_up, p.view_side), cue);
}

ObstacleClass outline_rule_class(ObstacleClass cls, double cue, double to_stairs, double to_slope,
                                 double box_margin, double floor, double view_margin, double view_floor) {
    if (cls == ObstacleClass::Slope && to_stairs > 0 && cue >= to_stairs &&
        (!(floor > 0) || box_margin >= -floor) && (!(view_floor > 0) || view_margin > -view_floor))
        return ObstacleClass::Stairs;
    if (cls == ObstacleClass::Stairs && to_slope > 0 && cue > 0 && cue <= to_slope)
        return ObstacleClass::Slope;
    return cls;
}

bool ObstacleRecognizer::has_outline_rule() const {
    return impl_->params.outline_stairs > 0 || impl_->params.outline_slope > 0 ||
           impl_->params.straight_slope > 0 || impl_->params.stepped_stairs > 0;
}

ObstacleClass stepped_ends_class(ObstacleClass cls, double left, double right, double view_margin,
                                 double box_margin, double min_steps, double view_floor,
                                 double margin_floor) {
    if (cls == ObstacleClass::Slope && min_steps > 0 && left >= min_steps && right >= min_steps &&
        (!(view_floor > 0) || view_margin > -view_floor) &&
        (!(margin_floor > 0) || box_margin >= -margin_floor))
        return ObstacleClass::Stairs;
    return cls;
}

ObstacleClass straight_sides_class(ObstacleClass cls, double cue, double view_margin, double max_cue,
                                   double view_floor) {
    if (cls == ObstacleClass::Stairs && max_cue > 0 && cue > 0 && cue < max_cue && view_margin < -view_floor)
        return ObstacleClass::Slope;
    return cls;
}

namespace {
// The outline cue's rectangle: rec21's band pad, columns aligned.
constexpr double kOutlinePad = 0.15;
}  // namespace

double ObstacleRecognizer::outline_cue(const cv::Mat& frame, const cv::Rect& box, double down, double up,
                                       double side) const {
    return outline_cue(frame, box, down, up, side, impl_->params.outline_search(),
                       impl_->params.outline_consensus ? SideFit::Consensus : SideFit::LeastSquares);
}

double ObstacleRecognizer::outline_cue(const cv::Mat& frame, const cv::Rect& box, double down, double up,
                                       double side, const ColumnSearch& search, SideFit fit) const {
    const cv::Rect region = view_region(box, frame.size(), down, up, side);
    if (region.area() <= 0) return 0.0;
    const cv::Rect r = view_rectangle(frame, region, kOutlinePad, true, search);
    return r.area() > 0 ? side_jaggedness(frame, r, fit) : 0.0;
}

Recognition ObstacleRecognizer::with_outline_cue(Recognition r, double cue) const {
    const RecognizerParams& p = impl_->params;
    r.outline = cue;
    const ObstacleClass c = outline_rule_class(r.cls, cue, p.outline_stairs, p.outline_slope, r.stairs_margin,
                                               p.outline_stairs_floor, r.view_margin, p.outline_stairs_view);
    r.outline_overruled = c != r.cls;
    r.cls = c;
    r.climbable = is_climbable(c);
    return r;
}

namespace {
// The straight-sides rule reads its consensus fit only on a stairs call whose view already says slope
// (flights' views rarely do): the fit, and the outline rectangle it is made on, cost nothing elsewhere.
bool straight_fit_asked(const RecognizerParams& p, const Recognition& r) {
    return p.straight_slope > 0 && r.cls == ObstacleClass::Stairs && r.view_margin < -p.straight_slope_view;
}
// The stepped-ends rule reads the ends only on a slope call the straight-sides rule did not make, whose view
// and stage-2 gates already pass.
bool stepped_asked(const RecognizerParams& p, const Recognition& r) {
    return p.stepped_stairs > 0 && r.cls == ObstacleClass::Slope && !r.straight_overruled &&
           (!(p.stepped_stairs_view > 0) || r.view_margin > -p.stepped_stairs_view) &&
           (!(p.stepped_stairs_floor > 0) || r.stairs_margin >= -p.stepped_stairs_floor);
}
}  // namespace

Recognition ObstacleRecognizer::with_straight_sides(Recognition r, const cv::Mat& frame,
                                                    const cv::Rect& rectangle) const {
    const RecognizerParams& p = impl_->params;
    if (!straight_fit_asked(p, r)) return r;
    r.straight = rectangle.area() > 0 ? side_jaggedness(frame, rectangle, SideFit::Consensus) : 0.0;
    const ObstacleClass c =
        straight_sides_class(r.cls, r.straight, r.view_margin, p.straight_slope, p.straight_slope_view);
    r.straight_overruled = c != r.cls;
    r.cls = c;
    r.climbable = is_climbable(c);
    return r;
}

Recognition ObstacleRecognizer::with_stepped_ends(Recognition r, const cv::Mat& frame,
                                                  const cv::Rect& region) const {
    const RecognizerParams& p = impl_->params;
    if (!stepped_asked(p, r)) return r;
    const EndSteps e = region.area() > 0 ? side_steps(frame, region) : EndSteps{};
    r.steps_left = e.left;
    r.steps_right = e.right;
    const ObstacleClass c =
        stepped_ends_class(r.cls, e.left, e.right, r.view_margin, r.stairs_margin, p.stepped_stairs,
                           p.stepped_stairs_view, p.stepped_stairs_floor);
    r.stepped_overruled = c != r.cls;
    r.cls = c;
    r.climbable = is_climbable(c);
    return r;
}

Recognition ObstacleRecognizer::apply_outline_rule(const cv::Mat& frame, const cv::Rect& class_box,
                                                   Recognition r) const {
    if (!has_outline_rule() || !r.detected || !is_climbable(r.cls)) return r;
    const RecognizerParams& p = impl_->params;
    r = with_outline_cue(r, outline_cue(frame, class_box, p.view_down, p.view_up, p.view_side));
    const bool straight = straight_fit_asked(p, r);
    if (!straight && !stepped_asked(p, r)) return r;
    // the outline cue's rectangle (outline_cue's), its sides fitted by consensus, for the straight-sides rule
    // only; the stepped-ends rule reads the region's ends
    const cv::Rect region = view_region(class_box, frame.size(), p.view_down, p.view_up, p.view_side);
    const cv::Rect rect = straight && region.area() > 0
                              ? view_rectangle(frame, region, kOutlinePad, true, p.outline_search())
                              : cv::Rect();
    return with_stepped_ends(with_straight_sides(r, frame, rect), frame, region);
}

Recognition ObstacleRecognizer::apply_rules(const cv::Mat& frame, const cv::Rect& class_box,
                                            Recognition r) const {
    const bool view_rule = has_view_rule(), outline_rule = has_outline_rule();
    if (!r.detected || !is_climbable(r.cls) || !(view_rule || outline_rule)) return r;
    const RecognizerParams& p = impl_->params;
    const AlignedViewSpec& spec = impl_->bundle.pca.stairs_view_spec();
    // Both rules read the band and columns of the same grown box; with the view's pad and columns the
    // outline's and the outline's default column search and fit (the shipped bundle's), that search is made
    // once (the calls below give the same values as apply_view_rule and apply_outline_rule: test
    // ShippedRules).
    if (!(view_rule && outline_rule && spec.pad == kOutlinePad && spec.align_columns &&
          p.outline_search().is_default() && !p.outline_consensus))
        return apply_outline_rule(frame, class_box, apply_view_rule(frame, class_box, r));
    const cv::Rect region = view_region(class_box, frame.size(), p.view_down, p.view_up, p.view_side);
    if (region.area() <= 0) return with_outline_cue(with_view_margin(r, 0.0), 0.0);
    const cv::Rect rect = view_rectangle(frame, region, kOutlinePad, true);
    const double cue = rect.area() > 0 ? side_jaggedness(frame, rect) : 0.0;  // the view's gate reads it too
    r = with_view_margin(r, view_margin_of_rectangle(frame, rect), cue);
    if (!is_climbable(r.cls)) return r;
    return with_stepped_ends(with_straight_sides(with_outline_cue(r, cue), frame, rect), frame, region);
}

double ObstacleRecognizer::object_margin(const cv::Mat& frame, const cv::Rect& roi) const {
    return object_margin(frame, roi, impl_->bundle.object_pca().spec().shape.widen);
}

double ObstacleRecognizer::object_margin(const cv::Mat& frame, const cv::Rect& roi, double widen) const {
    if (!has_verifier()) return 1.0;
    const ModelBundle& b = impl_->bundle;
    const cv::Rect r = roi & cv::Rect(0, 0, frame.cols, frame.rows);
    if (r.area() <= 0) return 0.0;
    const ObstaclePca& vp = b.object_pca();
    RoiVectorSpec spec = vp.spec();
    spec.shape.widen = widen;
    return verifier_margin(impl_->verifier, vp.project(roi_vector(frame, r, spec)));
}

double ObstacleRecognizer::detection_margin(const cv::Mat& frame, const cv::Rect& roi,
                                            bool* second_look) const {
    if (second_look) *second_look = false;
    if (!has_verifier()) return 1.0;
    const RecognizerParams& p = impl_->params;
    const cv::Rect box = roi & cv::Rect(0, 0, frame.cols, frame.rows);
    if (box.area() <= 0) return 0.0;
    const std::vector<cv::Rect> votes =
        p.verifier_votes > 0 ? vote_boxes(box, frame.size(), p.verifier_votes) : std::vector<cv::Rect>{};
    double m = object_margin(frame, box);
    for (const cv::Rect& v : votes) m += object_margin(frame, v);
    if (!votes.empty()) m /= static_cast<double>(votes.size() + 1);
    bool second = false;
    m = with_second_look(m, p, impl_->verifier, impl_->bundle.object_pca(), frame, box, votes, &second);
    if (second_look) *second_look = second;
    return m;
}

bool ObstacleRecognizer::accepts(const Detection& d, double margin, double wall_margin) const {
    if (!(margin > 0)) return false;
    if (!d.fallback) return true;
    return impl_->params.fallback_takes(margin, wall_margin);
}

Recognition ObstacleRecognizer::remembered_wall(const cv::Mat& frame, const cv::Rect& box) const {
    const RecognizerParams& p = impl_->params;
    const cv::Mat grey = to_grey(frame);
    const cv::Rect cbox = scaled_box(box, grey.size(), p.classify_scale);
    Recognition r = classify(grey, cbox);
    r.roi = box & cv::Rect(0, 0, grey.cols, grey.rows);
    if (!(r.wall_margin > p.wall_memory_wall_margin)) {
        r.cls = ObstacleClass::None;
        return r;
    }
    if (p.classify_votes > 0) {  // the class vote, as recognize() votes (one box at a time: a rare frame)
        std::vector<int> classes;
        for (const cv::Rect& v : vote_boxes(cbox, grey.size(), p.classify_votes))
            classes.push_back(static_cast<int>(classify(grey, v).cls));
        r.cls = static_cast<ObstacleClass>(majority_class(static_cast<int>(r.cls), classes));
        r.climbable = is_climbable(r.cls);
    }
    return r;
}

bool ObstacleRecognizer::has_verifier() const {
    return impl_->use_verifier && !impl_->bundle.verifier.empty();
}

void ObstacleRecognizer::set_use_verifier(bool use) {
    impl_->use_verifier = use;
}

Recognition ObstacleRecognizer::recognize(const cv::Mat& frame) const {
    return recognize_gated(frame, Gates{});
}

Recognition ObstacleRecognizer::recognize(const cv::Mat& frame, const CameraView& view) const {
    return recognize_gated(frame, gates_of(frame, view));
}

Recognition ObstacleRecognizer::recognize(const cv::Mat& frame, RecognizerStream& stream) const {
    return recognize_stream(frame, Gates{}, stream);
}

Recognition ObstacleRecognizer::recognize(const cv::Mat& frame, const CameraView& view,
                                          RecognizerStream& stream) const {
    return recognize_stream(frame, gates_of(frame, view), stream);
}

Recognition ObstacleRecognizer::recognize_stream(const cv::Mat& frame, const Gates& gates,
                                                 RecognizerStream& stream) const {
    const auto t0 = std::chrono::steady_clock::now();
    const RecognizerParams& p = impl_->params;
    Recognition r;
    Rejected rejected;
    if (p.track_every > 0 && stream.has_roi && stream.since_full + 1 < p.track_every) {
        const SearchRegion around = search_region_around(stream.roi, frame.size(), p);
        r = recognize_gated(frame, gates, &around, &rejected);
        r.searched_around = true;
        if (!r.detected) {  // lost around the last ROI: the whole frame
            rejected = {};
            r = recognize_gated(frame, gates, nullptr, &rejected);
        }
    } else {
        r = recognize_gated(frame, gates, nullptr, &rejected);
    }
    stream.since_full = r.searched_around ? stream.since_full + 1 : 0;
    stream.has_roi = r.detected;
    stream.roi = r.roi;
    if (p.wall_memory_frames > 0 && has_verifier() && !r.detected && rejected.box.area() > 0 &&
        rejected.margin > -p.wall_memory_margin &&
        stream.walls.count(rejected.box, p.wall_memory_iou) >= p.wall_memory_count) {
        // rec29: a rejected box where the stream called walls before, stage 1 sure it is a wall (after the
        // tracking state above: the next frame's search does not start from a remembered box)
        Recognition w = remembered_wall(frame, rejected.box);
        if (w.cls == ObstacleClass::Wall) {
            w.detected = true;
            w.climbable = false;
            w.object_margin = rejected.margin;
            w.remembered = true;
            w.candidates = r.candidates;
            w.gate_row = r.gate_row;
            w.frame_cls = w.cls;
            r = w;
        }
    }
    const cv::Rect best_box = r.detected ? r.roi : rejected.box;  // the frame's best box (the windows')
    if (p.verifier_frames > 0 && has_verifier()) {
        // rec24: the frame's best box joins the window, a rejected one with its (negative) margin too
        stream.verifier.add(best_box, r.detected ? r.object_margin : rejected.margin, p.verifier_frames);
        if (r.detected) {
            r.window_margin = stream.verifier.mean_margin(r.roi);
            if (!(r.window_margin > p.verifier_frames_margin) &&
                (p.verifier_frames_walls || r.cls != ObstacleClass::Wall)) {
                r.held = true;  // the verifier over the last frames is not sure of this patch
                r.detected = false;
                r.roi = cv::Rect();
                r.cls = ObstacleClass::None;
                r.climbable = false;
            }
        }
    }
    if (p.drift_frames > 0 && has_verifier()) {
        // rec28: a climbable call on a box that crosses the view, the verifier unsure of it, is held
        stream.drift.add(best_box, p.drift_frames);  // the held frames' boxes too
        if (r.detected && is_climbable(r.cls)) {
            const double drift = stream.drift.drift_px(r.roi);
            const double sure = p.verifier_frames > 0 ? r.window_margin : r.object_margin;
            if (std::abs(drift) > p.drift_px && sure <= p.drift_margin) {
                r.held = true;
                r.detected = false;
                r.roi = cv::Rect();
                r.cls = ObstacleClass::None;
                r.climbable = false;
            }
        }
    }
    if (p.horizon_wall_step > 0 && gates.line.valid() && r.detected && r.cls == ObstacleClass::Wall) {
        // rec31: a wall within range hides the horizon; a box called wall that shows it is the open floor
        const double step = horizon_step(to_grey(frame), r.roi, gates.line);
        if (step > p.horizon_wall_step) {
            r.held = true;
            r.detected = false;
            r.roi = cv::Rect();
            r.cls = ObstacleClass::None;
            r.climbable = false;
        }
    }
    if (p.place_margin > 0 && gates.line.valid() && r.detected && !r.remembered) {
        // rec35: the verifier unsure of a box where no obstacle in range sits (the horizon, the floor)
        const double sure = p.verifier_frames > 0 ? r.window_margin : r.object_margin;
        if (p.place_holds(horizon_place(r.roi, gates.line), r.cls, sure)) {
            r.held = true;
            r.detected = false;
            r.roi = cv::Rect();
            r.cls = ObstacleClass::None;
            r.climbable = false;
        }
    }
    if (p.evidence_frames > 1) {
        if (r.detected) {
            r.cls = stream.evidence.add(r.roi, r.frame_cls, p.evidence_frames);
            r.climbable = is_climbable(r.cls);
            r.evidence = stream.evidence.size();
            if (r.evidence == 1 && p.evidence_start_margin > 0 &&
                r.object_margin <= p.evidence_start_margin) {
                r.held = true;  // the obstacle's first sight, the verifier unsure: wait for the next frame
                r.detected = false;
                r.roi = cv::Rect();
                r.cls = ObstacleClass::None;
                r.climbable = false;
            }
        } else {
            stream.evidence.miss();
        }
    }
    if (p.wall_memory_frames > 0 && has_verifier())  // the frame's call, the remembered walls not counted
        stream.walls.add(r.detected && r.cls == ObstacleClass::Wall && !r.remembered ? r.roi : cv::Rect(),
                         p.wall_memory_frames);
    r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

Recognition ObstacleRecognizer::recognize_gated(const cv::Mat& frame, const Gates& gates,
                                                const SearchRegion* around, Rejected* rejected) const {
    const auto t0 = std::chrono::steady_clock::now();
    Recognition r;
    if (!frame.empty()) {
        cv::Mat grey = to_grey(frame);
        std::vector<Detection> found = detect_gated(grey, gates, around);
        std::vector<cv::Rect> vote_rois;     // the accepted candidate's verifier vote boxes
        std::vector<cv::Mat> vote_features;  // and their PCA features (empty: a box outside the frame)
        // The class votes' first batch when it was decided with the ROI (session 11), and its boxes.
        std::vector<HierarchicalSvm::Decision> first_votes;
        std::vector<cv::Rect> first_vote_boxes;
        const double scale = impl_->params.classify_scale;
        cv::Rect class_box;  // the box the class is decided on (and voted around): the ROI, or scaled
        if (!has_verifier()) {
            if (!found.empty()) {
                class_box = scaled_box(found.front().box, grey.size(), scale);
                r = classify(grey, class_box);
                r.roi = found.front().box & cv::Rect(0, 0, grey.cols, grey.rows);
                r.neighbours = found.front().neighbours;
                if (!accepts(found.front(), 1.0, r.wall_margin)) r = Recognition{};
            }
        } else {
            // The verifier and the classifier share each candidate's PCA features (object_margin() and
            // classify() would compute them twice), and the classifier's votes below reuse the accepted
            // candidate's vote-box features (the same boxes: vote_boxes is a prefix in n).
            const ModelBundle& b = impl_->bundle;
            const cv::Rect image(0, 0, grey.cols, grey.rows);
            // A verifier with its own PCA (pca-object.yml): its features are not the classifier's, so
            // nothing is shared (the class box and its votes are vectorised with pca.yml below).
            const ObstaclePca& vp = b.object_pca();
            const bool shared = b.verifier_pca.empty();
            int tried = 0;
            for (const Detection& d : found) {
                ++tried;
                const cv::Rect box = d.box & image;
                if (box.area() <= 0) continue;
                const cv::Mat features = vp.project(vp.vector_of(grey, box));
                double fallback_wm = 0.0;  // stage 1 on a fallback box's class box
                if (d.fallback) {
                    // Session 23: stage 1 on the class box first (one SVM where the verifier reads nine
                    // boxes): most fallback groups of obstacle-free frames are called climbable. The same
                    // margin as the classification's below (accepts() decides on both).
                    const cv::Rect cb = scaled_box(box, grey.size(), scale);
                    const double wm = b.svm.wall_margin(
                        shared && cb == box ? features : b.pca.project(b.pca.vector_of(grey, cb)));
                    if (!(wm > impl_->params.fallback_wall_floor())) continue;
                    fallback_wm = wm;
                }
                vote_features.clear();
                // The box's and its vote boxes' verifier margins in one SvmMargin::margins call (session
                // 11: the support vectors read once for them all; the same margins, summed in order).
                std::vector<cv::Mat> vrows{features};
                const int n = impl_->params.verifier_votes;
                if (n > 0) {  // cascade task (session 6)
                    vote_rois = vote_boxes(box, grey.size(), n);
                    for (const cv::Rect& v : vote_rois) {
                        // object_margin(grey, v): v lies inside the frame (vote_boxes clamps it).
                        const cv::Rect vr = v & image;
                        if (vr.area() <= 0) {
                            vote_features.emplace_back();
                            continue;  // object_margin's 0
                        }
                        vote_features.push_back(vp.project(vp.vector_of(grey, vr)));
                        vrows.push_back(vote_features.back());
                    }
                }
                std::vector<float> raw(vrows.size());
                impl_->verifier.margins(vrows, raw.data());
                double m = verifier_margin_of(raw[0]);
                for (std::size_t j = 1; j < raw.size(); ++j) m += verifier_margin_of(raw[j]);
                if (n > 0) m /= static_cast<double>(vote_rois.size() + 1);
                bool second = false;
                m = with_second_look(m, impl_->params, impl_->verifier, vp, grey, box,
                                     n > 0 ? vote_rois : std::vector<cv::Rect>{}, &second);
                if (m <= 0) {
                    // The verifier window (rec24) sees the frame's best rejected box; a wall fallback box
                    // (rec23) is not one (the window was measured without them).
                    if (rejected && !d.fallback && (rejected->box.area() <= 0 || m > rejected->margin))
                        *rejected = {box, m};
                    continue;
                }
                if (d.fallback && !impl_->params.fallback_takes(m, fallback_wm)) continue;
                if (!shared) {
                    vote_features.clear();  // the verifier's, not the classifier's
                    vote_rois.clear();
                    class_box = scaled_box(box, grey.size(), scale);
                    r = classify_features(b, b.pca.project(b.pca.vector_of(grey, class_box)), box, grey,
                                          class_box);
                } else if (scale == 1.0) {
                    class_box = box;
                    // Session 11: the box and the first batch of its class votes (below: the copies are
                    // the verifier's vote boxes, vote_boxes being a prefix in n) in one predict_batch. That
                    // batch is floor(votes / 2) copies (with the box's own vote, the fewest after which the
                    // majority can be decided), which the vote loop always classifies: no extra work.
                    std::vector<cv::Mat> rows{features};
                    std::vector<cv::Rect> rboxes{box};
                    const int nv = impl_->params.classify_votes;
                    if (nv > 0 && impl_->params.widen_votes.empty() &&
                        nv <= static_cast<int>(vote_rois.size()) &&
                        vote_features.size() == vote_rois.size()) {
                        const int m0 = std::max(1, nv / 2);
                        for (int j = 0; j < m0 && !vote_features[static_cast<std::size_t>(j)].empty(); ++j) {
                            rows.push_back(vote_features[static_cast<std::size_t>(j)]);
                            rboxes.push_back(vote_rois[static_cast<std::size_t>(j)] & image);
                        }
                        if (static_cast<int>(rows.size()) != m0 + 1) {
                            rows.resize(1);
                            rboxes.resize(1);
                        }
                    }
                    const auto ds = b.svm.predict_batch(rows, [&](int j) {
                        return b.stage2_block(grey, rboxes[static_cast<std::size_t>(j)]);
                    });
                    r = recognition_of(ds[0], box);
                    first_votes.assign(ds.begin() + 1, ds.end());
                    first_vote_boxes.assign(rboxes.begin() + 1, rboxes.end());
                } else {
                    // The class box, and below its vote boxes, reuse the verifier's features of any
                    // identical box (scale 1.15 is the verifier's vote box 5 exactly).
                    class_box = scaled_box(box, grey.size(), scale);
                    cv::Mat cf;
                    for (std::size_t i = 0; i < vote_rois.size() && i < vote_features.size(); ++i)
                        if (vote_rois[i] == class_box && !vote_features[i].empty()) cf = vote_features[i];
                    if (cf.empty()) cf = b.pca.project(b.pca.vector_of(grey, class_box));
                    r = classify_features(b, cf, box, grey, class_box);
                }
                if (!accepts(d, m,
                             r.wall_margin)) {  // session 23: a fallback box stage 1 does not call a wall
                    r = Recognition{};
                    first_votes.clear();
                    first_vote_boxes.clear();
                    continue;
                }
                r.neighbours = d.neighbours;
                r.object_margin = m;
                r.second_look = second;
                break;
            }
            r.candidates = tried;
        }
        const std::vector<double>& widens = impl_->params.widen_votes;
        if (r.detected && (impl_->params.classify_votes > 0 || !widens.empty())) {  // session 6 (and 9)
            // majority_class(r.cls, classes of the copies), stopping as soon as no remaining copy can
            // change its answer (the ROI's class wins ties: it is decided once it is at least every other
            // class's count plus the copies left; another class once it is strictly above).
            const ModelBundle& b = impl_->bundle;
            const cv::Rect image(0, 0, grey.cols, grey.rows);
            const std::vector<cv::Rect> vb = vote_boxes(class_box, grey.size(), impl_->params.classify_votes);
            const int first = static_cast<int>(r.cls);
            int counts[4] = {};
            if (first >= 0 && first < 4) ++counts[first];
            std::vector<int> classes;
            // The class box's vectors at the other widen factors vote first (session 9).
            for (double w : widens) {
                RoiVectorSpec spec = b.pca.spec();
                spec.shape.widen = w;
                const int c =
                    static_cast<int>(classify_features(b, b.pca.project(roi_vector(grey, class_box, spec)),
                                                       class_box, grey, class_box)
                                         .cls);
                classes.push_back(c);
                if (c >= 0 && c < 4) ++counts[c];
            }
            // The copies' features: the verifier's of the same box (the same vote box when class_box is
            // the ROI; with classify_scale any identical box), else made here.
            auto features_of = [&](std::size_t i) -> cv::Mat {
                const cv::Rect vr = vb[i] & image;
                if (vr.area() > 0) {
                    if (i < vote_features.size() && i < vote_rois.size() && vote_rois[i] == vb[i])
                        return vote_features[i];
                    if (class_box != r.roi)
                        for (std::size_t k = 0; k < vote_rois.size() && k < vote_features.size(); ++k)
                            if (vote_rois[k] == vb[i] && !vote_features[k].empty()) return vote_features[k];
                }
                return b.pca.project(b.pca.vector_of(grey, vr));
            };
            // decided(): no remaining copy can change majority_class's answer.
            auto decided = [&](const int* cnt, int left) {
                const int lead = majority_class(first, classes);
                for (int k = 0; k < 4; ++k) {
                    if (k == lead) continue;
                    if (lead == first ? cnt[k] + left > cnt[lead] : cnt[k] + left >= cnt[lead]) return false;
                }
                return true;
            };
            // Session 11: the copies in batches, each the fewest further copies after which the majority
            // could be decided (all of them going to one class), so no copy is classified that the
            // one-at-a-time loop would not reach; a batch is one HierarchicalSvm::predict_batch (each SVM's
            // support vectors read once per batch instead of once per copy: the sums are memory-bound).
            std::size_t i = 0;
            bool done = false;
            while (!done && i < vb.size()) {
                const int remaining = static_cast<int>(vb.size() - i);
                int m = remaining;
                for (int t = 1; t < remaining && m == remaining; ++t)
                    for (int c = 0; c < 4; ++c) {
                        const int have = counts[c] + t;
                        bool can = true;
                        for (int k = 0; k < 4 && can; ++k)
                            if (k != c)
                                can = c == first ? counts[k] + remaining - t <= have
                                                 : counts[k] + remaining - t < have;
                        if (can) {
                            m = t;
                            break;
                        }
                    }
                std::vector<cv::Mat> feats;
                std::vector<cv::Rect> boxes;
                for (int j = 0; j < m; ++j) boxes.push_back(vb[i + static_cast<std::size_t>(j)] & image);
                std::vector<HierarchicalSvm::Decision> ds;
                if (i == 0 && boxes == first_vote_boxes && static_cast<int>(first_votes.size()) == m) {
                    ds = first_votes;  // classified with the ROI
                } else {
                    for (int j = 0; j < m; ++j) feats.push_back(features_of(i + static_cast<std::size_t>(j)));
                    ds = b.svm.predict_batch(feats, [&](int j) {
                        return b.stage2_block(grey, boxes[static_cast<std::size_t>(j)]);
                    });
                }
                for (int j = 0; j < m && !done; ++j, ++i) {
                    const int c = static_cast<int>(ds[static_cast<std::size_t>(j)].cls);
                    classes.push_back(c);
                    if (c >= 0 && c < 4) ++counts[c];
                    done = decided(counts, static_cast<int>(vb.size() - i - 1));
                }
            }
            r.cls = static_cast<ObstacleClass>(majority_class(first, classes));
            r.climbable = is_climbable(r.cls);
        }
        // Sessions 22-23: the view rule, then the outline rule (off: r as it is).
        if (r.detected) r = apply_rules(grey, class_box, r);
    }
    r.frame_cls = r.cls;
    r.gate_row = gates.base_row > 0 ? gates.base_row : -1.0;
    r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

const RecognizerParams& ObstacleRecognizer::params() const {
    return impl_->params;
}
const char* ObstacleRecognizer::detector() const {
    return impl_->use_own ? "own" : "opencv";
}
void ObstacleRecognizer::set_params(const RecognizerParams& params) {
    impl_->params = params;
}
int ObstacleRecognizer::window() const {
    return impl_->bundle.window.width;
}
int ObstacleRecognizer::roi_side() const {
    return impl_->bundle.pca.side();
}
int ObstacleRecognizer::components() const {
    return impl_->bundle.pca.components();
}
const std::string& ObstacleRecognizer::bundle_dir() const {
    return impl_->bundle.dir;
}
const Json& ObstacleRecognizer::manifest() const {
    return impl_->bundle.manifest;
}

}  // namespace ers::recognition
