// CascadeEvaluator: the cascade's own evaluator gives exactly cv::CascadeClassifier::detectMultiScale's raw
// windows (same positions, same order, same skip of the position after a first-stage rejection) and so the
// same grouped detections, on the shipped cascade, for every instruction set this CPU runs; over simulated
// frames of every built-in scenario (as the recogniser searches them: contrast-normalised, 120 rows, and at
// 320x240), random noise and gradients. Also prints a scratch timing of OpenCV against each path.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>
#include <random>
#include <string>

#include "common/resources.hpp"
#include "pipeline/frame_source.hpp"
#include "recognition/cascade_evaluator.hpp"
#include "recognition/cascade_xml.hpp"
#include "recognition/model_bundle.hpp"
#include "recognition/obstacle_recognizer.hpp"
#include "sim/scenario.hpp"

namespace ers::recognition {
namespace {

struct Shipped {
    cv::CascadeClassifier cc;
    HaarCascade haar;
    RecognizerParams params;
};

const Shipped& shipped() {
    static const Shipped s = [] {
        Shipped r;
        const std::string dir = resource_path("models/obstacles");
        EXPECT_TRUE(r.cc.load(dir + "/cascade.xml"));
        auto h = read_cascade_xml(dir + "/cascade.xml");
        EXPECT_TRUE(static_cast<bool>(h));
        if (h) r.haar = *h;
        auto b = ModelBundle::load(dir);
        if (b) r.params = RecognizerParams::from_json(b->manifest.at("detection"));
        return r;
    }();
    return s;
}

std::vector<CascadeIsa> isas() {
    std::vector<CascadeIsa> v{CascadeIsa::Scalar};
    if (static_cast<int>(best_cascade_isa()) >= 1) v.push_back(CascadeIsa::Avx2);
    if (static_cast<int>(best_cascade_isa()) >= 2) v.push_back(CascadeIsa::Avx512);
    return v;
}

// The images: simulated frames of every scenario (grey 320x240 and the recogniser's search image), noise,
// gradients.
const std::vector<cv::Mat>& images() {
    static const std::vector<cv::Mat> v = [] {
        std::vector<cv::Mat> out;
        for (const std::string& name : sim::builtin_scenarios()) {
            auto spec = pipeline::parse_sim_spec("sim:" + name + ",seed=1");
            if (!spec) continue;
            auto src = pipeline::SimFrameSource::create(*spec);
            if (!src) continue;
            cv::Mat f, g;
            for (int i = 0; i < 61 && (*src)->read(f); ++i) {
                if (i % 30 != 0) continue;
                cv::cvtColor(f, g, f.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
                out.push_back(search_image(g, shipped().params).image.clone());
                if (i == 30) out.push_back(g.clone());
            }
        }
        std::mt19937_64 rng(11);
        for (int k = 0; k < 4; ++k) {
            cv::Mat n(120, 160, CV_8UC1);
            cv::randu(n, 0, 256);
            if (k % 2) cv::GaussianBlur(n, n, cv::Size(5, 5), 1.5);
            out.push_back(n);
            cv::Mat g(120 + 7 * k, 160 + 13 * k, CV_8UC1);
            for (int y = 0; y < g.rows; ++y)
                for (int x = 0; x < g.cols; ++x)
                    g.at<uchar>(y, x) = cv::saturate_cast<uchar>((x * (k + 1) + y * (3 - k)) % 256 +
                                                                 static_cast<int>(rng() % 9) - 4);
            out.push_back(g);
        }
        return out;
    }();
    return v;
}

// OpenCV's clipObjects: boxes cut to the image, empty ones dropped.
std::vector<cv::Rect> clip(const std::vector<cv::Rect>& v, cv::Size sz) {
    std::vector<cv::Rect> out;
    for (const cv::Rect& r : v)
        if (const cv::Rect c = r & cv::Rect(0, 0, sz.width, sz.height); !c.empty()) out.push_back(c);
    return out;
}

TEST(CascadeEvaluator, GivesDetectMultiScalesRawWindowsAndDetectionsOnEveryPath) {
    const Shipped& s = shipped();
    ASSERT_FALSE(s.cc.empty());
    ASSERT_FALSE(s.haar.empty());
    cv::setNumThreads(1);  // detectMultiScale's single-thread order
    const CascadeEvaluator ev(s.haar);
    cv::CascadeClassifier cc = s.cc;
    ASSERT_GE(images().size(), 20u);
    long windows = 0;
    int checked = 0;
    // The recogniser's sizes (min 40 on the 120-row image, no max) and the whole pyramid (step 2 and 1).
    for (const auto& [lo, hi] : std::vector<std::pair<int, int>>{{40, 0}, {0, 0}, {31, 95}}) {
        for (const cv::Mat& img : images()) {
            const cv::Size mn(lo, lo), mx(hi, hi);
            std::vector<cv::Rect> want;
            cc.detectMultiScale(img, want, 1.25, 0, 0, mn, mx);
            std::vector<cv::Rect> want_g;
            cc.detectMultiScale(img, want_g, 1.25, 18, 0, mn, mx);
            windows += static_cast<long>(want.size());
            for (CascadeIsa isa : isas()) {
                const std::vector<cv::Rect> raw = cascade_detect_raw(ev, img, 1.25, mn, mx, isa);
                const std::vector<cv::Rect> got = clip(raw, img.size());  // detectMultiScale clips its output
                if (got != want) {
                    std::size_t i = 0;
                    while (i < got.size() && i < want.size() && got[i] == want[i]) ++i;
                    ADD_FAILURE() << to_string(isa) << " image " << img.size() << " sizes " << lo << "-" << hi
                                  << ": " << got.size() << " vs " << want.size()
                                  << " raw windows, first differ at " << i << ": "
                                  << (i < got.size() ? got[i] : cv::Rect()) << " vs "
                                  << (i < want.size() ? want[i] : cv::Rect());
                    return;
                }
                std::vector<cv::Rect> g = raw;
                std::vector<int> w;
                group_rectangles(g, w, 18, 0.2);
                EXPECT_EQ(clip(g, img.size()), want_g) << to_string(isa);
                ++checked;
            }
        }
    }
    EXPECT_GT(windows, 1000);  // the obstacle frames give raw windows
    std::printf("[ CascadeEvaluator ] %d image x path checks, %ld raw windows\n", checked, windows);
}

TEST(CascadeEvaluator, RunAtIsOpenCVsDecisionOnEachWindow) {
    // Each position of a level, one at a time (no skip), against the scan's decisions.
    const CascadeEvaluator ev(shipped().haar);
    const cv::Mat& img = images().front();
    for (int step : {1, 2}) {
        CascadeLevel L;
        ev.prepare(img, step, L);
        std::vector<cv::Point> hits;
        ev.scan(L, step == 2 ? 1 : 0, 0, L.width - 25, L.height - 25, CascadeThin::None, hits,
                CascadeIsa::Scalar);
        for (CascadeIsa isa : isas()) {
            std::vector<cv::Point> h2;
            ev.scan(L, step == 2 ? 1 : 0, 0, L.width - 25, L.height - 25, CascadeThin::None, h2, isa);
            EXPECT_EQ(h2, hits) << to_string(isa);
        }
        for (const cv::Point& p : hits) EXPECT_EQ(ev.run_at(L, p.x, p.y), 1);
    }
}

TEST(CascadeEvaluator, ThinScansKeepTheirShareAndDecideTheSkipOnTheRest) {
    // A thinned scan keeps exactly the full scan's windows of its share (the windows not kept still decide
    // OpenCV's skip of the next position).
    const CascadeEvaluator ev(shipped().haar);
    for (const cv::Mat& img : images()) {
        CascadeLevel L;
        cv::Mat level;
        cv::resize(img, level, cv::Size(cvRound(img.cols / 1.953125f), cvRound(img.rows / 1.953125f)), 0, 0,
                   cv::INTER_LINEAR_EXACT);
        ev.prepare(level, 2, L);
        std::vector<cv::Point> all;
        ev.scan(L, 0, 0, L.width - 25, L.height - 25, CascadeThin::None, all, CascadeIsa::Scalar);
        for (CascadeThin t : {CascadeThin::Checker, CascadeThin::EvenQuarter}) {
            std::vector<cv::Point> want;
            for (const cv::Point& p : all) {
                const int gx = p.x / 2, gy = p.y / 2;
                if (t == CascadeThin::Checker ? (gx + gy) % 2 == 0 : gx % 2 == 0 && gy % 2 == 0)
                    want.push_back(p);
            }
            for (CascadeIsa isa : isas()) {
                std::vector<cv::Point> got;
                ev.scan(L, 0, 0, L.width - 25, L.height - 25, t, got, isa);
                EXPECT_EQ(got, want) << to_string(isa);
            }
        }
    }
}

TEST(CascadeEvaluator, TheRecogniserDetectsAsWithDetectMultiScale) {
    // The shipped bundle with its own evaluator (ERS_CASCADE=own) and by default (detectMultiScale on level
    // crops or on the whole image), on the shipped settings and the other searches: the same detections
    // (boxes, neighbour counts, order) on every frame, and the same stream answers (temporal search); the
    // horizon band with a camera view.
    const std::string dir = resource_path("models/obstacles");
    cv::setNumThreads(1);
    ::unsetenv("ERS_CASCADE");
    auto ocv = ObstacleRecognizer::load(dir);  // the default: OpenCV's detectMultiScale
    ::setenv("ERS_CASCADE", "own", 1);
    auto own = ObstacleRecognizer::load(dir);
    ::unsetenv("ERS_CASCADE");
    ASSERT_TRUE(ocv && own);
    EXPECT_STREQ(ocv->detector(), "opencv");
    EXPECT_STREQ(own->detector(), "own");
    const RecognizerParams shipped_p = own->params();
    std::vector<RecognizerParams> variants(9, shipped_p);
    variants[1].level_step = 0;    // detectMultiScale on the whole image
    variants[2].level_phases = 1;  // the quarter grid + level_thin_fine
    variants[3].level_phases = 4;
    variants[3].level_thin_fine = false;
    variants[4].level_step = 0;
    variants[4].min_size_px = 0;
    variants[5].track_every = 3;   // search around the last ROI
    variants[6].band_min_u = 0.4;  // the horizon band (with a camera view): per-level crops
    variants[6].band_max_u = 1.4;
    variants[7] = variants[6];
    variants[7].level_step = 0;
    variants[8] = variants[7];
    variants[8].band_min_u = -100;
    variants[8].band_max_u = 100;
    int frames = 0, boxes = 0, band_boxes = 0;
    for (std::size_t v = 0; v < variants.size(); ++v) {
        ocv->set_params(variants[v]);
        own->set_params(variants[v]);
        RecognizerStream sa, sb;
        for (const cv::Mat& img : images()) {
            CameraView view{CameraIntrinsics::from_hfov(img.cols, img.rows), {}};
            view.pose.position = Eigen::Vector3d(0, 0, 0.45);
            const bool band = variants[v].band_min_u != 0.0;
            const std::vector<Detection> a = band ? ocv->detect(img, view) : ocv->detect(img),
                                         b = band ? own->detect(img, view) : own->detect(img);
            ASSERT_EQ(a.size(), b.size()) << "variant " << v;
            for (std::size_t i = 0; i < a.size(); ++i) {
                EXPECT_EQ(a[i].box, b[i].box) << "variant " << v;
                EXPECT_EQ(a[i].neighbours, b[i].neighbours) << "variant " << v;
            }
            boxes += static_cast<int>(a.size());
            if (band) band_boxes += static_cast<int>(a.size());
            ++frames;
            if (variants[v].track_every > 0) {
                const Recognition ra = ocv->recognize(img, sa), rb = own->recognize(img, sb);
                EXPECT_EQ(ra.roi, rb.roi);
                EXPECT_EQ(ra.neighbours, rb.neighbours);
                EXPECT_EQ(ra.searched_around, rb.searched_around);
                EXPECT_EQ(ra.score, rb.score);
            }
        }
    }
    EXPECT_GT(boxes, frames / 2);
    EXPECT_GT(band_boxes, 20);
    std::printf("[ CascadeEvaluator ] %d frames x settings, %d detections (%d with a band)\n", frames, boxes,
                band_boxes);
}

TEST(CascadeEvaluator, ScratchTimer) {
    // Not a check: microseconds per image, OpenCV's detectMultiScale (raw) against each path.
    const Shipped& s = shipped();
    cv::setNumThreads(1);
    const CascadeEvaluator ev(s.haar);
    cv::CascadeClassifier cc = s.cc;
    std::vector<cv::Mat> imgs;
    for (const cv::Mat& m : images())
        if (m.rows == 120) imgs.push_back(m);
    auto time = [&](auto&& fn) {
        const auto t0 = std::chrono::steady_clock::now();
        for (int r = 0; r < 3; ++r)
            for (const cv::Mat& m : imgs) fn(m);
        return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() /
               (3.0 * static_cast<double>(imgs.size()));
    };
    std::vector<cv::Rect> v;
    const double ocv = time([&](const cv::Mat& m) { cc.detectMultiScale(m, v, 1.25, 0, 0, {40, 40}, {}); });
    std::printf("[ CascadeEvaluator ] %zu images (120 rows, min 40): opencv %.0f us", imgs.size(), ocv);
    for (CascadeIsa isa : isas())
        std::printf(", %s %.0f us", to_string(isa), time([&](const cv::Mat& m) {
                        v = cascade_detect_raw(ev, m, 1.25, {40, 40}, {}, isa);
                    }));
    std::printf("\n");
}

}  // namespace
}  // namespace ers::recognition
