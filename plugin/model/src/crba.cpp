// Composite-rigid-body algorithm for the joint-space inertia matrix M(q)
// (Featherstone 2008, sec. 6.2, table 6.2; floating base as a 6-DoF joint,
// sec. 9.3). Variant in one common coordinate system (world axes at the base
// origin, as in Pinocchio's CRBA): composite inertias then add without
// transforms, F_i = Y^c_i S_i is formed once, and each ancestor entry
// M(j, i) = S_j . F_i costs one 6-D dot product. O(n * depth).
#include "spatial.hpp"

namespace pb::model {

const Eigen::MatrixXd& crba(const Model& model, Data& data, const Eigen::VectorXd& q) {
  detail::ensurePoses(model, data, q);
  const int nb = static_cast<int>(model.parent.size());
  Eigen::MatrixXd& M = data.M;
  M.setZero();
  const Eigen::Vector3d& p0 = data.oMb[0].translation();
  const Eigen::Matrix3d R0 = data.oMb[0].linear();

  // Body inertias about p0, world axes: {m, m d, R I_c R^T + m (|d|^2 1 - d d^T)}, d = c - p0.
  for (int i = 0; i < nb; ++i) {
    const Inertia& in = model.inertias[i];
    const Eigen::Matrix3d R = data.oMb[i].linear();
    const Eigen::Vector3d d = data.oMb[i] * in.com - p0;
    SpatialInertia& Y = data.Ycrb[i];
    Y.mass = in.mass;
    Y.h = in.mass * d;
    Y.I.noalias() = R * in.inertia_com * R.transpose();
    Y.I -= Y.h * d.transpose();
    Y.I.diagonal().array() += in.mass * d.squaredNorm();
  }
  // Joint twists S_i = [(p_i - p0) x a_i; a_i] in the same coordinates.
  std::vector<Vector6d>& S = data.scratch6;
  for (int i = 1; i < nb; ++i) {
    S[i].tail<3>() = data.axis_world[i];
    S[i].head<3>() = (data.oMb[i].translation() - p0).cross(data.axis_world[i]);
  }
  for (int i = nb - 1; i >= 1; --i) {
    // Y^c_i is complete here: all descendants have larger indices.
    const Vector6d F = detail::inertiaTimes(data.Ycrb[i], S[i]);
    M(5 + i, 5 + i) = S[i].dot(F);
    for (int j = model.parent[i]; j > 0; j = model.parent[j]) M(5 + j, 5 + i) = S[j].dot(F);
    // Base rows: the base twists are [R0 e_k; 0] and [0; R0 e_k] at p0.
    M.block<3, 1>(0, 5 + i).noalias() = R0.transpose() * F.head<3>();
    M.block<3, 1>(3, 5 + i).noalias() = R0.transpose() * F.tail<3>();
    SpatialInertia& Yp = data.Ycrb[model.parent[i]];
    Yp.mass += data.Ycrb[i].mass;
    Yp.h += data.Ycrb[i].h;
    Yp.I += data.Ycrb[i].I;
  }
  // Base block: the whole-body composite inertia, in the base frame.
  const SpatialInertia& Y0 = data.Ycrb[0];
  const Eigen::Vector3d hb = R0.transpose() * Y0.h;
  M.block<3, 3>(0, 0) = Y0.mass * Eigen::Matrix3d::Identity();
  M.block<3, 3>(0, 3) = -detail::skew(hb);
  M.block<3, 3>(3, 0) = detail::skew(hb);
  M.block<3, 3>(3, 3).noalias() = R0.transpose() * Y0.I * R0;
  // Mirror the upper triangle (filled above) into the lower one.
  for (int c = 0; c < model.nv; ++c)
    for (int r = c + 1; r < model.nv; ++r) M(r, c) = M(c, r);
  return M;
}

}  // namespace pb::model
