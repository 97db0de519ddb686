// Scenarios: built-ins are seeded and valid; files are read and every bad field is named (sim/scenario.hpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sim/scenario.hpp"

using namespace ers::sim;

namespace {
std::string write_temp(const std::string& name, const std::string& text) {
    const auto dir = std::filesystem::temp_directory_path() / "ers_test_scenario";
    std::filesystem::create_directories(dir);
    const auto path = (dir / name).string();
    std::ofstream(path) << text;
    return path;
}
}  // namespace

TEST(Scenario, EveryBuiltinLoadsAndDependsOnTheSeed) {
    ASSERT_GE(builtin_scenarios().size(), 6u);
    for (const std::string& name : builtin_scenarios()) {
        auto a = load_scenario(name, 1);
        ASSERT_TRUE(a.ok()) << name;
        EXPECT_EQ(a->name, name);
        auto b = load_scenario(name, 2);
        ASSERT_TRUE(b.ok());
        EXPECT_NE(a->scene.floor.colour, b->scene.floor.colour) << name;
        auto again = load_scenario(name, 1);
        EXPECT_EQ(a->scene.floor.colour, again->scene.floor.colour) << name;
    }
    EXPECT_EQ(load_scenario("stairs-ahead", 3)->scene.stairs.size(), 1u);
    EXPECT_EQ(load_scenario("wall-ahead", 3)->scene.walls.size(), 1u);
    EXPECT_EQ(load_scenario("slope-ahead", 3)->scene.slopes.size(), 1u);
    EXPECT_FALSE(load_scenario("people-crossing", 3)->scene.movers.empty());
}

TEST(Scenario, UnknownNameIsAnError) {
    auto s = load_scenario("no-such-scenario", 1);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().what().find("no-such-scenario"), std::string::npos);
}

TEST(ScenarioFile, YamlWithoutHeaderAndJsonAreRead) {
    const std::string yml = write_temp("stairs.yml", R"(name: my-stairs
camera: fixed
scene:
  floor: {texture: tiles, colour: [0.8, 0.8, 0.8]}
  stairs:
    - {start: [1.5, 0], steps: 4, riser_m: 0.06, tread_m: 0.15, width_m: 1.0}
)");
    auto s = load_scenario(yml, 1);
    ASSERT_TRUE(s.ok()) << s.error().what();
    EXPECT_EQ(s->name, "my-stairs");
    EXPECT_EQ(s->camera, MountKind::Fixed);
    ASSERT_EQ(s->scene.stairs.size(), 1u);
    EXPECT_DOUBLE_EQ(s->scene.stairs[0].riser_m, 0.06);
    EXPECT_EQ(s->scene.floor.texture, TextureKind::Tiles);

    const std::string json = write_temp("wall.json", R"({"base": "wall-ahead", "walking": false,
      "scene": {"walls": [{"centre": [2.0, 0.0], "height_m": 1.5}]}})");
    auto w = load_scenario(json, 1);
    ASSERT_TRUE(w.ok()) << w.error().what();
    EXPECT_FALSE(w->walking);
    ASSERT_EQ(w->scene.walls.size(), 1u);
    EXPECT_DOUBLE_EQ(w->scene.walls[0].height_m, 1.5);
}

TEST(ScenarioFile, BadFieldIsNamedWithTheFile) {
    const std::string path = write_temp("bad.yml", R"(scene:
  stairs:
    - {start: [1.5, 0], steps: 4, riser_m: -0.02, tread_m: 0.15}
)");
    auto s = load_scenario(path, 1);
    ASSERT_FALSE(s.ok());
    const std::string what = s.error().what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("scene.stairs[0].riser_m: expected a number > 0"), std::string::npos) << what;
}

TEST(ScenarioFile, TyposMalformedAndMissingFilesAreErrors) {
    auto typo = load_scenario(write_temp("typo.json", R"({"scene": {"walls": [{"hieght_m": 1}]}})"), 1);
    ASSERT_FALSE(typo.ok());
    EXPECT_NE(typo.error().what().find("scene.walls[0].hieght_m: unknown field"), std::string::npos)
        << typo.error().what();
    auto kind = load_scenario(write_temp("kind.yml", "scene:\n  movers:\n    - {kind: dragon}\n"), 1);
    ASSERT_FALSE(kind.ok());
    EXPECT_NE(kind.error().what().find("scene.movers[0].kind"), std::string::npos);
    auto broken = load_scenario(write_temp("broken.json", R"({"scene": [1, 2)"), 1);
    ASSERT_FALSE(broken.ok());
    EXPECT_NE(broken.error().what().find("broken.json"), std::string::npos);
    // OpenCV's parser names its own function where the message belongs; the error gives the line instead.
    auto late =
        load_scenario(write_temp("late.json", "{\n  \"scene\": {\n    \"walls\": [1,,]\n  }\n}\n"), 1);
    ASSERT_FALSE(late.ok());
    EXPECT_NE(late.error().what().find("late.json: malformed file: line 3: "), std::string::npos)
        << late.error().what();
    EXPECT_EQ(late.error().what().find("parseValue"), std::string::npos) << late.error().what();
    auto missing = load_scenario("/nonexistent/dir/x.yml", 1);
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(missing.error().what().find("/nonexistent/dir/x.yml"), std::string::npos);
}

TEST(ScenarioFile, ShippedExamplesLoad) {
    const auto dir = std::filesystem::path(ERS_TEST_SOURCE_DIR) / "resources" / "scenarios";
    int n = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
        auto s = load_scenario(e.path().string(), 1);
        EXPECT_TRUE(s.ok()) << e.path() << ": " << (s.ok() ? "" : s.error().what());
        ++n;
    }
    EXPECT_GE(n, 2);
}
