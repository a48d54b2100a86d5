// A closed loop without the host's run loop: a scenario's ODE world driven by
// a WBLC controller class (WblcController, or wblc_adaptive's AdaptiveController)
// through the plugin glue's state conversion. Used to record realistic QPs
// (wblc_record_qps) and states for bench_wblc and bench_walk, and by the walking
// no-allocation test. Disturbances of the scenario are not applied (runs without
// pushes only); the harness is the world's.
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "pushbench/host/scenario/scenario.hpp"
#include "pushbench/wblc/plugin_glue.hpp"
#include "pushbench/world/abi_state.hpp"
#include "pushbench/world/world.hpp"

namespace wblc_bench {

template <class Controller>
struct BasicSimDriver {
  pb::host::Scenario sc;
  pb::world::World world;
  Controller ctrl;
  std::vector<int> host_to_model;
  std::vector<double> q, qd, tau;
  Eigen::VectorXd tau_model, tau_host;
  pb::wblc::RobotInput in;
  pb_state state{};

  static pb::wblc::CreateContext context(const pb::host::Scenario& s, const pb::world::World& w) {
    pb::wblc::CreateContext c;
    c.urdf_text = w.urdfText();
    c.urdf_path = w.urdfPath();
    c.joint_names = w.jointNames();
    c.contact_frames = s.contact_frames;
    for (int i = 0; i < 3; ++i) c.gravity[i] = s.physics.gravity[i];
    c.control_period = s.physics.control_period;
    // The scenario's configuration for this plugin (controller_configs), as `pushbench run` hands it.
    const pb::host::ControllerConfig& config =
        s.configFor(std::is_same_v<Controller, pb::wblc::WblcController> ? "wblc_fixed" : "wblc_adaptive");
    c.config_text = config.text;
    c.config_path = config.path;
    return c;
  }

  // `overrides`: `--set` assignments applied to the scenario, as `pushbench run` applies them.
  explicit BasicSimDriver(const std::string& scenario_path, const std::vector<std::string>& overrides = {})
      : sc(pb::host::loadScenario(scenario_path, overrides)),
        world(sc.robot, sc.physics, sc.harness),
        ctrl(context(sc, world)) {
    const auto& names = world.jointNames();
    Eigen::VectorXd q0 = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(names.size()));
    for (std::size_t i = 0; i < names.size(); ++i) {
      const auto it = sc.initial_q.find(names[i]);
      if (it != sc.initial_q.end()) q0[static_cast<Eigen::Index>(i)] = it->second;
      host_to_model.push_back(ctrl.model().jointId(names[i]));
    }
    world.setInitialState(sc.base_position, sc.base_orientation, q0);
    q.resize(names.size());
    qd.resize(names.size());
    tau_model = Eigen::VectorXd::Zero(ctrl.model().nj);
    tau_host = tau_model;
    in = ctrl.wblc().makeInput();
    state.struct_size = sizeof state;
    state.num_joints = static_cast<uint32_t>(names.size());
    observe();
    ctrl.reset(in);
  }

  // World state -> pb_state (as the host fills it) -> RobotInput.
  void observe() {
    pb::world::toAbiState(world.state(), state, q, qd);
    pb::wblc::stateToInput(state, host_to_model, in);
  }

  // One control period: controller tick at the current state, then physics.
  void tick() {
    observe();
    control();
    actuate();
  }
  // The parts of tick() after observe(), for callers that time or count the controller alone.
  void control() { ctrl.step(in, tau_model.data()); }
  void actuate() {
    for (std::size_t i = 0; i < host_to_model.size(); ++i) tau_host[static_cast<Eigen::Index>(i)] = tau_model[host_to_model[i]];
    world.setJointTorques(tau_host);
    world.step();
  }
};

using SimDriver = BasicSimDriver<pb::wblc::WblcController>;

}  // namespace wblc_bench
