// Composite-rigid-body algorithm for the joint-space inertia matrix M(q)
// (Featherstone 2008, sec. 6.2, table 6.2), floating base as a 6-DoF joint
// with S_0 = 1 (sec. 9.3). O(n * depth).
#include "spatial.hpp"

namespace pb::model {

const Eigen::MatrixXd& crba(const Model& model, Data& data, const Eigen::VectorXd& q) {
  detail::ensurePoses(model, data, q);
  const int nb = static_cast<int>(model.parent.size());
  Eigen::MatrixXd& M = data.M;
  M.setZero();
  for (int i = 0; i < nb; ++i) data.Ycrb[i] = detail::fromBodyInertia(model.inertias[i]);

  for (int i = nb - 1; i >= 1; --i) {
    // Ycrb[i] is complete here: all descendants have larger indices.
    const Eigen::Vector3d& ai = model.joint_axis[i];
    Vector6d F = detail::inertiaTimesAngular(data.Ycrb[i], ai);  // F = I^c_i S_i
    M(5 + i, 5 + i) = ai.dot(F.tail<3>());
    int j = i;
    for (;;) {
      F = detail::forceToParent(data.liMi[j], F);
      j = model.parent[j];
      if (j == 0) {
        M.block<6, 1>(0, 5 + i) = F;
        break;
      }
      M(5 + j, 5 + i) = model.joint_axis[j].dot(F.tail<3>());
    }
    detail::addInertiaToParent(data.liMi[i], data.Ycrb[i], data.Ycrb[model.parent[i]]);
  }
  // Base block: the whole-body composite inertia in the base frame.
  const SpatialInertia& Y0 = data.Ycrb[0];
  M.block<3, 3>(0, 0) = Y0.mass * Eigen::Matrix3d::Identity();
  M.block<3, 3>(0, 3) = -detail::skew(Y0.h);
  M.block<3, 3>(3, 0) = detail::skew(Y0.h);
  M.block<3, 3>(3, 3) = Y0.I;
  // Mirror the upper triangle (filled above) into the lower one.
  for (int c = 0; c < model.nv; ++c)
    for (int r = c + 1; r < model.nv; ++r) M(r, c) = M(c, r);
  return M;
}

}  // namespace pb::model
