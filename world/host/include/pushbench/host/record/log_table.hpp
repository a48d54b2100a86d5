// A run's data log read back into columns (for the compare plots).
#pragma once

#include <string>
#include <vector>

namespace pb::host {

struct LogTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> columns;  // columns[i] belongs to header[i]
  // The column of that name, or nullptr.
  const std::vector<double>* column(const std::string& name) const;
};

// The data log of the run folder `run_dir` (any format openRunLog reads); a
// folder without a readable log gives an empty table.
LogTable readLogTable(const std::string& run_dir);

}  // namespace pb::host
