// `pushbench model inspect URDF [--q ...] [--v ...] [--json]` (docs/model.md).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace pb::cli {

struct ModelInspectArgs {
  std::string urdf, q, v;  // q, v: comma-separated values ("" = neutral / zero)
  bool json = false;
};

// The options of `model inspect` on `cmd` (the main CLI and runModelInspect share them).
void addModelInspectOptions(CLI::App& cmd, ModelInspectArgs& args);

// Runs it. Returns the exit code: 0 ok, 2 bad input (one line on stderr).
int modelInspect(const ModelInspectArgs& args);

// Standalone entry: argv[0] is "inspect", the rest are its options.
int runModelInspect(int argc, char** argv);

}  // namespace pb::cli
