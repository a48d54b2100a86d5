// compare / sweep: child runs and their collected records.
#include "pushbench/host/batch/compare.hpp"

#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "pushbench/host/util/format.hpp"
#include "pushbench/host/batch/job_pool.hpp"
#include "pushbench/host/run/plugin.hpp"
#include "pushbench/host/record/run_folder.hpp"
#include "pushbench/host/batch/run_store.hpp"

namespace fs = std::filesystem;

namespace pb::host {

namespace {

std::string lastLine(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  while (!s.empty() && s.back() == '\n') s.pop_back();
  const std::size_t nl = s.rfind('\n');
  return nl == std::string::npos ? s : s.substr(nl + 1);
}

// The child's record; a child killed by a signal is "crashed" at the time its
// crash handler printed, and its summary.json is rewritten to say so. A
// resumable run's summary.json is made to hold the record reported here, also
// when the child left none, so that a resumed sweep reads back the same.
void collect(ChildRun& run, const ChildJob& job) {
  const int status = job.status;
  const fs::path dir(run.dir);
  const std::string line = lastLine(dir / "run.log");
  std::string why;
  try {
    run.result = readRunRecord((dir / "summary.json").string());
    if (run.result.run_id != run.run_id) why = "its summary.json is from another run (run_id " + run.result.run_id + ")";
  } catch (const HostError& e) {
    why = e.what();
  }
  if (!why.empty()) {
    run.result = RunResult();
    run.result.outcome = outcome::kFailed;
    // Bad input: the child's one-line error; else why there is no record of this run.
    run.result.reason = !line.empty() ? line : "the run left no record: " + why;
    run.result.run_id = run.run_id;
  }
  if (job.timed_out) {
    run.result.outcome = outcome::kFailed;
    run.result.reason = "killed after " + formatNumber(job.time_limit_s, "%g") +
                        " s of wall clock (its --time-limit plus a grace of " + formatNumber(kBatchKillGrace, "%g") +
                        " s): the run did not stop itself";
    if (why.empty()) writeRunRecord((dir / "summary.json").string(), run.result);
  } else if (WIFSIGNALED(status)) {
    const std::size_t at = line.find(" at t=");
    std::string when;
    if (at != std::string::npos) when = line.substr(at + 1, line.find(' ', at + 6) - at - 1);
    run.result.outcome = outcome::kCrashed;
    run.result.reason = "killed by " + signalName(WTERMSIG(status)) + (when.empty() ? "" : " " + when + " s");
    run.result.end_time = when.empty() ? NAN : std::strtod(line.c_str() + at + 6, nullptr);
    if (why.empty()) writeRunRecord((dir / "summary.json").string(), run.result);
  } else if (WIFEXITED(status) && WEXITSTATUS(status) == 2) {
    run.bad_input = true;
    if (run.result.reason.find("did not finish") != std::string::npos) run.result.reason = line;
  }
  if (!why.empty() && !run.identity.empty()) writeRunRecord((dir / "summary.json").string(), run.result);
}

}  // namespace

void runChildRuns(std::vector<ChildRun>& runs, const BatchOptions& o) {
  std::vector<ChildJob> jobs;
  std::vector<std::size_t> run_of;  // jobs[j] runs runs[run_of[j]]
  const std::vector<std::string> limit_args = limitArgs(o.limits);
  for (auto& r : runs) {
    if (r.reused) continue;
    run_of.push_back(static_cast<std::size_t>(&r - runs.data()));
    r.run_id = newRunId();
    prepareOutputFolder(r.dir, "run", r.run_id, o.force, false);  // the child locks it for its run
    if (!r.identity.empty()) writeRunIdentity(r.dir, r.identity);
    ChildJob j;
    j.args = {"run", o.scenario, "--controller", r.controller, "--out", r.dir, "--run-id", r.run_id, "--quiet"};
    for (const auto& s : r.sets) j.args.insert(j.args.end(), {"--set", s});
    j.args.insert(j.args.end(), limit_args.begin(), limit_args.end());
    j.output = (fs::path(r.dir) / "run.log").string();
    claimOutputFile(j.output);
    const double limit = resolveLimits(o.limits, loadScenario(o.scenario, r.sets).duration).wall_clock_s;
    j.time_limit_s = limit + kBatchKillGrace;
    jobs.push_back(j);
  }
  // Each record is read as its child ends, so the progress line can say how it ended.
  const std::size_t reused = runs.size() - jobs.size();
  runChildren(jobs, o.parallel, [&](std::size_t done, std::size_t, const ChildJob& j) {
    ChildRun& run = runs[run_of[static_cast<std::size_t>(&j - jobs.data())]];
    collect(run, j);
    // A run stopped by the user's interrupt is no result: left unfinished, to be run on resume.
    if (!run.identity.empty() && !j.interrupted) markRunFinished(run.dir, j.status);
    if (o.on_run_done) o.on_run_done(reused + done, runs.size(), run);
  });
}

std::string controllerLabel(const std::string& controller) {
  std::string s = fs::path(controller).stem().string();
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '-') ch = '_';
  return s.empty() ? "controller" : s;
}

std::vector<std::string> controllerLabels(const std::vector<std::string>& controllers,
                                          const std::set<std::string>& reserved) {
  std::vector<std::string> out;
  std::set<std::string> taken = reserved;
  for (const auto& c : controllers) {
    const std::string base = controllerLabel(c);
    std::string s = base;
    // "a_2.so a.so a.so": the second "a" may not become the first's "a_2".
    for (int k = 2; taken.count(s); ++k) s = base + "_" + std::to_string(k);
    taken.insert(s);
    out.push_back(s);
  }
  return out;
}

namespace {

// "wblc_adaptive@inv" -> {"wblc_adaptive", "inv"}; no '@', or a '/' after the
// last one (a path), -> {arg, ""}.
std::pair<std::string, std::string> splitLabel(const std::string& arg) {
  const std::size_t at = arg.rfind('@');
  if (at == std::string::npos || arg.find('/', at) != std::string::npos) return {arg, ""};
  const std::string plugin = arg.substr(0, at), label = arg.substr(at + 1);
  if (plugin.empty()) throw UsageError("--controller " + arg + ": expected PLUGIN@LABEL, no plugin before '@'");
  if (label.empty() || controllerLabel(label) != label)
    throw UsageError("--controller " + arg + ": a label must be letters, digits, '_' and '-', got '" + label + "'");
  return {plugin, label};
}

bool isControllerKey(const std::string& set) {
  return set.rfind("controller.", 0) == 0 || set.rfind("controller=", 0) == 0 || set.rfind("controller_config", 0) == 0;
}

}  // namespace

ControllerEntries controllerEntries(const std::vector<std::string>& controllers, const std::vector<std::string>& sets) {
  if (controllers.empty()) throw UsageError("missing --controller");
  ControllerEntries out;
  std::set<std::string> explicit_labels;
  std::vector<std::string> unlabelled;
  for (const auto& arg : controllers) {
    auto [plugin, label] = splitLabel(arg);
    if (!label.empty() && !explicit_labels.insert(label).second)
      throw UsageError("--controller " + arg + ": label '" + label + "' given twice");
    if (label.empty()) unlabelled.push_back(plugin);
    out.entries.push_back({plugin, label, {}});
  }
  const std::vector<std::string> generated = controllerLabels(unlabelled, explicit_labels);
  std::size_t next = 0;
  for (auto& e : out.entries)
    if (e.label.empty()) e.label = generated[next++];
  for (const auto& set : sets) {
    const std::string key = set.substr(0, set.find('='));
    const std::size_t colon = key.find(':');
    if (colon == std::string::npos) {
      out.shared.push_back(set);
      continue;
    }
    const std::string label = set.substr(0, colon);
    auto it = std::find_if(out.entries.begin(), out.entries.end(), [&](const ControllerEntry& e) { return e.label == label; });
    if (it == out.entries.end()) {
      std::string labels;
      for (const auto& e : out.entries) labels += (labels.empty() ? "" : ", ") + e.label;
      throw UsageError("--set " + key + ": no controller is labelled '" + label + "' (labels: " + labels +
                       "; name one with --controller PLUGIN@LABEL)");
    }
    if (colon + 1 == set.size() || set[colon + 1] == '=') throw UsageError("--set " + set + ": expected LABEL:KEY=VALUE");
    it->sets.push_back(set.substr(colon + 1));
  }
  return out;
}

std::string configurationOf(const Scenario& sc, const std::string& plugin_name, const std::vector<std::string>& sets) {
  const ControllerConfig& config = sc.configFor(plugin_name);
  std::string file = "scenario `controller:` only";
  if (!config.path.empty()) {
    std::error_code ec;
    const fs::path rel = fs::path(config.path).lexically_relative(fs::current_path(ec));
    const bool below = !ec && !rel.empty() && *rel.begin() != "..";
    file = below ? rel.string() : config.path;
  }
  for (const auto& set : sets)
    if (isControllerKey(set)) file += " + " + set;
  return file;
}

namespace {

// Each controller's entry, the scenario with its --set, and its plugin's own
// name (which picks its configuration out of the scenario), checked once
// before any child starts.
struct CheckedController {
  ControllerEntry entry;
  std::vector<std::string> sets;  // shared, then its own
  std::string plugin_name;
  std::string configuration;
};

std::vector<CheckedController> checkControllers(const ControllerEntries& ce, const std::vector<std::string>& shared,
                                                const std::string& scenario) {
  std::vector<CheckedController> out;
  for (const auto& e : ce.entries) {
    CheckedController c{e, shared, Plugin::load(resolveController(e.plugin))->name(), ""};
    c.sets.insert(c.sets.end(), e.sets.begin(), e.sets.end());
    c.configuration = configurationOf(loadScenario(scenario, c.sets), c.plugin_name, c.sets);
    out.push_back(std::move(c));
  }
  return out;
}

// The --set list split into fixed overrides and swept axes.
struct SweepAxes {
  std::vector<std::string> fixed, keys;
  std::vector<std::vector<std::string>> values;
};

// A swept key given again (swept twice, or also fixed) is refused: the later
// --set would win in every run while the table showed the swept values.
SweepAxes sweepAxes(const std::vector<std::string>& sets) {
  SweepAxes a;
  std::vector<std::string> fixed_keys;
  for (const auto& s : sets) {
    const std::size_t eq = s.find('=');
    if (eq == std::string::npos || eq == 0) throw UsageError("--set " + s + ": expected KEY=V1,V2,...");
    const std::string key = s.substr(0, eq);
    const auto vals = splitValues(s.substr(eq + 1));
    const bool swept_before = std::find(a.keys.begin(), a.keys.end(), key) != a.keys.end();
    const bool fixed_before = std::find(fixed_keys.begin(), fixed_keys.end(), key) != fixed_keys.end();
    if (vals.size() == 1) {
      if (swept_before) throw UsageError("--set " + key + ": swept and also given a fixed value; give it once");
      a.fixed.push_back(s);
      fixed_keys.push_back(key);
    } else {
      if (swept_before) throw UsageError("--set " + key + ": swept twice; give all its values in one --set");
      if (fixed_before) throw UsageError("--set " + key + ": swept and also given a fixed value; give it once");
      a.keys.push_back(key);
      a.values.push_back(vals);
    }
  }
  if (a.keys.empty()) throw UsageError("sweep: no --set KEY=V1,V2,... with more than one value");
  return a;
}

// A controller's own --set may neither sweep (the grid is every controller's)
// nor fix a swept key (its runs would take that value while the table showed
// the swept one).
void refuseControllerAxes(const ControllerEntries& ce, const SweepAxes& a) {
  for (const auto& e : ce.entries)
    for (const auto& set : e.sets) {
      const std::string key = set.substr(0, set.find('='));
      if (std::find(a.keys.begin(), a.keys.end(), key) != a.keys.end())
        throw UsageError("--set " + e.label + ":" + key + ": " + key + " is swept; a controller's own --set may not fix it");
      if (splitValues(set.substr(set.find('=') + 1)).size() > 1)
        throw UsageError("--set " + e.label + ":" + key + ": a controller's own --set takes one value (a grid axis "
                         "is every controller's: give it without the label)");
    }
}

std::vector<std::vector<std::size_t>> gridOf(const std::vector<std::vector<std::string>>& values) {
  std::vector<std::vector<std::size_t>> grid = {{}};
  for (const auto& v : values) {
    std::vector<std::vector<std::size_t>> next;
    for (const auto& g : grid)
      for (std::size_t i = 0; i < v.size(); ++i) {
        next.push_back(g);
        next.back().push_back(i);
      }
    grid = next;
  }
  return grid;
}

// |value| of a YAML number, the norm of a list of numbers, NaN otherwise.
double amplitudeOf(const std::string& value) {
  try {
    const YAML::Node n = YAML::Load(value);
    if (n.IsScalar()) return std::abs(n.as<double>());
    if (n.IsSequence()) {
      double s = 0;
      for (const auto& e : n) s += e.as<double>() * e.as<double>();
      return std::sqrt(s);
    }
  } catch (const YAML::Exception&) {
  }
  return NAN;
}

std::vector<std::string> pointSets(const SweepResult& s, const SweepAxes& a, const std::vector<std::size_t>& point) {
  std::vector<std::string> sets = a.fixed;
  for (std::size_t k = 0; k < s.keys.size(); ++k) sets.push_back(s.keys[k] + "=" + s.values[k][point[k]]);
  return sets;
}

// "key=value, ..." of the axes after the amplitude at one grid point.
std::string otherAxesAt(const SweepResult& s, const std::vector<std::size_t>& point) {
  std::string at;
  for (std::size_t k = 1; k < s.keys.size(); ++k) at += (k > 1 ? ", " : "") + s.keys[k] + "=" + s.values[k][point[k]];
  return at;
}

void rankBest(SweepResult& s) {
  for (std::size_t i = 0; i < s.runs.size(); ++i) {
    const ChildRun& r = s.runs[i];
    const std::string at = otherAxesAt(s, s.grid[s.point_of[i]]);
    auto it = std::find_if(s.best.begin(), s.best.end(),
                           [&](const SweepResult::Best& b) { return b.label == r.label && b.at == at; });
    if (it == s.best.end()) it = s.best.insert(s.best.end(), SweepResult::Best{r.label, at, NAN, 0, {}});
    it->run_of.push_back(i);
    if (r.result.outcome != outcome::kCompleted) continue;
    const double a = s.amplitude[s.point_of[i]];
    it->amplitude = std::isnan(it->amplitude) ? a : std::max(it->amplitude, a);
    ++it->completed;
  }
}

bool anyFailedRun(const std::vector<ChildRun>& runs) {
  return std::any_of(runs.begin(), runs.end(), [](const ChildRun& r) { return r.failed(); });
}

}  // namespace

namespace {

// Every run of characters outside [A-Za-z0-9.-] becomes one '_'; none at the ends.
std::string folderWord(const std::string& text) {
  std::string out;
  for (char ch : text) {
    const bool keep = std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '-';
    if (keep)
      out += ch;
    else if (!out.empty() && out.back() != '_')
      out += '_';
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out;
}

// "disturbances.0.force" -> "force": the last component that is not a list index.
std::string keyWord(const std::string& key) {
  std::string last;
  std::size_t from = 0;
  for (;;) {
    const std::size_t dot = key.find('.', from);
    const std::string part = key.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
    if (!part.empty() && part.find_first_not_of("0123456789") != std::string::npos) last = part;
    if (dot == std::string::npos) break;
    from = dot + 1;
  }
  return folderWord(last.empty() ? key : last);
}

}  // namespace

std::vector<std::string> sweepPointNames(const std::vector<std::string>& keys,
                                         const std::vector<std::vector<std::string>>& values,
                                         const std::vector<std::vector<std::size_t>>& grid) {
  constexpr std::size_t kMaxName = 80;
  std::vector<std::string> names;
  std::set<std::string> taken;
  for (const auto& point : grid) {
    std::string name;
    for (std::size_t k = 0; k < keys.size(); ++k) {
      const std::string v = folderWord(values[k][point[k]]);
      name += (k ? "__" : "") + keyWord(keys[k]) + "_" + (v.empty() ? "v" : v);
    }
    if (name.size() > kMaxName) name.resize(kMaxName);
    if (name.empty() || name[0] == '.' || name[0] == '-') name = "p" + name;
    std::string unique = name;
    for (int n = 2; taken.count(unique); ++n) unique = name + "_" + std::to_string(n);
    taken.insert(unique);
    names.push_back(unique);
  }
  return names;
}

std::vector<std::string> splitValues(const std::string& list) {
  std::vector<std::string> out;
  std::string cur;
  int depth = 0;
  char quote = 0;
  for (char ch : list) {
    if (quote) {
      if (ch == quote) quote = 0;
    } else if (ch == '"' || ch == '\'') {
      quote = ch;
    } else if (ch == '[' || ch == '{') {
      ++depth;
    } else if (ch == ']' || ch == '}') {
      --depth;
    } else if (ch == ',' && depth == 0) {
      out.push_back(cur);
      cur.clear();
      continue;
    }
    cur += ch;
  }
  out.push_back(cur);
  return out;
}

int batchExitCode(const std::vector<ChildRun>& runs) {
  if (std::any_of(runs.begin(), runs.end(), [](const ChildRun& r) { return r.bad_input; })) return 2;
  return anyFailedRun(runs) ? 1 : 0;
}

bool CompareResult::anyFailed() const { return anyFailedRun(runs); }
bool SweepResult::anyFailed() const { return anyFailedRun(runs); }

CompareResult compare(const BatchOptions& o) {
  CompareResult c;
  // Validated once here: bad input is reported once, not per child.
  const ControllerEntries ce = controllerEntries(o.controllers, o.sets);
  c.scenario = loadScenario(o.scenario, ce.shared);
  const std::vector<CheckedController> checked = checkControllers(ce, ce.shared, o.scenario);
  c.out_dir = o.out_dir.empty() ? (fs::path("runs") / ("compare-" + c.scenario.name)).string() : o.out_dir;
  prepareOutputFolder(c.out_dir, "compare", newRunId(), o.force);
  for (const auto& ctrl : checked) {
    ChildRun run;
    run.label = ctrl.entry.label;
    run.controller = ctrl.entry.plugin;
    run.sets = ctrl.sets;
    run.configuration = ctrl.configuration;
    run.dir = (fs::path(c.out_dir) / run.label).string();
    c.runs.push_back(std::move(run));
  }
  runChildRuns(c.runs, o);
  return c;
}

namespace {

// A finished run of an earlier sweep with the same identity, read back as it was reported.
void reuseFinished(ChildRun& run) {
  int status = 0;
  if (!runFinished(run.dir, status) || readRunIdentity(run.dir) != run.identity) return;
  try {
    RunResult r = readRunRecord((fs::path(run.dir) / "summary.json").string());
    if (r.run_id.empty() || r.run_id != folderRunId(run.dir)) return;
    // A crash may not repeat (a machine out of memory, a signal from outside): such a run runs again.
    if (r.outcome == outcome::kCrashed) return;
    run.result = r;
    run.run_id = r.run_id;
    run.reused = true;
  } catch (const HostError&) {
  }
}

}  // namespace

SweepResult planSweep(const BatchOptions& o) {
  SweepResult s;
  const ControllerEntries ce = controllerEntries(o.controllers, o.sets);
  const SweepAxes axes = sweepAxes(ce.shared);
  refuseControllerAxes(ce, axes);
  s.keys = axes.keys;
  s.values = axes.values;
  s.grid = gridOf(s.values);
  s.scenario = loadScenario(o.scenario, axes.fixed);
  const std::vector<CheckedController> checked = checkControllers(ce, axes.fixed, o.scenario);
  s.out_dir = o.out_dir.empty() ? (fs::path("runs") / ("sweep-" + s.scenario.name)).string() : o.out_dir;
  for (const auto& point : s.grid) s.amplitude.push_back(amplitudeOf(s.values[0][point[0]]));
  s.point_name = sweepPointNames(s.keys, s.values, s.grid);
  // Every run planned, and its effective scenario validated, before the output folder is touched.
  for (const auto& ctrl : checked)
    for (std::size_t p = 0; p < s.grid.size(); ++p) {
      ChildRun run;
      run.label = ctrl.entry.label;
      run.controller = ctrl.entry.plugin;
      // Its own --set before the swept values, so that the last values of `sets` are the point's (printProgress).
      run.sets = ctrl.sets;
      const std::vector<std::string> point = pointSets(s, axes, s.grid[p]);
      run.sets.insert(run.sets.end(), point.begin() + static_cast<long>(axes.fixed.size()), point.end());
      run.configuration = ctrl.configuration;
      run.dir = (fs::path(s.out_dir) / run.label / s.point_name[p]).string();
      run.identity = runIdentity(loadScenario(o.scenario, run.sets), run.controller, ctrl.plugin_name);
      s.runs.push_back(run);
      s.point_of.push_back(p);
    }
  const std::string id = newRunId();
  const bool resumed = o.resume && keepOutputFolder(s.out_dir, "sweep", id);
  if (!resumed) prepareOutputFolder(s.out_dir, "sweep", id, o.force);
  std::set<std::string> dirs;
  for (ChildRun& run : s.runs) {
    if (resumed) reuseFinished(run);
    s.reused += run.reused;
    dirs.insert(run.dir);
  }
  if (resumed) s.removed_stale = removeStaleRuns(s.out_dir, dirs);
  return s;
}

void runSweep(SweepResult& s, const BatchOptions& o) {
  runChildRuns(s.runs, o);
  rankBest(s);
}

SweepResult sweep(const BatchOptions& o) {
  SweepResult s = planSweep(o);
  runSweep(s, o);
  return s;
}

}  // namespace pb::host
