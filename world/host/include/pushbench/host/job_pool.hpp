// A pool of child processes: each job is one re-execution of the pushbench
// executable with its stdout/stderr captured to a file, at most N at once.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace pb::host {

struct ChildJob {
  std::vector<std::string> args;  // argv after the executable name
  std::string output;             // file receiving the child's stdout and stderr
  int status = 0;                 // waitpid() status once done
};

// The running pushbench executable (/proc/self/exe). Throws HostError.
std::string selfExecutable();

// Runs every job, at most `parallel` at once, and fills in `status`.
// `on_done(done, total, job)` is called as each one ends. Throws HostError if
// fork or waitpid fail.
void runChildren(std::vector<ChildJob>& jobs, int parallel,
                 const std::function<void(std::size_t, std::size_t, const ChildJob&)>& on_done = {});

// "SIGSEGV", ..., or "signal N".
std::string signalName(int signal);

}  // namespace pb::host
