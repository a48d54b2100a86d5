// sweep: the grid over --set values, its run folders and resume, and the best run of each row.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "batch_controllers.hpp"
#include "pushbench/host/batch/run_store.hpp"
#include "pushbench/host/record/run_folder.hpp"
#include "pushbench/host/util/format.hpp"

namespace fs = std::filesystem;

namespace pb::host {

namespace {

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

bool SweepResult::anyFailed() const { return anyFailedRun(runs); }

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
