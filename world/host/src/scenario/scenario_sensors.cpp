#include "scenario_sensors.hpp"

namespace pb::host {

SensorSettings parseSensors(const pb::config::Value& n) {
  using namespace pb::config;
  SensorSettings s;
  if (!n.defined() || n.isNull()) return s;
  n.allowKeys({"seed", "q_std", "qd_std", "base_position_std", "base_orientation_std", "base_linear_velocity_std",
               "base_angular_velocity_std", "force_std", "torque_std", "encoder_resolution", "delay_ticks"});
  s.seed = static_cast<uint64_t>(n.integer("seed", 0, 0, 4294967295L));
  s.q_std = n.number("q_std", 0, between(0, 1));
  s.qd_std = n.number("qd_std", 0, between(0, 100));
  s.base_position_std = n.number("base_position_std", 0, between(0, 1));
  s.base_orientation_std = n.number("base_orientation_std", 0, between(0, 1));
  s.base_linear_velocity_std = n.number("base_linear_velocity_std", 0, between(0, 10));
  s.base_angular_velocity_std = n.number("base_angular_velocity_std", 0, between(0, 10));
  s.force_std = n.number("force_std", 0, between(0, 1000));
  s.torque_std = n.number("torque_std", 0, between(0, 100));
  s.encoder_resolution = n.number("encoder_resolution", 0, between(0, 1));
  s.delay_ticks = static_cast<int>(n.integer("delay_ticks", 0, 0, 1000));
  return s;
}

}  // namespace pb::host
