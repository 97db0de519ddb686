#pragma once
// A scenario: a scene, a robot (gait, camera mount, sensors) and how it walks. Built-in named scenarios
// are randomised by a seed; scenario files (JSON or YAML, read with cv::FileStorage) describe any other.
//   auto s = load_scenario("stairs-ahead", 7);   // or load_scenario("my-corridor.yml", 7)
//   if (!s) { std::cerr << s.error().what() << "\n"; return 2; }

#include <cstdint>
#include <string>
#include <vector>

#include "common/camera.hpp"
#include "common/result.hpp"
#include "sim/gait.hpp"
#include "sim/renderer.hpp"
#include "sim/scene.hpp"
#include "sim/sensors.hpp"

namespace ers::sim {

enum class MountKind { Fixed, Walking };
using ers::CameraMount;

struct Scenario {
    std::string name;
    Scene scene;
    GaitParams gait;
    CameraMount mount;
    MountKind camera = MountKind::Walking;
    SensorParams sensors;
    SensorEffects effects = SensorEffects::all();
    double fps = 30.0;
    Eigen::Vector2d start_xy{0.0, 0.0};
    double start_yaw = 0.0;
    bool walking = true;           // does the robot walk from t = 0 (a fixed camera never moves)
    double turn_rate_rad_s = 0.0;  // constant turning while walking
    bool auto_climb = false;  // climb stairs and slopes walked into without being told (else: stop there)
    std::string description;  // one line for --help and docs
};

/// The built-in scenario names: open-floor, people-crossing, wall-ahead, stairs-ahead, slope-ahead,
/// mixed-walk.
std::vector<std::string> builtin_scenarios();

/// A built-in scenario by name with its parameters drawn from `seed`, or a scenario file by path.
/// Errors name the file and the field ("scene.stairs[0].riser_m: must be a number > 0").
Result<Scenario> load_scenario(const std::string& name_or_path, std::uint64_t seed);

/// One built-in scenario (an Error naming the unknown name otherwise).
Result<Scenario> builtin_scenario(const std::string& name, std::uint64_t seed);
/// A scenario file (.json, .yml, .yaml, .xml); `seed` randomises what the file leaves to a built-in `base`.
Result<Scenario> load_scenario_file(const std::string& path, std::uint64_t seed);

}  // namespace ers::sim
