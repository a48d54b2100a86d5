#include "pushbench/host/record/run_log_files.hpp"

#include "pushbench/host/record/csv_log.hpp"
#include "pushbench/host/record/hdf5_log.hpp"
#include "pushbench/host/record/run_folder.hpp"

namespace fs = std::filesystem;

namespace pb::host {

namespace {

void openOne(const LogSettings& s, const fs::path& stem, RunLog& log, const std::vector<LogAttribute>& attributes) {
  if (log.columns().empty()) return;  // e.g. no wall-clock channels, or the group not selected
  if (s.format != LogFormat::None) claimOutputFile(stem.string() + (s.format == LogFormat::Hdf5 ? ".h5" : ".csv"));
  switch (s.format) {
    case LogFormat::Hdf5:
      log.open(std::make_unique<Hdf5Log>(stem.string() + ".h5", log.groups(), attributes,
                                         Hdf5LogOptions{s.chunk_rows, static_cast<int>(s.compression), s.float32_groups}));
      break;
    case LogFormat::Csv: log.open(std::make_unique<CsvLog>(stem.string() + ".csv", log.columns())); break;
    case LogFormat::None: break;
  }
}

}  // namespace

void openRunLogs(const LogSettings& s, const fs::path& dir, RunLog& data, RunLog& timing,
                 const std::vector<LogAttribute>& attributes) {
  data.keepGroups(s.groups);
  timing.keepGroups(s.groups);
  openOne(s, dir / "log", data, attributes);
  openOne(s, dir / "timing", timing, attributes);
}

fs::path runLogFile(const fs::path& run_dir) {
  std::error_code ec;
  for (const char* name : {"log.h5", "log.csv"})
    if (fs::is_regular_file(run_dir / name, ec)) return run_dir / name;
  return {};
}

}  // namespace pb::host
