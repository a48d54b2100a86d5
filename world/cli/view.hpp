// `pushbench view`: the browser replay of runs (docs/cli.md "view").
#pragma once

namespace pb::cli {

// argv after "view". Returns the exit code; throws UsageError / HostError.
int runView(int argc, char** argv);

}  // namespace pb::cli
