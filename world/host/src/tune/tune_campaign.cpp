// The campaign side of `pushbench tune` (docs/tune.md): an evaluation is the
// training campaign with the tuned values, the final comparison is a campaign
// of the untuned and the tuned controller, and the reports.
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "pushbench/host/report/campaign_report.hpp"
#include "pushbench/host/batch/compare.hpp"
#include "pushbench/host/util/format.hpp"
#include "pushbench/host/run/plugin.hpp"
#include "pushbench/host/report/reports.hpp"
#include "pushbench/host/batch/run_store.hpp"
#include "pushbench/host/scenario/scenario.hpp"
#include "pushbench/host/report/svg_plot.hpp"
#include "pushbench/host/batch/threshold.hpp"
#include "pushbench/host/tune/tune.hpp"

namespace fs = std::filesystem;

namespace pb::host {

namespace {

CampaignSpec withValues(const CampaignSpec& base, const std::vector<std::string>& sets, const std::string& dir) {
  CampaignSpec s = base;
  s.controllers[0].sets.insert(s.controllers[0].sets.end(), sets.begin(), sets.end());
  s.out_dir = dir;
  return s;
}

void writeText(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw HostError(p.string() + ": cannot write");
}

std::string num(double v) { return std::isfinite(v) ? formatNumber(v, "%.6g") : ""; }

// The searches of a threshold term: one per direction, one for a scalar key.
std::size_t searches(const TuneThreshold& t) { return t.directions.empty() ? 1 : t.directions.size(); }

// The value of the searched key in one threshold run of search d: the amplitude, or the
// amplitude along direction d.
std::string amplitudeText(const TuneThreshold& t, std::size_t d, double amplitude) {
  if (t.directions.empty()) return formatNumber(amplitude, "%.10g");
  std::string s = "[";
  for (int i = 0; i < 3; ++i) s += (i ? ", " : "") + formatNumber(amplitude * t.directions[d][i] + 0.0, "%.10g");
  return s + "]";
}

// One round of a threshold search: the training campaign's scenario, set: and tuned controller,
// its axes (and repetitions) replaced by one grid axis of the proposed amplitudes.
CampaignSpec thresholdRound(const CampaignSpec& training, const TuneThreshold& t, std::size_t d,
                            const std::vector<double>& amplitudes, const std::vector<std::string>& sets, const std::string& dir) {
  CampaignSpec s = withValues(training, sets, dir);
  s.random.clear();
  s.samples = 0;
  s.repetitions = 1;
  s.repetition_keys.clear();
  CampaignAxis a;
  a.key = t.along;
  for (double amp : amplitudes) a.values.push_back(amplitudeText(t, d, amp));
  s.grid = {a};
  s.magnitude_key = t.along;
  return s;
}

// Round r of direction d, in its own folder of the evaluation's (a campaign removes the stale
// run folders of its own folder only).
std::string roundDir(const std::string& dir, std::size_t d, int round) {
  return (fs::path(dir) / ("threshold-" + std::to_string(d) + "-" + std::to_string(round))).string();
}

}  // namespace

CampaignTuneEvaluator::CampaignTuneEvaluator(const TuneSpec& spec, CampaignCallback on_run)
    : spec_(spec), on_run_(std::move(on_run)) {}

Campaign& CampaignTuneEvaluator::planned(const std::vector<std::string>& sets, const std::string& dir) {
  std::string key = dir;
  for (const auto& s : sets) key += "\n" + s;
  if (key != planned_key_) {
    plan_ = planCampaign(withValues(spec_.training, sets, dir));
    planned_key_ = key;
  }
  return plan_;
}

std::string CampaignTuneEvaluator::identity(const std::vector<std::string>& sets, const std::string& dir) {
  // The campaign's run identities: the effective scenario and controller configuration of every run.
  std::string runs;
  if (spec_.objective.batchTerms())
    for (const auto& r : planned(sets, dir).runs) runs += r.hash + "\n";
  if (spec_.objective.threshold > 0) {
    // A search's later rounds follow from its outcomes; its first round (max and the points below
    // it) is fixed: its runs name the scenario and the controller, the bracket and round size the rest.
    const TuneThreshold& t = spec_.objective.search;
    runs += "threshold " + formatNumber(t.max, "%.17g") + " " + formatNumber(t.tol, "%.17g") + " " +
            std::to_string(t.at_once) + "\n";
    for (std::size_t d = 0; d < searches(t); ++d) {
      ThresholdSearch search(0.0, t.max, t.tol);
      const Campaign c = planCampaign(thresholdRound(spec_.training, t, d, search.propose(t.at_once), sets, roundDir(dir, d, 0)));
      for (const auto& r : c.runs) runs += r.hash + "\n";
    }
  }
  return stableHash(runs);
}

TuneStats CampaignTuneEvaluator::evaluate(const std::vector<std::string>& sets, const std::string& dir) {
  TuneStats s;
  if (spec_.objective.batchTerms()) {
    Campaign& c = planned(sets, dir);
    executeCampaign(c, on_run_);
    checkRuns(c, sets, dir);
    writeCampaignReport(c);
    planned_key_.clear();  // its runs are finished now: a later plan must read them back
    s = statsOf(c, 0);
  }
  if (spec_.objective.threshold > 0) searchThreshold(sets, dir, s);
  return s;
}

void CampaignTuneEvaluator::searchThreshold(const std::vector<std::string>& sets, const std::string& dir, TuneStats& s) {
  const TuneThreshold& t = spec_.objective.search;
  double sum = 0;
  for (std::size_t d = 0; d < searches(t); ++d) {
    ThresholdSearch search(0.0, t.max, t.tol);
    for (int round = 0;; ++round) {
      const std::vector<double> amps = search.propose(t.at_once);
      if (amps.empty()) break;
      Campaign c = planCampaign(thresholdRound(spec_.training, t, d, amps, sets, roundDir(dir, d, round)));
      executeCampaign(c, on_run_);
      checkRuns(c, sets, dir);
      for (const auto& r : c.runs)
        for (double amp : amps)
          if (amplitudeText(t, d, amp) == c.samples.at(r.sample).values.at(0))
            search.record(amp, r.outcome == outcome::kCompleted);
      s.threshold_runs += static_cast<long>(c.runs.size());
    }
    sum += search.result().survived;
  }
  s.threshold = sum / static_cast<double>(searches(t));
}

void CampaignTuneEvaluator::checkRuns(const Campaign& c, const std::vector<std::string>& sets, const std::string& dir) const {
  // A run that exited 2 was refused its input (a tuned key the controller does not know, a value
  // outside what it accepts): that is the tune file's error, not a cost.
  for (const auto& r : c.runs)
    if (int status = 0; runFinished(r.dir, status) && WIFEXITED(status) && WEXITSTATUS(status) == 2) {
      std::string values;
      for (const auto& s : sets) values += (values.empty() ? "" : ", ") + s;
      throw ScenarioError(spec_.file + ": parameters: a run with " + values + " was refused: " + r.result.reason);
    }
  // A run whose record cannot be read (its process died before it was written) is no cost: the
  // campaign runs it again next time, so the evaluation is not recorded and the tune stops here.
  for (const auto& r : c.runs)
    if (r.outcome == outcome::kFailed && r.result.outcome.empty())
      throw HostError(spec_.file + ": evaluation in " + dir + ": a run left no record (" + r.result.reason +
                      "); run the tune again to run it again");
}

TuneStats statsOf(const Campaign& c, std::size_t controller) {
  const CampaignSummary S = summarizeCampaign(c);
  const CampaignSummary::Controller& k = S.controllers.at(controller);
  TuneStats s;
  s.runs = k.runs;
  s.survived = k.survived;
  s.fell = k.fell;
  s.failed = k.failed;
  if (!k.iae.empty()) {
    double sum = 0;
    for (double v : k.iae) sum += v;
    s.mean_iae = sum / static_cast<double>(k.iae.size());
    s.worst_iae = k.iae.back();
  }
  return s;
}

TuneComparison compareTuned(const TuneSpec& spec, const CampaignSpec& base, const TuneEvaluation& best,
                            const std::string& set, const std::string& folder, const CampaignCallback& on_run) {
  TuneComparison t;
  t.set = set;
  CampaignSpec s = base;
  CampaignController tuned = s.controllers[0];
  tuned.label = s.controllers[0].label + "-tuned";
  tuned.sets.insert(tuned.sets.end(), best.sets.begin(), best.sets.end());
  s.controllers.push_back(tuned);
  s.out_dir = (fs::path(spec.out_dir) / folder).string();
  t.campaign = planCampaign(s);
  executeCampaign(t.campaign, on_run);
  writeCampaignReport(t.campaign);
  t.untuned = statsOf(t.campaign, 0);
  t.tuned = statsOf(t.campaign, 1);
  t.untuned_cost = tuneCost(spec.objective, t.untuned);
  t.tuned_cost = tuneCost(spec.objective, t.tuned);
  return t;
}

namespace {

std::string csvOf(const TuneSpec& spec, const TuneResult& r) {
  std::ostringstream o;
  o << "evaluation,id";
  for (const auto& p : spec.parameters) o << "," << csvCell(p.key);
  const bool th = spec.objective.threshold > 0;  // its columns only where it is a term
  o << ",runs,survived,fell,failed,mean_iae,worst_iae" << (th ? ",threshold,threshold_runs" : "") << ",cost,best_cost\n";
  double best = INFINITY;
  for (const auto& e : r.evaluations) {
    best = std::min(best, e.cost);
    o << e.index << "," << e.id;
    for (double v : e.values) o << "," << parameterText(v);
    o << "," << e.stats.runs << "," << e.stats.survived << "," << e.stats.fell << "," << e.stats.failed << ","
      << num(e.stats.mean_iae) << "," << num(e.stats.worst_iae);
    if (th) o << "," << num(e.stats.threshold) << "," << e.stats.threshold_runs;
    o << "," << num(e.cost) << "," << num(best) << "\n";
  }
  return o.str();
}

std::string convergenceSvg(const TuneResult& r) {
  Series cost, best;
  cost.label = "cost of the evaluation";
  cost.markers = true;
  best.label = "best so far";
  best.steps = true;
  double b = INFINITY;
  for (const auto& e : r.evaluations) {
    b = std::min(b, e.cost);
    cost.x.push_back(static_cast<double>(e.index));
    cost.y.push_back(e.cost);
    best.x.push_back(static_cast<double>(e.index));
    best.y.push_back(b);
  }
  cost.dashed = true;
  return svgPlot("Tune convergence", "evaluation", "cost (minimised)", {cost, best});
}

// The controller configuration file the tuned controller ran with (over its `base:` chain).
std::string originalConfig(const TuneSpec& spec) {
  const CampaignSpec& c = spec.training;
  std::vector<std::string> sets = c.sets;
  sets.insert(sets.end(), c.controllers[0].sets.begin(), c.controllers[0].sets.end());
  const Scenario sc = loadScenario(c.scenario, sets);
  const std::string name = Plugin::load(resolveController(c.controllers[0].plugin))->name();
  return sc.configFor(name).path;
}

// `base:` the original, then the tuned controller.* keys as nested maps.
std::string bestYaml(const TuneSpec& spec, const TuneEvaluation& best, std::vector<std::string>& not_controller) {
  YAML::Node doc(YAML::NodeType::Map);
  const std::string original = originalConfig(spec);
  if (!original.empty())
    doc["base"] = fs::relative(fs::absolute(original), fs::absolute(spec.out_dir)).lexically_normal().string();
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    const std::string& key = spec.parameters[i].key;
    if (key.rfind("controller.", 0) != 0) {
      not_controller.push_back(best.sets[i]);
      continue;
    }
    std::vector<std::string> parts;
    std::stringstream ks(key.substr(11));
    for (std::string part; std::getline(ks, part, '.');) parts.push_back(part);
    YAML::Node n = doc;
    for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
      if (!n[parts[k]].IsMap()) n[parts[k]] = YAML::Node(YAML::NodeType::Map);
      n.reset(n[parts[k]]);
    }
    n[parts.back()] = YAML::Load(parameterValue(spec.parameters[i], best.values[i]));
  }
  YAML::Emitter e;
  e << doc;
  return "# The tuned configuration of " + spec.controller + " (pushbench tune " + fs::path(spec.file).filename().string() +
         "): its original file as base, and the tuned keys.\n" + e.c_str() + "\n";
}

std::string statsRow(const std::string& label, const TuneStats& s, double cost) {
  const auto ci = wilsonInterval(s.survived, s.runs);
  std::ostringstream o;
  o << " | " << label << " | " << s.runs << " | " << s.survived << " | [" << formatNumber(100 * ci.first, "%.1f") << ", "
    << formatNumber(100 * ci.second, "%.1f") << "] % | " << formatOrNa(s.mean_iae) << " | " << formatOrNa(s.worst_iae) << " | "
    << formatOrNa(cost) << " |\n";
  return o.str();
}

std::string markdown(const TuneSpec& spec, const TuneResult& r, const std::vector<TuneComparison>& comparisons,
                     const std::vector<std::string>& not_controller, bool plot) {
  const TuneEvaluation& best = r.evaluations[r.best];
  const TuneObjective& o = spec.objective;
  std::ostringstream md;
  md << "# Tune " << fs::path(spec.file).stem().string() << "\n\n";
  if (!spec.description.empty()) md << spec.description << "\n\n";
  md << "Controller `" << spec.controller << "`, NLopt " << spec.algorithm << " (seed " << spec.seed << "), "
     << r.evaluations.size() << " of " << spec.budget << " evaluations (" << r.stop << "), each "
     << best.stats.runs << " runs of the training set.\n\n"
     << "Cost (minimised) = " << formatNumber(o.survival, "%.6g") << " (1 - survival rate) + " << formatNumber(o.mean_iae, "%.6g")
     << " mean IAE + " << formatNumber(o.worst_iae, "%.6g") << " worst IAE";
  if (o.threshold > 0) {
    md << " + " << formatNumber(o.threshold, "%.6g") << " (1 - largest survived push / " << formatNumber(o.search.max, "%.6g")
       << "), the amplitude of `" << o.search.along << "` by bisection to " << formatNumber(o.search.tol, "%.6g") << ", "
       << o.search.at_once << " runs a round";
    if (!o.search.directions.empty()) md << ", mean over " << o.search.directions.size() << " direction(s)";
    md << " (the comparisons below: without this term)";
  }
  md << ", IAE [m s] over the runs that survived (" << formatNumber(o.iae_if_none, "%.6g") << " when none did).\n\n"
     << "| parameter | bounds | scale | initial | best |\n|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    const TuneParameter& p = spec.parameters[i];
    md << "| `" << p.key << "` | [" << formatNumber(p.lower, "%.6g") << ", " << formatNumber(p.upper, "%.6g") << "] | "
       << (p.log ? "log" : "linear") << " | "
       << parameterText(std::isfinite(p.initial) ? p.initial : fromUnit(p, 0.5)) << " | " << parameterText(best.values[i]) << " |\n";
  }
  md << "\nBest: evaluation " << best.index << ", cost " << formatOrNa(best.cost) << " (folder evals/" << best.id
     << "/). Its configuration: best.yaml (`base:` the original file, plus the tuned keys)";
  if (!not_controller.empty()) {
    md << "; scenario keys, not part of it:";
    for (const auto& s : not_controller) md << " `--set " << s << "`";
  }
  md << ".\n";
  for (const auto& c : comparisons) {
    md << "\n## " << c.set << " set: untuned against tuned\n\n" << c.campaign.samples.size() << " samples";
    if (!c.campaign.spec.random.empty()) md << " (random seed " << c.campaign.spec.seed << ")";
    md << ", folder " << fs::path(c.campaign.out_dir).filename().string() << "/ (campaign.md, campaign.csv).\n\n"
       << "| controller | runs | survived | 95 % CI | mean IAE | worst IAE | cost |\n|---|---|---|---|---|---|---|\n"
       << statsRow(spec.controller, c.untuned, c.untuned_cost).substr(1)
       << statsRow(spec.controller + "-tuned", c.tuned, c.tuned_cost).substr(1);
    const CampaignSummary S = summarizeCampaign(c.campaign);
    if (!S.pairs.empty()) {
      const auto& p = S.pairs[0];
      md << "\nPaired: survival only untuned " << p.only_a << ", only tuned " << p.only_b << " (sign test p = "
         << formatNumber(p.survival_p, "%.3g") << "); IAE where both survived: tuned lower in " << p.b_lower_iae
         << ", higher in " << p.a_lower_iae << " (p = " << formatNumber(p.iae_p, "%.3g")
         << "), geometric-mean ratio tuned/untuned " << formatOrNa(p.iae_ratio.ratio) << " [" << formatOrNa(p.iae_ratio.lo)
         << ", " << formatOrNa(p.iae_ratio.hi) << "] over " << p.iae_ratio.pairs << " pairs.\n";
    }
  }
  md << "\n## Evaluations\n\n| # |";
  for (const auto& p : spec.parameters) md << " `" << p.key << "` |";
  const bool th = o.threshold > 0;
  md << " survived | mean IAE | worst IAE |" << (th ? " largest survived push (runs) |" : "") << " cost |\n|---|";
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) md << "---|";
  md << (th ? "---|" : "") << "---|---|---|---|\n";
  for (const auto& e : r.evaluations) {
    md << "| " << e.index << (e.index == best.index ? " (best)" : "") << " |";
    for (double v : e.values) md << " " << parameterText(v) << " |";
    md << " " << e.stats.survived << "/" << e.stats.runs << " | " << formatOrNa(e.stats.mean_iae) << " | "
       << formatOrNa(e.stats.worst_iae) << " | ";
    if (th) md << formatOrNa(e.stats.threshold) << " (" << e.stats.threshold_runs << ") | ";
    md << formatOrNa(e.cost) << " |\n";
  }
  md << "\nFiles: tune.csv (every evaluation)" << (plot ? ", convergence.svg" : "") << ", best.yaml; evals/<id>/ (one campaign per evaluation).\n";
  if (plot) md << "\n![convergence](convergence.svg)\n";
  return md.str();
}

}  // namespace

void writeTuneReport(const TuneSpec& spec, const TuneResult& r, const std::vector<TuneComparison>& comparisons) {
  const fs::path out(spec.out_dir);
  fs::create_directories(out);
  writeText(out / "tune.csv", csvOf(spec, r));
  if (r.evaluations.empty()) return;
  std::vector<std::string> not_controller;
  writeText(out / "best.yaml", bestYaml(spec, r.evaluations[r.best], not_controller));
  const std::string svg = convergenceSvg(r);
  if (!svg.empty()) writeText(out / "convergence.svg", svg);
  writeText(out / "tune.md", markdown(spec, r, comparisons, not_controller, !svg.empty()));
}

}  // namespace pb::host
