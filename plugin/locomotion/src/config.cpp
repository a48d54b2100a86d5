// Parsing of the `walking:` section: every key known, typed and range-checked
// (ranges in docs/locomotion.md, "Configuration").
#include <pushbench/sdk/config.hpp>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <pushbench/locomotion/config.hpp>
#include <set>

namespace pb::locomotion {
namespace {

namespace pc = pb::config;

// The SDK's strict reader (pushbench/sdk/config.hpp) for keys under `walking.`.
struct Reader {
  const pc::Source& src;

  pc::Value at(const YAML::Node& n, const std::string& key) const {
    return pc::Value(n, key.empty() ? "walking" : "walking." + key, src);
  }
  [[noreturn]] void fail(const std::string& key, const std::string& problem, const YAML::Node* n = nullptr) const {
    at(n ? *n : YAML::Node(YAML::NodeType::Undefined), key).fail(problem);
  }
  double number(const YAML::Node& n, const std::string& key, double lo, double hi) const {
    return at(n, key).number(pc::between(lo, hi));
  }
  int integer(const YAML::Node& n, const std::string& key, int lo, int hi) const {
    return static_cast<int>(at(n, key).integer(lo, hi));
  }
  bool boolean(const YAML::Node& n, const std::string& key) const { return at(n, key).boolean(); }
  std::string oneOf(const YAML::Node& n, const std::string& key, std::initializer_list<const char*> choices) const {
    return at(n, key).oneOf(choices);
  }
  void allowKeys(const YAML::Node& n, const std::string& prefix, const std::set<std::string>& ok) const {
    at(n, prefix).allowKeys(ok);
  }
};

WalkingConfig parseSection(const YAML::Node& node, const pc::Source& source) {
  WalkingConfig c;
  if (!node || node.IsNull()) return c;
  const Reader r{source};
  r.allowKeys(node, "",
              {"steps", "stride", "width", "first_side", "yaw", "square_up", "swing_height", "t_ss", "t_ds", "alpha",
               "initial_transfer", "settle", "start_time", "stand_time", "com_height", "touchdown", "touchdown_tolerance",
               "touchdown_force", "touchdown_after", "touchdown_extension", "nominal_cap", "weights", "dcm_velocity_filter", "replan_from", "com_restart", "lean_margin"});
  auto has = [&](const char* k) { return node[k] && !node[k].IsNull(); };
  if (has("steps")) c.steps = r.integer(node["steps"], "steps", 1, 50);
  if (has("stride")) c.stride = r.number(node["stride"], "stride", -0.6, 0.8);
  if (has("width")) c.width = r.number(node["width"], "width", 0.05, 0.8);
  if (has("first_side")) c.first_side = r.oneOf(node["first_side"], "first_side", {"left", "right"}) == "left" ? kLeft : kRight;
  if (has("yaw")) c.yaw = r.number(node["yaw"], "yaw", -M_PI / 4, M_PI / 4);
  if (has("square_up")) c.square_up = r.boolean(node["square_up"], "square_up");
  if (has("swing_height")) c.swing_height = r.number(node["swing_height"], "swing_height", 0.0, 0.3);
  if (has("t_ss")) c.t_ss = r.number(node["t_ss"], "t_ss", 0.1, 5.0);
  if (has("t_ds")) c.t_ds = r.number(node["t_ds"], "t_ds", 0.02, 5.0);
  if (has("alpha")) c.alpha = r.number(node["alpha"], "alpha", 0.05, 0.95);
  if (has("initial_transfer")) c.initial_transfer = r.number(node["initial_transfer"], "initial_transfer", 0.0, 10.0);
  if (has("settle")) c.settle = r.number(node["settle"], "settle", 0.0, 0.999);
  if (has("start_time")) c.start_time = r.number(node["start_time"], "start_time", 0.0, 1e4);
  if (has("stand_time")) c.stand_time = r.number(node["stand_time"], "stand_time", 0.0, 1e4);
  if (has("com_height")) c.com_height = r.number(node["com_height"], "com_height", 0.1, 3.0);
  if (has("touchdown_tolerance"))
    c.touchdown_tolerance = r.number(node["touchdown_tolerance"], "touchdown_tolerance", 0.0, 0.05);
  if (has("touchdown"))
    c.touchdown = r.oneOf(node["touchdown"], "touchdown", {"time", "force"}) == "time" ? Touchdown::kTime : Touchdown::kForce;
  if (has("touchdown_force")) c.touchdown_force = r.number(node["touchdown_force"], "touchdown_force", 0.1, 1e4);
  if (has("touchdown_after")) c.touchdown_after = r.number(node["touchdown_after"], "touchdown_after", 0.0, 1.0);
  if (has("touchdown_extension"))
    c.touchdown_extension = r.number(node["touchdown_extension"], "touchdown_extension", 0.0, 1.0);
  if (has("nominal_cap")) c.nominal_cap = r.number(node["nominal_cap"], "nominal_cap", 1.0, 1e5);
  if (has("weights")) {
    const YAML::Node w = node["weights"];
    r.allowKeys(w, "weights", {"contact_stance", "contact_swing", "foot_stance", "foot_swing"});
    if (w["contact_stance"]) c.w_contact_stance = r.number(w["contact_stance"], "weights.contact_stance", 1e-9, 1e9);
    if (w["contact_swing"]) c.w_contact_swing = r.number(w["contact_swing"], "weights.contact_swing", 1e-9, 1e9);
    if (w["foot_stance"]) c.w_foot_stance = r.number(w["foot_stance"], "weights.foot_stance", 0.0, 1e9);
    if (w["foot_swing"]) c.w_foot_swing = r.number(w["foot_swing"], "weights.foot_swing", 0.0, 1e9);
  }
  if (has("dcm_velocity_filter"))
    c.dcm_velocity_filter = r.number(node["dcm_velocity_filter"], "dcm_velocity_filter", 1e-3, 1.0);
  if (has("replan_from"))
    c.replan_from = r.oneOf(node["replan_from"], "replan_from", {"measured", "reference"}) == "measured"
                        ? ReplanFrom::kMeasured
                        : ReplanFrom::kReference;
  if (has("com_restart")) {
    const std::string v =
        r.oneOf(node["com_restart"], "com_restart", {"reference", "measured_com", "measured_dcm", "measured_dcm_literal"});
    c.com_restart = v == "reference"      ? ComRestart::kReference
                    : v == "measured_com" ? ComRestart::kMeasuredCom
                    : v == "measured_dcm" ? ComRestart::kMeasuredDcm
                                          : ComRestart::kMeasuredDcmLiteral;
  }
  if (has("lean_margin")) c.lean_margin = r.number(node["lean_margin"], "lean_margin", 0.0, 1.0);
  if (c.stand_time > c.start_time) {
    const YAML::Node at = has("stand_time") ? node["stand_time"] : node;
    r.fail("stand_time", "must not exceed start_time", &at);
  }
  return c;
}

}  // namespace

WalkingConfig parseWalkingConfig(const YAML::Node& node, const std::string& source) {
  return parseWalkingConfig(node, pc::Source(source));
}

WalkingConfig parseWalkingConfig(const YAML::Node& node, const pc::Source& source) {
  try {
    return parseSection(node, source);
  } catch (const pc::ConfigError& e) {
    throw WalkingConfigError(e.what());
  }
}

WalkingConfig parseWalkingConfigText(const std::string& yaml_text, const std::string& source) {
  try {
    const YAML::Node root = pc::parse(yaml_text, source);
    pc::Value(root, "", pc::Source(source)).requireMap();
    return parseWalkingConfig(root["walking"], source);
  } catch (const pc::ConfigError& e) {
    throw WalkingConfigError(e.what());
  }
}

}  // namespace pb::locomotion
