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

#include "pushbench/host/metrics.hpp"
#include "pushbench/host/scenario.hpp"

namespace pb::host {

struct RunOptions {
  std::string controller;  // name (looked up on the plugin path) or path of a .so
  std::string out_dir;     // "" -> runs/<scenario>-<controller name>
};

struct RunResult {
  std::string outcome;     // "completed" | "fell" | "failed"
  std::string reason;      // why it fell or failed ("" if completed)
  double end_time = 0.0;   // [s] simulation time the run stopped
  double fall_time = NAN;  // [s] first fall detection (also when end_on_fall is false)
  std::string out_dir;
  std::string controller_name, controller_version, controller_file;
  long ticks = 0;
  double tick_median_us = NAN, tick_p99_us = NAN, tick_max_us = NAN, real_time_factor = NAN;
  std::vector<std::string> joint_names;
  std::vector<long> clamps;  // per joint: ticks whose torque was clamped
  long solver_messages = 0;        // ODE warnings during the run (e.g. LCP internal error)
  std::string last_solver_message;
  Metrics metrics;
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

// The summary.json text of a result.
std::string summaryJson(const Scenario& scenario, const RunResult& result);

}  // namespace pb::host
