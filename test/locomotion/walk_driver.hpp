// Drives a WalkingGenerator with a robot that tracks its reference perfectly:
// the measured CoM, feet and pelvis of tick k are the references of tick k-1.
#pragma once

#include <pushbench/locomotion/walking_generator.hpp>
#include <functional>
#include <vector>

namespace pbtest {

namespace loco = pb::locomotion;

// Both contact frames at z = 0, `width` apart, heading `yaw`, centred on `centre`; the CoM at rest above.
inline loco::WalkingInput standingInput(double width = 0.27, double yaw = 0.0,
                                        const Eigen::Vector3d& centre = Eigen::Vector3d::Zero(),
                                        double com_height = 1.015) {
  return loco::standingInput(centre, yaw, width, com_height);
}
using loco::trackedInput;

// Runs from t = 0 to t_end at period dt; `perturb` may edit each input before
// the generator sees it; `each` sees every reference.
inline void walk(loco::WalkingGenerator& gen, const loco::WalkingInput& first, double dt, double t_end,
                 const std::function<void(const loco::WalkingReference&)>& each,
                 const std::function<void(loco::WalkingInput&)>& perturb = nullptr) {
  loco::WalkingInput in = first;
  in.time = 0.0;
  const long n = static_cast<long>(t_end / dt + 0.5);
  for (long k = 0; k <= n; ++k) {
    if (k > 0) in = trackedInput(static_cast<double>(k) * dt, gen.reference());
    if (perturb) perturb(in);
    each(gen.update(in));
  }
}

}  // namespace pbtest
