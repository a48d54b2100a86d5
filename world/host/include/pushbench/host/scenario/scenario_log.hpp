// Settings of the scenario's `log:` section (docs/scenarios.md "Log"): how the
// per-tick run log is stored and which channel groups it holds. Parsed by
// world/host/src/scenario/scenario_log.cpp.
#pragma once

#include <string>
#include <vector>

namespace pb::host {

enum class LogFormat { Hdf5, Csv, None };

struct LogSettings {
  LogFormat format = LogFormat::Hdf5;
  std::vector<std::string> groups;  // channel groups to store; empty = all
  long chunk_rows = 1000;           // rows per HDF5 chunk (buffered in memory, written and flushed at once)
  long compression = 1;             // HDF5 deflate level 0..9 after byte shuffling (1: as small as 9 on this data, faster)
  // `log.precision`: groups whose values the HDF5 log stores as float32
  // (rounded to nearest: relative error <= 2^-24, lossy); empty = every value
  // as the double it was (lossless, the default).
  std::vector<std::string> float32_groups;
};

// The channel groups a run log has, in order (the runner declares exactly these).
const std::vector<std::string>& logGroupNames();

}  // namespace pb::host
