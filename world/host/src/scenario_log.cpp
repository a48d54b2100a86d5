#include "pushbench/host/scenario_log.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>

#include "pushbench/host/errors.hpp"

namespace pb::host {

const std::vector<std::string>& logGroupNames() {
  static const std::vector<std::string> names = {"base",     "joints",  "com",       "contacts",
                                                 "disturbances", "harness", "telemetry", "timing"};
  return names;
}

const char* logFormatName(LogFormat f) {
  switch (f) {
    case LogFormat::Hdf5: return "hdf5";
    case LogFormat::Csv: return "csv";
    case LogFormat::None: return "none";
  }
  return "?";
}

namespace {

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

long integerIn(const YAML::Node& n, const std::string& path, long lo, long hi, const ScenarioPlace& place) {
  long v = 0;
  try {
    if (!n.IsScalar()) throw YAML::Exception(YAML::Mark(), "");
    v = n.as<long>();
  } catch (const YAML::Exception&) {
    throw ScenarioError(place(n, path) + ": must be an integer");
  }
  if (v < lo || v > hi)
    throw ScenarioError(place(n, path) + ": must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                        std::to_string(v));
  return v;
}

}  // namespace

LogSettings parseLog(const YAML::Node& node, const ScenarioPlace& place) {
  LogSettings s;
  if (!node.IsDefined() || node.IsNull()) return s;
  if (!node.IsMap()) throw ScenarioError(place(node, "log") + ": must be a map");
  const std::vector<std::string> keys = {"format", "groups", "chunk_rows", "compression"};
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    if (std::find(keys.begin(), keys.end(), key) == keys.end())
      throw ScenarioError(place(kv.first, "log." + key) + ": unknown key (allowed: " + joined(keys) + ")");
  }
  if (const YAML::Node f = node["format"]; f.IsDefined()) {
    const std::string v = f.IsScalar() ? f.Scalar() : "";
    if (v == "hdf5") s.format = LogFormat::Hdf5;
    else if (v == "csv") s.format = LogFormat::Csv;
    else if (v == "none") s.format = LogFormat::None;
    else throw ScenarioError(place(f, "log.format") + ": must be one of hdf5, csv, none");
  }
  if (const YAML::Node g = node["groups"]; g.IsDefined()) {
    if (!g.IsSequence() || g.size() == 0)
      throw ScenarioError(place(g, "log.groups") + ": must be a non-empty list of (" + joined(logGroupNames()) + ")");
    for (std::size_t i = 0; i < g.size(); ++i) {
      const std::string path = "log.groups." + std::to_string(i);
      const std::string v = g[i].IsScalar() ? g[i].Scalar() : "";
      const auto& all = logGroupNames();
      if (std::find(all.begin(), all.end(), v) == all.end())
        throw ScenarioError(place(g[i], path) + ": unknown channel group '" + v + "' (groups: " + joined(all) + ")");
      if (std::find(s.groups.begin(), s.groups.end(), v) != s.groups.end())
        throw ScenarioError(place(g[i], path) + ": group '" + v + "' listed twice");
      s.groups.push_back(v);
    }
  }
  if (const YAML::Node n = node["chunk_rows"]; n.IsDefined()) s.chunk_rows = integerIn(n, "log.chunk_rows", 1, 1000000, place);
  if (const YAML::Node n = node["compression"]; n.IsDefined()) s.compression = integerIn(n, "log.compression", 0, 9, place);
  return s;
}

}  // namespace pb::host
