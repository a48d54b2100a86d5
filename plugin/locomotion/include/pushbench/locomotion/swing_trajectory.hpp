// Swing-foot trajectory (docs/locomotion.md, "Swing foot").
//
// Position: two cubic Hermite pieces of T/2 each, lift-off (zero velocity) ->
// apex -> target (zero velocity). The apex is the mid-point of lift-off and
// target raised by `height` along the z axis of the mid-way orientation; its
// velocity is (target - lift-off) / T. Orientation: OrientationCurve (zero end
// angular velocities). All derivatives are time derivatives.
#pragma once

#include <Eigen/Core>
#include <pushbench/locomotion/footstep_plan.hpp>
#include <pushbench/locomotion/hermite.hpp>
#include <pushbench/locomotion/orientation.hpp>

namespace pb::locomotion {

struct FootMotion {
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();      // [m]
  Eigen::Quaterniond quat = Eigen::Quaterniond::Identity();
  Eigen::Vector3d lin_vel = Eigen::Vector3d::Zero();  // [m/s]
  Eigen::Vector3d ang_vel = Eigen::Vector3d::Zero();  // [rad/s] world
  Eigen::Vector3d lin_acc = Eigen::Vector3d::Zero();  // [m/s^2]
  Eigen::Vector3d ang_acc = Eigen::Vector3d::Zero();  // [rad/s^2] world
};

class SwingTrajectory {
 public:
  // Precondition: duration > 0.
  void set(double t0, double duration, const FootPose& liftoff, const FootPose& target, double height);
  // Outside [t0, t0 + duration] it holds the nearer end at rest.
  void evaluate(double t, FootMotion& out) const;
  double startTime() const { return t0_; }
  double duration() const { return T_; }
  const FootPose& target() const { return target_; }
  const Eigen::Vector3d& apex() const { return apex_; }

 private:
  double t0_ = 0.0, T_ = 1.0;
  FootPose target_;
  Eigen::Vector3d apex_ = Eigen::Vector3d::Zero();
  CubicHermite3 rise_, fall_;
  OrientationCurve orientation_;
};

}  // namespace pb::locomotion
