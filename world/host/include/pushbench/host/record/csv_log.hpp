// The CSV run log: a quoted header row, then one row per control tick, numbers
// as %.17g (exact round trip), the file flushed after every row so a crash
// loses at most the tick in progress. Also the writer of `pushbench export --csv`.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "pushbench/host/record/run_log.hpp"

namespace pb::host {

class CsvLog final : public LogWriter {
 public:
  // Creates (truncates) the file and writes the header row. `flush_every_row`
  // keeps the file complete up to the last row (a run log); an export need not.
  // Throws HostError naming the file and the errno text.
  CsvLog(const std::string& path, const std::vector<std::string>& columns, bool flush_every_row = true);
  ~CsvLog() override;
  CsvLog(const CsvLog&) = delete;
  CsvLog& operator=(const CsvLog&) = delete;

  void writeRow(const double* values) override;
  void close() override;
  std::size_t columns() const { return columns_; }

 private:
  [[noreturn]] void fail(const char* what, int err);
  std::FILE* f_ = nullptr;
  std::string path_;
  std::size_t columns_ = 0;
  bool flush_every_row_ = true;
  std::vector<char> row_;  // sized once: up to 32 bytes per %.17g value + separator
};

}  // namespace pb::host
