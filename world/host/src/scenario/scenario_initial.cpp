#include "scenario_initial.hpp"

#include "scenario_values.hpp"

namespace pb::host {

InitialSettings parseInitial(const Value& in) {
  InitialSettings s;
  if (!in.defined()) return s;
  in.allowKeys({"base_position", "base_orientation", "q"});
  s.base_position = vec3(in, "base_position", s.base_position);
  s.base_orientation = quat(in, "base_orientation");
  if (const Value q = in["q"]; q.defined()) {
    if (!q.isMap()) q.fail("must be a map joint: angle, got " + pb::config::describe(q.node()));
    for (const auto& [joint, angle] : q.entries()) {
      s.q[joint] = angle.number();
      s.q_line[joint] = q.keyLine(joint);
    }
  }
  return s;
}

}  // namespace pb::host
