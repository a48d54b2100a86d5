// `pushbench sweep SCENARIO --set KEY=V1,V2,... --controller A ...` (docs/cli.md "sweep").
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "pushbench/host/compare.hpp"
#include "pushbench/host/format.hpp"
#include "pushbench/host/reports.hpp"

namespace pb::cli {

namespace {

void printBest(const pb::host::SweepResult& s) {
  std::printf("%-16s %28s %14s\n", "controller", "largest amplitude survived", "runs survived");
  for (const auto& b : s.best) {
    const std::string runs = std::to_string(b.completed) + "/" + std::to_string(s.grid.size());
    std::printf("%-16s %28s %14s\n", b.label.c_str(), pb::host::formatOrNa(b.amplitude).c_str(), runs.c_str());
  }
  std::printf("written: %s/{sweep.md, sweep.csv}\n", s.out_dir.c_str());
}

}  // namespace

void registerSweep(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<pb::host::BatchOptions>();
  CLI::App* cmd = app.add_subcommand("sweep", "a grid of runs (--set KEY=V1,V2,...) in parallel child processes");
  addBatchOptions(*cmd, *o,
                  "KEY=V1,V2,... is a grid axis (commas inside [...], {...} or quotes do not split); a single value "
                  "is a fixed override");
  cmd->footer(
      "Runs the grid (every combination of the listed values, per controller) in parallel child\n"
      "processes. The first swept key is the amplitude: per controller, the largest |value| (norm,\n"
      "for a vector) whose run completed is reported. Writes DIR (default runs/sweep-<scenario>/):\n"
      "sweep.csv, sweep.md.\n"
      "\n"
      "examples:\n"
      "  pushbench sweep scenarios/draco2_push_stand.yaml --set disturbances.0.force=[0,-10,0],[0,-14,0] "
      "--controller wblc_fixed --controller wblc_adaptive -j 2\n"
      "\n"
      "exit codes: 0 every run completed or fell, 1 a run failed or crashed, 2 bad input");
  cmd->callback([o, &exit_code] {
    pb::host::BatchOptions opts = *o;
    std::fprintf(stderr, "sweep: %zu runs, %d at once\n", pb::host::sweepRunCount(opts), opts.parallel);
    opts.on_run_done = [](std::size_t done, std::size_t total, const std::string& label) {
      std::fprintf(stderr, "  [%zu/%zu] %s done\n", done, total, label.c_str());
    };
    const pb::host::SweepResult s = pb::host::sweep(opts);
    pb::host::writeSweepReport(s);
    printBest(s);
    exit_code = s.anyFailed() ? kFailed : kOk;
  });
}

}  // namespace pb::cli
