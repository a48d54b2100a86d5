// Statistics of campaign results (docs/campaigns.md "Statistics"): binomial
// confidence intervals for survival rates and paired comparisons of two
// controllers on the same samples. Pure functions.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

namespace pb::host {

// Wilson score interval of a proportion k/n at normal quantile z (1.96: 95 %).
// n = 0 gives [0, 1]. Unlike the normal approximation it stays inside [0, 1]
// and is not empty at k = 0 or k = n.
std::pair<double, double> wilsonInterval(long k, long n, double z = 1.96);

// Exact two-sided sign test: the probability, with p = 1/2, of a split at
// least as uneven as `plus` against `minus` (ties dropped beforehand).
double signTestP(long plus, long minus);

// Geometric mean of b[i] / a[i] over pairs (every value > 0), and its
// percentile bootstrap interval (level 0.95: [2.5 %, 97.5 %]) from `draws`
// resamples of the pairs, drawn from `seed` (same inputs, same interval).
struct RatioInterval {
  double ratio = 0, lo = 0, hi = 0;
  long pairs = 0;
};
RatioInterval bootstrapRatio(const std::vector<double>& a, const std::vector<double>& b, int draws = 2000,
                             uint64_t seed = 1, double level = 0.95);

}  // namespace pb::host
