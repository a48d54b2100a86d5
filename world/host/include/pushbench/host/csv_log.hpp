// The per-tick log: one CSV row per control tick, numbers as %.17g (exact
// round trip), the file flushed after every row so a crash loses at most the
// tick in progress.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace pb::host {

class CsvLog {
 public:
  // Creates (truncates) the file and writes the header row. Throws HostError.
  CsvLog(const std::string& path, const std::vector<std::string>& columns);
  ~CsvLog();
  CsvLog(const CsvLog&) = delete;
  CsvLog& operator=(const CsvLog&) = delete;

  void add(double v);  // next column of the current row
  void add(const double* v, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) add(v[i]);
  }
  // Write the row (must have exactly as many values as columns) and flush.
  void endRow();
  std::size_t columns() const { return columns_; }

 private:
  std::FILE* f_ = nullptr;
  std::string path_;
  std::size_t columns_ = 0, in_row_ = 0;
  std::vector<char> row_;  // sized once: 25 bytes per %.17g value + separator
  std::size_t used_ = 0;
};

}  // namespace pb::host
