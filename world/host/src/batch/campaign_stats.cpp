#include "pushbench/host/batch/campaign_stats.hpp"

#include <algorithm>
#include <cmath>

#include "pushbench/host/util/counter_random.hpp"

namespace pb::host {

std::pair<double, double> wilsonInterval(long k, long n, double z) {
  if (n <= 0) return {0.0, 1.0};
  const double nn = static_cast<double>(n), p = static_cast<double>(k) / nn, z2 = z * z;
  const double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
  const double half = z / (1 + z2 / nn) * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

double signTestP(long plus, long minus) {
  const long n = plus + minus;
  if (n == 0) return 1.0;
  const long k = std::min(plus, minus);
  // P(X <= k) for X ~ Binomial(n, 1/2), summed in log space (n may be large).
  double tail = 0;
  for (long i = 0; i <= k; ++i)
    tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) - n * std::log(2.0));
  return std::min(1.0, 2 * tail);
}

RatioInterval bootstrapRatio(const std::vector<double>& a, const std::vector<double>& b, int draws, uint64_t seed,
                             double level) {
  RatioInterval r;
  std::vector<double> logs;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
    if (a[i] > 0 && b[i] > 0 && std::isfinite(a[i]) && std::isfinite(b[i])) logs.push_back(std::log(b[i] / a[i]));
  r.pairs = static_cast<long>(logs.size());
  if (logs.empty()) return {NAN, NAN, NAN, 0};
  double sum = 0;
  for (double l : logs) sum += l;
  r.ratio = std::exp(sum / static_cast<double>(logs.size()));
  // splitmix64 indices: the interval is a function of the inputs and the seed alone.
  uint64_t counter = 0;
  auto next = [&] { return mix64(mix64(seed) ^ counter++); };
  std::vector<double> means(static_cast<std::size_t>(draws));
  for (auto& m : means) {
    double s = 0;
    for (std::size_t i = 0; i < logs.size(); ++i) s += logs[next() % logs.size()];
    m = s / static_cast<double>(logs.size());
  }
  std::sort(means.begin(), means.end());
  const auto at = [&](double q) {
    const std::size_t i = std::min(means.size() - 1, static_cast<std::size_t>(q * static_cast<double>(means.size())));
    return std::exp(means[i]);
  };
  r.lo = at((1 - level) / 2);
  r.hi = at(1 - (1 - level) / 2);
  return r;
}

}  // namespace pb::host
