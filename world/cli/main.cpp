// pushbench — command-line front end (docs/cli.md).
//
// Exit codes: 0 the run happened (also when the robot fell: that is a result),
// 1 the run failed (controller error, non-finite torque, crash of a child),
// 2 bad input (scenario, plugin, URDF, command line).
#include <signal.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <algorithm>
#include <cstring>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "pushbench/host/compare.hpp"
#include "pushbench/host/plugin.hpp"
#include "pushbench/host/runner.hpp"
#include "pushbench/host/scenario.hpp"
#include "pushbench/world/world.hpp"
#include "view.hpp"
#include "threshold_command.hpp"
#ifdef PUSHBENCH_HAVE_MODEL_INSPECT
#include "model_inspect.hpp"
#endif

#ifndef PUSHBENCH_VERSION
#define PUSHBENCH_VERSION "0.0.0"
#endif

namespace fs = std::filesystem;

namespace {

constexpr int kOk = 0, kFailed = 1, kBadInput = 2;

using pb::host::UsageError;

const char* kMainHelp =
    "usage: pushbench <command> [options]\n"
    "\n"
    "commands:\n"
    "  run SCENARIO --controller NAME|PATH   run one scenario with one controller\n"
    "  compare SCENARIO --controller A --controller B ...   A/B runs in child processes\n"
    "  sweep SCENARIO --set KEY=V1,V2,... --controller ...  grid of runs in parallel\n"
    "  view RUN_DIR ...                      replay runs in the browser (3D, pushes, plots)\n"
    "  threshold SCENARIO --controller ... --along KEY --max M   survival threshold by bisection\n"
    "  list                                  controller plugins found on the plugin path\n"
    "  model inspect URDF ...                the controller model of a URDF (docs/model.md)\n"
    "\n"
    "  pushbench <command> --help   options of a command\n"
    "  pushbench --version          version and ABI\n"
    "\n"
    "exit codes: 0 ok (a fall is a result), 1 run failed, 2 bad input\n";

const char* kRunHelp =
    "usage: pushbench run SCENARIO --controller NAME|PATH [--set KEY=VALUE ...] [--out DIR] [--quiet]\n"
    "\n"
    "  SCENARIO              scenario file (docs/scenarios.md)\n"
    "  --controller NAME     plugin name (looked up on the plugin path, see `pushbench list`) or .so path\n"
    "  --set KEY=VALUE       override a scenario key by dotted path, VALUE is YAML:\n"
    "                        --set duration=8  --set disturbances.0.force=[0,-15,0]\n"
    "                        --set controller.kp=50   (repeatable)\n"
    "  --out DIR             output folder (default runs/<scenario>-<controller>/):\n"
    "                        log.csv, summary.json, scenario.yaml, controller.yaml\n"
    "  --quiet               print nothing but errors\n"
    "\n"
    "exit codes: 0 completed or fell, 1 failed (controller error/non-finite torque), 2 bad input\n";

const char* kListHelp =
    "usage: pushbench list\n"
    "\n"
    "Lists the controller plugins (*.so) in the plugin folders, in lookup order:\n"
    "the build's plugin folder, <prefix>/lib/pushbench/plugins of an installed pushbench,\n"
    "then each folder of $PUSHBENCH_PLUGIN_PATH (colon-separated). Files that fail the\n"
    "ABI checks are listed with the reason.\n";

// ---------------------------------------------------------------- crash report
// A crash inside the run (usually the plugin) is reported with the signal and
// the simulation time; the log is already on disk (flushed every tick).
char g_crash_log[4096];

void writeAll(const char* s) {
  std::size_t n = std::strlen(s);
  while (n > 0) {
    ssize_t w = ::write(STDERR_FILENO, s, n);
    if (w <= 0) return;
    s += w;
    n -= static_cast<std::size_t>(w);
  }
}

// Async-signal-safe: no stdio, no allocation.
void crashHandler(int sig) {
  const char* name = sig == SIGSEGV ? "SIGSEGV" : sig == SIGBUS ? "SIGBUS" : sig == SIGFPE ? "SIGFPE"
                   : sig == SIGILL ? "SIGILL" : sig == SIGABRT ? "SIGABRT" : "signal";
  char buf[64];
  const double t = pb::host::currentRunTime();
  char* p = buf + sizeof(buf);
  *--p = '\0';
  if (std::isfinite(t) && t >= 0 && t < 1e9) {
    long ms = static_cast<long>(t * 1000.0 + 0.5);
    for (int i = 0; i < 3; ++i) {
      *--p = static_cast<char>('0' + ms % 10);
      ms /= 10;
    }
    *--p = '.';
    do {
      *--p = static_cast<char>('0' + ms % 10);
      ms /= 10;
    } while (ms > 0);
  } else {
    *--p = '?';
  }
  writeAll("pushbench: run crashed with ");
  writeAll(name);
  writeAll(" at t=");
  writeAll(p);
  writeAll(" s; log kept in ");
  writeAll(g_crash_log);
  writeAll("\n");
  signal(sig, SIG_DFL);
  raise(sig);
}

void installCrashHandler(const std::string& log_dir) {
  std::snprintf(g_crash_log, sizeof g_crash_log, "%s", log_dir.c_str());
  struct sigaction sa {};
  sa.sa_handler = crashHandler;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND | SA_NODEFER;
  for (int s : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) sigaction(s, &sa, nullptr);
}

// ---------------------------------------------------------------- helpers
bool isHelp(const std::string& a) { return a == "--help" || a == "-h"; }

std::string need(int& i, int argc, char** argv, const std::string& opt) {
  if (i + 1 >= argc) throw UsageError(opt + ": needs a value");
  return argv[++i];
}

std::string fmt(double v, const char* f = "%.4g") {
  if (!std::isfinite(v)) return "n/a";
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

void printResult(const pb::host::Scenario& sc, const pb::host::RunResult& r) {
  std::printf("%s with %s: %s at t=%.3f s%s%s\n", sc.name.c_str(), r.controller_name.c_str(), r.outcome.c_str(),
              r.end_time, r.reason.empty() ? "" : ": ", r.reason.c_str());
  std::printf("  controller tick: median %s us, p99 %s us, max %s us; real-time factor %s\n",
              fmt(r.tick_median_us).c_str(), fmt(r.tick_p99_us).c_str(), fmt(r.tick_max_us).c_str(),
              fmt(r.real_time_factor).c_str());
  long clamps = 0;
  for (long c : r.clamps) clamps += c;
  const auto& m = r.metrics;
  std::printf("  metrics over [%s, %s] s%s: IAE %s m s, d_max %s m, peak deviation %s m, settling %s s, clamps %ld\n",
              fmt(sc.metrics.t0).c_str(), fmt(sc.metrics.t1).c_str(), m.window_complete ? "" : " (window not completed)", fmt(m.iae).c_str(), fmt(m.d_max).c_str(),
              fmt(m.peak_deviation).c_str(), fmt(m.settling_time).c_str(), clamps);
  std::printf("  log: %s/log.csv  summary: %s/summary.json\n", r.out_dir.c_str(), r.out_dir.c_str());
}

int exitCode(const pb::host::RunResult& r) { return r.outcome == "failed" ? kFailed : kOk; }

// ---------------------------------------------------------------- commands
int cmdRun(int argc, char** argv) {
  std::string scenario, controller, out;
  std::vector<std::string> sets;
  bool quiet = false;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (isHelp(a)) {
      std::fputs(kRunHelp, stdout);
      return kOk;
    } else if (a == "--controller") {
      controller = need(i, argc, argv, a);
    } else if (a == "--set") {
      sets.push_back(need(i, argc, argv, a));
    } else if (a == "--out") {
      out = need(i, argc, argv, a);
    } else if (a == "--quiet" || a == "-q") {
      quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      throw UsageError("run: unknown option '" + a + "'");
    } else if (scenario.empty()) {
      scenario = a;
    } else {
      throw UsageError("run: unexpected argument '" + a + "'");
    }
  }
  if (scenario.empty()) throw UsageError("run: missing SCENARIO");
  if (controller.empty()) throw UsageError("run: missing --controller NAME|PATH");
  const pb::host::Scenario sc = pb::host::loadScenario(scenario, sets);
  pb::host::RunOptions opt;
  opt.controller = controller;
  opt.out_dir = out;
  if (opt.out_dir.empty()) {
    // Name the folder after the plugin's own name, as the runner does.
    auto plugin = pb::host::Plugin::load(pb::host::resolveController(controller));
    opt.out_dir = "runs/" + sc.name + "-" + plugin->name();
  }
  installCrashHandler(opt.out_dir);
  const pb::host::RunResult r = pb::host::runScenario(sc, opt);
  if (!quiet) printResult(sc, r);
  if (r.outcome == "failed") std::fprintf(stderr, "pushbench: run failed: %s\n", r.reason.c_str());
  return exitCode(r);
}

int cmdList(int argc, char** argv) {
  for (int i = 0; i < argc; ++i) {
    if (isHelp(argv[i])) {
      std::fputs(kListHelp, stdout);
      return kOk;
    }
    throw UsageError(std::string("list: unexpected argument '") + argv[i] + "'");
  }
  int found = 0;
  for (const auto& dir : pb::host::pluginSearchPath()) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.path().extension() == ".so") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    if (files.empty()) continue;
    std::printf("%s:\n", dir.c_str());
    for (const auto& f : files) {
      try {
        auto p = pb::host::Plugin::load(f.string());
        std::printf("  %-16s %-8s %s\n", p->name().c_str(), p->version().c_str(), p->description().c_str());
      } catch (const std::exception& e) {
        std::printf("  %-16s (refused) %s\n", f.stem().c_str(), e.what());
      }
      ++found;
    }
  }
  if (found == 0) std::printf("no controller plugins found (set PUSHBENCH_PLUGIN_PATH)\n");
  return kOk;
}

int cmdModel(int argc, char** argv) {
#ifdef PUSHBENCH_HAVE_MODEL_INSPECT
  if (argc >= 1 && std::string(argv[0]) == "inspect") return pb::cli::runModelInspect(argc, argv);
  if (argc >= 1 && isHelp(argv[0])) {
    std::printf("usage: pushbench model inspect URDF ...   (pushbench model inspect --help)\n");
    return kOk;
  }
  throw UsageError("model: expected 'inspect'");
#else
  (void)argc;
  (void)argv;
  throw UsageError("model: this build has no model inspector (pb_model_inspect)");
#endif
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fputs(kMainHelp, stderr);
    return kBadInput;
  }
  const std::string cmd = argv[1];
  try {
    if (isHelp(cmd)) {
      std::fputs(kMainHelp, stdout);
      return kOk;
    }
    if (cmd == "--version") {
      std::printf("pushbench %s (controller ABI %d.%d)\n", PUSHBENCH_VERSION, PB_ABI_MAJOR, PB_ABI_MINOR);
      return kOk;
    }
    if (cmd == "run") return cmdRun(argc - 2, argv + 2);
    if (cmd == "list") return cmdList(argc - 2, argv + 2);
    if (cmd == "model") return cmdModel(argc - 2, argv + 2);
    if (cmd == "compare") return pb::host::compareCommand(argc - 2, argv + 2);
    if (cmd == "sweep") return pb::host::sweepCommand(argc - 2, argv + 2);
    if (cmd == "view") return pb::cli::runView(argc - 2, argv + 2);
    if (cmd == "threshold") return pb::cli::thresholdCommand(argc - 2, argv + 2);
    throw UsageError("unknown command '" + cmd + "' (pushbench --help)");
  } catch (const UsageError& e) {
    std::fprintf(stderr, "pushbench: %s\n", e.what());
    return kBadInput;
  } catch (const std::exception& e) {
    // ScenarioError, PluginError, WorldError, HostError: already "FILE: PLACE: PROBLEM".
    std::fprintf(stderr, "%s\n", e.what());
    return kBadInput;
  }
}
