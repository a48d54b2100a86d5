// Campaign files (docs/campaigns.md): parsing, expansion into samples and
// runs, the run identity (hash) and reading a finished run folder back.
#include "pushbench/host/batch/campaign.hpp"
#include "pushbench/host/run/run_guard.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "pushbench/host/batch/compare.hpp"
#include "pushbench/host/scenario/document_file.hpp"
#include "pushbench/host/util/format.hpp"
#include "pushbench/host/batch/job_pool.hpp"
#include "pushbench/host/run/plugin.hpp"
#include "pushbench/host/scenario/scenario.hpp"
#include "pushbench/host/util/text_file.hpp"
#include "pushbench/host/util/counter_random.hpp"
#include "pushbench/sdk/config.hpp"

namespace fs = std::filesystem;

namespace pb::host {

namespace {

using pb::config::Value;

// A YAML value as the one-line text handed to --set.
std::string flowText(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

// `set:` maps a dotted key to a YAML value.
std::vector<std::string> setList(const Value& v) {
  std::vector<std::string> out;
  if (!v.defined()) return out;
  if (!v.isMap()) v.fail("must be a map KEY: VALUE (dotted scenario keys)");
  std::set<std::string> seen;
  for (const auto& [key, value] : v.entries()) {
    if (!seen.insert(key).second) v.source().fail(value.node(), v.path(), key + " given twice");
    out.push_back(key + "=" + flowText(value.node()));
  }
  return out;
}

// A non-empty string.
std::string text(const Value& v) { return v.name(); }

// [low, high] with low <= high.
std::pair<double, double> range(const Value& v) {
  if (!v.isList() || v.size() != 2) v.fail("must be a list [low, high]");
  const double lo = v[0].number(), hi = v[1].number();
  if (hi < lo) v.fail("must have low <= high");
  return {lo, hi};
}

// A fixed override of a key that is also an axis: the later --set would win in
// every run while the table showed the axis values, so it is refused.
void refuseAxisKeys(const Value& v, const std::vector<std::string>& sets, const std::set<std::string>& axis_keys) {
  for (const auto& set : sets) {
    const std::string k = set.substr(0, set.find('='));
    if (axis_keys.count(k)) v.fail(k + " is an axis; an axis key may not also be set");
  }
}

CampaignAxis parseAxis(const Value& n, bool random) {
  CampaignAxis a;
  n.allowKeys(random ? std::set<std::string>{"key", "uniform", "integer", "choice", "push"}
                     : std::set<std::string>{"key", "values", "range", "push"});
  a.key = text(n["key"]);
  int forms = 0;
  if (const Value v = random ? n["choice"] : n["values"]; v.defined()) {
    if (!v.isList() || v.size() == 0) v.fail("must be a non-empty list of values");
    for (std::size_t i = 0; i < v.size(); ++i) a.values.push_back(flowText(v[i].node()));
    a.kind = random ? CampaignAxis::Kind::Choice : CampaignAxis::Kind::Values;
    ++forms;
  }
  if (const Value r = n["range"]; !random && r.defined()) {
    // [from, to, count]: count evenly spaced values, both ends included.
    if (!r.isList() || r.size() != 3) r.fail("must be [from, to, count]");
    const double from = r[0].number(), to = r[1].number();
    const long count = r[2].integer(1, 100000);
    for (long i = 0; i < count; ++i)
      a.values.push_back(formatNumber(count == 1 ? from : from + (to - from) * static_cast<double>(i) / static_cast<double>(count - 1), "%.10g"));
    a.kind = CampaignAxis::Kind::Values;
    ++forms;
  }
  if (const Value u = n["uniform"]; random && u.defined()) {
    std::tie(a.lo, a.hi) = range(u);
    a.kind = CampaignAxis::Kind::Uniform;
    ++forms;
  }
  if (const Value u = n["integer"]; random && u.defined()) {
    std::tie(a.lo, a.hi) = range(u);
    a.integer = true;
    a.kind = CampaignAxis::Kind::Uniform;
    ++forms;
  }
  if (const Value p = n["push"]; p.defined()) {
    // A horizontal force [N]: magnitude and direction (deg, 0 = +x, 90 = +y), drawn uniformly
    // (random) or every combination of `magnitudes` and `directions` (grid).
    if (random) {
      p.allowKeys({"magnitude", "direction"});
      std::tie(a.lo, a.hi) = range(p["magnitude"]);
      if (a.lo < 0) p["magnitude"].fail("must be >= 0");
      if (p["direction"].defined()) std::tie(a.dir_lo, a.dir_hi) = range(p["direction"]);
      a.kind = CampaignAxis::Kind::Push;
    } else {
      p.allowKeys({"magnitudes", "directions"});
      const Value m = p["magnitudes"], d = p["directions"];
      if (!m.isList() || m.size() == 0) m.fail("must be a non-empty list [N]");
      if (!d.isList() || d.size() == 0) d.fail("must be a non-empty list [deg]");
      for (std::size_t i = 0; i < m.size(); ++i)
        for (std::size_t j = 0; j < d.size(); ++j) {
          const double mag = m[i].number();
          const double dir = d[j].number() * M_PI / 180.0;
          a.values.push_back("[" + formatNumber(mag * std::cos(dir), "%.6g") + ", " + formatNumber(mag * std::sin(dir), "%.6g") + ", 0]");
        }
      a.kind = CampaignAxis::Kind::Values;
    }
    ++forms;
  }
  if (forms != 1) n.fail(random ? "needs exactly one of uniform, integer, choice, push" : "needs exactly one of values, range, push");
  return a;
}

// Draw i of axis k is keyed by (seed, draw, axis, component): growing `samples` keeps the old ones.
double uniform01(uint64_t seed, uint64_t draw, uint64_t axis, uint64_t component) {
  return uniformAt(seed, draw, axis, component);
}

std::string drawValue(const CampaignAxis& a, uint64_t seed, uint64_t draw, uint64_t axis) {
  const double u = uniform01(seed, draw, axis, 0);
  switch (a.kind) {
    case CampaignAxis::Kind::Uniform:
      if (a.integer) return std::to_string(static_cast<long>(a.lo) + static_cast<long>(std::floor(u * (a.hi - a.lo + 1))));
      return formatNumber(a.lo + u * (a.hi - a.lo), "%.6g");
    case CampaignAxis::Kind::Choice:
      return a.values[std::min(a.values.size() - 1, static_cast<std::size_t>(u * static_cast<double>(a.values.size())))];
    case CampaignAxis::Kind::Push: {
      const double mag = std::stod(formatNumber(a.lo + u * (a.hi - a.lo), "%.6g"));
      const double deg = std::stod(formatNumber(a.dir_lo + uniform01(seed, draw, axis, 1) * (a.dir_hi - a.dir_lo), "%.6g"));
      const double r = deg * M_PI / 180.0;
      return "[" + formatNumber(mag * std::cos(r), "%.6g") + ", " + formatNumber(mag * std::sin(r), "%.6g") + ", 0]";
    }
    case CampaignAxis::Kind::Values: break;
  }
  return "";
}

// |v| and the xy direction [deg, in [0, 360)] of a value: a number, or a list of numbers.
void magnitudeOf(const std::string& value, double& magnitude, double& direction) {
  magnitude = direction = NAN;
  try {
    const YAML::Node n = YAML::Load(value);
    if (n.IsScalar()) {
      magnitude = std::abs(n.as<double>());
    } else if (n.IsSequence() && n.size() >= 2) {
      double s = 0;
      for (const auto& e : n) s += e.as<double>() * e.as<double>();
      magnitude = std::sqrt(s);
      const double x = n[0].as<double>(), y = n[1].as<double>();
      if (x != 0 || y != 0) {
        direction = std::atan2(y, x) * 180.0 / M_PI;
        if (direction < 0) direction += 360.0;
        direction = std::stod(formatNumber(direction, "%.4g"));
      }
    }
  } catch (const YAML::Exception&) {
  }
}

std::vector<CampaignController> parseControllers(const Value& cs) {
  if (!cs.isList() || cs.size() == 0) cs.fail("must be a non-empty list of {plugin, label, set}");
  std::vector<CampaignController> out;
  std::set<std::string> labels;
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const Value e = cs[i];
    CampaignController c;
    if (e.isScalar()) {
      c.plugin = e.text();
    } else {
      e.allowKeys({"plugin", "label", "set"});
      c.plugin = text(e["plugin"]);
      if (e["label"].defined()) c.label = text(e["label"]);
      c.sets = setList(e["set"]);
    }
    if (c.label.empty()) c.label = controllerLabel(c.plugin);
    if (controllerLabel(c.label) != c.label) e["label"].fail("must use only letters, digits, '_' and '-'");
    if (!labels.insert(c.label).second) e["label"].fail("'" + c.label + "' given twice (name them with label:)");
    out.push_back(c);
  }
  return out;
}

// grid: and random:; returns the swept keys. A key swept by two axes would make
// every run take the later one's value while the table showed both.
std::set<std::string> parseAxes(const Value& root, CampaignSpec& s) {
  std::set<std::string> axis_keys;
  auto addAxis = [&](std::vector<CampaignAxis>& to, const Value& n, bool random) {
    to.push_back(parseAxis(n, random));
    if (!axis_keys.insert(to.back().key).second) n.source().fail(n.node(), to.back().key, "swept by two axes");
  };
  if (const Value g = root["grid"]; g.defined()) {
    if (!g.isList()) g.fail("must be a list of axes");
    for (std::size_t i = 0; i < g.size(); ++i) addAxis(s.grid, g[i], false);
  }
  if (const Value r = root["random"]; r.defined()) {
    r.allowKeys({"samples", "seed", "axes"});
    s.samples = r["samples"].integer(1, 10000000);
    if (r["seed"].defined()) s.seed = static_cast<uint64_t>(r["seed"].integer(0, 4294967295L));
    const Value ax = r["axes"];
    if (!ax.isList() || ax.size() == 0) ax.fail("must be a non-empty list of axes");
    for (std::size_t i = 0; i < ax.size(); ++i) addAxis(s.random, ax[i], true);
  }
  return axis_keys;
}

void parseRepetitions(const Value& r, CampaignSpec& s) {
  if (r.isScalar()) {
    s.repetitions = static_cast<int>(r.integer(1, 100000));
  } else {
    r.allowKeys({"count", "keys"});
    s.repetitions = static_cast<int>(r["count"].integer(1, 100000));
    if (const Value k = r["keys"]; k.defined()) {
      if (!k.isList()) k.fail("must be a list of integer scenario keys (seeds)");
      for (std::size_t i = 0; i < k.size(); ++i) s.repetition_keys.push_back(text(k[i]));
    }
  }
  if (s.repetitions > 1 && s.repetition_keys.empty())
    r.fail("more than one repetition needs keys: (the seeds each repetition changes); "
           "the same scenario twice gives the same result");
}

// An axis key may not also be given a value elsewhere: the value would be lost.
void refuseSetAxisKeys(const Value& root, const CampaignSpec& s, const std::set<std::string>& axis_keys) {
  refuseAxisKeys(root["set"], s.sets, axis_keys);
  for (std::size_t i = 0; i < s.controllers.size(); ++i)
    refuseAxisKeys(root["controllers"][i]["set"], s.controllers[i].sets, axis_keys);
  for (const auto& k : s.repetition_keys)
    if (axis_keys.count(k)) root["repetitions"]["keys"].fail(k + " is an axis; an axis key may not also be set");
}

// The axis the survival-against-magnitude plot uses: as given, else the first push axis, else the first axis.
std::string magnitudeKey(const Value& m, const CampaignSpec& s, const std::set<std::string>& axis_keys) {
  if (m.defined()) {
    const std::string key = text(m);
    if (!axis_keys.count(key)) m.fail("'" + key + "' is not an axis key");
    return key;
  }
  for (const auto* axes : {&s.random, &s.grid})
    for (const auto& a : *axes)
      if (a.kind == CampaignAxis::Kind::Push) return a.key;
  if (!s.grid.empty()) return s.grid[0].key;
  if (!s.random.empty()) return s.random[0].key;
  return "";
}

CampaignExecutor parseExecutor(const Value& e) {
  e.allowKeys({"kind", "jobs", "chunk", "partition", "sbatch", "sbatch_args", "poll"});
  CampaignExecutor x;
  if (e["kind"].defined()) x.kind = e["kind"].oneOf({"local", "slurm"});
  x.jobs = static_cast<int>(e.integer("jobs", x.jobs, 1, 256));
  x.chunk = static_cast<int>(e.integer("chunk", x.chunk, 1, 100000));
  if (e["partition"].defined()) x.partition = text(e["partition"]);
  if (e["sbatch"].defined()) x.sbatch = text(e["sbatch"]);
  if (const Value a = e["sbatch_args"]; a.defined()) {
    if (!a.isList()) a.fail("must be a list of arguments");
    for (std::size_t i = 0; i < a.size(); ++i) x.sbatch_args.push_back(text(a[i]));
  }
  x.poll = e.number("poll", x.poll, pb::config::above(0));
  return x;
}

CampaignSpec parseDocument(const Value& root, const std::string& file, const std::string& base_dir) {
  root.allowKeys({"description", "scenario", "set", "controllers", "grid", "random", "repetitions", "magnitude", "timeout",
                  "keep", "executor", "out"});
  CampaignSpec s;
  s.file = file;
  if (root["description"].defined()) s.description = text(root["description"]);
  s.scenario = pb::config::resolvePath(base_dir, text(root.required("scenario")));
  s.sets = setList(root["set"]);
  s.controllers = parseControllers(root["controllers"]);
  const std::set<std::string> axis_keys = parseAxes(root, s);
  if (const Value r = root["repetitions"]; r.defined()) parseRepetitions(r, s);
  refuseSetAxisKeys(root, s, axis_keys);
  s.magnitude_key = magnitudeKey(root["magnitude"], s, axis_keys);
  s.timeout = root.number("timeout", s.timeout, pb::config::atLeast(1));
  if (root["keep"].defined()) s.keep_log = root["keep"].oneOf({"summary", "log"}) == "log";
  if (const Value e = root["executor"]; e.defined()) s.executor = parseExecutor(e);
  if (root["out"].defined()) s.out_dir = pb::config::resolvePath(base_dir, text(root["out"]));
  if (s.out_dir.empty()) s.out_dir = (fs::path("runs") / ("campaign-" + fs::path(file).stem().string())).string();
  return s;
}

}  // namespace

CampaignSpec parseCampaignDocument(const Value& root, const std::string& file, const std::string& base_dir) {
  return parseDocument(root, file, base_dir);
}

CampaignSpec parseCampaign(const std::string& text, const std::string& file, const std::string& base_dir) {
  return parseDocumentText(text, file, base_dir, parseDocument);
}

CampaignSpec loadCampaign(const std::string& path) { return loadDocumentFile(path, parseCampaign); }

std::string readRunOutcome(const std::string& dir, RunResult& result) {
  const fs::path d(dir);
  int status = 0;
  if (!runFinished(dir, status)) return "";
  try {
    result = readRunRecord((d / "summary.json").string());
  } catch (const HostError& e) {
    result = RunResult();
    result.reason = e.what();
  }
  if (WIFSIGNALED(status)) {
    result.reason = "killed by " + signalName(WTERMSIG(status));
    return outcome::kCrashed;
  }
  if (result.outcome.empty()) return outcome::kFailed;
  // The run stopped itself at the campaign's timeout (`pushbench run --time-limit`).
  if (result.outcome == outcome::kFailed && result.reason.rfind(kTimeLimitReason, 0) == 0) return "timeout";
  return result.outcome;
}

namespace {

// Every combination of the grid's values, the first axis slowest.
std::vector<std::vector<std::string>> gridPoints(const CampaignSpec& spec) {
  std::vector<std::vector<std::string>> points = {{}};
  for (const auto& a : spec.grid) {
    std::vector<std::vector<std::string>> next;
    for (const auto& p : points)
      for (const auto& v : a.values) {
        next.push_back(p);
        next.back().push_back(v);
      }
    points = next;
  }
  return points;
}

// Where the magnitude axis stands among the axes (axis_keys.size(): none).
std::size_t magnitudeAxis(const CampaignSpec& spec, const std::vector<std::string>& axis_keys) {
  for (std::size_t k = 0; k < axis_keys.size(); ++k)
    if (axis_keys[k] == spec.magnitude_key) return k;
  return axis_keys.size();
}

// Grid points, then random draws per point, each repeated.
std::vector<CampaignSample> planSamples(const CampaignSpec& spec, const std::vector<std::string>& axis_keys) {
  const std::vector<std::vector<std::string>> points = gridPoints(spec);
  const long draws = spec.random.empty() ? 1 : spec.samples;
  const std::size_t mag_axis = magnitudeAxis(spec, axis_keys);
  std::vector<CampaignSample> samples;
  for (std::size_t p = 0; p < points.size(); ++p)
    for (long d = 0; d < draws; ++d)
      for (int r = 0; r < spec.repetitions; ++r) {
        CampaignSample s;
        s.index = samples.size();
        s.point = p;
        s.draw = spec.random.empty() ? -1 : d;
        s.repetition = r;
        s.values = points[p];
        // A draw depends on (seed, grid point, draw, axis): the same point gets the same draws.
        for (std::size_t k = 0; k < spec.random.size(); ++k)
          s.values.push_back(drawValue(spec.random[k], spec.seed, static_cast<uint64_t>(p) * 1000003ULL + static_cast<uint64_t>(d), k));
        if (mag_axis < s.values.size()) magnitudeOf(s.values[mag_axis], s.magnitude, s.direction_deg);
        s.sets = spec.sets;
        for (std::size_t k = 0; k < axis_keys.size(); ++k) s.sets.push_back(axis_keys[k] + "=" + s.values[k]);
        for (const auto& key : spec.repetition_keys) s.sets.push_back(key + "=" + std::to_string(r));
        samples.push_back(s);
      }
  return samples;
}

// The run of sample `s` with controller `k`: its scenario validated (a bad axis value fails the
// whole campaign at once), its folder by its identity, its arguments, and what an earlier
// campaign left of it.
CampaignRun planRun(const CampaignSpec& spec, const std::string& out_dir, const CampaignSample& s, std::size_t k,
                    const std::string& plugin_name) {
  const auto& ctrl = spec.controllers[k];
  std::vector<std::string> sets = s.sets;
  sets.insert(sets.end(), ctrl.sets.begin(), ctrl.sets.end());
  const Scenario sc = loadScenario(spec.scenario, sets);
  CampaignRun run;
  run.sample = s.index;
  run.controller = k;
  run.hash = runIdentity(sc, ctrl.plugin, plugin_name);
  run.dir = (fs::path(out_dir) / "runs" / ctrl.label / run.hash).string();
  run.args = {"run", spec.scenario, "--controller", ctrl.plugin, "--out", run.dir, "--quiet",
              "--time-limit", formatNumber(spec.timeout, "%.10g")};
  for (const auto& set : sets) run.args.insert(run.args.end(), {"--set", set});
  // `keep: summary` needs no log: not writing one saves its time and disk (not part of the hash:
  // the run's data does not depend on it).
  if (!spec.keep_log) run.args.insert(run.args.end(), {"--set", "log.format=none"});
  run.outcome = readRunOutcome(run.dir, run.result);
  // A record that cannot be read (cut short) is no result to count: the run runs again.
  if (run.outcome == outcome::kFailed && run.result.outcome.empty()) run.outcome.clear();
  run.reused = !run.outcome.empty();
  return run;
}

}  // namespace

Campaign planCampaign(const CampaignSpec& spec) {
  Campaign c;
  c.spec = spec;
  c.out_dir = spec.out_dir;
  for (const auto& a : spec.grid) c.axis_keys.push_back(a.key);
  for (const auto& a : spec.random) c.axis_keys.push_back(a.key);
  c.samples = planSamples(spec, c.axis_keys);

  // Controllers: each loaded once (bad plugins fail before anything runs).
  std::vector<std::string> plugin_names;
  for (const auto& ctrl : spec.controllers) plugin_names.push_back(Plugin::load(resolveController(ctrl.plugin))->name());

  std::set<std::string> keep;
  for (const auto& s : c.samples)
    for (std::size_t k = 0; k < spec.controllers.size(); ++k) {
      CampaignRun run = planRun(spec, c.out_dir, s, k, plugin_names[k]);
      if (!keep.insert(run.dir).second)
        throw ScenarioError(spec.file + ": samples " + std::to_string(s.index) +
                            " and an earlier one run the same scenario with " + spec.controllers[k].label +
                            " (an axis that changes nothing, or repetitions without keys)");
      c.runs.push_back(run);
    }

  // Folders of runs that are not part of this campaign (an earlier version of it) go.
  c.removed_stale = removeStaleRuns((fs::path(c.out_dir) / "runs").string(), keep);
  return c;
}

}  // namespace pb::host
