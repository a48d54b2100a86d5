// The bisection of threshold.hpp.
#include "pushbench/host/batch/threshold.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace pb::host {

ThresholdSearch::ThresholdSearch(double min, double max, double tol) : min_(min), max_(max), tol_(tol) {
  if (!std::isfinite(min) || !std::isfinite(max) || !(min < max))
    throw std::invalid_argument("threshold: need finite min < max");
  if (!std::isfinite(tol) || !(tol > 0.0)) throw std::invalid_argument("threshold: tol must be > 0");
}

ThresholdResult ThresholdSearch::result() const {
  ThresholdResult r;
  r.fell = std::numeric_limits<double>::infinity();
  for (const ThresholdRun& x : runs_)
    if (!x.survived) r.fell = std::min(r.fell, x.amplitude);
  r.survived = min_;
  for (const ThresholdRun& x : runs_) {
    if (x.survived && x.amplitude < r.fell) r.survived = std::max(r.survived, x.amplitude);
    if (x.survived && x.amplitude > r.fell) r.contradictions.push_back(x);
  }
  r.non_monotonic = !r.contradictions.empty();
  r.reached_max = std::isinf(r.fell) && max_run_;
  return r;
}

bool ThresholdSearch::done() const {
  if (!max_run_) return false;
  const ThresholdResult r = result();
  return r.reached_max || r.fell - r.survived <= tol_;
}

std::vector<double> ThresholdSearch::propose(int k) {
  std::vector<double> out;
  if (k < 1 || done()) return out;
  ++round_;
  double lo = min_, hi = max_;
  int n = k;  // interior points
  if (!max_run_) {
    // Round 0: max itself, and k - 1 points of [min, max] in case it falls.
    out.push_back(max_);
    n = k - 1;
  } else {
    const ThresholdResult r = result();
    lo = r.survived;
    hi = r.fell;
  }
  for (int i = 1; i <= n; ++i) {
    const double a = lo + (hi - lo) * i / (n + 1);
    const bool seen = std::any_of(runs_.begin(), runs_.end(), [&](const ThresholdRun& x) { return x.amplitude == a; });
    if (!seen) out.push_back(a);
  }
  return out;
}

void ThresholdSearch::record(double amplitude, bool survived) {
  if (!std::isfinite(amplitude)) throw std::invalid_argument("threshold: non-finite amplitude");
  if (amplitude == max_) max_run_ = true;
  runs_.push_back({amplitude, survived, std::max(round_, 0)});
}

}  // namespace pb::host
