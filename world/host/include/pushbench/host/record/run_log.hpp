// The per-tick run log as one channel table: each channel is a name, a unit and
// the address of the double it is read from, declared in groups (state, joints,
// contacts, ...), so the header, the datasets and every row come from the same
// list and cannot drift apart. Sources are read when a row is written (after
// the tick's quantities are in place); they must outlive the log.
//
// Storage is a LogWriter (CSV, HDF5; docs/cli.md "Run log"): the groups are
// handed to it once at open(), then one row of all channels, in declaration
// order, per tick.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "pushbench/host/util/errors.hpp"

namespace pb::host {

// The data of a run could not be stored (full disk, I/O error): the run fails
// with this message ("FILE: cannot write the log: ERRNO TEXT").
class LogWriteError : public HostError {
 public:
  using HostError::HostError;
};

// Wall-clock channels (telemetry named "*_us" or "*.us", in microseconds)
// differ between identical runs; they are stored apart from the data.
bool isTimingChannel(const std::string& telemetry_name);

// One group of channels: a dataset of an HDF5 log, consecutive columns of a CSV log.
struct LogGroup {
  std::string name;         // e.g. "joints"
  std::string description;  // what the group holds (an HDF5 attribute)
  std::vector<std::string> channels;
  std::vector<std::string> units;  // per channel, SI ("m", "N m", "rad/s"; "" for a pure number)
  std::vector<const double*> sources;
};

// Things stored with the data (the HDF5 file's root attributes; not in a CSV log).
struct LogAttribute {
  std::string name, value;
};

// Where rows go. Every failure to write, flush or close throws HostError naming
// the file and the errno text (LogWriteError), so a run whose data is lost cannot pass as complete.
class LogWriter {
 public:
  virtual ~LogWriter() = default;
  // One row: every channel of every group, in declaration order. Does not
  // allocate per call (a writer may allocate once per buffered chunk).
  virtual void writeRow(const double* values) = 0;
  // Flushes what is buffered and closes the file; the last chance to report an error.
  virtual void close() = 0;
};

class RunLog {
 public:
  // Starts a group: the channels added next belong to it.
  void group(std::string name, std::string description);
  // Declaring channels (before open()). A name with a comma, a quote or a
  // control character is refused (HostError): it could not be written as one
  // CSV header cell nor matched by `export --channels`.
  void add(std::string name, const double* source, const char* unit = "");
  void addXyz(const std::string& prefix, const double* source, const char* unit);   // prefix.{x,y,z}
  void addWxyz(const std::string& prefix, const double* source);                    // prefix.{w,x,y,z}
  // Keeps only the named groups (before open(); an empty list keeps all).
  void keepGroups(const std::vector<std::string>& names);
  // Hands the groups to a writer; rows go to it from now on. Without a
  // writer (format none) rows are dropped.
  void open(std::unique_ptr<LogWriter> writer);
  // One row from the current values of every source. Does not allocate.
  void writeRow();
  // Closes the writer (HostError if the data could not be written). Idempotent.
  void close();
  bool isOpen() const { return writer_ != nullptr; }

  const std::vector<LogGroup>& groups() const { return groups_; }
  // Every channel name, in row order.
  std::vector<std::string> columns() const;

 private:
  std::vector<LogGroup> groups_;
  std::vector<const double*> sources_;  // all groups, row order
  std::vector<double> row_;
  std::unique_ptr<LogWriter> writer_;
};

// For a crash handler: writes the rows the open logs still buffer and closes
// them, best effort (not async-signal-safe: call it only on the way out).
void saveRunLogAfterCrash() noexcept;

// "" if `name` can be a log channel name, else why not.
std::string channelNameProblem(const std::string& name);

}  // namespace pb::host
