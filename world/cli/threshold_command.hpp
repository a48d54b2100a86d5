// `pushbench threshold`: per-controller survival threshold by bisection (docs/cli.md).
#pragma once

namespace pb::cli {

// argv holds the arguments after the command word; returns the exit code
// (0 every run completed or fell, 1 a run failed or crashed); bad input throws.
int thresholdCommand(int argc, char** argv);

}  // namespace pb::cli
