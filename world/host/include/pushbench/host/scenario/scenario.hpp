// A scenario script (scenarios/*.yaml, docs/scenarios.md): which robot, which
// controller configuration, initial state, harness, physics, the disturbance
// timeline, termination rules and metric windows. Parsing validates every key.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "pushbench/host/util/errors.hpp"
#include "pushbench/host/scenario/scenario_log.hpp"
#include "pushbench/host/scenario/model_mismatch_settings.hpp"
#include "pushbench/host/scenario/sensor_settings.hpp"
#include "pushbench/world/settings.hpp"

namespace pb::host {

enum class DisturbanceShape { Constant, Ramp, Impact };

// One scripted push: a wrench on `link`, force applied at `point` (link frame),
// force and couple expressed in the world frame, scaled by the shape over time.
struct Disturbance {
  std::string link;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // [N] peak, world
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  // [N m] peak couple, world
  DisturbanceShape shape = DisturbanceShape::Constant;
  double start = 0.0;     // [s]
  double duration = 0.0;  // [s]
  double ramp = 0.0;      // [s] rise (and fall) time of a ramp
};

// The factor in [0, 1] multiplying the disturbance's peak wrench over the tick
// starting at time t. Windows are half-open [start, start + duration).
double disturbanceScale(const Disturbance& d, double t);

struct ContactRule {
  std::vector<std::string> links;  // contact frames or links; mapped onto their bodies
  double from = 0.0;
  double to = std::numeric_limits<double>::infinity();
};

struct Termination {
  double min_base_height = -std::numeric_limits<double>::infinity();  // [m]; -inf: off
  bool non_foot_contact = true;  // a body other than the feet (and allowed links) touching = fall
  std::vector<ContactRule> must_stay_in_contact;
  bool end_on_fall = true;
};

struct MetricsSettings {
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();  // [s] metrics window
  double settling_band = 0.005;                                    // [m]
  double rms_t0 = 0.0, rms_t1 = std::numeric_limits<double>::infinity();  // CoM error RMS window
};

// A controller configuration as handed to create(): the file it came from and
// the text, with the scenario's `controller:` map (and --set controller.*) merged over it.
struct ControllerConfig {
  std::string path;  // absolute, "" if none
  std::string text;  // YAML
  // Where each dotted key of `text` came from, as a message names it:
  // "FILE:LINE: key" (the file, one of its bases, or the scenario's
  // `controller.key`) or "SCENARIO: --set controller.key" (pb::config::Origins).
  // Handed to the plugin with the text (pb_create_info.config_origins): its
  // messages name these places themselves.
  std::map<std::string, std::string> origins;
};

struct Scenario {
  std::string file;          // as given (used in messages)
  std::string name;          // file stem, e.g. "draco2_hang"
  std::string description;
  std::string robot;         // absolute URDF path
  // Per controller (plugin) name, and "default" for any other (always present):
  // `controller_config` is the default, `controller_configs` names them; with
  // neither, the default is the `controller:` map alone.
  std::map<std::string, ControllerConfig> controller_configs;
  double duration = 5.0;     // [s]
  Eigen::Vector3d base_position = Eigen::Vector3d(0, 0, 1);
  Eigen::Quaterniond base_orientation = Eigen::Quaterniond::Identity();
  std::map<std::string, double> initial_q;  // by joint name; missing joints start at 0
  std::map<std::string, int> initial_q_line; // YAML line of each entry (0 = unknown), for messages
  pb::world::HarnessSettings harness;
  pb::world::PhysicsSettings physics;
  std::vector<std::string> contact_frames;
  std::vector<std::string> allowed_ground_links;
  std::vector<Disturbance> disturbances;
  Termination termination;
  MetricsSettings metrics;
  LogSettings log;
  SensorSettings sensors;               // what the controller measures (`sensors:`)
  ModelMismatchSettings model_mismatch;  // how the simulated robot differs from `robot:` (`model_mismatch:`)
  std::string effective_yaml;  // the scenario after --set overrides, for the run folder

  // Number of control ticks the run lasts.
  long ticks() const;
  // The configuration for a controller (by plugin name), else the default
  // (configFor("default") is the default configuration).
  const ControllerConfig& configFor(const std::string& controller_name) const;
};

// Read and validate a scenario file, applying `--set key=value` overrides
// first. Throws ScenarioError "FILE:LINE: key.path: problem".
Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides = {});

// Same, from text; `file` names it in messages, `base_dir` resolves relative paths.
Scenario parseScenario(const std::string& text, const std::string& file, const std::string& base_dir,
                       const std::vector<std::string>& overrides = {});

}  // namespace pb::host
