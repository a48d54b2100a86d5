// Footsteps in the mid-feet yaw frame.
#include <pushbench/locomotion/footstep_plan.hpp>

#include <cmath>
#include <pushbench/locomotion/orientation.hpp>

namespace pb::locomotion {

Eigen::Vector3d PlanFrame::toWorld(double x, double y) const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return origin + Eigen::Vector3d(c * x - s * y, s * x + c * y, 0.0);
}

int footstepCount(const WalkingConfig& cfg) { return cfg.steps + (cfg.square_up ? 1 : 0); }

PlanFrame buildFootstepPlan(const WalkingConfig& cfg, const FootPose& left, const FootPose& right,
                            std::vector<Footstep>& out) {
  PlanFrame f;
  f.origin = 0.5 * (left.position + right.position);
  // Mean heading of the feet, taken on the circle so that +-pi does not average to 0.
  const double yl = yawOf(left.orientation), yr = yawOf(right.orientation);
  f.yaw = std::atan2(std::sin(yl) + std::sin(yr), std::cos(yl) + std::cos(yr)) + cfg.yaw;
  const Eigen::Quaterniond q = yawRotation(f.yaw);
  const double d = 0.5 * cfg.stride, half_w = 0.5 * cfg.width;
  auto lateral = [&](Side s) { return s == kLeft ? half_w : -half_w; };

  out.clear();
  Side side = cfg.first_side;
  for (int k = 1; k <= cfg.steps; ++k) {
    out.push_back(Footstep{side, FootPose{f.toWorld(k * d, lateral(side)), q}});
    side = otherSide(side);
  }
  if (cfg.square_up) out.push_back(Footstep{side, FootPose{f.toWorld(cfg.steps * d, lateral(side)), q}});
  return f;
}

}  // namespace pb::locomotion
