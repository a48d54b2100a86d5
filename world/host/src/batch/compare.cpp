// compare: child runs and their collected records, and what sweep.cpp shares (batch_controllers.hpp).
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
#include "batch_controllers.hpp"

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

bool anyFailedRun(const std::vector<ChildRun>& runs) {
  return std::any_of(runs.begin(), runs.end(), [](const ChildRun& r) { return r.failed(); });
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

}  // namespace pb::host
