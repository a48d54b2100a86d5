// Turn a C++ controller class into a pb_controller_api table (controller_abi.h).
//
// The glue owns everything at the ABI boundary, so a plugin is its class plus
// one PB_DEFINE_PLUGIN line:
//   - create() inputs arrive as C++ values (CreateContext), copied: nothing of
//     pb_create_info is kept after create returns;
//   - every exception is caught: create -> NULL + the message (a
//     pb::config::ConfigError also sets pb_create_info.config_refused: the host
//     reports a refused configuration as bad input); reset/step -> PB_ERROR +
//     last_error();
//   - state and command sizes are checked against the robot's joint count;
//   - the telemetry name array is owned here, the values point into the class.
//
// The Controller type must provide
//   explicit Controller(const pb::sdk::CreateContext&);        // may throw: create fails with what()
//   void reset(const pb_state&);                                // may throw
//   void step(const pb_state&, double* tau);                    // host joint order; may throw; must not allocate
//   const std::vector<std::string>& telemetryNames() const;     // fixed after construction
//   const double* telemetryValues() const;                      // [telemetryNames().size()], valid until destruction
//
//   // in the plugin .cpp:
//   PB_DEFINE_PLUGIN(MyController, "my_controller", "1.0.0", "one line")
#pragma once

#include <array>
#include <cstring>
#include <exception>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "pushbench/controller_abi.h"
#include "pushbench/sdk/config_error.hpp"

namespace pb::sdk {

// create() inputs as C++ values.
struct CreateContext {
  std::string urdf_text, urdf_path;
  std::vector<std::string> joint_names;     // host order: q, qd, tau use it
  std::vector<std::string> contact_frames;  // the scenario's contact frames
  std::array<double, 3> gravity = {0, 0, -9.81};  // [m/s^2] world frame
  double control_period = 1e-3;                   // [s]
  std::string config_text, config_path;           // composed by the host; path for messages and relative paths
  // Where each dotted key of config_text came from (pb_create_info.config_origins; empty from a
  // host before minor 2): hand it to pb::config::Source::composed so messages name that place.
  std::map<std::string, std::string> config_origins;
  // The ABI the host announced (pb_create_info.host_abi_*, minor 1); 0.0 from a host that announces none.
  uint32_t host_abi_major = 0, host_abi_minor = 0;
  // Whether the host hands pb_state.contact_wrench (minor 2): a controller that needs it refuses otherwise.
  bool hostMeasuresContactWrench() const { return host_abi_major == PB_ABI_MAJOR && host_abi_minor >= 2; }
};

// pb_create_info -> CreateContext. Throws std::invalid_argument on a null pointer.
inline CreateContext createContext(const pb_create_info* info) {
  if (!info || !info->robot) throw std::invalid_argument("plugin: create: null create info");
  const pb_robot_description* r = info->robot;
  CreateContext ctx;
  if (r->urdf_text) ctx.urdf_text.assign(r->urdf_text, r->urdf_length);
  if (r->urdf_path) ctx.urdf_path = r->urdf_path;
  for (uint32_t i = 0; i < r->num_joints; ++i) ctx.joint_names.emplace_back(r->joint_names[i]);
  for (uint32_t i = 0; i < r->num_contacts; ++i) ctx.contact_frames.emplace_back(r->contact_frames[i]);
  for (int i = 0; i < 3; ++i) ctx.gravity[i] = r->gravity[i];
  ctx.control_period = info->control_period;
  if (info->config_text) ctx.config_text.assign(info->config_text, info->config_length);
  if (info->config_path) ctx.config_path = info->config_path;
  if (PB_HAS_FIELD(info, pb_create_info, config_origins) && info->config_origin_keys && info->config_origins)
    for (uint32_t i = 0; i < info->num_config_origins; ++i)
      if (info->config_origin_keys[i] && info->config_origins[i])
        ctx.config_origins[info->config_origin_keys[i]] = info->config_origins[i];
  if (PB_HAS_FIELD(info, pb_create_info, host_abi_minor)) {
    ctx.host_abi_major = info->host_abi_major;
    ctx.host_abi_minor = info->host_abi_minor;
  }
  return ctx;
}

namespace glue_detail {

inline void copyError(const char* msg, char* error, uint32_t cap) {
  if (!error || cap == 0) return;
  std::strncpy(error, msg, cap - 1);
  error[cap - 1] = '\0';
}

template <class Controller>
struct Instance {
  std::unique_ptr<Controller> ctrl;
  std::vector<const char*> tel_names;
  std::string last_error;
  uint32_t nj = 0;

  void check(const pb_state* s) const {
    if (!s) throw std::invalid_argument("plugin: state: null pointer");
    if (s->num_joints != nj)
      throw std::invalid_argument("plugin: state: num_joints " + std::to_string(s->num_joints) + ", expected " + std::to_string(nj));
  }
};

}  // namespace glue_detail

template <class Controller>
struct PluginGlue {
  using Inst = glue_detail::Instance<Controller>;

  static pb_controller* create(const pb_create_info* info, char* error, uint32_t error_capacity) {
    try {
      const CreateContext ctx = createContext(info);
      auto inst = std::make_unique<Inst>();
      inst->ctrl = std::make_unique<Controller>(ctx);
      inst->nj = static_cast<uint32_t>(ctx.joint_names.size());
      for (const auto& n : inst->ctrl->telemetryNames()) inst->tel_names.push_back(n.c_str());
      return reinterpret_cast<pb_controller*>(inst.release());
    } catch (const pb::config::ConfigError& e) {
      glue_detail::copyError(e.what(), error, error_capacity);
      if (info && PB_HAS_FIELD(info, pb_create_info, config_refused) && info->config_refused) *info->config_refused = 1;
    } catch (const std::exception& e) {
      glue_detail::copyError(e.what(), error, error_capacity);
    } catch (...) {
      glue_detail::copyError("plugin: create: unknown exception", error, error_capacity);
    }
    return nullptr;
  }

  static int32_t reset(pb_controller* c, const pb_state* s) {
    Inst* inst = reinterpret_cast<Inst*>(c);
    if (!inst) return PB_ERROR;
    try {
      inst->check(s);
      inst->ctrl->reset(*s);
      inst->last_error.clear();
      return PB_OK;
    } catch (const std::exception& e) {
      inst->last_error = e.what();
    } catch (...) {
      inst->last_error = "plugin: reset: unknown exception";
    }
    return PB_ERROR;
  }

  static int32_t step(pb_controller* c, const pb_state* s, pb_command* cmd) {
    Inst* inst = reinterpret_cast<Inst*>(c);
    if (!inst) return PB_ERROR;
    try {
      if (!cmd || !cmd->tau || cmd->num_joints != inst->nj) throw std::invalid_argument("plugin: step: bad command buffer");
      inst->check(s);
      inst->ctrl->step(*s, cmd->tau);
      return PB_OK;
    } catch (const std::exception& e) {
      inst->last_error = e.what();
    } catch (...) {
      inst->last_error = "plugin: step: unknown exception";
    }
    return PB_ERROR;
  }

  static void destroy(pb_controller* c) { delete reinterpret_cast<Inst*>(c); }

  static const char* lastError(const pb_controller* c) {
    const Inst* inst = reinterpret_cast<const Inst*>(c);
    return inst ? inst->last_error.c_str() : "";
  }

  static int32_t telemetry(const pb_controller* c, pb_telemetry* out) {
    const Inst* inst = reinterpret_cast<const Inst*>(c);
    if (!inst || !out) return PB_ERROR;
    out->count = static_cast<uint32_t>(inst->tel_names.size());
    out->names = inst->tel_names.data();
    out->values = inst->ctrl->telemetryValues();
    return PB_OK;
  }

  static pb_controller_api table(const char* name, const char* version, const char* description) {
    pb_controller_api api{};
    api.struct_size = sizeof(pb_controller_api);
    api.abi_major = PB_ABI_MAJOR;
    api.abi_minor = PB_ABI_MINOR;
    api.name = name;
    api.version = version;
    api.description = description;
    api.create = &create;
    api.reset = &reset;
    api.step = &step;
    api.destroy = &destroy;
    api.last_error = &lastError;
    api.telemetry = &telemetry;
    return api;
  }
};

}  // namespace pb::sdk

// Defines the plugin's one exported symbol for Controller.
#define PB_DEFINE_PLUGIN(Controller, NAME, VERSION, DESCRIPTION)                                        \
  extern "C" PB_EXPORT const pb_controller_api* pushbench_controller_entry(void) {                    \
    static const pb_controller_api api = ::pb::sdk::PluginGlue<Controller>::table(NAME, VERSION, DESCRIPTION); \
    return &api;                                                                                      \
  }
