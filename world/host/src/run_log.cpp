#include "pushbench/host/run_log.hpp"

#include "pushbench/host/errors.hpp"

namespace pb::host {

void RunLog::add(std::string name, const double* source) {
  if (csv_) throw HostError("log.csv: internal error: column " + name + " declared after the header was written");
  names_.push_back(std::move(name));
  sources_.push_back(source);
}

void RunLog::addXyz(const std::string& prefix, const double* source) {
  const char* axes[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) add(prefix + "." + axes[i], source + i);
}

void RunLog::addWxyz(const std::string& prefix, const double* source) {
  const char* axes[] = {"w", "x", "y", "z"};
  for (int i = 0; i < 4; ++i) add(prefix + "." + axes[i], source + i);
}

void RunLog::open(const std::string& path) { csv_ = std::make_unique<CsvLog>(path, names_); }

void RunLog::writeRow() {
  for (const double* s : sources_) csv_->add(*s);
  csv_->endRow();
}

}  // namespace pb::host
