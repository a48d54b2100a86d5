#include "crash_report.hpp"

#include <signal.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "pushbench/host/run/run_guard.hpp"
#include "pushbench/host/record/run_log.hpp"
#include "pushbench/host/run/runner.hpp"

namespace pb::cli {

namespace {

char g_crash_log[4096];
// The handler runs here, so that a stack overflow still gets its message.
alignas(16) char g_signal_stack[64 * 1024];

void writeAll(const char* s) {
  std::size_t n = std::strlen(s);
  while (n > 0) {
    ssize_t w = ::write(STDERR_FILENO, s, n);
    if (w <= 0) return;
    s += w;
    n -= static_cast<std::size_t>(w);
  }
}

// t with three decimals into the end of buf, without stdio (async-signal-safe).
const char* formatTime(double t, char* buf, std::size_t size) {
  char* p = buf + size;
  *--p = '\0';
  if (!(std::isfinite(t) && t >= 0 && t < 1e9)) {
    *--p = '?';
    return p;
  }
  long ms = static_cast<long>(t * 1000.0 + 0.5);
  for (int i = 0; i < 3; ++i) {
    *--p = static_cast<char>('0' + ms % 10);
    ms /= 10;
  }
  *--p = '.';
  do {
    *--p = static_cast<char>('0' + ms % 10);
    ms /= 10;
  } while (ms > 0);
  return p;
}

// Async-signal-safe: no stdio, no allocation.
void crashHandler(int sig) {
  const char* name = sig == SIGSEGV ? "SIGSEGV" : sig == SIGBUS ? "SIGBUS" : sig == SIGFPE ? "SIGFPE"
                   : sig == SIGILL ? "SIGILL" : sig == SIGABRT ? "SIGABRT" : "signal";
  if (const int code = pb::host::settledExitCode(); code >= 0) {
    // One truth: the record is final, and the exit code is the record's.
    writeAll("pushbench: warning: the controller crashed with ");
    writeAll(name);
    writeAll(" after the run's record was final (in destroy()); the run's result stands\n");
    _exit(code);
  }
  char buf[64];
  writeAll("pushbench: run crashed with ");
  writeAll(name);
  if (const double t = pb::host::currentRunTime(); std::isfinite(t)) {
    writeAll(" at t=");
    writeAll(formatTime(t, buf, sizeof buf));
    writeAll(" s");
  }
  if (g_crash_log[0] != '\0') {
    writeAll("; log kept in ");
    writeAll(g_crash_log);
  } else {
    writeAll(" before the run folder was made");
  }
  writeAll("\n");
  // Not async-signal-safe (HDF5 allocates): bounded by an alarm, whose default
  // action ends the process should the dying heap hang it.
  alarm(5);
  pb::host::saveRunLogAfterCrash();
  signal(sig, SIG_DFL);
  raise(sig);
}

}  // namespace

void setCrashReportFolder(const std::string& log_dir) {
  std::snprintf(g_crash_log, sizeof g_crash_log, "%s", log_dir.c_str());
}

void installCrashReport() {
  g_crash_log[0] = '\0';
  stack_t ss{};
  ss.ss_sp = g_signal_stack;
  ss.ss_size = sizeof g_signal_stack;
  sigaltstack(&ss, nullptr);
  struct sigaction sa {};
  sa.sa_handler = crashHandler;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND | SA_NODEFER | SA_ONSTACK;
  for (int s : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) sigaction(s, &sa, nullptr);
}

}  // namespace pb::cli
