#include "pushbench/host/record/log_reader.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "pushbench/host/util/errors.hpp"
#include "pushbench/host/record/run_log_files.hpp"

namespace pb::host {

namespace fs = std::filesystem;

long LogReader::find(const std::string& name) const {
  const auto& ch = channels();
  for (std::size_t i = 0; i < ch.size(); ++i)
    if (ch[i] == name) return static_cast<long>(i);
  return -1;
}

std::unique_ptr<LogReader> readCsvLog(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw HostError(file.string() + ": cannot read the log: " + std::strerror(errno));
  auto log = std::make_unique<TableLog>();
  std::string line;
  if (!std::getline(in, line) || line.empty()) throw HostError(file.string() + ": line 1: no header row");
  {
    std::stringstream hs(line);
    std::string cell;
    while (std::getline(hs, cell, ',')) {
      if (!cell.empty() && cell.back() == '\r') cell.pop_back();
      if (cell.size() >= 2 && cell.front() == '"' && cell.back() == '"') cell = cell.substr(1, cell.size() - 2);
      log->names.push_back(cell);
    }
  }
  if (log->names.empty() || log->names[0] != "time")
    throw HostError(file.string() + ": line 1: the first column must be 'time'");
  const std::size_t n = log->names.size();
  log->cols.resize(n);
  std::vector<double> row(n);
  std::size_t line_no = 1;
  bool short_row = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (short_row)  // only the last row may be cut short
      throw HostError(file.string() + ": line " + std::to_string(line_no - 1) + ": expected " + std::to_string(n) +
                      " values");
    const char* p = line.c_str();
    std::size_t i = 0;
    for (; i < n && *p; ++i) {
      char* end = nullptr;
      row[i] = std::strtod(p, &end);
      if (end == p) throw HostError(file.string() + ": line " + std::to_string(line_no) + ": column '" + log->names[i] +
                                    "': not a number");
      p = *end == ',' ? end + 1 : end;
    }
    if (i < n) {
      short_row = true;
      continue;
    }
    for (std::size_t c = 0; c < n; ++c) log->cols[c].push_back(row[c]);
    ++log->n_rows;
  }
  return log;
}

std::unique_ptr<LogReader> openRunLog(const fs::path& run_dir) {
  const fs::path file = runLogFile(run_dir);
  if (file.empty()) throw HostError(run_dir.string() + ": no run log (log.h5 or log.csv) in this folder");
  return file.extension() == ".h5" ? readHdf5Log(file) : readCsvLog(file);
}

}  // namespace pb::host
