#include "train_verifier.hpp"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>

#include "recognition/model_bundle.hpp"
#include "recognition/verifier_training.hpp"

namespace ers::cli_train {

namespace {
Result<Json> read_manifest(const std::string& dir) {
    const std::string path = recognition::bundle_path(dir, recognition::bundle_file::kManifest);
    std::ifstream in(path);
    if (!in) return Error{"missing or unreadable manifest", path};
    std::stringstream text;
    text << in.rdbuf();
    auto m = Json::parse(text.str());
    if (!m) return Error{"malformed manifest: " + m.error().what(), path};
    if (!m->is_object()) return Error{"malformed manifest: not a JSON object", path};
    return *m;
}
}  // namespace

bool data_options_from_bundle(const std::string& dir, int& window, int& per_class, int& seed,
                              std::string& source, std::string& background_scenarios, std::string& data_path,
                              std::string& error, int* walk_offset) {
    auto m = read_manifest(dir);
    if (!m) {
        error = m.error().what();
        return false;
    }
    window = static_cast<int>(m->at("window").as_number(window));
    const Json& d = m->at("data");
    if (!d.is_object()) return true;
    const std::string src = d.at("source").as_string();
    if (src == "dataset directory") {
        if (d.at("path").is_string()) data_path = d.at("path").as_string();
        return true;
    }
    const int n_dataset = static_cast<int>(d.at("dataset_per_class").as_number(-1));
    const int n_streams = static_cast<int>(d.at("stream_frames_per_class").as_number(-1));
    if (n_dataset >= 0 && n_streams >= 0) {
        per_class = n_dataset + n_streams;
        source = n_dataset == 0 ? "streams" : (n_streams == 0 ? "dataset" : "both");
    }
    seed = static_cast<int>(d.at("seed").as_number(seed));
    if (walk_offset) *walk_offset = static_cast<int>(d.at("walk_offset_frames").as_number(*walk_offset));
    if (d.at("background_scenarios").is_string())
        background_scenarios = d.at("background_scenarios").as_string();
    return true;
}

int train_verifier_into(const std::vector<recognition::LabelledFrame>& frames,
                        const recognition::ObstacleTrainingParams& tp, const std::string& dir,
                        const VerifierCliOptions& opts) {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    auto bundle = recognition::ModelBundle::load(dir);
    if (!bundle) {
        std::cerr << "ers train: " << bundle.error().what() << "\n";
        return 2;
    }
    std::vector<recognition::LabelledFrame> train, held_out;
    recognition::split_frames(frames, tp.validation_fraction, tp.seed, train, held_out);
    recognition::VerifierTrainingParams vp;
    vp.detection = recognition::RecognizerParams::from_json(bundle->manifest.at("detection"));
    vp.seed = tp.seed;
    vp.threads = opts.threads;
    vp.max_samples = opts.max_samples;
    vp.cross_validate = opts.cross_validate;
    vp.cv_by_frame = opts.cv_by_frame;
    vp.obstacle_weight = opts.obstacle_weight;
    vp.cv_C = opts.cv_C;
    vp.cv_gamma = opts.cv_gamma;
    vp.augment = tp.augment;
    vp.jittered_positives = std::max(0, opts.jittered_positives);
    vp.positive_detections = std::max(0, opts.positive_detections);
    vp.negative_detections = std::max(0, opts.negative_detections);
    if (const auto& w = bundle->svm.wall_stage(); w) {
        vp.C = w->getC();
        vp.gamma = w->getGamma();
    }
    const std::string cascade_path = recognition::bundle_path(dir, recognition::bundle_file::kCascade);
    std::cout << "verifier: " << train.size() << " training frames, " << held_out.size()
              << " held out; cascade, PCA and detection of " << dir << "\n"
              << std::flush;
    std::vector<recognition::LabelledFrame> all;
    if (opts.all_frames) {
        all = train;
        all.insert(all.end(), held_out.begin(), held_out.end());
    }
    std::vector<recognition::LabelledFrame> used = opts.all_frames ? all : train;
    std::vector<recognition::VerifierSample> pos, neg;
    if (bundle->pca.empty()) {
        std::cerr << "ers train: no PCA to train the verifier on\n";
        return 1;
    }
    if (auto st = recognition::verifier_training_samples(used, cascade_path, vp, pos, neg); !st) {
        std::cerr << "ers train: " << st.error().what() << "\n";
        return 1;
    }
    auto v = recognition::train_verifier_on(used, pos, neg, bundle->pca, vp);
    if (!v) {
        std::cerr << "ers train: " << v.error().what() << "\n";
        return v.error().where == "data" ? 2 : 1;
    }
    const std::string svm_path = recognition::bundle_path(dir, recognition::bundle_file::kSvmObject);
    Json mining = Json::array();
    for (int round = 0; round < opts.mine_rounds && opts.mine_pool; ++round) {
        const auto tr = Clock::now();
        try {
            v->svm->save(svm_path);
        } catch (const cv::Exception& e) {
            std::cerr << "ers train: cannot write " << svm_path << ": " << e.what() << "\n";
            return 1;
        }
        auto rec = recognition::ObstacleRecognizer::load(dir);
        if (!rec) {
            std::cerr << "ers train: " << rec.error().what() << "\n";
            return 1;
        }
        std::vector<recognition::LabelledFrame> pool = opts.mine_pool(round);
        recognition::VerifierMiningRound mr;
        const std::vector<int> hard = recognition::verifier_hard_frames(
            *rec, pool, vp.positive_overlap, opts.mine_keep_right,
            tp.seed * 7919ull + static_cast<std::uint64_t>(round), opts.threads, mr);
        std::vector<recognition::LabelledFrame> hard_frames;
        for (int k : hard) hard_frames.push_back(pool[static_cast<std::size_t>(k)]);
        auto more = recognition::verifier_samples(hard_frames, cascade_path, vp, /*with_jitter=*/true);
        if (!more) {
            std::cerr << "ers train: " << more.error().what() << "\n";
            return 1;
        }
        const int base = static_cast<int>(used.size());
        for (auto& f : hard_frames) used.push_back(std::move(f));
        for (auto s : *more) {
            s.frame += base;
            (s.obstacle ? pos : neg).push_back(s);
            (s.obstacle ? mr.added_positives : mr.added_negatives)++;
        }
        v = recognition::train_verifier_on(used, pos, neg, bundle->pca, vp);
        if (!v) {
            std::cerr << "ers train: " << v.error().what() << "\n";
            return v.error().where == "data" ? 2 : 1;
        }
        mr.seconds = std::chrono::duration<double>(Clock::now() - tr).count();
        std::cout << "verifier mining round " << round + 1 << ": " << mr.pool_none
                  << " obstacle-free frames, " << mr.fired_none << " fired; " << mr.pool_obstacle
                  << " obstacle frames, " << mr.lost_obstacle << " called none, " << mr.wrong_box
                  << " box off the truth; " << mr.added_frames << " frames added (" << mr.added_positives
                  << " obstacle, " << mr.added_negatives << " background ROIs); " << v->describe << " ("
                  << mr.seconds << " s)\n"
                  << std::flush;
        mining.push_back(mr.to_json());
    }
    const double train_s = std::chrono::duration<double>(Clock::now() - t0).count();
    std::cout << "verifier: " << v->positives << " obstacle ROIs, " << v->negatives << " background ROIs; "
              << v->describe << " (" << train_s << " s)\n"
              << std::flush;
    if (!v->cv_note.empty()) std::cout << "verifier: frame-disjoint cross-validation: " << v->cv_note << "\n";
    auto score = recognition::score_verifier(v->svm, held_out, cascade_path, bundle->pca, vp);
    if (!score) {
        std::cerr << "ers train: " << score.error().what() << "\n";
        return 1;
    }
    std::cout << "verifier held-out detections: " << score->positives_kept << " / " << score->positives
              << " obstacle kept, " << score->negatives_rejected << " / " << score->negatives
              << " background rejected\n";
    try {
        v->svm->save(svm_path);
    } catch (const cv::Exception& e) {
        std::cerr << "ers train: cannot write " << svm_path << ": " << e.what() << "\n";
        return 1;
    }
    Json m = bundle->manifest;
    Json vj = Json::object();
    vj["file"] = recognition::bundle_file::kSvmObject;
    vj["kernel"] = v->describe;
    vj["positives"] = v->positives;
    vj["negatives"] = v->negatives;
    vj["cross_validated"] = opts.cross_validate;
    if (opts.cv_by_frame) vj["cv_by_frame"] = v->cv_note;
    if (opts.obstacle_weight != 1.0) vj["obstacle_weight"] = opts.obstacle_weight;
    vj["frames"] = opts.all_frames ? "all (validation frames included)" : "training split";
    vj["jittered_positives"] = vp.jittered_positives;
    vj["positive_detections"] = vp.positive_detections;
    vj["negative_detections"] = vp.negative_detections;
    vj["held_out"] = score->to_json();
    if (mining.size() > 0) {
        Json mj = Json::object();
        mj["keep_right"] = opts.mine_keep_right;
        mj["per_round"] = mining;
        vj["mining"] = mj;
    }
    vj["seconds"] = std::chrono::duration<double>(Clock::now() - t0).count();
    m["verifier"] = vj;
    const std::string manifest_path = recognition::bundle_path(dir, recognition::bundle_file::kManifest);
    std::ofstream out(manifest_path);
    out << m.dump() << "\n";
    if (!out) {
        std::cerr << "ers train: cannot write " << manifest_path << "\n";
        return 1;
    }
    std::cout << "train: wrote " << svm_path << " in " << vj.at("seconds").as_number(0) << " s\n";
    return 0;
}

}  // namespace ers::cli_train
