// Model look-ups and the Data workspace: every buffer an algorithm touches is
// sized here, once, so that the algorithms never allocate.
#include "spatial.hpp"

#include <limits>

namespace pb::model {

int Model::frameId(const std::string& name) const {
  for (std::size_t i = 0; i < frames.size(); ++i)
    if (frames[i].name == name) return static_cast<int>(i);
  return -1;
}

int Model::jointId(const std::string& name) const {
  for (std::size_t i = 0; i < joint_names.size(); ++i)
    if (joint_names[i] == name) return static_cast<int>(i);
  return -1;
}

Eigen::VectorXd Model::neutral() const {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(nq);
  q[3] = 1.0;  // identity quaternion (w, x, y, z)
  return q;
}

Data::Data(const Model& model) {
  const std::size_t nb = model.body_names.size();
  oMb.assign(nb, Eigen::Isometry3d::Identity());
  v_body.assign(nb, Vector6d::Zero());
  a_bias.assign(nb, Vector6d::Zero());
  M = Eigen::MatrixXd::Zero(model.nv, model.nv);
  tau = Eigen::VectorXd::Zero(model.nv);
  b = Eigen::VectorXd::Zero(model.nv);
  g = Eigen::VectorXd::Zero(model.nv);
  J_com = Matrix3Xd::Zero(3, model.nv);
  A_G = Matrix6Xd::Zero(6, model.nv);
  H_G = Matrix6Xd::Zero(6, model.nv);
  liMi.assign(nb, Eigen::Isometry3d::Identity());
  axis_world.assign(nb, Eigen::Vector3d::Zero());
  Ycrb.assign(nb, SpatialInertia());
  Y_G.assign(nb, SpatialInertia());
  h_sub.assign(nb, Vector6d::Zero());
  v_G.assign(nb, Vector6d::Zero());
  f.assign(nb, Vector6d::Zero());
  q_fk = Eigen::VectorXd::Constant(model.nq, std::numeric_limits<double>::quiet_NaN());
  v_fk = Eigen::VectorXd::Constant(model.nv, std::numeric_limits<double>::quiet_NaN());
  scratch66.assign(nb, Eigen::Matrix<double, 6, 6>::Zero());
  scratch6.assign(nb, Vector6d::Zero());
  scratchXX = Eigen::MatrixXd::Zero(model.nv, model.nv);
  scratchX = Eigen::VectorXd::Zero(model.nv);
}

}  // namespace pb::model
