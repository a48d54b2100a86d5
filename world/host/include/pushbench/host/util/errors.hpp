// Exceptions of the host. what() is always one line: "FILE: PLACE: PROBLEM".
#pragma once

#include <stdexcept>
#include <string>

namespace pb::host {

// A scenario file or a --set override is wrong (unknown key, wrong type, out of range, ...).
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A shared object is not a usable pushbench controller (missing symbol, ABI mismatch, ...),
// or a controller name cannot be resolved to a file.
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Anything else the host cannot do with its inputs (output folder not writable, ...).
class HostError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A wrong command line (unknown option, missing argument).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace pb::host
