#include "recognition/obstacle_training.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numeric>
#include <opencv2/imgproc.hpp>

#include "recognition/cascade_xml.hpp"
#include "recognition/model_bundle.hpp"
#include "recognition/obstacle_evidence.hpp"

namespace ers::recognition {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

cv::Mat grey_of(const cv::Mat& m) {
    if (m.channels() == 1) return m;
    cv::Mat g;
    cv::cvtColor(m, g, m.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
    return g;
}

int idx(ObstacleClass c) {
    return static_cast<int>(c);
}
const ObstacleClass kClasses[] = {ObstacleClass::None, ObstacleClass::Wall, ObstacleClass::Stairs,
                                  ObstacleClass::Slope};

}  // namespace

double ClassAccuracy::accuracy(ObstacleClass c) const {
    return frames[idx(c)] ? static_cast<double>(correct[idx(c)]) / frames[idx(c)] : 0.0;
}

double ClassAccuracy::mean_ms() const {
    const int n = frames[0] + frames[1] + frames[2] + frames[3];
    return n ? total_ms / n : 0.0;
}

Json ClassAccuracy::to_json() const {
    Json o = Json::object();
    for (ObstacleClass c : kClasses) {
        Json k = Json::object();
        k["frames"] = frames[idx(c)];
        k["accuracy"] = Json::number_or_null(frames[idx(c)] ? accuracy(c) : std::nan(""));
        Json row = Json::object();
        for (ObstacleClass p : kClasses) row[to_string(p)] = confusion[idx(c)][idx(p)];
        k["predicted"] = row;
        o[to_string(c)] = k;
    }
    o["ms_per_frame"] = mean_ms();
    return o;
}

ClassAccuracy measure_accuracy(const ObstacleRecognizer& recognizer,
                               const std::vector<LabelledFrame>& frames) {
    ClassAccuracy a;
    for (const auto& f : frames) {
        Recognition r = recognizer.recognize(f.image);
        a.frames[idx(f.cls)]++;
        a.confusion[idx(f.cls)][idx(r.cls)]++;
        if (r.cls == f.cls) a.correct[idx(f.cls)]++;
        a.total_ms += r.ms;
    }
    return a;
}

void split_frames(const std::vector<LabelledFrame>& frames, double held_out_fraction, std::uint64_t seed,
                  std::vector<LabelledFrame>& train, std::vector<LabelledFrame>& held_out) {
    std::mt19937_64 rng(seed * 31 + 7);
    for (ObstacleClass c : kClasses) {
        std::vector<int> ids;
        for (int i = 0; i < static_cast<int>(frames.size()); ++i)
            if (frames[static_cast<std::size_t>(i)].cls == c) ids.push_back(i);
        std::shuffle(ids.begin(), ids.end(), rng);
        const std::size_t n_out = static_cast<std::size_t>(std::lround(ids.size() * held_out_fraction));
        for (std::size_t k = 0; k < ids.size(); ++k)
            (k < n_out ? held_out : train).push_back(frames[static_cast<std::size_t>(ids[k])]);
    }
}

std::vector<cv::Mat> cascade_positives(const std::vector<LabelledFrame>& frames,
                                       const ObstacleTrainingParams& params) {
    std::vector<int> obstacle_ids;
    for (int i = 0; i < static_cast<int>(frames.size()); ++i) {
        const auto& f = frames[static_cast<std::size_t>(i)];
        if (f.image.empty() || f.cls == ObstacleClass::None || f.roi.area() <= 0) continue;
        // An obstacle whose context square is well below the smallest window searched is never detected
        // (it is further than the recogniser's range): no positive.
        if (context_square(f.roi, f.image.size()).width * 5 < params.detection.min_size_px * 4) continue;
        obstacle_ids.push_back(i);
    }
    // Augmented context squares, cut as the detector's pyramid sees them (one seeded generator per frame,
    // so the set does not depend on the thread count).
    const int per = std::max(1, params.positives_per_frame);
    std::vector<cv::Mat> crops(obstacle_ids.size() * static_cast<std::size_t>(per));
    parallel_chunks(static_cast<int>(obstacle_ids.size()), params.threads, [&](int b, int e) {
        for (int k = b; k < e; ++k) {
            const int id = obstacle_ids[static_cast<std::size_t>(k)];
            const auto& f = frames[static_cast<std::size_t>(id)];
            std::mt19937_64 rng(params.seed * 1000003ull + static_cast<std::uint64_t>(id));
            const cv::Mat grey = grey_of(f.image);
            // The detector normalises the frame it is given (detect_obstacles): here the frame as the
            // camera would give it, i.e. after augmentation.
            const std::string& contrast = params.detection.contrast;
            for (int j = 0; j < per; ++j) {
                cv::Mat crop;
                if (j == 0) {
                    crop = detector_window(
                        normalise_contrast(grey, contrast),
                        context_square(f.roi, grey.size(), 1.1, params.cascade.positive_base_fraction),
                        params.window);
                } else {
                    AugmentedFrame a = augment_frame(grey, f.roi, params.augment, rng);
                    crop = detector_window(normalise_contrast(a.grey, contrast),
                                           jittered_square(a.roi, a.grey.size(), params.augment, rng, 1.1,
                                                           params.cascade.positive_base_fraction),
                                           params.window);
                }
                crops[static_cast<std::size_t>(k) * per + static_cast<std::size_t>(j)] = crop;
            }
        }
    });
    std::vector<cv::Mat> out;
    for (auto& c : crops)
        if (!c.empty()) out.push_back(std::move(c));
    return out;
}

std::vector<cv::Mat> cascade_background(const std::vector<LabelledFrame>& frames,
                                        const ObstacleTrainingParams& params) {
    std::vector<cv::Mat> background;
    for (const auto& f : frames)
        if (!f.image.empty() && f.cls == ObstacleClass::None) background.push_back(grey_of(f.image));
    // A photometrically varied, possibly mirrored copy of each.
    const std::size_t n_bg = background.size();
    for (std::size_t i = 0; i < n_bg; ++i) {
        std::mt19937_64 rng(params.seed * 7919ull + i);
        AugmentParams ap = params.augment;
        ap.rotation_deg = 0;
        background.push_back(augment_frame(background[i], cv::Rect(0, 0, 1, 1), ap, rng).grey);
    }
    for (auto& b : background) b = normalise_contrast(b, params.detection.contrast);  // as detection does
    return background;
}

Result<CascadeTrainingResult> train_roi_cascade(const std::vector<LabelledFrame>& frames,
                                                const ObstacleTrainingParams& params,
                                                const std::function<void(const std::string&)>& log) {
    CascadeTrainerParams cp = params.cascade;
    cp.window = params.window;
    cp.seed = params.seed;
    cp.min_window_px = params.detection.min_size_px;
    // The bootstrapping scan keeps params.cascade.scan_scale_factor (1.15): a coarser run-time step
    // (detection.scale_factor) leaves the cascade as it is.
    cp.min_centre_row_px = params.detection.min_centre_row_px;
    if (params.threads > 0) cp.threads = params.threads;
    std::vector<cv::Mat> positives = cascade_positives(frames, params);
    std::vector<cv::Mat> background = cascade_background(frames, params);
    if (positives.empty()) return Error{"no obstacle frames with an ROI to train on", "data"};
    if (background.empty()) return Error{"no obstacle-free frames for the negatives", "data"};
    if (log) {
        char buf[200];
        std::snprintf(buf, sizeof buf, "cascade: %zu positives, %zu background frames, window %d",
                      positives.size(), background.size(), params.window);
        log(buf);
    }
    auto r = HaarCascadeTrainer(cp).train(positives, background, [&](const StageReport& s) {
        if (log) log(s.line());
    });
    if (r && log) {
        char buf[200];
        std::snprintf(
            buf, sizeof buf, "cascade: %zu stages, %d weak classifiers, %d flat positives dropped; %s",
            r->cascade.stages.size(), r->cascade.weak_count(), r->positives_rejected, r->stop_reason.c_str());
        log(buf);
    }
    return r;
}

std::vector<ClassifierSample> classifier_samples(const std::vector<LabelledFrame>& frames,
                                                 cv::CascadeClassifier& cascade,
                                                 const ObstacleTrainingParams& params, int from) {
    std::vector<ClassifierSample> out;
    for (int i = std::max(0, from); i < static_cast<int>(frames.size()); ++i) {
        const auto& f = frames[static_cast<std::size_t>(i)];
        if (f.cls == ObstacleClass::None || f.roi.area() <= 0 || f.image.empty()) continue;
        const cv::Mat grey = grey_of(f.image);
        int taken = 0;
        if (params.classifier_detections_per_frame > 0)
            for (const Detection& d :
                 detect_obstacles(cascade, grey, params.run_detection.value_or(params.detection))) {
                if (overlap_of_smaller(d.box, f.roi) < 0.5) continue;
                out.push_back({i, d.box, f.cls});
                if (params.classifier_detection_jitter > 0) {
                    std::mt19937_64 jr(params.seed * 7919ull + static_cast<std::uint64_t>(i) * 31ull +
                                       static_cast<std::uint64_t>(taken));
                    std::uniform_real_distribution<double> u(-1.0, 1.0);
                    for (int j = 0; j < params.classifier_detection_jitter; ++j) {
                        const double s = 1.0 + params.augment.scale * u(jr);
                        const int side = std::clamp(static_cast<int>(std::lround(d.box.width * s)), 8,
                                                    std::min(grey.cols, grey.rows));
                        const double cx = d.box.x + 0.5 * d.box.width + params.augment.shift * side * u(jr);
                        const double cy = d.box.y + 0.5 * d.box.height + params.augment.shift * side * u(jr);
                        cv::Rect sq(static_cast<int>(std::lround(cx - 0.5 * side)),
                                    static_cast<int>(std::lround(cy - 0.5 * side)), side, side);
                        sq.x = std::clamp(sq.x, 0, grey.cols - side);
                        sq.y = std::clamp(sq.y, 0, grey.rows - side);
                        out.push_back({i, sq, f.cls, jr() | 1u});
                    }
                }
                if (++taken == params.classifier_detections_per_frame) break;
            }
        std::mt19937_64 rng(params.seed * 104729ull + static_cast<std::uint64_t>(i));
        for (int j = 0; j < params.classifier_samples_per_frame; ++j) {
            cv::Rect sq = j == 0 ? context_square(f.roi, grey.size())
                                 : jittered_square(f.roi, grey.size(), params.augment, rng);
            out.push_back({i, sq, f.cls, j == 0 ? 0 : rng() | 1u});
        }
    }
    return out;
}

RoiVectorSpec classifier_vector_spec(const ObstacleTrainingParams& params) {
    RoiVectorSpec spec;
    spec.kind = params.vector_kind;
    spec.side = params.roi_side > 0 ? params.roi_side : (params.components >= 50 ? 50 : 25);
    spec.canonical_polarity = params.canonical_polarity;
    spec.cell = params.gradient_cell;
    if (spec.cell <= 0) {  // the divisor of the side nearest a fifth of it (50: 10, 25: 5, 16: 4)
        spec.cell = 2;
        for (int c = 2; c <= spec.side; ++c)
            if (spec.side % c == 0 && std::abs(c * 5 - spec.side) < std::abs(spec.cell * 5 - spec.side))
                spec.cell = c;
    }
    spec.cell_rows = params.gradient_cell_rows;
    spec.bins = params.gradient_bins;
    spec.shape = params.vector_shape;
    return spec;
}

cv::Mat training_roi_vector(const cv::Mat& image, const cv::Rect& roi, std::uint64_t augment_seed,
                            const RoiVectorSpec& spec, const AugmentParams& augment) {
    if (augment_seed == 0) return roi_vector(image, roi, spec);
    const cv::Rect r = spec.shape.region_of(roi, image.size());  // roi & image unless widened / banded
    cv::Mat patch = grey_of(image)(r).clone();
    std::mt19937_64 rng(augment_seed);
    AugmentParams ap = augment;
    ap.rotation_deg = 0;
    patch = augment_frame(patch, cv::Rect(0, 0, patch.cols, patch.rows), ap, rng).grey;
    return region_vector(patch, spec);
}

cv::Mat training_stairs_profile(const cv::Mat& image, const cv::Rect& roi, std::uint64_t augment_seed,
                                const StairsProfileSpec& spec, const AugmentParams& augment) {
    if (augment_seed == 0) return stairs_profile(image, roi, spec);
    if (spec.has_extra()) {  // session 13: the session-10 part as before, then the side / band values
        const StairsProfileSpec base = spec.base();
        cv::Mat row = cv::Mat::zeros(1, spec.size(), CV_32F);
        training_stairs_profile(image, roi, augment_seed, base, augment).copyTo(row.colRange(0, base.size()));
        auto varied = [&](const cv::Rect& r) {  // r's pixels varied as the session-10 part's
            cv::Mat patch = grey_of(image)(r).clone();
            std::mt19937_64 rng(augment_seed);
            AugmentParams ap = augment;
            ap.rotation_deg = 0;
            return augment_frame(patch, cv::Rect(0, 0, patch.cols, patch.rows), ap, rng).grey;
        };
        int at = base.size();
        if (spec.has_side()) {  // on a patch of both strips
            const cv::Rect r = stairs_side_region(roi, image.size(), spec);
            if (r.area() > 0)
                stairs_side_values(varied(r), roi - r.tl(), spec)
                    .copyTo(row.colRange(at, at + StairsProfileSpec::kSideValues));
            at += StairsProfileSpec::kSideValues;
        }
        if (spec.has_bands()) {  // on the box's patch, as the session-10 part
            const cv::Rect r = roi & cv::Rect(0, 0, image.cols, image.rows);
            if (r.area() > 0)
                stairs_band_values(varied(r), cv::Rect(0, 0, r.width, r.height), spec)
                    .copyTo(row.colRange(at, at + StairsProfileSpec::kBandValues));
        }
        return row;
    }
    const cv::Rect r = roi & cv::Rect(0, 0, image.cols, image.rows);
    if (r.area() <= 0) return stairs_profile(image, r, spec);
    cv::Mat patch = grey_of(image)(r).clone();
    std::mt19937_64 rng(augment_seed);
    AugmentParams ap = augment;
    ap.rotation_deg = 0;
    patch = augment_frame(patch, cv::Rect(0, 0, patch.cols, patch.rows), ap, rng).grey;
    return stairs_profile(patch, cv::Rect(0, 0, patch.cols, patch.rows), spec);
}

Result<ClassifierHead> train_classifier_head(const std::vector<LabelledFrame>& frames,
                                             const std::vector<ClassifierSample>& samples,
                                             const ObstacleTrainingParams& params, GroupedCvResult* cv_out) {
    std::optional<ClassifierHead> kept;  // --stage2-from: its PCA and stage 1
    if (!params.stage2_from.empty()) {
        auto p = ObstaclePca::load(bundle_path(params.stage2_from, bundle_file::kPca));
        if (!p) return p.error();
        auto v = HierarchicalSvm::load(bundle_path(params.stage2_from, bundle_file::kSvmWall),
                                       bundle_path(params.stage2_from, bundle_file::kSvmStairs));
        if (!v) return v.error();
        kept = ClassifierHead{std::move(*p), std::move(*v)};
        if (params.cv_by_frame) return Error{"--stage2-from and --cv-by-frame do not combine", "svm"};
    }
    if (params.cv_by_frame && params.stairs_profile.enabled())
        return Error{"the stairs profile and --cv-by-frame do not combine", "svm"};
    const RoiVectorSpec spec = kept ? kept->pca.spec() : classifier_vector_spec(params);
    if (std::string e = spec.check(); !e.empty()) return Error{e, "vector"};
    if (std::string e = params.stairs_profile.check(); !e.empty()) return Error{e, "stairs_profile"};
    if (samples.empty()) return Error{"no classifier samples", "data"};
    cv::Mat rows(static_cast<int>(samples.size()), spec.size(), CV_32F);
    std::vector<ObstacleClass> classes(samples.size());
    parallel_chunks(static_cast<int>(samples.size()), params.threads, [&](int b, int e) {
        for (int k = b; k < e; ++k) {
            const auto& s = samples[static_cast<std::size_t>(k)];
            const cv::Mat& image = frames[static_cast<std::size_t>(s.frame)].image;
            training_roi_vector(image, s.roi, s.augment_seed, spec, params.augment).copyTo(rows.row(k));
            classes[static_cast<std::size_t>(k)] = s.cls;
        }
    });
    Result<ObstaclePca> pca = kept ? Result<ObstaclePca>(kept->pca)
                                   : ObstaclePca::fit(rows, params.components, spec, params.whiten);
    if (!pca) return pca.error();
    cv::Mat features = pca->project(rows);
    HierarchicalSvmParams sp = params.svm;
    sp.kernel = params.kernel;
    cv::Mat block;  // session 10: stage 2's row-profile block, standardised (stairs / slope rows only)
    if (params.stairs_profile.enabled()) {
        cv::Mat raw = cv::Mat::zeros(static_cast<int>(samples.size()), params.stairs_profile.size(), CV_32F);
        parallel_chunks(static_cast<int>(samples.size()), params.threads, [&](int b, int e) {
            for (int k = b; k < e; ++k) {
                const auto& s = samples[static_cast<std::size_t>(k)];
                if (s.cls != ObstacleClass::Stairs && s.cls != ObstacleClass::Slope) continue;
                const cv::Mat& image = frames[static_cast<std::size_t>(s.frame)].image;
                training_stairs_profile(image, s.roi, s.augment_seed, params.stairs_profile, params.augment)
                    .copyTo(raw.row(k));
            }
        });
        cv::Mat raw2, feat2;  // the standardisation is fitted on stage 2's rows
        for (int k = 0; k < raw.rows; ++k)
            if (classes[static_cast<std::size_t>(k)] == ObstacleClass::Stairs ||
                classes[static_cast<std::size_t>(k)] == ObstacleClass::Slope) {
                raw2.push_back(raw.row(k));
                feat2.push_back(features.row(k));
            }
        const StairsProfileSpec& ks = pca->stairs_profile_spec();
        const StairsProfileSpec& ps = params.stairs_profile;
        const bool same_base = kept && pca->has_stairs_profile() && ks.rows == ps.rows &&
                               ks.spectrum == ps.spectrum && ks.col_lo == ps.col_lo &&
                               ks.col_hi == ps.col_hi && ks.row_lo == ps.row_lo && ks.row_hi == ps.row_hi;
        const bool same_block =
            same_base && ks.side_out == ps.side_out && ks.side_in == ps.side_in && ks.bands == ps.bands;
        if (same_base && !same_block && ps.has_extra()) {  // session 13: the kept block + side / band values
            if (auto st = pca->set_stairs_side(ps, params.stairs_side_weight, raw2, feat2); !st)
                return st.error();
        } else if (!same_block) {  // --stage2-from a bundle with this block: its standardisation is kept
            pca->set_stairs_profile(params.stairs_profile, params.stairs_profile_weight, raw2, feat2,
                                    params.stairs_profile_by_group, params.stairs_side_weight);
        }
        block = pca->scale_stairs_profile(raw);
    }
    if (kept) {
        HierarchicalSvm svm = std::move(kept->svm);
        if (auto st = svm.retrain_stairs(features, classes, sp, block); !st) return st.error();
        if (params.stage1_member)
            if (auto st = svm.retrain_wall(features, classes, sp); !st) return st.error();
        return ClassifierHead{std::move(*pca), std::move(svm)};
    }
    if (params.cv_by_frame) {
        std::vector<int> groups(samples.size());
        for (std::size_t k = 0; k < samples.size(); ++k) groups[k] = samples[k].frame;
        auto g = grouped_cv_hierarchical(features, classes, groups, sp, params.cv_C, params.cv_gamma,
                                         std::max(2, sp.k_fold), params.seed, params.threads);
        if (!g) return g.error();
        sp.cross_validate = false;
        sp.C = g->C;
        sp.gamma = g->gamma;
        if (cv_out) *cv_out = std::move(*g);
    }
    auto svm = HierarchicalSvm::train(features, classes, sp, block);
    if (!svm) return svm.error();
    return ClassifierHead{std::move(*pca), std::move(*svm)};
}

std::vector<int> group_folds(const std::vector<int>& groups, int folds, std::uint64_t seed) {
    std::vector<int> ids = groups;
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    std::vector<int> order(ids.size());
    std::iota(order.begin(), order.end(), 0);
    std::mt19937_64 rng(seed * 2654435761ull + 17);
    std::shuffle(order.begin(), order.end(), rng);
    std::vector<int> fold_of_group(ids.size());  // indexed like the sorted ids
    for (std::size_t i = 0; i < order.size(); ++i)
        fold_of_group[static_cast<std::size_t>(order[i])] =
            static_cast<int>(i % static_cast<std::size_t>(std::max(1, folds)));
    std::vector<int> fold_of_row(groups.size());
    for (std::size_t r = 0; r < groups.size(); ++r)
        fold_of_row[r] = fold_of_group[static_cast<std::size_t>(
            std::lower_bound(ids.begin(), ids.end(), groups[r]) - ids.begin())];
    return fold_of_row;
}

Json GroupedCvResult::to_json() const {
    Json o = Json::object();
    o["C"] = C;
    o["gamma"] = gamma;
    o["error"] = error;
    o["grid"] = Json::array();
    for (const auto& c : cells) {
        Json k = Json::object();
        k["C"] = c.C;
        k["gamma"] = c.gamma;
        k["error"] = c.error;
        k["wall"] = c.class_error[idx(ObstacleClass::Wall)];
        k["stairs"] = c.class_error[idx(ObstacleClass::Stairs)];
        k["slope"] = c.class_error[idx(ObstacleClass::Slope)];
        o["grid"].push_back(k);
    }
    return o;
}

Result<GroupedCvResult> grouped_cv_hierarchical(
    const cv::Mat& features, const std::vector<ObstacleClass>& classes, const std::vector<int>& groups,
    const HierarchicalSvmParams& base, const std::vector<double>& Cs, const std::vector<double>& gammas,
    int folds, std::uint64_t seed, int threads) {
    if (Cs.empty() || gammas.empty()) return Error{"empty C or gamma grid", "svm"};
    const std::vector<int> fold = group_folds(groups, folds, seed);
    const int n_cells = static_cast<int>(Cs.size() * gammas.size());
    const int n_jobs = n_cells * folds;
    // errors[job][class], frames[job][class]
    std::vector<std::array<int, 4>> wrong(static_cast<std::size_t>(n_jobs)),
        seen(static_cast<std::size_t>(n_jobs));
    std::vector<std::string> failed(static_cast<std::size_t>(n_jobs));
    parallel_chunks(n_jobs, threads, [&](int b, int e) {
        for (int j = b; j < e; ++j) {
            const int cell = j / folds, f = j % folds;
            HierarchicalSvmParams p = base;
            p.cross_validate = false;
            p.C = Cs[static_cast<std::size_t>(cell) / gammas.size()];
            p.gamma = gammas[static_cast<std::size_t>(cell) % gammas.size()];
            std::vector<int> tr, te;
            for (int r = 0; r < features.rows; ++r)
                (fold[static_cast<std::size_t>(r)] == f ? te : tr).push_back(r);
            cv::Mat xtr(static_cast<int>(tr.size()), features.cols, CV_32F);
            std::vector<ObstacleClass> ytr(tr.size());
            for (std::size_t i = 0; i < tr.size(); ++i) {
                features.row(tr[i]).copyTo(xtr.row(static_cast<int>(i)));
                ytr[i] = classes[static_cast<std::size_t>(tr[i])];
            }
            auto svm = HierarchicalSvm::train(xtr, ytr, p);
            if (!svm) {
                failed[static_cast<std::size_t>(j)] = svm.error().what();
                continue;
            }
            auto& w = wrong[static_cast<std::size_t>(j)];
            auto& s = seen[static_cast<std::size_t>(j)];
            w.fill(0);
            s.fill(0);
            for (int r : te) {
                const ObstacleClass c = classes[static_cast<std::size_t>(r)];
                if (c == ObstacleClass::None) continue;
                s[static_cast<std::size_t>(idx(c))]++;
                if (svm->predict(features.row(r)).cls != c) w[static_cast<std::size_t>(idx(c))]++;
            }
        }
    });
    for (const auto& m : failed)
        if (!m.empty()) return Error{"grouped cross-validation: " + m, "svm"};
    GroupedCvResult res;
    for (int cell = 0; cell < n_cells; ++cell) {
        GroupedCvCell g;
        g.C = Cs[static_cast<std::size_t>(cell) / gammas.size()];
        g.gamma = gammas[static_cast<std::size_t>(cell) % gammas.size()];
        double sum = 0;
        int n = 0;
        for (ObstacleClass c : {ObstacleClass::Wall, ObstacleClass::Stairs, ObstacleClass::Slope}) {
            int w = 0, s = 0;
            for (int f = 0; f < folds; ++f) {
                w += wrong[static_cast<std::size_t>(cell * folds + f)][static_cast<std::size_t>(idx(c))];
                s += seen[static_cast<std::size_t>(cell * folds + f)][static_cast<std::size_t>(idx(c))];
            }
            g.class_error[idx(c)] = s ? static_cast<double>(w) / s : 0.0;
            if (s) {
                sum += g.class_error[idx(c)];
                ++n;
            }
        }
        g.error = n ? sum / n : 1.0;
        if (g.error < res.error) {
            res.error = g.error;
            res.C = g.C;
            res.gamma = g.gamma;
        }
        res.cells.push_back(g);
    }
    return res;
}

Json MiningRound::to_json() const {
    Json o = Json::object();
    o["pool_frames"] = pool;
    o["wrong_frames"] = wrong_frame;
    o["wrong_true_squares"] = wrong_square;
    o["added_frames"] = added;
    Json w = Json::object();
    for (ObstacleClass c : {ObstacleClass::Wall, ObstacleClass::Stairs, ObstacleClass::Slope}) {
        Json k = Json::object();
        k["pool"] = pool_by_class[idx(c)];
        k["wrong"] = wrong_by_class[idx(c)];
        w[to_string(c)] = k;
    }
    o["by_class"] = w;
    o["seconds"] = seconds;
    return o;
}

std::vector<LabelledFrame> mine_hard_frames(const ObstacleRecognizer& recognizer,
                                            std::vector<LabelledFrame> pool, double keep_right,
                                            std::uint64_t seed, int threads, MiningRound& round) {
    const auto t0 = Clock::now();
    // 0: not an obstacle frame, 1: right, 2: frame wrong, 3: square wrong, 4: both.
    std::vector<int> verdict(pool.size(), 0);
    parallel_chunks(static_cast<int>(pool.size()), threads, [&](int b, int e) {
        for (int k = b; k < e; ++k) {
            const auto& f = pool[static_cast<std::size_t>(k)];
            if (f.image.empty() || f.cls == ObstacleClass::None || f.roi.area() <= 0) continue;
            const bool frame_wrong = recognizer.recognize(f.image).cls != f.cls;
            const bool square_wrong =
                recognizer.classify(f.image, context_square(f.roi, f.image.size())).cls != f.cls;
            verdict[static_cast<std::size_t>(k)] =
                frame_wrong && square_wrong ? 4 : (square_wrong ? 3 : (frame_wrong ? 2 : 1));
        }
    });
    std::vector<LabelledFrame> out;
    for (std::size_t k = 0; k < pool.size(); ++k) {
        const int v = verdict[k];
        if (v == 0) continue;
        const int c = idx(pool[k].cls);
        round.pool++;
        round.pool_by_class[c]++;
        if (v == 2 || v == 4) round.wrong_frame++;
        if (v >= 3) round.wrong_square++;
        if (v >= 2) round.wrong_by_class[c]++;
        std::mt19937_64 rng(seed * 1000003ull + k);
        const bool keep = v >= 2 || std::uniform_real_distribution<double>(0.0, 1.0)(rng) < keep_right;
        if (keep) out.push_back(std::move(pool[k]));
    }
    round.added = static_cast<int>(out.size());
    round.seconds = seconds_since(t0);
    return out;
}

Result<ObstacleTrainingReport> train_obstacle_bundle(const std::vector<LabelledFrame>& frames,
                                                     const ObstacleTrainingParams& params,
                                                     const std::string& out_dir,
                                                     const std::function<void(const std::string&)>& log) {
    const auto t_start = Clock::now();
    if (params.window < 12 || params.window > 60) return Error{"window must be 12..60 pixels", "window"};
    if (params.components < 1) return Error{"components must be >= 1", "components"};
    ObstacleTrainingReport rep;
    std::vector<LabelledFrame> train, held_out;
    split_frames(frames, params.validation_fraction, params.seed, train, held_out);
    rep.train_frames = static_cast<int>(train.size());
    rep.validation_frames = static_cast<int>(held_out.size());

    auto t0 = Clock::now();
    std::error_code ec;
    std::filesystem::create_directories(out_dir, ec);
    if (ec) return Error{"cannot create directory: " + ec.message(), out_dir};
    const std::string cascade_path = bundle_path(out_dir, bundle_file::kCascade);
    if (!params.reuse_cascade.empty()) {
        auto read = read_cascade_xml(params.reuse_cascade);
        if (!read) return read.error();
        rep.cascade.cascade = std::move(*read);
        rep.cascade.stop_reason = "reused " + params.reuse_cascade;
        if (std::filesystem::absolute(params.reuse_cascade) != std::filesystem::absolute(cascade_path))
            std::filesystem::copy_file(params.reuse_cascade, cascade_path,
                                       std::filesystem::copy_options::overwrite_existing, ec);
        if (ec) return Error{"cannot copy the cascade: " + ec.message(), cascade_path};
        if (log) log("cascade: reused " + params.reuse_cascade);
    } else {
        auto cascade = train_roi_cascade(train, params, log);
        if (!cascade) return cascade.error();
        rep.cascade = std::move(*cascade);
        CascadeXmlInfo info;
        info.boost_type = params.cascade.boost == BoostType::Gentle ? "GAB" : "DAB";
        info.min_hit_rate = params.cascade.min_hit_rate;
        info.max_false_alarm = params.cascade.max_false_alarm;
        if (auto st = write_cascade_xml(rep.cascade.cascade, cascade_path, info); !st) return st.error();
    }
    rep.seconds_cascade = seconds_since(t0);

    t0 = Clock::now();
    cv::CascadeClassifier cc;
    if (!cc.load(cascade_path)) return Error{"OpenCV cannot load the cascade just written", cascade_path};
    std::vector<LabelledFrame> all_frames;
    if (params.classifier_all_frames) {
        all_frames = train;
        all_frames.insert(all_frames.end(), held_out.begin(), held_out.end());
    }
    std::vector<LabelledFrame> mined_frames;  // the head's frames plus the mined ones (mining only)
    const std::vector<LabelledFrame>& base_frames = params.classifier_all_frames ? all_frames : train;
    if (params.mine_rounds > 0 && params.mine_pool) mined_frames = base_frames;
    const std::vector<LabelledFrame>& head_frames =
        params.mine_rounds > 0 && params.mine_pool ? mined_frames : base_frames;
    std::vector<ClassifierSample> samples = classifier_samples(head_frames, cc, params);
    if (log)
        log("classifier: " + std::to_string(samples.size()) + " ROIs (detections and jittered squares" +
            (params.classifier_all_frames ? ", training and held-out frames)" : ")"));
    ObstacleTrainingParams round_params = params;  // mining rounds' heads: no grouped cross-validation
    round_params.cv_by_frame = false;
    round_params.stage1_member = false;  // mining decides with the kept stage 1 (session 20)
    const bool mining = params.mine_rounds > 0 && static_cast<bool>(params.mine_pool);
    std::optional<GroupedCvResult> head_cv;
    if (params.cv_by_frame) head_cv.emplace();
    auto head = train_classifier_head(head_frames, samples, mining ? round_params : params,
                                      head_cv ? &*head_cv : nullptr);
    if (!head) return head.error();
    const RecognizerParams final_detection =
        params.manifest_detection.value_or(params.run_detection.value_or(params.detection));
    for (int round = 0; round < params.mine_rounds && params.mine_pool; ++round) {
        Json tmp = Json::object();
        tmp["format"] = "ers-obstacle-bundle-1";
        tmp["window"] = params.window;
        tmp["detection"] = final_detection.to_json();
        if (auto st = save_bundle_parts(out_dir, head->pca, head->svm, tmp); !st) return st.error();
        auto rec = ObstacleRecognizer::load(out_dir, final_detection);
        if (!rec) return rec.error();
        std::vector<LabelledFrame> pool = params.mine_pool(round);
        MiningRound mr;
        std::vector<LabelledFrame> hard =
            mine_hard_frames(*rec, std::move(pool), params.mine_keep_right,
                             params.seed * 131ull + static_cast<std::uint64_t>(round), params.threads, mr);
        const int from = static_cast<int>(mined_frames.size());
        for (auto& f : hard) mined_frames.push_back(std::move(f));
        std::vector<ClassifierSample> more = classifier_samples(mined_frames, cc, params, from);
        samples.insert(samples.end(), more.begin(), more.end());
        if (log) {
            char buf[300];
            std::snprintf(
                buf, sizeof buf,
                "mining round %d: %d pool obstacle frames, %d recognised wrong, %d wrong on the true "
                "square (wall %d/%d, stairs %d/%d, slope %d/%d wrong); %d frames added (%zu ROIs), "
                "%.1f s",
                round + 1, mr.pool, mr.wrong_frame, mr.wrong_square, mr.wrong_by_class[1],
                mr.pool_by_class[1], mr.wrong_by_class[2], mr.pool_by_class[2], mr.wrong_by_class[3],
                mr.pool_by_class[3], mr.added, more.size(), mr.seconds);
            log(buf);
        }
        rep.mining.push_back(mr);
        head = train_classifier_head(mined_frames, samples,
                                     round + 1 == params.mine_rounds ? params : round_params,
                                     head_cv ? &*head_cv : nullptr);
        if (!head) return head.error();
    }
    rep.classifier_samples = static_cast<int>(samples.size());
    rep.seconds_classifier = seconds_since(t0);
    if (log && head_cv) {
        std::string line = "classifier: frame-disjoint cross-validation (mean class error):";
        for (const auto& c : head_cv->cells) {
            char buf[96];
            std::snprintf(buf, sizeof buf, " C %g gamma %g %.4f;", c.C, c.gamma, c.error);
            line += buf;
        }
        char buf[96];
        std::snprintf(buf, sizeof buf, " chosen C %g gamma %g", head_cv->C, head_cv->gamma);
        log(line + buf);
    }
    if (log)
        log("classifier: wall stage " + head->svm.describe_wall_stage() + "; stairs stage " +
            head->svm.describe_stairs_stage());

    Json m = Json::object();
    m["format"] = "ers-obstacle-bundle-1";
    m["window"] = params.window;
    m["components"] = head->pca.components();
    m["roi_side"] = head->pca.side();
    m["vector"] = to_string(head->pca.spec().kind);
    m["kernel"] = to_string(params.kernel);
    m["kernels"] = Json::object();
    m["kernels"]["wall"] = head->svm.describe_wall_stage();
    m["kernels"]["stairs"] = head->svm.describe_stairs_stage();
    if (head->pca.has_stairs_profile()) {  // session 10
        const StairsProfileSpec& ps = head->pca.stairs_profile_spec();
        Json j = Json::object();
        j["rows"] = ps.rows;
        j["spectrum"] = ps.spectrum;
        j["columns"] = Json::array({ps.col_lo, ps.col_hi});
        j["band"] = Json::array({ps.row_lo, ps.row_hi});
        j["weight"] = head->pca.stairs_profile_weight();
        j["scaling"] = head->pca.stairs_profile_by_group() ? "groups" : "values";
        j["values"] = ps.size();
        if (ps.has_side()) j["side"] = Json::array({ps.side_out, ps.side_in});  // session 13
        if (ps.has_bands()) j["bands"] = true;
        if (ps.has_extra()) j["extra_weight"] = head->pca.stairs_side_weight();
        m["stairs_profile"] = j;
    }
    if (!params.stage2_from.empty()) m["stage2_from"] = params.stage2_from;
    m["boost"] = params.cascade.boost == BoostType::Gentle ? "gentle" : "discrete";
    m["seed"] = static_cast<double>(params.seed);
    m["data"] = params.data_description;
    m["detection"] = final_detection.to_json();
    Json c = Json::object();
    c["stages"] = static_cast<int>(rep.cascade.cascade.stages.size());
    c["weak_classifiers"] = rep.cascade.cascade.weak_count();
    c["features"] = static_cast<int>(rep.cascade.cascade.features.size());
    c["positives"] = rep.cascade.positives_used;
    c["stop_reason"] = rep.cascade.stop_reason;
    c["min_hit_rate"] = params.cascade.min_hit_rate;
    c["max_false_alarm"] = params.cascade.max_false_alarm;
    m["cascade"] = c;
    m["train_frames"] = rep.train_frames;
    m["validation_frames"] = rep.validation_frames;
    m["classifier_samples"] = rep.classifier_samples;
    m["classifier_detections_per_frame"] = params.classifier_detections_per_frame;
    m["classifier_samples_per_frame"] = params.classifier_samples_per_frame;
    if (params.classifier_detection_jitter > 0)
        m["classifier_detection_jitter"] = params.classifier_detection_jitter;
    m["classifier_frames"] =
        params.classifier_all_frames ? "all (validation frames included)" : "training split";
    if (head_cv) m["svm_cv_by_frame"] = head_cv->to_json();
    if (!rep.mining.empty()) {
        Json mj = Json::object();
        mj["rounds"] = static_cast<int>(rep.mining.size());
        mj["keep_right"] = params.mine_keep_right;
        mj["per_round"] = Json::array();
        for (const auto& r : rep.mining) mj["per_round"].push_back(r.to_json());
        m["mining"] = mj;
    }
    if (auto st = save_bundle_parts(out_dir, head->pca, head->svm, m); !st) return st.error();

    // Held-out accuracy of the bundle as written, through the runtime recogniser.
    auto rec = ObstacleRecognizer::load(out_dir, final_detection);
    if (!rec) return rec.error();
    rep.validation = measure_accuracy(*rec, held_out);
    rep.seconds_total = seconds_since(t_start);
    m["validation"] = rep.validation.to_json();
    Json t = Json::object();
    t["cascade_s"] = rep.seconds_cascade;
    t["classifier_s"] = rep.seconds_classifier;
    t["total_s"] = rep.seconds_total;
    m["training_time"] = t;
    rep.manifest = m;
    if (auto st = save_bundle_parts(out_dir, head->pca, head->svm, m); !st) return st.error();
    if (log) {
        char buf[240];
        std::snprintf(
            buf, sizeof buf,
            "held-out frames: wall %.3f, stairs %.3f, slope %.3f, none %.3f (%d frames), %.2f ms/frame",
            rep.validation.accuracy(ObstacleClass::Wall), rep.validation.accuracy(ObstacleClass::Stairs),
            rep.validation.accuracy(ObstacleClass::Slope), rep.validation.accuracy(ObstacleClass::None),
            rep.validation_frames, rep.validation.mean_ms());
        log(buf);
    }
    return rep;
}

}  // namespace ers::recognition
