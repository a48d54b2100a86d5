// Parsing of the `adaptation:` section (docs/adaptation.md lists every key).
#include <yaml-cpp/yaml.h>

#include <pushbench/sdk/config.hpp>

#include <pushbench/adaptation/adaptation.hpp>

namespace pb::adaptation {
namespace {

namespace pc = pb::config;

void readBounds(const pc::Value& v, double& lo, double& hi) {
  const std::vector<double> b = v.numbers(2);
  lo = b[0];
  hi = b[1];
  if (lo > hi) v.fail("min > max");
}

Config parseSection(const pc::Value& root) {
  Config c;
  if (!root.defined() || root.isNull()) return c;
  root.allowKeys({"disturbance_frame", "disturbance_offset", "eta", "xi", "eta_tau", "xi_tau", "wn_squared",
                  "damping_ratio", "eps_p_bounds", "eps_d_bounds", "zero_eps_d_joints", "sigma_a", "z_terms",
                  "gate_condition1", "gate_condition2", "gate_condition3", "estimate_filter_window", "z_filter_window",
                  "clamp_inside_sqrt", "law", "stiffness_length", "support_weight", "support_lift",
                  "support_scope", "estimate_acceleration", "estimate_contacts", "estimate_regularisation",
                  "push_lean", "push_lean_max", "push_feedforward"});
  for (const auto& [key, v] : root.entries()) {
    if (key == "law") {
      const std::string law = v.oneOf({"paper", "invariant", "coupling", "stiffness"});
      if (law == "paper") c.law = Config::Law::Paper;
      else if (law == "invariant") c.law = Config::Law::Invariant;
      else if (law == "coupling") c.law = Config::Law::Coupling;
      else c.law = Config::Law::Stiffness;
    } else if (key == "stiffness_length") {
      c.stiffness_length = v.number(pc::above(0.0));
    } else if (key == "disturbance_frame") {
      c.disturbance_frame = v.text();
    } else if (key == "disturbance_offset") {
      const std::vector<double> o = v.numbers(3);
      for (int i = 0; i < 3; ++i) c.disturbance_offset[i] = o[static_cast<std::size_t>(i)];
    } else if (key == "eta") {
      // "auto" = 2 / dt, the reference figure
      c.eta_f = v.isScalar() && v.node().Scalar() == "auto" ? 0.0 : v.number(pc::above(0.0));
    } else if (key == "xi") {
      c.xi_f = v.number(pc::atLeast(0.0));
    } else if (key == "eta_tau") {
      c.eta_tau = v.number(pc::above(0.0));
    } else if (key == "xi_tau") {
      c.xi_tau = v.number(pc::atLeast(0.0));
    } else if (key == "wn_squared") {
      c.wn_squared = v.isScalar() && v.node().Scalar() == "auto" ? 0.0 : v.number(pc::above(0.0));
    } else if (key == "damping_ratio") {
      // "nominal" (stored as 0) = each joint's own nominal ratio k^_d / (2 sqrt(k^_p))
      c.damping_ratio = v.isScalar() && v.node().Scalar() == "nominal" ? 0.0 : v.number(pc::above(0.0));
    } else if (key == "eps_p_bounds") {
      readBounds(v, c.eps_p_min, c.eps_p_max);
    } else if (key == "eps_d_bounds") {
      readBounds(v, c.eps_d_min, c.eps_d_max);
    } else if (key == "zero_eps_d_joints") {
      c.zero_eps_d_joints = v.names();
    } else if (key == "clamp_inside_sqrt") {
      c.clamp_inside_sqrt = v.boolean();
    } else if (key == "sigma_a") {
      c.sigma_a = v.boolean();
    } else if (key == "support_weight") {
      c.support_weight = v.boolean();
    } else if (key == "support_lift") {
      // "off" (stored as 0) = the planned loads alone
      c.support_lift = v.isScalar() && v.node().Scalar() == "off" ? 0.0 : v.number(pc::above(0.0));
    } else if (key == "support_scope") {
      c.support_scope = v.oneOf({"robot", "foot"}) == "foot" ? Config::SupportScope::Foot : Config::SupportScope::Robot;
    } else if (key == "z_terms") {
      c.z_terms = v.boolean();
    } else if (key == "gate_condition1") {
      c.gate_condition1 = v.boolean();
    } else if (key == "gate_condition2") {
      c.gate_condition2 = v.boolean();
    } else if (key == "gate_condition3") {
      c.gate_condition3 = v.boolean();
    } else if (key == "estimate_filter_window") {
      c.estimate_filter_window = v.number(pc::atLeast(0.0));
    } else if (key == "estimate_acceleration") {
      c.estimate_acceleration = v.oneOf({"velocity", "paper"}) == "paper" ? Config::Acceleration::Paper
                                                                            : Config::Acceleration::Velocity;
    } else if (key == "estimate_contacts") {
      c.estimate_contacts =
          v.oneOf({"planned", "dynamics"}) == "dynamics" ? Config::Contacts::Dynamics : Config::Contacts::Planned;
    } else if (key == "push_lean") {
      c.push_lean = v.boolean();
    } else if (key == "push_lean_max") {
      c.push_lean_max = v.number(pc::above(0.0));
    } else if (key == "push_feedforward") {
      c.push_feedforward = v.boolean();
    } else if (key == "estimate_regularisation") {
      c.estimate_regularisation = v.number(pc::above(0.0));
    } else if (key == "z_filter_window") {
      c.z_filter_window = v.number(pc::atLeast(0.0));
    }
  }
  if (c.support_lift > 0.0 && !c.support_weight) root["support_lift"].fail("needs support_weight: on");
  if (c.support_scope != Config::SupportScope::Robot && !c.support_weight)
    root["support_scope"].fail("needs support_weight: on");
  return c;
}

}  // namespace

Config parseConfig(const YAML::Node& node, const std::string& source) {
  // The section arrives inside a document the host composed: its lines are not the file's.
  return parseConfig(node, pc::Source::composed(source, {}));
}

Config parseConfig(const YAML::Node& node, const pc::Source& source) {
  try {
    return parseSection(pc::Value(node, "adaptation", source));
  } catch (const pc::ConfigError& e) {
    throw AdaptationError(e.what());
  }
}

}  // namespace pb::adaptation
