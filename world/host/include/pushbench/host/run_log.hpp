// log.csv as one channel table: each column is a name and the address of the
// double it is read from, so the header and every row come from the same list
// and cannot drift apart. Sources are read when a row is written (after the
// tick's quantities are in place); they must outlive the log.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "pushbench/host/csv_log.hpp"

namespace pb::host {

class RunLog {
 public:
  // Declaring columns (before open()).
  void add(std::string name, const double* source);
  void addXyz(const std::string& prefix, const double* source);   // prefix.{x,y,z}
  void addWxyz(const std::string& prefix, const double* source);  // prefix.{w,x,y,z}
  // Creates the file and writes the header. Throws HostError.
  void open(const std::string& path);
  // One row from the current values of every source. Does not allocate.
  void writeRow();
  const std::vector<std::string>& columns() const { return names_; }

 private:
  std::vector<std::string> names_;
  std::vector<const double*> sources_;
  std::unique_ptr<CsvLog> csv_;
};

}  // namespace pb::host
