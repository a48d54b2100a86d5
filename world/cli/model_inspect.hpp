// `pushbench model inspect URDF [--q ...] [--v ...] [--json]` (docs/model.md).
#pragma once

namespace pb::cli {

// argv[0] is "inspect". Returns the process exit code: 0 ok, 2 bad input.
int runModelInspect(int argc, char** argv);

}  // namespace pb::cli
