// Scenario parsing and validation (docs/scenarios.md is the reference for
// every key). Every error names the file, the line when the value came from
// the file (or "--set" when it came from an override) and the dotted key.
#include "pushbench/host/scenario.hpp"

#include "pushbench/host/format.hpp"
#include "pushbench/host/scenario_limits.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace fs = std::filesystem;

namespace pb::host {

namespace {

const double kInf = std::numeric_limits<double>::infinity();

std::string fmt(double v) { return formatNumber(v); }

// Knows the file and which paths --set replaced, and builds messages.
class Ctx {
 public:
  Ctx(std::string file, std::set<std::string> overridden) : file_(std::move(file)), overridden_(std::move(overridden)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& path, const std::string& problem) const {
    throw ScenarioError(where(node, path) + ": " + problem);
  }
  [[noreturn]] void failFile(const std::string& problem) const { throw ScenarioError(file_ + ": " + problem); }

  std::string where(const YAML::Node& node, const std::string& path) const {
    if (fromOverride(path)) return file_ + ": --set " + path;
    if (node.IsDefined() && !node.Mark().is_null()) return file_ + ":" + std::to_string(node.Mark().line + 1) + ": " + path;
    return file_ + ": " + path;
  }
  const std::string& file() const { return file_; }

 private:
  bool fromOverride(const std::string& path) const {
    for (const auto& o : overridden_)
      if (path == o || path.rfind(o + ".", 0) == 0) return true;
    return false;
  }
  std::string file_;
  std::set<std::string> overridden_;
};

std::string join(const std::string& a, const std::string& b) { return a.empty() ? b : a + "." + b; }

std::string typeName(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Null: return "null";
    case YAML::NodeType::Scalar: return "'" + n.Scalar() + "'";
    default: return "nothing";
  }
}

// Unknown keys are errors: a typo must not silently fall back to a default.
void checkKeys(const Ctx& c, const YAML::Node& map, const std::string& path, const std::set<std::string>& allowed) {
  if (!map.IsMap()) c.fail(map, path.empty() ? "(top level)" : path, "must be a map, got " + typeName(map));
  for (const auto& kv : map) {
    const std::string key = kv.first.Scalar();
    if (!allowed.count(key)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      c.fail(kv.first, join(path, key), "unknown key (allowed: " + list + ")");
    }
  }
}

double asDouble(const Ctx& c, const YAML::Node& n, const std::string& path) {
  if (!n.IsScalar()) c.fail(n, path, "must be a number, got " + typeName(n));
  double v;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    c.fail(n, path, "must be a number, got " + typeName(n));
  }
  if (std::isnan(v)) c.fail(n, path, "must be a number, got NaN");
  return v;
}

double finiteDouble(const Ctx& c, const YAML::Node& n, const std::string& path) {
  double v = asDouble(c, n, path);
  if (!std::isfinite(v)) c.fail(n, path, "must be finite, got " + fmt(v));
  return v;
}

// A number with bounds; `lo_open` makes the lower bound strict.
double number(const Ctx& c, const YAML::Node& map, const std::string& key, const std::string& path, double def,
              double lo = -kInf, double hi = kInf, bool lo_open = false, bool allow_inf = false) {
  const YAML::Node n = map[key];
  const std::string p = join(path, key);
  if (!n.IsDefined()) return def;
  double v = allow_inf ? asDouble(c, n, p) : finiteDouble(c, n, p);
  if (lo_open ? !(v > lo) : !(v >= lo)) c.fail(n, p, std::string("must be ") + (lo_open ? "> " : ">= ") + fmt(lo) + ", got " + fmt(v));
  if (!(v <= hi)) c.fail(n, p, "must be <= " + fmt(hi) + ", got " + fmt(v));
  return v;
}

long integer(const Ctx& c, const YAML::Node& map, const std::string& key, const std::string& path, long def, long lo,
             long hi) {
  const YAML::Node n = map[key];
  const std::string p = join(path, key);
  if (!n.IsDefined()) return def;
  long v;
  try {
    if (!n.IsScalar()) throw YAML::Exception(YAML::Mark(), "");
    v = n.as<long>();
  } catch (const YAML::Exception&) {
    c.fail(n, p, "must be an integer, got " + typeName(n));
  }
  if (v < lo || v > hi) c.fail(n, p, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(v));
  return v;
}

bool boolean(const Ctx& c, const YAML::Node& map, const std::string& key, const std::string& path, bool def) {
  const YAML::Node n = map[key];
  const std::string p = join(path, key);
  if (!n.IsDefined()) return def;
  try {
    if (!n.IsScalar()) throw YAML::Exception(YAML::Mark(), "");
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    c.fail(n, p, "must be true or false, got " + typeName(n));
  }
}

std::string text(const Ctx& c, const YAML::Node& map, const std::string& key, const std::string& path,
                 const std::string& def, bool required = false) {
  const YAML::Node n = map[key];
  const std::string p = join(path, key);
  if (!n.IsDefined()) {
    if (required) c.fail(map, p, "missing (required)");
    return def;
  }
  if (!n.IsScalar()) c.fail(n, p, "must be a string, got " + typeName(n));
  return n.Scalar();
}

Eigen::VectorXd vector(const Ctx& c, const YAML::Node& n, const std::string& p, int size) {
  if (!n.IsSequence() || static_cast<int>(n.size()) != size)
    c.fail(n, p, "must be a list of " + std::to_string(size) + " numbers, got " + typeName(n) +
                     (n.IsSequence() ? " of " + std::to_string(n.size()) : ""));
  Eigen::VectorXd v(size);
  for (int i = 0; i < size; ++i) v[i] = finiteDouble(c, n[i], p + "." + std::to_string(i));
  return v;
}

Eigen::Vector3d vec3(const Ctx& c, const YAML::Node& map, const std::string& key, const std::string& path,
                     const Eigen::Vector3d& def) {
  const YAML::Node n = map[key];
  if (!n.IsDefined()) return def;
  return vector(c, n, join(path, key), 3);
}

Eigen::Quaterniond quat(const Ctx& c, const YAML::Node& map, const std::string& key, const std::string& path) {
  const YAML::Node n = map[key];
  if (!n.IsDefined()) return Eigen::Quaterniond::Identity();
  const std::string p = join(path, key);
  Eigen::VectorXd v = vector(c, n, p, 4);
  // Tolerate rounded decimals (0.7071...) but not a wrong quaternion.
  if (std::abs(v.norm() - 1.0) > 1e-3) c.fail(n, p, "must be a unit quaternion (w, x, y, z), norm is " + fmt(v.norm()));
  Eigen::Quaterniond q(v[0], v[1], v[2], v[3]);
  q.normalize();
  return q;
}

std::vector<std::string> names(const Ctx& c, const YAML::Node& map, const std::string& key, const std::string& path) {
  std::vector<std::string> out;
  const YAML::Node n = map[key];
  if (!n.IsDefined()) return out;
  const std::string p = join(path, key);
  if (!n.IsSequence()) c.fail(n, p, "must be a list of names, got " + typeName(n));
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar() || n[i].Scalar().empty())
      c.fail(n[i], p + "." + std::to_string(i), "must be a name, got " + typeName(n[i]));
    out.push_back(n[i].Scalar());
  }
  return out;
}

// A [t0, t1] window with 0 <= t0 < t1 (t1 may be .inf: until the end).
void window(const Ctx& c, const YAML::Node& map, const std::string& key, const std::string& path, double& t0,
            double& t1) {
  const YAML::Node n = map[key];
  if (!n.IsDefined()) return;
  const std::string p = join(path, key);
  if (!n.IsSequence() || n.size() != 2) c.fail(n, p, "must be a list [t0, t1], got " + typeName(n));
  t0 = finiteDouble(c, n[0], p + ".0");
  t1 = asDouble(c, n[1], p + ".1");
  if (t0 < 0) c.fail(n, p, "t0 must be >= 0, got " + fmt(t0));
  if (!(t1 > t0)) c.fail(n, p, "must have t1 > t0, got [" + fmt(t0) + ", " + fmt(t1) + "]");
}

// Deep merge: maps merge key by key, anything else in `over` replaces `base`.
YAML::Node merge(const YAML::Node& base, const YAML::Node& over) {
  if (!base.IsMap() || !over.IsMap()) return YAML::Clone(over);
  YAML::Node out = YAML::Clone(base);
  for (const auto& kv : over) {
    const std::string key = kv.first.Scalar();
    if (out[key].IsDefined())
      out[key] = merge(out[key], kv.second);
    else
      out[key] = YAML::Clone(kv.second);
  }
  return out;
}

// Apply one "--set a.b.0.c=value" to the document. The value is YAML.
std::string applyOverride(const Ctx& c, YAML::Node& root, const std::string& spec) {
  const std::size_t eq = spec.find('=');
  if (eq == std::string::npos || eq == 0) c.failFile("--set " + spec + ": expected KEY=VALUE");
  const std::string key = spec.substr(0, eq);
  const std::string value_text = spec.substr(eq + 1);
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    std::size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  for (const auto& part : parts)
    if (part.empty()) c.failFile("--set " + key + ": empty component in the key path");
  YAML::Node value;
  try {
    value = YAML::Load(value_text);
  } catch (const YAML::Exception& e) {
    c.failFile("--set " + key + ": value is not valid YAML: " + e.msg);
  }
  if (value_text.empty()) c.failFile("--set " + key + ": empty value");

  YAML::Node cur = root;
  std::string walked;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    const bool last = i + 1 == parts.size();
    YAML::Node next;
    if (cur.IsSequence()) {
      char* end = nullptr;
      long idx = std::strtol(part.c_str(), &end, 10);
      if (*end != '\0' || idx < 0 || static_cast<std::size_t>(idx) >= cur.size())
        c.failFile("--set " + key + ": '" + walked + "' is a list of " + std::to_string(cur.size()) +
                   ", no element '" + part + "'");
      if (last) {
        cur[static_cast<std::size_t>(idx)] = value;
        return key;
      }
      next.reset(cur[static_cast<std::size_t>(idx)]);
    } else if (cur.IsMap() || cur.IsNull()) {
      if (last) {
        cur[part] = value;
        return key;
      }
      if (!cur[part].IsDefined() || cur[part].IsNull()) cur[part] = YAML::Node(YAML::NodeType::Map);
      next.reset(cur[part]);
    } else {
      c.failFile("--set " + key + ": '" + walked + "' is " + typeName(cur) + ", not a map or list");
    }
    walked = join(walked, part);
    cur.reset(next);
  }
  return key;
}

DisturbanceShape shape(const Ctx& c, const YAML::Node& map, const std::string& path) {
  const std::string s = text(c, map, "shape", path, "constant");
  if (s == "constant") return DisturbanceShape::Constant;
  if (s == "ramp") return DisturbanceShape::Ramp;
  if (s == "impact") return DisturbanceShape::Impact;
  c.fail(map["shape"], join(path, "shape"), "must be constant, ramp or impact, got '" + s + "'");
}

std::string resolve(const std::string& base_dir, const std::string& p) {
  fs::path path(p);
  if (path.is_relative()) path = fs::path(base_dir) / path;
  std::error_code ec;
  fs::path abs = fs::absolute(path, ec);
  return (ec ? path : abs).lexically_normal().string();
}

// One function per top-level section (docs/scenarios.md), in the order they are read.
// One controller configuration: the file at `file_node` (path `place`), with
// the scenario's `controller:` map deep-merged over it.
ControllerConfig composeConfig(const Ctx& c, const YAML::Node& root, const YAML::Node& file_node, const std::string& place,
                               const std::string& base_dir) {
  ControllerConfig out;
  YAML::Node config(YAML::NodeType::Map);
  if (!file_node.IsScalar() || file_node.Scalar().empty()) c.fail(file_node, place, "must be a file path, got " + typeName(file_node));
  out.path = resolve(base_dir, file_node.Scalar());
  std::string config_text, problem;
  if (!readInputFile(out.path, config_text, problem)) c.fail(file_node, place, "cannot read '" + out.path + "': " + problem);
  try {
    config = YAML::Load(config_text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(out.path + ":" + std::to_string(e.mark.line + 1) + ": invalid YAML: " + e.msg);
  }
  if (config.IsNull()) config = YAML::Node(YAML::NodeType::Map);
  if (const YAML::Node over = root["controller"]; over.IsDefined() && over.IsMap()) config = merge(config, over);
  YAML::Emitter e;
  e << config;
  out.text = std::string(e.c_str()) + "\n";
  return out;
}

// `controller_config` (every controller) and `controller_configs` (per
// controller name, `default` for the others), then `controller:` over each.
void parseControllerConfig(const Ctx& c, const YAML::Node& root, Scenario& s, const std::string& base_dir) {
  if (const YAML::Node over = root["controller"]; over.IsDefined() && !over.IsMap() && !over.IsNull())
    c.fail(over, "controller", "must be a map, got " + typeName(over));
  ControllerConfig fallback;  // no file: the `controller:` map alone
  {
    YAML::Node config(YAML::NodeType::Map);
    if (const YAML::Node over = root["controller"]; over.IsDefined() && over.IsMap()) config = merge(config, over);
    YAML::Emitter e;
    e << config;
    fallback.text = std::string(e.c_str()) + "\n";
  }
  if (const YAML::Node f = root["controller_config"]; f.IsDefined()) s.controller_configs["default"] = composeConfig(c, root, f, "controller_config", base_dir);
  if (const YAML::Node m = root["controller_configs"]; m.IsDefined()) {
    if (!m.IsMap() || m.size() == 0) c.fail(m, "controller_configs", "must be a map controller name: file, got " + typeName(m));
    for (const auto& kv : m) {
      const std::string name = kv.first.Scalar();
      if (name == "default" && s.controller_configs.count("default"))
        c.fail(kv.first, "controller_configs.default", "given twice (controller_config is the default)");
      s.controller_configs[name] = composeConfig(c, root, kv.second, "controller_configs." + name, base_dir);
    }
  }
  // A controller with no entry and no default gets no file: only the `controller:` map.
  if (!s.controller_configs.count("default")) s.controller_configs["default"] = fallback;
  s.controller_config_path = s.controller_configs.at("default").path;
  s.controller_config_text = s.controller_configs.at("default").text;
}

void parsePhysics(const Ctx& c, const YAML::Node& root, Scenario& s) {
  if (const YAML::Node ph = root["physics"]; ph.IsDefined()) {
    const std::string p = "physics";
    checkKeys(c, ph, p,
              {"control_period", "substeps", "stepper", "quickstep_iterations", "gravity", "friction",
               "contact_stiffness", "contact_damping", "max_contacts_per_pair", "joint_erp", "joint_cfm",
               "joint_damping", "ground_plane", "terrain", "seed", "skip_mesh_collisions"});
    auto& P = s.physics;
    P.control_period = number(c, ph, "control_period", p, P.control_period, 0.0, 0.1, true);
    P.substeps = static_cast<int>(integer(c, ph, "substeps", p, P.substeps, 1, 1000));
    const std::string stepper = text(c, ph, "stepper", p, "world");
    if (stepper == "world")
      P.stepper = pb::world::Stepper::WorldStep;
    else if (stepper == "quick")
      P.stepper = pb::world::Stepper::QuickStep;
    else
      c.fail(ph["stepper"], p + ".stepper", "must be world or quick, got '" + stepper + "'");
    P.quickstep_iterations = static_cast<int>(integer(c, ph, "quickstep_iterations", p, P.quickstep_iterations, 1, 100000));
    P.gravity = vec3(c, ph, "gravity", p, P.gravity);
    P.friction = number(c, ph, "friction", p, P.friction, 0.0);
    P.contact_stiffness = number(c, ph, "contact_stiffness", p, P.contact_stiffness, 0.0, kInf, true);
    P.contact_damping = number(c, ph, "contact_damping", p, P.contact_damping, 0.0);
    P.max_contacts_per_pair = static_cast<int>(integer(c, ph, "max_contacts_per_pair", p, P.max_contacts_per_pair, 1, 64));
    P.joint_erp = number(c, ph, "joint_erp", p, P.joint_erp, 0.0, 1.0);
    P.joint_cfm = number(c, ph, "joint_cfm", p, P.joint_cfm, 0.0);
    P.joint_damping = number(c, ph, "joint_damping", p, P.joint_damping, 0.0);
    P.ground_plane = boolean(c, ph, "ground_plane", p, P.ground_plane);
    P.skip_mesh_collisions = boolean(c, ph, "skip_mesh_collisions", p, P.skip_mesh_collisions);
    P.seed = static_cast<uint32_t>(integer(c, ph, "seed", p, P.seed, 0, 4294967295L));
    if (const YAML::Node tr = ph["terrain"]; tr.IsDefined()) {
      if (!tr.IsSequence()) c.fail(tr, p + ".terrain", "must be a list of boxes, got " + typeName(tr));
      for (std::size_t i = 0; i < tr.size(); ++i) {
        const std::string bp = p + ".terrain." + std::to_string(i);
        const YAML::Node b = tr[i];
        checkKeys(c, b, bp, {"name", "center", "size", "orientation"});
        pb::world::TerrainBox box;
        box.name = text(c, b, "name", bp, "box" + std::to_string(i));
        box.center = vec3(c, b, "center", bp, box.center);
        box.size = vec3(c, b, "size", bp, box.size);
        if ((box.size.array() <= 0).any()) c.fail(b["size"], bp + ".size", "every extent must be > 0");
        box.orientation = quat(c, b, "orientation", bp);
        P.terrain.push_back(box);
      }
    }
  }
}

void parseInitial(const Ctx& c, const YAML::Node& root, Scenario& s) {
  if (const YAML::Node in = root["initial"]; in.IsDefined()) {
    checkKeys(c, in, "initial", {"base_position", "base_orientation", "q"});
    s.base_position = vec3(c, in, "base_position", "initial", s.base_position);
    s.base_orientation = quat(c, in, "base_orientation", "initial");
    if (const YAML::Node q = in["q"]; q.IsDefined()) {
      if (!q.IsMap()) c.fail(q, "initial.q", "must be a map joint: angle, got " + typeName(q));
      for (const auto& kv : q) {
        const std::string j = kv.first.Scalar();
        s.initial_q[j] = finiteDouble(c, kv.second, "initial.q." + j);
        s.initial_q_line[j] = kv.first.Mark().is_null() ? 0 : kv.first.Mark().line + 1;
      }
    }
  }

}

void parseHarness(const Ctx& c, const YAML::Node& root, Scenario& s) {
  if (const YAML::Node h = root["harness"]; h.IsDefined()) {
    const std::string p = "harness";
    checkKeys(c, h, p, {"enabled", "release_time", "stiffness", "damping", "angular_stiffness", "angular_damping"});
    auto& H = s.harness;
    H.enabled = boolean(c, h, "enabled", p, true);
    H.release_time = number(c, h, "release_time", p, H.release_time, 0.0, kInf, false, true);
    H.stiffness = number(c, h, "stiffness", p, H.stiffness, 0.0);
    H.damping = number(c, h, "damping", p, H.damping, 0.0);
    H.angular_stiffness = number(c, h, "angular_stiffness", p, H.angular_stiffness, 0.0);
    H.angular_damping = number(c, h, "angular_damping", p, H.angular_damping, 0.0);
  }

}

void parseContacts(const Ctx& c, const YAML::Node& root, Scenario& s) {
  if (const YAML::Node ct = root["contacts"]; ct.IsDefined()) {
    checkKeys(c, ct, "contacts", {"frames", "allowed_ground_links"});
    s.contact_frames = names(c, ct, "frames", "contacts");
    s.allowed_ground_links = names(c, ct, "allowed_ground_links", "contacts");
  }

}

void parseDisturbances(const Ctx& c, const YAML::Node& root, Scenario& s) {
  if (const YAML::Node ds = root["disturbances"]; ds.IsDefined()) {
    if (!ds.IsSequence() && !ds.IsNull()) c.fail(ds, "disturbances", "must be a list, got " + typeName(ds));
    for (std::size_t i = 0; ds.IsSequence() && i < ds.size(); ++i) {
      const std::string p = "disturbances." + std::to_string(i);
      const YAML::Node d = ds[i];
      checkKeys(c, d, p, {"link", "point", "force", "torque", "shape", "start", "duration", "ramp"});
      Disturbance dist;
      dist.link = text(c, d, "link", p, "", true);
      dist.point = vec3(c, d, "point", p, dist.point);
      dist.force = vec3(c, d, "force", p, dist.force);
      dist.torque = vec3(c, d, "torque", p, dist.torque);
      dist.shape = shape(c, d, p);
      dist.start = number(c, d, "start", p, 0.0, 0.0);
      if (!d["duration"].IsDefined()) c.fail(d, p + ".duration", "missing (required)");
      dist.duration = number(c, d, "duration", p, 0.0, 0.0, kInf, true);
      dist.ramp = number(c, d, "ramp", p, 0.0, 0.0);
      if (dist.shape == DisturbanceShape::Ramp && 2 * dist.ramp > dist.duration)
        c.fail(d["ramp"], p + ".ramp", "must be <= duration / 2 (" + fmt(dist.duration / 2) + "), got " + fmt(dist.ramp));
      if (dist.shape != DisturbanceShape::Ramp && d["ramp"].IsDefined())
        c.fail(d["ramp"], p + ".ramp", "only applies to shape: ramp");
      s.disturbances.push_back(dist);
    }
  }

}

void parseTermination(const Ctx& c, const YAML::Node& root, Scenario& s) {
  if (const YAML::Node t = root["termination"]; t.IsDefined()) {
    const std::string p = "termination";
    checkKeys(c, t, p, {"min_base_height", "non_foot_contact", "must_stay_in_contact", "end_on_fall"});
    auto& T = s.termination;
    T.min_base_height = number(c, t, "min_base_height", p, T.min_base_height, -kInf, kInf, false, true);
    T.non_foot_contact = boolean(c, t, "non_foot_contact", p, T.non_foot_contact);
    T.end_on_fall = boolean(c, t, "end_on_fall", p, T.end_on_fall);
    if (const YAML::Node m = t["must_stay_in_contact"]; m.IsDefined()) {
      if (!m.IsSequence()) c.fail(m, p + ".must_stay_in_contact", "must be a list of {links, from, to}, got " + typeName(m));
      for (std::size_t i = 0; i < m.size(); ++i) {
        const std::string rp = p + ".must_stay_in_contact." + std::to_string(i);
        checkKeys(c, m[i], rp, {"links", "from", "to"});
        ContactRule r;
        r.links = names(c, m[i], "links", rp);
        if (r.links.empty()) c.fail(m[i], rp + ".links", "must name at least one link");
        r.from = number(c, m[i], "from", rp, 0.0, 0.0);
        r.to = number(c, m[i], "to", rp, kInf, 0.0, kInf, false, true);
        if (!(r.to > r.from)) c.fail(m[i], rp, "must have to > from");
        T.must_stay_in_contact.push_back(r);
      }
    }
  }

}

void parseMetrics(const Ctx& c, const YAML::Node& root, Scenario& s) {
  s.metrics.t1 = s.duration;
  if (const YAML::Node m = root["metrics"]; m.IsDefined()) {
    checkKeys(c, m, "metrics", {"window", "settling_band", "rms_window"});
    window(c, m, "window", "metrics", s.metrics.t0, s.metrics.t1);
    s.metrics.settling_band = number(c, m, "settling_band", "metrics", s.metrics.settling_band, 0.0, kInf, true);
    s.metrics.rms_t0 = s.metrics.t0;
    s.metrics.rms_t1 = s.metrics.t1;
    window(c, m, "rms_window", "metrics", s.metrics.rms_t0, s.metrics.rms_t1);
  } else {
    s.metrics.rms_t1 = s.duration;
  }
  // ".inf" as a window end means "until the end of the run".
  if (std::isinf(s.metrics.t1)) s.metrics.t1 = s.duration;
  if (std::isinf(s.metrics.rms_t1)) s.metrics.rms_t1 = s.duration;

}

}  // namespace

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

std::string Scenario::attributeConfigError(const ControllerConfig& config, const std::string& message) const {
  const std::string prefix = config.path + ": ";
  const std::size_t at = config.path.empty() ? std::string::npos : message.find(prefix);
  if (at == std::string::npos) return message;
  const std::string rest = message.substr(at + prefix.size());
  for (const auto& key : controller_overrides) {
    const bool match = rest.rfind(key, 0) == 0 && (rest.size() == key.size() || rest[key.size()] == ':' ||
                                                   rest[key.size()] == '.' || rest[key.size()] == '[');
    if (match) return message.substr(0, at) + file + ": --set controller." + rest;
  }
  return message;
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

}  // namespace

Scenario parseScenario(const std::string& text_in, const std::string& file, const std::string& base_dir,
                       const std::vector<std::string>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(text_in);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(file + ":" + std::to_string(e.mark.line + 1) + ": invalid YAML: " + e.msg);
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  std::set<std::string> overridden;
  {
    Ctx pre(file, {});
    if (!root.IsMap()) pre.failFile("the scenario must be a YAML map");
    for (const auto& spec : overrides) overridden.insert(applyOverride(pre, root, spec));
  }
  std::vector<std::string> controller_overrides;
  for (const auto& key : overridden)
    if (key.rfind("controller.", 0) == 0) controller_overrides.push_back(key.substr(11));
  const Ctx c(file, overridden);
  Scenario s;
  s.file = file;
  s.name = fs::path(file).stem().string();
  s.controller_overrides = controller_overrides;

  checkKeys(c, root, "",
            {"description", "robot", "controller_config", "controller_configs", "controller", "duration", "initial",
             "harness", "physics", "contacts", "disturbances", "termination", "metrics"});
  s.description = text(c, root, "description", "", "");
  s.robot = resolve(base_dir, text(c, root, "robot", "", "", true));
  s.duration = number(c, root, "duration", "", 5.0, 0.0, 1e6, true);

  // Controller configuration: file, then the scenario's `controller:` map deep-merged over it.
  parseControllerConfig(c, root, s, base_dir);
  // Physics first: the control period bounds other values.
  parsePhysics(c, root, s);
  if (s.duration < s.physics.control_period)
    c.fail(root["duration"], "duration", "must be >= physics.control_period (" + fmt(s.physics.control_period) + "), got " + fmt(s.duration));

  parseInitial(c, root, s);
  parseHarness(c, root, s);
  parseContacts(c, root, s);
  parseDisturbances(c, root, s);
  parseTermination(c, root, s);
  parseMetrics(c, root, s);
  checkScenarioLimits(s, [&](const std::string& key) { return c.where(nodeAt(root, key), key); });

  YAML::Emitter e;
  e << root;
  s.effective_yaml = std::string(e.c_str()) + "\n";
  return s;
}

Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  std::string text, problem;
  if (!readInputFile(path, text, problem)) throw ScenarioError(path + ": cannot read the scenario file: " + problem);
  fs::path dir = fs::path(path).parent_path();
  if (dir.empty()) dir = ".";
  return parseScenario(text, path, dir.string(), overrides);
}

}  // namespace pb::host
