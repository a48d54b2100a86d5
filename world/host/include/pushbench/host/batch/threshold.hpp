// Survival threshold of a disturbance amplitude, found by bisection.
//
// A pure search: it proposes amplitudes, the caller runs them (in any order,
// several at once) and records whether the robot survived. No I/O, no
// processes; `pushbench threshold` (world/cli) drives it with child runs.
//
// The search keeps a bracket [survived, fell]: `fell` is the smallest amplitude
// that fell, `survived` the largest amplitude below it that survived (the
// amplitude `min`, normally 0 = no disturbance, is assumed survived and not run).
// It first runs `max`; if that survives the threshold is ">= max". Otherwise
// each round places k points evenly inside the bracket (k = 1: bisection), until
// fell - survived <= tol. Every run is kept.
//
// Monotonicity: the threshold assumes that a larger amplitude never helps. A
// run that survived above the smallest fall contradicts it; the search then
// sets `non_monotonic`, keeps the bracket below the first fall (the
// conservative threshold) and lists the contradicting runs. Bisection samples
// few points, so monotonicity is checked only where it looked.
#pragma once

#include <string>
#include <vector>

namespace pb::host {

struct ThresholdRun {
  double amplitude = 0.0;
  bool survived = false;
  int round = 0;  // proposal round it belonged to (0 = the run at max)
};

struct ThresholdResult {
  double survived = 0.0;         // largest survived amplitude below `fell` (`min` if none ran)
  double fell = 0.0;             // smallest amplitude that fell; +inf if none fell
  bool reached_max = false;      // `max` survived: the threshold is >= max
  bool non_monotonic = false;    // some run survived above `fell`
  std::vector<ThresholdRun> contradictions;  // those runs
};

class ThresholdSearch {
 public:
  // Preconditions: min < max, tol > 0 (throws std::invalid_argument otherwise).
  ThresholdSearch(double min, double max, double tol);

  bool done() const;
  // Up to k amplitudes to run next (fewer, or none, when done). Each call opens
  // a new round; amplitudes already run are not proposed again.
  std::vector<double> propose(int k);
  // Record one outcome (any amplitude, also one never proposed).
  void record(double amplitude, bool survived);

  ThresholdResult result() const;
  const std::vector<ThresholdRun>& runs() const { return runs_; }
  double min() const { return min_; }
  double max() const { return max_; }
  double tol() const { return tol_; }

 private:
  double min_, max_, tol_;
  int round_ = -1;
  bool max_run_ = false;
  std::vector<ThresholdRun> runs_;
};

}  // namespace pb::host
