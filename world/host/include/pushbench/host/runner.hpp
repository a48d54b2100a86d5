// One run: a scenario, a controller plugin, the ODE world, the log folder.
//
// Loop per control tick k (time t_k = k * period):
//   read the world state -> pb_state -> time plugin step() -> reject a
//   non-finite tau -> clamp to the URDF effort limits -> apply the scripted
//   disturbance wrenches -> World::step() -> log row k -> check termination.
// Row k holds the state at t_k and everything that acted over [t_k, t_k+1):
// commanded/applied torques, disturbance, harness and contact forces.
#pragma once

#include <string>
#include <vector>

#include "pushbench/host/run_record.hpp"
#include "pushbench/host/scenario.hpp"

namespace pb::host {

struct RunOptions {
  std::string controller;  // name (looked up on the plugin path) or path of a .so
  std::string out_dir;     // "" -> runs/<scenario>-<controller name>
};

// Runs the scenario and writes log.csv, summary.json, scenario.yaml and
// controller.yaml into the output folder. A controller failure (create or
// reset error, PB_ERROR, non-finite torque) is a result ("failed"), not an
// exception. Throws ScenarioError / PluginError / WorldError / HostError for
// bad input (unknown joint, not a plugin, unreadable URDF, ...).
RunResult runScenario(const Scenario& scenario, const RunOptions& options);

// Simulation time of the tick in progress (for a crash handler to report);
// NaN outside a run. Async-signal-safe to read.
double currentRunTime();

// The default output folder of a run: runs/<scenario>-<controller name>.
std::string defaultRunFolder(const Scenario& scenario, const std::string& controller_name);

}  // namespace pb::host
