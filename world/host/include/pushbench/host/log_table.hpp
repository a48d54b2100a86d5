// log.csv read back into columns (for the compare plots).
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

// A missing file gives an empty table; a truncated last row is padded with NaN.
LogTable readLogTable(const std::string& path);

}  // namespace pb::host
