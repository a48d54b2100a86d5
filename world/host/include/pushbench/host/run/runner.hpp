// One run: a scenario, a controller plugin, the ODE world, the log folder.
//
// Loop per control tick k (time t_k = k * period):
//   read the world state -> pb_state -> time plugin step() -> reject a
//   non-finite tau -> clamp to the URDF effort limits -> apply the scripted
//   disturbance wrenches -> World::step() -> log row k -> check termination.
// Row k holds the state at t_k and everything that acted over [t_k, t_k+1):
// commanded/applied torques, disturbance, harness and contact forces.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "pushbench/host/run/run_guard.hpp"
#include "pushbench/host/record/run_record.hpp"
#include "pushbench/host/scenario/scenario.hpp"

namespace pb::host {

// The log is refused before the run when its estimate exceeds this, unless forced.
constexpr double kMaxLogBytes = 2.0 * 1024 * 1024 * 1024;
// Bytes per log cell in the estimate: a %.17g number and its separator, as log.csv stores it
// (log.h5 stores 8, so the estimate bounds either format).
constexpr double kLogBytesPerCell = 24.0;

struct RunOptions {
  std::string controller;  // name (looked up on the plugin path) or path of a .so
  std::string out_dir;     // "" -> runs/<scenario>-<controller name>
  std::string run_id;      // "" -> a new one (a batch passes the id it will check)
  RunLimits limits;        // wall-clock, per-tick and memory limits (docs/reliability.md)
  bool force = false;      // write into a foreign non-empty folder; run past the log-size limit
  // Called once, as soon as the first slow or allocating step is seen (the
  // command line prints it); the summary's `warnings` repeat it with counts.
  std::function<void(const std::string&)> on_warning;
  // Called when the guard stops the run (wall-clock or hang limit, exit() in a plugin), before the process ends.
  std::function<void(const std::string&)> on_guard_fail;
  // Called with the run folder (absolute) once it is prepared, before the controller is created.
  std::function<void(const std::string&)> on_folder;
  // Called with the final record, before the controller is destroyed: what
  // destroy() does after cannot change the result (docs/reliability.md).
  std::function<void(const RunResult&)> on_result;
};

// Counts heap allocations of the calling thread between start() and stop().
// The pushbench executable installs its malloc interposer here; with none,
// allocations in step() are not counted (summary.json step_allocations: null).
struct AllocationCounter {
  void (*start)() = nullptr;
  long (*stop)() = nullptr;
};
void setStepAllocationCounter(AllocationCounter counter);

// Estimated log size [bytes] of a run, an upper bound for both formats: ticks x columns x kLogBytesPerCell.
double estimatedLogBytes(long ticks, std::size_t columns);

// Runs the scenario (in a fresh output folder, see prepareOutputFolder) and writes the log (log.h5, or log.csv;
// none under `log.format: none`), timing.h5, summary.json, scenario.yaml and
// controller.yaml into the output folder. A controller failure (create or
// reset error, PB_ERROR, non-finite torque) is a result ("failed"), not an
// exception. Throws ScenarioError / PluginError / WorldError / HostError for
// bad input (unknown joint, not a plugin, unreadable URDF, ...).
RunResult runScenario(const Scenario& scenario, const RunOptions& options);

// The default output folder of a run: runs/<scenario>-<controller name>.
std::string defaultRunFolder(const Scenario& scenario, const std::string& controller_name);

}  // namespace pb::host
