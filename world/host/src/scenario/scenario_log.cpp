#include "scenario_log.hpp"

#include <algorithm>

namespace pb::host {

const std::vector<std::string>& logGroupNames() {
  static const std::vector<std::string> names = {"base",         "joints",  "com",       "contacts",
                                                 "disturbances", "harness", "telemetry", "sensors", "timing"};
  return names;
}

namespace {

std::string unknownGroup(const std::string& name) {
  std::string known;
  for (const auto& a : logGroupNames()) known += (known.empty() ? "" : ", ") + a;
  return "unknown channel group '" + name + "' (groups: " + known + ")";
}

// `precision: float64 | float32` for every group, or a map group -> precision
// (groups not named stay float64). Returns the float32 groups.
std::vector<std::string> parsePrecision(const pb::config::Value& p) {
  std::vector<std::string> single;
  if (!p.defined()) return single;
  const auto& all = logGroupNames();
  if (!p.isMap()) {
    if (p.oneOf({"float64", "float32"}) == "float32") single = all;
    return single;
  }
  for (const auto& [group, value] : p.entries()) {
    if (std::find(all.begin(), all.end(), group) == all.end()) value.fail(unknownGroup(group));
    if (value.oneOf({"float64", "float32"}) == "float32") single.push_back(group);
  }
  return single;
}

}  // namespace

LogSettings parseLog(const pb::config::Value& v) {
  LogSettings s;
  if (!v.defined()) return s;
  v.allowKeys({"format", "groups", "chunk_rows", "compression", "precision"});
  if (const auto f = v["format"]; f.defined()) {
    const std::string name = f.oneOf({"hdf5", "csv", "none"});
    s.format = name == "hdf5" ? LogFormat::Hdf5 : name == "csv" ? LogFormat::Csv : LogFormat::None;
  }
  if (const auto g = v["groups"]; g.defined()) {
    const std::vector<std::string> names = g.names();
    if (names.empty()) g.fail("must list at least one channel group");
    const auto& all = logGroupNames();
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (std::find(all.begin(), all.end(), names[i]) == all.end()) g[i].fail(unknownGroup(names[i]));
      if (std::find(names.begin(), names.begin() + static_cast<long>(i), names[i]) != names.begin() + static_cast<long>(i))
        g[i].fail("group '" + names[i] + "' listed twice");
    }
    s.groups = names;
  }
  s.float32_groups = parsePrecision(v["precision"]);
  if (!s.float32_groups.empty() && s.format == LogFormat::Csv) v["precision"].fail("float32 is stored by format hdf5 only (a CSV log writes every double in full)");
  s.chunk_rows = v.integer("chunk_rows", s.chunk_rows, 1, 1000000);
  s.compression = v.integer("compression", s.compression, 0, 9);
  return s;
}

}  // namespace pb::host
