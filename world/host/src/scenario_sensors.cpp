// `sensors:` (docs/scenarios.md "Sensors").
#include "scenario_sections.hpp"

namespace pb::host {

SensorSettings parseSensors(const YAML::Node& n, const YamlFields& f) {
  SensorSettings s;
  if (!n.IsDefined() || n.IsNull()) return s;
  const std::string p = "sensors";
  f.keys(n, p, {"seed", "q_std", "qd_std", "base_position_std", "base_orientation_std", "base_linear_velocity_std",
                "base_angular_velocity_std", "encoder_resolution", "delay_ticks"});
  if (n["seed"].IsDefined()) s.seed = static_cast<uint64_t>(f.integer(n["seed"], p + ".seed", 0, 4294967295L));
  s.q_std = f.number(n, "q_std", p, 0, 0, 1);
  s.qd_std = f.number(n, "qd_std", p, 0, 0, 100);
  s.base_position_std = f.number(n, "base_position_std", p, 0, 0, 1);
  s.base_orientation_std = f.number(n, "base_orientation_std", p, 0, 0, 1);
  s.base_linear_velocity_std = f.number(n, "base_linear_velocity_std", p, 0, 0, 10);
  s.base_angular_velocity_std = f.number(n, "base_angular_velocity_std", p, 0, 0, 10);
  s.encoder_resolution = f.number(n, "encoder_resolution", p, 0, 0, 1);
  if (n["delay_ticks"].IsDefined()) s.delay_ticks = static_cast<int>(f.integer(n["delay_ticks"], p + ".delay_ticks", 0, 1000));
  return s;
}

}  // namespace pb::host
