// The HDF5 run log (docs/cli.md "Run log"): one 2-D dataset [rows, channels]
// per channel group, chunked per channel along time (chunk_rows x 1) with
// byte shuffling and deflate, attributes "channels", "units", "description";
// the file's root attributes carry what the run was (scenario, controller).
// Rows are buffered per chunk in memory and written, then flushed, once per
// chunk, so the tick itself only copies doubles. No object timestamps are
// stored: identical runs give identical files, byte for byte.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "pushbench/host/run_log.hpp"

namespace pb::host {

class Hdf5Log final : public LogWriter {
 public:
  // Creates (truncates) the file with its datasets and attributes. Throws
  // LogWriteError "FILE: cannot write the log: REASON".
  Hdf5Log(const std::string& path, const std::vector<LogGroup>& groups, const std::vector<LogAttribute>& attributes,
          long chunk_rows, int compression);
  ~Hdf5Log() override;
  Hdf5Log(const Hdf5Log&) = delete;
  Hdf5Log& operator=(const Hdf5Log&) = delete;

  void writeRow(const double* values) override;
  void close() override;

 private:
  struct Dataset {
    std::int64_t id = -1;
    std::size_t first = 0, width = 0;  // the group's span of a row
    std::vector<double> buffer;        // chunk_rows x width, row-major
  };
  void writeChunk();
  [[noreturn]] void fail(const std::string& what);
  void release();

  std::string path_;
  std::int64_t file_ = -1;
  std::vector<Dataset> sets_;
  std::size_t chunk_rows_ = 0, buffered_ = 0;
  unsigned long long written_ = 0;
};

}  // namespace pb::host
