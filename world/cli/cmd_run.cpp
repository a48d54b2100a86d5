// `pushbench run SCENARIO --controller NAME|PATH` (docs/cli.md "run").
#include <unistd.h>

#include <csignal>
#include <cmath>
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "crash_report.hpp"
#include "pushbench/host/util/alloc_counter.hpp"
#include "pushbench/host/util/format.hpp"
#include "pushbench/host/run/plugin.hpp"
#include "pushbench/host/record/run_log_files.hpp"
#include "pushbench/host/run/runner.hpp"

namespace pb::cli {

namespace {

// Bytes the host holds back for its log and record should the plugin take all
// memory under --memory-limit (pb::host::holdMemoryReserve); the log's chunk
// buffers are allocated up front, this is for what HDF5 and the record need
// while the log is written and closed (docs/reliability.md "Limits of a run").
constexpr std::size_t kHostMemoryReserve = 16u << 20;

struct RunArgs {
  std::string scenario, controller, out, run_id;
  std::vector<std::string> sets;
  pb::host::RunLimits limits;
  bool quiet = false, force = false;
};

void printResult(const pb::host::RunResult& r) {
  using pb::host::formatOrNa;
  std::printf("%s with %s: %s at t=%s s%s%s\n", r.scenario.name.c_str(), r.controller_name.c_str(), r.outcome.c_str(),
              formatOrNa(r.end_time, "%.3f").c_str(), r.reason.empty() ? "" : ": ", r.reason.c_str());
  using pb::host::formatWithUnit;
  std::printf("  controller tick: median %s, p99 %s, max %s; real-time factor %s\n",
              formatWithUnit(r.tick_median_us, "us").c_str(), formatWithUnit(r.tick_p99_us, "us").c_str(),
              formatWithUnit(r.tick_max_us, "us").c_str(), formatOrNa(r.real_time_factor).c_str());
  const auto& m = r.metrics;
  std::printf("  metrics over [%s, %s] s%s: IAE %s, d_max %s, peak deviation %s, settling %s, clamps %ld\n",
              formatOrNa(r.scenario.metrics.t0).c_str(), formatOrNa(r.scenario.metrics.t1).c_str(),
              m.window_complete ? "" : " (window not completed)", formatWithUnit(m.iae, "m s").c_str(),
              formatWithUnit(m.d_max, "m").c_str(), formatWithUnit(m.peak_deviation, "m").c_str(),
              formatWithUnit(m.settling_time, "s").c_str(), r.clampsTotal());
  const std::string log = pb::host::runLogFile(r.out_dir).string();
  std::printf("  log: %s  summary: %s/summary.json\n", log.empty() ? "none" : log.c_str(), r.out_dir.c_str());
}

int run(const RunArgs& a) {
  const pb::host::Scenario sc = pb::host::loadScenario(a.scenario, a.sets);
  // Before any plugin is loaded: the limit covers everything the plugin maps and allocates.
  pb::host::applyMemoryLimit(pb::host::resolveLimits(a.limits, sc.duration).memory_mib);
  pb::host::holdMemoryReserve(kHostMemoryReserve);
  pb::host::RunOptions opt;
  opt.controller = a.controller;
  opt.out_dir = a.out;
  opt.run_id = a.run_id;
  opt.limits = a.limits;
  opt.force = a.force;
  opt.on_warning = [](const std::string& w) { std::fprintf(stderr, "pushbench: warning: %s\n", w.c_str()); };
  opt.on_guard_fail = [](const std::string& why) { std::fprintf(stderr, "pushbench: run failed: %s\n", why.c_str()); };
  if (pb::host::allocationsCounted())
    pb::host::setStepAllocationCounter({pb::host::startCountingAllocations,
                                        [] { return static_cast<long>(pb::host::stopCountingAllocations()); }});
  installCrashReport();  // the folder is named once the run has one
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, pb::host::requestStop);
  pb::host::endStrayProcessesAtTheEnd();
  opt.on_folder = [](const std::string& dir) { setCrashReportFolder(dir); };
  // Printed before the controller is destroyed: the result stands whatever destroy() does.
  opt.on_result = [&a](const pb::host::RunResult& r) {
    if (!a.quiet) printResult(r);
    if (pb::host::memoryReserveUsed())
      std::fprintf(stderr, "pushbench: warning: memory ran out during the run (--memory-limit); the host's reserve kept its log\n");
    if (r.bad_config)  // one line, as for any bad input
      std::fprintf(stderr, "%s\n", r.reason.c_str());
    else if (r.outcome == pb::host::outcome::kFailed)
      std::fprintf(stderr, "pushbench: run failed: %s\n", r.reason.c_str());
    std::fflush(stdout);
    std::fflush(stderr);
  };
  const pb::host::RunResult r = pb::host::runScenario(sc, opt);
  if (const int sig = pb::host::stopSignal(); sig != 0) {  // interrupted, its log and record kept: end as the signal would
    std::signal(sig, SIG_DFL);
    std::raise(sig);
  }
  // A configuration the plugin refused is bad input, like a bad scenario key: exit 2.
  if (r.bad_config) return kBadInput;
  return r.outcome == pb::host::outcome::kFailed ? kFailed : kOk;
}

}  // namespace

void registerRun(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "run one scenario with one controller");
  cmd->add_option("SCENARIO", a->scenario, "scenario file (docs/scenarios.md)")->required();
  cmd->add_option("--controller", a->controller, "controller plugin: a name (see `pushbench list`) or a .so path")
      ->type_name("NAME|PATH")
      ->required();
  addSetOption(*cmd, a->sets,
               "override a scenario key by dotted path; VALUE is YAML; `controller.` keys go into the controller "
               "configuration (repeatable)");
  cmd->add_option("--out", a->out,
                  "output folder (default runs/<scenario>-<controller>/): log.h5 (or log.csv), timing.h5, summary.json, scenario.yaml, "
                  "controller.yaml")
      ->type_name("DIR");
  cmd->add_flag("-q,--quiet", a->quiet, "print nothing but errors and warnings");
  addRunSafetyOptions(*cmd, a->limits, a->force);
  cmd->add_option("--run-id", a->run_id, "the id summary.json carries (default: a new one; compare/sweep pass theirs)")
      ->type_name("ID");
  cmd->footer(
      "examples:\n"
      "  pushbench run scenarios/draco2_hang.yaml --controller joint_pd --set duration=8\n"
      "  pushbench run scenarios/draco2_hang.yaml --controller joint_pd --set controller.kp.lKnee=300 --out runs/hang-stiff-knee\n"
      "  pushbench run scenarios/draco2_push_stand.yaml --controller wblc_fixed --set disturbances.0.force=[0,-15,0]\n"
      "\n"
      "exit codes: 0 completed or fell, 1 failed (controller error, exception, non-finite torque, write past tau,\n"
      "exit() in the plugin, wall-clock limit), 2 bad input; a crash ends with its signal (docs/reliability.md)");
  cmd->callback([a, &exit_code] { exit_code = run(*a); });
}

}  // namespace pb::cli
