// Scenario parsing and validation (docs/scenarios.md is the reference for
// every key). Every error names the file, the line when the value came from
// the file (or "--set" when it came from an override) and the dotted key.
// Each top-level section is read by its own parse<Section>() (scenario_<section>.cpp).
#include "pushbench/host/scenario/scenario.hpp"

#include <pushbench/sdk/config.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "pushbench/host/scenario/scenario_limits.hpp"
#include "scenario_contacts.hpp"
#include "scenario_controller.hpp"
#include "scenario_disturbances.hpp"
#include "scenario_harness.hpp"
#include "scenario_initial.hpp"
#include "scenario_log.hpp"
#include "scenario_metrics.hpp"
#include "scenario_model_mismatch.hpp"
#include "scenario_physics.hpp"
#include "scenario_random_pushes.hpp"
#include "scenario_sensors.hpp"
#include "scenario_termination.hpp"

namespace fs = std::filesystem;

namespace pb::host {

double disturbanceScale(const Disturbance& d, double t) {
  // A tolerance far below one tick keeps k * period from missing a window edge by rounding.
  constexpr double eps = 1e-9;
  const double s = t - d.start;
  if (s < -eps || s >= d.duration - eps) return 0.0;
  switch (d.shape) {
    case DisturbanceShape::Constant: return 1.0;
    case DisturbanceShape::Ramp: {
      // Trapezoid: linear rise over `ramp`, hold, linear fall over `ramp`.
      if (d.ramp <= 0) return 1.0;
      const double up = std::clamp(s / d.ramp, 0.0, 1.0);
      const double down = std::clamp((d.duration - s) / d.ramp, 0.0, 1.0);
      return std::min(up, down);
    }
    case DisturbanceShape::Impact:
      // Half-sine pulse of peak 1: impulse = (2/pi) * peak * duration.
      return std::sin(M_PI * std::clamp(s / d.duration, 0.0, 1.0));
  }
  return 0.0;
}

long Scenario::ticks() const { return std::lround(duration / physics.control_period); }

const ControllerConfig& Scenario::configFor(const std::string& controller_name) const {
  auto it = controller_configs.find(controller_name);
  return it != controller_configs.end() ? it->second : controller_configs.at("default");
}

namespace {

// The node at a dotted key ("disturbances.0.force"), undefined if absent.
// Only const access: yaml-cpp's non-const operator[] would insert the key.
YAML::Node nodeAt(const YAML::Node& n, const std::string& key) {
  if (key.empty() || !n.IsDefined()) return n;
  const std::size_t dot = key.find('.');
  const std::string part = key.substr(0, dot);
  const std::string rest = dot == std::string::npos ? "" : key.substr(dot + 1);
  if (n.IsMap()) return nodeAt(n[part], rest);
  const bool index = !part.empty() && part.size() < 9 && part.find_first_not_of("0123456789") == std::string::npos;
  if (n.IsSequence() && index && std::stoul(part) < n.size()) return nodeAt(n[std::stoul(part)], rest);
  return YAML::Node(YAML::NodeType::Undefined);
}

// The keys of a scenario that name files. In a `base:` they are made absolute
// against the base's folder: a path names a file beside the document that wrote it.
void localizePaths(YAML::Node& doc, const std::string& dir) {
  if (!doc.IsMap()) return;
  const YAML::Node& read = doc;  // const lookups: a missing key must not be created
  const auto localize = [&](YAML::Node v) {
    if (v.IsScalar() && !v.Scalar().empty()) v = pb::config::resolvePath(dir, v.Scalar());
  };
  for (const char* key : {"robot", "controller_config"})
    if (read[key].IsDefined()) localize(doc[key]);
  if (YAML::Node m = read["controller_configs"]; m.IsDefined() && m.IsMap())
    for (auto kv : m) localize(kv.second);
}

// The document composed over its `base:` chain (when it has one; `origins`
// then holds where each key came from), after the --set overrides, and the
// keys they replaced.
YAML::Node withOverrides(const std::string& text, const std::string& file, const std::string& base_dir,
                         const std::vector<std::string>& overrides, std::set<std::string>& overridden,
                         pb::config::Origins& origins) {
  YAML::Node root = pb::config::parse(text, file);
  const pb::config::Source plain(file);
  if (!root.IsMap()) plain.failFile("the scenario must be a YAML map");
  if (root["base"].IsDefined()) root = pb::config::composeOverBases(root, file, &origins, localizePaths, base_dir);
  for (const auto& spec : overrides) overridden.insert(pb::config::applySet(root, spec, plain));
  return root;
}

Scenario parseDocument(YAML::Node& doc, const pb::config::Source& src, const std::string& base_dir) {
  using namespace pb::config;
  const Value root(doc, "", src);
  Scenario s;
  root.allowKeys({"description", "robot", "controller_config", "controller_configs", "controller", "duration", "initial",
                  "harness", "physics", "contacts", "disturbances", "termination", "metrics", "log", "sensors",
                  "model_mismatch", "random_pushes"});
  s.description = root.text("description", "");
  s.robot = resolvePath(base_dir, root.required("robot").text());
  s.duration = root.number("duration", 5.0, aboveUpTo(0.0, 1e6));

  s.controller_configs = parseControllerConfigs(root, base_dir);
  // Physics first: the control period bounds other values.
  s.physics = parsePhysics(root["physics"]);
  if (s.duration < s.physics.control_period)
    root["duration"].fail("must be >= physics.control_period (" + formatValue(s.physics.control_period) + "), got " +
                          formatValue(s.duration));
  const InitialSettings initial = parseInitial(root["initial"]);
  s.base_position = initial.base_position;
  s.base_orientation = initial.base_orientation;
  s.initial_q = initial.q;
  s.initial_q_line = initial.q_line;
  s.harness = parseHarness(root["harness"]);
  const ContactSettings contacts = parseContacts(root["contacts"]);
  s.contact_frames = contacts.frames;
  s.allowed_ground_links = contacts.allowed_ground_links;
  s.disturbances = parseDisturbances(root["disturbances"]);
  s.termination = parseTermination(root["termination"]);
  s.metrics = parseMetrics(root["metrics"], s.duration);
  s.sensors = parseSensors(root["sensors"]);
  s.model_mismatch = parseModelMismatch(root["model_mismatch"]);
  for (const auto& d : parseRandomPushes(root["random_pushes"])) s.disturbances.push_back(d);
  s.log = parseLog(root["log"]);
  // The run folder's copy names every file absolutely, so it reruns from any folder.
  doc["robot"] = s.robot;
  if (doc["controller_config"].IsDefined()) doc["controller_config"] = s.controller_configs.at("default").path;
  if (YAML::Node m = doc["controller_configs"]; m.IsDefined())
    for (auto kv : m) kv.second = s.controller_configs.at(kv.first.Scalar()).path;
  const YAML::Node& const_doc = doc;
  checkScenarioLimits(s, [&](const std::string& key) { return src.where(nodeAt(const_doc, key), key); });
  s.effective_yaml = emit(doc);
  return s;
}

}  // namespace

Scenario parseScenario(const std::string& text, const std::string& file, const std::string& base_dir,
                       const std::vector<std::string>& overrides) {
  try {
    std::set<std::string> overridden;
    pb::config::Origins origins;
    YAML::Node doc = withOverrides(text, file, base_dir, overrides, overridden, origins);
    // A composed document was re-built: its own line marks are gone, its keys' places are in `origins`.
    const bool composed = !origins.empty();
    Scenario s = parseDocument(doc, composed ? pb::config::Source::composed(file, origins, overridden)
                                             : pb::config::Source(file, overridden),
                               base_dir);
    s.file = file;
    s.name = fs::path(file).stem().string();
    return s;
  } catch (const pb::config::ConfigError& e) {
    throw ScenarioError(e.what());
  }
}

Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  std::string text, problem;
  if (!readInputFile(path, text, problem)) throw ScenarioError(path + ": cannot read the scenario file: " + problem);
  fs::path dir = fs::path(path).parent_path();
  if (dir.empty()) dir = ".";
  return parseScenario(text, path, dir.string(), overrides);
}

}  // namespace pb::host
