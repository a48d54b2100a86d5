// Shared helpers for the model tests: random states and finite differences of
// forward kinematics (the independent reference for the analytic derivatives).
#pragma once

#include <pushbench/model/model.hpp>

#include <random>

namespace pb::model::test {

inline Eigen::VectorXd randomConfiguration(const Model& m, std::mt19937& rng, double joint_range = 1.5) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Eigen::VectorXd q(m.nq);
  q.head<3>() << U(rng), U(rng), 0.5 + U(rng);
  Eigen::Vector4d quat(U(rng), U(rng), U(rng), U(rng));
  quat.normalize();
  if (quat[0] < 0) quat = -quat;
  q.segment<4>(3) = quat;
  for (int j = 0; j < m.nj; ++j) q[7 + j] = joint_range * U(rng);
  return q;
}

inline Eigen::VectorXd randomVector(int n, std::mt19937& rng, double scale = 1.0) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = scale * U(rng);
  return v;
}

inline double relErr(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / std::max(1.0, b.norm());
}

// Angular velocity (world) from rotations at t - h and t + h.
inline Eigen::Vector3d angularRateFD(const Eigen::Matrix3d& Rm, const Eigen::Matrix3d& Rp, double h) {
  const Eigen::AngleAxisd aa(Rp * Rm.transpose());
  return aa.angle() * aa.axis() / (2 * h);
}

}  // namespace pb::model::test
