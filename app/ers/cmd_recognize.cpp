// `ers recognize`: the obstacle recogniser on an image, a directory of images, a video or a simulated walk
// (sim:SCENARIO[,seed=S,...]); one JSON object per image or frame.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <opencv2/imgcodecs.hpp>

#include "command.hpp"
#include "common/json.hpp"
#include "common/resources.hpp"
#include "options.hpp"
#include "pipeline/frame_source.hpp"
#include "recognition/obstacle_recognizer.hpp"
#include "sim/ground_truth.hpp"

namespace {

using namespace ers;
namespace fs = std::filesystem;

bool is_image_path(const fs::path& p) {
    std::string e = p.extension().string();
    std::transform(e.begin(), e.end(), e.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    for (const char* x : {".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff", ".webp", ".pgm", ".ppm", ".pnm"})
        if (e == x) return true;
    return false;
}

int run_recognize(const std::vector<std::string>& args) {
    cli::Options opts(
        "ers recognize",
        "Recognise the obstacle ahead (wall, stairs, slope or none) in an image, a directory of "
        "images, a video or sim:SCENARIO; one JSON object per image or frame.");
    auto& input =
        opts.add_positional("INPUT", "image, directory of images, video file or sim:SCENARIO[,seed=S]");
    auto& models =
        opts.add_string("models", "", "model bundle directory (default: the shipped models/obstacles)");
    auto& jsonl = opts.add_string("jsonl", "-", "where the JSON lines go: a file, or - for standard output");
    auto& frames =
        opts.add_int("frames", 0, "stop after N frames of a video or simulation (0: all; sim: 300)");
    auto& min_neighbors = opts.add_int(
        "min-neighbors", 3, "cascade detections that must agree (detectMultiScale; default: the bundle's)");
    auto& scale = opts.add_double("scale-factor", 1.15,
                                  "cascade pyramid step (detectMultiScale, > 1; default: the bundle's)");
    if (int rc = opts.parse(args); rc >= 0) return rc;

    const std::string dir = models.empty() ? resource_path("models/obstacles") : models;
    if (scale <= 1.0) {
        std::cerr << "ers recognize: --scale-factor must be > 1\n";
        return 2;
    }
    // The bundle's own detection settings (manifest "detection"), overridden only by options given.
    auto rec = recognition::ObstacleRecognizer::load(dir);
    if (!rec) {
        std::cerr << "ers recognize: " << rec.error().what() << "\n";
        return 2;
    }
    recognition::RecognizerParams rp = rec->params();
    if (opts.given("min-neighbors")) rp.min_neighbors = min_neighbors;
    if (opts.given("scale-factor")) rp.scale_factor = scale;
    rec->set_params(rp);
    ers::cli::JsonlOutput output;
    if (!output.open(jsonl, "ers recognize")) return 2;
    std::ostream* out = output.stream() ? output.stream() : &std::cout;
    int counts[4] = {0, 0, 0, 0}, unreadable = 0;
    double total_ms = 0;
    // Images are decided alone; a video's or a simulation's frames are one stream, in order, through the
    // stream call as the pipeline makes it (the bundle's track_every and evidence_frames apply).
    recognition::RecognizerStream stream;
    auto emit = [&](Json head, const cv::Mat& image, bool in_stream) {
        recognition::Recognition r = in_stream ? rec->recognize(image, stream) : rec->recognize(image);
        const Json body = recognition::to_json(r);
        for (const auto& [k, v] : body.members()) head[k] = v;
        *out << head.dump() << "\n";
        counts[static_cast<int>(r.cls)]++;
        total_ms += r.ms;
        return r;
    };

    const bool is_sim = input.rfind("sim:", 0) == 0;
    std::error_code ec;
    if (!is_sim && fs::is_directory(input, ec)) {
        std::vector<fs::path> files;
        for (const auto& e : fs::directory_iterator(input, ec))
            if (e.is_regular_file() && is_image_path(e.path())) files.push_back(e.path());
        std::sort(files.begin(), files.end());
        if (files.empty()) {
            std::cerr << "ers recognize: " << input << ": no images in the directory\n";
            return 2;
        }
        for (const auto& f : files) {
            cv::Mat img = cv::imread(f.string(), cv::IMREAD_COLOR);
            Json head = Json::object();
            head["file"] = f.string();
            if (img.empty()) {
                head["error"] = "unreadable image";
                *out << head.dump() << "\n";
                ++unreadable;
                continue;
            }
            emit(head, img, false);
        }
    } else if (!is_sim && is_image_path(input)) {
        if (!fs::exists(input, ec)) {
            std::cerr << "ers recognize: " << input << ": no such file\n";
            return 2;
        }
        cv::Mat img = cv::imread(input, cv::IMREAD_COLOR);
        Json head = Json::object();
        head["file"] = input;
        if (img.empty()) {
            head["error"] = "unreadable image";
            *out << head.dump() << "\n";
            std::cerr << "ers recognize: " << input << ": unreadable image\n";
            return 2;
        }
        emit(head, img, false);
    } else {
        auto src = pipeline::FrameSource::open(input);
        if (!src) {
            std::cerr << "ers recognize: " << src.error().what() << "\n";
            return 2;
        }
        auto* sim_src = dynamic_cast<pipeline::SimFrameSource*>(src->get());
        const int limit = frames > 0 ? frames : (sim_src ? 300 : 0);
        cv::Mat frame;
        for (int i = 0; (limit == 0 || i < limit) && (*src)->read(frame); ++i) {
            Json head = Json::object();
            head["frame"] = (*src)->index();
            // The simulator knows the truth: it rides along for whoever scores the stream.
            if (sim_src) head["truth"] = sim::to_string(sim_src->truth().obstacle.cls);
            emit(head, frame, true);
        }
    }
    out->flush();
    const int n = counts[0] + counts[1] + counts[2] + counts[3];
    std::cerr << "recognize: " << n << " recognised (wall " << counts[1] << ", stairs " << counts[2]
              << ", slope " << counts[3] << ", none " << counts[0] << ")";
    if (unreadable) std::cerr << ", " << unreadable << " unreadable skipped";
    if (n) std::cerr << ", " << total_ms / n << " ms per frame";
    std::cerr << "\n";
    return 0;
}

}  // namespace

ERS_COMMAND(recognize, "recognize",
            "recognise obstacles (wall, stairs, slope) in images, videos or sim:", run_recognize);
