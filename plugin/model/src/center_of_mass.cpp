// Centre of mass, its velocity, Jacobian and acceleration bias. J_com in O(n)
// from subtree masses and first moments: the column of joint j is
// w_j x (m_sub_j (c_sub_j - p_j)) / M (Orin et al. 2013, sec. 3; Featherstone
// 2008 sec. 2.13 for the shift).
#include "spatial.hpp"

namespace pb::model {

void centerOfMass(const Model& model, Data& data) {
  detail::checkData(model, data, "centerOfMass");
  const int nb = static_cast<int>(model.parent.size());
  const double M = model.total_mass;
  // scratch6[i] = [m_sub * c_sub (world, 3); m_sub; unused (2)]
  std::vector<Vector6d>& sub = data.scratch6;
  Eigen::Vector3d mv = Eigen::Vector3d::Zero(), ma = Eigen::Vector3d::Zero();
  for (int i = 0; i < nb; ++i) {
    const Inertia& in = model.inertias[i];
    const Eigen::Isometry3d& oMi = data.oMb[i];
    sub[i].head<3>() = in.mass * (oMi * in.com);
    sub[i][3] = in.mass;
    // CoM velocity and classical acceleration of body i at vdot = 0
    const Vector6d& v = data.v_body[i];
    const Vector6d& a = data.a_bias[i];
    const Eigen::Vector3d vc = v.head<3>() + v.tail<3>().cross(in.com);
    const Eigen::Vector3d ac = a.head<3>() + a.tail<3>().cross(in.com) + v.tail<3>().cross(vc);
    mv.noalias() += in.mass * (oMi.linear() * vc);
    ma.noalias() += in.mass * (oMi.linear() * ac);
  }
  for (int i = nb - 1; i >= 1; --i) sub[model.parent[i]].head<4>() += sub[i].head<4>();
  data.com = sub[0].head<3>() / M;
  data.vcom = mv / M;
  data.dJcom_v = ma / M;

  const Eigen::Matrix3d& R0 = data.oMb[0].linear();
  data.J_com.leftCols<3>() = R0;
  data.J_com.block<3, 3>(0, 3).noalias() = -detail::skew(data.com - data.oMb[0].translation()) * R0;
  for (int i = 1; i < nb; ++i) {
    const Eigen::Vector3d r = sub[i].head<3>() - sub[i][3] * data.oMb[i].translation();
    data.J_com.col(5 + i) = data.axis_world[i].cross(r) / M;
  }
}

}  // namespace pb::model
