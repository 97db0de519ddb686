// The whole recogniser on a small synthetic world: a bundle trained by train_obstacle_bundle loads, finds
// and classifies held-out frames, leaves empty frames alone, and every missing or malformed bundle file
// fails with that file named.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <tuple>

#include "recognition/model_bundle.hpp"
#include "recognition/obstacle_recognizer.hpp"
#include "recognition/obstacle_training.hpp"
#include "recognition/training_samples.hpp"
#include "recognition_test_util.hpp"

namespace ers::recognition {
namespace {

namespace fs = std::filesystem;

class SyntheticBundle : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = (fs::temp_directory_path() / "ers_test_bundle").string();
        fs::remove_all(dir_);
        auto rep =
            train_obstacle_bundle(testing::synthetic_frames(40, 1), testing::tiny_training_params(), dir_);
        ASSERT_TRUE(rep.ok()) << rep.error().what();
        report_ = new ObstacleTrainingReport(std::move(*rep));
    }
    static void TearDownTestSuite() {
        fs::remove_all(dir_);
        delete report_;
    }
    static std::string dir_;
    static ObstacleTrainingReport* report_;
};
std::string SyntheticBundle::dir_;
ObstacleTrainingReport* SyntheticBundle::report_ = nullptr;

TEST_F(SyntheticBundle, WritesEveryFileAndAManifest) {
    for (const char* f : {bundle_file::kCascade, bundle_file::kPca, bundle_file::kSvmWall,
                          bundle_file::kSvmStairs, bundle_file::kManifest})
        EXPECT_TRUE(fs::exists(bundle_path(dir_, f))) << f;
    auto rec = ObstacleRecognizer::load(dir_, testing::tiny_training_params().detection);
    ASSERT_TRUE(rec.ok()) << rec.error().what();
    EXPECT_EQ(rec->window(), 20);
    EXPECT_EQ(rec->components(), 10);
    EXPECT_EQ(rec->manifest().at("window").as_number(), 20);
    EXPECT_TRUE(rec->manifest().at("validation").is_object());
}

TEST_F(SyntheticBundle, LoadsTheDetectionSettingsItWasTrainedWith) {
    const RecognizerParams trained = testing::tiny_training_params().detection;
    auto rec = ObstacleRecognizer::load(dir_);  // no params: the manifest's "detection"
    ASSERT_TRUE(rec.ok()) << rec.error().what();
    EXPECT_EQ(rec->params().min_size_px, trained.min_size_px);
    EXPECT_EQ(rec->params().min_neighbors, trained.min_neighbors);
    EXPECT_DOUBLE_EQ(rec->params().scale_factor, trained.scale_factor);
    RecognizerParams other;
    other.min_neighbors = 7;
    auto given = ObstacleRecognizer::load(dir_, other);  // explicit params win
    ASSERT_TRUE(given.ok());
    EXPECT_EQ(given->params().min_neighbors, 7);
    const RecognizerParams back = RecognizerParams::from_json(other.to_json());
    EXPECT_EQ(back.min_neighbors, 7);
    EXPECT_EQ(back.min_size_px, other.min_size_px);
    EXPECT_EQ(RecognizerParams::from_json(Json()).min_size_px, RecognizerParams{}.min_size_px);
}

TEST_F(SyntheticBundle, RecognisesHeldOutFrames) {
    auto rec = ObstacleRecognizer::load(dir_, testing::tiny_training_params().detection);
    ASSERT_TRUE(rec.ok());
    const ClassAccuracy a = measure_accuracy(*rec, testing::synthetic_frames(20, 77));
    EXPECT_GE(a.accuracy(ObstacleClass::Wall), 0.8);
    EXPECT_GE(a.accuracy(ObstacleClass::Stairs), 0.8);
    EXPECT_GE(a.accuracy(ObstacleClass::Slope), 0.8);
    EXPECT_GE(a.accuracy(ObstacleClass::None), 0.4);  // a 5-stage test cascade still fires on some noise
    // The JSON form of one recognition.
    std::mt19937_64 rng(3);
    const LabelledFrame f = testing::synthetic_frame(ObstacleClass::Stairs, rng);
    const Recognition r = rec->recognize(f.image);
    const Json j = to_json(r);
    EXPECT_EQ(j.at("detected").as_bool(), r.detected);
    EXPECT_EQ(j.at("class").as_string(), to_string(r.cls));
    EXPECT_EQ(j.at("climbable").as_bool(), is_climbable(r.cls));
    if (r.detected) {
        EXPECT_EQ(j.at("roi").size(), 4u);
    }
    EXPECT_GE(r.ms, 0.0);
    // An empty frame is an even surface, not a crash.
    EXPECT_EQ(rec->recognize(cv::Mat()).cls, ObstacleClass::None);
}

TEST_F(SyntheticBundle, ATallerFrameIsSearchedAtTheReferenceHeight) {
    // Guards the 640x480 cost: a frame twice the reference height is searched downscaled, so it gives the
    // small frame's boxes scaled by two (INTER_AREA of a pixel-doubled frame is the frame itself).
    RecognizerParams p = testing::tiny_training_params().detection;
    p.reference_height = 90;
    auto rec = ObstacleRecognizer::load(dir_, p);
    ASSERT_TRUE(rec.ok());
    std::mt19937_64 rng(21);
    int compared = 0;
    for (int i = 0; i < 6; ++i) {
        const LabelledFrame f = testing::synthetic_frame(ObstacleClass::Stairs, rng);
        cv::Mat big;
        cv::resize(f.image, big, {240, 180}, 0, 0, cv::INTER_NEAREST);
        const auto small_boxes = rec->detect(f.image);
        const auto big_boxes = rec->detect(big);
        ASSERT_EQ(small_boxes.size(), big_boxes.size());
        for (std::size_t k = 0; k < small_boxes.size(); ++k) {
            const cv::Rect a = small_boxes[k].box, b = big_boxes[k].box;
            EXPECT_NEAR(b.x, 2 * a.x, 1);
            EXPECT_NEAR(b.y, 2 * a.y, 1);
            EXPECT_NEAR(b.width, 2 * a.width, 1);
            EXPECT_NEAR(b.height, 2 * a.height, 1);
            ++compared;
        }
    }
    EXPECT_GT(compared, 0);
}

TEST_F(SyntheticBundle, TheRowGateDropsBoxesCentredAboveIt) {
    RecognizerParams p = testing::tiny_training_params().detection;
    auto rec = ObstacleRecognizer::load(dir_, p);
    ASSERT_TRUE(rec.ok());
    std::mt19937_64 rng(8);
    int checked = 0;
    for (int i = 0; i < 10; ++i) {
        const LabelledFrame f = testing::synthetic_frame(ObstacleClass::Wall, rng);
        const auto all = rec->detect(f.image);
        if (all.empty()) continue;
        const int gate = all.front().box.y + all.front().box.height / 2 + 1;
        p.min_centre_row_px = gate;
        rec->set_params(p);
        for (const auto& d : rec->detect(f.image)) EXPECT_GE(d.box.y + 0.5 * d.box.height, gate);
        p.min_centre_row_px = 0;
        rec->set_params(p);
        ++checked;
    }
    EXPECT_GT(checked, 0);
    EXPECT_EQ(RecognizerParams::from_json(p.to_json()).min_centre_row_px, 0);
    p.min_centre_row_px = 57;
    EXPECT_EQ(RecognizerParams::from_json(p.to_json()).min_centre_row_px, 57);
}

TEST(FloorRow, IsWhereTheFloorThatFarAheadProjects) {
    const CameraIntrinsics K = CameraIntrinsics::from_hfov(320, 240, 56.0);
    CameraPose level;
    level.position = Eigen::Vector3d(5.0, -2.0, 0.45);  // x, y and yaw do not matter
    level.yaw = 1.0;
    EXPECT_NEAR(floor_row_px(K, level, 3.5), K.cy + K.fy * 0.45 / 3.5, 1e-6);
    // 12 degrees down (the mounting): the 3.5 m floor row lies 7.3 degrees below the horizon.
    CameraPose down = level;
    down.pitch = 12.0 * M_PI / 180.0;
    const double v = floor_row_px(K, down, 3.5);
    EXPECT_NEAR(v, K.cy - K.fy * std::tan(down.pitch - std::atan2(0.45, 3.5)), 0.05);
    EXPECT_GT(floor_row_px(K, down, 3.0), v);  // nearer floor shows lower in the frame
    // Rolled either way, the floor line tilts and its higher end counts.
    CameraPose rolled = down;
    rolled.roll = 0.08;
    const double vr = floor_row_px(K, rolled, 3.5);
    rolled.roll = -0.08;
    EXPECT_NEAR(floor_row_px(K, rolled, 3.5), vr, 1e-6);
    EXPECT_LT(vr, v - 5);
    EXPECT_TRUE(std::isnan(floor_row_px(K, down, 0.0)));
    // The gate for a frame twice the size is twice the row; no gate at distance 0.
    RecognizerParams p;
    EXPECT_NEAR(base_row_gate(p, {640, 480}, {K, down}), 2 * v, 1e-6);
    p.gate_distance_m = 0;
    EXPECT_LT(base_row_gate(p, {320, 240}, {K, down}), 0);
    EXPECT_DOUBLE_EQ(RecognizerParams::from_json(p.to_json()).gate_distance_m, 0.0);
    p.gate_distance_m = 4.25;
    EXPECT_DOUBLE_EQ(RecognizerParams::from_json(p.to_json()).gate_distance_m, 4.25);
    EXPECT_DOUBLE_EQ(RecognizerParams::from_json(Json::object()).gate_distance_m, 3.5);
    p.gate_box_fraction = 0.75;
    EXPECT_DOUBLE_EQ(RecognizerParams::from_json(p.to_json()).gate_box_fraction, 0.75);
    EXPECT_DOUBLE_EQ(RecognizerParams::from_json(Json::object()).gate_box_fraction, 1.0);
}

TEST_F(SyntheticBundle, TheBaseRowGateDropsBoxesWhoseBottomIsAboveTheFloorRow) {
    RecognizerParams params = testing::tiny_training_params().detection;
    params.gate_box_fraction = 0.8;
    auto rec = ObstacleRecognizer::load(dir_, params);
    ASSERT_TRUE(rec.ok());
    std::mt19937_64 rng(8);
    int dropped = 0, kept = 0;
    for (int i = 0; i < 10; ++i) {
        const LabelledFrame f = testing::synthetic_frame(ObstacleClass::Wall, rng);
        const auto all = rec->detect(f.image);
        const CameraIntrinsics K = CameraIntrinsics::from_hfov(f.image.cols, f.image.rows);
        for (double pitch : {-0.3, 0.0, 0.3}) {
            CameraView view{K, {}};
            view.pose.position = Eigen::Vector3d(0, 0, 0.45);
            view.pose.pitch = pitch;
            const double gate = base_row_gate(rec->params(), f.image.size(), view);
            ASSERT_GT(gate, 0);
            const auto gated = rec->detect(f.image, view);
            std::size_t expected = 0;
            for (const auto& d : all) expected += d.box.y + 0.8 * d.box.height >= gate;
            EXPECT_EQ(gated.size(), expected);
            for (const auto& d : gated) EXPECT_GE(d.box.y + 0.8 * d.box.height, gate);
            dropped += static_cast<int>(all.size() - gated.size());
            kept += static_cast<int>(gated.size());
            const Recognition r = rec->recognize(f.image, view);
            EXPECT_EQ(r.detected, !gated.empty());
            EXPECT_EQ(r.gate_row, gate);
        }
    }
    EXPECT_GT(dropped, 0);
    EXPECT_GT(kept, 0);
}

// The horizon band searches every pyramid level alone on a crop of rows: a band that admits every window
// must give exactly OpenCV's single-call detections (same levels, grid and grouping), and a narrow one
// only windows inside it (to within the level's grid step).
TEST_F(SyntheticBundle, AHorizonBandSearchesEachLevelOnItsRowsOnly) {
    RecognizerParams params = testing::tiny_training_params().detection;
    auto rec = ObstacleRecognizer::load(dir_, params);
    ASSERT_TRUE(rec.ok());
    std::mt19937_64 rng(8);
    int same = 0, banded = 0;
    for (int i = 0; i < 8; ++i) {
        const LabelledFrame f =
            testing::synthetic_frame(i % 2 ? ObstacleClass::Wall : ObstacleClass::Stairs, rng);
        const CameraIntrinsics K = CameraIntrinsics::from_hfov(f.image.cols, f.image.rows);
        CameraView view{K, {}};
        view.pose.position = Eigen::Vector3d(0, 0, 0.45);
        rec->set_params(params);
        const auto plain = rec->detect(f.image, view);
        RecognizerParams wide = params;
        wide.band_min_u = -100;
        wide.band_max_u = 100;
        rec->set_params(wide);
        const auto all = rec->detect(f.image, view);
        ASSERT_EQ(all.size(), plain.size());
        for (std::size_t k = 0; k < all.size(); ++k) {
            EXPECT_EQ(all[k].box, plain[k].box);
            EXPECT_EQ(all[k].neighbours, plain[k].neighbours);
        }
        same += !all.empty();
        RecognizerParams narrow = params;
        narrow.min_neighbors = 0;  // raw windows: each must lie in the band
        narrow.band_min_u = 0.6;
        narrow.band_max_u = 1.0;
        rec->set_params(narrow);
        const double horizon = floor_row_px(K, view.pose, 1e4);
        for (const auto& d : rec->detect(f.image, view)) {
            // The crop starts on the level's grid (a step of at most 2 level pixels) and ends 2 rows late.
            const double s = d.box.height, u = (d.box.y + s - horizon) / s;
            const double grid = 2.0 * s / rec->window();
            EXPECT_GE(u, 0.6 - (grid + 1.0) / s);
            EXPECT_LE(u, 1.0 + 4.0 / s);
            ++banded;
        }
    }
    EXPECT_GT(same, 0);
    EXPECT_GT(banded, 0);
    RecognizerParams j = params;
    j.band_min_u = 0.4;
    j.band_max_u = 1.4;
    j.level_step = 2;
    j.level_step_min_px = 70;
    j.level_phases = 2;
    const RecognizerParams back = RecognizerParams::from_json(j.to_json());
    EXPECT_EQ(back.band_min_u, 0.4);
    EXPECT_EQ(back.band_max_u, 1.4);
    EXPECT_EQ(back.level_step, 2);
    EXPECT_EQ(back.level_step_min_px, 70);
    EXPECT_EQ(back.level_phases, 2);
}

// Session 20: `--stage2-from DIR --stage1-member` trains stage 1 again on its own rows and leaves stage 2
// as without the flag; its svm-wall.yml, put into DIR as svm-wall-1.yml, makes stage 1 decide on the mean of
// the two margins (a bundle without svm-wall-N.yml decides as before).
TEST_F(SyntheticBundle, AStageOneMemberFromAnotherSeedJoinsStageOne) {
    const fs::path tmp = fs::temp_directory_path();
    const std::string with = (tmp / "ers_test_bundle_w1").string(),
                      without = (tmp / "ers_test_bundle_n1").string(),
                      ens = (tmp / "ers_test_bundle_ens").string();
    for (const auto& d : {with, without, ens}) fs::remove_all(d);
    ObstacleTrainingParams tp = testing::tiny_training_params();
    tp.reuse_cascade = bundle_path(dir_, bundle_file::kCascade);
    tp.stage2_from = dir_;
    tp.seed = 2;
    const auto frames = testing::synthetic_frames(40, 2);
    auto r0 = train_obstacle_bundle(frames, tp, without);
    ASSERT_TRUE(r0.ok()) << r0.error().what();
    tp.stage1_member = true;
    auto r1 = train_obstacle_bundle(frames, tp, with);
    ASSERT_TRUE(r1.ok()) << r1.error().what();
    auto bytes = [](const std::string& path) {
        std::ifstream in(path, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    EXPECT_EQ(bytes(bundle_path(with, bundle_file::kSvmStairs)),
              bytes(bundle_path(without, bundle_file::kSvmStairs)));
    EXPECT_EQ(bytes(bundle_path(without, bundle_file::kSvmWall)),
              bytes(bundle_path(dir_, bundle_file::kSvmWall)));
    EXPECT_NE(bytes(bundle_path(with, bundle_file::kSvmWall)),
              bytes(bundle_path(dir_, bundle_file::kSvmWall)));

    fs::copy(dir_, ens);
    fs::copy_file(bundle_path(with, bundle_file::kSvmWall), bundle_path(ens, "svm-wall-1.yml"));
    auto one = ModelBundle::load(dir_), member = ModelBundle::load(with), two = ModelBundle::load(ens);
    ASSERT_TRUE(one.ok() && member.ok() && two.ok());
    EXPECT_EQ(one->svm.wall_members(), 1);
    EXPECT_EQ(two->svm.wall_members(), 2);
    cv::Mat x(60, one->pca.components(), CV_32F);
    cv::randn(x, 0.0, 1.0);
    for (int i = 0; i < x.rows; ++i) {
        const auto a = one->svm.predict(x.row(i)), b = member->svm.predict(x.row(i)),
                   d = two->svm.predict(x.row(i));
        EXPECT_NEAR(d.wall_margin, (a.wall_margin + b.wall_margin) / 2, 1e-5);
        EXPECT_EQ(d.cls == ObstacleClass::Wall, d.wall_margin > 0);
    }
    std::ofstream(bundle_path(ens, "svm-wall-2.yml")) << "%YAML:1.0\nopencv_ml_svm:\n  format: 3\n";
    auto bad = ModelBundle::load(ens);  // a malformed member is an error naming it
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().where, bundle_path(ens, "svm-wall-2.yml"));
    for (const auto& d : {with, without, ens}) fs::remove_all(d);
}

// The search around a known ROI (temporal search, track_every) makes each pyramid level as OpenCV does and
// searches crops of it on OpenCV's grid: a region holding the whole frame must give exactly
// detectMultiScale's raw windows and grouped detections, and a smaller one only raw windows inside it, of
// sides in its range.
TEST_F(SyntheticBundle, TheSearchAroundARegionDecidesEveryWindowAsTheWholeFrameSearch) {
    auto bundle = ModelBundle::load(dir_);
    ASSERT_TRUE(bundle.ok()) << bundle.error().what();
    const RecognizerParams params = testing::tiny_training_params().detection;
    RecognizerParams raw_params = params;
    raw_params.min_neighbors = 0;  // raw windows, one per entry
    const SearchRegion everything{cv::Rect(-1000, -1000, 4000, 4000), 0.0, 0.0};
    std::mt19937_64 rng(9);
    int found = 0, inside = 0;
    for (int i = 0; i < 8; ++i) {
        const LabelledFrame f =
            testing::synthetic_frame(i % 2 ? ObstacleClass::Wall : ObstacleClass::Stairs, rng);
        cv::Mat grey = f.image;
        if (grey.channels() == 3) cv::cvtColor(f.image, grey, cv::COLOR_BGR2GRAY);
        // As sets: OpenCV's threads hand in the raw windows in any order.
        auto sorted = [](std::vector<Detection> v) {
            std::sort(v.begin(), v.end(), [](const Detection& a, const Detection& b) {
                return std::make_tuple(a.box.x, a.box.y, a.box.width, a.box.height, a.neighbours) <
                       std::make_tuple(b.box.x, b.box.y, b.box.width, b.box.height, b.neighbours);
            });
            return v;
        };
        for (const RecognizerParams& p : {params, raw_params}) {
            const auto whole = sorted(detect_obstacles(bundle->cascade, grey, p));
            const auto around = sorted(detect_obstacles(bundle->cascade, grey, p, everything));
            ASSERT_EQ(around.size(), whole.size());
            for (std::size_t k = 0; k < whole.size(); ++k) {
                EXPECT_EQ(around[k].box, whole[k].box);
                EXPECT_EQ(around[k].neighbours, whole[k].neighbours);
            }
            found += !whole.empty();
        }
        const SearchRegion part{cv::Rect(grey.cols / 4, grey.rows / 5, grey.cols / 2, grey.rows * 3 / 4),
                                30.0, 80.0};
        for (const Detection& d : detect_obstacles(bundle->cascade, grey, raw_params, part)) {
            // Inside to within the rounding of level pixels to frame pixels (cvRound(x * scale)).
            const cv::Rect grown(part.region.x - 1, part.region.y - 1, part.region.width + 2,
                                 part.region.height + 2);
            EXPECT_EQ(d.box & grown, d.box);
            EXPECT_GE(d.box.width, part.min_side);
            EXPECT_LE(d.box.width, part.max_side);
            ++inside;
        }
    }
    EXPECT_GT(found, 0);
    EXPECT_GT(inside, 0);
}

// level_step 2 with level_phases 2 searches the checkerboard half of every step-1 level's windows, and
// level_thin_fine keeps the checkerboard half of the finer levels' (step-2) raw windows too: fewer raw
// windows, and those of the finer levels are the whole-frame search's.
TEST_F(SyntheticBundle, TheCheckerboardSearchKeepsHalfOfEveryLevelsWindows) {
    auto bundle = ModelBundle::load(dir_);
    ASSERT_TRUE(bundle.ok()) << bundle.error().what();
    RecognizerParams whole_p = testing::tiny_training_params().detection;
    whole_p.min_neighbors = 0;  // raw windows
    RecognizerParams board = whole_p;
    board.level_step = 2;
    board.level_phases = 2;
    board.level_thin_fine = true;
    std::mt19937_64 rng(11);
    std::size_t all = 0, kept = 0, quarter = 0;
    for (int i = 0; i < 8; ++i) {
        const LabelledFrame f =
            testing::synthetic_frame(i % 2 ? ObstacleClass::Wall : ObstacleClass::Stairs, rng);
        cv::Mat grey = f.image;
        if (grey.channels() == 3) cv::cvtColor(f.image, grey, cv::COLOR_BGR2GRAY);
        const auto whole = detect_obstacles(bundle->cascade, grey, whole_p);
        const auto half = detect_obstacles(bundle->cascade, grey, board);
        for (const Detection& d : half) {
            // A finer level (scale < 2, OpenCV's step-2 grid) loses windows only; a step-1 level searched
            // on every second pixel has its own skip-after-a-first-stage-rejection chain, so a few of its
            // windows are ones the whole-frame scan skipped.
            if (d.box.width >= 2 * bundle->window.width) continue;
            const bool found =
                std::any_of(whole.begin(), whole.end(), [&](const Detection& w) { return w.box == d.box; });
            EXPECT_TRUE(found) << d.box;
        }
        all += whole.size();
        kept += half.size();
        RecognizerParams q = board;  // the quarter grid: level_phases 1
        q.level_phases = 1;
        quarter += detect_obstacles(bundle->cascade, grey, q).size();
    }
    EXPECT_GT(all, 0u);
    EXPECT_LT(kept, all);
    EXPECT_GT(kept, 0u);
    EXPECT_LT(quarter, kept);
    const RecognizerParams back = RecognizerParams::from_json(board.to_json());
    EXPECT_TRUE(back.level_thin_fine);
    EXPECT_FALSE(RecognizerParams::from_json(Json::object()).level_thin_fine);
}

// The stream calls: with track_every 0 every frame is recognize()'s; with track_every 3 a frame after one
// with an ROI is searched around it (at most two in a row), and reset() starts a stream afresh.
TEST_F(SyntheticBundle, TheStreamCallSearchesAroundTheLastRoiBetweenWholeFrameSearches) {
    RecognizerParams params = testing::tiny_training_params().detection;
    auto rec = ObstacleRecognizer::load(dir_, params);
    ASSERT_TRUE(rec.ok());
    std::mt19937_64 rng(10);
    std::vector<cv::Mat> frames;
    for (int i = 0; i < 6; ++i) frames.push_back(testing::synthetic_frame(ObstacleClass::Wall, rng).image);
    RecognizerStream stream;
    for (const cv::Mat& f : frames) {
        const Recognition a = rec->recognize(f), b = rec->recognize(f, stream);
        EXPECT_EQ(b.detected, a.detected);
        EXPECT_EQ(b.roi, a.roi);
        EXPECT_EQ(b.cls, a.cls);
        EXPECT_FALSE(b.searched_around);
    }
    params.track_every = 3;
    rec->set_params(params);
    stream.reset();
    EXPECT_FALSE(stream.has_roi);
    int around = 0, run = 0;
    bool last_detected = false;
    for (int i = 0; i < 12; ++i) {
        const cv::Mat& f = frames[static_cast<std::size_t>(i / 2)];  // each frame twice: it stays in view
        const Recognition r = rec->recognize(f, stream);
        if (r.searched_around) {
            EXPECT_TRUE(last_detected);
            EXPECT_TRUE(r.detected);  // a search around that finds nothing falls back to the whole frame
            ++around;
            EXPECT_LE(++run, 2);
        } else {
            run = 0;
        }
        EXPECT_EQ(stream.has_roi, r.detected);
        last_detected = r.detected;
    }
    EXPECT_GT(around, 0);
    RecognizerParams j = params;
    j.track_margin = 0.4;
    j.track_scale = 1.8;
    const RecognizerParams back = RecognizerParams::from_json(j.to_json());
    EXPECT_EQ(back.track_every, 3);
    EXPECT_EQ(back.track_margin, 0.4);
    EXPECT_EQ(back.track_scale, 1.8);
    EXPECT_EQ(RecognizerParams::from_json(Json::object()).track_every, 0);
}

// Session 16, evidence_frames: without the key every stream frame is recognize()'s, class included; with
// it a frame the classifier alone calls stairs, on the box of the walls seen in the frames before it, is
// decided a wall (its own class kept in frame_cls), while a fresh stream decides it alone.
TEST_F(SyntheticBundle, TheStreamEvidenceDecidesAStrayFrameByTheFramesBeforeIt) {
    RecognizerParams params = testing::tiny_training_params().detection;
    EXPECT_EQ(params.evidence_frames, 0);
    EXPECT_EQ(RecognizerParams::from_json(Json::object()).evidence_frames, 0);
    EXPECT_TRUE(params.to_json().at("evidence_frames").is_null());  // absent: bundles stay as they were
    auto rec = ObstacleRecognizer::load(dir_, params);
    ASSERT_TRUE(rec.ok());
    // A wall frame and the same frame with stairs' bars painted over the wall's patch, on which the
    // classifier alone says stairs on an overlapping box.
    cv::Mat wall, stairs;
    Recognition w, s;
    std::mt19937_64 rng(16);
    for (int tries = 0; tries < 40; ++tries) {
        const LabelledFrame f = testing::synthetic_frame(ObstacleClass::Wall, rng);
        wall = f.image;
        stairs = f.image.clone();
        std::uniform_int_distribution<int> n(-8, 8);
        cv::Mat patch = stairs(f.roi);
        for (int y = 0; y < patch.rows; ++y)
            for (int x = 0; x < patch.cols; ++x)
                patch.at<uchar>(y, x) = cv::saturate_cast<uchar>(((y / 5) % 2 ? 30 : 230) + n(rng));
        w = rec->recognize(wall);
        s = rec->recognize(stairs);
        if (w.detected && w.cls == ObstacleClass::Wall && s.detected && s.cls == ObstacleClass::Stairs &&
            box_iou(w.roi, s.roi) >= ObstacleEvidence::kMinIou)
            break;
    }
    ASSERT_EQ(w.cls, ObstacleClass::Wall);
    ASSERT_EQ(s.cls, ObstacleClass::Stairs);
    const std::vector<cv::Mat> frames{wall, wall, wall, stairs};
    RecognizerStream off;
    for (const cv::Mat& f : frames) {
        const Recognition a = rec->recognize(f), b = rec->recognize(f, off);
        EXPECT_EQ(b.detected, a.detected);
        EXPECT_EQ(b.roi, a.roi);
        EXPECT_EQ(b.cls, a.cls);
        EXPECT_EQ(b.frame_cls, a.cls);
        EXPECT_EQ(b.score, a.score);
        EXPECT_EQ(b.evidence, 0);
    }
    params.evidence_frames = 5;
    EXPECT_EQ(RecognizerParams::from_json(params.to_json()).evidence_frames, 5);
    rec->set_params(params);
    RecognizerStream on;
    Recognition last;
    for (const cv::Mat& f : frames) last = rec->recognize(f, on);
    EXPECT_EQ(last.cls, ObstacleClass::Wall);  // the run's class
    EXPECT_FALSE(last.climbable);
    EXPECT_EQ(last.frame_cls, ObstacleClass::Stairs);
    EXPECT_EQ(last.evidence, 4);
    EXPECT_EQ(last.roi, s.roi);
    EXPECT_EQ(last.score, s.score);
    on.reset();
    EXPECT_EQ(rec->recognize(stairs, on).cls, ObstacleClass::Stairs);  // a new stream starts afresh
    // evidence_start_margin: a run's first box the verifier is not that sure of is held back one frame.
    EXPECT_FALSE(last.held);
    params.evidence_start_margin = 1e9;
    EXPECT_EQ(RecognizerParams::from_json(params.to_json()).evidence_start_margin, 1e9);
    rec->set_params(params);
    RecognizerStream held;
    const Recognition first = rec->recognize(wall, held), second = rec->recognize(wall, held);
    EXPECT_TRUE(first.held);
    EXPECT_FALSE(first.detected);
    EXPECT_EQ(first.cls, ObstacleClass::None);
    EXPECT_EQ(first.frame_cls, ObstacleClass::Wall);
    EXPECT_FALSE(second.held);
    EXPECT_EQ(second.cls, ObstacleClass::Wall);
    EXPECT_EQ(second.roi, w.roi);
}

TEST(CentreRowGate, IsTheLowQuantileOfTheContextSquaresCentresLessTheMargin) {
    const cv::Size frame(320, 240);
    // Context squares (1.1 x the longer side) centred on rows 170, 150 and 130.
    const std::vector<cv::Rect> rois{{100, 150, 40, 40}, {100, 130, 40, 40}, {100, 110, 40, 40}};
    const std::vector<cv::Size> sizes(3, frame);
    EXPECT_EQ(centre_row_gate(rois, sizes, 240, 0.0, 0.05), 130 - 12);
    EXPECT_EQ(centre_row_gate(rois, sizes, 240, 1.0, 0.0), 170);
    EXPECT_EQ(centre_row_gate(rois, sizes, 120, 0.0, 0.0), 65);  // reference height half the frame's
    EXPECT_EQ(centre_row_gate({}, {}, 240), 0);
}

TEST_F(SyntheticBundle, MissingOrMalformedFilesAreNamed) {
    for (const char* f : {bundle_file::kCascade, bundle_file::kPca, bundle_file::kSvmWall,
                          bundle_file::kSvmStairs, bundle_file::kManifest}) {
        const std::string copy = dir_ + "-broken";
        fs::remove_all(copy);
        fs::copy(dir_, copy);
        const std::string victim = bundle_path(copy, f);
        fs::remove(victim);
        auto missing = ObstacleRecognizer::load(copy);
        ASSERT_FALSE(missing.ok()) << f;
        EXPECT_EQ(missing.error().where, victim);
        std::ofstream(victim) << "<?xml version=\"1.0\"?>\n<opencv_storage><garbage>1 2";
        auto bad = ObstacleRecognizer::load(copy);
        ASSERT_FALSE(bad.ok()) << f;
        EXPECT_EQ(bad.error().where, victim);
        fs::remove_all(copy);
    }
    auto nowhere = ObstacleRecognizer::load(dir_ + "-does-not-exist");
    ASSERT_FALSE(nowhere.ok());
    EXPECT_EQ(nowhere.error().where, dir_ + "-does-not-exist");
}

}  // namespace
}  // namespace ers::recognition
