#include "scenario_disturbances.hpp"

#include "scenario_values.hpp"

namespace pb::host {

namespace {

Disturbance parseDisturbance(const Value& d) {
  using namespace pb::config;
  d.allowKeys({"link", "point", "force", "torque", "shape", "start", "duration", "ramp"});
  Disturbance dist;
  dist.link = d.required("link").text();
  dist.point = vec3(d, "point", dist.point);
  dist.force = vec3(d, "force", dist.force);
  dist.torque = vec3(d, "torque", dist.torque);
  const std::string shape = d["shape"].defined() ? d["shape"].oneOf({"constant", "ramp", "impact"}) : "constant";
  dist.shape = shape == "constant" ? DisturbanceShape::Constant
               : shape == "ramp"   ? DisturbanceShape::Ramp
                                   : DisturbanceShape::Impact;
  dist.start = d.number("start", 0.0, atLeast(0.0));
  dist.duration = d.required("duration").number(above(0.0));
  dist.ramp = d.number("ramp", 0.0, atLeast(0.0));
  if (dist.shape == DisturbanceShape::Ramp && 2 * dist.ramp > dist.duration)
    d["ramp"].fail("must be <= duration / 2 (" + formatValue(dist.duration / 2) + "), got " + formatValue(dist.ramp));
  if (dist.shape != DisturbanceShape::Ramp && d["ramp"].defined()) d["ramp"].fail("only applies to shape: ramp");
  return dist;
}

}  // namespace

std::vector<Disturbance> parseDisturbances(const Value& ds) {
  std::vector<Disturbance> out;
  if (!ds.defined() || ds.isNull()) return out;
  if (!ds.isList()) ds.fail("must be a list, got " + pb::config::describe(ds.node()));
  for (std::size_t i = 0; i < ds.size(); ++i) out.push_back(parseDisturbance(ds[i]));
  return out;
}

}  // namespace pb::host
