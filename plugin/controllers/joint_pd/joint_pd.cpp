// joint_pd — the reference controller plugin, and the template for writing your own.
//
//   tau_i = kp_i * (q_target_i - q_i) - kd_i * qd_i
//
// A joint-space PD to a fixed posture (no gravity feed-forward): enough to hold
// a hanging robot in its pose, and with kp = kd = 0 a "zero torque" controller.
//
// How to write a plugin (docs/abi.md has the full contract):
//   1. include only <pushbench/controller_abi.h> from pushbench;
//   2. define your controller object (anything: it is opaque to the host);
//   3. implement create/reset/step/destroy/last_error/telemetry with C linkage
//      semantics: no exception may leave them (catch everything in create);
//   4. fill one static `pb_controller_api` table and return it from the one
//      exported symbol, pushbench_controller_entry();
//   5. build it with pushbench_add_controller(NAME sources...) from the SDK
//      (find_package(pushbench)), which sets hidden visibility and names the
//      file NAME.so.
// Rules this file follows, and so should yours:
//   - allocate in create() only; step() touches preallocated buffers;
//   - never keep a pointer into pb_state / pb_command after the call returns;
//   - map the host's joint order (robot->joint_names) onto yours by name;
//   - report errors as one line "FILE: PLACE: PROBLEM" (config path first).
#include <pushbench/controller_abi.h>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

// The controller object: everything step() needs, sized in create().
struct JointPd {
  std::vector<double> kp, kd, target;  // [num_joints], host joint order
  // Telemetry: names are fixed after create(); values are rewritten by step().
  std::vector<std::string> channel_storage;
  std::vector<const char*> channel_names;
  std::vector<double> channel_values;  // pd.err.<joint> = q_target - q
  char error[256] = "";                // last_error() text; a fixed buffer, so step() can set it
};

// Configuration errors carry the config file and the key, like the host's.
[[noreturn]] void fail(const std::string& file, const std::string& place, const std::string& problem) {
  throw std::runtime_error((file.empty() ? std::string("joint_pd config") : file) + ": " + place + ": " + problem);
}

double number(const YAML::Node& n, const std::string& file, const std::string& place) {
  double v = 0;
  try {
    if (!n.IsScalar()) throw YAML::Exception(YAML::Mark(), "");
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(file, place, "must be a number");
  }
  if (!std::isfinite(v)) fail(file, place, "must be finite");
  return v;
}

// `kp: 100` (every joint) or `kp: {lKnee: 100, ...}` (missing joints: `fallback`).
std::vector<double> perJoint(const YAML::Node& n, const std::string& key, const std::vector<std::string>& joints,
                             double fallback, bool non_negative, const std::string& file) {
  std::vector<double> out(joints.size(), fallback);
  if (!n.IsDefined() || n.IsNull()) return out;
  if (n.IsScalar()) {
    const double v = number(n, file, key);
    if (non_negative && v < 0) fail(file, key, "must be >= 0");
    out.assign(joints.size(), v);
    return out;
  }
  if (!n.IsMap()) fail(file, key, "must be a number or a map joint: number");
  for (const auto& kv : n) {
    const std::string name = kv.first.as<std::string>();
    std::size_t i = 0;
    while (i < joints.size() && joints[i] != name) ++i;
    if (i == joints.size()) fail(file, key + "." + name, "no joint '" + name + "' in the robot");
    out[i] = number(kv.second, file, key + "." + name);
    if (non_negative && out[i] < 0) fail(file, key + "." + name, "must be >= 0");
  }
  return out;
}

pb_controller* create(const pb_create_info* info, char* error, uint32_t error_capacity) {
  // Nothing may throw across the ABI: catch everything and report it as text.
  try {
    if (info == nullptr || info->robot == nullptr) throw std::runtime_error("joint_pd: create: no robot description");
    const pb_robot_description& robot = *info->robot;
    std::vector<std::string> joints;
    for (uint32_t i = 0; i < robot.num_joints; ++i) joints.emplace_back(robot.joint_names[i]);
    const std::string file = info->config_path ? info->config_path : "";
    const std::string text = info->config_text ? std::string(info->config_text, info->config_length) : "";

    YAML::Node config(YAML::NodeType::Map);
    try {
      if (!text.empty()) config = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      fail(file, "line " + std::to_string(e.mark.line + 1), "invalid YAML: " + e.msg);
    }
    if (config.IsNull()) config = YAML::Node(YAML::NodeType::Map);
    if (!config.IsMap()) fail(file, "(top level)", "must be a map");
    // Reject unknown keys: a misspelt "kd" must not silently become 0.
    const std::set<std::string> known = {"kp", "kd", "target"};
    for (const auto& kv : config)
      if (!known.count(kv.first.as<std::string>()))
        fail(file, kv.first.as<std::string>(), "unknown key (allowed: kd, kp, target)");

    auto* c = new JointPd();
    try {
      c->kp = perJoint(config["kp"], "kp", joints, 0.0, true, file);
      c->kd = perJoint(config["kd"], "kd", joints, 0.0, true, file);
      c->target = perJoint(config["target"], "target", joints, 0.0, false, file);
    } catch (...) {
      delete c;
      throw;
    }
    // Telemetry channels, one per joint. The name strings live in
    // channel_storage; channel_names points into it (never reallocated again).
    for (const auto& j : joints) c->channel_storage.push_back("pd.err." + j);
    for (const auto& s : c->channel_storage) c->channel_names.push_back(s.c_str());
    c->channel_values.assign(joints.size(), 0.0);
    return reinterpret_cast<pb_controller*>(c);
  } catch (const std::exception& e) {
    if (error && error_capacity > 0) std::snprintf(error, error_capacity, "%s", e.what());
  } catch (...) {
    if (error && error_capacity > 0) std::snprintf(error, error_capacity, "joint_pd: create: unknown error");
  }
  return nullptr;
}

JointPd* self(pb_controller* c) { return reinterpret_cast<JointPd*>(c); }
const JointPd* self(const pb_controller* c) { return reinterpret_cast<const JointPd*>(c); }

int32_t reset(pb_controller* controller, const pb_state* state) {
  JointPd* c = self(controller);
  if (state->num_joints != c->kp.size()) {
    std::snprintf(c->error, sizeof c->error, "joint_pd: reset: state has %u joints, expected %zu",
                  static_cast<unsigned>(state->num_joints), c->kp.size());
    return PB_ERROR;
  }
  c->error[0] = '\0';
  return PB_OK;
}

// The hot path: no allocation, no exceptions, only preallocated buffers.
int32_t step(pb_controller* controller, const pb_state* state, pb_command* command) {
  JointPd* c = self(controller);
  const uint32_t n = static_cast<uint32_t>(c->kp.size());
  if (state->num_joints != n || command->num_joints != n) {
    std::snprintf(c->error, sizeof c->error, "joint_pd: step: joint count changed");
    return PB_ERROR;
  }
  for (uint32_t i = 0; i < n; ++i) {
    const double err = c->target[i] - state->q[i];
    command->tau[i] = c->kp[i] * err - c->kd[i] * state->qd[i];
    c->channel_values[i] = err;
  }
  return PB_OK;
}

void destroy(pb_controller* controller) { delete self(controller); }  // NULL is fine for delete

const char* lastError(const pb_controller* controller) { return controller ? self(controller)->error : ""; }

int32_t telemetry(const pb_controller* controller, pb_telemetry* out) {
  const JointPd* c = self(controller);
  out->count = static_cast<uint32_t>(c->channel_names.size());
  out->names = c->channel_names.data();
  out->values = c->channel_values.data();
  return PB_OK;
}

// The table: filled at compile time, lives for the whole process.
const pb_controller_api kApi = {
    sizeof(pb_controller_api),                            // struct_size
    PB_ABI_MAJOR,                                         // abi_major
    PB_ABI_MINOR,                                         // abi_minor
    "joint_pd",                                           // name
    "1.0.0",                                              // version
    "joint-space PD to a configured posture (reference plugin)",  // description
    create, reset, step, destroy, lastError, telemetry};

}  // namespace

// The one exported symbol (PB_EXPORT = default visibility; everything else is hidden).
extern "C" PB_EXPORT const pb_controller_api* pushbench_controller_entry(void) { return &kApi; }
