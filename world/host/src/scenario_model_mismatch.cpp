// `model_mismatch:` (docs/scenarios.md "Model mismatch").
#include "scenario_sections.hpp"

namespace pb::host {

ModelMismatchSettings parseModelMismatch(const YAML::Node& n, const YamlFields& f) {
  ModelMismatchSettings m;
  if (!n.IsDefined() || n.IsNull()) return m;
  f.keys(n, "model_mismatch", {"links", "payloads"});
  if (const YAML::Node links = n["links"]; links.IsDefined()) {
    if (!links.IsMap()) f.fail(links, "model_mismatch.links", "must be a map LINK: {mass_scale, com_offset, inertia_scale}");
    for (const auto& kv : links) {
      const std::string p = "model_mismatch.links." + kv.first.Scalar();
      f.keys(kv.second, p, {"mass_scale", "com_offset", "inertia_scale"});
      LinkMismatch l;
      l.link = kv.first.Scalar();
      l.mass_scale = f.number(kv.second, "mass_scale", p, 1.0, 1e-3, 1e3);
      l.inertia_scale = f.number(kv.second, "inertia_scale", p, 1.0, 1e-3, 1e3);
      if (kv.second["com_offset"].IsDefined()) l.com_offset = f.vec3(kv.second["com_offset"], p + ".com_offset");
      m.links.push_back(l);
    }
  }
  if (const YAML::Node ps = n["payloads"]; ps.IsDefined()) {
    if (!ps.IsSequence()) f.fail(ps, "model_mismatch.payloads", "must be a list of {link, mass, offset}");
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const std::string p = "model_mismatch.payloads." + std::to_string(i);
      f.keys(ps[i], p, {"link", "mass", "offset"});
      Payload pl;
      pl.link = f.text(ps[i]["link"], p + ".link");
      if (!ps[i]["mass"].IsDefined()) f.fail(ps[i], p + ".mass", "missing (required)");
      pl.mass = f.number(ps[i], "mass", p, 0.0, 1e-6, 1e4);
      if (ps[i]["offset"].IsDefined()) pl.offset = f.vec3(ps[i]["offset"], p + ".offset");
      m.payloads.push_back(pl);
    }
  }
  return m;
}

}  // namespace pb::host
