// Parsing of the `adaptation:` section (docs/adaptation.md lists every key).
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <pushbench/adaptation/adaptation.hpp>
#include <set>

namespace pb::adaptation {
namespace {

[[noreturn]] void fail(const std::string& source, const std::string& place, const std::string& problem) {
  throw AdaptationError(source + ": adaptation." + place + ": " + problem);
}

double readFinite(const YAML::Node& node, const std::string& source, const std::string& key) {
  double x = 0.0;
  try {
    x = node.as<double>();
  } catch (const YAML::Exception&) {
    fail(source, key, "expected a number");
  }
  if (!std::isfinite(x)) fail(source, key, "must be finite");
  return x;
}

std::string readString(const YAML::Node& node, const std::string& source, const std::string& key) {
  if (!node.IsScalar()) fail(source, key, "expected a string");
  return node.Scalar();
}

bool readBool(const YAML::Node& node, const std::string& source, const std::string& key) {
  // Accept on/off as well: `z_terms: off` reads naturally.
  try {
    return node.as<bool>();
  } catch (const YAML::Exception&) {
    fail(source, key, "expected a boolean (true/false/on/off)");
  }
}

void readBounds(const YAML::Node& node, const std::string& source, const std::string& key, double& lo, double& hi) {
  if (!node.IsSequence() || node.size() != 2) fail(source, key, "expected [min, max]");
  lo = readFinite(node[0], source, key + "[0]");
  hi = readFinite(node[1], source, key + "[1]");
  if (lo > hi) fail(source, key, "min > max");
}

}  // namespace

Config parseConfig(const YAML::Node& node, const std::string& source) {
  Config c;
  if (!node || node.IsNull()) return c;
  if (!node.IsMap()) fail(source, "", "expected a map");
  static const std::set<std::string> known = {
      "disturbance_frame", "disturbance_offset", "eta",      "xi",        "eta_tau",
      "xi_tau",            "wn_squared",         "damping_ratio", "eps_p_bounds", "eps_d_bounds",
      "zero_eps_d_joints", "sigma_a",            "z_terms",  "gate_condition1", "gate_condition2",
      "estimate_filter_window", "z_filter_window", "clamp_inside_sqrt", "law", "stiffness_length"};
  for (const auto& kv : node) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("?");
    if (!known.count(key)) fail(source, key, "unknown key");
    const YAML::Node& v = kv.second;
    if (key == "law") {
      const std::string law = readString(v, source, key);
      if (law == "paper") c.law = Config::Law::Paper;
      else if (law == "invariant") c.law = Config::Law::Invariant;
      else if (law == "coupling") c.law = Config::Law::Coupling;
      else if (law == "stiffness") c.law = Config::Law::Stiffness;
      else fail(source, key, "expected paper, invariant, coupling or stiffness");
    } else if (key == "stiffness_length") {
      c.stiffness_length = readFinite(v, source, key);
      if (c.stiffness_length <= 0.0) fail(source, key, "must be > 0");
    } else if (key == "disturbance_frame") {
      c.disturbance_frame = readString(v, source, key);
    } else if (key == "disturbance_offset") {
      if (!v.IsSequence() || v.size() != 3) fail(source, key, "expected [x, y, z]");
      for (int i = 0; i < 3; ++i) c.disturbance_offset[i] = readFinite(v[i], source, key);
    } else if (key == "eta") {
      // "auto" = 2 / dt, the reference figure
      if (v.IsScalar() && v.Scalar() == "auto") c.eta_f = 0.0;
      else {
        c.eta_f = readFinite(v, source, key);
        if (c.eta_f <= 0.0) fail(source, key, "must be > 0 (or auto)");
      }
    } else if (key == "xi") {
      c.xi_f = readFinite(v, source, key);
      if (c.xi_f < 0.0) fail(source, key, "must be >= 0");
    } else if (key == "eta_tau") {
      c.eta_tau = readFinite(v, source, key);
      if (c.eta_tau <= 0.0) fail(source, key, "must be > 0");
    } else if (key == "xi_tau") {
      c.xi_tau = readFinite(v, source, key);
      if (c.xi_tau < 0.0) fail(source, key, "must be >= 0");
    } else if (key == "wn_squared") {
      if (v.IsScalar() && v.Scalar() == "auto") c.wn_squared = 0.0;
      else {
        c.wn_squared = readFinite(v, source, key);
        if (c.wn_squared <= 0.0) fail(source, key, "must be > 0 (or auto)");
      }
    } else if (key == "damping_ratio") {
      // "nominal" (stored as 0) = each joint's own nominal ratio k^_d / (2 sqrt(k^_p))
      if (v.IsScalar() && v.Scalar() == "nominal") c.damping_ratio = 0.0;
      else {
        c.damping_ratio = readFinite(v, source, key);
        if (c.damping_ratio <= 0.0) fail(source, key, "must be > 0 (or nominal)");
      }
    } else if (key == "eps_p_bounds") {
      readBounds(v, source, key, c.eps_p_min, c.eps_p_max);
    } else if (key == "eps_d_bounds") {
      readBounds(v, source, key, c.eps_d_min, c.eps_d_max);
    } else if (key == "zero_eps_d_joints") {
      if (!v.IsSequence()) fail(source, key, "expected a list of joint names");
      for (const auto& j : v) c.zero_eps_d_joints.push_back(readString(j, source, key));
    } else if (key == "clamp_inside_sqrt") {
      c.clamp_inside_sqrt = readBool(v, source, key);
    } else if (key == "sigma_a") {
      c.sigma_a = readBool(v, source, key);
    } else if (key == "z_terms") {
      c.z_terms = readBool(v, source, key);
    } else if (key == "gate_condition1") {
      c.gate_condition1 = readBool(v, source, key);
    } else if (key == "gate_condition2") {
      c.gate_condition2 = readBool(v, source, key);
    } else if (key == "estimate_filter_window") {
      c.estimate_filter_window = readFinite(v, source, key);
      if (c.estimate_filter_window < 0.0) fail(source, key, "must be >= 0");
    } else if (key == "z_filter_window") {
      c.z_filter_window = readFinite(v, source, key);
      if (c.z_filter_window < 0.0) fail(source, key, "must be >= 0");
    }
  }
  return c;
}

}  // namespace pb::adaptation
