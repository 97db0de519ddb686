#include "recognition/haar_cascade_trainer.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <random>
#include <thread>

#include "recognition/stump_search.hpp"

namespace ers::recognition {

void parallel_chunks(int n, int threads, const std::function<void(int, int)>& fn) {
    if (n <= 0) return;
    if (threads <= 0) threads = std::max(1u, std::thread::hardware_concurrency());
    threads = std::min(threads, n);
    if (threads <= 1) {
        fn(0, n);
        return;
    }
    std::vector<std::thread> pool;
    pool.reserve(static_cast<std::size_t>(threads));
    for (int t = 0; t < threads; ++t) {
        const int b = static_cast<int>(static_cast<long long>(n) * t / threads);
        const int e = static_cast<int>(static_cast<long long>(n) * (t + 1) / threads);
        pool.emplace_back([&fn, b, e] { fn(b, e); });
    }
    for (auto& th : pool) th.join();
}

std::string StageReport::line() const {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "stage %2d: %2d weak, held-out hit %.4f, held-out false alarm %.3f, train hit %.4f, "
                  "background acceptance %.2e, %d pos / %d neg, %.1f s",
                  stage, weak, hit_rate, false_alarm, train_hit_rate, background_acceptance, positives,
                  negatives, seconds);
    return buf;
}

HaarCascadeTrainer::HaarCascadeTrainer(CascadeTrainerParams params) : params_(std::move(params)) {}

namespace {

using Clock = std::chrono::steady_clock;

struct Bootstrap {
    std::vector<cv::Mat> crops;
    double scanned = 0, accepted = 0;
};

// Windows of one background frame that the cascade accepts, reservoir-sampled to at most `cap` (0: all).
void scan_frame(const HaarCascade& cascade, const cv::Mat& grey, double scale_factor, int min_window,
                int min_centre_row, int gate_row, double gate_fraction, int cap, std::mt19937_64& rng,
                std::vector<cv::Mat>& out, double& scanned, double& accepted) {
    const cv::Size w = cascade.window;
    const cv::Rect nr = norm_rect(w);
    const double area = nr.area();
    std::vector<std::pair<const PyramidLevel*, cv::Point>> kept;
    const auto levels = build_pyramid(grey, w, scale_factor, cv::Size(min_window, min_window));
    long seen = 0;
    for (const PyramidLevel& l : levels) {
        const int* sum = l.sum.ptr<int>();
        const int step = static_cast<int>(l.sum.step1());
        const double* sq = l.sqsum.ptr<double>();
        const int qstep = static_cast<int>(l.sqsum.step1());
        for (int y = 0; y + w.height < l.sum.rows; y += l.ystep) {
            if (min_centre_row > 0 && (y + 0.5 * w.height) * l.scale < min_centre_row) continue;
            if (gate_row > 0 && (y + gate_fraction * w.height) * l.scale < gate_row) continue;
            for (int x = 0; x + w.width < l.sum.cols; x += l.ystep) {
                scanned += 1;
                const int* p = sum + y * step + x;
                const int s = rect_sum(p, step, nr);
                const double* q = sq + y * qstep + x;
                const double qs = q[nr.y * qstep + nr.x] - q[nr.y * qstep + nr.x + nr.width] -
                                  q[(nr.y + nr.height) * qstep + nr.x] +
                                  q[(nr.y + nr.height) * qstep + nr.x + nr.width];
                bool ok = false;
                const float nf = window_norm_factor(s, static_cast<unsigned>(qs), area, &ok);
                if (!ok) continue;
                if (!cascade.stages.empty() && cascade.evaluate(p, step, nf) != 1) continue;
                accepted += 1;
                ++seen;
                if (cap <= 0 || static_cast<int>(kept.size()) < cap) {
                    kept.push_back({&l, {x, y}});
                } else {
                    std::uniform_int_distribution<long> pick(0, seen - 1);
                    const long j = pick(rng);
                    if (j < cap) kept[static_cast<std::size_t>(j)] = {&l, {x, y}};
                }
            }
        }
    }
    for (const auto& [l, pt] : kept) out.push_back(l->image(cv::Rect(pt, w)).clone());
}

// Negatives the cascade still accepts, from the background frames in a seeded order (deterministic for
// any thread count: frames go in fixed batches and results are kept in frame order).
Bootstrap bootstrap(const HaarCascade& cascade, const std::vector<cv::Mat>& background, int needed,
                    const CascadeTrainerParams& p, std::uint64_t stage_seed, int threads) {
    Bootstrap b;
    if (background.empty() || needed <= 0) return b;
    std::vector<int> order(background.size());
    std::iota(order.begin(), order.end(), 0);
    std::mt19937_64 rng(stage_seed);
    std::shuffle(order.begin(), order.end(), rng);
    const int caps[] = {p.max_hits_per_frame, p.max_hits_per_frame * 4, 0};
    for (int pass = 0; pass < 3 && static_cast<int>(b.crops.size()) < needed; ++pass) {
        const int batch = std::max(1, threads) * 4;
        for (std::size_t start = 0; start < order.size() && static_cast<int>(b.crops.size()) < needed;
             start += static_cast<std::size_t>(batch)) {
            const int n = static_cast<int>(std::min(order.size() - start, static_cast<std::size_t>(batch)));
            std::vector<std::vector<cv::Mat>> got(static_cast<std::size_t>(n));
            std::vector<double> scanned(static_cast<std::size_t>(n), 0),
                accepted(static_cast<std::size_t>(n), 0);
            parallel_chunks(n, threads, [&](int lo, int hi) {
                for (int k = lo; k < hi; ++k) {
                    const int fi = order[start + static_cast<std::size_t>(k)];
                    std::mt19937_64 frng(stage_seed * 1000003ull + static_cast<std::uint64_t>(fi) * 7919ull +
                                         static_cast<std::uint64_t>(pass));
                    scan_frame(cascade, background[static_cast<std::size_t>(fi)], p.scan_scale_factor,
                               p.min_window_px, p.min_centre_row_px, p.gate_row_px, p.gate_box_fraction,
                               caps[pass], frng, got[static_cast<std::size_t>(k)],
                               scanned[static_cast<std::size_t>(k)], accepted[static_cast<std::size_t>(k)]);
                }
            });
            for (int k = 0; k < n; ++k) {
                if (pass == 0) {
                    b.scanned += scanned[static_cast<std::size_t>(k)];
                    b.accepted += accepted[static_cast<std::size_t>(k)];
                }
                for (auto& c : got[static_cast<std::size_t>(k)]) b.crops.push_back(std::move(c));
            }
        }
        if (pass == 0 && b.accepted <= 0) break;
    }
    if (static_cast<int>(b.crops.size()) > needed) b.crops.resize(static_cast<std::size_t>(needed));
    return b;
}

std::vector<WindowSample> to_samples(const std::vector<cv::Mat>& crops, int threads) {
    std::vector<WindowSample> s(crops.size());
    parallel_chunks(static_cast<int>(crops.size()), threads, [&](int b, int e) {
        for (int i = b; i < e; ++i)
            s[static_cast<std::size_t>(i)] = make_window_sample(crops[static_cast<std::size_t>(i)]);
    });
    return s;
}

}  // namespace

Result<CascadeTrainingResult> HaarCascadeTrainer::train(
    const std::vector<cv::Mat>& positives, const std::vector<cv::Mat>& background,
    const std::function<void(const StageReport&)>& progress,
    const std::vector<cv::Mat>& extra_negatives) const {
    const CascadeTrainerParams& p = params_;
    const cv::Size win(p.window, p.window);
    const int threads =
        p.threads > 0 ? p.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    for (const auto& m : positives)
        if (m.type() != CV_8UC1 || m.size() != win)
            return Error{"every positive must be a CV_8UC1 " + std::to_string(p.window) + "x" +
                             std::to_string(p.window) + " crop",
                         "positives"};
    for (const auto& m : background)
        if (m.type() != CV_8UC1 || m.cols < p.window || m.rows < p.window)
            return Error{"background frames must be CV_8UC1 and at least the window size", "background"};
    if (p.min_hit_rate <= 0 || p.min_hit_rate > 1 || p.max_false_alarm <= 0 || p.max_false_alarm >= 1)
        return Error{"min_hit_rate must be in (0, 1] and max_false_alarm in (0, 1)", "params"};

    CascadeTrainingResult result;
    result.cascade.window = win;
    std::mt19937_64 rng(p.seed);

    // Positives: drop the flat ones (OpenCV never evaluates them), split train / held out.
    std::vector<WindowSample> all_pos;
    for (auto& s : to_samples(positives, threads)) {
        if (s.valid)
            all_pos.push_back(std::move(s));
        else
            ++result.positives_rejected;
    }
    result.positives_used = static_cast<int>(all_pos.size());
    if (all_pos.size() < 8) return Error{"fewer than 8 positives with texture (std dev > 10)", "positives"};
    std::shuffle(all_pos.begin(), all_pos.end(), rng);
    const std::size_t n_val =
        std::max<std::size_t>(2, static_cast<std::size_t>(all_pos.size() * p.validation_fraction));
    std::vector<WindowSample> pos_val(all_pos.begin(), all_pos.begin() + static_cast<long>(n_val));
    std::vector<WindowSample> pos_train(all_pos.begin() + static_cast<long>(n_val), all_pos.end());
    all_pos.clear();

    const std::vector<HaarFeature> all_features = enumerate_haar_features(win, p.features);
    if (all_features.empty()) return Error{"no Haar features fit the window", "features"};
    std::map<int, int> feature_slot;  // all_features index -> cascade.features index

    std::vector<WindowSample> extra = to_samples(extra_negatives, threads);
    for (int stage = 0; stage < p.max_stages; ++stage) {
        const auto t0 = Clock::now();
        if (pos_train.size() < 4 || pos_val.size() < 2) {
            result.stop_reason = "too few positives left";
            break;
        }
        // 1. Negatives the cascade so far still accepts.
        const int n_pos = static_cast<int>(pos_train.size() + pos_val.size());
        const int needed = p.negatives_per_stage > 0 ? p.negatives_per_stage : n_pos * 3 / 2;
        Bootstrap boot = bootstrap(result.cascade, background, needed, p,
                                   p.seed * 7777 + static_cast<std::uint64_t>(stage) + 1, threads);
        std::vector<WindowSample> negs = to_samples(boot.crops, threads);
        const double acceptance = boot.scanned > 0 ? boot.accepted / boot.scanned : 0.0;
        if (stage == 0)
            for (auto& s : extra)
                if (s.valid) negs.push_back(s);
        negs.erase(std::remove_if(negs.begin(), negs.end(), [](const WindowSample& s) { return !s.valid; }),
                   negs.end());
        if (!background.empty() &&
            (acceptance < p.min_acceptance || static_cast<int>(negs.size()) < std::max(8, needed / 10))) {
            char buf[160];
            std::snprintf(buf, sizeof buf,
                          "background exhausted before stage %d (acceptance %.2e, %zu negatives found)",
                          stage, acceptance, negs.size());
            result.stop_reason = buf;
            break;
        }
        if (negs.size() < 8) {
            result.stop_reason = "fewer than 8 negatives";
            break;
        }
        std::shuffle(negs.begin(), negs.end(), rng);
        const std::size_t nv =
            std::max<std::size_t>(2, static_cast<std::size_t>(negs.size() * p.validation_fraction));
        std::vector<WindowSample> neg_val(negs.begin(), negs.begin() + static_cast<long>(nv));
        std::vector<WindowSample> neg_train(negs.begin() + static_cast<long>(nv), negs.end());
        negs.clear();

        // 2. Training matrix: the stage's random pool of features on every training sample, sorted.
        std::vector<const WindowSample*> train;
        for (auto& s : pos_train) train.push_back(&s);
        for (auto& s : neg_train) train.push_back(&s);
        if (train.size() > 65535) train.resize(65535);
        const int n = static_cast<int>(train.size());
        const int n_train_pos = static_cast<int>(std::min<std::size_t>(pos_train.size(), 65535));
        std::vector<int> pool(all_features.size());
        std::iota(pool.begin(), pool.end(), 0);
        if (static_cast<int>(pool.size()) > p.feature_pool) {
            std::shuffle(pool.begin(), pool.end(), rng);
            pool.resize(static_cast<std::size_t>(p.feature_pool));
            std::sort(pool.begin(), pool.end());
        }
        const int nf = static_cast<int>(pool.size());
        std::vector<float> values(static_cast<std::size_t>(nf) * n);
        std::vector<std::uint16_t> order(static_cast<std::size_t>(nf) * n);
        parallel_chunks(nf, threads, [&](int b, int e) {
            // Samples in blocks that stay in cache while every feature of the chunk reads them (the
            // integral images of all samples are megabytes; one pass per feature went to memory each time).
            constexpr int kBlock = 96;
            for (int i0 = 0; i0 < n; i0 += kBlock) {
                const int i1 = std::min(n, i0 + kBlock);
                for (int j = b; j < e; ++j) {
                    const HaarFeature& f =
                        all_features[static_cast<std::size_t>(pool[static_cast<std::size_t>(j)])];
                    float* v = &values[static_cast<std::size_t>(j) * n];
                    for (int i = i0; i < i1; ++i)
                        v[i] = f.evaluate(train[static_cast<std::size_t>(i)]->sum_ptr(),
                                          train[static_cast<std::size_t>(i)]->step()) *
                               train[static_cast<std::size_t>(i)]->norm_factor;
                }
            }
            std::vector<float> scratch(static_cast<std::size_t>(n));
            for (int j = b; j < e; ++j) {
                float* v = &values[static_cast<std::size_t>(j) * n];
                std::uint16_t* o = &order[static_cast<std::size_t>(j) * n];
                std::iota(o, o + n, std::uint16_t{0});
                std::sort(o, o + n, [v](std::uint16_t a, std::uint16_t c) { return v[a] < v[c]; });
                // In sorted order from now on: each round's search reads them in that order.
                for (int k = 0; k < n; ++k) scratch[static_cast<std::size_t>(k)] = v[o[k]];
                std::copy(scratch.begin(), scratch.end(), v);
            }
        });

        // 3. Boosting rounds until the held-out rates are met.
        std::vector<double> w(static_cast<std::size_t>(n)), y(static_cast<std::size_t>(n));
        std::vector<BoostWeight> wy(static_cast<std::size_t>(n));
        const int n_train_neg = n - n_train_pos;
        for (int i = 0; i < n; ++i) {
            y[static_cast<std::size_t>(i)] = i < n_train_pos ? 1.0 : -1.0;
            w[static_cast<std::size_t>(i)] =
                i < n_train_pos ? 0.5 / n_train_pos : 0.5 / std::max(1, n_train_neg);
        }
        std::vector<double> train_sum(static_cast<std::size_t>(n), 0.0), pos_val_sum(pos_val.size(), 0.0),
            neg_val_sum(neg_val.size(), 0.0);
        HaarStage st;
        std::vector<float> v(static_cast<std::size_t>(n));  // the chosen feature's values, sample order
        double hit = 0, fa = 1, train_hit = 0;
        const int max_weak = p.first_stage_weak > 0
                                 ? std::min(p.max_weak_per_stage, p.first_stage_weak * (stage + 1))
                                 : p.max_weak_per_stage;
        for (int round = 0; round < max_weak; ++round) {
            double w_total = 0, wy_total = 0, wpos = 0;
            for (int i = 0; i < n; ++i) {
                wy[static_cast<std::size_t>(i)] = {
                    w[static_cast<std::size_t>(i)],
                    w[static_cast<std::size_t>(i)] * y[static_cast<std::size_t>(i)]};
                w_total += w[static_cast<std::size_t>(i)];
                wy_total += wy[static_cast<std::size_t>(i)].wy;
                if (y[static_cast<std::size_t>(i)] > 0) wpos += w[static_cast<std::size_t>(i)];
            }
            std::vector<StumpSplit> best_per_thread(static_cast<std::size_t>(threads));
            std::atomic<int> next_chunk{0};
            parallel_chunks(threads, threads, [&](int tb, int te) {
                for (int t = tb; t < te; ++t) {
                    StumpSplit best;
                    const int lo = static_cast<int>(static_cast<long long>(nf) * t / threads);
                    const int hi = static_cast<int>(static_cast<long long>(nf) * (t + 1) / threads);
                    for (int j = lo; j < hi; ++j) {
                        StumpSplit s = best_stump(&values[static_cast<std::size_t>(j) * n],
                                                  &order[static_cast<std::size_t>(j) * n], n, wy.data(),
                                                  w_total, wy_total, wpos, p.boost);
                        if (s.error < best.error) {
                            s.pool_index = j;
                            best = s;
                        }
                    }
                    best_per_thread[static_cast<std::size_t>(t)] = best;
                }
            });
            (void)next_chunk;
            StumpSplit best;
            for (const auto& s : best_per_thread)
                if (s.pool_index >= 0 && (best.pool_index < 0 || s.error < best.error)) best = s;
            if (best.pool_index < 0) break;
            const int global = pool[static_cast<std::size_t>(best.pool_index)];
            const HaarFeature& f = all_features[static_cast<std::size_t>(global)];
            auto slot = feature_slot.find(global);
            int slot_index;
            if (slot == feature_slot.end()) {
                slot_index = static_cast<int>(result.cascade.features.size());
                feature_slot[global] = slot_index;
                result.cascade.features.push_back(f);
            } else {
                slot_index = slot->second;
            }
            st.stumps.push_back({slot_index, best.threshold, best.left, best.right});
            // Weights and sums (the chosen feature's values back in sample order).
            const float* chosen = &values[static_cast<std::size_t>(best.pool_index) * n];
            const std::uint16_t* o = &order[static_cast<std::size_t>(best.pool_index) * n];
            for (int k = 0; k < n; ++k) v[o[k]] = chosen[k];
            double norm = 0;
            for (int i = 0; i < n; ++i) {
                const double h = v[i] < best.threshold ? best.left : best.right;
                train_sum[static_cast<std::size_t>(i)] += static_cast<float>(h);
                w[static_cast<std::size_t>(i)] *= std::exp(-y[static_cast<std::size_t>(i)] * h);
                norm += w[static_cast<std::size_t>(i)];
            }
            for (auto& x : w) x /= norm;
            auto add = [&](const std::vector<WindowSample>& set, std::vector<double>& sums) {
                for (std::size_t i = 0; i < set.size(); ++i) {
                    const float fv = f.evaluate(set[i].sum_ptr(), set[i].step()) * set[i].norm_factor;
                    sums[i] += fv < best.threshold ? best.left : best.right;
                }
            };
            add(pos_val, pos_val_sum);
            add(neg_val, neg_val_sum);
            // Threshold keeping min_hit_rate of the held-out positives.
            std::vector<double> sorted = pos_val_sum;
            std::sort(sorted.begin(), sorted.end());
            // Misses allowed: (1 - min_hit_rate) of the held-out positives, rounded (a few hundred held-out
            // positives would otherwise allow none, and one odd sample would block every stage).
            const std::size_t miss =
                static_cast<std::size_t>(std::lround((1.0 - p.min_hit_rate) * sorted.size()));
            const double thr_d = sorted[std::min(miss, sorted.size() - 1)];
            float thr = static_cast<float>(thr_d);
            if (static_cast<double>(thr) > thr_d) thr = std::nextafter(thr, -INFINITY);
            st.threshold = thr;
            const double eff = static_cast<double>(thr - HaarCascade::kStageThresholdEps);
            auto rate = [eff](const std::vector<double>& sums, std::size_t count) {
                std::size_t k = 0;
                for (std::size_t i = 0; i < count; ++i) k += sums[i] >= eff;
                return count ? static_cast<double>(k) / static_cast<double>(count) : 0.0;
            };
            hit = rate(pos_val_sum, pos_val_sum.size());
            fa = rate(neg_val_sum, neg_val_sum.size());
            train_hit = rate(train_sum, static_cast<std::size_t>(n_train_pos));
            if (fa <= p.max_false_alarm) break;
        }
        if (st.stumps.empty()) {
            result.stop_reason = "no stump could be trained";
            break;
        }
        result.cascade.stages.push_back(st);
        // 4. Positives that reach the next stage.
        const int k = static_cast<int>(result.cascade.stages.size()) - 1;
        auto keep = [&](std::vector<WindowSample>& set) {
            set.erase(
                std::remove_if(set.begin(), set.end(),
                               [&](const WindowSample& s) { return !result.cascade.stage_passes(k, s); }),
                set.end());
        };
        keep(pos_train);
        keep(pos_val);
        StageReport r;
        r.stage = stage;
        r.weak = static_cast<int>(st.stumps.size());
        r.hit_rate = hit;
        r.false_alarm = fa;
        r.train_hit_rate = train_hit;
        r.background_acceptance = stage == 0 ? 1.0 : acceptance;
        r.positives = n_pos;
        r.negatives = static_cast<int>(neg_train.size() + neg_val.size());
        r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
        result.stages.push_back(r);
        if (progress) progress(r);
    }
    if (result.stop_reason.empty()) result.stop_reason = "reached max_stages";
    if (result.cascade.stages.empty())
        return Error{"no stage could be trained: " + result.stop_reason, "cascade"};
    return result;
}

}  // namespace ers::recognition
