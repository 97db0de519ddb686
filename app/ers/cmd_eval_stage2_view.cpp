// `ers eval stage2-view` (session 21, issue 4): a stage-2 SVM (stairs versus slope) on the obstacle-ALIGNED
// view (recognition/aligned_view.hpp: the obstacle's rows found in the box, resampled with their own aspect,
// HOG), trained on simulated frames' TRUE boxes and scored per held-out stream on the TRUE box (the context
// square, as `ers eval recognition --breakdown`'s "oracle class ok"), beside a bundle's classify() on the
// same boxes. A measurement of the view alone, before any bundle carries it.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <opencv2/imgproc.hpp>
#include <opencv2/ml.hpp>
#include <random>
#include <sstream>

#include "command.hpp"
#include "options.hpp"
#include "pipeline/recognition_evaluation.hpp"
#include "pipeline/sim_camera_view.hpp"
#include "recognition/aligned_view.hpp"
#include "recognition/model_bundle.hpp"
#include "recognition/obstacle_evidence.hpp"
#include "recognition/obstacle_recognizer.hpp"
#include "recognition/training_samples.hpp"
#include "sim/robot.hpp"
#include "sim/scenario.hpp"

namespace {

using namespace ers;
using recognition::ObstacleClass;

using recognition::overlap_of_smaller;

std::vector<int> int_list(const std::string& s) {
    std::vector<int> out;
    std::stringstream in(s);
    std::string tok;
    while (std::getline(in, tok, ','))
        if (!tok.empty()) out.push_back(std::stoi(tok));
    return out;
}

int run_eval_stage2_view(const std::vector<std::string>& args) {
    cli::Options opts("ers eval stage2-view",
                      "Session 21: a stage-2 SVM on the obstacle-aligned view (band rows found in the box, "
                      "resampled, HOG, PCA, RBF SVM by CV), trained on simulated TRUE boxes, scored per "
                      "held-out stream on the TRUE box beside a bundle's classify().");
    auto& models = opts.add_string("models", "", "bundle scored beside it on the same boxes", true);
    auto& per_class = opts.add_int("per-class", 400, "training frames per class (stairs, slope)");
    auto& train_seed = opts.add_int("train-seed", 1, "seed of the training frames");
    auto& seeds = opts.add_string("seeds", "1,2,3,4",
                                  "held-out stream seeds (\"none\": no scoring, only --write-bundle's files: "
                                  "the training does not read them)");
    auto& streams = opts.add_int("streams", 10, "streams per class and seed");
    auto& frames = opts.add_int("frames", 60, "frames per stream");
    auto& jitter =
        opts.add_int("jitter", 2, "extra jittered squares per training frame (scale 0.9-1.3, shift)");
    auto& detections = opts.add_int("detections", 0,
                                    "also train on up to N of the bundle's cascade detections per frame "
                                    "(those covering >= 0.5 of the truth or it of them)");
    auto& det_region =
        opts.add_string("detection-region", "",
                        "session 22: \"D,U,S\": each cascade detection (training and scoring) "
                        "grown down / up by D / U of its height and by S of its width each side "
                        "(view_region), as the view rule's view_down / view_up / view_side");
    auto& components = opts.add_int("components", 50, "PCA components of the view");
    auto& width = opts.add_int("width", 96, "view width");
    auto& height = opts.add_int("height", 32, "view height");
    auto& cell_w = opts.add_int("cell-w", 8, "HOG cell width");
    auto& cell_h = opts.add_int("cell-h", 4, "HOG cell height");
    auto& align_columns = opts.add_flag("align-columns", "cut the view to the obstacle's columns too");
    auto& signed_bins = opts.add_flag("signed", "signed orientations (18 bins over 360)");
    auto& with_bundle = opts.add_flag("with-bundle-features",
                                      "the SVM reads the bundle's stage-2 row (PCA features + its stairs "
                                      "block) before the view's components");
    auto& view_weight = opts.add_double("view-weight", 1.0,
                                        "with --with-bundle-features: the view's components are scaled so "
                                        "that their variance is this times the bundle's PCA features'");
    auto& write_bundle = opts.add_string(
        "write-bundle", "",
        "copy --models here and add the view to pca.yml and the SVM: svm-stairs-view.yml (the view alone), "
        "or with --with-bundle-features the next svm-stairs-N.yml (svm-stairs-K.yml with --member K)");
    auto& member =
        opts.add_int("member", 0, "with --write-bundle: replace svm-stairs-K.yml (0: a new member)");
    auto& threads = opts.add_int("threads", 1, "threads for the training frames");
    if (int rc = opts.parse(args); rc >= 0) return rc;

    recognition::AlignedViewSpec spec;
    spec.width = width;
    spec.height = height;
    spec.cell_w = cell_w;
    spec.cell_h = cell_h;
    spec.align_columns = align_columns;
    if (signed_bins) {
        spec.signed_orientation = true;
        spec.bins = 18;
    }
    if (auto e = spec.check(); !e.empty()) {
        std::cerr << "ers eval stage2-view: " << e << "\n";
        return 2;
    }
    double grow[3] = {0, 0, 0};
    if (!det_region.empty() &&
        std::sscanf(det_region.c_str(), "%lf,%lf,%lf", &grow[0], &grow[1], &grow[2]) != 3) {
        std::cerr << "ers eval stage2-view: --detection-region wants D,U,S\n";
        return 2;
    }
    auto grown = [&](const cv::Rect& box, cv::Size size) {
        return recognition::view_region(box, size, grow[0], grow[1], grow[2]);
    };
    auto bundle = recognition::ModelBundle::load(models);
    auto rec = recognition::ObstacleRecognizer::load(models);
    if (!bundle || !rec) {
        std::cerr << "ers eval stage2-view: cannot load " << models << "\n";
        return 2;
    }
    cv::setNumThreads(1);
    auto bundle_row = [&](const cv::Mat& grey, const cv::Rect& sq) {
        cv::Mat f = bundle->pca.project(bundle->pca.vector_of(grey, sq));
        if (bundle->pca.has_stairs_profile()) cv::hconcat(f, bundle->pca.stairs_features(grey, sq), f);
        return f;
    };

    // Training rows: each climbable frame's true context square and `jitter` squares like the cascade's.
    pipeline::SimulatedFramesParams sp;
    sp.per_class = per_class;
    sp.background = -1;
    sp.seed = static_cast<std::uint64_t>(train_seed);
    sp.frames_per_draw = 1;
    sp.threads = threads;
    const auto train = pipeline::simulated_training_frames(sp);
    std::mt19937 rng(static_cast<unsigned>(train_seed));
    std::uniform_real_distribution<double> us(0.9, 1.3), ush(-0.1, 0.1);
    cv::Mat views, extra;
    std::vector<int> labels;
    for (const auto& f : train) {
        if (f.cls != ObstacleClass::Stairs && f.cls != ObstacleClass::Slope) continue;
        if (f.roi.area() <= 0) continue;
        const cv::Rect base = recognition::context_square(f.roi, f.image.size());
        if (detections > 0) {
            int taken = 0;
            for (const auto& d : rec->detect(f.image)) {
                if (overlap_of_smaller(d.box, f.roi) < 0.5) continue;
                views.push_back(
                    recognition::aligned_view_vector(f.image, grown(d.box, f.image.size()), spec));
                if (with_bundle) extra.push_back(bundle_row(f.image, d.box));
                labels.push_back(f.cls == ObstacleClass::Stairs ? 0 : 1);
                if (++taken == detections) break;
            }
        }
        for (int j = 0; j <= jitter; ++j) {
            cv::Rect sq = base;
            if (j > 0) {
                sq = recognition::context_square(f.roi, f.image.size(), 1.1 * us(rng));
                sq.x += static_cast<int>(std::lround(ush(rng) * sq.width));
                sq.y += static_cast<int>(std::lround(ush(rng) * sq.height));
                sq &= cv::Rect(0, 0, f.image.cols, f.image.rows);
            }
            views.push_back(recognition::aligned_view_vector(f.image, sq, spec));
            if (with_bundle) extra.push_back(bundle_row(f.image, sq));
            labels.push_back(f.cls == ObstacleClass::Stairs ? 0 : 1);
        }
    }
    std::cerr << "stage2-view: " << views.rows << " training rows of " << views.cols << " values\n";
    cv::PCA pca(views, cv::Mat(), cv::PCA::DATA_AS_ROW, components);
    cv::Mat x = pca.project(views);
    double scale = 1.0;
    if (with_bundle) {
        const double vp = recognition::features_variance(extra.colRange(0, bundle->pca.components())),
                     vv = recognition::features_variance(x);
        scale = std::sqrt(view_weight * vp / std::max(vv, 1e-12));
        x *= scale;
        cv::hconcat(extra, x, x);
        std::cerr << "stage2-view: view scale " << scale << " (PCA features' variance " << vp << ", view's "
                  << vv << ")\n";
    }
    auto svm = cv::ml::SVM::create();
    svm->setType(cv::ml::SVM::C_SVC);
    svm->setKernel(cv::ml::SVM::RBF);
    auto td = cv::ml::TrainData::create(x, cv::ml::ROW_SAMPLE, cv::Mat(labels, true));
    svm->trainAuto(td, 3, cv::ml::ParamGrid(0.01, 1000, 10), cv::ml::ParamGrid(1e-4, 2, 10),
                   cv::ml::SVM::getDefaultGrid(cv::ml::SVM::P), cv::ml::SVM::getDefaultGrid(cv::ml::SVM::NU),
                   cv::ml::SVM::getDefaultGrid(cv::ml::SVM::COEF),
                   cv::ml::SVM::getDefaultGrid(cv::ml::SVM::DEGREE));
    std::cerr << "stage2-view: C " << svm->getC() << " gamma " << svm->getGamma() << " support vectors "
              << svm->getSupportVectors().rows << "\n";

    if (!write_bundle.empty()) {
        namespace fs = std::filesystem;
        std::error_code ec;
        fs::create_directories(write_bundle, ec);
        for (const auto& e : fs::directory_iterator(models.c_str()))
            fs::copy_file(e.path(), fs::path(write_bundle) / e.path().filename(),
                          fs::copy_options::overwrite_existing, ec);
        recognition::ObstaclePca out = bundle->pca;
        if (auto st = out.set_stairs_view(spec, pca, scale); !st) {
            std::cerr << "ers eval stage2-view: " << st.error().what() << "\n";
            return 2;
        }
        if (auto st = out.save(recognition::bundle_path(write_bundle, recognition::bundle_file::kPca)); !st) {
            std::cerr << "ers eval stage2-view: " << st.error().what() << "\n";
            return 2;
        }
        std::string mp;
        int k = member;
        if (!with_bundle) {  // the view alone: svm-stairs-view.yml
            mp = recognition::bundle_path(write_bundle, recognition::bundle_file::kSvmStairsView);
        } else if (k <= 0) {
            for (k = 1; fs::exists(recognition::bundle_path(
                     write_bundle,
                     recognition::bundle_file::kSvmStairsMemberPrefix + std::to_string(k) + ".yml"));
                 ++k) {
            }
        }
        if (mp.empty())
            mp = recognition::bundle_path(
                write_bundle, recognition::bundle_file::kSvmStairsMemberPrefix + std::to_string(k) + ".yml");
        svm->save(mp);
        std::cerr << "stage2-view: wrote " << mp << " and the view into pca.yml\n";
    }
    if (seeds == "none") return 0;  // the recipe's step 7: the files only
    std::cout << "| stream | frames | view ok | bundle stage 2 ok | bundle ok | band IoU "
                 "|\n|---|---|---|---|---|---|\n";
    const char* scen[] = {"slope-ahead", "stairs-ahead"};
    const ObstacleClass cls[] = {ObstacleClass::Slope, ObstacleClass::Stairs};
    for (int seed : int_list(seeds)) {
        int tot_f[2] = {0, 0}, tot_v[2] = {0, 0}, tot_b[2] = {0, 0}, tot_2[2] = {0, 0}, tot_d[2] = {0, 0},
            tot_dv[2] = {0, 0}, tot_d2[2] = {0, 0};
        for (int c = 0; c < 2; ++c)
            for (int i = 0; i < streams; ++i) {
                const std::uint64_t s = 900000000ull + static_cast<std::uint64_t>(seed) * 1000ull +
                                        static_cast<std::uint64_t>((c + 1) * 100 + i);
                auto sc = sim::load_scenario(scen[c], s);
                if (!sc) continue;
                sim::SimulatedRobot robot(std::move(*sc), {320, 240}, s);
                pipeline::SimCameraView cams(robot);
                int nf = 0, nv = 0, nb = 0, n2 = 0, nd = 0, ndv = 0, nd2 = 0;
                double iou = 0;
                for (int k = 0; k < frames; ++k) {
                    auto fr = robot.next_frame();
                    if (fr.truth.obstacle.cls != cls[c]) continue;
                    const auto& t = fr.truth.obstacle.roi;
                    const cv::Rect roi(t[0], t[1], t[2], t[3]);
                    if (roi.area() <= 0) continue;
                    cv::Mat grey;
                    cv::cvtColor(fr.image, grey, cv::COLOR_BGR2GRAY);
                    const cv::Rect sq = recognition::context_square(roi, grey.size());
                    ++nf;
                    if (rec->classify(grey, sq).cls == cls[c]) ++nb;
                    {
                        const cv::Mat f = bundle->pca.project(bundle->pca.vector_of(grey, sq));
                        const double m2 = bundle->svm.stage2_margin(f, bundle->pca.stairs_features(grey, sq));
                        if ((m2 > 0) == (cls[c] == ObstacleClass::Stairs)) ++n2;
                    }
                    cv::Mat row = pca.project(recognition::aligned_view_vector(grey, sq, spec)) * scale;
                    if (with_bundle) cv::hconcat(bundle_row(grey, sq), row, row);
                    const int lab = static_cast<int>(svm->predict(row));
                    if ((lab == 0) == (cls[c] == ObstacleClass::Stairs)) ++nv;
                    // The first cascade detection on the truth (as the recogniser's walk would meet it).
                    for (const auto& d : rec->detect(grey, cams.at(fr.truth.t))) {
                        if (overlap_of_smaller(d.box, roi) < 0.5) continue;
                        ++nd;
                        cv::Mat dr = pca.project(recognition::aligned_view_vector(
                                         grey, grown(d.box, grey.size()), spec)) *
                                     scale;
                        if (with_bundle) cv::hconcat(bundle_row(grey, d.box), dr, dr);
                        if ((static_cast<int>(svm->predict(dr)) == 0) == (cls[c] == ObstacleClass::Stairs))
                            ++ndv;
                        const cv::Mat f = bundle->pca.project(bundle->pca.vector_of(grey, d.box));
                        const double m2 =
                            bundle->svm.stage2_margin(f, bundle->pca.stairs_features(grey, d.box));
                        if ((m2 > 0) == (cls[c] == ObstacleClass::Stairs)) ++nd2;
                        break;
                    }
                    const cv::Rect band = recognition::obstacle_band(grey, sq);
                    const int a0 = std::max(band.y, roi.y),
                              a1 = std::min(band.y + band.height, roi.y + roi.height);
                    const int u0 = std::min(band.y, roi.y),
                              u1 = std::max(band.y + band.height, roi.y + roi.height);
                    iou += u1 > u0 ? std::max(0, a1 - a0) / static_cast<double>(u1 - u0) : 0.0;
                }
                tot_f[c] += nf;
                tot_v[c] += nv;
                tot_b[c] += nb;
                tot_2[c] += n2;
                tot_d[c] += nd;
                tot_dv[c] += ndv;
                tot_d2[c] += nd2;
                char line[200];
                std::snprintf(line, sizeof line, "| %s %llu | %d | %d | %d | %d | %.2f | %d | %d | %d |\n",
                              scen[c], static_cast<unsigned long long>(s), nf, nv, n2, nb,
                              nf ? iou / nf : 0.0, nd, ndv, nd2);
                std::cout << line << std::flush;
            }
        for (int c = 0; c < 2; ++c)
            std::cout << "| seed " << seed << " " << scen[c] << " | " << tot_f[c] << " | " << tot_v[c]
                      << " | " << tot_2[c] << " | " << tot_b[c] << " | | " << tot_d[c] << " | " << tot_dv[c]
                      << " | " << tot_d2[c] << " |\n";
    }
    return 0;
}

}  // namespace

ERS_COMMAND(eval_stage2_view, "eval stage2-view",
            "session 21: a stage-2 SVM on the obstacle-aligned view against a bundle, on true boxes",
            run_eval_stage2_view);
