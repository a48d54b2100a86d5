// The scenario section `sensors:` as plain data (docs/scenarios.md "Sensors"):
// what SensorModel (run/sensor_model.hpp) makes of the true state.
#pragma once

#include <cstdint>

namespace pb::host {

// Standard deviations of zero-mean Gaussian noise, per component; 0 = none.
struct SensorSettings {
  uint64_t seed = 0;
  double q_std = 0;                      // [rad] joint position
  double qd_std = 0;                     // [rad/s] joint velocity
  double base_position_std = 0;          // [m] per axis, world
  double base_orientation_std = 0;       // [rad] per axis of a small rotation, base frame
  double base_linear_velocity_std = 0;   // [m/s] per axis, world
  double base_angular_velocity_std = 0;  // [rad/s] per axis, world
  double force_std = 0;                  // [N] per axis of a contact frame's measured force
  double torque_std = 0;                 // [N m] per axis of a contact frame's measured torque
  double encoder_resolution = 0;         // [rad] joint positions rounded to multiples (after noise); 0 = off
  int delay_ticks = 0;                   // the controller sees the state of tick k - delay_ticks (tick 0 before)
  bool enabled() const;
};

}  // namespace pb::host
