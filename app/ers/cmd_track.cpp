// `ers track INPUT`: the moving-object tracker (paper 2.2, or the ego-motion tracker) on a video, an image
// sequence, a camera or the simulator; JSON lines per frame and an annotated video.
#include <fstream>
#include <iostream>
#include <memory>
#include <opencv2/videoio.hpp>

#include "command.hpp"
#include "common/json.hpp"
#include "options.hpp"
#include "pipeline/frame_source.hpp"
#include "pipeline/gyro_window.hpp"
#include "tracking/track_drawing.hpp"
#include "tracking/tracker.hpp"

namespace {

ers::Json to_json(const ers::tracking::TrackResult& r) {
    ers::Json line = ers::Json::object();
    line["frame"] = r.frame;
    line["ms"] = r.ms;
    ers::Json objects = ers::Json::array();
    for (const auto& o : r.objects) {
        ers::Json j = ers::Json::object();
        j["id"] = o.id;
        j["x"] = static_cast<double>(o.centre.x);
        j["y"] = static_cast<double>(o.centre.y);
        j["bbox"] = ers::Json::array({o.bbox.x, o.bbox.y, o.bbox.width, o.bbox.height});
        j["features"] = o.features;
        objects.push_back(std::move(j));
    }
    line["objects"] = std::move(objects);
    return line;
}

int run_track(const std::vector<std::string>& args) {
    ers::cli::Options opts(
        "ers track",
        "Track moving objects (paper 2.2: modified optical flow; or the ego-motion tracker).\n"
        "INPUT: a video file, an image sequence (frames/%06d.png), cam:N (V4L2) or\n"
        "sim:SCENARIO[,seed=S,camera=fixed|walking,size=WxH,frames=N].");
    auto& input = opts.add_positional("INPUT", "video file, image pattern, cam:N or sim:SCENARIO[,...]");
    auto& method_text = opts.add_string("method", "paper", "paper | egomotion");
    auto& features = opts.add_int("features", 300, "corners to track (paper: 200, 300, 400)");
    auto& clusters = opts.add_int("clusters", 2, "K-means clusters for the paper method (>= 2)");
    auto& jsonl = opts.add_string("jsonl", "", "write one JSON object per frame to FILE ('-' = stdout)");
    auto& annotate =
        opts.add_string("annotate", "", "write the frames with flow and objects drawn (MJPG .avi)");
    auto& gyro_mode = opts.add_string(
        "gyro", "auto",
        "the gyro's rotation prior for the egomotion method: auto (when the input carries telemetry: "
        "sim:), on (an error without telemetry), off (image only)");
    auto& max_frames = opts.add_int("frames", 0,
                                    "stop after N frames (0 = the whole input; needed for cam: "
                                    "and sim: without frames=)");
    if (int rc = opts.parse(args); rc >= 0) return rc;

    auto method = ers::tracking::method_from_string(method_text);
    if (!method) {
        std::cerr << "ers track: " << method.error().what() << "\n";
        return 2;
    }
    ers::tracking::TrackerParams params;
    params.features = features;
    params.clusters = clusters;
    if (auto ok = ers::tracking::validate(params); !ok) {
        std::cerr << "ers track: --" << ok.error().where << ": " << ok.error().message << "\n";
        return 2;
    }
    if (max_frames < 0) {
        std::cerr << "ers track: --frames: must be >= 0\n";
        return 2;
    }
    auto source = ers::pipeline::FrameSource::open(input);
    if (!source) {
        std::cerr << "ers track: cannot open input " << source.error().what() << "\n";
        return 2;
    }
    // Only the simulator carries telemetry; a video or a camera has none (the console gets the robot's
    // over the link).
    auto* sim_source = dynamic_cast<ers::pipeline::SimFrameSource*>(source->get());
    if (gyro_mode != "auto" && gyro_mode != "on" && gyro_mode != "off") {
        std::cerr << "ers track: --gyro: expected auto, on or off, got '" << gyro_mode << "'\n";
        return 2;
    }
    if (gyro_mode == "on" && !sim_source) {
        std::cerr << "ers track: --gyro on: input " << input << " carries no telemetry (only sim: does)\n";
        return 2;
    }
    const bool use_gyro = gyro_mode != "off" && sim_source != nullptr;
    ers::pipeline::GyroWindow gyro;
    ers::cli::JsonlOutput output;
    if (!output.open(jsonl, "ers track")) return 2;
    std::ostream* out = output.stream();
    auto tracker = ers::tracking::make_tracker(*method, params);
    cv::VideoWriter writer;
    cv::Mat frame;
    int n = 0;
    double total_ms = 0;
    int with_objects = 0;
    while ((max_frames == 0 || n < max_frames) && (*source)->read(frame)) {
        if (use_gyro) {
            gyro.add(sim_source->telemetry());
            if (auto R = gyro.rotation_to(sim_source->truth().t)) tracker->set_rotation_prior(*R);
        }
        auto result = tracker->process(frame);
        total_ms += result.ms;
        with_objects += result.objects.empty() ? 0 : 1;
        if (out) *out << to_json(result).dump() << "\n";
        if (!annotate.empty()) {
            if (!writer.isOpened()) {
                const double fps = (*source)->fps() > 0 ? (*source)->fps() : 30.0;
                writer.open(annotate, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, frame.size());
                if (!writer.isOpened()) {
                    std::cerr << "ers track: cannot write video " << annotate << "\n";
                    return 2;
                }
            }
            cv::Mat drawn = frame.clone();
            ers::tracking::draw_tracking(drawn, result);
            writer.write(drawn);
        }
        ++n;
    }
    if (out) out->flush();
    if (out && !*out) {
        std::cerr << "ers track: error writing " << jsonl << "\n";
        return 1;
    }
    std::cerr << "ers track: " << n << " frames, " << with_objects << " with moving objects, "
              << (n ? total_ms / n : 0.0) << " ms/frame (" << ers::tracking::to_string(*method) << ", "
              << features << " features" << (use_gyro ? ", gyro prior" : "") << ")\n";
    return 0;
}

}  // namespace

ERS_COMMAND(track, "track", "track moving objects in a video, image sequence, camera or the simulator",
            run_track);
