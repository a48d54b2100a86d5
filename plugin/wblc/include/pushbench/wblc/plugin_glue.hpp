// Turn a C++ controller class into a pb_controller_api table (controller_abi.h).
//
// The glue owns everything at the ABI boundary so a plugin is a few lines:
//   - catches every exception (create -> NULL + message; reset/step -> PB_ERROR
//     + last_error);
//   - maps joints host <-> model by name (the host's order is the URDF document
//     order; the model's is depth-first), once in create();
//   - converts the ABI state (base twist in WORLD axes) into the model's
//     RobotInput (q = [p, quat wxyz, joints], v = [R^T v_world, R^T w_world, qd]);
//   - owns the telemetry name array; values point into the controller's buffer.
//
// The Controller type must provide
//   explicit Controller(const pb::wblc::CreateContext&);
//   const pb::model::Model& model() const;
//   void reset(const pb::wblc::RobotInput&);
//   bool step(const pb::wblc::RobotInput&, double* tau_model_order);  // false = degraded (still a valid command)
//   const pb::wblc::Telemetry& telemetry() const;                     // fixed after construction
//
//   // in the plugin .cpp:
//   PB_WBLC_DEFINE_PLUGIN(MyController, "wblc_fixed", "1.0.0", "one line")
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "pushbench/controller_abi.h"
#include "pushbench/wblc/wblc.hpp"

namespace pb::wblc {

// create() inputs as C++ values.
struct CreateContext {
  std::string urdf_text, urdf_path;
  std::vector<std::string> joint_names;     // host order
  std::vector<std::string> contact_frames;  // scenario contacts
  Eigen::Vector3d gravity = Eigen::Vector3d(0, 0, -9.81);
  double control_period = 1e-3;
  std::string config_text, config_path;
};

// ABI state (world-frame base twist, host joint order) -> model RobotInput
// (q = [p, quat wxyz, joints], v = [R^T v_world, R^T w_world, qd], model order).
// host_to_model[i] is the model index of host joint i. Does not allocate.
inline void stateToInput(const pb_state& s, const std::vector<int>& host_to_model, RobotInput& in) {
  in.time = s.time;
  Eigen::Quaterniond qb(s.base_orientation[0], s.base_orientation[1], s.base_orientation[2], s.base_orientation[3]);
  const double norm = qb.norm();
  if (!(norm > 0.5 && norm < 1.5)) throw std::invalid_argument("plugin: state: base_orientation is not a unit quaternion");
  qb.normalize();
  const Eigen::Matrix3d R = qb.toRotationMatrix();
  const Eigen::Map<const Eigen::Vector3d> vw(s.base_linear_velocity), ww(s.base_angular_velocity);
  in.q.head<3>() = Eigen::Map<const Eigen::Vector3d>(s.base_position);
  in.q[3] = qb.w();
  in.q[4] = qb.x();
  in.q[5] = qb.y();
  in.q[6] = qb.z();
  in.v.head<3>().noalias() = R.transpose() * vw;
  in.v.segment<3>(3).noalias() = R.transpose() * ww;
  for (std::size_t i = 0; i < host_to_model.size(); ++i) {
    const int m = host_to_model[i];
    in.q[7 + m] = s.q[i];
    in.v[6 + m] = s.qd[i];
  }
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
  std::vector<int> host_to_model;   // host joint i -> model joint index
  RobotInput in;
  Eigen::VectorXd tau_model;
  std::vector<const char*> tel_names;
  std::string last_error;
  uint32_t nj = 0;

  void fill(const pb_state* s) {
    if (!s) throw std::invalid_argument("plugin: state: null pointer");
    if (s->num_joints != nj) throw std::invalid_argument("plugin: state: num_joints " + std::to_string(s->num_joints) + ", expected " + std::to_string(nj));
    stateToInput(*s, host_to_model, in);
  }
};

}  // namespace glue_detail

template <class Controller>
struct PluginGlue {
  using Inst = glue_detail::Instance<Controller>;

  static pb_controller* create(const pb_create_info* info, char* error, uint32_t error_capacity) {
    try {
      if (!info || !info->robot) throw std::invalid_argument("plugin: create: null create info");
      const pb_robot_description* r = info->robot;
      CreateContext ctx;
      if (r->urdf_text) ctx.urdf_text.assign(r->urdf_text, r->urdf_length);
      if (r->urdf_path) ctx.urdf_path = r->urdf_path;
      for (uint32_t i = 0; i < r->num_joints; ++i) ctx.joint_names.emplace_back(r->joint_names[i]);
      for (uint32_t i = 0; i < r->num_contacts; ++i) ctx.contact_frames.emplace_back(r->contact_frames[i]);
      ctx.gravity = Eigen::Vector3d(r->gravity[0], r->gravity[1], r->gravity[2]);
      ctx.control_period = info->control_period;
      if (info->config_text) ctx.config_text.assign(info->config_text, info->config_length);
      if (info->config_path) ctx.config_path = info->config_path;

      auto inst = std::make_unique<Inst>();
      inst->ctrl = std::make_unique<Controller>(ctx);
      const pb::model::Model& m = inst->ctrl->model();
      if (static_cast<int>(ctx.joint_names.size()) != m.nj)
        throw std::invalid_argument(ctx.urdf_path + ": joints: the host has " + std::to_string(ctx.joint_names.size()) +
                                    " actuated joints, the controller model " + std::to_string(m.nj));
      inst->nj = r->num_joints;
      std::vector<int> seen(static_cast<std::size_t>(m.nj), 0);
      for (const auto& name : ctx.joint_names) {
        const int j = m.jointId(name);
        if (j < 0) throw std::invalid_argument(ctx.urdf_path + ": joint '" + name + "': not in the controller model");
        if (seen[static_cast<std::size_t>(j)]++) throw std::invalid_argument(ctx.urdf_path + ": joint '" + name + "': listed twice");
        inst->host_to_model.push_back(j);
      }
      inst->in.q = m.neutral();
      inst->in.v = Eigen::VectorXd::Zero(m.nv);
      inst->tau_model = Eigen::VectorXd::Zero(m.nj);
      for (const auto& n : inst->ctrl->telemetry().names()) inst->tel_names.push_back(n.c_str());
      return reinterpret_cast<pb_controller*>(inst.release());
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
      inst->fill(s);
      inst->ctrl->reset(inst->in);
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
      inst->fill(s);
      inst->ctrl->step(inst->in, inst->tau_model.data());  // a failed QP still yields a safe command
      for (uint32_t i = 0; i < inst->nj; ++i) cmd->tau[i] = inst->tau_model[inst->host_to_model[i]];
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
    out->values = inst->ctrl->telemetry().values().data();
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

// A Controller wrapping a Wblc built from the create context (wblc_fixed uses it as is).
class WblcController {
 public:
  explicit WblcController(const CreateContext& ctx)
      : wblc_(makeWblc(ctx.config_text, ctx.config_path, ctx.urdf_text, ctx.urdf_path, ctx.gravity, ctx.control_period)) {}
  const pb::model::Model& model() const { return wblc_->model(); }
  void reset(const RobotInput& in) { wblc_->reset(in); }
  bool step(const RobotInput& in, double* tau) { return wblc_->step(in, tau); }
  const Telemetry& telemetry() const { return wblc_->telemetry(); }
  Wblc& wblc() { return *wblc_; }

 private:
  std::unique_ptr<Wblc> wblc_;
};

}  // namespace pb::wblc

// Defines the plugin's one exported symbol for Controller.
#define PB_WBLC_DEFINE_PLUGIN(Controller, NAME, VERSION, DESCRIPTION)                                  \
  extern "C" PB_EXPORT const pb_controller_api* pushbench_controller_entry(void) {                    \
    static const pb_controller_api api = ::pb::wblc::PluginGlue<Controller>::table(NAME, VERSION, DESCRIPTION); \
    return &api;                                                                                      \
  }
