// `random_pushes:` (docs/scenarios.md "Random pushes"): N constant pushes whose
// link, magnitude, horizontal direction, start and duration are drawn from
// uniform distributions with a seed, appended to `disturbances:`.
#include <algorithm>
#include <cmath>

#include "pushbench/host/util/counter_random.hpp"
#include "scenario_random_pushes.hpp"

namespace pb::host {

namespace {

// Uniform in [0, 1), a function of (seed, push, field) alone.
double u01(uint64_t seed, uint64_t push, uint64_t field) { return uniformAt(seed, push, field); }

}  // namespace

std::vector<Disturbance> parseRandomPushes(const pb::config::Value& n) {
  using namespace pb::config;
  std::vector<Disturbance> out;
  if (!n.defined() || n.isNull()) return out;
  n.allowKeys({"count", "seed", "links", "point", "magnitude", "direction", "start", "duration"});
  const long count = n.required("count").integer(0, 10000);
  const uint64_t seed = static_cast<uint64_t>(n.integer("seed", 0, 0, 4294967295L));
  const std::vector<std::string> links = n.required("links").names();
  if (links.empty()) n["links"].fail("must name at least one link");
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  if (n.has("point")) {
    const auto x = n["point"].numbers(3);
    point = {x[0], x[1], x[2]};
  }
  // [low, high] with low <= high, inside `r`.
  auto range = [&](const char* key, const Range& r, std::pair<double, double> def) {
    if (!n.has(key)) return def;
    const Value v = n[key];
    const std::vector<double> x = v.numbers(2, r);
    if (x[1] < x[0]) v.fail("must be [low, high] with low <= high");
    return std::make_pair(x[0], x[1]);
  };
  n.required("magnitude");
  n.required("start");
  n.required("duration");
  const auto mag = range("magnitude", atLeast(0.0), {0, 0});
  const auto dir = range("direction", any(), {0, 360});
  const auto start = range("start", atLeast(0.0), {0, 0});
  const auto dur = range("duration", above(0.0), {0, 0});
  for (long i = 0; i < count; ++i) {
    const uint64_t k = static_cast<uint64_t>(i);
    Disturbance d;
    d.link = links[std::min(links.size() - 1, static_cast<std::size_t>(u01(seed, k, 0) * static_cast<double>(links.size())))];
    d.point = point;
    const double m = mag.first + u01(seed, k, 1) * (mag.second - mag.first);
    const double a = (dir.first + u01(seed, k, 2) * (dir.second - dir.first)) * M_PI / 180.0;
    d.force = Eigen::Vector3d(m * std::cos(a), m * std::sin(a), 0.0);
    d.start = start.first + u01(seed, k, 3) * (start.second - start.first);
    d.duration = dur.first + u01(seed, k, 4) * (dur.second - dur.first);
    d.shape = DisturbanceShape::Constant;
    out.push_back(d);
  }
  return out;
}

}  // namespace pb::host
