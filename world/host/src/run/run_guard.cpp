// Run limits and the guard of a run in progress (run_guard.hpp).
#include "pushbench/host/run/run_guard.hpp"

#include <dirent.h>
#include <signal.h>
#include <pthread.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "pushbench/host/util/errors.hpp"
#include "pushbench/host/util/format.hpp"
#include "pushbench/host/util/signal_name.hpp"
#include "pushbench/host/record/run_log.hpp"
#include "pushbench/host/util/sanitizers.hpp"

namespace pb::host {

namespace {

std::atomic<double> g_run_time{NAN};
static_assert(std::atomic<double>::is_always_lock_free, "the crash handler reads the run time");
std::atomic<RunGuard*> g_active{nullptr};
std::atomic<int> g_settled_code{-1};
static_assert(std::atomic<int>::is_always_lock_free, "the crash handler reads the settled exit code");

enum Phase : int { kInHost = 0, kInController = 1, kLogTaken = 2 };

// How long the guard, at the wall-clock limit, waits for the run's thread to
// enter the controller (each tick does; a run stuck in the world's step never
// does, and ends without the rows its log still buffers).
constexpr auto kLogTakeWait = std::chrono::seconds(1);
// How often the guard looks at the clock: the limits are met to within this.
constexpr auto kPoll = std::chrono::milliseconds(20);

thread_local bool g_in_controller = false;
std::atomic<int> g_stop_signal{0};
// How long a stop request waits for the run's thread to leave a controller call
// (it stops at the end of its tick) before the guard stops the run itself.
constexpr long long kStopWaitNs = 200'000'000;
std::atomic<bool> g_end_strays{false};
std::atomic<pid_t> g_run_pid{0};
// Set in a copy of the run process made by fork() (in the plugin): the copy
// may not go on with the run (it would write the run's log), and ends as soon
// as its controller call returns.
std::atomic<bool> g_forked_copy{false};
void markForkedCopy() { g_forked_copy.store(true); }

// A plugin calling exit() ends the process through here; without it the run
// would end with the exit code the plugin chose and no word. A copy of the run
// process that a plugin forked ends at once with its status: its exit handlers
// (HDF5's among them) would write the run's files.
void onExit(int status, void*) {
  if (g_run_pid.load() != 0 && ::getpid() != g_run_pid.load()) _exit(status);
  if (RunGuard* g = g_active.load()) g->exitCalled();
}

// The pids of this process's children, from /proc.
std::vector<pid_t> childrenOfThisProcess() {
  std::vector<pid_t> kids;
  const pid_t self = ::getpid();
  DIR* proc = ::opendir("/proc");
  if (!proc) return kids;
  while (const dirent* e = ::readdir(proc)) {
    char* end = nullptr;
    const long pid = std::strtol(e->d_name, &end, 10);
    if (pid <= 0 || *end != '\0') continue;
    char path[64];
    std::snprintf(path, sizeof path, "/proc/%ld/stat", pid);
    FILE* f = std::fopen(path, "r");
    if (!f) continue;
    char buf[512];
    const std::size_t n = std::fread(buf, 1, sizeof buf - 1, f);
    std::fclose(f);
    buf[n] = '\0';
    // "pid (comm) state ppid ...": comm may hold spaces and parentheses, so from the last ')'.
    const char* close = std::strrchr(buf, ')');
    long ppid = 0;
    if (close && std::sscanf(close + 1, " %*c %ld", &ppid) == 1 && ppid == self) kids.push_back(static_cast<pid_t>(pid));
  }
  ::closedir(proc);
  return kids;
}

}  // namespace

void setCurrentRunTime(double t) { g_run_time.store(t); }
double currentRunTime() { return g_run_time.load(std::memory_order_relaxed); }

void endStrayProcessesAtTheEnd() {
  g_end_strays.store(true);
  // Orphans of the plugin's processes become this process's children, to be ended too.
  ::prctl(PR_SET_CHILD_SUBREAPER, 1);
}

void endStrayProcesses() {
  if (!g_end_strays.load()) return;
  // Each round kills and reaps the children; their own children then come to this process.
  for (int round = 0; round < 64; ++round) {
    const std::vector<pid_t> kids = childrenOfThisProcess();
    if (kids.empty()) return;
    for (pid_t k : kids) ::kill(k, SIGKILL);
    for (pid_t k : kids) ::waitpid(k, nullptr, 0);
  }
}

namespace {

double orDefault(double v, double def) { return std::isnan(v) ? def : v; }
double noneIfZero(double v) { return v > 0 ? v : NAN; }

long long nowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// "step()", "create()", or the loading of the file.
std::string callName(const char* what) {
  const std::string w = what ? what : "";
  return w == kCallLoad ? "while it was being loaded (dlopen)" : "in " + w + "()";
}

}  // namespace

AppliedLimits resolveLimits(const RunLimits& l, double duration) {
  AppliedLimits a;
  a.wall_clock_s = noneIfZero(orDefault(l.wall_clock_s, std::max(kMinWallClockLimit, kWallClockPerSimSecond * duration)));
  a.tick_s = noneIfZero(orDefault(l.tick_s, kDefaultTickLimit));
  a.hang_s = noneIfZero(orDefault(l.hang_s, kDefaultHangLimit));
  a.memory_mib = noneIfZero(orDefault(l.memory_mib, kDefaultMemoryLimitMiB));
#if PB_HAVE_SHADOW_MEMORY
  a.memory_mib = NAN;
#endif
  return a;
}

std::vector<std::string> limitArgs(const RunLimits& l) {
  std::vector<std::string> args;
  const std::pair<const char*, double> opts[] = {{"--time-limit", l.wall_clock_s},
                                                 {"--tick-limit", l.tick_s},
                                                 {"--hang-limit", l.hang_s},
                                                 {"--memory-limit", l.memory_mib}};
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

void requestStop(int sig) {
  int none = 0;
  if (!g_stop_signal.compare_exchange_strong(none, sig)) {
    ::signal(sig, SIG_DFL);
    ::raise(sig);
  }
}

bool inControllerCall() noexcept { return g_in_controller; }

int stopSignal() { return g_stop_signal.load(std::memory_order_relaxed); }

int settledExitCode() { return g_settled_code.load(std::memory_order_relaxed); }

RunGuard::RunGuard(double wall_clock_s, double hang_s, std::function<void(const std::string&)> on_fail,
                   std::function<void(const std::string&)> on_warning)
    : limit_s_(wall_clock_s), hang_s_(hang_s), on_fail_(std::move(on_fail)), on_warning_(std::move(on_warning)) {
  static const bool registered = ::on_exit(onExit, nullptr) == 0 && ::pthread_atfork(nullptr, nullptr, markForkedCopy) == 0;
  (void)registered;
  g_run_pid.store(::getpid());
  run_thread_ = std::this_thread::get_id();
  g_active.store(this);
  if (!std::isnan(limit_s_) || !std::isnan(hang_s_)) thread_ = std::thread([this] { watch(); });
}

RunGuard::~RunGuard() {
  RunGuard* self = this;
  g_active.compare_exchange_strong(self, nullptr);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopped_ = true;
    wake_.notify_all();
  }
  if (thread_.joinable()) thread_.join();
  g_settled_code.store(-1);
}

void RunGuard::attach(RunResult record, std::string summary_path) {
  std::lock_guard<std::mutex> lock(mutex_);
  record_ = std::move(record);
  summary_path_ = std::move(summary_path);
}

void RunGuard::disarm() {
  std::lock_guard<std::mutex> lock(mutex_);
  mode_ = kPaused;
}

void RunGuard::settle(int exit_code) {
  std::lock_guard<std::mutex> lock(mutex_);
  exit_code_ = exit_code;
  g_settled_code.store(exit_code);
  mode_ = kSettled;
}

RunGuard* RunGuard::active() { return g_active.load(); }

RunGuard::ControllerCall::ControllerCall(RunGuard& g, const char* what) noexcept : guard_(g) {
  g_in_controller = true;
  guard_.call_what_.store(what, std::memory_order_relaxed);
  guard_.call_start_ns_.store(nowNs(), std::memory_order_relaxed);
  // Release: the log rows written so far are visible to the guard once it takes the log.
  guard_.phase_.store(kInController, std::memory_order_release);
}

RunGuard::ControllerCall::~ControllerCall() {
  g_in_controller = false;
  if (g_forked_copy.load(std::memory_order_relaxed)) _exit(0);
  int in = kInController;
  if (guard_.phase_.compare_exchange_strong(in, kInHost, std::memory_order_acq_rel)) return;
  // The guard holds the log and ends the process: this thread may not write it any more.
  for (;;) std::this_thread::sleep_for(std::chrono::hours(1));
}

bool RunGuard::takeLog() noexcept {
  int in = kInController;
  return phase_.compare_exchange_strong(in, kLogTaken, std::memory_order_acq_rel);
}

// The call in progress has run past the hang limit: its reason, else "".
std::string RunGuard::hungCall(long long now_ns) const {
  if (std::isnan(hang_s_) || phase_.load(std::memory_order_acquire) != kInController) return "";
  const double s = static_cast<double>(now_ns - call_start_ns_.load(std::memory_order_relaxed)) * 1e-9;
  if (s <= hang_s_) return "";
  const char* what = call_what_.load(std::memory_order_relaxed);
  return "the controller hung " + callName(what) + ": no return within " + formatNumber(hang_s_, "%g") +
         " s (--hang-limit)";
}

void RunGuard::watch() {
  std::unique_lock<std::mutex> lock(mutex_);
  const long long deadline = std::isnan(limit_s_) ? 0 : nowNs() + static_cast<long long>(limit_s_ * 1e9);
  while (!stopped_) {
    if (wake_.wait_for(lock, kPoll, [this] { return stopped_; })) return;
    if (mode_ == kPaused) continue;
    const long long now = nowNs();
    if (const int sig = stopSignal(); sig != 0 && mode_ == kRun) {
      if (stop_seen_ns_ == 0) stop_seen_ns_ = now;
      if (now - stop_seen_ns_ > kStopWaitNs && takeLog()) {
        lock.unlock();
        fail("interrupted by " + signalName(sig), true, sig);
        lock.lock();  // fail() returned: the run has ended on its own meanwhile
      }
    }
    std::string why = hungCall(now);
    if (why.empty() && deadline != 0 && now >= deadline)
      why = kTimeLimitReason + formatNumber(limit_s_, "%g") + " s exceeded (--time-limit)";
    if (why.empty()) continue;
    if (mode_ == kSettled) {
      // The record is final: only a controller call (destroy) can be what runs late.
      if (phase_.load(std::memory_order_acquire) != kInController) continue;
      const char* what = call_what_.load(std::memory_order_relaxed);
      lock.unlock();
      endSettled(std::string("the controller did not return ") + callName(what) + " (" + why + ")");
    }
    const auto give_up = std::chrono::steady_clock::now() + kLogTakeWait;
    bool taken = false;
    while (!(taken = takeLog()) && std::chrono::steady_clock::now() < give_up)
      if (wake_.wait_for(lock, std::chrono::milliseconds(1), [this] { return stopped_ || mode_ != kRun; })) break;
    if (stopped_ || mode_ != kRun) continue;
    lock.unlock();
    fail(why, taken);
    lock.lock();  // fail() returned: the run has ended on its own meanwhile
  }
}

void RunGuard::exitCalled() {
  std::unique_lock<std::mutex> lock(mutex_);
  const Mode mode = mode_;
  const bool in_controller = phase_.load(std::memory_order_acquire) == kInController;
  const char* what = call_what_.load(std::memory_order_relaxed);
  lock.unlock();
  if (mode == kSettled && in_controller) endSettled("the controller called exit() " + callName(what));
  if (mode != kRun) return;  // the host's own exit
  const std::string w = what ? what : "";
  fail(w == kCallStep || !in_controller ? std::string("the controller called exit() during the run")
                                        : "the controller called exit() " + callName(what),
       takeLog() || std::this_thread::get_id() == run_thread_);
}

void RunGuard::failNow(const std::string& reason) {
  fail(reason, takeLog() || std::this_thread::get_id() == run_thread_);
}

void RunGuard::endSettled(const std::string& what) {
  endStrayProcesses();
  std::fflush(stdout);
  if (on_warning_) on_warning_(what + "; the run's result stands");
  std::fflush(stderr);
  _exit(exit_code_);
}

void RunGuard::fail(const std::string& reason, bool save_log, int end_signal) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (mode_ != kRun || failing_) return;  // the run's own record is (being) written
  failing_ = true;
  const double t = currentRunTime();
  record_.outcome = outcome::kFailed;
  record_.reason = reason + (std::isnan(t) ? std::string() : " at t=" + formatNumber(t, "%.3f") + " s");
  record_.end_time = t;
  record_.ticks = std::isnan(t) || !(record_.scenario.control_period > 0) ? 0 : std::lround(t / record_.scenario.control_period);
  // The rows the log still buffers, with the run's thread held inside the controller (takeLog).
  if (save_log) saveRunLogAfterCrash();
  if (!summary_path_.empty()) {
    try {
      writeRunRecord(summary_path_, record_);
    } catch (const std::exception& e) {
      record_.reason += "; " + std::string(e.what());
    }
  }
  endStrayProcesses();
  std::fflush(stdout);
  if (on_fail_) on_fail_(record_.reason);
  std::fflush(stderr);
  if (end_signal != 0) {
    ::signal(end_signal, SIG_DFL);
    ::raise(end_signal);
  }
  _exit(1);
}

}  // namespace pb::host
