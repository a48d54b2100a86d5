// YAML -> WblcConfig with strict validation (every key known, every value checked).
#include "pushbench/wblc/config.hpp"

#include "pushbench/wblc/task.hpp"

#include <pushbench/sdk/config.hpp>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace pb::wblc {
namespace {

namespace pc = pb::config;

// The SDK's strict reader (pushbench/sdk/config.hpp) under the names this
// parser uses; `n` is the YAML node for shape tests and iteration.
struct Node {
  pc::Value v;
  YAML::Node n;

  explicit Node(const pc::Value& value) : v(value), n(value.node()) {}

  [[noreturn]] void fail(const std::string& what) const { v.fail(what); }
  Node child(const std::string& key) const { return Node(v[key]); }
  Node item(std::size_t i) const { return Node(v[i]); }
  bool has(const std::string& key) const { return v.has(key); }
  void requireMap() const { v.requireMap(); }
  void allowKeys(std::initializer_list<const char*> keys) const { v.allowKeys({keys.begin(), keys.end()}); }
  double number() const { return v.number(); }
  double number(double lo, double hi) const { return v.number(pc::between(lo, hi)); }
  std::string text() const { return v.text(); }
  bool boolean() const { return v.boolean(); }
  std::string oneOf(std::initializer_list<const char*> choices) const { return v.oneOf(choices); }
  Eigen::Vector3d vec3(double lo, double hi) const {
    if (n.IsScalar()) {
      const double v = number(lo, hi);
      return Eigen::Vector3d::Constant(v);
    }
    if (!n.IsSequence() || n.size() != 3) fail("expected a number or a list of 3 numbers");
    Eigen::Vector3d r;
    for (int i = 0; i < 3; ++i) r[i] = item(i).number(lo, hi);
    return r;
  }
  GainSpec gains(double lo, double hi) const {
    GainSpec g;
    if (n.IsScalar()) {
      g.default_value = number(lo, hi);
      return g;
    }
    if (!n.IsMap()) fail("expected a number or a map {default: x, <joint>: y}");
    if (!has("default")) fail("a per-joint gain map needs a 'default'");
    for (const auto& kv : n) {
      // A null or composite key ("{default: 1, , x: 2}") has no joint name to look up.
      if (!kv.first.IsScalar()) fail("a per-joint gain map's keys are joint names");
      const std::string k = kv.first.as<std::string>();
      const double v = child(k).number(lo, hi);
      if (k == "default")
        g.default_value = v;
      else
        g.per_joint[k] = v;
    }
    return g;
  }
};

constexpr double kBig = 1e9;

Eigen::Vector3d positionTarget(const Node& tg) {
  if (!tg.n.IsSequence() || tg.n.size() != 3) tg.fail("expected a position [x, y, z]");
  Eigen::Vector3d p;
  for (int i = 0; i < 3; ++i) p[i] = tg.item(i).number(-1e3, 1e3);
  return p;
}

Eigen::Vector4d quaternionTarget(const Node& tg) {
  if (!tg.n.IsSequence() || tg.n.size() != 4) tg.fail("expected a quaternion [w, x, y, z]");
  Eigen::Vector4d qv;
  for (int i = 0; i < 4; ++i) qv[i] = tg.item(i).number(-1, 1);
  if (std::abs(qv.norm() - 1.0) > 1e-6) tg.fail("quaternion is not unit");
  return qv;
}

// Per-axis gains: a number (every axis) or a list of 3 (a 6-D task: the same 3
// for position and orientation) or, for a 6-D task, a list of 6.
Eigen::Matrix<double, 6, 1> axisGains(const Node& g, int axes) {
  Eigen::Matrix<double, 6, 1> r;
  if (axes == 6 && g.n.IsSequence() && g.n.size() == 6) {
    for (int i = 0; i < 6; ++i) r[i] = g.item(static_cast<std::size_t>(i)).number(0, kBig);
    return r;
  }
  if (axes == 6 && g.n.IsSequence() && g.n.size() != 3) g.fail("expected a number or a list of 3 or 6 numbers");
  const Eigen::Vector3d v = g.vec3(0, kBig);
  r << v, v;
  return r;
}

TaskConfig parseTask(const Node& t) {
  t.allowKeys({"name", "type", "frame", "kp", "kd", "target"});
  TaskConfig c;
  if (!t.has("name")) t.fail("missing 'name'");
  if (!t.has("type")) t.fail("missing 'type'");
  c.name = t.child("name").text();
  c.type = t.child("type").text();
  const TaskKind* kind = findTaskKind(c.type);
  if (!kind) {
    std::string all;
    for (const TaskKind& k : taskKinds()) all += (all.empty() ? "" : " | ") + std::string(k.name);
    t.child("type").fail("'" + c.type + "' is not one of " + all);
  }
  if (kind->needs_frame && !t.has("frame")) t.fail("a " + c.type + " task needs a 'frame'");
  if (!kind->needs_frame && t.has("frame")) t.child("frame").fail("only frame_* tasks take a frame");
  if (kind->needs_frame) c.frame = t.child("frame").text();
  if (kind->gain_axes == 0) {
    if (t.has("kp")) c.posture_kp = t.child("kp").gains(0, kBig);
    if (t.has("kd")) c.posture_kd = t.child("kd").gains(0, kBig);
  } else {
    if (t.has("kp")) c.kp = axisGains(t.child("kp"), kind->gain_axes);
    if (t.has("kd")) c.kd = axisGains(t.child("kd"), kind->gain_axes);
  }
  if (!t.has("target")) return c;
  const Node tg = t.child("target");
  switch (kind->target) {
    case TaskTarget::None:
      if (c.type == "com") tg.fail("the com task's target is set under reference.com");
      tg.fail(c.type + " tasks take no target");
    case TaskTarget::Position:
      c.position_target = positionTarget(tg);
      c.position_from_reset = false;
      break;
    case TaskTarget::Orientation:
      c.orientation_target = quaternionTarget(tg);
      c.orientation_from_reset = false;
      break;
    case TaskTarget::Pose:
      tg.allowKeys({"position", "orientation"});
      if (tg.has("position")) {
        c.position_target = positionTarget(tg.child("position"));
        c.position_from_reset = false;
      }
      if (tg.has("orientation")) {
        c.orientation_target = quaternionTarget(tg.child("orientation"));
        c.orientation_from_reset = false;
      }
      break;
    case TaskTarget::Joints:
      tg.requireMap();
      for (const auto& kv : tg.n) {
        const std::string j = kv.first.as<std::string>();
        c.posture_target[j] = tg.child(j).number(-100, 100);
      }
      break;
  }
  return c;
}

ContactConfig parseContact(const Node& c, const ContactConfig& defaults, bool is_default) {
  if (is_default)
    c.allowKeys({"type", "mu", "f_min", "f_max", "pyramid", "normal", "half_length", "half_width", "center"});
  else
    c.allowKeys({"frame", "type", "mu", "f_min", "f_max", "pyramid", "normal", "half_length", "half_width", "center"});
  ContactConfig r = defaults;
  if (!is_default) {
    if (!c.has("frame")) c.fail("missing 'frame'");
    r.frame = c.child("frame").text();
  }
  if (c.has("type")) r.type = c.child("type").oneOf({"point", "surface"}) == "point" ? ContactType::Point : ContactType::Surface;
  if (c.has("mu")) r.mu = c.child("mu").number(1e-3, 10);
  if (c.has("f_min")) r.f_min = c.child("f_min").number(0, 1e6);
  if (c.has("f_max")) r.f_max = c.child("f_max").number(0, 1e6);
  if (c.has("pyramid"))
    r.pyramid = c.child("pyramid").oneOf({"inscribed", "circumscribed"}) == "inscribed" ? PyramidKind::Inscribed
                                                                                         : PyramidKind::Circumscribed;
  if (c.has("normal")) {
    r.normal = c.child("normal").vec3(-1, 1);
    if (r.normal.norm() < 0.5) c.child("normal").fail("normal must be a unit vector");
    r.normal.normalize();
  }
  if (c.has("half_length")) r.half_length = c.child("half_length").number(0, 10);
  if (c.has("half_width")) r.half_width = c.child("half_width").number(0, 10);
  if (c.has("center")) r.center = c.child("center").vec3(-1, 1);
  if (!is_default) {
    if (r.f_min > r.f_max) c.fail("f_min > f_max");
    if (r.type == ContactType::Surface && (r.half_length <= 0 || r.half_width <= 0))
      c.fail("a surface contact needs half_length > 0 and half_width > 0");
  }
  return r;
}

void parseReference(const Node& r, WblcConfig& cfg) {
  r.allowKeys({"com", "contact_ramps"});
  if (r.has("com")) {
    const Node c = r.child("com");
    c.allowKeys({"xy", "height", "move", "sinusoid"});
    auto& com = cfg.com;
    if (c.has("xy")) {
      const Node xy = c.child("xy");
      if (xy.n.IsScalar()) {
        if (xy.text() != "feet_center") xy.fail("expected 'feet_center' or [x, y]");
        com.xy_feet_center = true;
      } else {
        if (!xy.n.IsSequence() || xy.n.size() != 2) xy.fail("expected 'feet_center' or [x, y]");
        com.xy_feet_center = false;
        com.xy = Eigen::Vector2d(xy.item(0).number(-1e3, 1e3), xy.item(1).number(-1e3, 1e3));
      }
    }
    if (c.has("height")) com.height = c.child("height").number(0.05, 5);
    if (c.has("move")) {
      const Node m = c.child("move");
      m.allowKeys({"start", "duration", "shape"});
      if (m.has("start")) com.move_start = m.child("start").number(0, 1e6);
      if (m.has("duration")) com.move_duration = m.child("duration").number(1e-3, 1e3);
      if (m.has("shape")) com.move_shape = m.child("shape").oneOf({"min_jerk", "cosine"}) == "min_jerk" ? MoveShape::MinJerk : MoveShape::Cosine;
    }
    if (c.has("sinusoid")) {
      const Node s = c.child("sinusoid");
      s.allowKeys({"amplitude", "frequency", "axis", "start"});
      if (s.has("amplitude")) com.sin_amplitude = s.child("amplitude").number(-1, 1);
      if (s.has("frequency")) com.sin_frequency = s.child("frequency").number(0, 100);
      if (s.has("axis")) {
        const std::string a = s.child("axis").oneOf({"x", "y", "z"});
        com.sin_axis = a == "x" ? 0 : (a == "y" ? 1 : 2);
      }
      if (s.has("start")) com.sin_start = s.child("start").number(0, 1e6);
    }
  }
  if (r.has("contact_ramps")) {
    const Node l = r.child("contact_ramps");
    if (!l.n.IsSequence()) l.fail("expected a list");
    for (std::size_t i = 0; i < l.n.size(); ++i) {
      const Node e = l.item(i);
      e.allowKeys({"frames", "start", "duration", "from", "to"});
      ContactRamp ramp;
      if (e.has("frames")) {
        const Node f = e.child("frames");
        if (f.n.IsScalar()) {
          if (f.text() != "all") ramp.frames.push_back(f.text());
        } else {
          if (!f.n.IsSequence()) f.fail("expected 'all' or a list of frame names");
          for (std::size_t k = 0; k < f.n.size(); ++k) ramp.frames.push_back(f.item(k).text());
        }
      }
      if (e.has("start")) ramp.start = e.child("start").number(0, 1e6);
      if (e.has("duration")) ramp.duration = e.child("duration").number(0, 1e6);
      if (e.has("from")) ramp.from = e.child("from").number(0, 1);
      if (e.has("to")) ramp.to = e.child("to").number(0, 1);
      for (const auto& fr : ramp.frames) {
        bool found = false;
        for (const auto& c : cfg.contacts) found = found || c.frame == fr;
        if (!found) e.child("frames").fail("'" + fr + "' is not a configured contact");
      }
      cfg.ramps.push_back(ramp);
    }
  }
}

void parseModel(const Node& m, WblcConfig& cfg) {
  m.allowKeys({"urdf"});
  if (m.has("urdf")) cfg.model_urdf = m.child("urdf").text();
}

void parseJointPd(const Node& j, WblcConfig& cfg) {
  j.allowKeys({"form", "kp", "kd"});
  if (j.has("form")) cfg.pd_form = j.child("form").oneOf({"plain", "mass_weighted"}) == "plain" ? JointPdForm::Plain : JointPdForm::MassWeighted;
  if (j.has("kp")) cfg.kp = j.child("kp").gains(0, kBig);
  if (j.has("kd")) cfg.kd = j.child("kd").gains(0, kBig);
}

void parseQp(const Node& q, WblcConfig& cfg) {
  q.allowKeys({"solver", "max_iterations", "kp_h", "kd_h", "w_qddot", "w_force", "w_force_x", "w_force_y", "w_force_normal",
               "w_contact_acc", "torque_limits", "floating_base_feedforward", "force_reference"});
  if (q.has("solver")) cfg.solver = q.child("solver").oneOf({"goldfarb_idnani", "nlopt_slsqp"});
  if (q.has("max_iterations")) cfg.max_iterations = static_cast<int>(q.child("max_iterations").number(0, 1e6));
  if (q.has("kp_h")) cfg.kp_h = q.child("kp_h").gains(-kBig, kBig);
  if (q.has("kd_h")) cfg.kd_h = q.child("kd_h").gains(-kBig, kBig);
  if (q.has("w_qddot")) cfg.w_qddot = q.child("w_qddot").number(1e-9, kBig);
  if (q.has("w_force")) cfg.w_force = q.child("w_force").number(1e-9, kBig);
  if (q.has("w_force_x")) cfg.w_force_x = q.child("w_force_x").number(1e-9, kBig);
  if (q.has("w_force_y")) cfg.w_force_y = q.child("w_force_y").number(1e-9, kBig);
  if (q.has("floating_base_feedforward")) cfg.floating_base_feedforward = q.child("floating_base_feedforward").boolean();
  if (q.has("force_reference")) cfg.force_reference_com = q.child("force_reference").oneOf({"zero", "com_feedforward"}) == "com_feedforward";
  if (q.has("w_force_normal")) cfg.w_force_normal = q.child("w_force_normal").number(1e-9, kBig);
  if (q.has("w_contact_acc")) cfg.w_contact_acc = q.child("w_contact_acc").number(1e-9, kBig);
  if (q.has("torque_limits")) cfg.torque_limits = q.child("torque_limits").boolean();
}

void parseIk(const Node& k, WblcConfig& cfg) {
  k.allowKeys({"pinv_threshold", "task_feedback"});
  if (k.has("pinv_threshold")) cfg.pinv_threshold = k.child("pinv_threshold").number(0, 1);
  if (k.has("task_feedback")) cfg.task_feedback = k.child("task_feedback").boolean();
}

// After `ik:` (task gains need ik.task_feedback).
void parseTasks(const Node& t, WblcConfig& cfg) {
  if (!t.n.IsSequence() || t.n.size() == 0) t.fail("expected a non-empty list of tasks");
  std::set<std::string> names;
  for (std::size_t i = 0; i < t.n.size(); ++i) {
    cfg.tasks.push_back(parseTask(t.item(i)));
    if (!names.insert(cfg.tasks.back().name).second) t.item(i).child("name").fail("duplicate task name");
    // Gains that would silently do nothing are refused.
    for (const char* g : {"kp", "kd"})
      if (!cfg.task_feedback && t.item(i).has(g))
        t.item(i).child(g).fail("task gains act only with ik.task_feedback: true (eq. 4 has no task feedback)");
  }
}

void parseContacts(const Node& c, WblcConfig& cfg) {
  c.allowKeys({"defaults", "list"});
  ContactConfig defaults;
  if (c.has("defaults")) defaults = parseContact(c.child("defaults"), defaults, true);
  if (!c.has("list")) c.fail("missing 'list'");
  const Node l = c.child("list");
  if (!l.n.IsSequence() || l.n.size() == 0) l.fail("expected a non-empty list of contacts");
  std::set<std::string> frames;
  for (std::size_t i = 0; i < l.n.size(); ++i) {
    cfg.contacts.push_back(parseContact(l.item(i), defaults, false));
    if (!frames.insert(cfg.contacts.back().frame).second) l.item(i).child("frame").fail("duplicate contact frame");
  }
}

// `walking_map:` names a contact, a frame_pose task per foot and the pelvis task: after the tasks and contacts.
void parseWalkingMap(const Node& m, WblcConfig& cfg) {
  m.allowKeys({"contacts", "foot_tasks", "pelvis_task"});
  for (const char* k : {"contacts", "foot_tasks", "pelvis_task"})
    if (!m.has(k)) m.fail(std::string("missing '") + k + "'");
  for (const char* k : {"contacts", "foot_tasks"}) {
    const Node l = m.child(k);
    if (!l.n.IsSequence() || l.n.size() != 2) l.fail("expected [left, right]");
  }
  for (std::size_t s = 0; s < 2; ++s) {
    const Node c = m.child("contacts").item(s), t = m.child("foot_tasks").item(s);
    cfg.walk_contacts[s] = c.text();
    cfg.walk_foot_tasks[s] = t.text();
    bool found = false;
    for (const auto& cc : cfg.contacts) found = found || cc.frame == cfg.walk_contacts[s];
    if (!found) c.fail("'" + cfg.walk_contacts[s] + "' is not a configured contact");
    const TaskConfig* tc = nullptr;
    for (const auto& tt : cfg.tasks)
      if (tt.name == cfg.walk_foot_tasks[s]) tc = &tt;
    if (!tc || tc->type != "frame_pose") t.fail("'" + cfg.walk_foot_tasks[s] + "' is not a frame_pose task");
  }
  cfg.walk_pelvis_task = m.child("pelvis_task").text();
  const TaskConfig* pc = nullptr;
  for (const auto& tt : cfg.tasks)
    if (tt.name == cfg.walk_pelvis_task) pc = &tt;
  if (!pc || pc->type != "base_orientation")
    m.child("pelvis_task").fail("'" + cfg.walk_pelvis_task + "' is not a base_orientation task");
}

// `walking:` (pb_locomotion reads it) with its `walking_map:`; walking needs a CoM task.
void parseWalking(const Node& r, const pc::Source& source, WblcConfig& cfg) {
  cfg.walking = true;
  try {
    cfg.walk = pb::locomotion::parseWalkingConfig(r.child("walking").n, source);
  } catch (const pb::locomotion::WalkingConfigError& e) {
    throw ConfigError(e.what());
  }
  parseWalkingMap(r.child("walking_map"), cfg);
  bool com = false;
  for (const auto& tt : cfg.tasks) com = com || tt.type == "com";
  if (!com) r.child("tasks").fail("walking needs a com task");
}

// One reader per top-level section, in an order where each finds what it refers to.
WblcConfig parseDocument(const std::string& yaml_text, const pc::Source& src, const std::set<std::string>& plugin_keys) {
  WblcConfig cfg;
  cfg.source = src.file();
  cfg.origins = src.origins();
  const YAML::Node root = pc::parse(yaml_text, src.file());
  const Node r(pc::Value(root, "", src));
  std::set<std::string> allowed = {"model", "joint_pd", "qp", "ik", "tasks", "contacts", "reference", "walking", "walking_map"};
  allowed.insert(plugin_keys.begin(), plugin_keys.end());
  r.v.allowKeys(allowed);

  if (r.has("model")) parseModel(r.child("model"), cfg);
  cfg.kp.default_value = 100.0;
  cfg.kd.default_value = 20.0;
  if (r.has("joint_pd")) parseJointPd(r.child("joint_pd"), cfg);
  cfg.kp_h.default_value = 150.0;
  cfg.kd_h.default_value = 10.0;
  if (r.has("qp")) parseQp(r.child("qp"), cfg);
  if (r.has("ik")) parseIk(r.child("ik"), cfg);
  if (!r.has("tasks")) r.fail("missing 'tasks'");
  parseTasks(r.child("tasks"), cfg);
  if (!r.has("contacts")) r.fail("missing 'contacts'");
  parseContacts(r.child("contacts"), cfg);
  if (r.has("reference")) parseReference(r.child("reference"), cfg);
  if (r.has("walking") != r.has("walking_map")) r.fail("'walking' and 'walking_map' go together");
  if (r.has("walking")) parseWalking(r, src, cfg);
  return cfg;
}

}  // namespace

pc::Source WblcConfig::places() const { return pc::Source::composed(source, origins); }

WblcConfig parseConfig(const std::string& yaml_text, const std::string& source, const std::set<std::string>& plugin_keys) {
  // The text was composed and re-emitted: its lines are not the file's, and no origins came with it.
  return parseConfig(yaml_text, pc::Source::composed(source, {}), plugin_keys);
}

WblcConfig parseConfig(const std::string& yaml_text, const pc::Source& source, const std::set<std::string>& plugin_keys) {
  try {
    return parseDocument(yaml_text, source, plugin_keys);
  } catch (const pc::ConfigError& e) {
    throw ConfigError(e.what());
  }
}

WblcConfig loadConfigFile(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw ConfigError(path + ": (file): cannot open");
  std::stringstream ss;
  ss << f.rdbuf();
  return parseConfig(ss.str(), path);
}

Eigen::VectorXd resolveGains(const GainSpec& g, const std::vector<std::string>& joint_names, const std::string& source,
                             const std::string& key) {
  return resolveGains(g, joint_names, pc::Source::composed(source, {}), key);
}

Eigen::VectorXd resolveGains(const GainSpec& g, const std::vector<std::string>& joint_names, const pc::Source& source,
                             const std::string& key) {
  Eigen::VectorXd v = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(joint_names.size()), g.default_value);
  for (const auto& [name, value] : g.per_joint) {
    bool found = false;
    for (std::size_t i = 0; i < joint_names.size(); ++i)
      if (joint_names[i] == name) {
        v[static_cast<Eigen::Index>(i)] = value;
        found = true;
      }
    if (!found) throw ConfigError(source.at(key + "." + name) + ": not a joint of the model");
  }
  return v;
}

}  // namespace pb::wblc
