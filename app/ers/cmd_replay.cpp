// `ers replay DIR`: reads a console recording (core/pipeline/recording.hpp), prints what it holds, optionally
// its recorded per-frame results as JSON lines, and optionally re-runs the pipeline on its video to compare
// the commands the pipeline gives now with those it gave while recording.
#include <fstream>
#include <iostream>
#include <map>

#include "command.hpp"
#include "options.hpp"
#include "pipeline/pipeline.hpp"
#include "pipeline/recording.hpp"

namespace {

int run_replay(const std::vector<std::string>& args) {
    ers::cli::Options opts("ers replay",
                           "Replay an ers-console recording: summary, its frame results (--jsonl), and a "
                           "re-run of the pipeline on its video (--rerun).");
    auto& dir = opts.add_positional("DIR", "recording directory (video.avi + events.jsonl)");
    auto& jsonl =
        opts.add_string("jsonl", "", "write the recorded frame results as JSON lines ('-' = stdout)");
    auto& rerun = opts.add_flag("rerun", "run the pipeline on the recorded video and compare commands");
    auto& models = opts.add_string("models", "", "model bundle for --rerun (default: the shipped one)");
    if (int rc = opts.parse(args); rc >= 0) return rc;

    auto rec = ers::pipeline::load_recording(dir);
    if (!rec) {
        std::cerr << "ers replay: " << rec.error().what() << "\n";
        return 2;
    }
    std::ostream& info = (jsonl == "-") ? std::cerr : std::cout;
    info << "recording " << rec->dir << ": source " << rec->header.source << ", " << rec->header.size.width
         << "x" << rec->header.size.height << " at " << rec->header.fps << " fps, " << rec->duration_s
         << " s, " << (rec->complete ? "closed cleanly" : "not closed (killed?)");
    if (rec->bad_lines) info << ", " << rec->bad_lines << " torn line(s)";
    info << "\n";
    for (const auto& [type, n] : rec->counts) info << "  " << type << ": " << n << "\n";

    const auto frames = rec->frames();
    std::map<std::string, int> actions;
    for (const auto* f : frames) ++actions[f->at("command").at("action").as_string()];
    for (const auto& [a, n] : actions) info << "  command " << a << ": " << n << " frames\n";

    if (!jsonl.empty()) {
        std::ofstream file;
        std::ostream* out = &std::cout;
        if (jsonl != "-") {
            file.open(jsonl);
            if (!file) {
                std::cerr << "ers replay: " << jsonl << ": cannot open for writing\n";
                return 2;
            }
            out = &file;
        }
        for (const auto* f : frames) *out << f->dump() << "\n";
    }

    if (rerun) {
        ers::pipeline::PipelineParams params;
        params.models_dir = models;
        params.require_models = false;
        auto p = ers::pipeline::Pipeline::open(rec->video_path, params);
        if (!p) {
            std::cerr << "ers replay: " << p.error().what() << "\n";
            return 2;
        }
        if (!(*p)->recognition_available())
            info << "  rerun: recognition off (" << (*p)->recognition_error() << ")\n";
        std::size_t i = 0, same = 0, compared = 0;
        while (auto r = (*p)->step()) {
            if (i < frames.size()) {
                ++compared;
                if (frames[i]->at("command").at("action").as_string() ==
                    ers::fusion::to_string(r->command.action))
                    ++same;
            }
            ++i;
        }
        info << "  rerun: " << i << " video frames (" << frames.size() << " recorded); same command on "
             << same << " of " << compared << " frames\n";
        if (i != frames.size())
            info << "  rerun: warning: the video and the event log disagree on the frame count\n";
    }
    return 0;
}

}  // namespace

ERS_COMMAND(replay, "replay", "summarise or re-run an ers-console recording", run_replay);
