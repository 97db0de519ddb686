// The shipped bundle's variants the decision-rule tests make (a copy of resources/models/obstacles in a temp
// directory, some files the test's own, manifest keys written) and the simulated frames they decide. Since
// session 23 the shipped bundle carries both rules (since session 25 the straight-sides rule, since session
// 26 the stepped-ends rule); the copy starts from it without them (no svm-stairs-view.yml, no view_* /
// outline_* / straight_* / stepped_* keys: the four-member ensemble as it decided in session 22), so a test
// adds exactly the rule it is about.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <opencv2/imgproc.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "common/json.hpp"
#include "common/resources.hpp"
#include "pipeline/frame_source.hpp"
#include "recognition/model_bundle.hpp"
#include "recognition/obstacle_recognizer.hpp"

namespace ers::recognition::testing {

/// The manifest "detection" keys of the decision rules after stage 2's mean: the view rule, the side-outline
/// rule (and the region both read), since session 25 the straight-sides rule and since session 26 the
/// stepped-ends rule.
inline bool is_decision_rule_key(const std::string& key) {
    return key.rfind("view_", 0) == 0 || key.rfind("outline_", 0) == 0 || key.rfind("straight_", 0) == 0 ||
           key.rfind("stepped_", 0) == 0;
}

/// Removes the manifest's "detection" keys `drop` names.
inline void drop_detection_keys(Json& manifest, const std::function<bool(const std::string&)>& drop) {
    Json detection = Json::object();
    for (const auto& [key, value] : manifest.at("detection").members())
        if (!drop(key)) detection[key] = value;
    manifest["detection"] = detection;
}

/// A fresh temp directory `name` linking the shipped files `link` accepts (manifest.json never: the copy
/// writes its own), with the shipped manifest after `edit`. Empty: the shipped manifest did not parse.
inline std::filesystem::path shipped_variant(const std::string& name,
                                             const std::function<bool(const std::string&)>& link,
                                             const std::function<void(Json&)>& edit) {
    namespace fs = std::filesystem;
    const fs::path src = resource_path("models/obstacles");
    const fs::path dir = fs::temp_directory_path() / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (const auto& e : fs::directory_iterator(src)) {
        const std::string file = e.path().filename().string();
        if (file != "manifest.json" && link(file))
            fs::create_symlink(fs::absolute(e.path()), dir / e.path().filename());
    }
    std::ifstream in(src / "manifest.json");
    std::stringstream text;
    text << in.rdbuf();
    auto manifest = Json::parse(text.str());
    if (!manifest) return {};
    edit(*manifest);
    std::ofstream(dir / "manifest.json") << manifest->dump();
    return dir;
}

/// A fresh temp directory `name` linking every shipped file but manifest.json, svm-stairs-view.yml and the
/// `own` ones (the test writes those), with the shipped manifest less its decision-rule keys after `edit`.
/// Empty: the shipped manifest did not parse.
inline std::filesystem::path shipped_bundle_copy(const std::string& name, const std::set<std::string>& own,
                                                 const std::function<void(Json&)>& edit) {
    return shipped_variant(
        name,
        [&](const std::string& file) { return file != bundle_file::kSvmStairsView && !own.count(file); },
        [&](Json& manifest) {
            drop_detection_keys(manifest, is_decision_rule_key);
            edit(manifest);
        });
}

/// The whole shipped bundle (every file, every other rule) less the manifest "detection" keys `drop` names:
/// the bundle as it decided before a shipped rule, for the tests that compare a rule against its absence.
inline std::filesystem::path shipped_without(const std::string& name,
                                             const std::function<bool(const std::string&)>& drop) {
    return shipped_variant(
        name, [](const std::string&) { return true; },
        [&](Json& manifest) { drop_detection_keys(manifest, drop); });
}

/// The shipped bundle without its decision rules, as above with nothing of the test's own.
inline std::filesystem::path rule_free_bundle_copy(const std::string& name) {
    return shipped_bundle_copy(name, {}, [](Json&) {});
}

/// Grey frames of `sim:SCENARIO,seed=SEED`, every `every`-th of its first 60.
inline std::vector<cv::Mat> sim_grey_frames(const std::string& scenario, long long seed = 3, int every = 6) {
    std::vector<cv::Mat> out;
    auto spec = pipeline::parse_sim_spec("sim:" + scenario + ",seed=" + std::to_string(seed));
    if (!spec) return out;
    auto src = pipeline::SimFrameSource::create(*spec);
    if (!src) return out;
    cv::Mat f, grey;
    for (int i = 0; i < 60 && (*src)->read(f); ++i) {
        if (i % every != 0) continue;
        cv::cvtColor(f, grey, f.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
        out.push_back(grey.clone());
    }
    return out;
}

/// The decision-rule tests' frames (stairs-, slope-, wall-ahead) decided by `base` and by `ruled`, a bundle
/// with a rule on: the ensemble's own call (box, margins) is the same, a frame not voted stairs / slope keeps
/// its class and no rule flag, and `check` gets every frame voted stairs / slope (grey, base's, ruled's).
/// Returns how many frames `check` got.
inline int compare_rule_frames(
    const ObstacleRecognizer& base, const ObstacleRecognizer& ruled,
    const std::function<void(const cv::Mat&, const Recognition&, const Recognition&)>& check) {
    int climbable = 0;
    for (const std::string sc : {"stairs-ahead", "slope-ahead", "wall-ahead"})
        for (const cv::Mat& grey : sim_grey_frames(sc)) {
            const Recognition r0 = base.recognize(grey);
            const Recognition r1 = ruled.recognize(grey);
            EXPECT_FALSE(r0.view_overruled || r0.outline_overruled);
            EXPECT_EQ(r1.detected, r0.detected);
            EXPECT_EQ(r1.roi, r0.roi);
            if (r1.detected != r0.detected || r1.roi != r0.roi) continue;
            EXPECT_EQ(r1.wall_margin, r0.wall_margin);
            EXPECT_EQ(r1.stairs_margin, r0.stairs_margin);
            if (!r0.detected || !is_climbable(r0.cls)) {
                EXPECT_EQ(r1.cls, r0.cls);
                EXPECT_FALSE(r1.view_overruled || r1.outline_overruled);
                continue;
            }
            ++climbable;
            check(grey, r0, r1);
        }
    return climbable;
}

}  // namespace ers::recognition::testing
