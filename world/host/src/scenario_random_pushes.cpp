// `random_pushes:` (docs/scenarios.md "Random pushes"): N constant pushes whose
// link, magnitude, horizontal direction, start and duration are drawn from
// uniform distributions with a seed, appended to `disturbances:`.
#include <cmath>

#include "scenario_sections.hpp"

namespace pb::host {

namespace {

uint64_t mix(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Uniform in [0, 1), a function of (seed, push, field) alone.
double u01(uint64_t seed, uint64_t push, uint64_t field) {
  return static_cast<double>(mix(mix(mix(seed) ^ push) ^ field) >> 11) * (1.0 / 9007199254740992.0);
}

}  // namespace

std::vector<Disturbance> parseRandomPushes(const YAML::Node& n, const YamlFields& f) {
  std::vector<Disturbance> out;
  if (!n.IsDefined() || n.IsNull()) return out;
  const std::string p = "random_pushes";
  f.keys(n, p, {"count", "seed", "links", "point", "magnitude", "direction", "start", "duration"});
  if (!n["count"].IsDefined()) f.fail(n, p + ".count", "missing (required)");
  const long count = f.integer(n["count"], p + ".count", 0, 10000);
  const uint64_t seed = n["seed"].IsDefined() ? static_cast<uint64_t>(f.integer(n["seed"], p + ".seed", 0, 4294967295L)) : 0;
  std::vector<std::string> links;
  const YAML::Node ln = n["links"];
  if (!ln.IsSequence() || ln.size() == 0) f.fail(ln, p + ".links", "must be a non-empty list of link names");
  for (std::size_t i = 0; i < ln.size(); ++i) links.push_back(f.text(ln[i], p + ".links." + std::to_string(i)));
  const Eigen::Vector3d point = n["point"].IsDefined() ? f.vec3(n["point"], p + ".point") : Eigen::Vector3d::Zero();
  auto range = [&](const char* key, bool required, std::pair<double, double> def) {
    if (!n[key].IsDefined()) {
      if (required) f.fail(n, p + "." + key, "missing (required)");
      return def;
    }
    return f.range(n[key], p + "." + key);
  };
  const auto mag = range("magnitude", true, {0, 0});
  const auto dir = range("direction", false, {0, 360});
  const auto start = range("start", true, {0, 0});
  const auto dur = range("duration", true, {0, 0});
  if (mag.first < 0) f.fail(n["magnitude"], p + ".magnitude", "must be >= 0");
  if (start.first < 0) f.fail(n["start"], p + ".start", "must be >= 0");
  if (dur.first <= 0) f.fail(n["duration"], p + ".duration", "must be > 0");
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
