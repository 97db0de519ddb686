// The shipped bundle's variants the decision-rule tests make (a copy of resources/models/obstacles in a temp
// directory, some files the test's own, manifest keys written) and the simulated frames they decide.
#pragma once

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

namespace ers::recognition::testing {

/// A fresh temp directory `name` linking every shipped file but manifest.json and the `own` ones (the test
/// writes those), with the shipped manifest after `edit`. Empty: the shipped manifest did not parse.
inline std::filesystem::path shipped_bundle_copy(const std::string& name, const std::set<std::string>& own,
                                                 const std::function<void(Json&)>& edit) {
    namespace fs = std::filesystem;
    const fs::path src = resource_path("models/obstacles");
    const fs::path dir = fs::temp_directory_path() / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (const auto& e : fs::directory_iterator(src)) {
        const std::string file = e.path().filename().string();
        if (file != "manifest.json" && !own.count(file))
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

/// Grey frames of `sim:SCENARIO,seed=3`, every 6th of its first 60.
inline std::vector<cv::Mat> sim_grey_frames(const std::string& scenario) {
    std::vector<cv::Mat> out;
    auto spec = pipeline::parse_sim_spec("sim:" + scenario + ",seed=3");
    if (!spec) return out;
    auto src = pipeline::SimFrameSource::create(*spec);
    if (!src) return out;
    cv::Mat f, grey;
    for (int i = 0; i < 60 && (*src)->read(f); ++i) {
        if (i % 6 != 0) continue;
        cv::cvtColor(f, grey, f.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
        out.push_back(grey.clone());
    }
    return out;
}

}  // namespace ers::recognition::testing
