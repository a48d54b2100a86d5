// Reading typed fields of a YAML map with one-line messages
// "FILE:LINE: key.path: problem" (the campaign file and the scenario sections
// parsed in their own scenario_<section>.cpp).
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cmath>
#include <set>
#include <string>
#include <utility>

#include "pushbench/host/errors.hpp"

namespace pb::host {

struct YamlFields {
  std::string file;

  [[noreturn]] void fail(const YAML::Node& n, const std::string& key, const std::string& problem) const {
    const std::string line = n.IsDefined() && !n.Mark().is_null() ? ":" + std::to_string(n.Mark().line + 1) : "";
    throw ScenarioError(file + line + ": " + key + ": " + problem);
  }
  void keys(const YAML::Node& map, const std::string& key, const std::set<std::string>& allowed) const {
    if (!map.IsMap()) fail(map, key.empty() ? "(top level)" : key, "must be a map");
    for (const auto& kv : map)
      if (!allowed.count(kv.first.Scalar())) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(kv.first, (key.empty() ? "" : key + ".") + kv.first.Scalar(), "unknown key (allowed: " + list + ")");
      }
  }
  double number(const YAML::Node& n, const std::string& key) const {
    try {
      if (n.IsScalar()) {
        const double v = n.as<double>();
        if (std::isfinite(v)) return v;
      }
    } catch (const YAML::Exception&) {
    }
    fail(n, key, "must be a finite number");
  }
  // An optional number in [lo, hi].
  double number(const YAML::Node& map, const std::string& field, const std::string& key, double def, double lo,
                double hi) const {
    const YAML::Node n = map[field];
    if (!n.IsDefined()) return def;
    const double v = number(n, key + "." + field);
    if (v < lo || v > hi) fail(n, key + "." + field, "must be in [" + fmt(lo) + ", " + fmt(hi) + "], got " + fmt(v));
    return v;
  }
  long integer(const YAML::Node& n, const std::string& key, long lo, long hi) const {
    long v = 0;
    try {
      if (!n.IsScalar()) throw YAML::Exception(YAML::Mark(), "");
      v = n.as<long>();
    } catch (const YAML::Exception&) {
      fail(n, key, "must be an integer");
    }
    if (v < lo || v > hi) fail(n, key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(v));
    return v;
  }
  std::string text(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar() || n.Scalar().empty()) fail(n, key, "must be a non-empty string");
    return n.Scalar();
  }
  // [low, high] with low <= high.
  std::pair<double, double> range(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence() || n.size() != 2) fail(n, key, "must be a list [low, high]");
    const double lo = number(n[0], key + ".0"), hi = number(n[1], key + ".1");
    if (hi < lo) fail(n, key, "must have low <= high");
    return {lo, hi};
  }
  Eigen::Vector3d vec3(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence() || n.size() != 3) fail(n, key, "must be a list of 3 numbers");
    return {number(n[0], key + ".0"), number(n[1], key + ".1"), number(n[2], key + ".2")};
  }

 private:
  static std::string fmt(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", v);
    return b;
  }
};

}  // namespace pb::host
