// The limits of one run and the guard that enforces them (docs/reliability.md):
// a wall-clock limit after which the run is stopped and recorded as failed,
// a hang limit on each controller call,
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

#include "pushbench/host/record/run_record.hpp"

namespace pb::host {

// Defaults, each written once here.
constexpr double kMinWallClockLimit = 60.0;     // [s] the wall-clock limit is max(this, factor x duration)
constexpr double kWallClockPerSimSecond = 50.0;  // [s wall / s simulated]
constexpr double kDefaultTickLimit = 0.02;      // [s] one controller step
// [s] one controller call (a step, create, destroy, the loading of the file)
// that has not returned after this long is hung: 500 times the per-tick limit
// and over 30 times the whole start-up of the largest shipped run (docs/
// reliability.md "Limits of a run"), so that only a call that will not return
// reaches it; the wall-clock limit alone would wait max(60, 50 x duration) s.
constexpr double kDefaultHangLimit = 10.0;
constexpr double kDefaultMemoryLimitMiB = 4096;  // [MiB] address space of a run process
// A batch (compare, sweep, threshold) kills a child this long after the
// child's own wall-clock limit, in case the child cannot stop itself.
constexpr double kBatchKillGrace = 15.0;  // [s]

// What the command line asks for; NaN takes the default, 0 means no limit.
struct RunLimits {
  double wall_clock_s = NAN;  // --time-limit
  double tick_s = NAN;        // --tick-limit
  double hang_s = NAN;        // --hang-limit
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

// Simulation time of the tick in progress, which the run loop sets and the
// guard and a crash handler report; NaN outside a run. Async-signal-safe to read.
void setCurrentRunTime(double t);
double currentRunTime();

// Names of the controller calls a ControllerCall marks (for the messages).
constexpr const char* kCallLoad = "dlopen";
constexpr const char* kCallCreate = "create";
constexpr const char* kCallReset = "reset";
constexpr const char* kCallStep = "step";
constexpr const char* kCallTelemetry = "telemetry";
constexpr const char* kCallLastError = "last_error";
constexpr const char* kCallDestroy = "destroy";

// A run process (`pushbench run`) calls this once: then endStrayProcesses()
// kills every process the run left behind (a plugin's fork() included: this
// process becomes their subreaper), and a guard ending the process does too.
void endStrayProcessesAtTheEnd();
// Kills and reaps the descendants of this process; nothing unless enabled above.
void endStrayProcesses();

// SIGINT, SIGTERM, SIGHUP to a run: requestStop(sig) (async-signal-safe, from
// the handler) asks the run to stop; the run ends its tick, keeps its log and
// records "interrupted by SIG… at t=…" (or, stuck inside a controller call,
// the guard does that for it), and the process then ends by that signal.
// A second such signal ends the process at once.
void requestStop(int sig);
// The signal that asked the run to stop, 0 if none.
int stopSignal();

// Whether the calling thread is inside a controller call (RunGuard::ControllerCall).
bool inControllerCall() noexcept;

// The exit code a settled run ends with (RunGuard::settle), -1 before. Async-signal-safe:
// the crash handler ends a process whose run is settled with this code.
int settledExitCode();

// Guards a run from before its plugin is loaded to after the controller is
// destroyed. While the run is in progress (from construction to disarm()), a
// wall-clock limit, a controller call that does not return within the hang
// limit, or exit() called by the plugin stop the run: the guard writes
// `record` (outcome failed, with the reason and the simulation time reached)
// atomically to `summary_path` if one is attached (before that, as while the
// plugin is loaded, there is no folder yet), reports the reason through
// `on_fail` and ends the process with exit code 1. The log keeps every row of
// the ticks before, those it still buffered too (stored while the run's
// thread is held inside the controller, see ControllerCall); a run stuck
// outside the controller (in the world's step) keeps only the rows already
// handed to the log's writer.
// Once the run's own record is final (settle()), the process ends with that
// record's exit code whatever the controller does after: exit() in destroy(),
// a destroy() past the limits (reported through `on_warning`), or a crash.
class RunGuard {
 public:
  RunGuard(double wall_clock_s, double hang_s, std::function<void(const std::string&)> on_fail,
           std::function<void(const std::string&)> on_warning);
  ~RunGuard();
  RunGuard(const RunGuard&) = delete;
  RunGuard& operator=(const RunGuard&) = delete;

  // From now on a failure is written as `record` into `summary_path`.
  void attach(RunResult record, std::string summary_path);
  // The run writes its own record: the guard does nothing until settle().
  void disarm();
  // The record is final and gives `exit_code`; the guard watches the calls after it (destroy).
  void settle(int exit_code);
  // Records `reason` as the run's failure and ends the process (exit code 1);
  // returns (doing nothing) once disarmed.
  void failNow(const std::string& reason);
  // The exit() hook: what exit() means depends on where the run is.
  void exitCalled();

  // The guard of the run in progress, if any (for the exit() hook).
  static RunGuard* active();

  // Held by the run's thread around each call into the controller (`what`:
  // one of the kCall names). The guard stores the log's buffered rows only
  // while the run's thread is inside such a call (where it does not touch the
  // log), and then keeps it there until the process ends: otherwise the
  // guard's thread and the run's would write the log at once. Without
  // allocation (it is in the tick).
  class ControllerCall {
   public:
    ControllerCall(RunGuard& g, const char* what) noexcept;
    ~ControllerCall();
    ControllerCall(const ControllerCall&) = delete;
    ControllerCall& operator=(const ControllerCall&) = delete;

   private:
    RunGuard& guard_;
  };

 private:
  enum Mode { kRun, kPaused, kSettled };
  void watch();
  bool takeLog() noexcept;  // true once the run's thread is held inside the controller
  std::string hungCall(long long now_ns) const;
  // Ends the process: exit code 1, or by `end_signal` if not 0.
  void fail(const std::string& reason, bool save_log, int end_signal = 0);
  [[noreturn]] void endSettled(const std::string& what);

  double limit_s_, hang_s_;
  RunResult record_;
  std::string summary_path_;
  std::function<void(const std::string&)> on_fail_, on_warning_;
  std::mutex mutex_;
  std::condition_variable wake_;
  Mode mode_ = kRun;
  bool stopped_ = false, failing_ = false;
  long long stop_seen_ns_ = 0;  // when the guard first saw a stop request
  int exit_code_ = 1;
  // kInHost (the run's thread may write the log), kInController, kLogTaken (by the guard).
  std::atomic<int> phase_{0};
  std::atomic<const char*> call_what_{nullptr};
  std::atomic<long long> call_start_ns_{0};
  std::thread::id run_thread_;  // the run's thread (the guard is made on it)
  std::thread thread_;
};

}  // namespace pb::host
