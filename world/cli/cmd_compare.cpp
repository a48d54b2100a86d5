// `pushbench compare SCENARIO --controller A --controller B ...` (docs/cli.md "compare").
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "pushbench/host/batch/compare.hpp"
#include "pushbench/host/util/format.hpp"
#include "pushbench/host/report/reports.hpp"
#include "pushbench/host/report/walking_report.hpp"

namespace pb::cli {

namespace {

void printTable(const pb::host::CompareResult& c) {
  using pb::host::formatOrNa;
  std::printf("%-16s %-9s %8s %11s %11s %11s %9s %9s  %s\n", "controller", "outcome", "end[s]", "IAE[m s]", "d_max[m]",
              "peak[m]", "settle[s]", "tick[us]", "reason");
  for (const auto& run : c.runs) {
    const auto& r = run.result;
    std::printf("%-16s %-9s %8s %11s %11s %11s %9s %9s  %s\n", run.label.c_str(), r.outcome.c_str(),
                formatOrNa(r.end_time, "%.3f").c_str(), formatOrNa(r.metrics.iae).c_str(), formatOrNa(r.metrics.d_max).c_str(),
                formatOrNa(r.metrics.peak_deviation).c_str(), formatOrNa(r.metrics.settling_time).c_str(),
                formatOrNa(r.tick_median_us).c_str(), r.reason.c_str());
  }
  std::fputs(pb::host::configurationText(c.runs).c_str(), stdout);
  std::fputs(pb::host::walkingText(c.runs).c_str(), stdout);
  std::printf("written: %s/{compare.md, compare.csv, *.svg}\n", c.out_dir.c_str());
}

}  // namespace

void registerCompare(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<pb::host::BatchOptions>();
  CLI::App* cmd = app.add_subcommand("compare", "A/B runs of one scenario, each controller in its own child process");
  addBatchOptions(*cmd, *o,
                  "override a scenario key for every run (as in `run`); LABEL:KEY=VALUE for one controller's run only");
  cmd->footer(
      "Runs every controller on the identical scenario, each in its own child process (a crash\n"
      "fails that run only), prints a table and writes into DIR (default runs/compare-<scenario>/):\n"
      "<controller>/ run folders, compare.csv, compare.md, com_x.svg, com_y.svg, com_z.svg,\n"
      "gains_<controller>.svg, force_estimate.svg. The table and compare.md say which configuration\n"
      "each controller got (its file and the controller overrides).\n"
      "\n"
      "examples:\n"
      "  pushbench compare scenarios/draco2_push_stand.yaml --controller wblc_fixed --controller wblc_adaptive -j 2\n"
      "  pushbench compare scenarios/draco2_push_stand.yaml --controller wblc_fixed --controller wblc_adaptive@paper "
      "--controller wblc_adaptive@inv --set inv:controller.adaptation.law=invariant --out runs/compare-laws -j 2\n"
      "\n"
      "exit codes: 0 every run completed or fell, 1 a run failed or crashed, 2 bad input (also a run's\n"
      "configuration refused by its controller)");
  cmd->callback([o, &exit_code] {
    const pb::host::CompareResult c = pb::host::compare(*o);
    pb::host::writeCompareReport(c);
    printTable(c);
    exit_code = pb::host::batchExitCode(c.runs);
  });
}

}  // namespace pb::cli
