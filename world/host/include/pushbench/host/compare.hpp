// `pushbench compare` and `pushbench sweep` (docs/cli.md): many runs of one
// scenario, each in its own child process (`pushbench run ...` re-executed),
// so that a crashing or NaN-producing controller fails its own run only.
#pragma once

#include <string>
#include <vector>

#include "pushbench/host/errors.hpp"

namespace pb::host {

// Both return the process exit code (0: every run completed or fell; 1: some
// run failed or crashed; 2 is thrown as UsageError / ScenarioError). argv
// holds the arguments after the command word.
int compareCommand(int argc, char** argv);
int sweepCommand(int argc, char** argv);

// "a,[1,2],{b: 3}" -> {"a", "[1,2]", "{b: 3}"}: commas inside brackets, braces
// or quotes do not split.
std::vector<std::string> splitValues(const std::string& list);

}  // namespace pb::host
