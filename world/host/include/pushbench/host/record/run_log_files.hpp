// The files a run log is stored in (scenario `log.format`): log.h5 / log.csv
// for the data, timing.h5 / timing.csv for the wall-clock channels, nothing for
// `none`.
#pragma once

#include <filesystem>
#include <vector>

#include "pushbench/host/record/run_log.hpp"
#include "pushbench/host/scenario/scenario_log.hpp"

namespace pb::host {

// Keeps the selected groups of both logs and opens their writers in `dir`.
// Throws LogWriteError when a file cannot be created.
void openRunLogs(const LogSettings& settings, const std::filesystem::path& dir, RunLog& data, RunLog& timing,
                 const std::vector<LogAttribute>& attributes);

// The data log file of a run folder (log.h5, else log.csv), or "" if it has none.
std::filesystem::path runLogFile(const std::filesystem::path& run_dir);

}  // namespace pb::host
