// What the controller measures (scenario section `sensors:`, docs/scenarios.md
// "Sensors"): the true state with seeded Gaussian noise on the joint positions
// and velocities, the base pose and twist and the contact wrenches, joint
// encoders quantised, the whole measurement delayed by k control ticks. The
// log keeps the true state and adds the measured one (meas.* columns).
#pragma once

#include <pushbench/controller_abi.h>

#include "pushbench/host/scenario/sensor_settings.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace pb::host {

class RunLog;

// Sized at construction; measure() does not allocate.
class SensorModel {
 public:
  // num_wrenches: the contact frames whose wrench pb_state carries (num_contact_wrenches).
  SensorModel(const SensorSettings& settings, std::size_t num_joints, std::size_t num_wrenches = 0);
  // The measured state for control tick `tick` (0, 1, ...), from the true one.
  // Without `sensors:` it is `truth` itself. The time field is the true time:
  // a delay makes the data old, not the clock.
  const pb_state& measure(const pb_state& truth, long tick);
  // meas.base.*, meas.q.*, meas.qd.*, meas.wrench.<frame>.* (only when enabled); sources live in this object.
  void declareColumns(RunLog& log, const std::vector<std::string>& joints, const std::vector<std::string>& frames = {});

 private:
  struct Snapshot {
    std::vector<double> q, qd, wrench;  // wrench: 6 per contact frame
    double pos[3]{}, quat[4]{1, 0, 0, 0}, vel[3]{}, angvel[3]{};
  };
  double gauss(long tick, uint64_t channel) const;
  SensorSettings s_;
  std::vector<Snapshot> ring_;  // delay_ticks + 1 noisy states
  Snapshot out_;
  pb_state state_{};
};

}  // namespace pb::host
