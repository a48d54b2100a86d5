// `pushbench sweep SCENARIO --set KEY=V1,V2,... --controller A ...` (docs/cli.md "sweep").
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "pushbench/host/batch/compare.hpp"
#include "pushbench/host/util/format.hpp"
#include "pushbench/host/report/reports.hpp"

namespace pb::cli {

namespace {

void printBest(const pb::host::SweepResult& s) {
  int at_width = 0;  // the "at" column: only on a grid of more than one axis
  if (s.keys.size() > 1)
    for (const auto& b : s.best) at_width = std::max(at_width, static_cast<int>(b.at.size()) + 2);
  std::printf("%-16s %-*s%28s %14s\n", "controller", at_width, at_width ? "at" : "", "largest amplitude survived",
              "runs survived");
  for (const auto& b : s.best) {
    const std::string runs = std::to_string(b.completed) + "/" + std::to_string(b.run_of.size());
    std::printf("%-16s %-*s%28s %14s\n", b.label.c_str(), at_width, b.at.c_str(), pb::host::formatOrNa(b.amplitude).c_str(),
                runs.c_str());
  }
  std::fputs(pb::host::configurationText(s.runs).c_str(), stdout);
  std::printf("written: %s/{sweep.md, sweep.csv}\n", s.out_dir.c_str());
}

// "[3/6] joint_pd disturbances.0.force=[0,0,-20]: fell at t=0.312 s (...)": the
// swept values of the point (the last n_axes of its --set) and how it ended.
void printProgress(std::size_t done, std::size_t total, const pb::host::ChildRun& run, std::size_t n_axes) {
  std::string values;
  for (std::size_t i = run.sets.size() - std::min(n_axes, run.sets.size()); i < run.sets.size(); ++i)
    values += (values.empty() ? "" : " ") + run.sets[i];
  const pb::host::RunResult& r = run.result;
  std::string how = r.outcome;
  if (!std::isnan(r.end_time)) how += " at t=" + pb::host::formatNumber(r.end_time, "%.3f") + " s";
  if (!r.reason.empty()) how += " (" + r.reason + ")";
  std::fprintf(stderr, "  [%zu/%zu] %s %s: %s\n", done, total, run.label.c_str(), values.c_str(), how.c_str());
}

}  // namespace

void registerSweep(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<pb::host::BatchOptions>();
  CLI::App* cmd = app.add_subcommand("sweep", "a grid of runs (--set KEY=V1,V2,...) in parallel child processes");
  addBatchOptions(*cmd, *o,
                  "KEY=V1,V2,... is a grid axis (commas inside [...], {...} or quotes do not split); a single value "
                  "is a fixed override; LABEL:KEY=VALUE a fixed override of one controller's runs");
  cmd->add_flag("--resume", o->resume,
                "keep the finished runs of an earlier sweep into DIR that ran the same (scenario, controller, "
                "configuration); run only the others");
  cmd->footer(
      "Runs the grid (every combination of the listed values, per controller) in parallel child\n"
      "processes. The first swept key is the amplitude: per controller, the largest |value| (norm,\n"
      "for a vector) whose run completed is reported, separately for every combination of the\n"
      "other swept values. Writes DIR (default runs/sweep-<scenario>/): sweep.csv, sweep.md, and\n"
      "one run folder per point, <controller>/<values> (e.g. force_0_-10_0). A key may be swept\n"
      "once. Without --resume DIR is made fresh; with it, an interrupted or extended sweep runs\n"
      "only the points it has no finished run of, and run folders no longer swept are removed.\n"
      "\n"
      "examples:\n"
      "  pushbench sweep scenarios/draco2_push_stand.yaml --set disturbances.0.force=[0,-10,0],[0,-14,0] "
      "--controller wblc_fixed --controller wblc_adaptive -j 2\n"
      "  pushbench sweep scenarios/draco2_push_stand.yaml --set disturbances.0.force=[0,-10,0],[0,-14,0],[0,-18,0] "
      "--controller wblc_fixed --controller wblc_adaptive -j 2 --resume\n"
      "\n"
      "exit codes: 0 every run completed or fell, 1 a run failed or crashed, 2 bad input (also a run's\n"
      "configuration refused by its controller)");
  cmd->callback([o, &exit_code] {
    pb::host::BatchOptions opts = *o;
    pb::host::SweepResult s = pb::host::planSweep(opts);
    std::string resumed;
    if (opts.resume)
      resumed = ", " + std::to_string(s.reused) + " finished earlier (resumed), " + std::to_string(s.runs.size() - s.reused) +
                " to run" + (s.removed_stale ? ", " + std::to_string(s.removed_stale) + " stale run folders removed" : "");
    std::fprintf(stderr, "sweep: %zu runs%s, %d at once\n", s.runs.size(), resumed.c_str(), opts.parallel);
    const std::size_t n_axes = s.keys.size();
    opts.on_run_done = [n_axes](std::size_t done, std::size_t total, const pb::host::ChildRun& run) {
      printProgress(done, total, run, n_axes);
    };
    pb::host::runSweep(s, opts);
    pb::host::writeSweepReport(s);
    printBest(s);
    exit_code = pb::host::batchExitCode(s.runs);
  });
}

}  // namespace pb::cli
