// Tune files (docs/tune.md): the base campaign, the tuned parameters and their
// scaling to the optimiser's unit box, the objective, the algorithm and the
// training / held-out sets of disturbances.
#include "pushbench/host/tune/tune.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "pushbench/host/util/errors.hpp"
#include "pushbench/host/scenario/document_file.hpp"
#include "pushbench/host/util/format.hpp"
#include "pushbench/sdk/config.hpp"

namespace fs = std::filesystem;

namespace pb::host {

namespace {

using pb::config::Value;

CampaignSpec baseCampaign(const Value& v, const std::string& file, const std::string& base_dir) {
  if (v.isScalar()) {
    // A campaign file: its own messages name its own lines.
    const std::string path = pb::config::resolvePath(base_dir, v.name());
    std::string text, problem;
    if (!pb::sdk::readInputFile(path, text, problem)) v.fail("cannot read '" + path + "': " + problem);
    fs::path dir = fs::path(path).parent_path();
    try {
      return parseCampaignDocument(Value(pb::config::parse(text, path), "", pb::config::Source(path)), path,
                                   dir.empty() ? "." : dir.string());
    } catch (const pb::config::ConfigError& e) {
      throw ScenarioError(e.what());
    }
  }
  if (!v.isMap()) v.fail("must be a campaign file or a campaign map (docs/campaigns.md)");
  return parseCampaignDocument(v, file, base_dir);
}

std::set<std::string> axisKeys(const CampaignSpec& c) {
  std::set<std::string> keys;
  for (const auto* axes : {&c.grid, &c.random})
    for (const auto& a : *axes) keys.insert(a.key);
  return keys;
}

// A set of disturbances: the base campaign with its random seed or sample count
// changed, or its grid or random axes replaced (written as in a campaign file).
CampaignSpec disturbanceSet(const Value& v, const CampaignSpec& base, const std::string& base_dir) {
  CampaignSpec s = base;
  if (!v.defined()) return s;
  v.allowKeys({"seed", "samples", "grid", "random"});
  if (v["grid"].defined() || v["random"].defined()) {
    // The axes through the campaign reader, on a document of the axes alone (its lines are this file's).
    YAML::Node doc(YAML::NodeType::Map);
    doc["scenario"] = base.scenario;
    doc["controllers"].push_back(base.controllers.at(0).plugin);
    if (v["grid"].defined()) doc["grid"] = v["grid"].node();
    if (v["random"].defined()) doc["random"] = v["random"].node();
    const CampaignSpec axes = parseCampaignDocument(Value(doc, v.path(), v.source()), v.source().file(), base_dir);
    if (v["grid"].defined()) s.grid = axes.grid;
    if (v["random"].defined()) {
      s.random = axes.random;
      s.samples = axes.samples;
      s.seed = axes.seed;
    }
    const std::set<std::string> keys = axisKeys(s);
    auto refuse = [&](const std::vector<std::string>& sets, const std::string& where) {
      for (const auto& set : sets)
        if (keys.count(set.substr(0, set.find('='))))
          v.fail(set.substr(0, set.find('=')) + " is an axis here and also set in the base campaign's " + where);
    };
    refuse(s.sets, "set:");
    for (const auto& c : s.controllers) refuse(c.sets, "controller " + c.label + " set:");
    if (!keys.count(s.magnitude_key)) s.magnitude_key = axes.magnitude_key;
  }
  if (const Value seed = v["seed"]; seed.defined()) {
    if (s.random.empty()) seed.fail("the campaign has no random axes");
    s.seed = static_cast<uint64_t>(seed.integer(0, 4294967295L));
  }
  if (const Value n = v["samples"]; n.defined()) {
    if (s.random.empty()) n.fail("the campaign has no random axes");
    s.samples = n.integer(1, 10000000);
  }
  return s;
}

TuneParameter parseParameter(const Value& n) {
  n.allowKeys({"key", "bounds", "scale", "initial", "form"});
  TuneParameter p;
  p.key = n.required("key").name();
  const std::vector<double> b = n.required("bounds").numbers(2);
  p.lower = b[0];
  p.upper = b[1];
  if (!(p.lower < p.upper)) n["bounds"].fail("must be [lower, upper] with lower < upper");
  if (n["scale"].defined()) p.log = n["scale"].oneOf({"linear", "log"}) == "log";
  if (p.log && !(p.lower > 0)) n["bounds"].fail("a log scale needs lower > 0");
  if (const Value i = n["initial"]; i.defined()) p.initial = i.number(pb::config::between(p.lower, p.upper));
  if (const Value f = n["form"]; f.defined()) {
    p.form = f.name();
    const std::size_t at = p.form.find("{}");
    if (at == std::string::npos || p.form.find("{}", at + 2) != std::string::npos) f.fail("must hold {} (the value) once");
    try {
      YAML::Load(parameterValue(p, p.lower));
    } catch (const YAML::Exception&) {
      f.fail("is not a YAML value with a number in it: " + parameterValue(p, p.lower));
    }
  }
  return p;
}

TuneObjective parseObjective(const Value& v) {
  TuneObjective o;
  if (v.isScalar()) {
    const std::string term = v.oneOf({"survival", "mean_iae", "worst_iae", "threshold"});
    (term == "survival" ? o.survival : term == "mean_iae" ? o.mean_iae : term == "worst_iae" ? o.worst_iae : o.threshold) = 1;
    return o;
  }
  v.allowKeys({"survival", "mean_iae", "worst_iae", "threshold", "iae_if_none"});
  o.survival = v.number("survival", 0, pb::config::atLeast(0));
  o.mean_iae = v.number("mean_iae", 0, pb::config::atLeast(0));
  o.worst_iae = v.number("worst_iae", 0, pb::config::atLeast(0));
  o.threshold = v.number("threshold", 0, pb::config::atLeast(0));
  o.iae_if_none = v.number("iae_if_none", o.iae_if_none, pb::config::atLeast(0));
  if (!o.batchTerms() && o.threshold == 0) v.fail("needs a weight > 0 (survival, mean_iae, worst_iae, threshold)");
  return o;
}

// The threshold term's search (`threshold:` of the tune file).
TuneThreshold parseThreshold(const Value& v) {
  v.allowKeys({"along", "directions", "max", "tol", "at_once"});
  TuneThreshold t;
  t.along = v.required("along").name();
  // Without directions the key is a number, the amplitude itself.
  const Value ds = v["directions"];
  if (ds.defined() && (!ds.isList() || ds.size() == 0)) ds.fail("must be a non-empty list of [x, y, z]");
  for (std::size_t i = 0; ds.defined() && i < ds.size(); ++i) {
    const std::vector<double> d = ds[i].numbers(3);
    const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (!(n > 0) || !std::isfinite(n)) ds[i].fail("must not be zero");
    t.directions.push_back({d[0] / n, d[1] / n, d[2] / n});
  }
  t.max = v.required("max").number(pb::config::above(0));
  t.tol = v.required("tol").number(pb::config::above(0));
  if (!(t.tol < t.max)) v["tol"].fail("must be below max");
  t.at_once = static_cast<int>(v.integer("at_once", t.at_once, 1, 256));
  return t;
}

// The tuned controller, alone: the others of the base campaign are not run while tuning.
std::string tunedController(const Value& v, const CampaignSpec& base) {
  if (!v.defined()) {
    if (base.controllers.size() != 1) v.fail("missing (required): the base campaign has several controllers");
    return base.controllers[0].label;
  }
  const std::string label = v.name();
  for (const auto& c : base.controllers)
    if (c.label == label) return label;
  std::string all;
  for (const auto& c : base.controllers) all += (all.empty() ? "" : ", ") + c.label;
  v.fail("'" + label + "' is not a controller of the base campaign (" + all + ")");
}

void keepOnly(CampaignSpec& c, const std::string& label) {
  for (const auto& ctrl : c.controllers)
    if (ctrl.label == label) {
      c.controllers = {ctrl};
      return;
    }
}

TuneSpec parseDocument(const Value& root, const std::string& file, const std::string& base_dir) {
  root.allowKeys({"description", "campaign", "controller", "parameters", "objective", "threshold", "algorithm", "budget",
                  "training", "heldout", "out"});
  TuneSpec t;
  t.file = file;
  if (root["description"].defined()) t.description = root["description"].text();
  const CampaignSpec base = baseCampaign(root.required("campaign"), file, base_dir);
  t.controller = tunedController(root["controller"], base);
  t.training = disturbanceSet(root["training"], base, base_dir);
  t.heldout = disturbanceSet(root.required("heldout"), base, base_dir);
  keepOnly(t.training, t.controller);
  keepOnly(t.heldout, t.controller);

  const Value ps = root.required("parameters");
  if (!ps.isList() || ps.size() == 0) ps.fail("must be a non-empty list of {key, bounds, scale, initial}");
  std::set<std::string> keys;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    t.parameters.push_back(parseParameter(ps[i]));
    const std::string& key = t.parameters.back().key;
    if (!keys.insert(key).second) ps[i]["key"].fail(key + " given twice");
    // A key the campaign also sets would take one of the two values in every run.
    for (const CampaignSpec* c : {&t.training, &t.heldout}) {
      if (axisKeys(*c).count(key)) ps[i]["key"].fail(key + " is an axis of the campaign");
      for (const auto* sets : {&c->sets, &c->controllers[0].sets})
        for (const auto& s : *sets)
          if (s.substr(0, s.find('=')) == key) ps[i]["key"].fail(key + " is also set by the base campaign");
    }
  }
  if (const Value o = root.required("objective"); o.defined()) t.objective = parseObjective(o);
  if (const Value th = root["threshold"]; t.objective.threshold > 0) {
    if (!th.defined()) root["objective"].fail("the threshold term needs the search: threshold: {along, directions, max, tol}");
    t.objective.search = parseThreshold(th);
    // The searched key is the search's alone: a value of the campaign or a tuned one would replace it.
    const std::string& along = t.objective.search.along;
    if (keys.count(along)) th["along"].fail(along + " is also a tuned parameter");
    for (const auto* sets : {&t.training.sets, &t.training.controllers[0].sets})
      for (const auto& s : *sets)
        if (s.substr(0, s.find('=')) == along) th["along"].fail(along + " is also set by the base campaign");
  } else if (th.defined()) {
    th.fail("given, but the objective has no threshold term");
  }
  if (const Value a = root["algorithm"]; a.defined()) {
    if (a.isScalar()) {
      t.algorithm = a.oneOf({"bobyqa", "subplex", "crs2", "direct-l"});
    } else {
      a.allowKeys({"name", "seed"});
      if (a["name"].defined()) t.algorithm = a["name"].oneOf({"bobyqa", "subplex", "crs2", "direct-l"});
      if (a["seed"].defined()) t.seed = static_cast<uint64_t>(a["seed"].integer(0, 4294967295L));
    }
  }
  t.budget = static_cast<int>(root.integer("budget", t.budget, 1, 100000));
  // BOBYQA's first model interpolates 2n+1 points: a smaller budget ends before it starts.
  if (t.algorithm == "bobyqa" && t.budget < 2 * static_cast<int>(t.parameters.size()) + 1)
    root["budget"].fail("bobyqa needs at least 2n+1 = " + std::to_string(2 * t.parameters.size() + 1) +
                        " evaluations for " + std::to_string(t.parameters.size()) + " parameters");
  if (root["out"].defined()) t.out_dir = pb::config::resolvePath(base_dir, root["out"].name());
  if (t.out_dir.empty()) t.out_dir = (fs::path("runs") / ("tune-" + fs::path(file).stem().string())).string();
  return t;
}

}  // namespace

TuneSpec parseTune(const std::string& text, const std::string& file, const std::string& base_dir) {
  return parseDocumentText(text, file, base_dir, parseDocument);
}

TuneSpec loadTune(const std::string& path) { return loadDocumentFile(path, parseTune); }

double toUnit(const TuneParameter& p, double value) {
  const double u = p.log ? (std::log(value) - std::log(p.lower)) / (std::log(p.upper) - std::log(p.lower))
                         : (value - p.lower) / (p.upper - p.lower);
  return std::min(1.0, std::max(0.0, u));
}

double fromUnit(const TuneParameter& p, double u) {
  u = std::min(1.0, std::max(0.0, u));
  // The ends exactly, not exp(log(x)) one ulp off them.
  if (u == 0) return p.lower;
  if (u == 1) return p.upper;
  return p.log ? std::exp(std::log(p.lower) + u * (std::log(p.upper) - std::log(p.lower))) : p.lower + u * (p.upper - p.lower);
}

std::string parameterText(double value) { return formatNumber(value, "%.8g"); }

std::string parameterValue(const TuneParameter& p, double value) {
  std::string s = p.form;
  return s.replace(s.find("{}"), 2, parameterText(value));
}

double tuneCost(const TuneObjective& o, const TuneStats& s) {
  const double rate = s.runs ? static_cast<double>(s.survived) / static_cast<double>(s.runs) : 0.0;
  // No IAE among the survivors (none survived, or their metrics window was not reached): the
  // charge for none, so that the optimiser never sees NaN.
  const double mean = std::isfinite(s.mean_iae) ? s.mean_iae : o.iae_if_none;
  const double worst = std::isfinite(s.worst_iae) ? s.worst_iae : o.iae_if_none;
  double cost = 0;
  // A zero weight drops its term (a NaN IAE must not poison a survival-only objective).
  if (o.survival > 0) cost += o.survival * (1.0 - rate);
  if (o.mean_iae > 0) cost += o.mean_iae * mean;
  if (o.worst_iae > 0) cost += o.worst_iae * worst;
  // Only where it was searched: the comparisons after a tune run the batch terms alone.
  if (o.threshold > 0 && std::isfinite(s.threshold)) cost += o.threshold * (1.0 - s.threshold / o.search.max);
  return cost;
}

}  // namespace pb::host
