// Quaternion helpers and the orientation trajectory shared by the swing foot
// and the pelvis (docs/locomotion.md, "Orientation curve").
//
// Quaternions are Eigen::Quaterniond inside the library; the per-tick output
// structs carry them as (w, x, y, z). Angular velocities and accelerations are
// world-frame [rad/s], [rad/s^2].
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace pb::locomotion {

inline Eigen::Vector4d toWxyz(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }
inline Eigen::Quaterniond fromWxyz(const Eigen::Vector4d& v) { return Eigen::Quaterniond(v[0], v[1], v[2], v[3]).normalized(); }

// Heading of an orientation: the angle of its x axis projected on the ground plane.
double yawOf(const Eigen::Quaterniond& q);
Eigen::Quaterniond yawRotation(double yaw);
// Rotation vector (angle * axis, angle in [0, pi]) of a unit quaternion, and its inverse.
Eigen::Vector3d quaternionLog(const Eigen::Quaterniond& q);
Eigen::Quaterniond quaternionExp(const Eigen::Vector3d& phi);

// q(t) = q0 * exp(s(u) * phi), u = (t - t0) / T, s(u) = 3u^2 - 2u^3, phi = log(q0^-1 q1)
// (shortest way). This is the cubic Hermite curve in the tangent space at q0
// with zero end angular velocities; the axis is fixed, so omega = s'(t) R0 phi
// and omega_dot = s''(t) R0 phi exactly. Outside [t0, t0 + T] it holds the end.
class OrientationCurve {
 public:
  void set(double t0, double duration, const Eigen::Quaterniond& q0, const Eigen::Quaterniond& q1);
  void evaluate(double t, Eigen::Quaterniond& q, Eigen::Vector3d& omega, Eigen::Vector3d& omega_dot) const;
  const Eigen::Quaterniond& target() const { return q1_; }

 private:
  double t0_ = 0.0, T_ = 1.0;
  Eigen::Quaterniond q0_ = Eigen::Quaterniond::Identity(), q1_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d phi_ = Eigen::Vector3d::Zero();        // in the q0 frame
  Eigen::Vector3d phi_world_ = Eigen::Vector3d::Zero();  // R0 phi
};

}  // namespace pb::locomotion
