// The optimiser of `pushbench tune` (docs/tune.md "Algorithms", "Resume"):
// NLopt in the unit box of the parameters, each objective value from the
// evaluator or from the evaluation record an earlier invocation left.
#include <nlopt.h>

#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "pushbench/host/util/errors.hpp"
#include "pushbench/host/batch/run_store.hpp"
#include "pushbench/host/tune/tune.hpp"

namespace fs = std::filesystem;

namespace pb::host {

namespace {

constexpr const char* kRecordFile = "evaluation.json";

nlopt_algorithm algorithmOf(const std::string& name) {
  if (name == "subplex") return NLOPT_LN_SBPLX;
  if (name == "crs2") return NLOPT_GN_CRS2_LM;
  if (name == "direct-l") return NLOPT_GN_DIRECT_L;
  return NLOPT_LN_BOBYQA;
}

std::string stopReason(nlopt_result r) {
  switch (r) {
    case NLOPT_MAXEVAL_REACHED: return "budget reached";
    case NLOPT_SUCCESS: return "converged";
    case NLOPT_STOPVAL_REACHED: return "stop value reached";
    case NLOPT_FTOL_REACHED: return "converged (cost tolerance)";
    case NLOPT_XTOL_REACHED: return "converged (parameter tolerance)";
    case NLOPT_MAXTIME_REACHED: return "time limit";
    case NLOPT_ROUNDOFF_LIMITED: return "stopped by round-off";
    case NLOPT_FORCED_STOP: return "stopped";
    case NLOPT_OUT_OF_MEMORY: return "out of memory";
    case NLOPT_INVALID_ARGS: return "invalid arguments";
    default: return "failed";
  }
}

// NaN is written as null (JSON has no NaN) and read back as NaN.
double numberOf(const nlohmann::json& j) { return j.is_number() ? j.get<double>() : NAN; }
nlohmann::json jsonOf(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

// The record of a finished evaluation: its identity and statistics (doubles
// round-trip exactly, so a replayed optimiser sees the very same costs).
bool readRecord(const fs::path& dir, const std::string& identity, TuneStats& s) {
  std::ifstream in(dir / kRecordFile);
  if (!in) return false;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (j.at("identity").get<std::string>() != identity) return false;
    s.runs = j.at("runs").get<long>();
    s.survived = j.at("survived").get<long>();
    s.fell = j.at("fell").get<long>();
    s.failed = j.at("failed").get<long>();
    s.mean_iae = numberOf(j.at("mean_iae"));
    s.worst_iae = numberOf(j.at("worst_iae"));
    // Written only by an evaluation with the threshold term (whose identity says so).
    s.threshold = j.contains("threshold") ? numberOf(j.at("threshold")) : NAN;
    s.threshold_runs = j.value("threshold_runs", 0L);
    return true;
  } catch (const nlohmann::json::exception&) {
    return false;  // cut short: evaluated again
  }
}

// Whole or not at all (temp file + rename): a kill mid-write leaves no half record.
void writeRecord(const fs::path& dir, const std::string& identity, const std::vector<std::string>& sets, const TuneStats& s) {
  nlohmann::json j;
  j["identity"] = identity;
  j["sets"] = sets;
  j["runs"] = s.runs;
  j["survived"] = s.survived;
  j["fell"] = s.fell;
  j["failed"] = s.failed;
  j["mean_iae"] = jsonOf(s.mean_iae);
  j["worst_iae"] = jsonOf(s.worst_iae);
  if (s.threshold_runs > 0) {
    j["threshold"] = jsonOf(s.threshold);
    j["threshold_runs"] = s.threshold_runs;
  }
  fs::create_directories(dir);
  const fs::path tmp = dir / (std::string(kRecordFile) + ".tmp");
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << j.dump(1) << "\n";
    if (!out) throw HostError(tmp.string() + ": cannot write");
  }
  fs::rename(tmp, dir / kRecordFile);
}

struct Driver {
  const TuneSpec& spec;
  TuneEvaluator& evaluator;
  const TuneCallback& cb;
  TuneResult result;
  std::exception_ptr error;
  nlopt_opt opt = nullptr;

  double evaluate(const double* u) {
    TuneEvaluation e;
    e.index = result.evaluations.size();
    std::string key;
    for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
      const TuneParameter& p = spec.parameters[i];
      const std::string text = parameterText(fromUnit(p, u[i]));
      e.values.push_back(std::stod(text));  // what the runs are given
      e.sets.push_back(p.key + "=" + parameterValue(p, e.values.back()));
      key += e.sets.back() + "\n";
    }
    e.id = stableHash(key);
    const fs::path dir = fs::path(spec.out_dir) / "evals" / e.id;
    const std::string identity = evaluator.identity(e.sets, dir.string());
    e.cached = readRecord(dir, identity, e.stats);
    if (!e.cached) {
      e.stats = evaluator.evaluate(e.sets, dir.string());
      writeRecord(dir, identity, e.sets, e.stats);
    }
    e.cost = tuneCost(spec.objective, e.stats);
    result.evaluations.push_back(e);
    if (e.cost < result.evaluations[result.best].cost || result.evaluations.size() == 1) result.best = e.index;
    if (cb) cb(result.evaluations.back(), result);
    return e.cost;
  }
};

double objective(unsigned, const double* u, double*, void* data) {
  Driver& d = *static_cast<Driver*>(data);
  if (d.error) return std::numeric_limits<double>::infinity();
  // Some algorithms (CRS2) ask for a few more than maxeval: the budget is the budget.
  if (d.result.evaluations.size() >= static_cast<std::size_t>(d.spec.budget)) {
    nlopt_force_stop(d.opt);
    return std::numeric_limits<double>::infinity();
  }
  try {
    return d.evaluate(u);
  } catch (...) {
    // NLopt is C: the exception (an interrupt, a failed executor) is carried past it.
    d.error = std::current_exception();
    return std::numeric_limits<double>::infinity();
  }
}

}  // namespace

TuneResult runTune(const TuneSpec& spec, TuneEvaluator& evaluator, const TuneCallback& on_evaluation) {
  const unsigned n = static_cast<unsigned>(spec.parameters.size());
  Driver d{spec, evaluator, on_evaluation, {}, nullptr, nullptr};
  // The seeded generator (CRS2's population; every algorithm, for the same sequence on every machine).
  nlopt_srand(static_cast<unsigned long>(spec.seed));
  nlopt_opt opt = nlopt_create(algorithmOf(spec.algorithm), n);
  d.opt = opt;
  if (!opt) throw HostError(spec.file + ": NLopt could not create " + spec.algorithm + " for " + std::to_string(n) + " parameters");
  // The first steps reach a quarter of the box (one side of it is at least half the box away).
  std::vector<double> lo(n, 0.0), hi(n, 1.0), u(n), step(n, 0.25);
  for (unsigned i = 0; i < n; ++i) {
    const TuneParameter& p = spec.parameters[i];
    u[i] = std::isfinite(p.initial) ? toUnit(p, p.initial) : 0.5;
  }
  nlopt_set_lower_bounds(opt, lo.data());
  nlopt_set_upper_bounds(opt, hi.data());
  nlopt_set_min_objective(opt, objective, &d);
  nlopt_set_maxeval(opt, spec.budget);
  nlopt_set_initial_step(opt, step.data());
  // Parameters closer than this in the unit box are one value to a batch of runs.
  nlopt_set_xtol_abs1(opt, 1e-6);
  if (spec.algorithm == "crs2") nlopt_set_population(opt, 0);  // NLopt's default, 10 (n + 1)
  double f = 0;
  const nlopt_result r = nlopt_optimize(opt, u.data(), &f);
  nlopt_destroy(opt);
  if (d.error) std::rethrow_exception(d.error);
  if (r < 0 && d.result.evaluations.empty())
    throw HostError(spec.file + ": NLopt " + spec.algorithm + " failed: " + stopReason(r));
  d.result.stop = d.result.evaluations.size() >= static_cast<std::size_t>(spec.budget) ? "budget reached" : stopReason(r);
  return d.result;
}

}  // namespace pb::host
