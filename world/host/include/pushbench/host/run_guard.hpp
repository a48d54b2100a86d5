// The limits of one run and the guard that enforces them (docs/reliability.md):
// a wall-clock limit after which the run is stopped and recorded as failed,
// a per-tick limit that is counted and warned about, and the address-space
// limit of the run process.
#pragma once

#include <cmath>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "pushbench/host/run_record.hpp"

namespace pb::host {

// Defaults, each written once here.
constexpr double kMinWallClockLimit = 60.0;     // [s] the wall-clock limit is max(this, factor x duration)
constexpr double kWallClockPerSimSecond = 50.0;  // [s wall / s simulated]
constexpr double kDefaultTickLimit = 0.02;      // [s] one controller step
constexpr double kDefaultMemoryLimitMiB = 4096;  // [MiB] address space of a run process
// A batch (compare, sweep, threshold) kills a child this long after the
// child's own wall-clock limit, in case the child cannot stop itself.
constexpr double kBatchKillGrace = 15.0;  // [s]

// What the command line asks for; NaN takes the default, 0 means no limit.
struct RunLimits {
  double wall_clock_s = NAN;  // --time-limit
  double tick_s = NAN;        // --tick-limit
  double memory_mib = NAN;    // --memory-limit
};

// The limits in force for a run of `duration` simulated seconds (0 -> NaN: none).
AppliedLimits resolveLimits(const RunLimits& limits, double duration);

// `--time-limit S --tick-limit S --memory-limit MIB` for the options given
// (a batch passes its limits on to each child run).
std::vector<std::string> limitArgs(const RunLimits& limits);

// Sets RLIMIT_AS of this process; a no-op for NaN, and in a build with
// AddressSanitizer (whose shadow memory needs terabytes of address space).
// Throws HostError if setrlimit fails.
void applyMemoryLimit(double memory_mib);

// How the reason of a run stopped by its wall-clock limit begins (a campaign
// counts such runs as "timeout").
constexpr const char* kTimeLimitReason = "wall-clock limit of ";

// Stops a run that exceeds its wall-clock limit or leaves the process
// through exit() while a plugin is running: writes `record` (outcome failed,
// with the reason and the simulation time reached) atomically to
// `summary_path`, reports the reason through `on_fail` and ends the process
// with exit code 1. The log rows already written stay on disk.
class RunGuard {
 public:
  RunGuard(double wall_clock_s, RunResult record, std::string summary_path,
           std::function<void(const std::string&)> on_fail);
  ~RunGuard();
  RunGuard(const RunGuard&) = delete;
  RunGuard& operator=(const RunGuard&) = delete;

  // The run has produced its own record: nothing is written by the guard any more.
  void disarm();
  // Records `reason` as the run's failure and ends the process (exit code 1);
  // returns (doing nothing) once disarmed.
  void failNow(const std::string& reason);

  // The guard of the run in progress, if any (for the exit() hook).
  static RunGuard* active();

 private:
  void watch();

  double limit_s_;
  RunResult record_;
  std::string summary_path_;
  std::function<void(const std::string&)> on_fail_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool disarmed_ = false;
  std::thread thread_;
};

}  // namespace pb::host
