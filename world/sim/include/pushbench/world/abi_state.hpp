// The world's state as a controller receives it (pb_state, controller_abi.h): the one
// copy the host's run loop, the benchmarks and the tests that drive a plugin alone share.
#pragma once

#include <pushbench/controller_abi.h>

#include <cstddef>
#include <vector>

#include "pushbench/world/world.hpp"

namespace pb::world {

// Time, base pose and twist (world frame; the quaternion as w, x, y, z) into `out`, the
// first q.size() joint positions and velocities into q and qd (sized by the caller, in the
// world's joint order), and out.q / out.qd pointed at them. Leaves struct_size and
// num_joints as they are; does not allocate.
inline void toAbiState(const RobotState& s, pb_state& out, std::vector<double>& q, std::vector<double>& qd) {
  out.time = s.time;
  for (int i = 0; i < 3; ++i) {
    out.base_position[i] = s.base_position[i];
    out.base_linear_velocity[i] = s.base_linear_velocity[i];
    out.base_angular_velocity[i] = s.base_angular_velocity[i];
  }
  out.base_orientation[0] = s.base_orientation.w();
  out.base_orientation[1] = s.base_orientation.x();
  out.base_orientation[2] = s.base_orientation.y();
  out.base_orientation[3] = s.base_orientation.z();
  for (std::size_t j = 0; j < q.size(); ++j) {
    q[j] = s.q[static_cast<Eigen::Index>(j)];
    qd[j] = s.qd[static_cast<Eigen::Index>(j)];
  }
  out.q = q.data();
  out.qd = qd.data();
}

}  // namespace pb::world
