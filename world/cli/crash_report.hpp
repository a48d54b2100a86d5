// A crash inside a run (usually the plugin) is reported with the signal and
// the simulation time; the log is on disk up to the crash (a CSV log is
// flushed every tick, an HDF5 log's buffered rows are written by the handler).
#pragma once

#include <string>

namespace pb::cli {

// Installs handlers for SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT that print
// "pushbench: run crashed with SIG at t=T s; log kept in DIR" and re-raise
// ("pushbench: run crashed with SIG before the run folder was made" until
// setCrashReportFolder; no "at t=" before the run's first tick). Once the
// run's record is final (pb::host::settledExitCode), a crash (in destroy())
// ends the process with the record's exit code instead, and says so.
void installCrashReport();
// The run folder the crash message names.
void setCrashReportFolder(const std::string& log_dir);

}  // namespace pb::cli
