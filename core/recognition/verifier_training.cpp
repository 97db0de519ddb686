#include "recognition/verifier_training.hpp"

#include <algorithm>
#include <array>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <random>
#include <sstream>

#include "recognition/haar_cascade_trainer.hpp"
#include "recognition/obstacle_evidence.hpp"

namespace ers::recognition {

namespace {
cv::Mat grey_of(const cv::Mat& m) {
    if (m.channels() == 1) return m;
    cv::Mat g;
    cv::cvtColor(m, g, m.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
    return g;
}
// Keeps at most n of v (seeded shuffle, then the original order restored).
void subsample(std::vector<VerifierSample>& v, int n, std::uint64_t seed) {
    if (n <= 0 || static_cast<int>(v.size()) <= n) return;
    std::vector<std::size_t> ids(v.size());
    std::iota(ids.begin(), ids.end(), 0);
    std::mt19937_64 rng(seed);
    std::shuffle(ids.begin(), ids.end(), rng);
    ids.resize(static_cast<std::size_t>(n));
    std::sort(ids.begin(), ids.end());
    std::vector<VerifierSample> out;
    out.reserve(ids.size());
    for (std::size_t i : ids) out.push_back(v[i]);
    v = std::move(out);
}
}  // namespace

Json VerifierScore::to_json() const {
    Json o = Json::object();
    o["positives"] = positives;
    o["negatives"] = negatives;
    o["positives_kept"] = positives ? static_cast<double>(positives_kept) / positives : 0.0;
    o["negatives_rejected"] = negatives ? static_cast<double>(negatives_rejected) / negatives : 0.0;
    return o;
}

Result<std::vector<VerifierSample>> verifier_samples(const std::vector<LabelledFrame>& frames,
                                                     const std::string& cascade_path,
                                                     const VerifierTrainingParams& params, bool with_jitter) {
    {
        cv::CascadeClassifier probe;
        if (!probe.load(cascade_path)) return Error{"OpenCV cannot load the cascade", cascade_path};
    }
    const int n = static_cast<int>(frames.size());
    std::vector<std::vector<VerifierSample>> per_frame(frames.size());
    const int cv_threads = cv::getNumThreads();
    cv::setNumThreads(1);  // our own threads; OpenCV's inside detectMultiScale would oversubscribe
    parallel_chunks(n, params.threads, [&](int b, int e) {
        cv::CascadeClassifier cascade;
        cascade.load(cascade_path);
        for (int i = b; i < e; ++i) {
            const auto& f = frames[static_cast<std::size_t>(i)];
            if (f.image.empty()) continue;
            auto& out = per_frame[static_cast<std::size_t>(i)];
            const cv::Mat grey = grey_of(f.image);
            const bool obstacle = f.cls != ObstacleClass::None && f.roi.area() > 0;
            int pos = 0, neg = 0;
            for (const Detection& d : detect_obstacles(cascade, grey, params.detection)) {
                if (!obstacle) {
                    if (neg < params.negative_detections) out.push_back({i, d.box, false, 0});
                    ++neg;
                    continue;
                }
                const double ov = overlap_of_smaller(d.box, f.roi);
                if (ov >= params.positive_overlap && pos < params.positive_detections) {
                    out.push_back({i, d.box, true, 0});
                    ++pos;
                } else if (ov < params.negative_overlap && neg < params.negative_detections) {
                    out.push_back({i, d.box, false, 0});
                    ++neg;
                }
            }
            if (obstacle && with_jitter) {
                std::mt19937_64 rng(params.seed * 15485863ull + static_cast<std::uint64_t>(i));
                for (int j = 0; j < params.jittered_positives; ++j) {
                    const cv::Rect sq = j == 0 ? context_square(f.roi, grey.size())
                                               : jittered_square(f.roi, grey.size(), params.augment, rng);
                    out.push_back({i, sq, true, j == 0 ? 0 : (rng() | 1u)});
                }
            }
        }
    });
    cv::setNumThreads(cv_threads);
    std::vector<VerifierSample> all;
    for (auto& v : per_frame) all.insert(all.end(), v.begin(), v.end());
    return all;
}

cv::Mat verifier_features(const std::vector<LabelledFrame>& frames,
                          const std::vector<VerifierSample>& samples, const ObstaclePca& pca,
                          const VerifierTrainingParams& params) {
    cv::Mat rows(static_cast<int>(samples.size()), pca.input_size(), CV_32F);
    parallel_chunks(static_cast<int>(samples.size()), params.threads, [&](int b, int e) {
        for (int k = b; k < e; ++k) {
            const auto& s = samples[static_cast<std::size_t>(k)];
            const cv::Mat& image = frames[static_cast<std::size_t>(s.frame)].image;
            training_roi_vector(image, s.roi, s.augment_seed, pca.spec(), params.augment).copyTo(rows.row(k));
        }
    });
    return pca.project(rows);
}

Status verifier_training_samples(const std::vector<LabelledFrame>& frames, const std::string& cascade_path,
                                 const VerifierTrainingParams& params, std::vector<VerifierSample>& pos,
                                 std::vector<VerifierSample>& neg) {
    auto samples = verifier_samples(frames, cascade_path, params, /*with_jitter=*/true);
    if (!samples) return samples.error();
    pos.clear();
    neg.clear();
    for (const auto& s : *samples) (s.obstacle ? pos : neg).push_back(s);
    subsample(pos, params.max_samples, params.seed * 3 + 1);
    subsample(neg, params.max_samples, params.seed * 3 + 2);
    return {};
}

Result<VerifierTrainingResult> train_verifier(const std::vector<LabelledFrame>& frames,
                                              const std::string& cascade_path, const ObstaclePca& pca,
                                              const VerifierTrainingParams& params) {
    if (pca.empty()) return Error{"no PCA to train the verifier on", "pca"};
    std::vector<VerifierSample> pos, neg;
    if (auto st = verifier_training_samples(frames, cascade_path, params, pos, neg); !st) return st.error();
    return train_verifier_on(frames, pos, neg, pca, params);
}

Result<VerifierTrainingResult> train_verifier_on(const std::vector<LabelledFrame>& frames,
                                                 const std::vector<VerifierSample>& pos,
                                                 const std::vector<VerifierSample>& neg,
                                                 const ObstaclePca& pca,
                                                 const VerifierTrainingParams& params) {
    if (pca.empty()) return Error{"no PCA to train the verifier on", "pca"};
    if (pos.size() < 2 || neg.size() < 2)
        return Error{"need at least 2 obstacle and 2 background detections (have " +
                         std::to_string(pos.size()) + ", " + std::to_string(neg.size()) + ")",
                     "data"};
    std::vector<VerifierSample> both = pos;
    both.insert(both.end(), neg.begin(), neg.end());
    cv::Mat x = verifier_features(frames, both, pca, params);
    cv::Mat y(static_cast<int>(both.size()), 1, CV_32S);
    for (int i = 0; i < y.rows; ++i) y.at<int>(i) = both[static_cast<std::size_t>(i)].obstacle ? 0 : 1;
    auto svm = cv::ml::SVM::create();
    svm->setType(cv::ml::SVM::C_SVC);
    svm->setKernel(cv::ml::SVM::RBF);
    svm->setC(params.C);
    svm->setGamma(params.gamma);
    svm->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 20000, 1e-4));
    if (params.obstacle_weight != 1.0)
        svm->setClassWeights((cv::Mat_<double>(2, 1) << params.obstacle_weight, 1.0));
    std::string cv_note;
    if (params.cv_by_frame && !params.cv_C.empty() && !params.cv_gamma.empty()) {
        std::vector<int> groups(both.size());
        for (std::size_t k = 0; k < both.size(); ++k) groups[k] = both[k].frame;
        const int folds = std::max(2, params.k_fold);
        const std::vector<int> fold = group_folds(groups, folds, params.seed);
        const int n_cells = static_cast<int>(params.cv_C.size() * params.cv_gamma.size());
        std::vector<std::array<int, 4>> tally(
            static_cast<std::size_t>(n_cells * folds));  // pos, pos ok, neg, neg ok
        parallel_chunks(n_cells * folds, params.threads, [&](int b, int e) {
            for (int j = b; j < e; ++j) {
                const int cell = j / folds, f = j % folds;
                std::vector<int> tr, te;
                for (int r = 0; r < x.rows; ++r)
                    (fold[static_cast<std::size_t>(r)] == f ? te : tr).push_back(r);
                cv::Mat xtr(static_cast<int>(tr.size()), x.cols, CV_32F),
                    ytr(static_cast<int>(tr.size()), 1, CV_32S);
                for (std::size_t i = 0; i < tr.size(); ++i) {
                    x.row(tr[i]).copyTo(xtr.row(static_cast<int>(i)));
                    ytr.at<int>(static_cast<int>(i)) = y.at<int>(tr[i]);
                }
                auto m = cv::ml::SVM::create();
                m->setType(cv::ml::SVM::C_SVC);
                m->setKernel(cv::ml::SVM::RBF);
                m->setC(params.cv_C[static_cast<std::size_t>(cell) / params.cv_gamma.size()]);
                m->setGamma(params.cv_gamma[static_cast<std::size_t>(cell) % params.cv_gamma.size()]);
                m->setTermCriteria(
                    cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 20000, 1e-4));
                if (params.obstacle_weight != 1.0)
                    m->setClassWeights((cv::Mat_<double>(2, 1) << params.obstacle_weight, 1.0));
                auto& t = tally[static_cast<std::size_t>(j)];
                t.fill(0);
                try {
                    m->train(cv::ml::TrainData::create(xtr, cv::ml::ROW_SAMPLE, ytr));
                } catch (const cv::Exception&) {
                    continue;
                }
                for (int r : te) {
                    const bool is_obstacle = y.at<int>(r) == 0;
                    const bool said_obstacle = m->predict(x.row(r)) < 0.5f;
                    t[is_obstacle ? 0 : 2]++;
                    if (said_obstacle == is_obstacle) t[is_obstacle ? 1 : 3]++;
                }
            }
        });
        double best = 2.0, best_C = params.C, best_gamma = params.gamma;
        std::ostringstream note;
        for (int cell = 0; cell < n_cells; ++cell) {
            std::array<int, 4> t{0, 0, 0, 0};
            for (int f = 0; f < folds; ++f)
                for (int q = 0; q < 4; ++q)
                    t[static_cast<std::size_t>(q)] +=
                        tally[static_cast<std::size_t>(cell * folds + f)][static_cast<std::size_t>(q)];
            const double pe = t[0] ? 1.0 - static_cast<double>(t[1]) / t[0] : 1.0;
            const double ne = t[2] ? 1.0 - static_cast<double>(t[3]) / t[2] : 1.0;
            const double err = 0.5 * (pe + ne);
            const double C = params.cv_C[static_cast<std::size_t>(cell) / params.cv_gamma.size()];
            const double g = params.cv_gamma[static_cast<std::size_t>(cell) % params.cv_gamma.size()];
            note << "C " << C << " gamma " << g << ": obstacle err " << pe << ", background err " << ne
                 << "; ";
            if (err < best) {
                best = err;
                best_C = C;
                best_gamma = g;
            }
        }
        note << "chosen C " << best_C << " gamma " << best_gamma;
        cv_note = note.str();
        svm->setC(best_C);
        svm->setGamma(best_gamma);
    }
    try {
        auto data = cv::ml::TrainData::create(x, cv::ml::ROW_SAMPLE, y);
        if (params.cv_by_frame) {
            svm->train(data);
        } else if (params.cross_validate) {
            const double step = std::max(1.1, params.grid_step);
            auto fixed = [](double v) { return cv::ml::ParamGrid(v, v, 2.0); };
            svm->trainAuto(data, std::max(2, params.k_fold), cv::ml::ParamGrid(0.01, 1000.0, step),
                           cv::ml::ParamGrid(1e-4, 2.0, step), fixed(0.1), fixed(0.1), fixed(1.0), fixed(2.0),
                           /*balanced=*/true);
        } else {
            svm->train(data);
        }
    } catch (const cv::Exception& e) {
        return Error{std::string("verifier SVM training failed: ") + e.what(), "svm"};
    }
    VerifierTrainingResult r;
    r.svm = svm;
    r.positives = static_cast<int>(pos.size());
    r.negatives = static_cast<int>(neg.size());
    std::ostringstream o;
    o << "rbf C=" << svm->getC() << " gamma=" << svm->getGamma()
      << " support_vectors=" << svm->getSupportVectors().rows;
    r.describe = o.str();
    r.cv_note = cv_note;
    return r;
}

Json VerifierMiningRound::to_json() const {
    Json o = Json::object();
    o["pool_none"] = pool_none;
    o["fired_none"] = fired_none;
    o["pool_obstacle"] = pool_obstacle;
    o["lost_obstacle"] = lost_obstacle;
    o["wrong_box"] = wrong_box;
    o["added_frames"] = added_frames;
    o["added_positives"] = added_positives;
    o["added_negatives"] = added_negatives;
    o["seconds"] = seconds;
    return o;
}

std::vector<int> verifier_hard_frames(const ObstacleRecognizer& recognizer,
                                      const std::vector<LabelledFrame>& pool, double positive_overlap,
                                      double keep_right, std::uint64_t seed, int threads,
                                      VerifierMiningRound& round) {
    // 0: empty, 1: right, 2: none fired, 3: obstacle called none, 4: box off the truth.
    std::vector<int> verdict(pool.size(), 0);
    parallel_chunks(static_cast<int>(pool.size()), threads, [&](int b, int e) {
        for (int k = b; k < e; ++k) {
            const auto& f = pool[static_cast<std::size_t>(k)];
            if (f.image.empty()) continue;
            const Recognition r = recognizer.recognize(f.image);
            const bool obstacle = f.cls != ObstacleClass::None && f.roi.area() > 0;
            int v = 1;
            if (!obstacle)
                v = r.cls != ObstacleClass::None ? 2 : 1;
            else if (r.cls == ObstacleClass::None)
                v = 3;
            else if (overlap_of_smaller(r.roi, f.roi) < positive_overlap)
                v = 4;
            verdict[static_cast<std::size_t>(k)] = v;
        }
    });
    std::vector<int> out;
    for (std::size_t k = 0; k < pool.size(); ++k) {
        const int v = verdict[k];
        if (v == 0) continue;
        const bool obstacle = pool[k].cls != ObstacleClass::None && pool[k].roi.area() > 0;
        (obstacle ? round.pool_obstacle : round.pool_none)++;
        if (v == 2) round.fired_none++;
        if (v == 3) round.lost_obstacle++;
        if (v == 4) round.wrong_box++;
        std::mt19937_64 rng(seed * 1000003ull + k);
        if (v >= 2 || std::uniform_real_distribution<double>(0.0, 1.0)(rng) < keep_right)
            out.push_back(static_cast<int>(k));
    }
    round.added_frames = static_cast<int>(out.size());
    return out;
}

Result<VerifierScore> score_verifier(const cv::Ptr<cv::ml::SVM>& svm,
                                     const std::vector<LabelledFrame>& frames,
                                     const std::string& cascade_path, const ObstaclePca& pca,
                                     const VerifierTrainingParams& params) {
    auto samples = verifier_samples(frames, cascade_path, params, /*with_jitter=*/false);
    if (!samples) return samples.error();
    VerifierScore s;
    if (samples->empty()) return s;
    cv::Mat x = verifier_features(frames, *samples, pca, params);
    for (int i = 0; i < x.rows; ++i) {
        const bool obstacle = svm->predict(x.row(i)) < 0.5f;
        if ((*samples)[static_cast<std::size_t>(i)].obstacle) {
            ++s.positives;
            if (obstacle) ++s.positives_kept;
        } else {
            ++s.negatives;
            if (!obstacle) ++s.negatives_rejected;
        }
    }
    return s;
}

}  // namespace ers::recognition
