// Run limits and the guard of a run in progress (run_guard.hpp).
#include "pushbench/host/run_guard.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>

#include "pushbench/host/errors.hpp"
#include "pushbench/host/format.hpp"
#include "pushbench/host/run_log.hpp"
#include "pushbench/host/runner.hpp"
#include "pushbench/host/sanitizers.hpp"

namespace pb::host {

namespace {

std::atomic<RunGuard*> g_active{nullptr};

enum Phase : int { kInHost = 0, kInController = 1, kLogTaken = 2 };

// How long the guard, at the wall-clock limit, waits for the run's thread to
// enter the controller (each tick does; a run stuck in the world's step never
// does, and ends without the rows its log still buffers).
constexpr auto kLogTakeWait = std::chrono::seconds(1);

// A plugin calling exit() ends the process through here while the run is in
// progress; without it the run would end with exit code 0 and no word.
void onExit() {
  if (RunGuard* g = g_active.load()) g->failNow("the controller called exit() during the run");
}

double orDefault(double v, double def) { return std::isnan(v) ? def : v; }
double noneIfZero(double v) { return v > 0 ? v : NAN; }

}  // namespace

AppliedLimits resolveLimits(const RunLimits& l, double duration) {
  AppliedLimits a;
  a.wall_clock_s = noneIfZero(orDefault(l.wall_clock_s, std::max(kMinWallClockLimit, kWallClockPerSimSecond * duration)));
  a.tick_s = noneIfZero(orDefault(l.tick_s, kDefaultTickLimit));
  a.memory_mib = noneIfZero(orDefault(l.memory_mib, kDefaultMemoryLimitMiB));
#if PB_HAVE_SHADOW_MEMORY
  a.memory_mib = NAN;
#endif
  return a;
}

std::vector<std::string> limitArgs(const RunLimits& l) {
  std::vector<std::string> args;
  const std::pair<const char*, double> opts[] = {
      {"--time-limit", l.wall_clock_s}, {"--tick-limit", l.tick_s}, {"--memory-limit", l.memory_mib}};
  for (const auto& [flag, v] : opts)
    if (!std::isnan(v)) args.insert(args.end(), {flag, formatNumber(v, "%.17g")});
  return args;
}

void applyMemoryLimit(double memory_mib) {
#if !PB_HAVE_SHADOW_MEMORY
  if (std::isnan(memory_mib)) return;
  const rlim_t bytes = static_cast<rlim_t>(memory_mib * 1024.0 * 1024.0);
  rlimit lim{};
  if (getrlimit(RLIMIT_AS, &lim) != 0) throw HostError(std::string("getrlimit: ") + std::strerror(errno));
  lim.rlim_cur = lim.rlim_max == RLIM_INFINITY ? bytes : std::min(bytes, lim.rlim_max);
  if (setrlimit(RLIMIT_AS, &lim) != 0) throw HostError(std::string("setrlimit(RLIMIT_AS): ") + std::strerror(errno));
#else
  (void)memory_mib;
#endif
}

RunGuard::RunGuard(double wall_clock_s, RunResult record, std::string summary_path,
                   std::function<void(const std::string&)> on_fail)
    : limit_s_(wall_clock_s), record_(std::move(record)), summary_path_(std::move(summary_path)), on_fail_(std::move(on_fail)) {
  static const bool registered = std::atexit(onExit) == 0;
  (void)registered;
  run_thread_ = std::this_thread::get_id();
  g_active.store(this);
  if (!std::isnan(limit_s_)) thread_ = std::thread([this] { watch(); });
}

RunGuard::~RunGuard() {
  disarm();
  if (thread_.joinable()) thread_.join();
}

void RunGuard::disarm() {
  RunGuard* self = this;
  g_active.compare_exchange_strong(self, nullptr);
  std::lock_guard<std::mutex> lock(mutex_);
  disarmed_ = true;
  wake_.notify_all();
}

RunGuard* RunGuard::active() { return g_active.load(); }

RunGuard::ControllerCall::ControllerCall(RunGuard& g) noexcept : guard_(g) {
  // Release: the log rows written so far are visible to the guard once it takes the log.
  guard_.phase_.store(kInController, std::memory_order_release);
}

RunGuard::ControllerCall::~ControllerCall() {
  int in = kInController;
  if (guard_.phase_.compare_exchange_strong(in, kInHost, std::memory_order_acq_rel)) return;
  // The guard holds the log and ends the process: this thread may not write it any more.
  for (;;) std::this_thread::sleep_for(std::chrono::hours(1));
}

bool RunGuard::takeLog() noexcept {
  int in = kInController;
  return phase_.compare_exchange_strong(in, kLogTaken, std::memory_order_acq_rel);
}

void RunGuard::watch() {
  std::unique_lock<std::mutex> lock(mutex_);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit_s_);
  if (wake_.wait_until(lock, deadline, [this] { return disarmed_; })) return;
  const auto give_up = std::chrono::steady_clock::now() + kLogTakeWait;
  bool taken = false;
  while (!(taken = takeLog()) && std::chrono::steady_clock::now() < give_up)
    if (wake_.wait_for(lock, std::chrono::milliseconds(1), [this] { return disarmed_; })) return;
  lock.unlock();
  fail(kTimeLimitReason + formatNumber(limit_s_, "%g") + " s exceeded (--time-limit)", taken);
}

// exit() called by the plugin inside the controller, or on the run's own thread: either way
// the run's thread is not writing the log.
void RunGuard::failNow(const std::string& reason) {
  fail(reason, takeLog() || std::this_thread::get_id() == run_thread_);
}

void RunGuard::fail(const std::string& reason, bool save_log) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (disarmed_) return;  // the run's own record is (being) written
  disarmed_ = true;
  g_active.store(nullptr);
  const double t = currentRunTime();
  record_.outcome = outcome::kFailed;
  record_.reason = reason + (std::isnan(t) ? std::string() : " at t=" + formatNumber(t, "%.3f") + " s");
  record_.end_time = t;
  record_.ticks = std::isnan(t) ? 0 : std::lround(t / record_.scenario.control_period);
  // The rows the log still buffers, with the run's thread held inside the controller (takeLog).
  if (save_log) saveRunLogAfterCrash();
  try {
    writeRunRecord(summary_path_, record_);
  } catch (const std::exception& e) {
    record_.reason += "; " + std::string(e.what());
  }
  if (on_fail_) on_fail_(record_.reason);
  _exit(1);
}

}  // namespace pb::host
