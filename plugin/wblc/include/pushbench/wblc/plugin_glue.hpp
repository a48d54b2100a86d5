// A WBLC controller (model joint order, RobotInput) behind the SDK's generic
// plugin glue (pushbench/sdk/plugin_glue.hpp).
//
// ModelOrderAdapter<Controller> does what is specific to a model-based controller:
//   - maps joints host <-> model by name (the host's order is the URDF document
//     order; the model's is depth-first), once in create();
//   - converts the ABI state (base twist in WORLD axes) into the model's
//     RobotInput (q = [p, quat wxyz, joints], v = [R^T v_world, R^T w_world, qd];
//     the measured contact wrenches of ABI minor 2, by model frame);
//   - refuses, in create(), a host that does not measure the contact wrenches a
//     Wblc needs (Wblc::framesNeedingWrench(), e.g. `walking.touchdown: force`);
//   - gives the controller's telemetry buffers to the glue.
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
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "pushbench/sdk/plugin_glue.hpp"
#include "pushbench/wblc/wblc.hpp"

namespace pb::wblc {

using CreateContext = pb::sdk::CreateContext;

inline Eigen::Vector3d gravityOf(const CreateContext& ctx) { return Eigen::Vector3d(ctx.gravity.data()); }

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

// pb_state.contact_wrench (ABI minor 2) into in.wrenches, sized by the adapter; a state
// without it (an older host's, or none measured) leaves in.wrenches_measured false.
inline void wrenchesToInput(const pb_state& s, RobotInput& in) {
  in.wrenches_measured = PB_HAS_FIELD(&s, pb_state, contact_wrench) && s.contact_wrench != nullptr &&
                         s.num_contact_wrenches == in.wrenches.size() && !in.wrenches.empty();
  if (!in.wrenches_measured) return;
  for (std::size_t i = 0; i < in.wrenches.size(); ++i)
    in.wrenches[i].wrench = Eigen::Map<const Eigen::Matrix<double, 6, 1>>(s.contact_wrench + 6 * i);
}

// A create() error unless the host measures the wrench of every frame `wblc` needs one of.
inline void requireContactWrenches(const Wblc& wblc, const CreateContext& ctx) {
  for (const std::string& f : wblc.framesNeedingWrench()) {
    if (!ctx.hostMeasuresContactWrench())
      throw std::invalid_argument((ctx.config_path.empty() ? std::string("controller") : ctx.config_path) + ": walking.touchdown: force needs the measured contact wrenches of ABI " +
                                  std::to_string(PB_ABI_MAJOR) + ".2; the host speaks " + std::to_string(ctx.host_abi_major) +
                                  "." + std::to_string(ctx.host_abi_minor));
    bool found = false;
    for (const std::string& c : ctx.contact_frames) found = found || c == f;
    if (!found)
      throw std::invalid_argument((ctx.config_path.empty() ? std::string("controller") : ctx.config_path) + ": walking.touchdown: force needs the wrench of '" + f +
                                  "', which is not among the scenario's contacts.frames");
  }
}

namespace glue_detail {
template <class C, class = void>
struct HasWblc : std::false_type {};
template <class C>
struct HasWblc<C, std::void_t<decltype(std::declval<C&>().wblc())>> : std::true_type {};
}  // namespace glue_detail

template <class Controller>
class ModelOrderAdapter {
 public:
  explicit ModelOrderAdapter(const CreateContext& ctx) : ctrl_(std::make_unique<Controller>(ctx)) {
    const pb::model::Model& m = ctrl_->model();
    if (static_cast<int>(ctx.joint_names.size()) != m.nj)
      throw std::invalid_argument(ctx.urdf_path + ": joints: the host has " + std::to_string(ctx.joint_names.size()) +
                                  " actuated joints, the controller model " + std::to_string(m.nj));
    std::vector<int> seen(static_cast<std::size_t>(m.nj), 0);
    for (const auto& name : ctx.joint_names) {
      const int j = m.jointId(name);
      if (j < 0) throw std::invalid_argument(ctx.urdf_path + ": joint '" + name + "': not in the controller model");
      if (seen[static_cast<std::size_t>(j)]++) throw std::invalid_argument(ctx.urdf_path + ": joint '" + name + "': listed twice");
      host_to_model_.push_back(j);
    }
    in_.q = m.neutral();
    in_.v = Eigen::VectorXd::Zero(m.nv);
    in_.wrenches.resize(ctx.contact_frames.size());
    for (std::size_t i = 0; i < ctx.contact_frames.size(); ++i) in_.wrenches[i].frame = m.frameId(ctx.contact_frames[i]);
    // A controller without wblc() is still checked, at reset (Wblc::reset).
    if constexpr (glue_detail::HasWblc<Controller>::value) requireContactWrenches(ctrl_->wblc(), ctx);
    tau_model_ = Eigen::VectorXd::Zero(m.nj);
  }

  void reset(const pb_state& s) {
    stateToInput(s, host_to_model_, in_);
    wrenchesToInput(s, in_);
    ctrl_->reset(in_);
  }

  void step(const pb_state& s, double* tau) {
    stateToInput(s, host_to_model_, in_);
    wrenchesToInput(s, in_);
    ctrl_->step(in_, tau_model_.data());  // a failed QP still yields a safe command
    for (std::size_t i = 0; i < host_to_model_.size(); ++i) tau[i] = tau_model_[host_to_model_[i]];
  }

  const std::vector<std::string>& telemetryNames() const { return ctrl_->telemetry().names(); }
  const double* telemetryValues() const { return ctrl_->telemetry().values().data(); }
  Controller& controller() { return *ctrl_; }

 private:
  std::unique_ptr<Controller> ctrl_;
  std::vector<int> host_to_model_;  // host joint i -> model joint index
  RobotInput in_;
  Eigen::VectorXd tau_model_;
};

template <class Controller>
using PluginGlue = pb::sdk::PluginGlue<ModelOrderAdapter<Controller>>;

// A Controller wrapping a Wblc built from the create context (wblc_fixed uses it as is).
class WblcController {
 public:
  explicit WblcController(const CreateContext& ctx)
      : wblc_(makeWblc(ctx.config_text, ctx.config_path, ctx.urdf_text, ctx.urdf_path, gravityOf(ctx), ctx.control_period,
                       {}, ctx.config_origins)) {}
  const pb::model::Model& model() const { return wblc_->model(); }
  void reset(const RobotInput& in) { wblc_->reset(in); }
  bool step(const RobotInput& in, double* tau) { return wblc_->step(in, tau); }
  const Telemetry& telemetry() const { return wblc_->telemetry(); }
  Wblc& wblc() { return *wblc_; }

 private:
  std::unique_ptr<Wblc> wblc_;
};

}  // namespace pb::wblc

// Defines the plugin's one exported symbol for a model-order Controller.
#define PB_WBLC_DEFINE_PLUGIN(Controller, NAME, VERSION, DESCRIPTION) \
  PB_DEFINE_PLUGIN(::pb::wblc::ModelOrderAdapter<Controller>, NAME, VERSION, DESCRIPTION)
