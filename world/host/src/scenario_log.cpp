#include "scenario_log.hpp"

#include <algorithm>

namespace pb::host {

const std::vector<std::string>& logGroupNames() {
  static const std::vector<std::string> names = {"base",         "joints",  "com",       "contacts",
                                                 "disturbances", "harness", "telemetry", "timing"};
  return names;
}

LogSettings parseLog(const pb::config::Value& v) {
  LogSettings s;
  if (!v.defined()) return s;
  v.allowKeys({"format", "groups", "chunk_rows", "compression"});
  if (const auto f = v["format"]; f.defined()) {
    const std::string name = f.oneOf({"hdf5", "csv", "none"});
    s.format = name == "hdf5" ? LogFormat::Hdf5 : name == "csv" ? LogFormat::Csv : LogFormat::None;
  }
  if (const auto g = v["groups"]; g.defined()) {
    const std::vector<std::string> names = g.names();
    if (names.empty()) g.fail("must list at least one channel group");
    const auto& all = logGroupNames();
    for (std::size_t i = 0; i < names.size(); ++i) {
      std::string known;
      for (const auto& a : all) known += (known.empty() ? "" : ", ") + a;
      if (std::find(all.begin(), all.end(), names[i]) == all.end())
        g[i].fail("unknown channel group '" + names[i] + "' (groups: " + known + ")");
      if (std::find(names.begin(), names.begin() + static_cast<long>(i), names[i]) != names.begin() + static_cast<long>(i))
        g[i].fail("group '" + names[i] + "' listed twice");
    }
    s.groups = names;
  }
  s.chunk_rows = v.integer("chunk_rows", s.chunk_rows, 1, 1000000);
  s.compression = v.integer("compression", s.compression, 0, 9);
  return s;
}

}  // namespace pb::host
