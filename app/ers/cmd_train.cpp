// `ers train`: trains an obstacle-recogniser bundle (cascade.xml, pca.yml, svm-wall.yml, svm-stairs.yml,
// manifest.json) from an `ers dataset` directory or, without --data, from data the simulator makes.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <thread>

#include "command.hpp"
#include "options.hpp"
#include "pipeline/recognition_evaluation.hpp"
#include "recognition/cascade_xml.hpp"
#include "recognition/frame_cache.hpp"
#include "recognition/model_bundle.hpp"
#include "recognition/obstacle_training.hpp"
#include "sim/dataset.hpp"
#include "train_verifier.hpp"

namespace {

using namespace ers;
using recognition::ObstacleClass;

// ERS_TRAIN_CACHE=DIR (scripts/train-default-bundle.sh): the simulated frames a command draws (its data, its
// mining pools, its verifier-mining pools) are stored in DIR under a key naming every parameter that draws
// them (not the thread count: the frames do not depend on it, TrainingDeterminism), and read back bit for bit
// by any later command that asks for the same frames. Unset: nothing is stored or read.
std::string dataset_key(const sim::DatasetParams& dp) {
    char buf[256];
    std::snprintf(
        buf, sizeof buf,
        "dataset per_class=%d negatives=%d window=%d size=%dx%d seed=%llu full=%d hard=%.17g grey=1",
        dp.per_class, dp.negatives_per_class, dp.window, dp.frame_size.width, dp.frame_size.height,
        static_cast<unsigned long long>(dp.seed), dp.full_materials ? 1 : 0, dp.hard_looks);
    // --slope-lined: named only when set, so the keys of the frames drawn without it stay as they were
    if (dp.slope_lined <= 0) return buf;
    return std::string(buf) + " slope_lined=" + std::to_string(dp.slope_lined);
}

std::string streams_key(const pipeline::SimulatedFramesParams& sp) {
    std::string scen;
    for (const auto& s : sp.background_scenarios) scen += s + ",";
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "streams per_class=%d background=%d seed=%llu per_draw=%d step=%d offset=%d phases=%d "
                  "draw_offset=%llu size=%dx%d vary_camera=%d grey=%d scenarios=",
                  sp.per_class, sp.background, static_cast<unsigned long long>(sp.seed), sp.frames_per_draw,
                  sp.frame_step, sp.walk_offset_frames, sp.phase_frames,
                  static_cast<unsigned long long>(sp.draw_offset), sp.size.width, sp.size.height,
                  sp.vary_camera ? 1 : 0, sp.grey ? 1 : 0);
    if (sp.slope_lined > 0) return buf + scen + " slope_lined=" + std::to_string(sp.slope_lined);
    return buf + scen;
}

std::vector<recognition::LabelledFrame> cached_frames(
    const std::string& key, const std::function<std::vector<recognition::LabelledFrame>()>& make) {
    const char* dir = std::getenv("ERS_TRAIN_CACHE");
    return recognition::cached_frames(dir ? std::filesystem::path(dir) : std::filesystem::path(), key, make,
                                      &std::cout);
}

// --cascade-only: step 1 of train_obstacle_bundle on the same training split, cascade.xml and a manifest.
int write_cascade_only(const std::vector<recognition::LabelledFrame>& frames,
                       const recognition::ObstacleTrainingParams& tp, const std::string& out,
                       std::chrono::steady_clock::time_point t0) {
    std::vector<recognition::LabelledFrame> train, held_out;
    recognition::split_frames(frames, tp.validation_fraction, tp.seed, train, held_out);
    const auto t1 = std::chrono::steady_clock::now();
    auto cascade = recognition::train_roi_cascade(train, tp, [](const std::string& line) {
        std::cout << line << "\n" << std::flush;
    });
    if (!cascade) {
        std::cerr << "ers train: " << cascade.error().what() << "\n";
        return cascade.error().where == "data" ? 2 : 1;
    }
    const double cascade_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    recognition::CascadeXmlInfo info;
    info.boost_type = tp.cascade.boost == recognition::BoostType::Gentle ? "GAB" : "DAB";
    info.min_hit_rate = tp.cascade.min_hit_rate;
    info.max_false_alarm = tp.cascade.max_false_alarm;
    if (auto st = recognition::write_cascade_xml(
            cascade->cascade, recognition::bundle_path(out, recognition::bundle_file::kCascade), info);
        !st) {
        std::cerr << "ers train: " << st.error().what() << "\n";
        return 1;
    }
    Json m = Json::object();
    m["format"] = "ers-obstacle-bundle-1";
    m["note"] = "cascade only (ers train --cascade-only): no pca.yml or SVMs";
    m["window"] = tp.window;
    m["seed"] = static_cast<double>(tp.seed);
    m["data"] = tp.data_description;
    m["detection"] = tp.detection.to_json();
    Json c = Json::object();
    c["stages"] = static_cast<int>(cascade->cascade.stages.size());
    c["weak_classifiers"] = cascade->cascade.weak_count();
    c["weak_per_stage"] = Json::array();
    for (const auto& st : cascade->cascade.stages)
        c["weak_per_stage"].push_back(static_cast<int>(st.stumps.size()));
    c["positives"] = cascade->positives_used;
    c["stop_reason"] = cascade->stop_reason;
    c["seconds"] = cascade_s;
    m["cascade"] = c;
    std::ofstream f(recognition::bundle_path(out, recognition::bundle_file::kManifest));
    f << m.dump() << "\n";
    if (!f) {
        std::cerr << "ers train: cannot write the manifest in " << out << "\n";
        return 1;
    }
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << "train: wrote the cascade to " << out << " in " << total << " s (cascade " << cascade_s
              << " s)\n";
    return 0;
}

// Records the command that made the bundle in its manifest ("made_by"), unless one is there already.
void record_made_by(const std::string& dir, const std::vector<std::string>& args) {
    const std::string path = recognition::bundle_path(dir, recognition::bundle_file::kManifest);
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    auto m = Json::parse(text.str());
    if (!m || !m->is_object() || m->at("made_by").is_string()) return;
    std::string cmd = "ers train";
    for (const auto& a : args) cmd += " " + a;
    (*m)["made_by"] = cmd;
    std::ofstream out(path);
    out << m->dump() << "\n";
}

int run_train(const std::vector<std::string>& args) {
    cli::Options opts(
        "ers train",
        "Train the obstacle recogniser (Haar cascade ROI detector, PCA, hierarchical SVM) into a "
        "model bundle directory. Without --data the training frames come from the simulator.");
    auto& out = opts.add_string("out", "", "bundle directory to write (required unless --verifier-only)");
    auto& data =
        opts.add_string("data", "", "an `ers dataset` directory (frames + labels.jsonl) to train on");
    auto& window = opts.add_int("window", 25, "cascade detection window side in pixels: 25 or 30");
    auto& components =
        opts.add_int("components", 25, "PCA components: 25 or 50 (ROI resized to 25x25 or 50x50)");
    auto& kernel =
        opts.add_string("kernel", "rbf", "SVM kernel: linear, poly or rbf (C, gamma by cross-validation)");
    auto& per_class =
        opts.add_int("per-class", 500, "simulated obstacle frames per class (wall, slope, stairs)");
    auto& seed = opts.add_int("seed", 1, "random seed (simulated data, augmentation, splits)");
    auto& source = opts.add_string("source", "both",
                                   "simulated data without --data: dataset (random views), streams (walks "
                                   "through the built-in scenarios) or both (half each)");
    auto& boost = opts.add_string("boost", "gentle", "AdaBoost variant for the cascade: gentle or discrete");
    auto& contrast = opts.add_string(
        "contrast", "none",
        "grey-frame contrast normalisation before the cascade, in training and detection (manifest detection "
        "contrast): none, equalize (cv::equalizeHist), clahe or stretch (a gain for low-contrast frames)");
    auto& stages = opts.add_int("stages", 14, "cascade stages at most (the paper: 14)");
    auto& threads = opts.add_int("threads", 0, "worker threads (0: all cores)");
    auto& per_draw = opts.add_int(
        "frames-per-draw", 2, "simulated streams: frames taken from one scenario draw (fewer: more variety)");
    auto& max_weak = opts.add_int("max-weak", 40, "cascade: stumps per stage at most");
    auto& min_hit = opts.add_double("min-hit-rate", 0.995, "cascade: held-out hit rate each stage keeps");
    auto& max_fa =
        opts.add_double("max-false-alarm", 0.5, "cascade: held-out false alarm each stage reaches");
    auto& negatives =
        opts.add_int("negatives", 0, "cascade: bootstrapped negatives per stage (0: 1.5 x positives)");
    auto& vector = opts.add_string("vector", "gradients",
                                   "classifier ROI vector: gradients (oriented-gradient cells of the resized "
                                   "ROI) or pixels (its grey values)");
    auto& cell = opts.add_int("gradient-cell", 0,
                              "gradients: cell side in pixels of the resized ROI (0: a fifth of its side)");
    auto& cv_folds = opts.add_int("cv-folds", 3, "SVM: cross-validation folds for C and gamma");
    auto& detections = opts.add_int("classifier-detections", 2,
                                    "cascade detections per training frame among the classifier's ROIs "
                                    "(0: jittered true squares only)");
    auto& grid_step = opts.add_double("cv-grid-step", 10.0, "SVM: geometric step of the C and gamma grids");
    auto& min_size = opts.add_int("min-size", 64,
                                  "smallest detection window side, pixels of a 240-row frame (the obstacle "
                                  "range: a closer-than-3 m obstacle's context square is larger)");
    auto& row_gate = opts.add_flag(
        "row-gate",
        "learn a detection row gate from the training obstacles (manifest detection min_centre_row_px): "
        "boxes centred above the lowest obstacle centre row (1 % quantile, minus 5 % of the height) are "
        "dropped, and background windows there are not bootstrapped");
    auto& base_square = opts.add_double(
        "base-square", 0,
        "cascade positives: squares anchored on the obstacle's base at this fraction of the side (e.g. 0.75; "
        "also the manifest's detection gate_box_fraction); 0: centred on the obstacle");
    auto& gate_row = opts.add_int("gate-row", 0,
                                  "cascade: background windows whose base row (--base-square's fraction) is "
                                  "above this row of a 240-row frame are not bootstrapped (0: all)");
    auto& first_weak = opts.add_int(
        "first-stage-weak", 0, "cascade: stage k has at most min(--max-weak, N x (k+1)) stumps (0: off)");
    auto& background = opts.add_int(
        "background", 0, "simulated obstacle-free stream frames (0: 2 x the stream frames per class)");
    auto& background_scenarios = opts.add_string(
        "background-scenarios", "open-floor,people-crossing",
        "comma-separated scenarios the obstacle-free stream frames come from (their frames with no obstacle "
        "within 3 m), e.g. open-floor,people-crossing,corridor,mixed-walk,rolling-objects");
    auto& scale_factor = opts.add_double(
        "scale-factor", 1.15,
        "run-time detection pyramid step (manifest detection scale_factor; also the classifier's training "
        "detections; the cascade's bootstrapping scan stays at 1.15)");
    auto& min_neighbors = opts.add_int("min-neighbors", 3,
                                       "run-time detection: raw windows that must agree (manifest detection "
                                       "min_neighbors; also the classifier's training detections)");
    auto& cascade_only = opts.add_flag(
        "cascade-only",
        "train and write only cascade.xml and manifest.json (detection settings, cascade figures) on the "
        "same training split as the full bundle: for scoring the detector with `ers eval cascade`");
    auto& verifier_only = opts.add_flag(
        "verifier-only",
        "train only the verifier (svm-object.yml: obstacle vs background on the cascade's detections) into "
        "the existing bundle --models, with its cascade, PCA and detection settings, on its training split "
        "(window, per-class, seed, source, background scenarios or data path from its manifest; other data "
        "options as given)");
    auto& models = opts.add_string("models", "", "--verifier-only: the bundle directory to add it to");
    auto& verifier_cv = opts.add_flag(
        "verifier-cv", "--verifier-only: C and gamma by 3-fold cross-validation (default: the wall stage's)");
    auto& verifier_samples =
        opts.add_int("verifier-samples", 4000, "--verifier-only: obstacle and background ROIs each at most");
    auto& run_reference = opts.add_int(
        "run-reference-height", 0,
        "the recogniser's detection at run time: the frame searched at this height (e.g. 120; --min-size is "
        "scaled to it), for the classifier's ROIs, the held-out figures and manifest \"detection\" (0: as "
        "the "
        "cascade's training search, reference 240)");
    auto& run_neighbors =
        opts.add_int("run-min-neighbors", 0,
                     "with --run-reference-height: min_neighbors at run time (0: --min-neighbors)");
    auto& detection_jitter = opts.add_int("classifier-detection-jitter", 0,
                                          "jittered copies (scale, shift, photometric, flip) of each cascade "
                                          "detection the classifier learns from");
    auto& with_verifier = opts.add_flag(
        "with-verifier",
        "also train the verifier (svm-object.yml) into the new bundle, as --verifier-only does");
    auto& verifier_all =
        opts.add_flag("verifier-all-frames", "verifier: train on the held-out 20 % of the frames too");
    auto& verifier_jitter =
        opts.add_int("verifier-jitter", 2, "verifier: jittered true context squares per obstacle frame");
    auto& verifier_detections =
        opts.add_int("verifier-detections", 2, "verifier: detections on the truth per obstacle frame");
    auto& verifier_negatives =
        opts.add_int("verifier-negatives", 4, "verifier: detections per obstacle-free frame");
    auto& reuse_cascade = opts.add_string("reuse-cascade", "",
                                          "skip the cascade training: copy this bundle directory's "
                                          "cascade.xml (or this cascade file) and train "
                                          "only the PCA and SVMs, on the same training split");
    auto& classifier_all = opts.add_flag(
        "classifier-all-frames",
        "the PCA and SVMs also learn from the 20 % of frames held out for the manifest's validation (the "
        "cascade does not); that validation then scores the classifier on frames it saw");
    auto& samples_per_frame = opts.add_int(
        "classifier-samples", 5, "jittered true context squares per obstacle frame for the classifier");
    auto& walk_offset = opts.add_int(
        "walk-offset", 0,
        "simulated streams: each draw's frames start at a random frame in [0, N) of its walk (gait phase, "
        "distance walked; 0: the walk's first frame)");
    auto& cell_rows = opts.add_int("gradient-cell-rows", 0,
                                   "gradients: cell height in pixels of the resized ROI (0: --gradient-cell; "
                                   "e.g. 5 with 10-px cells: 5 x 10 cells, finer rows)");
    auto& svm_c = opts.add_double("svm-C", 0,
                                  "SVM stages: this C and --svm-gamma without cross-validation (0: by "
                                  "cross-validation)");
    auto& svm_gamma = opts.add_double("svm-gamma", 0, "SVM stages: gamma with --svm-C");
    auto& roi_band = opts.add_string("roi-band", "",
                                     "classifier vector from the box's rows TOP,BOTTOM (fractions of its "
                                     "height, e.g. 0.15,0.85), resized anisotropically (default: all)");
    auto& roi_widen = opts.add_double("roi-widen", 1.0,
                                      "classifier vector from the box grown by this factor horizontally "
                                      "(about its centre, clipped to the frame; default 1: the box)");
    auto& roi_signed = opts.add_flag("roi-signed",
                                     "gradients: signed orientation bins over 0..360 degrees (with --bins "
                                     "18: as many bins per 180 degrees as today's 9)");
    auto& roi_fine = opts.add_string("roi-fine-cell", "",
                                     "gradients: W[,H] appends a finer grid of W x H px cells (e.g. 5) to "
                                     "the classifier vector (default: none)");
    auto& bins = opts.add_int("bins", 9, "gradients: orientation bins");
    auto& roi_profile = opts.add_string("roi-profile", "",
                                        "LAGS[,WEIGHT]: append the vertical shape descriptor (row-profile "
                                        "autocorrelations, roi_features.hpp) to the classifier vector");
    auto& stairs_profile = opts.add_string(
        "stairs-profile", "",
        "ROWS[,SPECTRUM[,WEIGHT[,BAND_TOP,BAND_BOTTOM]]]: stage 2 (stairs vs slope) also reads the box's "
        "native-resolution row profile (ROWS resampled values of brightness and of vertical gradient, "
        "SPECTRUM spectrum bins of each; WEIGHT x the PCA features' variance, default 1; default: none)");
    auto& stairs_profile_groups = opts.add_flag(
        "stairs-profile-groups",
        "--stairs-profile: scale its four parts (brightness rows, gradient rows, spectra, statistics) as "
        "groups, each WEIGHT / 4 of the variance (default: every value standardised alike)");
    auto& stairs_side = opts.add_string(
        "stairs-side", "",
        "OUT,IN[,WEIGHT]: --stairs-profile also reads the box's two ends (a strip from OUT x the box width "
        "outside each side edge to IN x it inside: the edge's slant, its residual about a line, periodic "
        "share; 12 values, WEIGHT x the PCA features' variance, default 0.25; default: none)");
    auto& stairs_bands = opts.add_string(
        "stairs-bands", "",
        "WEIGHT: --stairs-profile also reads 5 band values of its native row profile (edge sparsity, step "
        "against seam, band-height asymmetry; WEIGHT x the PCA features' variance with the side values, "
        "overriding --stairs-side's; default: none)");
    auto& stage2_from = opts.add_string(
        "stage2-from", "",
        "keep this bundle's pca.yml and svm-wall.yml; train only stage 2 (svm-stairs.yml) on its PCA");
    auto& stage1_member = opts.add_flag(
        "stage1-member",
        "with --stage2-from: also train stage 1 again on this run's rows, after mining (which keeps the "
        "bundle's stage 1); the svm-wall.yml written is a stage-1 member (svm-wall-N.yml) for that bundle");
    auto& dataset_materials = opts.add_string(
        "dataset-materials", "pool",
        "random views: materials from a seeded pool (pool: 50 per stairs / slope surface) or drawn per item "
        "from the whole parameter space (full)");
    auto& hard_looks = opts.add_double(
        "hard-looks", 0,
        "random views: share of stairs / slope items with the confused looks (low risers, tread = riser "
        "material; planked, bricked, tiled or noisy ramps)");
    auto& slope_lined = opts.add_double(
        "slope-lined", 0,
        "training data and mining pools only: share of ramps (random views and slope-ahead draws) whose "
        "surface is wood planks or bricks (the evaluation streams never change; default 0: as before)");
    auto& walk_phases = opts.add_int(
        "walk-phases", 0,
        "simulated streams: each take at a random frame in [0, N) of its walk, skipped to without rendering "
        "(several gait phases / distances per walk; 0: --walk-offset / consecutive takes)");
    auto& mine_rounds = opts.add_int(
        "mine-rounds", 0,
        "hard-example mining for the classifier: rounds of (recognise a fresh pool, add the frames it gets "
        "wrong and a share of the right ones, retrain the head)");
    auto& mine_pool = opts.add_int("mine-pool", 400,
                                   "mining: fresh obstacle frames per class per round (training seeds only; "
                                   "split as --source, walks at random frames of their first 2 s)");
    auto& mine_keep = opts.add_double("mine-keep-right", 0.25, "mining: share of right pool frames added");
    auto& mine_source =
        opts.add_string("mine-source", "", "mining pool: dataset, streams or both (empty: as --source)");
    auto& detection_from = opts.add_string(
        "detection-from", "",
        "a bundle whose manifest \"detection\" (run-time search, votes) the new bundle gets, used for the "
        "held-out figures, mining and --with-verifier (the classifier's ROIs still from --scale-factor / "
        "--min-neighbors / --run-*)");
    auto& vmine_rounds = opts.add_int(
        "verifier-mine-rounds", 0,
        "verifier mining: rounds of (recognise a fresh pool with the verifier so far, add the detections of "
        "the frames it is to blame for: obstacle-free frames that fire, obstacle frames called none or boxed "
        "off the truth; retrain the verifier)");
    auto& vmine_none = opts.add_int("verifier-mine-none", 800,
                                    "verifier mining: fresh obstacle-free frames per round (training seeds, "
                                    "random frames of the first 2 s)");
    auto& vmine_obstacles = opts.add_int("verifier-mine-obstacles", 200,
                                         "verifier mining: fresh walk frames per class per round");
    auto& vmine_scenarios = opts.add_string("verifier-mine-scenarios", "open-floor,people-crossing",
                                            "verifier mining: scenarios of the obstacle-free pool frames");
    auto& vmine_keep = opts.add_double("verifier-mine-keep-right", 0.25,
                                       "verifier mining: share of right pool frames added");
    auto& cv_by_frame = opts.add_flag(
        "cv-by-frame",
        "SVM stages: one C and gamma for both by FRAME-disjoint cross-validation (--cv-folds folds, every "
        "ROI "
        "of a frame in one fold) over --cv-C-list x --cv-gamma-list (the final head only, when mining)");
    auto& cv_c_list =
        opts.add_string("cv-C-list", "1,10,100", "--cv-by-frame / --verifier-cv-by-frame: C grid");
    auto& cv_gamma_list =
        opts.add_string("cv-gamma-list", "0.1,0.3,1,3", "--cv-by-frame / --verifier-cv-by-frame: gamma grid");
    auto& verifier_cv_frame =
        opts.add_flag("verifier-cv-by-frame",
                      "verifier: C and gamma by frame-disjoint 3-fold cross-validation over the grids");
    auto& verifier_weight = opts.add_double(
        "verifier-obstacle-weight", 1.0, "verifier: C x this for the obstacle class (class weight; 1: none)");
    auto& prerender = opts.add_string(
        "prerender", "",
        "with ERS_TRAIN_CACHE=DIR: only draw this command's simulated frame sets into the cache and exit, a "
        "comma list of data (the training frames), mining (the --mine-rounds pools) and verifier (the "
        "--verifier-mine-rounds pools); a later command with the same data options reads them back");
    if (int rc = opts.parse(args); rc >= 0) return rc;
    const auto wants = [&prerender](const std::string& what) {
        return ("," + prerender + ",").find("," + what + ",") != std::string::npos;
    };
    if (!prerender.empty() && !std::getenv("ERS_TRAIN_CACHE")) {
        std::cerr << "ers train: --prerender needs ERS_TRAIN_CACHE=DIR\n";
        return 2;
    }
    auto parse_list = [](const std::string& text, std::vector<double>& out) {
        out.clear();
        std::stringstream list(text);
        for (std::string v; std::getline(list, v, ',');)
            if (!v.empty()) out.push_back(std::atof(v.c_str()));
        return !out.empty() && std::all_of(out.begin(), out.end(), [](double x) { return x > 0; });
    };
    std::vector<double> cv_c_values, cv_gamma_values;
    if (!parse_list(cv_c_list, cv_c_values) || !parse_list(cv_gamma_list, cv_gamma_values)) {
        std::cerr << "ers train: --cv-C-list / --cv-gamma-list want positive numbers, comma-separated\n";
        return 2;
    }
    if (!recognition::is_contrast_mode(contrast)) {
        std::cerr << "ers train: --contrast must be none, equalize, clahe or stretch\n";
        return 2;
    }
    if (verifier_only) {
        if (models.empty()) {
            std::cerr << "ers train: --verifier-only needs --models DIR\n";
            return 2;
        }
        std::string error;
        int offset = static_cast<int>(walk_offset);
        if (!cli_train::data_options_from_bundle(models, window, per_class, seed, source,
                                                 background_scenarios, data, error,
                                                 opts.given("walk-offset") ? nullptr : &offset)) {
            std::cerr << "ers train: " << error << "\n";
            return 2;
        }
        walk_offset = offset;
    } else if (out.empty()) {
        std::cerr << "ers train: --out is required\n";
        return 2;
    }

    if (window != 25 && window != 30) {
        std::cerr << "ers train: --window must be 25 or 30\n";
        return 2;
    }
    if (components != 25 && components != 50) {
        std::cerr << "ers train: --components must be 25 or 50\n";
        return 2;
    }
    auto vector_kind = recognition::roi_vector_kind_from_string(vector);
    if (!vector_kind) {
        std::cerr << "ers train: --vector: " << vector_kind.error().message << "\n";
        return 2;
    }
    if (cv_folds < 2 || grid_step <= 1.0) {
        std::cerr << "ers train: --cv-folds must be >= 2 and --cv-grid-step > 1\n";
        return 2;
    }
    auto k = recognition::svm_kernel_from_string(kernel);
    if (!k) {
        std::cerr << "ers train: --kernel: " << k.error().message << "\n";
        return 2;
    }
    if (per_class < 4) {
        std::cerr << "ers train: --per-class must be >= 4\n";
        return 2;
    }
    if (source != "dataset" && source != "streams" && source != "both") {
        std::cerr << "ers train: --source must be dataset, streams or both\n";
        return 2;
    }
    if (dataset_materials != "pool" && dataset_materials != "full") {
        std::cerr << "ers train: --dataset-materials must be pool or full\n";
        return 2;
    }
    if (boost != "gentle" && boost != "discrete") {
        std::cerr << "ers train: --boost must be gentle or discrete\n";
        return 2;
    }
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<recognition::LabelledFrame> frames;
    Json data_desc = Json::object();
    if (!data.empty()) {
        auto d = sim::read_dataset(data);
        if (!d) {
            std::cerr << "ers train: " << d.error().what() << "\n";
            return 2;
        }
        frames = pipeline::frames_from_dataset(*d);
        data_desc["source"] = "dataset directory";
        data_desc["path"] = data;
    } else if (prerender.empty() || wants("data")) {
        const int n_dataset = source == "streams" ? 0 : (source == "both" ? per_class / 2 : per_class);
        const int n_streams = per_class - n_dataset;
        if (n_dataset > 0) {
            sim::DatasetParams dp;
            dp.per_class = n_dataset;
            dp.window = window;
            dp.seed = static_cast<std::uint64_t>(seed);
            dp.threads = threads;
            dp.full_materials = dataset_materials == "full";
            dp.hard_looks = std::clamp(static_cast<double>(hard_looks), 0.0, 1.0);
            dp.slope_lined = std::clamp(static_cast<double>(slope_lined), 0.0, 1.0);
            std::cout << "data: generating " << n_dataset << " random views per class with the simulator\n"
                      << std::flush;
            auto part = cached_frames(
                dataset_key(dp), [&] { return pipeline::frames_from_dataset(sim::generate_dataset(dp)); });
            frames.insert(frames.end(), std::make_move_iterator(part.begin()),
                          std::make_move_iterator(part.end()));
        }
        if (n_streams > 0) {
            pipeline::SimulatedFramesParams sp;
            sp.per_class = n_streams;
            sp.seed = static_cast<std::uint64_t>(seed);
            sp.threads = threads;
            sp.frames_per_draw = std::max(1, static_cast<int>(per_draw));
            sp.walk_offset_frames = std::max(0, static_cast<int>(walk_offset));
            sp.phase_frames = std::max(0, static_cast<int>(walk_phases));
            sp.background = std::max(0, static_cast<int>(background));
            sp.slope_lined = std::clamp(static_cast<double>(slope_lined), 0.0, 1.0);
            sp.background_scenarios.clear();
            std::stringstream list(background_scenarios);
            for (std::string name; std::getline(list, name, ',');)
                if (!name.empty()) sp.background_scenarios.push_back(name);
            std::cout << "data: walking the built-in scenarios for " << n_streams << " frames per class\n"
                      << std::flush;
            auto part =
                cached_frames(streams_key(sp), [&] { return pipeline::simulated_training_frames(sp); });
            frames.insert(frames.end(), std::make_move_iterator(part.begin()),
                          std::make_move_iterator(part.end()));
        }
        data_desc["source"] = "simulator";
        data_desc["dataset_per_class"] = n_dataset;
        data_desc["stream_frames_per_class"] = n_streams;
        data_desc["seed"] = seed;
        data_desc["background_scenarios"] = background_scenarios;
        if (walk_offset > 0) data_desc["walk_offset_frames"] = static_cast<int>(walk_offset);
        if (walk_phases > 0) data_desc["walk_phase_frames"] = static_cast<int>(walk_phases);
        if (dataset_materials != "pool") data_desc["dataset_materials"] = dataset_materials;
        if (hard_looks > 0) data_desc["hard_looks"] = static_cast<double>(hard_looks);
        if (slope_lined > 0) data_desc["slope_lined"] = static_cast<double>(slope_lined);
    }
    int counts[4] = {0, 0, 0, 0};
    for (const auto& f : frames) counts[static_cast<int>(f.cls)]++;
    data_desc["frames"] = Json::object();
    for (ObstacleClass c :
         {ObstacleClass::Wall, ObstacleClass::Stairs, ObstacleClass::Slope, ObstacleClass::None})
        data_desc["frames"][recognition::to_string(c)] = counts[static_cast<int>(c)];
    const double data_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << "data: " << frames.size() << " frames (wall " << counts[1] << ", stairs " << counts[2]
              << ", slope " << counts[3] << ", none " << counts[0] << ") in " << data_s << " s\n"
              << std::flush;
    data_desc["seconds"] = data_s;

    recognition::ObstacleTrainingParams tp;
    tp.window = window;
    tp.components = components;
    tp.kernel = *k;
    tp.vector_kind = *vector_kind;
    tp.gradient_cell = cell;
    tp.gradient_cell_rows = std::max(0, static_cast<int>(cell_rows));
    if (!roi_band.empty() && std::sscanf(roi_band.c_str(), "%lf,%lf", &tp.vector_shape.band_top,
                                         &tp.vector_shape.band_bottom) != 2) {
        std::cerr << "ers train: --roi-band wants TOP,BOTTOM\n";
        return 2;
    }
    tp.vector_shape.widen = roi_widen;
    tp.vector_shape.signed_orientation = roi_signed;
    tp.gradient_bins = bins;
    if (!roi_fine.empty() && std::sscanf(roi_fine.c_str(), "%d,%d", &tp.vector_shape.fine_cell,
                                         &tp.vector_shape.fine_cell_rows) < 1) {
        std::cerr << "ers train: --roi-fine-cell wants W[,H]\n";
        return 2;
    }
    if (!roi_profile.empty() && std::sscanf(roi_profile.c_str(), "%d,%lf", &tp.vector_shape.profile_lags,
                                            &tp.vector_shape.profile_weight) < 1) {
        std::cerr << "ers train: --roi-profile wants LAGS[,WEIGHT]\n";
        return 2;
    }
    if (!stairs_profile.empty()) {
        {
            double band_top = 0.0, band_bottom = 1.0;
            const int got =
                std::sscanf(stairs_profile.c_str(), "%d,%d,%lf,%lf,%lf", &tp.stairs_profile.rows,
                            &tp.stairs_profile.spectrum, &tp.stairs_profile_weight, &band_top, &band_bottom);
            tp.stairs_profile.row_lo = band_top;
            tp.stairs_profile.row_hi = band_bottom;
            if (got < 1 || got == 4 || !tp.stairs_profile.check().empty() ||
                !(tp.stairs_profile_weight > 0)) {
                std::cerr << "ers train: --stairs-profile wants ROWS[,SPECTRUM[,WEIGHT[,TOP,BOTTOM]]] ("
                          << tp.stairs_profile.check() << ")\n";
                return 2;
            }
        }
    }
    if (!stairs_side.empty()) {
        const int got = std::sscanf(stairs_side.c_str(), "%lf,%lf,%lf", &tp.stairs_profile.side_out,
                                    &tp.stairs_profile.side_in, &tp.stairs_side_weight);
        if (got < 2 || !tp.stairs_profile.enabled() || !tp.stairs_profile.has_side() ||
            !tp.stairs_profile.check().empty() || !(tp.stairs_side_weight > 0)) {
            std::cerr << "ers train: --stairs-side wants OUT,IN[,WEIGHT] with --stairs-profile ("
                      << tp.stairs_profile.check() << ")\n";
            return 2;
        }
    }
    if (!stairs_bands.empty()) {
        tp.stairs_profile.bands = true;
        if (std::sscanf(stairs_bands.c_str(), "%lf", &tp.stairs_side_weight) != 1 ||
            !tp.stairs_profile.enabled() || !(tp.stairs_side_weight > 0)) {
            std::cerr << "ers train: --stairs-bands wants WEIGHT (> 0) with --stairs-profile\n";
            return 2;
        }
    }
    tp.stairs_profile_by_group = stairs_profile_groups;
    tp.stage2_from = stage2_from;
    if (stage1_member && stage2_from.empty()) {
        std::cerr << "ers train: --stage1-member needs --stage2-from\n";
        return 2;
    }
    tp.stage1_member = stage1_member;
    tp.svm.k_fold = cv_folds;
    tp.classifier_detections_per_frame = std::max(0, static_cast<int>(detections));
    tp.classifier_all_frames = classifier_all;
    tp.classifier_detection_jitter = std::max(0, static_cast<int>(detection_jitter));
    tp.classifier_samples_per_frame = std::max(1, static_cast<int>(samples_per_frame));
    tp.svm.grid_step = grid_step;
    if (svm_c > 0 && svm_gamma > 0) {
        tp.svm.cross_validate = false;
        tp.svm.C = svm_c;
        tp.svm.gamma = svm_gamma;
    }
    tp.cv_by_frame = cv_by_frame;
    tp.cv_C = cv_c_values;
    tp.cv_gamma = cv_gamma_values;
    tp.seed = static_cast<std::uint64_t>(seed);
    tp.threads = threads;
    tp.cascade.max_stages = stages;
    tp.cascade.max_weak_per_stage = std::max(1, static_cast<int>(max_weak));
    tp.cascade.min_hit_rate = min_hit;
    tp.cascade.max_false_alarm = max_fa;
    tp.cascade.negatives_per_stage = std::max(0, static_cast<int>(negatives));
    tp.detection.min_size_px = std::max(0, static_cast<int>(min_size));
    tp.detection.contrast = contrast;
    tp.detection.reference_height = 240;  // the simulator's frames; photographs of other sizes scale
    tp.cascade.boost = boost == "gentle" ? recognition::BoostType::Gentle : recognition::BoostType::Discrete;
    tp.cascade.first_stage_weak = std::max(0, static_cast<int>(first_weak));
    if (base_square > 0) {
        tp.cascade.positive_base_fraction = base_square;
        tp.detection.gate_box_fraction = base_square;
    }
    tp.cascade.gate_row_px = std::max(0, static_cast<int>(gate_row));
    tp.cascade.gate_box_fraction = tp.detection.gate_box_fraction;
    tp.detection.scale_factor = std::max(1.01, static_cast<double>(scale_factor));
    tp.detection.min_neighbors = std::max(0, static_cast<int>(min_neighbors));
    if (row_gate) {
        std::vector<recognition::LabelledFrame> train, held_out;
        recognition::split_frames(frames, tp.validation_fraction, tp.seed, train, held_out);
        std::vector<cv::Rect> rois;
        std::vector<cv::Size> sizes;
        for (const auto& f : train)
            if (f.cls != ObstacleClass::None && f.roi.area() > 0) {
                rois.push_back(f.roi);
                sizes.push_back(f.image.size());
            }
        tp.detection.min_centre_row_px =
            recognition::centre_row_gate(rois, sizes, tp.detection.reference_height);
        std::cout << "row gate: detection boxes centred above row " << tp.detection.min_centre_row_px
                  << " of " << tp.detection.reference_height << " are dropped\n";
    }
    if (run_reference > 0) {
        recognition::RecognizerParams run = tp.detection;
        run.reference_height = static_cast<int>(run_reference);
        run.min_size_px = static_cast<int>(std::lround(
            tp.detection.min_size_px * static_cast<double>(run_reference) / tp.detection.reference_height));
        if (run_neighbors > 0) run.min_neighbors = static_cast<int>(run_neighbors);
        tp.run_detection = run;
    }
    if (!detection_from.empty()) {
        const std::string path =
            std::filesystem::is_directory(detection_from)
                ? recognition::bundle_path(detection_from, recognition::bundle_file::kManifest)
                : detection_from;
        std::ifstream in(path);
        std::stringstream text;
        text << in.rdbuf();
        auto m = Json::parse(text.str());
        if (!in || !m || !m->is_object() || !m->at("detection").is_object()) {
            std::cerr << "ers train: --detection-from: no manifest with \"detection\" at " << path << "\n";
            return 2;
        }
        tp.manifest_detection = recognition::RecognizerParams::from_json(m->at("detection"));
    }
    if (mine_rounds > 0 && data.empty()) {
        tp.mine_rounds = static_cast<int>(mine_rounds);
        tp.mine_keep_right = std::clamp(static_cast<double>(mine_keep), 0.0, 1.0);
        const int pool_n = std::max(1, static_cast<int>(mine_pool));
        const std::string ms = mine_source.empty() ? source : mine_source;
        if (ms != "dataset" && ms != "streams" && ms != "both") {
            std::cerr << "ers train: --mine-source must be dataset, streams or both\n";
            return 2;
        }
        const int pool_dataset = ms == "streams" ? 0 : (ms == "both" ? pool_n / 2 : pool_n);
        const bool full = dataset_materials == "full";
        const double hard = std::clamp(static_cast<double>(hard_looks), 0.0, 1.0);
        const double lined = std::clamp(static_cast<double>(slope_lined), 0.0, 1.0);
        const int s = static_cast<int>(seed), th = static_cast<int>(threads);
        tp.mine_pool = [pool_n, pool_dataset, full, hard, lined, s, th](int round) {
            std::vector<recognition::LabelledFrame> pool;
            if (pool_dataset > 0) {  // other dataset seeds: other views, materials, light
                sim::DatasetParams dp;
                dp.per_class = pool_dataset;
                dp.negatives_per_class = 1;
                dp.seed = static_cast<std::uint64_t>(s) + 1000ull * static_cast<std::uint64_t>(round + 1);
                dp.threads = th;
                dp.full_materials = full;
                dp.hard_looks = hard;
                dp.slope_lined = lined;
                pool = cached_frames(dataset_key(dp), [&] {
                    return pipeline::frames_from_dataset(sim::generate_dataset(dp));
                });
            }
            if (pool_n - pool_dataset > 0) {  // scenario draws seed * 1e6 + 500000 + 100000 x round + k
                pipeline::SimulatedFramesParams sp;
                sp.per_class = pool_n - pool_dataset;
                sp.background = -1;
                sp.seed = static_cast<std::uint64_t>(s);
                sp.draw_offset = 500000ull + 100000ull * static_cast<std::uint64_t>(round);
                sp.frames_per_draw = 1;
                sp.phase_frames = 60;
                sp.slope_lined = lined;
                sp.threads = th;
                auto part =
                    cached_frames(streams_key(sp), [&] { return pipeline::simulated_training_frames(sp); });
                pool.insert(pool.end(), std::make_move_iterator(part.begin()),
                            std::make_move_iterator(part.end()));
            }
            std::cout << "mining: pool of " << pool.size() << " frames for round " << round + 1 << "\n"
                      << std::flush;
            return pool;
        };
    }
    tp.data_description = data_desc;
    if (!reuse_cascade.empty()) {
        tp.reuse_cascade = std::filesystem::is_directory(reuse_cascade)
                               ? recognition::bundle_path(reuse_cascade, recognition::bundle_file::kCascade)
                               : reuse_cascade;
        if (!std::filesystem::exists(tp.reuse_cascade)) {
            std::cerr << "ers train: --reuse-cascade: no " << tp.reuse_cascade << "\n";
            return 2;
        }
    }
    if (cascade_only) return write_cascade_only(frames, tp, out, t0);
    cli_train::VerifierCliOptions vo;
    vo.cross_validate = verifier_cv;
    vo.cv_by_frame = verifier_cv_frame;
    vo.obstacle_weight = std::max(1e-3, static_cast<double>(verifier_weight));
    vo.cv_C = cv_c_values;
    vo.cv_gamma = cv_gamma_values;
    vo.max_samples = std::max(2, static_cast<int>(verifier_samples));
    vo.threads = threads;
    vo.all_frames = verifier_all;
    vo.jittered_positives = static_cast<int>(verifier_jitter);
    vo.positive_detections = static_cast<int>(verifier_detections);
    vo.negative_detections = static_cast<int>(verifier_negatives);
    if (vmine_rounds > 0 && data.empty()) {
        vo.mine_rounds = static_cast<int>(vmine_rounds);
        vo.mine_keep_right = std::clamp(static_cast<double>(vmine_keep), 0.0, 1.0);
        pipeline::SimulatedFramesParams sp;
        sp.per_class = std::max(0, static_cast<int>(vmine_obstacles));
        sp.background = std::max(1, static_cast<int>(vmine_none));
        sp.background_scenarios.clear();
        std::stringstream list(vmine_scenarios);
        for (std::string name; std::getline(list, name, ',');)
            if (!name.empty()) sp.background_scenarios.push_back(name);
        sp.seed = static_cast<std::uint64_t>(seed);
        sp.frames_per_draw = 1;
        sp.phase_frames = 60;
        sp.threads = threads;
        vo.mine_pool = [sp](int round) {  // scenario draws seed * 1e6 + 800000 + 100000 x round + k
            pipeline::SimulatedFramesParams p = sp;
            p.draw_offset = 800000ull + 100000ull * static_cast<std::uint64_t>(round);
            auto pool = cached_frames(streams_key(p), [&] { return pipeline::simulated_training_frames(p); });
            std::cout << "verifier mining: pool of " << pool.size() << " frames for round " << round + 1
                      << "\n"
                      << std::flush;
            return pool;
        };
    }
    if (!prerender.empty()) {
        if (wants("mining") && tp.mine_pool)
            for (int r = 0; r < tp.mine_rounds; ++r) tp.mine_pool(r);
        if (wants("verifier") && vo.mine_pool)
            for (int r = 0; r < vo.mine_rounds; ++r) vo.mine_pool(r);
        const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::cout << "train: prerendered " << prerender << " in " << total << " s\n";
        return 0;
    }
    if (verifier_only) return cli_train::train_verifier_into(frames, tp, models, vo);
    auto rep = recognition::train_obstacle_bundle(frames, tp, out, [](const std::string& line) {
        std::cout << line << "\n" << std::flush;
    });
    if (!rep) {
        std::cerr << "ers train: " << rep.error().what() << "\n";
        return rep.error().where == "data" ? 2 : 1;
    }
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << "train: wrote " << out << " in " << total << " s (data " << data_s << " s, cascade "
              << rep->seconds_cascade << " s, classifier " << rep->seconds_classifier << " s), "
              << std::thread::hardware_concurrency() << " hardware threads\n";
    int rc = 0;
    if (with_verifier) rc = cli_train::train_verifier_into(frames, tp, out, vo);
    if (rc == 0) record_made_by(out, args);
    return rc;
}

}  // namespace

ERS_COMMAND(train, "train", "train the obstacle recogniser into a model bundle (cascade, PCA, SVMs)",
            run_train);
