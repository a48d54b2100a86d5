#include "pushbench/host/log_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace pb::host {

const std::vector<double>* LogTable::column(const std::string& name) const {
  auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? nullptr : &columns[static_cast<std::size_t>(it - header.begin())];
}

LogTable readLogTable(const std::string& path) {
  LogTable l;
  std::ifstream in(path);
  std::string line, cell;
  if (!std::getline(in, line)) return l;
  std::stringstream hs(line);
  while (std::getline(hs, cell, ',')) l.header.push_back(cell);
  l.columns.resize(l.header.size());
  while (std::getline(in, line)) {
    std::size_t i = 0;
    const char* p = line.c_str();
    while (*p && i < l.columns.size()) {
      char* end = nullptr;
      l.columns[i++].push_back(std::strtod(p, &end));
      p = *end == ',' ? end + 1 : end;
    }
    for (; i < l.columns.size(); ++i) l.columns[i].push_back(NAN);
  }
  return l;
}

}  // namespace pb::host
