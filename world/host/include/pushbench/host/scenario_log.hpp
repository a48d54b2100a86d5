// The scenario's `log:` section (docs/scenarios.md "log"): how the per-tick
// run log is stored and which channel groups it holds.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace YAML {
class Node;
}

namespace pb::host {

enum class LogFormat { Hdf5, Csv, None };

struct LogSettings {
  LogFormat format = LogFormat::Hdf5;
  std::vector<std::string> groups;  // channel groups to store; empty = all
  long chunk_rows = 1000;           // rows per HDF5 chunk (buffered in memory, written and flushed at once)
  long compression = 1;             // HDF5 deflate level 0..9 after byte shuffling (1: as small as 9 on this data, faster)
};

// The channel groups a run log has, in order (the runner declares exactly these).
const std::vector<std::string>& logGroupNames();

// Names the place of a node for a message: "FILE:LINE: log.format" (or "FILE: --set log.format").
using ScenarioPlace = std::function<std::string(const YAML::Node& node, const std::string& path)>;

// `node` is the `log:` map (undefined: defaults). Throws ScenarioError "PLACE: problem".
LogSettings parseLog(const YAML::Node& node, const ScenarioPlace& place);

const char* logFormatName(LogFormat f);

}  // namespace pb::host
