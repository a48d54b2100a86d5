// Footstep plan from the `walking:` configuration (docs/locomotion.md, "Footstep plan").
//
// Built once at the start of the walk in the mid-feet yaw frame of the two
// measured contact frames: origin at the mid-point of the feet, x axis along
// their mean heading turned by `yaw`, z up. With steps = N and d = stride / 2
// the swings are N forward steps alternating from first_side, foot k landing
// at x = k d (so the first step moves the foot by d, later ones by 2 d), and,
// if square_up, a last swing of the other foot to x = N d beside it. Every
// footstep lies at the mid-feet height with the plan frame's yaw.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <pushbench/locomotion/config.hpp>
#include <vector>

namespace pb::locomotion {

// A pose of a foot's contact frame (world).
struct FootPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();                 // [m]
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

struct Footstep {
  Side side = kLeft;
  FootPose pose;  // target of the contact frame (world)
};

struct PlanFrame {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // [m] mid-point of the two feet (world)
  double yaw = 0.0;                                  // [rad] heading of the plan's x axis (world)
  Eigen::Vector3d toWorld(double x, double y) const;
};

// Number of swings the configuration describes (steps, plus one if square_up).
int footstepCount(const WalkingConfig& cfg);

// Fills out (cleared first; no allocation once out has capacity footstepCount(cfg)).
PlanFrame buildFootstepPlan(const WalkingConfig& cfg, const FootPose& left, const FootPose& right,
                            std::vector<Footstep>& out);

}  // namespace pb::locomotion
