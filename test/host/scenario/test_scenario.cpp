// Scenario files: defaults, every kind of validation error (with the file,
// the line or "--set", and the key), --set overrides, the controller config
// deep merge, and the disturbance time shapes against their closed forms.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "pushbench/host/scenario/scenario.hpp"

#include <pushbench/sdk/config.hpp>

using pb::host::parseScenario;
using pb::host::Scenario;
using pb::host::ScenarioError;

namespace {

const char* kMinimal = "robot: robot.urdf\n";

// The one-line error of a scenario text read as `file` in folder `dir`, "(accepted)" if none.
std::string errorIn(const std::string& text, const std::string& file, const std::string& dir,
                    const std::vector<std::string>& sets = {}) {
  try {
    parseScenario(text, file, dir, sets);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(accepted)";
}

std::string errorOf(const std::string& text, const std::vector<std::string>& sets = {}) {
  return errorIn(text, "scenarios/x.yaml", "/base", sets);
}

}  // namespace

TEST(Scenario, DefaultsAndRelativePaths) {
  const Scenario s = parseScenario(kMinimal, "scenarios/x.yaml", "/base/scenarios");
  EXPECT_EQ(s.name, "x");
  EXPECT_EQ(s.robot, "/base/scenarios/robot.urdf");
  EXPECT_EQ(s.configFor("default").path, "");
  EXPECT_DOUBLE_EQ(s.duration, 5.0);
  EXPECT_DOUBLE_EQ(s.physics.control_period, 1e-3);
  EXPECT_EQ(s.ticks(), 5000);
  EXPECT_FALSE(s.harness.enabled);
  EXPECT_TRUE(std::isinf(s.harness.release_time));
  EXPECT_TRUE(s.termination.end_on_fall);
  EXPECT_TRUE(s.termination.non_foot_contact);
  EXPECT_DOUBLE_EQ(s.metrics.t0, 0.0);
  EXPECT_DOUBLE_EQ(s.metrics.t1, 5.0);
  EXPECT_TRUE(s.disturbances.empty());
  const Scenario up = parseScenario("robot: ../robots/r.urdf\n", "x.yaml", "/base/scenarios");
  EXPECT_EQ(up.robot, "/base/robots/r.urdf");
}

TEST(Scenario, FullFileParses) {
  const Scenario s = parseScenario(R"(
robot: r.urdf
duration: 8
initial: {base_position: [0, 0, 0.9], base_orientation: [0, 0, 0, 1], q: {a: 0.5, b: -1}}
harness: {release_time: 2, stiffness: 1000}
physics: {control_period: 0.002, substeps: 2, stepper: quick, friction: 0.5, gravity: [0, 0, -9.8],
          terrain: [{name: step, center: [1, 0, 0.05], size: [0.5, 1, 0.1]}], seed: 7}
contacts: {frames: [lf, rf], allowed_ground_links: [shin]}
disturbances:
  - {link: Torso, point: [0, 0, 0.1], force: [0, -12, 0], shape: ramp, start: 1, duration: 2, ramp: 0.5}
termination: {min_base_height: 0.4, must_stay_in_contact: [{links: [lf], from: 1, to: 3}], end_on_fall: false}
metrics: {window: [1, 6], settling_band: 0.01, rms_window: [2, .inf]}
)",
                                   "x.yaml", "/b");
  EXPECT_DOUBLE_EQ(s.duration, 8);
  EXPECT_DOUBLE_EQ(s.base_position.z(), 0.9);
  EXPECT_DOUBLE_EQ(s.base_orientation.z(), 1.0);
  EXPECT_DOUBLE_EQ(s.initial_q.at("b"), -1);
  EXPECT_EQ(s.initial_q_line.at("a"), 4);
  EXPECT_TRUE(s.harness.enabled);  // a harness section means a harness
  EXPECT_DOUBLE_EQ(s.harness.release_time, 2);
  EXPECT_DOUBLE_EQ(s.harness.stiffness, 1000);
  EXPECT_EQ(s.physics.stepper, pb::world::Stepper::QuickStep);
  EXPECT_EQ(s.physics.substeps, 2);
  EXPECT_EQ(s.physics.seed, 7u);
  ASSERT_EQ(s.physics.terrain.size(), 1u);
  EXPECT_DOUBLE_EQ(s.physics.terrain[0].size.z(), 0.1);
  EXPECT_EQ(s.ticks(), 4000);
  EXPECT_EQ(s.contact_frames, (std::vector<std::string>{"lf", "rf"}));
  EXPECT_EQ(s.allowed_ground_links, (std::vector<std::string>{"shin"}));
  ASSERT_EQ(s.disturbances.size(), 1u);
  EXPECT_EQ(s.disturbances[0].shape, pb::host::DisturbanceShape::Ramp);
  EXPECT_DOUBLE_EQ(s.disturbances[0].force.y(), -12);
  EXPECT_DOUBLE_EQ(s.disturbances[0].point.z(), 0.1);
  EXPECT_FALSE(s.termination.end_on_fall);
  ASSERT_EQ(s.termination.must_stay_in_contact.size(), 1u);
  EXPECT_DOUBLE_EQ(s.termination.must_stay_in_contact[0].to, 3);
  EXPECT_DOUBLE_EQ(s.metrics.rms_t0, 2);
  EXPECT_DOUBLE_EQ(s.metrics.rms_t1, 8);  // .inf: until the end of the run
}

TEST(Scenario, UnknownKeysNameFileLineAndKey) {
  EXPECT_EQ(errorOf("robot: r.urdf\nphyscs: {}\n").rfind("scenarios/x.yaml:2: physcs: unknown key (allowed: ", 0), 0u);
  EXPECT_EQ(errorOf("robot: r.urdf\nphysics:\n  friction: 1\n  fricton: 2\n").rfind("scenarios/x.yaml:4: physics.fricton: unknown key", 0), 0u);
  EXPECT_EQ(errorOf("robot: r.urdf\ndisturbances:\n  - {link: T, duration: 1, forse: [0, 0, 0]}\n")
                .rfind("scenarios/x.yaml:3: disturbances.0.forse: unknown key", 0), 0u);
}

TEST(Scenario, WrongTypes) {
  EXPECT_EQ(errorOf("robot: r.urdf\nduration: abc\n"), "scenarios/x.yaml:2: duration: must be a number, got 'abc'");
  EXPECT_EQ(errorOf("robot: r.urdf\nphysics: {substeps: 1.5}\n"), "scenarios/x.yaml:2: physics.substeps: must be an integer, got '1.5'");
  EXPECT_EQ(errorOf("robot: r.urdf\nphysics: {ground_plane: maybe}\n"),
            "scenarios/x.yaml:2: physics.ground_plane: must be true or false, got 'maybe'");
  EXPECT_EQ(errorOf("robot: r.urdf\ninitial: {base_position: [0, 0]}\n"),
            "scenarios/x.yaml:2: initial.base_position: must be a list of 3 numbers, got a list of 2");
  EXPECT_EQ(errorOf("robot: r.urdf\nphysics: {stepper: fast}\n"), "scenarios/x.yaml:2: physics.stepper: must be world or quick, got 'fast'");
  EXPECT_EQ(errorOf("robot: r.urdf\ndisturbances:\n  - {link: T, duration: 1, shape: square}\n"),
            "scenarios/x.yaml:3: disturbances.0.shape: must be constant, ramp or impact, got 'square'");
  EXPECT_EQ(errorOf("robot: r.urdf\ncontroller: 3\n"), "scenarios/x.yaml:2: controller: must be a map, got '3'");
  EXPECT_EQ(errorOf("duration: 1\n"), "scenarios/x.yaml:1: robot: missing (required)");
  EXPECT_EQ(errorOf("robot: r.urdf\ndisturbances:\n  - {link: T}\n"), "scenarios/x.yaml:3: disturbances.0.duration: missing (required)");
  EXPECT_EQ(errorOf("[1, 2]\n"), "scenarios/x.yaml: the scenario must be a YAML map");
  EXPECT_EQ(errorOf("robot: [r.urdf\n").rfind("scenarios/x.yaml:2: invalid YAML: ", 0), 0u);
}

TEST(Scenario, OutOfRangeValues) {
  EXPECT_EQ(errorOf("robot: r.urdf\nphysics: {friction: -1}\n"), "scenarios/x.yaml:2: physics.friction: must be >= 0, got -1");
  EXPECT_EQ(errorOf("robot: r.urdf\nduration: 0\n"), "scenarios/x.yaml:2: duration: must be > 0, got 0");
  EXPECT_EQ(errorOf("robot: r.urdf\nduration: .inf\n"), "scenarios/x.yaml:2: duration: must be finite, got inf");
  EXPECT_EQ(errorOf("robot: r.urdf\nphysics: {joint_erp: 1.5}\n"), "scenarios/x.yaml:2: physics.joint_erp: must be <= 1, got 1.5");
  EXPECT_EQ(errorOf("robot: r.urdf\nphysics: {substeps: 0}\n"), "scenarios/x.yaml:2: physics.substeps: must be in [1, 1000], got 0");
  EXPECT_EQ(errorOf("robot: r.urdf\ninitial: {base_orientation: [1, 1, 0, 0]}\n").rfind(
                "scenarios/x.yaml:2: initial.base_orientation: must be a unit quaternion (w, x, y, z), norm is 1.414", 0),
            0u);
  EXPECT_EQ(errorOf("robot: r.urdf\ndisturbances:\n  - {link: T, duration: 1, shape: ramp, ramp: 0.6}\n"),
            "scenarios/x.yaml:3: disturbances.0.ramp: must be <= duration / 2 (0.5), got 0.6");
  EXPECT_EQ(errorOf("robot: r.urdf\nmetrics: {window: [3, 2]}\n"), "scenarios/x.yaml:2: metrics.window: must have t1 > t0, got [3, 2]");
  EXPECT_EQ(errorOf("robot: r.urdf\ninitial: {q: {a: .nan}}\n"), "scenarios/x.yaml:2: initial.q.a: must be a number, got NaN");
}

TEST(Scenario, SetOverridesAnyKey) {
  const std::string base =
      "robot: r.urdf\nduration: 3\ndisturbances:\n  - {link: Torso, force: [0, -12, 0], start: 1, duration: 1}\n";
  const Scenario s = parseScenario(base, "x.yaml", "/b",
                                   {"duration=8", "disturbances.0.force=[0,-15,0]", "physics.friction=0.3",
                                    "harness.release_time=2", "controller.com.amplitude=0.02"});
  EXPECT_DOUBLE_EQ(s.duration, 8);
  EXPECT_DOUBLE_EQ(s.disturbances[0].force.y(), -15);
  EXPECT_DOUBLE_EQ(s.physics.friction, 0.3);
  EXPECT_TRUE(s.harness.enabled);
  EXPECT_DOUBLE_EQ(s.harness.release_time, 2);
  EXPECT_DOUBLE_EQ(YAML::Load(s.configFor("default").text)["com"]["amplitude"].as<double>(), 0.02);
  // The override is part of the effective scenario written to the run folder.
  EXPECT_DOUBLE_EQ(YAML::Load(s.effective_yaml)["duration"].as<double>(), 8);
}

TEST(Scenario, SetValuesAreValidatedLikeTheFile) {
  const std::string base = "robot: r.urdf\ndisturbances:\n  - {link: Torso, duration: 1}\n";
  EXPECT_EQ(errorOf(base, {"physics.friction=-1"}), "scenarios/x.yaml: --set physics.friction: must be >= 0, got -1");
  EXPECT_EQ(errorOf(base, {"duration=abc"}), "scenarios/x.yaml: --set duration: must be a number, got 'abc'");
  EXPECT_EQ(errorOf(base, {"durration=1"}).rfind("scenarios/x.yaml: --set durration: unknown key", 0), 0u);
  EXPECT_EQ(errorOf(base, {"disturbances.3.force=[0,0,0]"}),
            "scenarios/x.yaml: --set disturbances.3.force: 'disturbances' is a list of 1, no element '3'");
  EXPECT_EQ(errorOf(base, {"disturbances.x.force=[0,0,0]"}),
            "scenarios/x.yaml: --set disturbances.x.force: 'disturbances' is a list of 1, no element 'x'");
  EXPECT_EQ(errorOf(base, {"robot.x=1"}), "scenarios/x.yaml: --set robot.x: 'robot' is 'r.urdf', not a map or list");
  EXPECT_EQ(errorOf(base, {"duration"}), "scenarios/x.yaml: --set duration: expected KEY=VALUE");
  EXPECT_EQ(errorOf(base, {"physics..friction=1"}), "scenarios/x.yaml: --set physics..friction: empty component in the key path");
  EXPECT_EQ(errorOf(base, {"duration="}), "scenarios/x.yaml: --set duration: empty value");
  EXPECT_EQ(errorOf(base, {"duration=[1"}).rfind("scenarios/x.yaml: --set duration: value is not valid YAML", 0), 0u);
}

TEST(Scenario, ControllerMapIsDeepMergedOverTheConfigFile) {
  // Per process: several build trees may run this suite at the same time.
  const auto dir = std::filesystem::temp_directory_path() / ("pb_test_scenario_merge_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "ctrl.yaml") << "kp: 1\ncom: {amplitude: 0.03, frequency: 0.5}\ngains: [1, 2]\n";
  const Scenario s = parseScenario(
      "robot: r.urdf\ncontroller_config: ctrl.yaml\ncontroller: {com: {amplitude: 0.02}, gains: [3], kd: 4}\n", "x.yaml",
      dir.string(), {"controller.kp=7"});
  EXPECT_EQ(s.configFor("default").path, (dir / "ctrl.yaml").string());
  const YAML::Node c = YAML::Load(s.configFor("default").text);
  EXPECT_DOUBLE_EQ(c["kp"].as<double>(), 7);               // --set beats both
  EXPECT_DOUBLE_EQ(c["kd"].as<double>(), 4);               // only in the scenario
  EXPECT_DOUBLE_EQ(c["com"]["amplitude"].as<double>(), 0.02);  // nested override
  EXPECT_DOUBLE_EQ(c["com"]["frequency"].as<double>(), 0.5);   // nested key kept
  ASSERT_EQ(c["gains"].size(), 1u);                         // lists are replaced, not merged
  std::filesystem::remove_all(dir);
  EXPECT_EQ(errorOf("robot: r.urdf\ncontroller_config: /nonexistent/c.yaml\n"),
            "scenarios/x.yaml:2: controller_config: cannot read '/nonexistent/c.yaml': No such file or directory");
}

// A file's `base:` is composed by the host (the plugin opens no file): the base
// document, the file over it, then the scenario's `controller:` map.
TEST(Scenario, ConfigFileIsComposedOverItsBase) {
  const auto dir = std::filesystem::temp_directory_path() / ("pb_test_scenario_base_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "sub");
  std::ofstream(dir / "base.yaml") << "kp: 1\nkd: 2\nmodel: {urdf: r.urdf, x: 1}\n";
  std::ofstream(dir / "sub" / "top.yaml") << "base: ../base.yaml\nkd: 5\nmodel: {x: 2}\nadaptation: {xi: 3}\n";
  const Scenario s = parseScenario("robot: r.urdf\ncontroller_configs: {wblc_adaptive: sub/top.yaml}\ncontroller: {kp: 9}\n",
                                   "x.yaml", dir.string());
  const YAML::Node c = YAML::Load(s.configFor("wblc_adaptive").text);
  EXPECT_FALSE(c["base"].IsDefined());
  EXPECT_DOUBLE_EQ(c["kp"].as<double>(), 9);  // controller: over both
  EXPECT_DOUBLE_EQ(c["kd"].as<double>(), 5);  // the file over its base
  EXPECT_EQ(c["model"]["urdf"].as<std::string>(), "r.urdf");
  EXPECT_DOUBLE_EQ(c["model"]["x"].as<double>(), 2);
  EXPECT_DOUBLE_EQ(c["adaptation"]["xi"].as<double>(), 3);
  std::ofstream(dir / "sub" / "bad.yaml") << "kd: 1\nbase: nothere.yaml\n";
  try {
    parseScenario("robot: r.urdf\ncontroller_config: sub/bad.yaml\n", "x.yaml", dir.string());
    ADD_FAILURE() << "accepted a missing base";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "sub" / "bad.yaml").string() + ":2: base: cannot read '" +
                                         (dir / "sub" / "nothere.yaml").string() + "': No such file or directory");
  }
  std::filesystem::remove_all(dir);
}

// A scenario over its `base:` chain: the file's keys over the base's (maps merge,
// lists replace), the base's paths beside the base, and every error naming the
// file and line that set the key (or the --set), whichever layer it came from.
TEST(Scenario, ScenarioIsComposedOverItsBaseChain) {
  const auto dir = std::filesystem::temp_directory_path() / ("pb_test_scenario_chain_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "lib");
  std::ofstream(dir / "lib" / "walk.yaml") << "description: walk\nrobot: r.urdf\nduration: 4\n"
                                              "physics: {friction: 0.8, substeps: 2}\ncontroller: {kp: 7}\n"
                                              "disturbances:\n  - {link: a, force: [1, 0, 0], start: 1, duration: 1}\n"
                                              "  - {link: b, force: [2, 0, 0], start: 2, duration: 1}\n";
  std::ofstream(dir / "lib" / "mid.yaml") << "base: walk.yaml\nphysics: {friction: 0.6}\n";
  const std::string top = "base: lib/mid.yaml\ndescription: push\n"
                          "disturbances:\n  - {link: c, force: [0, -3, 0], start: 3, duration: 1}\n";
  const Scenario s = parseScenario(top, "top.yaml", dir.string());
  EXPECT_EQ(s.description, "push");
  EXPECT_EQ(s.robot, (dir / "lib" / "r.urdf").string());  // beside the base that names it
  EXPECT_DOUBLE_EQ(s.duration, 4);
  EXPECT_DOUBLE_EQ(s.physics.friction, 0.6);  // mid over walk
  EXPECT_EQ(s.physics.substeps, 2);           // the map merged, not replaced
  ASSERT_EQ(s.disturbances.size(), 1u);       // the list replaced
  EXPECT_EQ(s.disturbances[0].link, "c");
  const YAML::Node effective = YAML::Load(s.effective_yaml);
  EXPECT_FALSE(effective["base"].IsDefined());
  EXPECT_EQ(effective["robot"].as<std::string>(), (dir / "lib" / "r.urdf").string());
  // A controller key from a base's `controller:` section is handed to the plugin with the base's place.
  EXPECT_EQ(s.configFor("default").origins.at("kp"), (dir / "lib" / "walk.yaml").string() + ":5: controller.kp");

  const auto error = [&](const std::string& text, const std::vector<std::string>& sets = {}) {
    return errorIn(text, "top.yaml", dir.string(), sets);
  };
  std::ofstream(dir / "lib" / "bad.yaml") << "base: walk.yaml\n\nphysics: {friction: -1}\n";
  EXPECT_EQ(error("base: lib/bad.yaml\n"), (dir / "lib" / "bad.yaml").string() + ":3: physics.friction: must be >= 0, got -1");
  EXPECT_EQ(error("base: lib/mid.yaml\nduration: -2\n"), "top.yaml:2: duration: must be > 0, got -2");
  EXPECT_EQ(error("base: lib/mid.yaml\n", {"physics.friction=-3"}), "top.yaml: --set physics.friction: must be >= 0, got -3");
  EXPECT_EQ(error("base: lib/mid.yaml\nphysic: {}\n").rfind("top.yaml:2: physic: unknown key", 0), 0u);
  std::ofstream(dir / "lib" / "loop_a.yaml") << "base: loop_b.yaml\n";
  std::ofstream(dir / "lib" / "loop_b.yaml") << "base: loop_a.yaml\n";
  EXPECT_NE(error("base: lib/loop_a.yaml\n").find("is already in this chain of bases (a cycle)"), std::string::npos);
  std::ofstream(dir / "lib" / "list.yaml") << "- 1\n- 2\n";
  EXPECT_EQ(error("base: lib/list.yaml\n"),
            "top.yaml:1: base: '" + (dir / "lib" / "list.yaml").string() + "' is a list, not a YAML map");
  for (int i = 0; i <= pb::config::kMaxBaseDepth; ++i)
    std::ofstream(dir / "lib" / ("d" + std::to_string(i) + ".yaml")) << "base: d" << i + 1 << ".yaml\n";
  EXPECT_NE(error("base: lib/d0.yaml\n").find("bases in a chain"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Disturbance, ConstantWindowCoversExactlyItsTicks) {
  pb::host::Disturbance d;
  d.start = 10.0;
  d.duration = 0.01;  // the paper's impact: 10 ticks at 1 kHz
  int active = 0;
  for (long k = 9000; k < 11000; ++k) active += pb::host::disturbanceScale(d, k * 1e-3) == 1.0;
  EXPECT_EQ(active, 10);
  EXPECT_EQ(pb::host::disturbanceScale(d, 10.0), 1.0);
  EXPECT_EQ(pb::host::disturbanceScale(d, 10.01), 0.0);  // half-open window
}

TEST(Disturbance, RampIsATrapezoid) {
  pb::host::Disturbance d;
  d.shape = pb::host::DisturbanceShape::Ramp;
  d.start = 1.0;
  d.duration = 2.0;
  d.ramp = 0.5;
  EXPECT_DOUBLE_EQ(pb::host::disturbanceScale(d, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(pb::host::disturbanceScale(d, 1.25), 0.5);
  EXPECT_DOUBLE_EQ(pb::host::disturbanceScale(d, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(pb::host::disturbanceScale(d, 2.75), 0.5);
  EXPECT_DOUBLE_EQ(pb::host::disturbanceScale(d, 3.5), 0.0);
}

TEST(Disturbance, ImpactIsAHalfSineWithImpulseTwoOverPi) {
  pb::host::Disturbance d;
  d.shape = pb::host::DisturbanceShape::Impact;
  d.start = 0.5;
  d.duration = 0.02;
  const double dt = 1e-5;
  double impulse = 0;
  for (long k = 0; k < 200000; ++k) impulse += pb::host::disturbanceScale(d, k * dt) * dt;
  EXPECT_NEAR(impulse, 2.0 / M_PI * d.duration, 1e-7);
  EXPECT_NEAR(pb::host::disturbanceScale(d, 0.51), 1.0, 1e-12);
}

// Every scenario shipped in scenarios/ parses and validates, names an existing robot
// and controller config, and has a window inside its duration.
TEST(ShippedScenarios, AllParseAndReferExistingFiles) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(PB_SOURCE_DIR) / "scenarios";
  int count = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    Scenario s;
    ASSERT_NO_THROW(s = pb::host::loadScenario(entry.path().string()));
    EXPECT_TRUE(fs::exists(s.robot));
    EXPECT_TRUE(s.configFor("default").path.empty() || fs::exists(s.configFor("default").path));
    EXPECT_GT(s.duration, 0.0);
    EXPECT_FALSE(s.contact_frames.empty());
    ++count;
  }
  EXPECT_GE(count, 9);
}
