#include "pushbench/host/record/csv_log.hpp"

#include <cerrno>
#include <cstring>

#include "pushbench/host/util/errors.hpp"

namespace pb::host {

namespace {
constexpr std::size_t kMaxNumber = 32;  // "-1.2345678901234567e-308" is 24 characters
}

CsvLog::CsvLog(const std::string& path, const std::vector<std::string>& columns, bool flush_every_row)
    : path_(path), columns_(columns.size()), flush_every_row_(flush_every_row), row_(columns.size() * kMaxNumber + 2) {
  f_ = std::fopen(path.c_str(), "wb");
  if (!f_) fail("cannot create the log", errno);
  std::string header;
  for (std::size_t i = 0; i < columns.size(); ++i) header += (i ? ",\"" : "\"") + columns[i] + "\"";
  header += "\n";
  if (std::fwrite(header.data(), 1, header.size(), f_) != header.size()) fail("cannot write the log", errno);
  if (std::fflush(f_) != 0) fail("cannot write the log", errno);
}

CsvLog::~CsvLog() {
  if (f_) std::fclose(f_);
}

void CsvLog::fail(const char* what, int err) {
  if (f_) std::fclose(f_);
  f_ = nullptr;
  throw LogWriteError(path_ + ": " + what + ": " + std::strerror(err ? err : EIO));
}

void CsvLog::writeRow(const double* values) {
  if (!f_) throw HostError(path_ + ": internal error: row written after close");
  std::size_t used = 0;
  for (std::size_t i = 0; i < columns_; ++i) {
    if (i > 0) row_[used++] = ',';
    used += static_cast<std::size_t>(std::snprintf(row_.data() + used, kMaxNumber, "%.17g", values[i]));
  }
  row_[used++] = '\n';
  errno = 0;
  if (std::fwrite(row_.data(), 1, used, f_) != used) fail("cannot write the log", errno);
  if (flush_every_row_ && std::fflush(f_) != 0) fail("cannot write the log", errno);
}

void CsvLog::close() {
  if (!f_) return;
  errno = 0;
  const bool flushed = std::fflush(f_) == 0;
  const int err = errno;
  const bool closed = std::fclose(f_) == 0;
  f_ = nullptr;
  if (!flushed || !closed) throw LogWriteError(path_ + ": cannot write the log: " + std::strerror(err ? err : errno ? errno : EIO));
}

}  // namespace pb::host
