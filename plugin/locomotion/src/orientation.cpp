// Quaternion log/exp and the zero-end-rate orientation curve.
#include <pushbench/locomotion/orientation.hpp>

#include <algorithm>
#include <cmath>

namespace pb::locomotion {

double yawOf(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d x = q.toRotationMatrix().col(0);
  return std::atan2(x.y(), x.x());
}

Eigen::Quaterniond yawRotation(double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
}

Eigen::Vector3d quaternionLog(const Eigen::Quaterniond& q_in) {
  // The shorter of q and -q, so the angle lies in [0, pi].
  Eigen::Quaterniond q = q_in.w() < 0 ? Eigen::Quaterniond(-q_in.w(), -q_in.x(), -q_in.y(), -q_in.z()) : q_in;
  const Eigen::Vector3d v = q.vec();
  const double s = v.norm();
  if (s < 1e-12) return 2.0 * v;  // first order: angle * axis ~ 2 v
  const double angle = 2.0 * std::atan2(s, q.w());
  return (angle / s) * v;
}

Eigen::Quaterniond quaternionExp(const Eigen::Vector3d& phi) {
  const double angle = phi.norm();
  if (angle < 1e-12) return Eigen::Quaterniond(1.0, 0.5 * phi.x(), 0.5 * phi.y(), 0.5 * phi.z()).normalized();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, phi / angle));
}

void OrientationCurve::set(double t0, double duration, const Eigen::Quaterniond& q0, const Eigen::Quaterniond& q1) {
  t0_ = t0;
  T_ = duration > 0 ? duration : 0.0;
  q0_ = q0.normalized();
  q1_ = q1.normalized();
  phi_ = quaternionLog(q0_.conjugate() * q1_);
  phi_world_ = q0_ * phi_;
}

void OrientationCurve::evaluate(double t, Eigen::Quaterniond& q, Eigen::Vector3d& omega,
                                Eigen::Vector3d& omega_dot) const {
  if (T_ <= 0.0 || t >= t0_ + T_) {
    q = q1_;
    omega.setZero();
    omega_dot.setZero();
    return;
  }
  const double u = std::max(0.0, (t - t0_) / T_);
  const double s = u * u * (3.0 - 2.0 * u);
  const double sd = 6.0 * u * (1.0 - u) / T_;
  const double sdd = (t < t0_) ? 0.0 : 6.0 * (1.0 - 2.0 * u) / (T_ * T_);
  q = q0_ * quaternionExp(s * phi_);
  omega = (t < t0_ ? 0.0 : sd) * phi_world_;
  omega_dot = sdd * phi_world_;
}

}  // namespace pb::locomotion
