// Read access to a run's per-tick log, independent of how it is stored.
//
// A log is a table: one row per control tick, one named channel per column
// (docs/cli.md "Run log"). Consumers (the trajectory exporter, plots)
// see only this interface, so the storage format of the log can change
// without touching them: openRunLog() picks the reader for what the run
// folder holds.
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace pb::host {

class LogReader {
 public:
  virtual ~LogReader() = default;
  // Channel names in log order (the first one is "time").
  virtual const std::vector<std::string>& channels() const = 0;
  // Number of rows (ticks) in the log.
  virtual std::size_t rows() const = 0;
  // The whole column of channel index `c` (< channels().size()), rows() values.
  virtual const std::vector<double>& column(std::size_t c) const = 0;
  // Index of a channel by name, or -1 if the log has no such channel.
  long find(const std::string& name) const;
};

// A fully read log, column-major (what the readers below return).
class TableLog final : public LogReader {
 public:
  std::vector<std::string> names;
  std::vector<std::vector<double>> cols;
  std::size_t n_rows = 0;
  const std::vector<std::string>& channels() const override { return names; }
  std::size_t rows() const override { return n_rows; }
  const std::vector<double>& column(std::size_t c) const override { return cols.at(c); }
};

// The log of the run folder `run_dir`. Throws HostError "FILE: PLACE: PROBLEM"
// if there is no log or it is malformed (a short last row, from a run killed
// mid-write, is dropped, not an error).
std::unique_ptr<LogReader> openRunLog(const std::filesystem::path& run_dir);

// A CSV log as written by CsvLog (header row, quoted or not, then one row of numbers per tick).
std::unique_ptr<LogReader> readCsvLog(const std::filesystem::path& file);

// An HDF5 log as written by Hdf5Log: every channel group's dataset, in the
// writer's group order, as one table.
std::unique_ptr<LogReader> readHdf5Log(const std::filesystem::path& file);

}  // namespace pb::host
