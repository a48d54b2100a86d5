#include "pushbench/host/record/log_table.hpp"

#include <algorithm>

#include "pushbench/host/util/errors.hpp"
#include "pushbench/host/record/log_reader.hpp"

namespace pb::host {

const std::vector<double>* LogTable::column(const std::string& name) const {
  auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? nullptr : &columns[static_cast<std::size_t>(it - header.begin())];
}

LogTable readLogTable(const std::string& run_dir) {
  LogTable l;
  std::unique_ptr<LogReader> log;
  try {
    log = openRunLog(run_dir);
  } catch (const HostError&) {
    return l;  // no log, or one that cannot be read: no plot
  }
  l.header = log->channels();
  for (std::size_t c = 0; c < l.header.size(); ++c) l.columns.push_back(log->column(c));
  return l;
}

}  // namespace pb::host
