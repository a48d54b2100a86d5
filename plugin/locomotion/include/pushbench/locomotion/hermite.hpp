// Cubic Hermite segment in real time (docs/locomotion.md, "Hermite pieces").
//
// Stored in the power basis of the segment's own time tau in [0, T], so the
// derivatives are time derivatives by construction: no 1/T factor to forget
// (the defect of a normalised-parameter implementation).
#pragma once

#include <Eigen/Core>

namespace pb::locomotion {

struct CubicHermite3 {
  // p(tau) = c0 + c1 tau + c2 tau^2 + c3 tau^3
  Eigen::Vector3d c0 = Eigen::Vector3d::Zero(), c1 = Eigen::Vector3d::Zero();
  Eigen::Vector3d c2 = Eigen::Vector3d::Zero(), c3 = Eigen::Vector3d::Zero();

  // Matches p(0) = p0, p'(0) = v0, p(T) = p1, p'(T) = v1. Precondition: T > 0.
  void set(const Eigen::Vector3d& p0, const Eigen::Vector3d& v0, const Eigen::Vector3d& p1,
           const Eigen::Vector3d& v1, double T) {
    const Eigen::Vector3d dp = p1 - p0;
    c0 = p0;
    c1 = v0;
    c2 = (3.0 * dp / T - 2.0 * v0 - v1) / T;
    c3 = (-2.0 * dp / T + v0 + v1) / (T * T);
  }
  Eigen::Vector3d pos(double tau) const { return c0 + tau * (c1 + tau * (c2 + tau * c3)); }
  Eigen::Vector3d vel(double tau) const { return c1 + tau * (2.0 * c2 + 3.0 * tau * c3); }
  Eigen::Vector3d acc(double tau) const { return 2.0 * c2 + 6.0 * tau * c3; }
  Eigen::Vector3d jerk() const { return 6.0 * c3; }
};

}  // namespace pb::locomotion
