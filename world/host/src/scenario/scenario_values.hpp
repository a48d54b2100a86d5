// Value shapes shared by several scenario sections (vectors, quaternions,
// time windows), on top of the strict reader of pushbench/sdk/config.hpp.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <pushbench/sdk/config.hpp>

namespace pb::host {

using pb::config::Value;

// A list of 3 finite numbers; `def` when the key is missing.
inline Eigen::Vector3d vec3(const Value& map, const std::string& key, const Eigen::Vector3d& def) {
  const Value v = map[key];
  if (!v.defined()) return def;
  const std::vector<double> x = v.numbers(3);
  return Eigen::Vector3d(x[0], x[1], x[2]);
}

// A unit quaternion (w, x, y, z); identity when the key is missing. Rounded
// decimals (0.7071...) are tolerated and normalised, a wrong quaternion is not.
inline Eigen::Quaterniond quat(const Value& map, const std::string& key) {
  const Value v = map[key];
  if (!v.defined()) return Eigen::Quaterniond::Identity();
  const std::vector<double> x = v.numbers(4);
  const double norm = Eigen::Vector4d(x[0], x[1], x[2], x[3]).norm();
  if (std::abs(norm - 1.0) > 1e-3) v.fail("must be a unit quaternion (w, x, y, z), norm is " + pb::config::formatValue(norm));
  Eigen::Quaterniond q(x[0], x[1], x[2], x[3]);
  q.normalize();
  return q;
}

// A [t0, t1] window with 0 <= t0 < t1 (t1 may be .inf: until the end); t0, t1
// untouched when the key is missing.
inline void window(const Value& map, const std::string& key, double& t0, double& t1) {
  const Value v = map[key];
  if (!v.defined()) return;
  if (!v.isList() || v.size() != 2) v.fail("must be a list [t0, t1], got " + pb::config::describe(v.node()));
  t0 = v[0].number();
  t1 = v[1].number(pb::config::any().orInfinite());
  if (t0 < 0) v.fail("t0 must be >= 0, got " + pb::config::formatValue(t0));
  if (!(t1 > t0)) v.fail("must have t1 > t0, got [" + pb::config::formatValue(t0) + ", " + pb::config::formatValue(t1) + "]");
}

}  // namespace pb::host
