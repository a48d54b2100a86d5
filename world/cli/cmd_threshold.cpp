// `pushbench threshold` (docs/cli.md): the largest disturbance amplitude each
// controller survives, by bisection (pushbench/host/batch/threshold.hpp), every run a
// child process like compare/sweep.
#include "commands.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "pushbench/host/batch/compare.hpp"
#include "pushbench/host/util/errors.hpp"
#include "pushbench/host/util/format.hpp"
#include "pushbench/host/run/plugin.hpp"
#include "pushbench/host/report/reports.hpp"
#include "pushbench/host/record/run_folder.hpp"
#include "pushbench/host/batch/run_store.hpp"
#include "pushbench/host/scenario/scenario.hpp"
#include "pushbench/host/batch/threshold.hpp"
#include "pushbench/host/report/walking_report.hpp"

namespace fs = std::filesystem;

namespace pb::cli {

namespace {

using pb::host::UsageError;

struct ThresholdOptions {
  std::string scenario, along, out, direction_text;
  std::vector<std::string> controllers, sets;
  std::vector<double> direction;  // unit vector of a vector key; empty for a scalar key
  double lo = 0.0, hi = NAN, tol = 0.5;
  int parallel = 2;
  bool drop_logs = false;
  std::string survive = "completed";
  bool surviveWalk() const { return survive == "walk"; }
};

struct Search {
  std::string controller, label;
  std::vector<std::string> sets;  // the shared --set, then the controller's own
  std::string configuration;      // pb::host::configurationOf
  pb::host::ThresholdSearch search;
  std::vector<pb::host::ChildRun> runs;  // every run, in the order it was made
  std::vector<double> amplitudes;        // of runs[i]
};

// A run of one search at one amplitude.
struct Pending {
  Search* search;
  double amplitude;
};

std::string fmt(double v, const char* f = "%.6g") {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return pb::host::formatOrNa(v, f);
}

// --direction X,Y,Z as a unit vector.
std::vector<double> unitDirection(const std::string& text) {
  std::vector<double> d;
  for (const std::string& c : pb::host::splitValues(text)) {
    char* end = nullptr;
    const double x = std::strtod(c.c_str(), &end);
    if (c.empty() || *end || !std::isfinite(x)) throw UsageError("--direction: expected a number, got '" + c + "'");
    d.push_back(x);
  }
  if (d.size() != 3) throw UsageError("--direction: expected X,Y,Z");
  const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (!(n > 0.0)) throw UsageError("--direction: must not be zero");
  for (double& x : d) x /= n;
  return d;
}

// The --set of one run: KEY=a, or KEY=[a X, a Y, a Z].
std::string setOf(const ThresholdOptions& o, double amp) {
  if (o.direction.empty()) return o.along + "=" + fmt(amp, "%.10g");
  return o.along + "=[" + fmt(amp * o.direction[0] + 0.0, "%.10g") + "," + fmt(amp * o.direction[1] + 0.0, "%.10g") +
         "," + fmt(amp * o.direction[2] + 0.0, "%.10g") + "]";
}

// Bad input once, here: the scenario at both ends for every controller, every
// plugin; one search per controller.
pb::host::Scenario checkInputs(const ThresholdOptions& o, std::vector<Search>& searches) {
  if (!(o.lo < o.hi)) throw UsageError("threshold: --min must be below --max");
  const pb::host::ControllerEntries ce = pb::host::controllerEntries(o.controllers, o.sets);
  const pb::host::Scenario sc = pb::host::loadScenario(o.scenario, ce.shared);
  for (const auto& e : ce.entries) {
    Search s{e.plugin, e.label, ce.shared, "", pb::host::ThresholdSearch(o.lo, o.hi, o.tol), {}, {}};
    s.sets.insert(s.sets.end(), e.sets.begin(), e.sets.end());
    for (const auto& set : e.sets)
      if (set.substr(0, set.find('=')) == o.along)
        throw UsageError("--set " + e.label + ":" + o.along + ": the --along key is searched; a controller's own --set may not fix it");
    const std::string name = pb::host::Plugin::load(pb::host::resolveController(e.plugin))->name();
    for (double amp : {o.lo, o.hi}) {
      auto sets = s.sets;
      sets.push_back(setOf(o, amp));
      pb::host::loadScenario(o.scenario, sets);
    }
    s.configuration = pb::host::configurationOf(pb::host::loadScenario(o.scenario, s.sets), name, s.sets);
    searches.push_back(std::move(s));
  }
  return sc;
}

// One round: the slots shared among the searches still open (round robin).
std::vector<pb::host::ChildRun> nextBatch(std::vector<Search>& searches, const ThresholdOptions& o, const fs::path& dir,
                                          std::vector<Pending>& pending) {
  std::vector<Search*> open;
  for (auto& s : searches)
    if (!s.search.done()) open.push_back(&s);
  std::vector<pb::host::ChildRun> batch;
  pending.clear();
  if (open.empty()) return batch;
  const int per = std::max(1, o.parallel / static_cast<int>(open.size()));
  int extra = std::max(0, o.parallel - per * static_cast<int>(open.size()));
  for (Search* s : open) {
    const int k = per + (extra-- > 0 ? 1 : 0);
    for (double amp : s->search.propose(k)) {
      pb::host::ChildRun r;
      r.controller = s->controller;
      r.label = s->label;
      r.sets = s->sets;
      r.configuration = s->configuration;
      r.sets.push_back(setOf(o, amp));
      r.dir = (dir / s->label / ("a" + fmt(amp, "%.4f"))).string();
      batch.push_back(r);
      pending.push_back({s, amp});
    }
  }
  return batch;
}

// The progress line of one finished run (stderr).
void printProgress(const Search& s, double amp, const pb::host::ChildRun& r, bool survive_walk) {
  const pb::host::ThresholdResult t = s.search.result();
  const bool completed = r.result.outcome == "completed";
  std::fprintf(stderr, "  %-14s %10s: %-9s%s%s  -> survived %s, fell %s\n", s.label.c_str(), fmt(amp).c_str(),
               r.result.outcome.c_str(), completed ? "" : (" at " + fmt(r.result.end_time, "%.3f") + " s").c_str(),
               r.result.reason.empty() || completed ? "" : (" (" + r.result.reason + ")").c_str(), fmt(t.survived).c_str(),
               fmt(t.fell).c_str());
  if (survive_walk && completed && r.result.walking.available && !r.result.walking.completed) {
    std::string checks;
    for (const auto& c : r.result.walking.failed_checks) checks += " " + c;
    std::fprintf(stderr, "  %-14s %10s  walk not completed:%s\n", "", "", checks.c_str());
  }
}

// Records a finished batch into its searches; true if a run failed (which stops the search).
bool recordBatch(std::vector<pb::host::ChildRun>& batch, const std::vector<Pending>& pending, const ThresholdOptions& o) {
  bool any_failed = false;
  const bool walk = o.surviveWalk();
  for (std::size_t i = 0; i < batch.size(); ++i) {
    pb::host::ChildRun& r = batch[i];
    if (o.drop_logs) pb::host::dropRunLogs(r.dir);
    Search* s = pending[i].search;
    const double amp = pending[i].amplitude;
    if (r.result.outcome == "failed" || r.result.outcome == "crashed") any_failed = true;
    if (walk && r.result.outcome == "completed" && !r.result.walking.available) {
      r.result.reason = "--survive walk: the controller publishes no walking plan (walk.phase)";
      any_failed = true;
    }
    s->search.record(amp, r.result.outcome == "completed" && (!walk || r.result.walking.completed));
    s->runs.push_back(r);
    s->amplitudes.push_back(amp);
    printProgress(*s, amp, r, walk);
  }
  return any_failed;
}

// Every search to its end (or to the first failed run); true if a run failed.
bool runSearches(std::vector<Search>& searches, const ThresholdOptions& o, const fs::path& dir) {
  std::vector<Pending> pending;
  while (true) {
    std::vector<pb::host::ChildRun> batch = nextBatch(searches, o, dir, pending);
    if (batch.empty()) return false;
    pb::host::BatchOptions batch_options;
    batch_options.scenario = o.scenario;
    batch_options.parallel = o.parallel;
    pb::host::runChildRuns(batch, batch_options);
    if (recordBatch(batch, pending, o)) return true;
  }
}

// The note of one search's result: ">= max", the contradictions, a stop.
std::string resultNote(const Search& s) {
  const pb::host::ThresholdResult t = s.search.result();
  std::string note = t.reached_max ? ">= max" : "";
  if (t.non_monotonic) {
    note = "NOT MONOTONIC: survived at";
    for (const auto& c : t.contradictions) note += " " + fmt(c.amplitude);
    note += " above the fall at " + fmt(t.fell);
  }
  if (!s.search.done()) note += (note.empty() ? "" : "; ") + std::string("stopped: a run failed");
  return note;
}

// The summary table, one row per controller: printed, and returned as markdown.
std::string summaryTable(const std::vector<Search>& searches, const ThresholdOptions& o, const std::string& name) {
  std::string md = "# threshold of " + name + "\n\nAmplitude `" + o.along + "`" +
                   (o.direction.empty() ? std::string()
                                        : " along [" + fmt(o.direction[0]) + ", " + fmt(o.direction[1]) + ", " +
                                              fmt(o.direction[2]) + "]") +
                   ", searched in (" + fmt(o.lo) + ", " + fmt(o.hi) + "] to " + fmt(o.tol) + "; survived = " +
                   (o.surviveWalk() ? "the walk completed within its tolerances" : "outcome completed") + ".\n\n";
  md += "| controller | survived | fell | runs | monotonic |\n|---|---|---|---|---|\n";
  std::printf("%-16s %12s %12s %6s  %s\n", "controller", "survived", "fell", "runs", "note");
  for (const Search& s : searches) {
    const pb::host::ThresholdResult t = s.search.result();
    const std::string note = resultNote(s);
    std::printf("%-16s %12s %12s %6zu  %s\n", s.label.c_str(), fmt(t.survived).c_str(), fmt(t.fell).c_str(),
                s.runs.size(), note.c_str());
    md += "| " + s.label + " | " + fmt(t.survived) + (t.reached_max ? " (>= max)" : "") + " | " + fmt(t.fell) + " | " +
          std::to_string(s.runs.size()) + " | " + (t.non_monotonic ? "**no**: " + note : "yes") + " |\n";
  }
  return md;
}

// Every run sorted by amplitude, as the markdown table (appended to `md`) and threshold.csv.
std::string runTables(const std::vector<Search>& searches, const fs::path& dir, std::string& md) {
  md += "\n| controller | amplitude | outcome | end [s] | IAE [m s] | d_max [m] | run |\n|---|---|---|---|---|---|---|\n";
  std::string csv = "controller,amplitude,outcome,end_time,iae,d_max_com,settling_time,dir,reason\n";
  for (const Search& s : searches) {
    std::vector<std::size_t> order(s.runs.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.amplitudes[a] < s.amplitudes[b]; });
    for (std::size_t i : order) {
      const pb::host::RunResult& r = s.runs[i].result;
      const std::string rel = fs::relative(s.runs[i].dir, dir).string();
      md += "| " + s.label + " | " + fmt(s.amplitudes[i]) + " | " + r.outcome + " | " + fmt(r.end_time, "%.3f") + " | " +
            fmt(r.metrics.iae) + " | " + fmt(r.metrics.d_max) + " | " + rel + " |\n";
      csv += s.label + "," + fmt(s.amplitudes[i], "%.17g") + "," + r.outcome + "," + fmt(r.end_time, "%.17g") + "," +
             fmt(r.metrics.iae, "%.17g") + "," + fmt(r.metrics.d_max, "%.17g") + "," +
             fmt(r.metrics.settling_time, "%.17g") + "," + rel + "," + pb::host::csvCell(r.reason) + "\n";
    }
  }
  return csv;
}

// Table on stdout, threshold.md, threshold.csv.
void writeReport(const std::vector<Search>& searches, const ThresholdOptions& o, const std::string& name,
                 const fs::path& dir) {
  std::string md = summaryTable(searches, o, name);
  const std::string csv = runTables(searches, dir, md);
  std::vector<pb::host::ChildRun> all;
  std::vector<std::string> rows;
  for (const Search& s : searches)
    for (std::size_t i = 0; i < s.runs.size(); ++i) {
      all.push_back(s.runs[i]);
      rows.push_back(s.label + " " + fmt(s.amplitudes[i]));
    }
  std::fputs(pb::host::configurationText(all).c_str(), stdout);
  md += "\n" + pb::host::configurationMarkdown(all);
  md += pb::host::walkingMarkdown(all, rows);
  pb::host::claimOutputFile((dir / "threshold.md").string());
  pb::host::claimOutputFile((dir / "threshold.csv").string());
  std::ofstream(dir / "threshold.md") << md;
  std::ofstream(dir / "threshold.csv") << csv;
  std::printf("written: %s/{threshold.md, threshold.csv}\n", dir.string().c_str());
}

int runThreshold(ThresholdOptions& o) {
  if (!o.direction_text.empty()) o.direction = unitDirection(o.direction_text);
  std::vector<Search> searches;
  const pb::host::Scenario sc = checkInputs(o, searches);
  const fs::path dir = o.out.empty() ? fs::path("runs") / ("threshold-" + sc.name) : fs::path(o.out);
  pb::host::prepareOutputFolder(dir.string(), "threshold", pb::host::newRunId(), false);
  std::fprintf(stderr, "threshold: %s along %s in (%s, %s], tol %s, %zu controller(s), %d at once\n", sc.name.c_str(),
               o.along.c_str(), fmt(o.lo).c_str(), fmt(o.hi).c_str(), fmt(o.tol).c_str(), searches.size(), o.parallel);
  const bool any_failed = runSearches(searches, o, dir);
  writeReport(searches, o, sc.name, dir);
  for (const Search& s : searches)
    if (pb::host::batchExitCode(s.runs) == kBadInput) return kBadInput;
  return any_failed ? kFailed : kOk;
}

}  // namespace

void registerThreshold(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ThresholdOptions>();
  CLI::App* cmd = app.add_subcommand("threshold", "survival threshold per controller by bisection");
  cmd->add_option("SCENARIO", o->scenario, "scenario file (docs/scenarios.md)")->required();
  addControllerOption(*cmd, o->controllers, true);
  cmd->add_option("--along", o->along, "scenario key of the amplitude, e.g. disturbances.0.force")
      ->type_name("KEY")
      ->required();
  cmd->add_option("--direction", o->direction_text, "unit direction of a vector key, e.g. 0,-1,0 (omit for a scalar key)")
      ->type_name("X,Y,Z");
  cmd->add_option("--max", o->hi, "largest amplitude, run first")->type_name("M")->required();
  cmd->add_option("--min", o->lo, "amplitude assumed survived (default 0, not run)")->type_name("m");
  cmd->add_option("--tol", o->tol, "bracket width to stop at (default 0.5)")->type_name("T")->check(CLI::PositiveNumber);
  cmd->add_option("--survive", o->survive,
                  "what counts as surviving: 'completed' (default: the run did not fall) or 'walk' (also summary.json "
                  "walking.completed: the walk reached its final stance within the walking tolerances)")
      ->type_name("completed|walk")
      ->check(CLI::IsMember({"completed", "walk"}).description(""));
  addSetOption(*cmd, o->sets,
               "override a scenario key for every run (as in `run`); LABEL:KEY=VALUE for one controller's runs only");
  cmd->add_option("--out", o->out, "output folder (default runs/threshold-<scenario>/)")->type_name("DIR");
  cmd->add_option("-j", o->parallel,
                  "runs at once: the controllers' searches share the slots, and one search with spare slots tries "
                  "several points per round")
      ->default_val(2)
      ->check(CLI::Range(1, 64));
  cmd->add_flag("--drop-logs", o->drop_logs,
                "delete each run's log (log.h5/.csv, timing.*) once read (keeps summary.json, run.log)");
  cmd->footer(
      "Finds, per controller, the largest amplitude a in (min, max] the robot survives (outcome\n"
      "'completed'), to within T, by bisection: --set KEY=a, or KEY=[a X, a Y, a Z] with --direction.\n"
      "max is run first; if it survives the threshold is reported as >= max. A run that survives\n"
      "above a fall (not monotonic in the amplitude) is reported; the threshold is then the\n"
      "conservative one, below the first fall. Writes DIR: <controller>/a<amplitude>/ run folders,\n"
      "threshold.md, threshold.csv.\n"
      "\n"
      "examples:\n"
      "  pushbench threshold scenarios/draco2_hang.yaml --controller joint_pd --along harness.stiffness --max 2000 --tol 1000\n"
      "\n"
      "exit codes: 0 every search ended, 1 a run failed or crashed (the search stops), 2 bad input (also a\n"
      "run's configuration refused by its controller)");
  cmd->callback([o, &exit_code] { exit_code = runThreshold(*o); });
}

}  // namespace pb::cli
