// `pushbench compare` and `pushbench sweep` (docs/cli.md): many runs of one
// scenario, each in its own child process (`pushbench run ...` re-executed),
// so that a crashing or NaN-producing controller fails its own run only.
#pragma once

#include <sys/types.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "pushbench/host/errors.hpp"

namespace pb::host {

// Both return the process exit code (0: every run completed or fell; 1: some
// run failed or crashed; 2 is thrown as UsageError / ScenarioError). argv
// holds the arguments after the command word.
int compareCommand(int argc, char** argv);
int sweepCommand(int argc, char** argv);

// One child run (`pushbench run SCENARIO --controller C --out DIR --quiet --set ...`)
// and what it left behind in DIR (summary.json, run.log).
struct ChildRun {
  std::string label;       // folder name and table row
  std::string controller;  // as given
  std::vector<std::string> sets;
  std::filesystem::path dir;
  pid_t pid = -1;
  int status = 0;
  // Collected by collectChild():
  std::string outcome = "failed", reason, name;
  double end_time = NAN, iae = NAN, d_max = NAN, peak = NAN, settling = NAN, rms = NAN, tick_median = NAN, tick_p99 = NAN;
  long clamps = 0;
};

// Run every job, at most `parallel` child processes at once; `verbose` prints a
// line per finished run to stderr.
void runChildren(std::vector<ChildRun>& jobs, const std::string& scenario, int parallel, bool verbose);
// Read the run's summary.json and exit status into it (a crash or bad input
// becomes outcome "crashed"/"failed" with the reason).
void collectChild(ChildRun& run);
// Folder-safe label of a controller argument: "joint_pd", "/x/my.so" -> "my".
std::string controllerLabel(const std::string& controller);

// "a,[1,2],{b: 3}" -> {"a", "[1,2]", "{b: 3}"}: commas inside brackets, braces
// or quotes do not split.
std::vector<std::string> splitValues(const std::string& list);

}  // namespace pb::host
