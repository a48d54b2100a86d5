#include "pushbench/host/csv_log.hpp"

#include <cerrno>
#include <cstring>

#include "pushbench/host/errors.hpp"

namespace pb::host {

namespace {
constexpr std::size_t kMaxNumber = 32;  // "-1.2345678901234567e-308" is 24 characters
}

CsvLog::CsvLog(const std::string& path, const std::vector<std::string>& columns)
    : path_(path), columns_(columns.size()), row_(columns.size() * kMaxNumber + 2) {
  f_ = std::fopen(path.c_str(), "wb");
  if (!f_) throw HostError(path + ": cannot write the log: " + std::strerror(errno));
  std::string header;
  for (std::size_t i = 0; i < columns.size(); ++i) header += (i ? "," : "") + columns[i];
  header += "\n";
  std::fwrite(header.data(), 1, header.size(), f_);
  std::fflush(f_);
}

CsvLog::~CsvLog() {
  if (f_) std::fclose(f_);
}

void CsvLog::add(double v) {
  if (in_row_ >= columns_) return;  // endRow() reports the mismatch
  if (in_row_ > 0) row_[used_++] = ',';
  used_ += static_cast<std::size_t>(std::snprintf(row_.data() + used_, kMaxNumber, "%.17g", v));
  ++in_row_;
}

void CsvLog::endRow() {
  if (in_row_ != columns_)
    throw HostError(path_ + ": internal error: row has " + std::to_string(in_row_) + " values for " +
                    std::to_string(columns_) + " columns");
  row_[used_++] = '\n';
  std::fwrite(row_.data(), 1, used_, f_);
  std::fflush(f_);
  used_ = 0;
  in_row_ = 0;
}

}  // namespace pb::host
