// `pushbench export RUN --csv` (docs/cli.md): a run's data log as CSV, for
// PlotJuggler, spreadsheets and tools that do not read HDF5.
#include <fnmatch.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "commands.hpp"
#include "pushbench/host/record/csv_log.hpp"
#include "pushbench/host/util/errors.hpp"
#include "pushbench/host/util/format.hpp"
#include "pushbench/host/record/log_reader.hpp"
#include "pushbench/host/record/run_folder.hpp"

namespace fs = std::filesystem;

namespace pb::cli {

namespace {

struct ExportArgs {
  std::string run;
  bool csv = false;
  long every = 1;
  std::vector<std::string> channels;  // globs
  double from = -INFINITY, to = INFINITY;
  std::string out;
};

int exportRun(const ExportArgs& a) {
  using pb::host::UsageError;
  if (!a.csv) throw UsageError("export: say the format: --csv");
  if (a.every < 1) throw UsageError("export: --every " + std::to_string(a.every) + ": must be >= 1");
  if (!(a.from <= a.to)) throw UsageError("export: --from must be <= --to");
  const auto log = pb::host::openRunLog(a.run);
  const auto& names = log->channels();
  // "time" first, then the matching channels in log order.
  std::vector<std::size_t> cols = {0};
  std::vector<char> used(names.size(), 0);
  used[0] = 1;
  for (const auto& glob : a.channels) {
    bool any = false;
    for (std::size_t c = 0; c < names.size(); ++c)
      if (fnmatch(glob.c_str(), names[c].c_str(), 0) == 0) {
        any = true;
        if (!used[c]) used[c] = 1;
      }
    if (!any) throw UsageError("export: --channels " + glob + ": no channel of " + a.run + " matches");
  }
  if (a.channels.empty()) std::fill(used.begin(), used.end(), 1);
  for (std::size_t c = 1; c < names.size(); ++c)
    if (used[c]) cols.push_back(c);
  std::vector<std::string> header;
  for (std::size_t c : cols) header.push_back(names[c]);

  const std::vector<double>& time = log->column(0);
  // A range that holds no tick of the log is a mistake, not an empty result: refused before anything is written.
  if (std::none_of(time.begin(), time.end(), [&](double t) { return t >= a.from && t <= a.to; }))
    throw UsageError("export: --from " + pb::host::formatNumber(a.from, "%g") + " --to " + pb::host::formatNumber(a.to, "%g") +
                     ": no row of " + a.run + " in that range (its log covers " +
                     (time.empty() ? std::string("no time at all")
                                   : "[" + pb::host::formatNumber(time.front(), "%g") + ", " +
                                         pb::host::formatNumber(time.back(), "%g") + "] s") +
                     ")");
  const std::string out = a.out.empty() ? (fs::path(a.run) / "export.csv").string() : a.out;
  pb::host::claimOutputFile(out);  // in a run folder: listed in its manifest, so a later run may replace it
  pb::host::CsvLog csv(out, header, false);
  std::vector<double> row(cols.size());
  long selected = 0, written = 0;
  for (std::size_t r = 0; r < log->rows(); ++r) {
    if (time[r] < a.from || time[r] > a.to) continue;
    if (selected++ % a.every != 0) continue;
    for (std::size_t i = 0; i < cols.size(); ++i) row[i] = log->column(cols[i])[r];
    csv.writeRow(row.data());
    ++written;
  }
  csv.close();
  std::printf("written: %s (%ld rows, %zu channels)\n", out.c_str(), written, cols.size());
  return kOk;
}

}  // namespace

void registerExport(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<ExportArgs>();
  CLI::App* cmd = app.add_subcommand("export", "a run's data log as CSV (for PlotJuggler, spreadsheets)");
  cmd->add_option("RUN", a->run, "run folder (with log.h5 or log.csv)")->required();
  cmd->add_flag("--csv", a->csv, "write CSV: a quoted header row, then one row per tick, numbers as %.17g");
  cmd->add_option("--every", a->every, "keep every N-th row (default 1: all)")->type_name("N");
  cmd->add_option("--channels", a->channels, "channels to keep, shell globs (time is always kept)")
      ->delimiter(',')
      ->type_name("GLOB,...");
  cmd->add_option("--from", a->from, "first time kept [s]")->type_name("T");
  cmd->add_option("--to", a->to, "last time kept [s]")->type_name("T");
  cmd->add_option("--out", a->out, "output file (default RUN/export.csv)")->type_name("FILE");
  cmd->footer(
      "examples:\n"
      "  pushbench export runs/draco2_hang-joint_pd --csv\n"
      "  pushbench export runs/draco2_hang-joint_pd --csv --every 10 --channels 'base.pos.*,q.*' --from 1 --to 2 "
      "--out runs/draco2_hang-joint_pd/q_1-2s.csv\n"
      "\n"
      "exit codes: 0 written, 2 bad input (no such run or log, a glob matching no channel, a time range with no row)");
  cmd->callback([a, &exit_code] { exit_code = exportRun(*a); });
}

}  // namespace pb::cli
