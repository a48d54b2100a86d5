// `pushbench threshold` (docs/cli.md): the largest disturbance amplitude each
// controller survives, by bisection (pushbench/host/threshold.hpp), every run a
// child process like compare/sweep.
#include "commands.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include "pushbench/host/compare.hpp"
#include "pushbench/host/plugin.hpp"
#include "pushbench/host/reports.hpp"
#include "pushbench/host/scenario.hpp"
#include "pushbench/host/run_folder.hpp"
#include "pushbench/host/threshold.hpp"
#include "pushbench/host/walking_report.hpp"

namespace fs = std::filesystem;

namespace pb::cli {

namespace {

using pb::host::UsageError;

const char* kHelp =
    "usage: pushbench threshold SCENARIO --controller A [--controller B ...] --along KEY [--direction X,Y,Z]\n"
    "                           --max M [--min m] [--tol T] [--survive completed|walk] [--set KEY=VALUE ...]\n"
    "                           [--out DIR] [-j N] [--drop-logs]\n"
    "\n"
    "Finds, per controller, the largest amplitude a in (min, max] the robot survives (outcome\n"
    "'completed'), to within T, by bisection: --set KEY=a, or KEY=[a X, a Y, a Z] with --direction.\n"
    "max is run first; if it survives the threshold is reported as >= max. A run that survives\n"
    "above a fall (not monotonic in the amplitude) is reported; the threshold is then the\n"
    "conservative one, below the first fall.\n"
    "  --along KEY       scenario key of the amplitude, e.g. disturbances.0.force\n"
    "  --direction X,Y,Z unit direction of a vector key, e.g. 0,-1,0 (omit for a scalar key)\n"
    "  --min m           amplitude assumed survived (default 0, not run)\n"
    "  --tol T           bracket width to stop at (default 0.5)\n"
    "  --survive C       what counts as surviving: 'completed' (default: the run did not fall) or\n"
    "                    'walk' (also summary.json walking.completed: the walk reached its final\n"
    "                    stance within the walking tolerances, docs/cli.md)\n"
    "  -j N              runs at once (default 2): the controllers' searches share the slots,\n"
    "                    and one search with spare slots tries several points per round\n"
    "  --drop-logs       delete each run's log (log.h5/.csv, timing.*) once read (keeps summary.json, run.log)\n"
    "Writes DIR (default runs/threshold-<scenario>/): <controller>/a<amplitude>/ run folders,\n"
    "threshold.md, threshold.csv.\n";

double number(const std::string& opt, const std::string& v) {
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || *end || !std::isfinite(x)) throw UsageError(opt + ": expected a number, got '" + v + "'");
  return x;
}

std::string fmt(double v, const char* f = "%.6g") {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (!std::isfinite(v)) return "n/a";
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

struct Search {
  std::string controller, label;
  pb::host::ThresholdSearch search;
  std::vector<pb::host::ChildRun> runs;  // every run, in the order it was made
  std::vector<double> amplitudes;        // of runs[i]
};

}  // namespace

namespace {

int thresholdCommand(int argc, char** argv) {
  std::string scenario, along, out;
  std::vector<std::string> controllers, sets;
  std::vector<double> direction;
  double lo = 0.0, hi = NAN, tol = 0.5;
  int parallel = 2;
  bool drop_logs = false, survive_walk = false;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw UsageError(a + ": needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kHelp, stdout);
      return 0;
    } else if (a == "--controller") {
      controllers.push_back(value());
    } else if (a == "--set") {
      sets.push_back(value());
    } else if (a == "--along") {
      along = value();
    } else if (a == "--direction") {
      for (const std::string& c : pb::host::splitValues(value())) direction.push_back(number("--direction", c));
      if (direction.size() != 3) throw UsageError("--direction: expected X,Y,Z");
      const double n = std::sqrt(direction[0] * direction[0] + direction[1] * direction[1] + direction[2] * direction[2]);
      if (!(n > 0.0)) throw UsageError("--direction: must not be zero");
      for (double& d : direction) d /= n;
    } else if (a == "--max") {
      hi = number(a, value());
    } else if (a == "--min") {
      lo = number(a, value());
    } else if (a == "--tol") {
      tol = number(a, value());
      if (!(tol > 0.0)) throw UsageError("--tol: must be > 0");
    } else if (a == "--survive") {
      const std::string c = value();
      if (c != "completed" && c != "walk") throw UsageError("--survive: expected 'completed' or 'walk', got '" + c + "'");
      survive_walk = c == "walk";
    } else if (a == "--out") {
      out = value();
    } else if (a == "-j") {
      const double n = number(a, value());
      if (n < 1 || n > 64 || n != std::floor(n)) throw UsageError("-j: must be an integer in [1, 64]");
      parallel = static_cast<int>(n);
    } else if (a == "--drop-logs") {
      drop_logs = true;
    } else if (!a.empty() && a[0] == '-') {
      throw UsageError("threshold: unknown option '" + a + "'");
    } else if (scenario.empty()) {
      scenario = a;
    } else {
      throw UsageError("threshold: unexpected argument '" + a + "'");
    }
  }
  if (scenario.empty()) throw UsageError("threshold: missing SCENARIO");
  if (controllers.empty()) throw UsageError("threshold: missing --controller");
  if (along.empty()) throw UsageError("threshold: missing --along KEY");
  if (std::isnan(hi)) throw UsageError("threshold: missing --max");
  if (!(lo < hi)) throw UsageError("threshold: --min must be below --max");

  auto setOf = [&](double amp) {
    if (direction.empty()) return along + "=" + fmt(amp, "%.10g");
    return along + "=[" + fmt(amp * direction[0] + 0.0, "%.10g") + "," + fmt(amp * direction[1] + 0.0, "%.10g") + "," +
           fmt(amp * direction[2] + 0.0, "%.10g") + "]";
  };
  // Bad input once, here: the scenario at both ends, every plugin.
  const pb::host::Scenario sc = pb::host::loadScenario(scenario, sets);
  for (double amp : {lo, hi}) {
    auto s = sets;
    s.push_back(setOf(amp));
    pb::host::loadScenario(scenario, s);
  }
  for (const auto& c : controllers) pb::host::Plugin::load(pb::host::resolveController(c));
  const fs::path dir = out.empty() ? fs::path("runs") / ("threshold-" + sc.name) : fs::path(out);
  pb::host::prepareOutputFolder(dir.string(), "threshold", pb::host::newRunId(), false);

  std::vector<Search> searches;
  const std::vector<std::string> labels = pb::host::controllerLabels(controllers);
  for (std::size_t i = 0; i < controllers.size(); ++i)
    searches.push_back({controllers[i], labels[i], pb::host::ThresholdSearch(lo, hi, tol), {}, {}});
  std::fprintf(stderr, "threshold: %s along %s in (%s, %s], tol %s, %zu controller(s), %d at once\n", sc.name.c_str(),
               along.c_str(), fmt(lo).c_str(), fmt(hi).c_str(), fmt(tol).c_str(), searches.size(), parallel);

  bool any_failed = false;
  while (true) {
    // Share the slots among the searches still open (round robin), one batch per round.
    std::vector<Search*> open;
    for (auto& s : searches)
      if (!s.search.done()) open.push_back(&s);
    if (open.empty() || any_failed) break;
    std::vector<pb::host::ChildRun> batch;
    std::vector<std::pair<Search*, double>> owner;
    const int per = std::max(1, parallel / static_cast<int>(open.size()));
    int extra = std::max(0, parallel - per * static_cast<int>(open.size()));
    for (Search* s : open) {
      const int k = per + (extra-- > 0 ? 1 : 0);
      for (double amp : s->search.propose(k)) {
        pb::host::ChildRun r;
        r.controller = s->controller;
        r.label = s->label;
        r.sets = sets;
        r.sets.push_back(setOf(amp));
        r.dir = (dir / s->label / ("a" + fmt(amp, "%.4f"))).string();
        batch.push_back(r);
        owner.push_back({s, amp});
      }
    }
    pb::host::BatchOptions batch_options;
    batch_options.scenario = scenario;
    batch_options.parallel = parallel;
    pb::host::runChildRuns(batch, batch_options);
    for (std::size_t i = 0; i < batch.size(); ++i) {
      pb::host::ChildRun& r = batch[i];
      if (drop_logs) {
        std::error_code ec;
        for (const char* f : {"log.h5", "log.csv", "timing.h5", "timing.csv"}) fs::remove(fs::path(r.dir) / f, ec);
      }
      Search* s = owner[i].first;
      const double amp = owner[i].second;
      if (r.result.outcome == "failed" || r.result.outcome == "crashed") any_failed = true;
      if (survive_walk && r.result.outcome == "completed" && !r.result.walking.available) {
        r.result.reason = "--survive walk: the controller publishes no walking plan (walk.phase)";
        any_failed = true;
      }
      s->search.record(amp, r.result.outcome == "completed" && (!survive_walk || r.result.walking.completed));
      s->runs.push_back(r);
      s->amplitudes.push_back(amp);
      const pb::host::ThresholdResult t = s->search.result();
      std::fprintf(stderr, "  %-14s %10s: %-9s%s%s  -> survived %s, fell %s\n", s->label.c_str(), fmt(amp).c_str(),
                   r.result.outcome.c_str(), r.result.outcome == "completed" ? "" : (" at " + fmt(r.result.end_time, "%.3f") + " s").c_str(),
                   r.result.reason.empty() || r.result.outcome == "completed" ? "" : (" (" + r.result.reason + ")").c_str(),
                   fmt(t.survived).c_str(), fmt(t.fell).c_str());
      if (survive_walk && r.result.outcome == "completed" && r.result.walking.available && !r.result.walking.completed) {
        std::string checks;
        for (const auto& c : r.result.walking.failed_checks) checks += " " + c;
        std::fprintf(stderr, "  %-14s %10s  walk not completed:%s\n", "", "", checks.c_str());
      }
    }
  }

  // Table: stdout, threshold.md, threshold.csv.
  std::string md = "# threshold of " + sc.name + "\n\nAmplitude `" + along + "`" +
                   (direction.empty() ? std::string()
                                      : " along [" + fmt(direction[0]) + ", " + fmt(direction[1]) + ", " + fmt(direction[2]) + "]") +
                   ", searched in (" + fmt(lo) + ", " + fmt(hi) + "] to " + fmt(tol) + "; survived = " +
                   (survive_walk ? "the walk completed within its tolerances" : "outcome completed") + ".\n\n";
  md += "| controller | survived | fell | runs | monotonic |\n|---|---|---|---|---|\n";
  std::string csv = "controller,amplitude,outcome,end_time,iae,d_max_com,settling_time,dir,reason\n";
  std::printf("%-16s %12s %12s %6s  %s\n", "controller", "survived", "fell", "runs", "note");
  for (const Search& s : searches) {
    const pb::host::ThresholdResult t = s.search.result();
    std::string note = t.reached_max ? ">= max" : "";
    if (t.non_monotonic) {
      note = "NOT MONOTONIC: survived at";
      for (const auto& c : t.contradictions) note += " " + fmt(c.amplitude);
      note += " above the fall at " + fmt(t.fell);
    }
    if (!s.search.done()) note += (note.empty() ? "" : "; ") + std::string("stopped: a run failed");
    std::printf("%-16s %12s %12s %6zu  %s\n", s.label.c_str(), fmt(t.survived).c_str(), fmt(t.fell).c_str(), s.runs.size(),
                note.c_str());
    md += "| " + s.label + " | " + fmt(t.survived) + (t.reached_max ? " (>= max)" : "") + " | " + fmt(t.fell) + " | " +
          std::to_string(s.runs.size()) + " | " + (t.non_monotonic ? "**no**: " + note : "yes") + " |\n";
  }
  md += "\n| controller | amplitude | outcome | end [s] | IAE [m s] | d_max [m] | run |\n|---|---|---|---|---|---|---|\n";
  for (const Search& s : searches) {
    std::vector<std::size_t> order(s.runs.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.amplitudes[a] < s.amplitudes[b]; });
    for (std::size_t i : order) {
      const pb::host::ChildRun& r = s.runs[i];
      const std::string rel = fs::relative(r.dir, dir).string();
      md += "| " + s.label + " | " + fmt(s.amplitudes[i]) + " | " + r.result.outcome + " | " + fmt(r.result.end_time, "%.3f") + " | " +
            fmt(r.result.metrics.iae) + " | " + fmt(r.result.metrics.d_max) + " | " + rel + " |\n";
      csv += s.label + "," + fmt(s.amplitudes[i], "%.17g") + "," + r.result.outcome + "," + fmt(r.result.end_time, "%.17g") + "," +
             fmt(r.result.metrics.iae, "%.17g") + "," + fmt(r.result.metrics.d_max, "%.17g") + "," + fmt(r.result.metrics.settling_time, "%.17g") + "," + rel + "," +
             pb::host::csvCell(r.result.reason) + "\n";
    }
  }
  std::vector<pb::host::ChildRun> all;
  std::vector<std::string> rows;
  for (const Search& s : searches)
    for (std::size_t i = 0; i < s.runs.size(); ++i) {
      all.push_back(s.runs[i]);
      rows.push_back(s.label + " " + fmt(s.amplitudes[i]));
    }
  md += "\n" + pb::host::walkingMarkdown(all, rows);
  std::ofstream(dir / "threshold.md") << md;
  std::ofstream(dir / "threshold.csv") << csv;
  std::printf("written: %s/{threshold.md, threshold.csv}\n", dir.string().c_str());
  return any_failed ? 1 : 0;
}

}  // namespace

void registerThreshold(CLI::App& app, int& exit_code) {
  registerForwardedCommand(app, exit_code, "threshold", "survival threshold per controller by bisection", thresholdCommand);
}

}  // namespace pb::cli
