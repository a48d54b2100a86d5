// The limits of one run and the guard that enforces them (docs/reliability.md):
// a wall-clock limit after which the run is stopped and recorded as failed,
// a per-tick limit that is counted and warned about, and the address-space
// limit of the run process.
#pragma once

#include <atomic>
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
// AddressSanitizer or ThreadSanitizer (whose shadow memory needs terabytes of address space).
// Throws HostError if setrlimit fails.
void applyMemoryLimit(double memory_mib);

// How the reason of a run stopped by its wall-clock limit begins (a campaign
// counts such runs as "timeout").
constexpr const char* kTimeLimitReason = "wall-clock limit of ";

// Stops a run that exceeds its wall-clock limit or leaves the process
// through exit() while a plugin is running: writes `record` (outcome failed,
// with the reason and the simulation time reached) atomically to
// `summary_path`, reports the reason through `on_fail` and ends the process
// with exit code 1. The log keeps every row of the ticks before, those it
// still buffered too (stored while the run's thread is held inside the
// controller, see ControllerCall); a run stuck outside the controller (in the
// world's step) keeps only the rows already handed to the log's writer.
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

  // Held by the run's thread around each call into the controller. The guard
  // stores the log's buffered rows only while the run's thread is inside such
  // a call (where it does not touch the log), and then keeps it there until
  // the process ends: otherwise the guard's thread and the run's would write
  // the log at once. Without allocation (it is in the tick).
  class ControllerCall {
   public:
    explicit ControllerCall(RunGuard& g) noexcept;
    ~ControllerCall();
    ControllerCall(const ControllerCall&) = delete;
    ControllerCall& operator=(const ControllerCall&) = delete;

   private:
    RunGuard& guard_;
  };

 private:
  void watch();
  bool takeLog() noexcept;  // true once the run's thread is held inside the controller
  void fail(const std::string& reason, bool save_log);

  double limit_s_;
  RunResult record_;
  std::string summary_path_;
  std::function<void(const std::string&)> on_fail_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool disarmed_ = false;
  // kInHost (the run's thread may write the log), kInController, kLogTaken (by the guard).
  std::atomic<int> phase_{0};
  std::thread::id run_thread_;  // the run's thread (the guard is made on it)
  std::thread thread_;
};

}  // namespace pb::host
