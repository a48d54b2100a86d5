// Configuration space of the floating-base tree: SE(3) x R^nj.
// integrate(q, v, dt) moves the base along the constant body-frame twist
// [v_b; w_b] * dt (SE(3) exponential, Murray-Li-Sastry 1994 sec. 2.4 / Sola et
// al. 2018 "A micro Lie theory", eq. 172), joints additively; difference is
// its exact inverse (SE(3) logarithm of the relative base pose).
#include "spatial.hpp"

#include <cmath>
#include <sstream>

namespace pb::model {
namespace detail {

void checkSize(const char* where, const char* what, Eigen::Index got, Eigen::Index want) {
  if (got != want) {
    std::ostringstream os;
    os << "pb_model: " << where << ": " << what << " has size " << got << ", expected " << want;
    throw ModelError(os.str());
  }
}

Eigen::Matrix3d baseRotation(const Eigen::Ref<const Eigen::VectorXd>& q) {
  const double w = q[3], x = q[4], y = q[5], z = q[6];
  const double n2 = w * w + x * x + y * y + z * z;
  if (!(n2 > 1e-12) || !std::isfinite(n2))
    throw ModelError("pb_model: configuration: base quaternion is zero or not finite");
  // Normalised here so that a slightly drifted quaternion still gives a rotation.
  return Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
}

Eigen::Matrix3d expSO3(const Vector3d& w) {
  const double t2 = w.squaredNorm();
  const Matrix3d W = skew(w);
  double a, b;  // sin(t)/t, (1 - cos t)/t^2
  if (t2 < 1e-8) {
    a = 1.0 - t2 / 6.0;
    b = 0.5 - t2 / 24.0;
  } else {
    const double t = std::sqrt(t2);
    a = std::sin(t) / t;
    b = (1.0 - std::cos(t)) / t2;
  }
  return Matrix3d::Identity() + a * W + b * W * W;
}

Vector3d logSO3(const Matrix3d& R) {
  const double c = std::max(-1.0, std::min(1.0, 0.5 * (R.trace() - 1.0)));
  const double t = std::acos(c);
  Vector3d axis(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  if (t < 1e-4) return (0.5 + t * t / 12.0) * axis;        // t / (2 sin t) series
  if (M_PI - t > 1e-4) return (0.5 * t / std::sin(t)) * axis;
  // Near pi: axis from the symmetric part, sign from the skew part.
  const Matrix3d B = (0.5 * (R + R.transpose()) - c * Matrix3d::Identity()) / (1.0 - c);  // = u u^T
  int k = 0;
  B.diagonal().maxCoeff(&k);
  Vector3d u = B.col(k) / std::sqrt(std::max(B(k, k), 1e-300));
  u.normalize();
  if (u.dot(axis) < 0) u = -u;
  // Refine the angle with the skew part: axis = 2 sin(t) u.
  const double s = 0.5 * axis.norm();
  return std::atan2(s, c) * u;
}

// V(w) = I + (1-cos t)/t^2 W + (t - sin t)/t^3 W^2, p = V v.
static Matrix3d leftJacobianSO3(const Vector3d& w) {
  const double t2 = w.squaredNorm();
  const Matrix3d W = skew(w);
  double b, c;
  if (t2 < 1e-8) {
    b = 0.5 - t2 / 24.0;
    c = 1.0 / 6.0 - t2 / 120.0;
  } else {
    const double t = std::sqrt(t2);
    b = (1.0 - std::cos(t)) / t2;
    c = (t - std::sin(t)) / (t2 * t);
  }
  return Matrix3d::Identity() + b * W + c * W * W;
}

void expSE3(const Vector6d& xi, Matrix3d& R, Vector3d& p) {
  const Vector3d w = xi.tail<3>();
  R = expSO3(w);
  p = leftJacobianSO3(w) * xi.head<3>();
}

Vector6d logSE3(const Matrix3d& R, const Vector3d& p) {
  Vector6d xi;
  const Vector3d w = logSO3(R);
  xi.tail<3>() = w;
  // V^-1 = I - W/2 + (1/t^2)(1 - t sin t / (2 (1 - cos t))) W^2
  const double t2 = w.squaredNorm();
  const Matrix3d W = skew(w);
  double d;
  if (t2 < 1e-6) {
    d = 1.0 / 12.0 + t2 / 720.0;
  } else {
    const double t = std::sqrt(t2);
    d = (1.0 - t * std::sin(t) / (2.0 * (1.0 - std::cos(t)))) / t2;
  }
  xi.head<3>() = (Matrix3d::Identity() - 0.5 * W + d * W * W) * p;
  return xi;
}

}  // namespace detail

void integrateInPlace(const Model& model, Eigen::Ref<Eigen::VectorXd> q, const Eigen::Ref<const Eigen::VectorXd>& v, double dt) {
  detail::checkSize("integrate", "q", q.size(), model.nq);
  detail::checkSize("integrate", "v", v.size(), model.nv);
  const Eigen::Matrix3d R0 = detail::baseRotation(q);
  Eigen::Matrix3d dR;
  Eigen::Vector3d dp;
  detail::expSE3(v.head<6>() * dt, dR, dp);
  q.head<3>() += R0 * dp;
  Eigen::Quaterniond quat(R0 * dR);
  quat.normalize();
  // Both signs are the same rotation: keep the input's hemisphere so that the
  // stored quaternion is continuous along a trajectory.
  const Eigen::Quaterniond q_in(q[3], q[4], q[5], q[6]);
  if (quat.dot(q_in) < 0) quat.coeffs() *= -1.0;
  q[3] = quat.w(); q[4] = quat.x(); q[5] = quat.y(); q[6] = quat.z();
  q.tail(model.nj) += v.tail(model.nj) * dt;
}

void differenceInPlace(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q0, const Eigen::Ref<const Eigen::VectorXd>& q1, Eigen::Ref<Eigen::VectorXd> v_out) {
  detail::checkSize("difference", "q0", q0.size(), model.nq);
  detail::checkSize("difference", "q1", q1.size(), model.nq);
  detail::checkSize("difference", "v_out", v_out.size(), model.nv);
  const Eigen::Matrix3d R0 = detail::baseRotation(q0);
  const Eigen::Matrix3d R1 = detail::baseRotation(q1);
  // Relative pose of base 1 in base 0: (R0^T R1, R0^T (p1 - p0)).
  v_out.head<6>() = detail::logSE3(R0.transpose() * R1, R0.transpose() * (q1.head<3>() - q0.head<3>()));
  v_out.tail(model.nj) = q1.tail(model.nj) - q0.tail(model.nj);
}

Eigen::VectorXd integrate(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& v, double dt) {
  Eigen::VectorXd out = q;
  integrateInPlace(model, out, v, dt);
  return out;
}

Eigen::VectorXd difference(const Model& model, const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) {
  Eigen::VectorXd out(model.nv);
  differenceInPlace(model, q0, q1, out);
  return out;
}

static Eigen::Matrix3d rotationOf(const Eigen::Vector4d& quat_wxyz) {
  const double n = quat_wxyz.norm();
  if (!(n > 1e-6) || !std::isfinite(n))
    throw ModelError("pb_model: base velocity conversion: quaternion is zero or not finite");
  return Eigen::Quaterniond(quat_wxyz[0], quat_wxyz[1], quat_wxyz[2], quat_wxyz[3]).normalized().toRotationMatrix();
}

Vector6d baseVelocityFromWorldTwist(const Eigen::Vector4d& quat_wxyz, const Eigen::Vector3d& lin_world, const Eigen::Vector3d& ang_world) {
  const Eigen::Matrix3d R = rotationOf(quat_wxyz);
  Vector6d v;
  v.head<3>() = R.transpose() * lin_world;
  v.tail<3>() = R.transpose() * ang_world;
  return v;
}

Vector6d worldTwistFromBaseVelocity(const Eigen::Vector4d& quat_wxyz, const Vector6d& v_base) {
  const Eigen::Matrix3d R = rotationOf(quat_wxyz);
  Vector6d t;
  t.head<3>() = R * v_base.head<3>();
  t.tail<3>() = R * v_base.tail<3>();
  return t;
}

}  // namespace pb::model
