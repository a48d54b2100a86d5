// `pushbench tune TUNE.yaml` (docs/tune.md): tunes one controller's
// parameters with a derivative-free NLopt algorithm. Every objective
// evaluation is a batch of runs of a training campaign (the campaign
// machinery and its executors); the best parameters are then judged against
// the untuned controller on the training and on a held-out set of
// disturbances. This module returns data; the CLI prints.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "pushbench/host/batch/campaign.hpp"

namespace pb::host {

// One tuned key of the tuned controller's runs, searched in [lower, upper].
struct TuneParameter {
  std::string key;      // dotted scenario key as --set (controller.* reaches the controller's configuration)
  double lower = 0, upper = 1;
  bool log = false;     // searched uniformly in log(value)
  double initial = NAN; // NaN: the middle of the scaled range
  // The --set value, "{}" standing for the value: e.g. "[-100, {}]" tunes one element of a list
  // the configuration holds whole.
  std::string form = "{}";
};

// The largest survived push of an evaluation (docs/tune.md "Objective"): per direction, the
// bisection of threshold.hpp on the amplitude of `along`, each round a batch of `at_once` runs
// of the training campaign's scenario and set: (not its axes) through the campaign machinery.
struct TuneThreshold {
  std::string along;                              // scenario key, e.g. disturbances.0.force
  std::vector<std::array<double, 3>> directions;  // unit vectors of a vector key; empty: a number key
  double max = 0, tol = 0;                        // searched in (0, max] to within tol
  int at_once = 2;                                // runs per round
};

// cost = survival · (1 − survival rate) + mean_iae · mean IAE + worst_iae · worst IAE
//      + threshold · (1 − largest survived push / max),
// the IAE over the runs that survived (iae_if_none without one), the largest survived push the
// mean over the directions of `search`; minimised.
struct TuneObjective {
  double survival = 0, mean_iae = 0, worst_iae = 0, threshold = 0;  // weights, >= 0, not all 0
  double iae_if_none = 10;  // [m s] the IAE terms when no run survived
  TuneThreshold search;     // the threshold term's search (threshold > 0)
  // Whether an evaluation runs the training set (a threshold-only cost does not need it).
  bool batchTerms() const { return survival > 0 || mean_iae > 0 || worst_iae > 0; }
};

struct TuneSpec {
  std::string file;          // the tune file (messages)
  std::string description;
  CampaignSpec training;     // the base campaign with the training set; controllers: the tuned one only
  CampaignSpec heldout;      // the base campaign with the held-out set; controllers: the tuned one only
  std::string controller;    // label of the tuned controller in the base campaign
  std::vector<TuneParameter> parameters;
  TuneObjective objective;
  std::string algorithm = "bobyqa";  // bobyqa | subplex | crs2 | direct-l
  uint64_t seed = 1;
  int budget = 20;           // objective evaluations
  std::string out_dir;       // default runs/tune-<file stem>
};

// Throws ScenarioError "FILE:LINE: key: problem" (and the base campaign's own errors).
TuneSpec loadTune(const std::string& path);
TuneSpec parseTune(const std::string& text, const std::string& file, const std::string& base_dir);

// The unit box of the optimiser and back: u in [0, 1] is linear in the value,
// or in its logarithm for a log parameter (lower > 0).
double toUnit(const TuneParameter& p, double value);
double fromUnit(const TuneParameter& p, double u);
// The text a value is given to the runs as (and hashed as): 8 significant digits.
std::string parameterText(double value);
// The --set value of a parameter: its form with the value's text in it.
std::string parameterValue(const TuneParameter& p, double value);

// What one evaluation's runs gave.
struct TuneStats {
  long runs = 0, survived = 0, fell = 0, failed = 0;
  double mean_iae = NAN, worst_iae = NAN;  // [m s] over the runs that survived (NaN: none)
  double threshold = NAN;   // the largest survived push, mean over the directions (NaN: not searched)
  long threshold_runs = 0;  // the runs of the threshold searches
};
double tuneCost(const TuneObjective& o, const TuneStats& s);

// Evaluates one parameter vector (as its --set texts) in its own folder.
class TuneEvaluator {
 public:
  virtual ~TuneEvaluator() = default;
  // The identity of the evaluation of `sets` in `dir`: a hash of its effective
  // inputs (for a campaign: of its runs' identities). Runs nothing.
  virtual std::string identity(const std::vector<std::string>& sets, const std::string& dir) = 0;
  // Runs the evaluation of `sets` in `dir` (reusing whatever of it is finished there).
  virtual TuneStats evaluate(const std::vector<std::string>& sets, const std::string& dir) = 0;
};

struct TuneEvaluation {
  std::size_t index = 0;
  std::vector<double> values;     // per parameter, as given to the runs (parameterText read back)
  std::vector<std::string> sets;  // KEY=TEXT
  std::string id;                 // folder name under OUT/evals/
  TuneStats stats;
  double cost = NAN;
  bool cached = false;            // read back from an earlier invocation
};

struct TuneResult {
  std::vector<TuneEvaluation> evaluations;
  std::size_t best = 0;     // index of the lowest cost (the first of equals)
  std::string stop;         // why NLopt stopped
};

using TuneCallback = std::function<void(const TuneEvaluation& e, const TuneResult& so_far)>;

// Runs the optimiser over `evaluator` for spec.budget evaluations. Evaluation
// folders are OUT/evals/<hash of its --set texts>/; one whose evaluation.json
// records the same identity is read back instead of evaluated, so an
// interrupted tune replays the optimiser's sequence from there and continues.
// An exception of the evaluator (an interrupt) ends the tune with it.
TuneResult runTune(const TuneSpec& spec, TuneEvaluator& evaluator, const TuneCallback& on_evaluation = {});

// The evaluator of a tune: spec.training with the tuned controller's runs
// given the parameter values, on spec.training's executor.
class CampaignTuneEvaluator : public TuneEvaluator {
 public:
  explicit CampaignTuneEvaluator(const TuneSpec& spec, CampaignCallback on_run = {});
  std::string identity(const std::vector<std::string>& sets, const std::string& dir) override;
  TuneStats evaluate(const std::vector<std::string>& sets, const std::string& dir) override;

 private:
  Campaign& planned(const std::vector<std::string>& sets, const std::string& dir);
  // The threshold term: the searches of every direction; adds their runs to s.
  void searchThreshold(const std::vector<std::string>& sets, const std::string& dir, TuneStats& s);
  void checkRuns(const Campaign& c, const std::vector<std::string>& sets, const std::string& dir) const;
  const TuneSpec& spec_;
  CampaignCallback on_run_;
  std::string planned_key_;
  Campaign plan_;
};

// The statistics of a finished campaign's controller k.
TuneStats statsOf(const Campaign& c, std::size_t controller);

// The untuned against the tuned controller, on one set of disturbances.
struct TuneComparison {
  std::string set;           // "training" | "held-out"
  Campaign campaign;         // controllers: untuned, tuned (paired statistics of campaign_report)
  TuneStats untuned, tuned;
  double untuned_cost = NAN, tuned_cost = NAN;
};

// Runs `base` (training or held-out) with two controllers, the untuned one and
// the one with `best` applied, in OUT/<folder>/, and writes its campaign report there.
TuneComparison compareTuned(const TuneSpec& spec, const CampaignSpec& base, const TuneEvaluation& best,
                            const std::string& set, const std::string& folder, const CampaignCallback& on_run = {});

// OUT/tune.csv, tune.md, convergence.svg and best.yaml (the controller
// configuration: `base:` the tuned controller's original file, plus the tuned
// controller.* keys). `comparisons` may be empty (no final evaluation).
void writeTuneReport(const TuneSpec& spec, const TuneResult& r, const std::vector<TuneComparison>& comparisons);

}  // namespace pb::host
