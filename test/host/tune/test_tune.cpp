// `pushbench tune`: the tune file reader and its errors, the scaling to the
// unit box, the NLopt driver on an analytic objective through a stub
// evaluator, the resume from the evaluation records, and one small real tune.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <map>
#include <regex>
#include <stdexcept>

#include "campaign_test_util.hpp"
#include "pushbench/host/util/errors.hpp"
#include "pushbench/host/batch/run_store.hpp"
#include "pushbench/host/tune/tune.hpp"

namespace fs = std::filesystem;
using namespace pb::host;
using namespace pb_test;

namespace {

// A tune over the short hanging-robot campaign of the campaign tests (inline).
std::string tuneText(const fs::path& out, const std::string& extra = "", const std::string& params = "") {
  return "description: test tune\n"
         "campaign:\n"
         "  scenario: " + kSrc + "/scenarios/draco2_hang.yaml\n"
         "  set: {duration: 0.2, metrics.window: [0.0, 0.2]}\n"
         "  controllers: [{plugin: joint_pd, label: pd}, {plugin: joint_pd, label: soft, set: {controller.kp.lKnee: 100}}]\n"
         "  random:\n    samples: 2\n    seed: 11\n    axes:\n"
         "      - {key: harness.stiffness, uniform: [20000, 40000]}\n"
         "  timeout: 60\n"
         "controller: pd\n"
         "parameters:\n" +
         (params.empty() ? "  - {key: controller.kp.lKnee, bounds: [50, 2000], scale: log, initial: 300}\n" : params) +
         "objective: {mean_iae: 1}\n"
         "algorithm: {name: subplex, seed: 3}\n"
         "budget: 3\n"
         "heldout: {seed: 12}\n"
         "out: " + out.string() + "\n" + extra;
}

// The message of loading `text` as a tune file `dir/t.yaml`.
std::string errorOf(const fs::path& dir, const std::string& text) {
  const fs::path f = write(dir, "t.yaml", text);
  try {
    loadTune(f.string());
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

}  // namespace

TEST(TuneFile, ReadsEveryPart) {
  const fs::path d = scratch("tune_read");
  const TuneSpec t = loadTune(write(d, "t.yaml", tuneText(d / "out")).string());
  EXPECT_EQ(t.controller, "pd");
  ASSERT_EQ(t.parameters.size(), 1u);
  EXPECT_EQ(t.parameters[0].key, "controller.kp.lKnee");
  EXPECT_TRUE(t.parameters[0].log);
  EXPECT_EQ(t.parameters[0].lower, 50);
  EXPECT_EQ(t.parameters[0].upper, 2000);
  EXPECT_EQ(t.parameters[0].initial, 300);
  EXPECT_EQ(t.algorithm, "subplex");
  EXPECT_EQ(t.seed, 3u);
  EXPECT_EQ(t.budget, 3);
  EXPECT_EQ(t.objective.mean_iae, 1);
  EXPECT_EQ(t.objective.survival, 0);
  // Only the tuned controller runs; training keeps the base's seed, held-out has its own.
  ASSERT_EQ(t.training.controllers.size(), 1u);
  EXPECT_EQ(t.training.controllers[0].label, "pd");
  ASSERT_EQ(t.heldout.controllers.size(), 1u);
  EXPECT_EQ(t.training.seed, 11u);
  EXPECT_EQ(t.heldout.seed, 12u);
  EXPECT_EQ(t.heldout.samples, 2);
  EXPECT_EQ(t.out_dir, (d / "out").string());

  // Replaced axes in a set of disturbances, the objective as one term, the algorithm as a name.
  std::string other = replaced(tuneText(d / "out"), "heldout: {seed: 12}\n",
                               "heldout:\n  random: {samples: 4, seed: 5, axes: [{key: harness.damping, uniform: [100, 200]}]}\n"
                               "training: {samples: 3}\n");
  other = replaced(other, "objective: {mean_iae: 1}", "objective: survival");
  other = replaced(other, "algorithm: {name: subplex, seed: 3}", "algorithm: direct-l");
  const TuneSpec u = loadTune(write(d, "u.yaml", other).string());
  EXPECT_EQ(u.training.samples, 3);
  EXPECT_EQ(u.training.random.at(0).key, "harness.stiffness");
  EXPECT_EQ(u.heldout.samples, 4);
  EXPECT_EQ(u.heldout.seed, 5u);
  ASSERT_EQ(u.heldout.random.size(), 1u);
  EXPECT_EQ(u.heldout.random[0].key, "harness.damping");
  EXPECT_EQ(u.heldout.magnitude_key, "harness.damping");
  EXPECT_EQ(u.objective.survival, 1);
  EXPECT_EQ(u.algorithm, "direct-l");
  EXPECT_EQ(u.seed, 1u);
}

TEST(TuneFile, ABaseCampaignFileIsReadRelativeToTheTuneFile) {
  const fs::path d = scratch("tune_basefile");
  fs::create_directories(d / "c");
  write(d / "c", "base.yaml", campaignText(d / "cout"));
  std::string text = "campaign: c/base.yaml\ncontroller: pd_soft\nparameters:\n  - {key: controller.kd.lKnee, bounds: [1, 10]}\n"
                     "objective: {survival: 1, mean_iae: 0.5}\nbudget: 4\nalgorithm: subplex\nheldout: {seed: 99}\n";
  const TuneSpec t = loadTune(write(d, "t.yaml", text).string());
  EXPECT_EQ(t.controller, "pd_soft");
  ASSERT_EQ(t.training.controllers.size(), 1u);
  EXPECT_EQ(t.training.controllers[0].sets.size(), 1u);  // its own set: of the base campaign
  EXPECT_EQ(t.training.grid.size(), 1u);
  EXPECT_EQ(t.heldout.seed, 99u);
  EXPECT_EQ(t.out_dir, "runs/tune-t");
  // An error inside the base campaign file names that file and its line.
  write(d / "c", "base.yaml", replaced(campaignText(d / "cout"), "timeout: 60", "timeout: -3"));
  const std::string e = errorOf(d, text);
  EXPECT_NE(e.find("c/base.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("timeout"), std::string::npos) << e;
}

// Every bad tune file: one line naming the tune file, the line and the key.
TEST(TuneFile, ErrorsNameFileLineAndKey) {
  const fs::path d = scratch("tune_errors");
  const std::string ok = tuneText(d / "out");
  const std::string f = (d / "t.yaml").string();
  const std::string two = "  - {key: controller.kp.lKnee, bounds: [50, 2000]}\n  - {key: controller.kp.rKnee, bounds: [50, 2000]}\n";
  struct Case {
    std::string text, expect;
  } cases[] = {
      {replaced(ok, "budget: 3", "budgte: 3"), f + ":17: budgte: unknown key"},
      {replaced(ok, "bounds: [50, 2000]", "bounds: [2000, 50]"), f + ":14: parameters.0.bounds: must be [lower, upper] with lower < upper"},
      {replaced(ok, "bounds: [50, 2000]", "bounds: [0, 2000]"), f + ":14: parameters.0.bounds: a log scale needs lower > 0"},
      {replaced(ok, "scale: log", "scale: cubic"), f + ":14: parameters.0.scale: must be linear or log, got 'cubic'"},
      {replaced(ok, "initial: 300", "initial: 3000"), f + ":14: parameters.0.initial: must be <= 2e+03, got 3e+03"},
      {replaced(ok, "controller: pd\n", "controller: stiff\n"), f + ":12: controller: 'stiff' is not a controller of the base campaign (pd, soft)"},
      {replaced(ok, "controller: pd\n", ""), f + ":1: controller: missing (required): the base campaign has several controllers"},
      {replaced(ok, "controller.kp.lKnee, bounds", "harness.stiffness, bounds"), f + ":14: parameters.0.key: harness.stiffness is an axis of the campaign"},
      {replaced(ok, "controller.kp.lKnee, bounds", "duration, bounds"), f + ":14: parameters.0.key: duration is also set by the base campaign"},
      {replaced(ok, "heldout: {seed: 12}\n", ""), f + ":1: heldout: missing (required)"},
      {replaced(ok, "heldout: {seed: 12}", "heldout: {sed: 12}"), f + ":18: heldout.sed: unknown key"},
      {replaced(ok, "heldout: {seed: 12}", "heldout: {random: {samples: 2, axes: [{key: harness.stiffness, uniform: [3, 1]}]}}"),
       f + ":18: heldout.random.axes.0.uniform: must have low <= high"},
      {replaced(ok, "initial: 300}", "initial: 300, form: \"[1, 2]\"}"), f + ":14: parameters.0.form: must hold {} (the value) once"},
      {replaced(ok, "initial: 300}", "initial: 300, form: \"[{}, {}]\"}"), f + ":14: parameters.0.form: must hold {} (the value) once"},
      {replaced(ok, "initial: 300}", "initial: 300, form: \"[{}\"}"), f + ":14: parameters.0.form: is not a YAML value with a number in it: [50"},
      {replaced(ok, "objective: {mean_iae: 1}", "objective: {mean_iae: 0}"), f + ":15: objective: needs a weight > 0"},
      {replaced(ok, "objective: {mean_iae: 1}", "objective: {mean_iae: -1}"), f + ":15: objective.mean_iae: must be >= 0"},
      {replaced(ok, "objective: {mean_iae: 1}", "objective: fastest"), f + ":15: objective: must be survival, mean_iae, worst_iae or threshold"},
      {replaced(ok, "objective: {mean_iae: 1}", "objective: {threshold: 1}"),
       f + ":15: objective: the threshold term needs the search: threshold: {along, directions, max, tol}"},
      {ok + "threshold: {along: disturbances.0.force, max: 60, tol: 1}\n",
       f + ":20: threshold: given, but the objective has no threshold term"},
      {replaced(ok, "objective: {mean_iae: 1}", "objective: threshold") + "threshold: {along: disturbances.0.force, max: 60, tol: 60}\n",
       f + ":20: threshold.tol: must be below max"},
      {replaced(ok, "objective: {mean_iae: 1}", "objective: threshold") + "threshold: {along: disturbances.0.force, max: 0, tol: 1}\n",
       f + ":20: threshold.max: must be > 0"},
      {replaced(ok, "objective: {mean_iae: 1}", "objective: threshold") +
           "threshold: {along: disturbances.0.force, directions: [[0, 1, 0], [0, 0, 0]], max: 60, tol: 1}\n",
       f + ":20: threshold.directions.1: must not be zero"},
      {replaced(ok, "objective: {mean_iae: 1}", "objective: threshold") + "threshold: {along: disturbances.0.force, direction: [0, 1, 0], max: 60, tol: 1}\n",
       f + ":20: threshold.direction: unknown key"},
      {replaced(ok, "objective: {mean_iae: 1}", "objective: threshold") + "threshold: {along: controller.kp.lKnee, max: 60, tol: 1}\n",
       f + ":20: threshold.along: controller.kp.lKnee is also a tuned parameter"},
      {replaced(ok, "objective: {mean_iae: 1}", "objective: threshold") + "threshold: {along: duration, max: 60, tol: 1}\n",
       f + ":20: threshold.along: duration is also set by the base campaign"},
      {replaced(ok, "name: subplex", "name: cobyla"), f + ":16: algorithm.name: must be bobyqa, subplex, crs2 or direct-l"},
      {replaced(replaced(ok, "name: subplex", "name: bobyqa"), "budget: 3", "budget: 2"), f + ":17: budget: bobyqa needs at least 2n+1 = 3 evaluations"},
      {replaced(replaced(tuneText(d / "out", "", two), "name: subplex", "name: bobyqa"), "budget: 3", "budget: 4"),
       f + ":18: budget: bobyqa needs at least 2n+1 = 5 evaluations"},
      {replaced(ok, "  timeout: 60", "  timeout: 0"), f + ":11: campaign.timeout: must be >= 1"},
  };
  for (const auto& c : cases) {
    const std::string e = errorOf(d, c.text);
    EXPECT_EQ(e.substr(0, c.expect.size()), c.expect) << e;
  }
  const std::string nofile = errorOf(d, "campaign: nowhere.yaml\nparameters: [{key: a, bounds: [0, 1]}]\nobjective: survival\nheldout: {}\n");
  EXPECT_EQ(nofile.substr(0, f.size() + 3 + 9), f + ":1: campaign") << nofile;
  EXPECT_NE(nofile.find("cannot read"), std::string::npos) << nofile;
}

TEST(TuneFile, TheCommandExitsTwoWithTheMessage) {
  const fs::path d = scratch("tune_cli_error");
  const fs::path f = write(d, "t.yaml", replaced(tuneText(d / "out"), "scale: log", "scale: cubic"));
  std::string out;
  EXPECT_EQ(run({"tune", f.string()}, &out), 2);
  EXPECT_EQ(out, f.string() + ":14: parameters.0.scale: must be linear or log, got 'cubic'\n");
  EXPECT_FALSE(fs::exists(d / "out"));
}

// A tuned key the controller refuses fails the tune at its first evaluation, with the controller's message.
TEST(TuneFile, AKeyTheControllerRefusesEndsTheTuneWithExitTwo) {
  const fs::path d = scratch("tune_refused");
  const fs::path f = write(d, "t.yaml", replaced(tuneText(d / "out"), "controller.kp.lKnee, bounds", "controller.kpp, bounds"));
  std::string out;
  EXPECT_EQ(run({"tune", f.string()}, &out), 2);
  EXPECT_NE(out.find(f.string() + ": parameters: a run with controller.kpp=300 was refused: "), std::string::npos) << out;
  EXPECT_NE(out.find("controller.kpp: unknown key (allowed: kd, kp, target)"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(d / "out" / "tune.csv"));
}

TEST(TuneScaling, LinearAndLogToTheUnitBoxAndBack) {
  TuneParameter lin{"a", -2, 6, false, NAN};
  EXPECT_EQ(toUnit(lin, -2), 0);
  EXPECT_EQ(toUnit(lin, 6), 1);
  EXPECT_DOUBLE_EQ(toUnit(lin, 2), 0.5);
  EXPECT_DOUBLE_EQ(fromUnit(lin, 0.25), 0);
  TuneParameter lg{"b", 10, 1000, true, NAN};
  EXPECT_DOUBLE_EQ(fromUnit(lg, 0.5), 100);  // the geometric middle
  EXPECT_DOUBLE_EQ(toUnit(lg, 100), 0.5);
  EXPECT_DOUBLE_EQ(toUnit(lg, 10 * std::sqrt(10.0)), 0.25);
  // The ends exactly, and outside the box clamped onto it.
  EXPECT_EQ(fromUnit(lg, 0), 10);
  EXPECT_EQ(fromUnit(lg, 1), 1000);
  EXPECT_EQ(fromUnit(lg, 1.5), 1000);
  EXPECT_EQ(toUnit(lg, 1), 0);
  for (double u : {0.0, 0.1, 0.37, 0.5, 0.9, 1.0}) {
    EXPECT_NEAR(toUnit(lg, fromUnit(lg, u)), u, 1e-12);
    EXPECT_NEAR(toUnit(lin, fromUnit(lin, u)), u, 1e-12);
  }
  EXPECT_EQ(parameterText(1.0 / 3.0), "0.33333333");
  EXPECT_EQ(parameterText(1234567.891), "1234567.9");
  TuneParameter element{"c", 1, 10, false, NAN, "[-100, {}]"};
  EXPECT_EQ(parameterValue(element, 2.5), "[-100, 2.5]");
  EXPECT_EQ(parameterValue(lin, 2.5), "2.5");
}

TEST(TuneCost, WeightsTheTermsAndChargesNoSurvivor) {
  TuneObjective o;
  o.survival = 2;
  o.mean_iae = 10;
  o.worst_iae = 1;
  o.iae_if_none = 5;
  TuneStats s;
  s.runs = 4;
  s.survived = 3;
  s.mean_iae = 0.1;
  s.worst_iae = 0.3;
  EXPECT_DOUBLE_EQ(tuneCost(o, s), 2 * 0.25 + 10 * 0.1 + 0.3);
  s.survived = 0;
  s.mean_iae = s.worst_iae = NAN;
  EXPECT_DOUBLE_EQ(tuneCost(o, s), 2 * 1.0 + 10 * 5 + 5);
  s.survived = 2;  // survivors without an IAE (their metrics window not reached): charged, not NaN
  EXPECT_DOUBLE_EQ(tuneCost(o, s), 2 * 0.5 + 10 * 5 + 5);
  TuneObjective survival_only;
  survival_only.survival = 1;
  EXPECT_DOUBLE_EQ(tuneCost(survival_only, s), 0.5);  // a zero weight drops its term: no NaN
  // The largest survived push as the fraction of max it misses; a set without the search (the
  // comparisons after a tune) is charged the batch terms alone.
  TuneObjective push = survival_only;
  push.threshold = 3;
  push.search.max = 50;
  s.threshold = 20;
  EXPECT_DOUBLE_EQ(tuneCost(push, s), 0.5 + 3 * (1 - 20.0 / 50));
  s.threshold = 50;
  EXPECT_DOUBLE_EQ(tuneCost(push, s), 0.5);
  s.threshold = NAN;
  EXPECT_DOUBLE_EQ(tuneCost(push, s), 0.5);
}

namespace {

// An analytic objective as an evaluator: the "mean IAE" of a parameter vector
// is 0.5 + (x - 1.3)² + (log10 y - log10 0.7)², minimum 0.5 at (1.3, 0.7).
// Counts its evaluations; throws (like an interrupt) at call `stop_at`.
class Bowl : public TuneEvaluator {
 public:
  explicit Bowl(std::string salt = "", long stop_at = -1) : salt_(std::move(salt)), stop_at_(stop_at) {}
  std::string identity(const std::vector<std::string>& sets, const std::string&) override {
    std::string s = salt_;
    for (const auto& x : sets) s += x + ";";
    return stableHash(s);
  }
  TuneStats evaluate(const std::vector<std::string>& sets, const std::string&) override {
    if (calls == stop_at_) throw std::runtime_error("interrupted");
    ++calls;
    std::map<std::string, double> v;
    for (const auto& s : sets) v[s.substr(0, s.find('='))] = std::stod(s.substr(s.find('=') + 1));
    TuneStats st;
    st.runs = st.survived = 1;
    const double dy = std::log10(v["y"]) - std::log10(0.7);
    st.mean_iae = st.worst_iae = 0.5 + (v["x"] - 1.3) * (v["x"] - 1.3) + dy * dy;
    return st;
  }
  long calls = 0;

 private:
  std::string salt_;
  long stop_at_;
};

TuneSpec bowlSpec(const fs::path& out, const std::string& algorithm, int budget) {
  TuneSpec t;
  t.file = "bowl.yaml";
  t.parameters = {{"x", 0, 3, false, 0.4}, {"y", 0.01, 10, true, 3.0}};
  t.objective.mean_iae = 1;
  t.algorithm = algorithm;
  t.budget = budget;
  t.seed = 7;
  t.out_dir = out.string();
  return t;
}

}  // namespace

TEST(TuneDriver, FindsTheMinimumOfAnAnalyticObjective) {
  const fs::path d = scratch("tune_bowl");
  struct Case {
    const char* algorithm;
    int budget;
    double tol;
  } cases[] = {{"bobyqa", 60, 1e-3}, {"subplex", 200, 1e-3}, {"crs2", 400, 2e-2}, {"direct-l", 400, 2e-2}};
  for (const auto& c : cases) {
    Bowl bowl;
    const TuneSpec spec = bowlSpec(d / c.algorithm, c.algorithm, c.budget);
    const TuneResult r = runTune(spec, bowl);
    ASSERT_FALSE(r.evaluations.empty()) << c.algorithm;
    EXPECT_LE(r.evaluations.size(), static_cast<std::size_t>(c.budget)) << c.algorithm;
    // A point the optimiser asks for again is read back from its record, not evaluated again.
    long repeated = 0;
    for (const auto& e : r.evaluations) repeated += e.cached;
    EXPECT_EQ(bowl.calls + repeated, static_cast<long>(r.evaluations.size())) << c.algorithm;
    const TuneEvaluation& best = r.evaluations[r.best];
    EXPECT_NEAR(best.values[0], 1.3, c.tol * 10) << c.algorithm;
    EXPECT_NEAR(std::log10(best.values[1]), std::log10(0.7), c.tol * 10) << c.algorithm;
    EXPECT_NEAR(best.cost, 0.5, c.tol) << c.algorithm;
    // Subplex starts at the initial point (BOBYQA moves one nearer a bound than its first step).
    if (std::string(c.algorithm) == "subplex") {
      EXPECT_EQ(r.evaluations[0].values[0], 0.4);
      EXPECT_EQ(r.evaluations[0].values[1], 3.0);
    }
    for (const auto& e : r.evaluations) {
      EXPECT_GE(e.values[0], 0);
      EXPECT_LE(e.values[0], 3);
      EXPECT_GE(e.values[1], 0.01);
      EXPECT_LE(e.values[1], 10);
      if (e.cached) {
        bool seen = false;
        for (std::size_t i = 0; i < e.index; ++i) seen = seen || r.evaluations[i].values == e.values;
        EXPECT_TRUE(seen) << c.algorithm << " " << e.index;
      }
    }
  }
}

// Interrupted after k evaluations, the tune run again evaluates nothing it has:
// the optimiser's sequence is replayed from the records and continues, giving the
// evaluations an uninterrupted tune gives.
TEST(TuneDriver, AnInterruptedTuneResumesWithIdenticalEvaluations) {
  const fs::path d = scratch("tune_resume");
  const int budget = 25;
  Bowl clean;
  const TuneResult whole = runTune(bowlSpec(d / "clean", "bobyqa", budget), clean);
  ASSERT_GE(whole.evaluations.size(), 15u);

  const TuneSpec spec = bowlSpec(d / "cut", "bobyqa", budget);
  const long k = 9;
  Bowl first("", k);
  EXPECT_THROW(runTune(spec, first), std::runtime_error);
  EXPECT_EQ(first.calls, k);
  Bowl second;
  const TuneResult resumed = runTune(spec, second);
  EXPECT_EQ(second.calls, clean.calls - k);  // the k finished ones were read back
  ASSERT_EQ(resumed.evaluations.size(), whole.evaluations.size());
  for (std::size_t i = 0; i < resumed.evaluations.size(); ++i) {
    const auto &a = resumed.evaluations[i], &b = whole.evaluations[i];
    EXPECT_EQ(a.values, b.values) << i;
    EXPECT_EQ(a.cost, b.cost) << i;  // bit for bit: the records round-trip
    EXPECT_EQ(a.id, b.id) << i;
    EXPECT_EQ(a.cached, static_cast<long>(i) < k || b.cached) << i;
  }
  EXPECT_EQ(resumed.best, whole.best);

  // A record of other inputs (the base campaign changed: another identity) is no result: evaluated again.
  Bowl changed("other");
  runTune(spec, changed);
  EXPECT_EQ(changed.calls, clean.calls);
  // A record cut short is evaluated again.
  const fs::path rec = d / "cut" / "evals" / resumed.evaluations[0].id / "evaluation.json";
  ASSERT_TRUE(fs::exists(rec));
  std::ofstream(rec, std::ios::trunc) << "{\"identity\": ";
  Bowl after("other");
  runTune(spec, after);
  EXPECT_EQ(after.calls, 1);
}

// The whole command on the hanging Draco2: 3 evaluations of 2 runs of 0.2 s, the
// comparisons on both sets, the best configuration as a file, and a rerun that
// runs nothing and writes the same bytes.
TEST(TuneRun, ASmallTuneOfShortRunsResumesWithoutRunning) {
  const fs::path d = scratch("tune_real");
  const fs::path f = write(d, "t.yaml", tuneText(d / "out"));
  std::string log;
  ASSERT_EQ(run({"tune", f.string(), "-j", "2"}, &log), 0) << log;
  EXPECT_NE(log.find("[tune 1/3] cost "), std::string::npos) << log;
  EXPECT_NE(log.find("[tune 3/3] cost "), std::string::npos) << log;
  EXPECT_NE(log.find("ETA"), std::string::npos) << log;
  EXPECT_EQ(log.find("cached"), std::string::npos) << log;
  const std::string csv = slurp(d / "out" / "tune.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4) << csv;
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "evaluation,id,controller.kp.lKnee,runs,survived,fell,failed,mean_iae,worst_iae,cost,best_cost");
  EXPECT_NE(csv.find("\n0,"), std::string::npos);
  EXPECT_NE(csv.find(",300,2,2,0,0,"), std::string::npos) << csv;  // the initial value first, both runs survived
  const std::string md = slurp(d / "out" / "tune.md");
  EXPECT_NE(md.find("## Training set: untuned against tuned"), std::string::npos) << md;
  EXPECT_NE(md.find("## Held-out set: untuned against tuned"), std::string::npos) << md;
  EXPECT_NE(md.find("(random seed 12)"), std::string::npos) << md;
  EXPECT_TRUE(fs::exists(d / "out" / "heldout" / "campaign.csv"));
  EXPECT_TRUE(fs::exists(d / "out" / "convergence.svg"));
  // The held-out campaign ran the untuned and the tuned controller on 2 samples.
  const std::string held = slurp(d / "out" / "heldout" / "campaign.csv");
  EXPECT_EQ(std::count(held.begin(), held.end(), '\n'), 5) << held;
  EXPECT_NE(held.find(",pd-tuned,"), std::string::npos);

  // best.yaml: the original joint_pd configuration as base, and the tuned key; a run with it reads it.
  const std::string best = slurp(d / "out" / "best.yaml");
  EXPECT_NE(best.find("base: "), std::string::npos) << best;
  EXPECT_NE(best.find("joint_pd.yaml"), std::string::npos) << best;
  EXPECT_NE(best.find("kp:\n  lKnee: "), std::string::npos) << best;
  ASSERT_EQ(run({"run", kSrc + "/scenarios/draco2_hang.yaml", "--controller", "joint_pd", "--set", "duration=0.05", "--set",
                 "controller_config=" + (d / "out" / "best.yaml").string(), "--out", (d / "withbest").string(), "--quiet"},
                &log),
            0)
      << log;

  // Run again: every evaluation is read back, nothing runs, the same bytes.
  std::string again;
  ASSERT_EQ(run({"tune", f.string()}, &again), 0) << again;
  EXPECT_NE(again.find("[tune 1/3] cost "), std::string::npos) << again;
  EXPECT_NE(again.find("[tune 3/3]"), std::string::npos);
  std::size_t cached = 0;
  for (std::size_t at = again.find(" cached;"); at != std::string::npos; at = again.find(" cached;", at + 1)) ++cached;
  EXPECT_EQ(cached, 3u) << again;
  EXPECT_EQ(slurp(d / "out" / "tune.csv"), csv);
  EXPECT_EQ(slurp(d / "out" / "tune.md"), md);
}

// A real tune stopped after 2 of its 3 evaluations (a smaller budget) and run
// again: the 2 are read back, the third runs, and the table is the one the
// uninterrupted tune writes.
TEST(TuneRun, AStoppedTuneContinuesWithTheSameEvaluations) {
  const fs::path d = scratch("tune_real_resume");
  const fs::path whole = write(d, "whole.yaml", tuneText(d / "whole"));
  const fs::path cut = write(d, "cut.yaml", tuneText(d / "cut"));
  std::string log;
  ASSERT_EQ(run({"tune", whole.string(), "--no-final"}, &log), 0) << log;
  ASSERT_EQ(run({"tune", cut.string(), "--budget", "2", "--no-final"}, &log), 0) << log;
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 5) << log;  // the header, 2 evaluations, the result, the files
  ASSERT_EQ(run({"tune", cut.string(), "--no-final"}, &log), 0) << log;
  EXPECT_NE(log.find("[tune 1/3] cost "), std::string::npos) << log;
  EXPECT_NE(log.find(") cached; best"), std::string::npos) << log;
  std::size_t cached = 0;
  for (std::size_t at = log.find(" cached;"); at != std::string::npos; at = log.find(" cached;", at + 1)) ++cached;
  EXPECT_EQ(cached, 2u) << log;
  EXPECT_EQ(slurp(d / "cut" / "tune.csv"), slurp(d / "whole" / "tune.csv"));
  EXPECT_FALSE(fs::exists(d / "cut" / "heldout"));
}

// The shipped tune files read, and their first evaluation plans (every effective
// scenario parsed, the plugins loaded; nothing runs).
TEST(TuneFile, TheShippedTunesReadAndPlan) {
  const fs::path d = scratch("tune_shipped");
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(kSrc + "/scenarios/tunes")) {
    if (e.path().extension() != ".yaml") continue;
    ++n;
    const TuneSpec t = loadTune(e.path().string());
    EXPECT_GE(t.budget, 2 * static_cast<int>(t.parameters.size()) + 1) << e.path();
    EXPECT_NE(t.training.seed, t.heldout.seed) << e.path();
    CampaignSpec c = t.training;
    for (const auto& p : t.parameters) c.controllers[0].sets.push_back(p.key + "=" + parameterValue(p, p.initial));
    c.out_dir = (d / e.path().stem()).string();
    const Campaign plan = planCampaign(c);
    EXPECT_EQ(plan.runs.size(), static_cast<std::size_t>(t.training.samples)) << e.path();
  }
  EXPECT_EQ(n, 4u);
}

// Ctrl-C while a run of the second evaluation is in progress: the tune ends by
// the signal through the optimiser, records nothing of that evaluation, and
// the tune run again reads the first back and writes the uninterrupted table.
TEST(TuneRun, AnInterruptDuringAnEvaluationResumes) {
  const fs::path d = scratch("tune_sigint");
  const fs::path whole = write(d, "whole.yaml", tuneText(d / "whole"));
  const fs::path cut = write(d, "cut.yaml", tuneText(d / "cut"));
  std::string log;
  ASSERT_EQ(run({"tune", whole.string(), "--no-final"}, &log), 0) << log;
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    dup2(null, STDERR_FILENO);
    dup2(null, STDOUT_FILENO);
    execl(kExe.c_str(), "pushbench", "tune", cut.c_str(), "-j", "1", "--no-final", static_cast<char*>(nullptr));
    _exit(127);
  }
  auto records = [&] {
    std::size_t n = 0;
    if (fs::exists(d / "cut" / "evals"))
      for (const auto& e : fs::recursive_directory_iterator(d / "cut" / "evals")) n += e.path().filename() == "evaluation.json";
    return n;
  };
  const pid_t child = interruptDuringAChildRun(pid, [&] { return records() >= 1; });
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_NE(child, -1);
  ASSERT_TRUE(WIFSIGNALED(status)) << status;
  EXPECT_EQ(WTERMSIG(status), SIGINT);
  EXPECT_EQ(records(), 1u);
  EXPECT_FALSE(fs::exists(d / "cut" / "tune.csv"));
  ASSERT_EQ(run({"tune", cut.string(), "--no-final"}, &log), 0) << log;
  std::size_t cached = 0;
  for (std::size_t at = log.find(" cached;"); at != std::string::npos; at = log.find(" cached;", at + 1)) ++cached;
  EXPECT_EQ(cached, 1u) << log;
  EXPECT_EQ(slurp(d / "cut" / "tune.csv"), slurp(d / "whole" / "tune.csv"));
}

// best.yaml: `base:` the tuned controller's file (relative to OUT), the tuned
// controller.* keys nested (a form's list whole), scenario keys left to tune.md.
TEST(TuneReport, BestYamlHoldsTheTunedKeysOverTheOriginal) {
  const fs::path d = scratch("tune_best");
  TuneSpec t = loadTune(write(d, "t.yaml", tuneText(d / "out")).string());
  t.parameters = {{"controller.kp.lKnee", 50, 2000, true, NAN},
                  {"controller.deep.bounds", 1, 10, false, NAN, "[-1, {}]"},
                  {"physics.friction", 0.1, 1, false, NAN}};
  TuneResult r;
  TuneEvaluation e;
  e.values = {123.5, 2.5, 0.7};
  e.sets = {"controller.kp.lKnee=123.5", "controller.deep.bounds=[-1, 2.5]", "physics.friction=0.7"};
  e.id = "0123456789abcdef";
  e.stats.runs = 2;
  e.stats.survived = 1;
  e.stats.mean_iae = e.stats.worst_iae = 0.25;
  e.cost = 0.25;
  r.evaluations = {e};
  r.stop = "budget reached";
  writeTuneReport(t, r, {});
  const YAML::Node best = YAML::LoadFile((d / "out" / "best.yaml").string());
  EXPECT_EQ(fs::weakly_canonical(d / "out" / best["base"].as<std::string>()),
            fs::weakly_canonical(kSrc + "/robots/draco2/joint_pd.yaml"));
  EXPECT_EQ(best["kp"]["lKnee"].as<double>(), 123.5);
  ASSERT_TRUE(best["deep"]["bounds"].IsSequence());
  EXPECT_EQ(best["deep"]["bounds"][0].as<double>(), -1);
  EXPECT_EQ(best["deep"]["bounds"][1].as<double>(), 2.5);
  EXPECT_FALSE(best["physics"].IsDefined());
  EXPECT_EQ(best.size(), 3u);
  const std::string md = slurp(d / "out" / "tune.md");
  EXPECT_NE(md.find("scenario keys, not part of it: `--set physics.friction=0.7`"), std::string::npos) << md;
  EXPECT_EQ(slurp(d / "out" / "tune.csv"),
            "evaluation,id,controller.kp.lKnee,controller.deep.bounds,physics.friction,runs,survived,fell,failed,mean_iae,"
            "worst_iae,cost,best_cost\n0,0123456789abcdef,123.5,2.5,0.7,2,1,0,0,0.25,0.25,0.25,0.25\n");
}

// The threshold term on a real campaign: every evaluation bisects the searched key through
// campaigns of at_once runs in its folder (the training runs are not run for a threshold-only
// cost), the largest survived value is the one `pushbench threshold` finds with the same
// bracket, tolerance and runs a round, and a rerun reads every evaluation back.
TEST(TuneRun, TheThresholdTermBisectsEachEvaluationAsThresholdDoes) {
  const fs::path d = scratch("tune_threshold");
  // The hanging robot falls (termination) once the base height bound is above its base: the
  // amplitude is termination.min_base_height, a number key (no directions).
  const std::string text = replaced(tuneText(d / "out", "threshold: {along: termination.min_base_height, max: 2, tol: 0.05, at_once: 2}\n"),
                                    "objective: {mean_iae: 1}", "objective: {threshold: 1}");
  const fs::path f = write(d, "t.yaml", replaced(text, "budget: 3", "budget: 2"));
  std::string log;
  ASSERT_EQ(run({"tune", f.string(), "-j", "2", "--no-final"}, &log), 0) << log;
  EXPECT_NE(log.find("largest survived push "), std::string::npos) << log;
  const std::string csv = slurp(d / "out" / "tune.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "evaluation,id,controller.kp.lKnee,runs,survived,fell,failed,mean_iae,worst_iae,threshold,threshold_runs,cost,best_cost");
  // The first evaluation (the initial value): its record and its rounds.
  const TuneSpec spec = loadTune(f.string());
  const std::string id = stableHash("controller.kp.lKnee=300\n");
  const fs::path eval = d / "out" / "evals" / id;
  const std::string rec = slurp(eval / "evaluation.json");
  const double found = nlohmann::json::parse(rec).at("threshold").get<double>();
  EXPECT_TRUE(fs::exists(eval / "threshold-0-0" / "runs")) << rec;
  EXPECT_FALSE(fs::exists(eval / "runs"));  // no training runs for a threshold-only cost
  EXPECT_NE(csv.find("\n0," + id + ",300,0,0,0,0,,,"), std::string::npos) << csv;
  // The same search by `pushbench threshold`: the same largest survived value.
  ASSERT_EQ(run({"threshold", kSrc + "/scenarios/draco2_hang.yaml", "--controller", "joint_pd", "--along",
                 "termination.min_base_height", "--max", "2", "--tol", "0.05", "-j", "2", "--set", "duration=0.2", "--set",
                 "metrics.window=[0.0, 0.2]", "--set", "controller.kp.lKnee=300", "--out", (d / "cli").string()},
                &log),
            0)
      << log;
  const std::string cli = slurp(d / "cli" / "threshold.md");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(cli, m, std::regex("\\| joint_pd \\| ([0-9.e+-]+) \\|"))) << cli;
  EXPECT_NEAR(found, std::stod(m[1].str()), 1e-4 * found) << cli;
  EXPECT_GT(found, 0.4);   // above the scenario's own bound, which it replaces
  EXPECT_LT(found, 1.95);  // and a fall below max: a bracket, not ">= max"
  EXPECT_NEAR(tuneCost(spec.objective, [&] {
                TuneStats s;
                s.threshold = found;
                return s;
              }()),
              1 - found / 2, 1e-12);
  // Again: both evaluations read back, no run, the same table.
  ASSERT_EQ(run({"tune", f.string(), "--no-final"}, &log), 0) << log;
  std::size_t cached = 0;
  for (std::size_t at = log.find(" cached;"); at != std::string::npos; at = log.find(" cached;", at + 1)) ++cached;
  EXPECT_EQ(cached, 2u) << log;
  EXPECT_EQ(slurp(d / "out" / "tune.csv"), csv);
}
