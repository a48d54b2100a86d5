// A pool of child processes: each job is one re-execution of the pushbench
// executable with its stdout/stderr captured to a file, at most N at once.
// Every child is reaped: one past its wall-clock limit is killed, and
// SIGINT / SIGTERM / SIGHUP sent to the pool's process are forwarded to the
// running children, which are waited for before the pool returns.
#pragma once

#include <cmath>
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "pushbench/host/util/signal_name.hpp"

namespace pb::host {

struct ChildJob {
  std::vector<std::string> args;  // argv after the executable name
  std::string output;             // file receiving the child's stdout and stderr
  double time_limit_s = NAN;      // [s] wall clock; beyond it the child is killed with SIGKILL (NaN: none)
  int status = 0;                 // waitpid() status once done
  bool timed_out = false;         // the pool killed it for exceeding time_limit_s
  bool interrupted = false;       // it was running when a SIGINT/SIGTERM/SIGHUP was forwarded to it: not a result
};

// How long children get to end after a forwarded signal before SIGKILL.
constexpr double kInterruptGrace = 5.0;  // [s]

// runChildren() was interrupted: `signal` was forwarded to every running
// child, and all of them have been reaped. No further job was started.
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int sig);
  int signal;
};

// The running pushbench executable (/proc/self/exe). Throws HostError.
std::string selfExecutable();

// Runs every job, at most `parallel` at once, and fills in `status` and
// `timed_out`. `on_done(done, total, job)` is called as each one ends. Throws
// HostError if fork or waitpid fail, Interrupted on SIGINT/SIGTERM/SIGHUP.
// While it runs, those signals and SIGCHLD are blocked in the calling thread
// (and waited for); the children start with the caller's signal mask.
void runChildren(std::vector<ChildJob>& jobs, int parallel,
                 const std::function<void(std::size_t, std::size_t, const ChildJob&)>& on_done = {});

}  // namespace pb::host
