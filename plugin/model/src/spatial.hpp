// Internal spatial-algebra helpers (Featherstone 2008, ch. 2), [linear; angular]
// ordering. Poses are (R, p) of a child frame in its parent frame; motion and
// force vectors are 6-D, coordinates at a frame's origin in that frame's axes.
#pragma once

#include <pushbench/model/model.hpp>

#include <string>

namespace pb::model::detail {

using Eigen::Matrix3d;
using Eigen::Vector3d;

inline Matrix3d skew(const Vector3d& a) {
  Matrix3d S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}

// Motion vector given in the parent frame -> child frame, child pose (R, p) in parent.
inline Vector6d motionToChild(const Eigen::Isometry3d& M, const Vector6d& m) {
  const Matrix3d& R = M.linear();
  Vector6d out;
  out.tail<3>().noalias() = R.transpose() * m.tail<3>();
  out.head<3>().noalias() = R.transpose() * (m.head<3>() + m.tail<3>().cross(M.translation()));
  return out;
}

// Motion vector in the child frame -> parent frame.
inline Vector6d motionToParent(const Eigen::Isometry3d& M, const Vector6d& m) {
  Vector6d out;
  out.tail<3>().noalias() = M.linear() * m.tail<3>();
  out.head<3>().noalias() = M.linear() * m.head<3>();
  out.head<3>() += M.translation().cross(out.tail<3>());
  return out;
}

// Force vector [f; n] in the child frame -> parent frame (X^T of motionToChild).
inline Vector6d forceToParent(const Eigen::Isometry3d& M, const Vector6d& f) {
  Vector6d out;
  out.head<3>().noalias() = M.linear() * f.head<3>();
  out.tail<3>().noalias() = M.linear() * f.tail<3>();
  out.tail<3>() += M.translation().cross(out.head<3>());
  return out;
}

// Spatial cross products (Featherstone eq. 2.31-2.32 with [lin; ang] order).
inline Vector6d crossMotion(const Vector6d& v, const Vector6d& m) {
  Vector6d out;
  out.head<3>() = v.tail<3>().cross(m.head<3>()) + v.head<3>().cross(m.tail<3>());
  out.tail<3>() = v.tail<3>().cross(m.tail<3>());
  return out;
}
inline Vector6d crossForce(const Vector6d& v, const Vector6d& f) {
  Vector6d out;
  out.head<3>() = v.tail<3>().cross(f.head<3>());
  out.tail<3>() = v.tail<3>().cross(f.tail<3>()) + v.head<3>().cross(f.head<3>());
  return out;
}

// Y * m for Y = [m 1, -h^; h^, I]: momentum (a force vector) of motion m.
inline Vector6d inertiaTimes(const SpatialInertia& Y, const Vector6d& m) {
  Vector6d out;
  out.head<3>() = Y.mass * m.head<3>() - Y.h.cross(m.tail<3>());
  out.tail<3>().noalias() = Y.I * m.tail<3>();
  out.tail<3>() += Y.h.cross(m.head<3>());
  return out;
}

// Same for a pure rotation about the origin, m = [0; a]: avoids the zero half.
inline Vector6d inertiaTimesAngular(const SpatialInertia& Y, const Vector3d& a) {
  Vector6d out;
  out.head<3>() = a.cross(Y.h);
  out.tail<3>().noalias() = Y.I * a;
  return out;
}

// a^ b^ + b^ a^ = a b^T + b a^T - 2 (a.b) 1 (cheaper than two skew products).
inline Matrix3d skewSymProduct(const Vector3d& a, const Vector3d& b) {
  Matrix3d S = a * b.transpose();
  S += S.transpose().eval();
  S.diagonal().array() -= 2.0 * a.dot(b);
  return S;
}

// Add to `dst` (expressed in the parent frame) the inertia `Y` given in the child
// frame whose pose in the parent is M: parallel-axis theorem for the origin shift,
// I' = R I R^T - (p^ h^ + h^ p^) - m p^ p^ with h = R h_child.
inline void addInertiaToParent(const Eigen::Isometry3d& M, const SpatialInertia& Y, SpatialInertia& dst) {
  const Matrix3d R = M.linear();
  const Vector3d& p = M.translation();
  const Vector3d hr = R * Y.h;
  dst.mass += Y.mass;
  dst.h += hr + Y.mass * p;
  dst.I.noalias() += R * Y.I * R.transpose();
  dst.I -= skewSymProduct(p, hr);
  dst.I -= Y.mass * (p * p.transpose());
  dst.I.diagonal().array() += Y.mass * p.squaredNorm();
}

// Spatial inertia about the body origin: I_o = I_c - m c^ c^ = I_c + m (|c|^2 1 - c c^T).
inline SpatialInertia fromBodyInertia(const Inertia& in) {
  SpatialInertia Y;
  Y.mass = in.mass;
  Y.h = in.mass * in.com;
  Y.I = in.inertia_com - Y.h * in.com.transpose();
  Y.I.diagonal().array() += in.mass * in.com.squaredNorm();
  return Y;
}

// Unit quaternion (w, x, y, z) stored in q[3..6] -> rotation; throws on a zero quaternion.
Eigen::Matrix3d baseRotation(const Eigen::Ref<const Eigen::VectorXd>& q);

// Size checks with "pb_model: FUNCTION: PROBLEM" messages.
void checkSize(const char* where, const char* what, Eigen::Index got, Eigen::Index want);

// SO(3)/SE(3) exponential and logarithm (body-frame twist [v; w]).
Eigen::Matrix3d expSO3(const Vector3d& w);
Vector3d logSO3(const Matrix3d& R);
void expSE3(const Vector6d& xi, Matrix3d& R, Vector3d& p);
Vector6d logSE3(const Matrix3d& R, const Vector3d& p);

}  // namespace pb::model::detail

namespace pb::model::detail {
// Data built for another model would index out of bounds: one size check.
inline void checkData(const Model& model, const Data& data, const char* where) {
  checkSize(where, "data (built for another model?) bodies", static_cast<Eigen::Index>(data.oMb.size()),
            static_cast<Eigen::Index>(model.parent.size()));
}

// forward_kinematics.cpp: refresh poses / kinematics only when (q[, v]) differ
// from the state forwardKinematics last ran at.
void forwardPoses(const Model& model, Data& data, const Eigen::VectorXd& q);
void ensurePoses(const Model& model, Data& data, const Eigen::VectorXd& q);
void ensureKinematics(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& v);
}  // namespace pb::model::detail
