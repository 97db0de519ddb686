// `ers eval classifier`: the recogniser's classifier alone (ROI vector, PCA, hierarchical SVM) on TRUE ROIs,
// without the cascade, for fast iteration on the ROI vector and the SVM. The labelled frames are rendered
// once into a cache directory (training frames as `ers train` makes them; held-out streams as
// `ers eval recognition` renders them) and every later run only trains and scores the classifier.
//   ers eval classifier --cache /tmp/roi-cache --vector grad --components 50 --kernel rbf
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "command.hpp"
#include "options.hpp"
#include "pipeline/recognition_evaluation.hpp"
#include "recognition/model_bundle.hpp"
#include "recognition/obstacle_training.hpp"
#include "recognition/training_samples.hpp"
#include "sim/dataset.hpp"
#include "sim/robot.hpp"
#include "sim/scenario.hpp"

namespace {

using namespace ers;
using recognition::LabelledFrame;
using recognition::ObstacleClass;
namespace fs = std::filesystem;

// One cached frame: grey image, truth, and the held-out stream it came from (-1 for training frames).
struct CachedFrame {
    LabelledFrame frame;
    int stream = -1;
};

bool write_cache(const std::string& dir, const std::string& part, const std::vector<CachedFrame>& frames) {
    fs::create_directories(fs::path(dir) / part);
    std::ofstream idx(fs::path(dir) / (part + ".txt"));
    for (std::size_t i = 0; i < frames.size(); ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "%06zu.png", i);
        const auto& f = frames[i].frame;
        if (!cv::imwrite((fs::path(dir) / part / name).string(), f.image)) return false;
        idx << name << ' ' << static_cast<int>(f.cls) << ' ' << f.roi.x << ' ' << f.roi.y << ' '
            << f.roi.width << ' ' << f.roi.height << ' ' << frames[i].stream << '\n';
    }
    return static_cast<bool>(idx);
}

std::vector<CachedFrame> read_cache(const std::string& dir, const std::string& part) {
    std::vector<CachedFrame> out;
    std::ifstream idx(fs::path(dir) / (part + ".txt"));
    std::string name;
    int cls = 0;
    CachedFrame c;
    while (idx >> name >> cls >> c.frame.roi.x >> c.frame.roi.y >> c.frame.roi.width >> c.frame.roi.height >>
           c.stream) {
        c.frame.cls = static_cast<ObstacleClass>(cls);
        c.frame.image = cv::imread((fs::path(dir) / part / name).string(), cv::IMREAD_GRAYSCALE);
        if (!c.frame.image.empty()) out.push_back(c);
    }
    return out;
}

// Training frames as `ers train` makes them without --data (--source both): half random views, half walks
// with one frame per draw. Obstacle frames only (the classifier never sees the others).
std::vector<CachedFrame> training_frames(int per_class, std::uint64_t seed, int threads) {
    std::vector<CachedFrame> out;
    sim::DatasetParams dp;
    dp.per_class = per_class / 2;
    dp.negatives_per_class = 1;
    dp.seed = seed;
    dp.threads = threads;
    for (auto& f : pipeline::frames_from_dataset(sim::generate_dataset(dp)))
        if (f.cls != ObstacleClass::None) out.push_back({std::move(f), -1});
    pipeline::SimulatedFramesParams sp;
    sp.per_class = per_class - per_class / 2;
    sp.background = 1;
    sp.seed = seed;
    sp.threads = threads;
    sp.frames_per_draw = 1;
    for (auto& f : pipeline::simulated_training_frames(sp))
        if (f.cls != ObstacleClass::None) out.push_back({std::move(f), -1});
    return out;
}

// Held-out streams exactly as run_recognition_evaluation renders them (same seeds, default camera mount);
// obstacle frames only, grey.
std::vector<CachedFrame> held_out_frames(int streams, int frames, std::uint64_t seed, int threads) {
    const char* scenarios[] = {"wall-ahead", "slope-ahead", "stairs-ahead"};
    const int jobs = 3 * streams;
    std::vector<std::vector<CachedFrame>> per(static_cast<std::size_t>(jobs));
    recognition::parallel_chunks(jobs, threads, [&](int b, int e) {
        for (int j = b; j < e; ++j) {
            const int c = j / streams, i = j % streams;
            const std::uint64_t s = 900000000ull + seed * 1000ull + static_cast<std::uint64_t>(c * 100 + i);
            auto sc = sim::load_scenario(scenarios[c], s);
            if (!sc) continue;
            sim::SimulatedRobot robot(std::move(*sc), {320, 240}, s);
            for (int f = 0; f < frames; ++f) {
                auto fr = robot.next_frame();
                if (fr.truth.obstacle.cls == ObstacleClass::None) continue;
                const auto& r = fr.truth.obstacle.roi;
                if (r[2] * r[3] <= 0) continue;
                cv::Mat g;
                cv::cvtColor(fr.image, g, cv::COLOR_BGR2GRAY);
                per[static_cast<std::size_t>(j)].push_back(
                    {{g, fr.truth.obstacle.cls, cv::Rect(r[0], r[1], r[2], r[3])}, j});
            }
        }
    });
    std::vector<CachedFrame> out;
    for (auto& v : per)
        for (auto& f : v) out.push_back(std::move(f));
    return out;
}

// A grid image of ROI vectors (each rescaled to 0..255), `cols` per row, for looking at what the PCA sees.
cv::Mat montage(const std::vector<cv::Mat>& rows, int side, int cols) {
    const int n = static_cast<int>(rows.size());
    const int r = std::max(1, (n + cols - 1) / cols);
    cv::Mat out(r * (side + 1), cols * (side + 1), CV_8U, cv::Scalar(128));
    for (int k = 0; k < n; ++k) {
        cv::Mat v = rows[static_cast<std::size_t>(k)].reshape(1, side), u;
        cv::normalize(v, u, 0, 255, cv::NORM_MINMAX, CV_8U);
        u.copyTo(out(cv::Rect((k % cols) * (side + 1), (k / cols) * (side + 1), side, side)));
    }
    return out;
}

int run_eval_classifier(const std::vector<std::string>& args) {
    cli::Options opts("ers eval classifier",
                      "The obstacle classifier alone (ROI vector, PCA, hierarchical SVM) trained on jittered "
                      "true ROIs of the training frames and scored on the TRUE ROIs (context squares) of "
                      "held-out streams; frames are rendered once into --cache.");
    auto& cache =
        opts.add_string("cache", "", "cache directory of rendered frames (made when missing)", true);
    auto& per_class = opts.add_int("per-class", 400, "training obstacle frames per class (as ers train)");
    auto& streams = opts.add_int("streams", 10, "held-out streams per category");
    auto& frames = opts.add_int("frames", 60, "frames per held-out stream");
    auto& seed = opts.add_int("seed", 1, "seed of training data and held-out streams (as ers eval)");
    auto& test_seed =
        opts.add_int("test-seed", 0, "seed of the held-out streams when other than --seed (0: --seed)");
    auto& components = opts.add_int("components", 50, "PCA components");
    auto& side = opts.add_int("side", 0, "ROI side in pixels (0: 25 for 25 components, else 50)");
    auto& vector = opts.add_string("vector", "pixels", "ROI vector kind (recognition/roi_features.hpp)");
    auto& kernel = opts.add_string("kernel", "rbf", "SVM kernel: linear, poly or rbf");
    auto& folds = opts.add_int("folds", 3, "cross-validation folds (0: no cross-validation, --C / --gamma)");
    auto& grid_step = opts.add_double("grid-step", 4.0, "geometric step of the C and gamma grids");
    auto& c_value = opts.add_double("C", 1.0, "SVM C without cross-validation");
    auto& gamma = opts.add_double("gamma", 0.02, "SVM gamma without cross-validation");
    auto& samples = opts.add_int("samples-per-frame", 5, "jittered ROIs per training frame");
    auto& threads = opts.add_int("threads", 2, "worker threads");
    auto& images = opts.add_string("images", "", "write montages of training and held-out vectors here");
    auto& no_polarity = opts.add_flag("no-polarity", "no canonical polarity");
    auto& whiten = opts.add_flag("whiten", "PCA components scaled to unit variance");
    auto& cell = opts.add_int("cell", 0, "gradients: cell side in pixels (0: a fifth of the ROI side)");
    auto& bins = opts.add_int("bins", 9, "gradients: orientation bins");
    auto& cell_rows = opts.add_int("cell-rows", 0, "gradients: cell height in pixels (0: --cell)");
    auto& widen = opts.add_double("widen", 1.0, "vector from the square grown this much horizontally");
    auto& signed_bins = opts.add_flag("signed", "gradients: signed orientation over 0..360 degrees");
    auto& fine_cell = opts.add_int("fine-cell", 0, "gradients: a finer grid of cells of this side too");
    auto& fine_rows = opts.add_int("fine-cell-rows", 0, "gradients: the fine cells' height (0: square)");
    auto& train_fraction =
        opts.add_double("train-fraction", 1.0,
                        "train on this share of the training frames (stratified, seeded as ers train)");
    auto& split_none = opts.add_int("split-none", 0,
                                    "--train-fraction: split as ers train does a set with this many "
                                    "obstacle-free frames (its split then keeps the same obstacle frames)");
    auto& models = opts.add_string(
        "models", "", "score this bundle's pca.yml + svm-*.yml instead of training (no cascade)");
    auto& save =
        opts.add_string("save", "",
                        "write the trained head (pca.yml, svm-*.yml, manifest.json) here, with the "
                        "cascade and detection settings of --cascade-from, for ers eval recognition");
    auto& cascade_from = opts.add_string("cascade-from", "resources/models/obstacles",
                                         "--save: bundle whose cascade.xml is copied");
    if (int rc = opts.parse(args); rc >= 0) return rc;
    auto k = recognition::svm_kernel_from_string(kernel);
    if (!k) {
        std::cerr << "ers eval classifier: --kernel: " << k.error().message << "\n";
        return 2;
    }
    auto kind = recognition::roi_vector_kind_from_string(vector);
    if (!kind) {
        std::cerr << "ers eval classifier: --vector: " << kind.error().message << "\n";
        return 2;
    }
    const auto t0 = std::chrono::steady_clock::now();
    auto secs = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
    if (!fs::exists(fs::path(cache) / "test.txt")) {
        std::cerr << "rendering training frames and held-out streams into " << cache << "\n";
        auto tr = training_frames(per_class, static_cast<std::uint64_t>(seed), threads);
        auto te = held_out_frames(streams, frames,
                                  static_cast<std::uint64_t>(test_seed > 0 ? test_seed : seed), threads);
        if (!write_cache(cache, "train", tr) || !write_cache(cache, "test", te)) {
            std::cerr << "ers eval classifier: cannot write " << cache << "\n";
            return 2;
        }
        std::cerr << "cached " << tr.size() << " training and " << te.size() << " held-out frames in "
                  << secs() << " s\n";
    }
    auto train_c = read_cache(cache, "train");
    auto test = read_cache(cache, "test");
    std::vector<LabelledFrame> train;
    for (auto& c : train_c) train.push_back(c.frame);
    if (train_fraction < 1.0) {
        // Obstacle-free stand-ins first (class None, no image), so that split_frames draws the same
        // obstacle frames as ers train's split of a set with that many obstacle-free frames.
        std::vector<LabelledFrame> all(static_cast<std::size_t>(std::max(0, static_cast<int>(split_none))));
        all.insert(all.end(), train.begin(), train.end());
        std::vector<LabelledFrame> kept, left;
        recognition::split_frames(all, 1.0 - std::max(0.0, static_cast<double>(train_fraction)),
                                  static_cast<std::uint64_t>(seed), kept, left);
        const std::size_t n_all = train.size();
        train.clear();
        for (auto& f : kept)
            if (f.cls != ObstacleClass::None) train.push_back(std::move(f));
        std::fprintf(stderr, "training on %zu of %zu frames\n", train.size(), n_all);
    }

    recognition::ObstacleTrainingParams tp;
    tp.components = components;
    tp.roi_side = side;
    tp.vector_kind = *kind;
    tp.canonical_polarity = !no_polarity;
    tp.whiten = whiten;
    tp.gradient_cell = cell;
    tp.gradient_bins = bins;
    tp.gradient_cell_rows = cell_rows;
    tp.vector_shape.widen = widen;
    tp.vector_shape.signed_orientation = signed_bins;
    tp.vector_shape.fine_cell = fine_cell;
    tp.vector_shape.fine_cell_rows = fine_rows;
    tp.kernel = *k;
    tp.seed = static_cast<std::uint64_t>(seed);
    tp.threads = threads;
    tp.classifier_samples_per_frame = samples;
    tp.svm.cross_validate = folds >= 2;
    tp.svm.k_fold = std::max(2, static_cast<int>(folds));
    tp.svm.grid_step = grid_step;
    tp.svm.C = c_value;
    tp.svm.gamma = gamma;
    cv::setNumThreads(std::max(1, static_cast<int>(threads)));
    cv::CascadeClassifier no_cascade;  // empty: jittered true squares only
    std::vector<recognition::ClassifierSample> rois;
    const double t_samples = secs();
    Result<recognition::ClassifierHead> head = Error{"not trained", "head"};
    if (!models.empty()) {
        auto b = recognition::ModelBundle::load(models);
        if (!b) {
            std::cerr << "ers eval classifier: " << b.error().what() << "\n";
            return 2;
        }
        head = recognition::ClassifierHead{std::move(b->pca), std::move(b->svm)};
    } else {
        rois = recognition::classifier_samples(train, no_cascade, tp);
        head = recognition::train_classifier_head(train, rois, tp);
    }
    if (!head) {
        std::cerr << "ers eval classifier: " << head.error().what() << "\n";
        return 1;
    }
    const double t_train = secs() - t_samples;
    if (!save.empty()) {
        std::error_code ec;
        fs::create_directories(save, ec);
        Json m = Json::object();
        if (auto src = recognition::ModelBundle::load(cascade_from); src) m = src->manifest;
        fs::copy_file(recognition::bundle_path(cascade_from, recognition::bundle_file::kCascade),
                      recognition::bundle_path(save, recognition::bundle_file::kCascade),
                      fs::copy_options::overwrite_existing, ec);
        if (ec) {
            std::cerr << "ers eval classifier: cannot copy the cascade of " << cascade_from << ": "
                      << ec.message() << "\n";
            return 2;
        }
        m["note"] = "classifier head of ers eval classifier (cascade of " + cascade_from + ")";
        m["components"] = head->pca.components();
        m["roi_side"] = head->pca.side();
        m["vector"] = recognition::to_string(head->pca.spec().kind);
        m["kernels"] = Json::object();
        m["kernels"]["wall"] = head->svm.describe_wall_stage();
        m["kernels"]["stairs"] = head->svm.describe_stairs_stage();
        if (auto st = recognition::save_bundle_parts(save, head->pca, head->svm, m); !st) {
            std::cerr << "ers eval classifier: " << st.error().what() << "\n";
            return 2;
        }
        std::fprintf(stderr, "wrote the head to %s\n", save.c_str());
    }

    // Training accuracy on the un-jittered squares, and held-out accuracy on the true context squares.
    auto score = [&](const std::vector<CachedFrame>& set, int max_stream, recognition::ClassAccuracy& a) {
        for (const auto& c : set) {
            if (max_stream >= 0 && c.stream % streams >= max_stream) continue;
            const cv::Rect sq = recognition::context_square(c.frame.roi, c.frame.image.size());
            const auto d = head->svm.predict(head->pca.project(head->pca.vector_of(c.frame.image, sq)));
            const int t = static_cast<int>(c.frame.cls);
            a.frames[t]++;
            a.confusion[t][static_cast<int>(d.cls)]++;
            if (d.cls == c.frame.cls) a.correct[t]++;
        }
    };
    recognition::ClassAccuracy on_train, on_test, on_test3;
    score(train_c, -1, on_train);
    score(test, -1, on_test);
    score(test, 3, on_test3);
    auto line = [](const char* name, const recognition::ClassAccuracy& a) {
        std::printf("%-22s wall %5.1f  slope %5.1f  stairs %5.1f  (frames %d / %d / %d)\n", name,
                    100 * a.accuracy(ObstacleClass::Wall), 100 * a.accuracy(ObstacleClass::Slope),
                    100 * a.accuracy(ObstacleClass::Stairs), a.frames[1], a.frames[3], a.frames[2]);
    };
    std::printf("vector %s side %d, %d PCs, %s, %zu training ROIs; train %.1f s\n", vector.c_str(),
                head->pca.side(), head->pca.components(), kernel.c_str(), rois.size(), t_train);
    std::printf("  wall stage: %s\n  stairs stage: %s\n", head->svm.describe_wall_stage().c_str(),
                head->svm.describe_stairs_stage().c_str());
    line("training squares", on_train);
    line("held-out, 3 streams", on_test3);
    line("held-out, all streams", on_test);
    std::printf("  held-out confusion: %s\n", on_test.to_json().dump().c_str());

    // Per-stream accuracy (each stream is one scene): which scenes fail.
    std::vector<int> n(static_cast<std::size_t>(3 * streams)), ok(static_cast<std::size_t>(3 * streams));
    for (const auto& c : test) {
        const cv::Rect sq = recognition::context_square(c.frame.roi, c.frame.image.size());
        const auto d = head->svm.predict(head->pca.project(head->pca.vector_of(c.frame.image, sq)));
        n[static_cast<std::size_t>(c.stream)]++;
        ok[static_cast<std::size_t>(c.stream)] += d.cls == c.frame.cls;
    }
    std::printf("  per stream (wall | slope | stairs):");
    for (int j = 0; j < 3 * streams; ++j) {
        if (j % streams == 0) std::printf(" |");
        std::printf(" %d/%d", ok[static_cast<std::size_t>(j)], n[static_cast<std::size_t>(j)]);
    }
    std::printf("\n");

    if (!images.empty()) {
        fs::create_directories(images);
        // The grey values (what the ROI looks like), whatever vector the classifier uses.
        recognition::RoiVectorSpec look;
        look.side = head->pca.side();
        look.canonical_polarity = head->pca.canonical_polarity();
        const int s = look.side;
        for (ObstacleClass cls : {ObstacleClass::Wall, ObstacleClass::Slope, ObstacleClass::Stairs}) {
            std::vector<cv::Mat> a, b;
            for (std::size_t i = 0; i < train_c.size() && a.size() < 160; i += 3)
                if (train_c[i].frame.cls == cls)
                    a.push_back(recognition::roi_vector(
                        train_c[i].frame.image,
                        recognition::context_square(train_c[i].frame.roi, train_c[i].frame.image.size()),
                        look));
            for (std::size_t i = 0; i < test.size() && b.size() < 160; i += 7)
                if (test[i].frame.cls == cls)
                    b.push_back(recognition::roi_vector(
                        test[i].frame.image,
                        recognition::context_square(test[i].frame.roi, test[i].frame.image.size()), look));
            const std::string name = recognition::to_string(cls);
            const int per_row = std::max(1, 16 * 50 / std::max(1, s));
            cv::imwrite((fs::path(images) / ("train-" + name + ".png")).string(), montage(a, s, per_row));
            cv::imwrite((fs::path(images) / ("test-" + name + ".png")).string(), montage(b, s, per_row));
        }
    }
    std::printf("(%.1f s in all)\n", secs());
    return 0;
}

}  // namespace

ERS_COMMAND(eval_classifier, "eval classifier",
            "the obstacle classifier alone on true ROIs of held-out streams (cached frames)",
            run_eval_classifier);
