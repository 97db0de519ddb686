#include "recognition/obstacle_recognizer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <opencv2/imgproc.hpp>

#include "recognition/model_bundle.hpp"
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
    o["band_min_u"] = band_min_u;
    o["band_max_u"] = band_max_u;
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
    p.band_min_u = j.at("band_min_u").as_number(p.band_min_u);
    p.band_max_u = j.at("band_max_u").as_number(p.band_max_u);
    return p;
}

struct ObstacleRecognizer::Impl {
    ModelBundle bundle;
    RecognizerParams params;
    bool use_verifier = true;
    mutable std::mutex detect_mutex;  // guards bundle.cascade (detectMultiScale is not reentrant)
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
    impl->params = params ? *params : RecognizerParams::from_json(impl->bundle.manifest.at("detection"));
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

namespace {
// detectMultiScale with params.level_step and the horizon band (see RecognizerParams; horizon in pixels of
// `img`, NaN: no band): grouped boxes and their raw-window counts.
void search_cascade(cv::CascadeClassifier& cascade, const cv::Mat& img, const RecognizerParams& p,
                    int min_side, int max_side, int step_min_side, double horizon,
                    std::vector<cv::Rect>& boxes, std::vector<int>& neighbours) {
    const double sf = std::max(1.01, p.scale_factor);
    const int min_neighbors = std::max(0, p.min_neighbors);
    const bool band = std::isfinite(horizon) && (p.band_min_u != 0.0 || p.band_max_u != 0.0);
    if (p.level_step != 2 && !band) {
        cascade.detectMultiScale(img, boxes, neighbours, sf, min_neighbors, 0, cv::Size(min_side, min_side),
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
        const double q = coarse ? f : 1.0;  // searched image pixels -> img pixels
        const double fl = f / q;            // the level's scale to the image searched
        cv::Mat src = img;
        if (coarse)
            cv::resize(img, src, cv::Size(cvRound(img.cols / f), cvRound(img.rows / f)), 0, 0,
                       cv::INTER_LINEAR);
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
            cascade.detectMultiScale(src(cv::Rect(o.x, r0 + o.y, src.cols - o.x, r1 - r0 - o.y)), level, sf,
                                     0, 0, side, side);
            for (const cv::Rect& b : level)
                raw.emplace_back(cvRound((b.x + o.x) * q), cvRound((b.y + r0 + o.y) * q),
                                 cvRound(b.width * q), cvRound(b.height * q));
        }
    }
    cv::groupRectangles(raw, neighbours, min_neighbors, 0.2);  // detectMultiScale's GROUP_EPS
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

std::vector<Detection> detect_obstacles(cv::CascadeClassifier& cascade, const cv::Mat& frame_grey,
                                        const RecognizerParams& p, double min_base_row_px,
                                        double horizon_row_px) {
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
    search_cascade(cascade, searched, p, min_side, max_side, step_min_side, horizon_row_px / back, boxes,
                   neighbours);
    out.reserve(boxes.size());
    const cv::Rect frame(0, 0, frame_grey.cols, frame_grey.rows);
    const double gate = p.min_centre_row_px * k;      // searched pixels
    const double base_gate = min_base_row_px / back;  // searched pixels
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        cv::Rect b = boxes[i];
        if (gate > 0 && b.y + 0.5 * b.height < gate) continue;
        if (base_gate > 0 && b.y + p.gate_box_fraction * b.height < base_gate) continue;
        if (back != 1.0) {
            b = cv::Rect(static_cast<int>(std::lround(b.x * back)), static_cast<int>(std::lround(b.y * back)),
                         static_cast<int>(std::lround(b.width * back)),
                         static_cast<int>(std::lround(b.height * back))) &
                frame;
        }
        out.push_back({b, i < neighbours.size() ? neighbours[i] : 0});
    }
    std::stable_sort(out.begin(), out.end(), [](const Detection& a, const Detection& b) {
        if (a.neighbours != b.neighbours) return a.neighbours > b.neighbours;
        return a.box.area() > b.box.area();
    });
    return out;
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
    return g;
}

std::vector<Detection> ObstacleRecognizer::detect_gated(const cv::Mat& frame, const Gates& gates) const {
    if (frame.empty()) return {};
    cv::Mat grey = to_grey(frame);
    std::lock_guard<std::mutex> lock(impl_->detect_mutex);
    return detect_obstacles(impl_->bundle.cascade, grey, impl_->params, gates.base_row, gates.horizon);
}

Recognition ObstacleRecognizer::classify(const cv::Mat& frame, const cv::Rect& roi) const {
    Recognition r;
    r.detected = true;
    r.roi = roi & cv::Rect(0, 0, frame.cols, frame.rows);
    const ModelBundle& b = impl_->bundle;
    cv::Mat features = b.pca.project(b.pca.vector_of(frame, r.roi));
    HierarchicalSvm::Decision d = b.svm.predict(features);
    r.cls = d.cls;
    r.climbable = is_climbable(d.cls);
    r.score = d.score();
    r.wall_margin = d.wall_margin;
    r.stairs_margin = d.stairs_margin;
    return r;
}

double ObstacleRecognizer::object_margin(const cv::Mat& frame, const cv::Rect& roi) const {
    if (!has_verifier()) return 1.0;
    const ModelBundle& b = impl_->bundle;
    const cv::Rect r = roi & cv::Rect(0, 0, frame.cols, frame.rows);
    if (r.area() <= 0) return 0.0;
    cv::Mat features = b.pca.project(b.pca.vector_of(frame, r));
    // The label decides (0 = obstacle); the decision value gives the confidence.
    const bool obstacle = b.verifier->predict(features) < 0.5f;
    const double m = std::abs(b.verifier->predict(features, cv::noArray(), cv::ml::StatModel::RAW_OUTPUT));
    return obstacle ? std::max(m, 1e-9) : -m;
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

Recognition ObstacleRecognizer::recognize_gated(const cv::Mat& frame, const Gates& gates) const {
    const auto t0 = std::chrono::steady_clock::now();
    Recognition r;
    if (!frame.empty()) {
        cv::Mat grey = to_grey(frame);
        std::vector<Detection> found = detect_gated(grey, gates);
        if (!has_verifier()) {
            if (!found.empty()) {
                r = classify(grey, found.front().box);
                r.neighbours = found.front().neighbours;
            }
        } else {
            int tried = 0;
            for (const Detection& d : found) {
                ++tried;
                const double m = object_margin(grey, d.box);
                if (m <= 0) continue;
                r = classify(grey, d.box);
                r.neighbours = d.neighbours;
                r.object_margin = m;
                break;
            }
            r.candidates = tried;
        }
    }
    r.gate_row = gates.base_row > 0 ? gates.base_row : -1.0;
    r.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

const RecognizerParams& ObstacleRecognizer::params() const {
    return impl_->params;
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
