#include "scenario_model_mismatch.hpp"

namespace pb::host {

namespace {

Eigen::Vector3d vec3(const pb::config::Value& v) {
  const std::vector<double> x = v.numbers(3);
  return {x[0], x[1], x[2]};
}

}  // namespace

ModelMismatchSettings parseModelMismatch(const pb::config::Value& n) {
  using namespace pb::config;
  ModelMismatchSettings m;
  if (!n.defined() || n.isNull()) return m;
  n.allowKeys({"links", "payloads"});
  if (const Value links = n["links"]; links.defined()) {
    links.requireMap();
    for (const auto& [name, l] : links.entries()) {
      l.allowKeys({"mass_scale", "com_offset", "inertia_scale"});
      LinkMismatch lm;
      lm.link = name;
      lm.mass_scale = l.number("mass_scale", 1.0, between(1e-3, 1e3));
      lm.inertia_scale = l.number("inertia_scale", 1.0, between(1e-3, 1e3));
      if (l.has("com_offset")) lm.com_offset = vec3(l["com_offset"]);
      m.links.push_back(lm);
    }
  }
  if (const Value ps = n["payloads"]; ps.defined()) {
    ps.requireList();
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const Value p = ps[i];
      p.allowKeys({"link", "mass", "offset"});
      Payload pl;
      pl.link = p.required("link").name();
      pl.mass = p.required("mass").number(aboveUpTo(0.0, 1e4));
      if (p.has("offset")) pl.offset = vec3(p["offset"]);
      m.payloads.push_back(pl);
    }
  }
  return m;
}

}  // namespace pb::host
