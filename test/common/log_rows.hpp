// A run's data log (either format, read by the host's reader) as rows, for
// tests that walk a log tick by tick.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "pushbench/host/record/log_reader.hpp"

namespace pbtest {

struct LogRows {
  std::vector<std::string> header;          // channel names, log order
  std::vector<std::vector<double>> rows;    // rows[tick][channel]

  // Index of a channel; throws if the log has none of that name.
  std::size_t col(const std::string& name) const {
    for (std::size_t k = 0; k < header.size(); ++k)
      if (header[k] == name) return k;
    throw std::runtime_error("log has no column " + name);
  }
  double at(std::size_t r, const std::string& name) const { return rows[r][col(name)]; }
};

inline LogRows readLogRows(const std::filesystem::path& run_dir) {
  const auto log = pb::host::openRunLog(run_dir);
  LogRows out;
  out.header = log->channels();
  out.rows.assign(log->rows(), std::vector<double>(out.header.size()));
  for (std::size_t k = 0; k < out.header.size(); ++k)
    for (std::size_t r = 0; r < log->rows(); ++r) out.rows[r][k] = log->column(k)[r];
  return out;
}

}  // namespace pbtest
