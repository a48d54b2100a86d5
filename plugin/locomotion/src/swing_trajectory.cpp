// Swing foot: two cubic Hermite pieces through the apex, orientation curve.
#include <pushbench/locomotion/swing_trajectory.hpp>

namespace pb::locomotion {

void SwingTrajectory::set(double t0, double duration, const FootPose& liftoff, const FootPose& target, double height) {
  t0_ = t0;
  T_ = duration;
  target_ = target;
  const Eigen::Quaterniond mid = liftoff.orientation.slerp(0.5, target.orientation);
  apex_ = 0.5 * (liftoff.position + target.position) + height * (mid * Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d v_apex = (target.position - liftoff.position) / T_;
  rise_.set(liftoff.position, Eigen::Vector3d::Zero(), apex_, v_apex, 0.5 * T_);
  fall_.set(apex_, v_apex, target.position, Eigen::Vector3d::Zero(), 0.5 * T_);
  orientation_.set(t0, T_, liftoff.orientation, target.orientation);
}

void SwingTrajectory::evaluate(double t, FootMotion& out) const {
  const double h = 0.5 * T_;
  const double tau = t - t0_;
  if (tau <= 0.0) {
    out.pos = rise_.c0;
    out.lin_vel.setZero();
    out.lin_acc.setZero();
  } else if (tau >= T_) {
    out.pos = target_.position;
    out.lin_vel.setZero();
    out.lin_acc.setZero();
  } else {
    const CubicHermite3& piece = tau < h ? rise_ : fall_;
    const double s = tau < h ? tau : tau - h;
    out.pos = piece.pos(s);
    out.lin_vel = piece.vel(s);
    out.lin_acc = piece.acc(s);
  }
  orientation_.evaluate(t, out.quat, out.ang_vel, out.ang_acc);
}

}  // namespace pb::locomotion
