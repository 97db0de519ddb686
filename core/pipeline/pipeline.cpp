#include "pipeline/pipeline.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <thread>

#include "common/resources.hpp"
#include "fusion/camera_distance.hpp"
#include "fusion/obstacle_fusion.hpp"
#include "pipeline/gyro_window.hpp"
#include "recognition/obstacle_recognizer.hpp"

namespace ers::pipeline {

using Clock = std::chrono::steady_clock;

namespace {
double ms_between(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

}  // namespace

struct Pipeline::Impl {
    PipelineParams params;
    std::unique_ptr<FrameSource> source;
    SimFrameSource* sim = nullptr;
    std::optional<fusion::Action> robot_action;  // the action last sent to the simulated robot
    int robot_renewal = 0;                       // ... and its Command::renewal
    CameraIntrinsics intrinsics;
    CameraMount mount;

    std::mutex tracker_mutex;  // guards pending_tracker
    std::unique_ptr<tracking::Tracker> tracker;
    std::unique_ptr<tracking::Tracker> pending_tracker;

    std::optional<recognition::ObstacleRecognizer> recognizer;
    std::string recognition_error;
    RecognitionOutput last_recognition;
    int frames_since_recognition = 1 << 20;

    // recognize_async: the recogniser's own thread, fed the newest frame (latest wins), and its answers.
    struct AsyncRecognition {
        std::thread thread;
        std::mutex mutex;
        std::condition_variable wake;
        bool quit = false;
        cv::Mat pending;                                      // the frame to recognise next (empty: none)
        std::optional<recognition::CameraView> pending_view;  // its camera view, when the gate has one
        int pending_index = -1;
        std::uint64_t pending_generation = 0;
        bool busy = false;
        std::optional<RecognitionOutput> done;  // finished, not yet taken by a frame
        double done_ms = 0.0;
        std::uint64_t done_generation = 0;
    } async_rec;
    // Bumped while recognition is switched off: answers computed before that are void.
    std::uint64_t recognition_generation = 0;

    std::atomic<bool> tracking_on{true}, recognition_on{true}, fusion_on{true};
    std::atomic<int> recognize_every{1};

    mutable std::mutex telemetry_mutex;
    std::vector<Telemetry> external_telemetry;  // pushed, not yet used
    bool external_seen = false;
    Telemetry last_telemetry;
    bool has_telemetry = false;
    GyroWindow gyro;  // the last second's telemetry, for the tracker's rotation prior

    mutable std::mutex override_mutex;
    fusion::OperatorOverride override_state;

    fusion::ObstacleFusion fuser;

    std::thread worker;
    std::atomic<bool> stop_requested{false}, worker_running{false}, ended{false};
    std::atomic<std::uint64_t> processed{0};
    LatestSlot<FrameResult> slot;
    int frames_read = 0;

    Impl(PipelineParams p, std::unique_ptr<FrameSource> s)
        : params(std::move(p)), source(std::move(s)), fuser(fusion::ObstacleFusionParams{}) {}
    ~Impl() {
        {
            std::lock_guard<std::mutex> lock(async_rec.mutex);
            async_rec.quit = true;
        }
        async_rec.wake.notify_all();
        if (async_rec.thread.joinable()) async_rec.thread.join();
    }

    static RecognitionOutput to_output(const recognition::Recognition& rec, int frame) {
        RecognitionOutput o;
        o.available = true;
        o.detected = rec.detected;
        o.roi = rec.roi;
        o.cls = rec.cls;
        o.climbable = rec.climbable;
        o.score = rec.score;
        o.source_frame = frame;
        return o;
    }

    void recognition_loop() {
        std::unique_lock<std::mutex> lock(async_rec.mutex);
        while (true) {
            async_rec.wake.wait(lock, [&] { return async_rec.quit || !async_rec.pending.empty(); });
            if (async_rec.quit) return;
            cv::Mat frame = std::move(async_rec.pending);
            async_rec.pending = cv::Mat();
            const std::optional<recognition::CameraView> view = async_rec.pending_view;
            const int index = async_rec.pending_index;
            const std::uint64_t generation = async_rec.pending_generation;
            async_rec.busy = true;
            lock.unlock();
            const auto t0 = Clock::now();
            const recognition::Recognition rec = recognize(frame, view);
            const double ms = ms_between(t0, Clock::now());
            lock.lock();
            async_rec.busy = false;
            async_rec.done = to_output(rec, index);
            async_rec.done_ms = ms;
            async_rec.done_generation = generation;
        }
    }

    recognition::Recognition recognize(const cv::Mat& frame,
                                       const std::optional<recognition::CameraView>& view) const {
        // The stream call: the bundle's track_every (temporal search) applies; with 0 it is recognize().
        // Only one thread recognises (this one, or the recogniser's own with recognize_async).
        return view ? recognizer->recognize(frame, *view, rec_stream)
                    : recognizer->recognize(frame, rec_stream);
    }
    mutable recognition::RecognizerStream rec_stream;

    /// The camera view for the recogniser's base-row gate: the newest telemetry's attitude carried to the
    /// frame's time; none without telemetry (or with the gate off).
    std::optional<recognition::CameraView> camera_view(double t) const {
        if (!params.recognition_gate || !has_telemetry) return std::nullopt;
        return recognition::CameraView{intrinsics, fusion::camera_pose(mount, &last_telemetry, t)};
    }

    /// recognize_async: hands `frame` to the recogniser when it is free and returns the newest answer
    /// finished since the last call (with its compute time), if any.
    std::optional<std::pair<RecognitionOutput, double>> exchange_async(
        const cv::Mat& frame, int index, const std::optional<recognition::CameraView>& view) {
        std::optional<std::pair<RecognitionOutput, double>> out;
        {
            std::lock_guard<std::mutex> lock(async_rec.mutex);
            if (!async_rec.thread.joinable()) async_rec.thread = std::thread([this] { recognition_loop(); });
            if (async_rec.done && async_rec.done_generation == recognition_generation)
                out.emplace(*async_rec.done, async_rec.done_ms);
            async_rec.done.reset();
            if (!async_rec.busy) {  // latest wins: a frame waiting is replaced by the newer one
                async_rec.pending = frame;
                async_rec.pending_view = view;
                async_rec.pending_index = index;
                async_rec.pending_generation = recognition_generation;
            }
        }
        async_rec.wake.notify_one();
        return out;
    }

    Status init() {
        sim = dynamic_cast<SimFrameSource*>(source.get());
        if (sim) {
            intrinsics = sim->robot().intrinsics();
            mount = sim->robot().scenario().mount;
        } else {
            mount = params.mount;
            const cv::Size size = source->size();
            intrinsics = CameraIntrinsics::from_hfov(size.width > 0 ? size.width : 320,
                                                     size.height > 0 ? size.height : 240, mount.hfov_deg);
        }
        if (Status st = tracking::validate(params.tracker); !st) return st;
        tracker = tracking::make_tracker(params.tracker_method, params.tracker);
        tracking_on = params.tracking_enabled;
        recognition_on = params.recognition_enabled;
        fusion_on = params.fusion_enabled;
        recognize_every = std::max(1, params.recognize_every);
        const std::string dir =
            params.models_dir.empty() ? ers::resource_path("models/obstacles") : params.models_dir;
        auto rec = recognition::ObstacleRecognizer::load(dir);
        if (rec) {
            recognizer.emplace(std::move(*rec));
        } else {
            recognition_error = rec.error().what();
            if (params.require_models && params.recognition_enabled) return rec.error();
        }
        fusion::ObstacleFusionParams fp;
        fp.distance = params.distance;
        fp.ground = params.ground;
        fp.decision = params.decision;
        if (!params.track_memory) {
            fp.track_class_window = 1;
            fp.persist_frames = 0;
        }
        if (std::string bad; !fusion::set_fusion_switches(fp, params.fusion_switches, &bad))
            return Error{
                std::string("unknown fusion switch (NAME=on|off: ") + fusion::fusion_switch_names() + ")",
                bad};
        if (sim) fp.stride_m = sim->robot().scenario().gait.stride_m;  // the robot knows its own gait
        fuser = fusion::ObstacleFusion(fp);
        return {};
    }

    std::vector<Telemetry> telemetry_for_frame() {
        std::vector<Telemetry> samples;
        {
            std::lock_guard<std::mutex> lock(telemetry_mutex);
            if (!external_telemetry.empty()) {
                samples.swap(external_telemetry);
                external_seen = true;
            }
        }
        if (sim && params.use_source_telemetry) {
            auto own = sim->telemetry();  // always drain, so the stream matches `ers simulate`
            bool external;
            {
                std::lock_guard<std::mutex> lock(telemetry_mutex);
                external = external_seen;
            }
            if (!external) samples = std::move(own);
        }
        return samples;
    }

    // The gyro's rotation from the previous frame to this one, for the tracker (GyroWindow: only when the
    // samples cover that interval).
    bool set_rotation_prior(const std::vector<Telemetry>& samples, double t) {
        gyro.add(samples);
        const auto R = gyro.rotation_to(t);
        if (!R || !params.gyro_prior || !tracker) return false;
        tracker->set_rotation_prior(*R);
        return true;
    }

    FrameResult run_frame(const cv::Mat& frame, int index, double t, Clock::time_point captured,
                          const std::optional<sim::FrameTruth>& truth,
                          const std::vector<Telemetry>& samples) {
        FrameResult r;
        r.frame = index;
        r.t = t;
        r.image = frame;
        r.captured = captured;
        r.truth = truth;
        {
            std::lock_guard<std::mutex> lock(tracker_mutex);
            if (pending_tracker) tracker = std::move(pending_tracker);
        }
        // Tracking.
        auto t0 = Clock::now();
        const bool prior = set_rotation_prior(samples, t);
        if (tracking_on && tracker) {
            r.gyro_prior = prior;
            r.tracking = tracker->process(frame);
            r.tracking.frame = index;
            r.tracking_ran = true;
        }
        auto t1 = Clock::now();
        r.ms.track_ms = r.tracking_ran ? ms_between(t0, t1) : 0.0;
        // The newest telemetry first: the recogniser's gate needs the head's attitude.
        if (!samples.empty()) {
            last_telemetry = samples.back();
            has_telemetry = true;
        }
        // Recognition, every k-th frame; the last answer is reused in between.
        ++frames_since_recognition;
        double async_ms = 0.0;
        if (recognition_on && recognizer && params.recognize_async) {
            if (auto answer = exchange_async(frame, index, camera_view(t))) {
                last_recognition = answer->first;
                async_ms = answer->second;
            }
            r.recognition = last_recognition;
            r.recognition.available = true;
            r.recognition.ran = false;
            r.recognition.age_frames =
                last_recognition.source_frame >= 0 ? index - last_recognition.source_frame : 0;
        } else if (recognition_on && recognizer) {
            if (frames_since_recognition >= recognize_every) {
                const recognition::Recognition rec = recognize(frame, camera_view(t));
                last_recognition = to_output(rec, index);
                frames_since_recognition = 0;
                r.recognition = last_recognition;
                r.recognition.ran = true;
            } else {
                r.recognition = last_recognition;
                r.recognition.ran = false;
                r.recognition.age_frames = frames_since_recognition;
            }
        } else {
            r.recognition = RecognitionOutput{};
            r.recognition.available = recognizer.has_value();
            last_recognition = RecognitionOutput{};
            frames_since_recognition = 1 << 20;
            if (params.recognize_async) {
                std::lock_guard<std::mutex> lock(async_rec.mutex);
                ++recognition_generation;  // an answer still being computed is void
                async_rec.pending = cv::Mat();
                async_rec.done.reset();
            }
        }
        auto t2 = Clock::now();
        r.ms.recognize_ms = r.recognition.ran ? ms_between(t1, t2) : async_ms;
        // Fusion, geometry, decision.
        r.has_telemetry = has_telemetry;
        r.telemetry = last_telemetry;
        {
            std::lock_guard<std::mutex> lock(override_mutex);
            fuser.set_override(override_state);
        }
        fusion::ObstacleFusionInput in;
        in.frame = frame;
        in.t = t;
        in.intrinsics = intrinsics;
        in.mount = mount;
        in.detected = r.recognition.detected;
        in.roi = r.recognition.roi;
        in.cls = r.recognition.cls;
        in.telemetry = samples;
        in.latest_telemetry = has_telemetry ? &last_telemetry : nullptr;
        for (const auto& o : r.tracking.objects) in.movers.push_back(o.bbox);
        in.enabled = fusion_on;
        fusion::ObstacleFusionOutput out = fuser.update(in);
        r.measurements = std::move(out.measurements);
        r.verdict = out.verdict;
        r.command = out.command;
        r.movers = std::move(out.movers);
        r.slope_fit = out.slope_fit;
        r.flight = out.flight;
        r.slope_over_stairs = out.slope_over_stairs;
        r.stairs_over_slope = out.stairs_over_slope;
        auto t3 = Clock::now();
        r.ms.fuse_ms = ms_between(t2, t3);
        if (sim && params.drive_simulated_robot) apply_to_robot(r.command);
        r.finished = Clock::now();
        r.ms.total_ms = ms_between(captured, r.finished);
        ++processed;
        return r;
    }

    // Sent when the action changes, as the console's link does: the robot carries a command out on its own
    // (an avoid turn of 45 degrees, a climb), so repeating it every frame would restart it every frame.
    void apply_to_robot(const fusion::Command& c) {
        if (robot_action == c.action && robot_renewal == c.renewal) return;
        robot_action = c.action;
        robot_renewal = c.renewal;
        sim::MotionCommand m;
        switch (c.action) {
            case fusion::Action::Walk:
                m.kind = sim::MotionCommand::Kind::Walk;
                break;
            case fusion::Action::Stop:
                m.kind = sim::MotionCommand::Kind::Stop;
                break;
            case fusion::Action::AvoidLeft:
                m.kind = sim::MotionCommand::Kind::AvoidLeft;
                break;
            case fusion::Action::AvoidRight:
                m.kind = sim::MotionCommand::Kind::AvoidRight;
                break;
            case fusion::Action::ClimbStairs:
                m.kind = sim::MotionCommand::Kind::ClimbStairs;
                break;
            case fusion::Action::ClimbSlope:
                m.kind = sim::MotionCommand::Kind::ClimbSlope;
                break;
        }
        sim->robot().command(m);
    }

    std::optional<FrameResult> step() {
        if (ended) return std::nullopt;
        if (params.max_frames > 0 && frames_read >= params.max_frames) {
            ended = true;
            return std::nullopt;
        }
        const auto captured = Clock::now();
        cv::Mat frame;
        if (!source->read(frame) || frame.empty()) {
            ended = true;
            return std::nullopt;
        }
        ++frames_read;
        const int index = source->index();
        std::optional<sim::FrameTruth> truth;
        double t;
        if (sim) {
            truth = sim->truth();
            t = truth->t;
        } else {
            const double fps = source->fps() > 0 ? source->fps() : 30.0;
            t = index / fps;
        }
        return run_frame(frame, index, t, captured, truth, telemetry_for_frame());
    }

    void worker_loop(Consumer consumer) {
        double fps = params.pace_fps;
        if (fps < 0) fps = source->fps();
        const auto period =
            fps > 0 ? std::chrono::duration<double>(1.0 / fps) : std::chrono::duration<double>(0);
        auto next = Clock::now();
        while (!stop_requested) {
            auto r = step();
            if (!r) break;
            if (consumer) consumer(*r);
            slot.put(std::move(*r));
            if (period.count() > 0) {
                next += std::chrono::duration_cast<Clock::duration>(period);
                const auto now = Clock::now();
                if (next > now)
                    std::this_thread::sleep_until(next);
                else
                    next = now;  // late: do not try to catch up with a burst
            }
        }
        worker_running = false;
        slot.close();
    }
};

Pipeline::Pipeline(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Pipeline::~Pipeline() {
    stop();
}

Result<std::unique_ptr<Pipeline>> Pipeline::open(const std::string& source_spec, PipelineParams params) {
    auto source = FrameSource::open(source_spec);
    if (!source) return source.error();
    return create(std::move(*source), std::move(params));
}

Result<std::unique_ptr<Pipeline>> Pipeline::create(std::unique_ptr<FrameSource> source,
                                                   PipelineParams params) {
    if (!source) return Error{"no frame source", "pipeline"};
    auto impl = std::make_unique<Impl>(std::move(params), std::move(source));
    if (Status st = impl->init(); !st) return st.error();
    return std::unique_ptr<Pipeline>(new Pipeline(std::move(impl)));
}

std::optional<FrameResult> Pipeline::step() {
    return impl_->step();
}

FrameResult Pipeline::process(const cv::Mat& frame, double t, const std::optional<sim::FrameTruth>& truth) {
    const int index = impl_->frames_read++;
    std::vector<Telemetry> samples;
    {
        std::lock_guard<std::mutex> lock(impl_->telemetry_mutex);
        samples.swap(impl_->external_telemetry);
    }
    if (samples.empty() && truth) samples.push_back(truth->sensors);
    return impl_->run_frame(frame, index, t, Clock::now(), truth, samples);
}

void Pipeline::start(Consumer consumer) {
    if (impl_->worker_running) return;
    if (impl_->worker.joinable()) impl_->worker.join();
    impl_->stop_requested = false;
    impl_->worker_running = true;
    impl_->slot.reopen();
    impl_->worker = std::thread([this, consumer = std::move(consumer)] { impl_->worker_loop(consumer); });
}

void Pipeline::stop() {
    if (!impl_) return;
    impl_->stop_requested = true;
    if (impl_->worker.joinable()) impl_->worker.join();
    impl_->worker_running = false;
}

bool Pipeline::running() const {
    return impl_->worker_running;
}
bool Pipeline::finished() const {
    return impl_->ended;
}
std::optional<FrameResult> Pipeline::take_latest() {
    return impl_->slot.take();
}
std::optional<FrameResult> Pipeline::wait_latest(std::chrono::milliseconds timeout) {
    return impl_->slot.wait_take(timeout);
}
std::uint64_t Pipeline::dropped_frames() const {
    return impl_->slot.dropped();
}
std::uint64_t Pipeline::frames_processed() const {
    return impl_->processed;
}

void Pipeline::set_tracking_enabled(bool on) {
    impl_->tracking_on = on;
}
bool Pipeline::tracking_enabled() const {
    return impl_->tracking_on;
}
void Pipeline::set_recognition_enabled(bool on) {
    impl_->recognition_on = on;
}
bool Pipeline::recognition_enabled() const {
    return impl_->recognition_on;
}
void Pipeline::set_fusion_enabled(bool on) {
    impl_->fusion_on = on;
}
bool Pipeline::fusion_enabled() const {
    return impl_->fusion_on;
}
void Pipeline::set_recognize_every(int k) {
    impl_->recognize_every = std::max(1, k);
}
int Pipeline::recognize_every() const {
    return impl_->recognize_every;
}

Status Pipeline::set_tracker(tracking::Method method, const tracking::TrackerParams& params) {
    if (Status st = tracking::validate(params); !st) return st;
    auto t = tracking::make_tracker(method, params);
    std::lock_guard<std::mutex> lock(impl_->tracker_mutex);
    impl_->pending_tracker = std::move(t);
    return {};
}

void Pipeline::push_telemetry(const Telemetry& telemetry) {
    std::lock_guard<std::mutex> lock(impl_->telemetry_mutex);
    impl_->external_telemetry.push_back(telemetry);
    if (impl_->external_telemetry.size() > 256)
        impl_->external_telemetry.erase(impl_->external_telemetry.begin());
}

void Pipeline::set_override(const fusion::OperatorOverride& o) {
    std::lock_guard<std::mutex> lock(impl_->override_mutex);
    impl_->override_state = o;
}

fusion::OperatorOverride Pipeline::override_state() const {
    std::lock_guard<std::mutex> lock(impl_->override_mutex);
    return impl_->override_state;
}

void Pipeline::emergency_stop(bool on) {
    std::lock_guard<std::mutex> lock(impl_->override_mutex);
    impl_->override_state.emergency_stop = on;
}

const FrameSource& Pipeline::source() const {
    return *impl_->source;
}
SimFrameSource* Pipeline::sim_source() {
    return impl_->sim;
}
const CameraIntrinsics& Pipeline::intrinsics() const {
    return impl_->intrinsics;
}
const CameraMount& Pipeline::mount() const {
    return impl_->mount;
}
bool Pipeline::recognition_available() const {
    return impl_->recognizer.has_value();
}
std::string Pipeline::recognition_error() const {
    return impl_->recognition_error;
}
const PipelineParams& Pipeline::params() const {
    return impl_->params;
}

}  // namespace ers::pipeline

namespace ers::pipeline {

Json to_json(const fusion::Command& c) {
    Json j = Json::object();
    j["action"] = fusion::to_string(c.action);
    j["distance_m"] = Json::number_or_null(c.distance_m);
    if (c.action == fusion::Action::ClimbStairs) {
        j["riser_m"] = Json::number_or_null(c.riser_m);
        j["tread_m"] = Json::number_or_null(c.tread_m);
        j["steps"] = c.steps;
    }
    if (c.action == fusion::Action::ClimbSlope) j["slope_deg"] = Json::number_or_null(c.slope_deg);
    j["reason"] = c.reason;
    j["manual"] = c.manual;
    return j;
}

Json to_json(const FrameResult& r) {
    Json j = Json::object();
    j["frame"] = r.frame;
    j["t"] = r.t;
    Json ms = Json::object();
    ms["track"] = r.ms.track_ms;
    ms["recognize"] = r.ms.recognize_ms;
    ms["fuse"] = r.ms.fuse_ms;
    ms["total"] = r.ms.total_ms;
    j["ms"] = ms;
    Json objects = Json::array();
    for (std::size_t i = 0; i < r.tracking.objects.size(); ++i) {
        const auto& o = r.tracking.objects[i];
        Json jo = Json::object();
        jo["id"] = o.id;
        jo["x"] = o.centre.x;
        jo["y"] = o.centre.y;
        jo["bbox"] = Json::array({o.bbox.x, o.bbox.y, o.bbox.width, o.bbox.height});
        jo["features"] = o.features;
        if (i < r.movers.size()) {
            const fusion::MoverOnFloor& m = r.movers[i];
            jo["distance_m"] = Json::number_or_null(m.distance_m);
            jo["lateral_m"] = Json::number_or_null(m.lateral_m);
            jo["cut_off"] = m.cut_off;
            jo["in_path"] = m.in_path;
        }
        objects.push_back(jo);
    }
    j["objects"] = objects;
    j["gyro_prior"] = r.gyro_prior;
    Json rec = Json::object();
    rec["ran"] = r.recognition.ran;
    rec["detected"] = r.recognition.detected;
    if (r.recognition.detected)
        rec["roi"] = Json::array(
            {r.recognition.roi.x, r.recognition.roi.y, r.recognition.roi.width, r.recognition.roi.height});
    else
        rec["roi"] = Json();
    rec["class"] = fusion::to_string(r.recognition.cls);
    rec["score"] = r.recognition.score;
    j["recognition"] = rec;
    const fusion::Verdict& v = r.verdict;
    const bool stairs = v.cls == fusion::ObstacleClass::Stairs;
    Json jv = Json::object();
    jv["class"] = fusion::to_string(v.cls);
    jv["distance_m"] = v.distance.valid ? Json::number_or_null(v.distance.distance_m) : Json();
    jv["distance_sd_m"] = v.distance.valid ? Json::number_or_null(v.distance.sd_m) : Json();
    Json sources = Json::array();
    for (auto s : {fusion::DistanceSource::Camera, fusion::DistanceSource::Ultrasonic,
                   fusion::DistanceSource::Infrared})
        if (v.distance.uses(s)) sources.push_back(fusion::to_string(s));
    jv["sources"] = sources;
    jv["riser_m"] = Json::number_or_null(v.geometry.riser_m);
    jv["tread_m"] = Json::number_or_null(v.geometry.tread_m);
    jv["steps"] = stairs && v.geometry.steps > 0 ? Json(v.geometry.steps) : Json();
    jv["slope_deg"] = Json::number_or_null(v.geometry.slope_deg);
    jv["height_m"] = Json::number_or_null(v.geometry.height_m);
    jv["width_m"] = Json::number_or_null(v.geometry.width_m);
    jv["forced"] = v.forced;
    jv["remembered"] = v.remembered;
    j["verdict"] = jv;
    j["command"] = to_json(r.command);
    return j;
}

}  // namespace ers::pipeline
