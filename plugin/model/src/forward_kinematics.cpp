// Forward kinematics: body poses, body velocities and bias accelerations in one
// outward pass (Featherstone 2008, sec. 4.2 / table 5.1, first loop of RNEA).
// Body frame = joint frame (URDF convention); joint i rotates about its axis
// in the child frame, so S_i = [0; axis_i] in body coordinates.
#include "spatial.hpp"

#include <cmath>
#include <limits>

namespace pb::model {

namespace detail {
// Rotation about a unit axis (Rodrigues), cheaper than AngleAxis conversion.
inline Eigen::Matrix3d axisRotation(const Eigen::Vector3d& a, double angle) {
  const double s = std::sin(angle), c = std::cos(angle), t = 1.0 - c;
  Eigen::Matrix3d R;
  R << t * a.x() * a.x() + c, t * a.x() * a.y() - s * a.z(), t * a.x() * a.z() + s * a.y(),
       t * a.x() * a.y() + s * a.z(), t * a.y() * a.y() + c, t * a.y() * a.z() - s * a.x(),
       t * a.x() * a.z() - s * a.y(), t * a.y() * a.z() + s * a.x(), t * a.z() * a.z() + c;
  return R;
}
}  // namespace detail

void forwardKinematics(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  detail::checkSize("forwardKinematics", "q", q.size(), model.nq);
  detail::checkSize("forwardKinematics", "v", v.size(), model.nv);
  if (!q.allFinite() || !v.allFinite()) throw ModelError("pb_model: forwardKinematics: q or v is not finite");
  detail::checkSize("forwardKinematics", "data (built for another model?) bodies", static_cast<Eigen::Index>(data.oMb.size()),
                    static_cast<Eigen::Index>(model.parent.size()));
  const int nb = static_cast<int>(model.parent.size());

  Eigen::Isometry3d& oM0 = data.oMb[0];
  oM0.linear() = detail::baseRotation(q);
  oM0.translation() = q.head<3>();
  data.liMi[0] = oM0;
  data.v_body[0] = v.head<6>();
  data.a_bias[0].setZero();  // constant body-frame base twist when v_dot = 0

  for (int i = 1; i < nb; ++i) {
    const int p = model.parent[i];
    const Eigen::Vector3d& axis = model.joint_axis[i];
    const double qi = q[6 + i], vi = v[5 + i];
    Eigen::Isometry3d& liMi = data.liMi[i];
    const Eigen::Isometry3d& P = model.joint_placement[i];
    liMi.linear().noalias() = P.linear() * detail::axisRotation(axis, qi);
    liMi.translation() = P.translation();
    Eigen::Isometry3d& oMi = data.oMb[i];
    oMi.linear().noalias() = data.oMb[p].linear() * liMi.linear();
    oMi.translation() = data.oMb[p].translation();
    oMi.translation().noalias() += data.oMb[p].linear() * liMi.translation();
    data.axis_world[i].noalias() = oMi.linear() * axis;

    // v_i = X_i v_p + S_i qd_i ;  a_i = X_i a_p + v_i x (S_i qd_i)   (Featherstone eq. 5.7-5.8)
    Vector6d& vb = data.v_body[i];
    vb = detail::motionToChild(liMi, data.v_body[p]);
    vb.tail<3>() += axis * vi;
    Vector6d& ab = data.a_bias[i];
    ab = detail::motionToChild(liMi, data.a_bias[p]);
    // v_i x [0; w] = [v_lin x w ; v_ang x w]
    const Eigen::Vector3d w = axis * vi;
    ab.head<3>() += vb.head<3>().cross(w);
    ab.tail<3>() += vb.tail<3>().cross(w);
  }
  data.q_fk = q;
  data.v_fk = v;
  ++data.fk_count;
}

}  // namespace pb::model

namespace pb::model::detail {

// Poses only (for crba / computeGravity called without a preceding
// forwardKinematics at this q). Velocities are marked stale.
void forwardPoses(const Model& model, Data& data, const Eigen::VectorXd& q) {
  checkSize("forwardKinematics", "q", q.size(), model.nq);
  if (!q.allFinite()) throw ModelError("pb_model: forwardKinematics: q is not finite");
  checkSize("forwardKinematics", "data (built for another model?) bodies", static_cast<Eigen::Index>(data.oMb.size()),
            static_cast<Eigen::Index>(model.parent.size()));
  const int nb = static_cast<int>(model.parent.size());
  Eigen::Isometry3d& oM0 = data.oMb[0];
  oM0.linear() = baseRotation(q);
  oM0.translation() = q.head<3>();
  data.liMi[0] = oM0;
  for (int i = 1; i < nb; ++i) {
    const int p = model.parent[i];
    const Eigen::Isometry3d& P = model.joint_placement[i];
    Eigen::Isometry3d& liMi = data.liMi[i];
    liMi.linear().noalias() = P.linear() * axisRotation(model.joint_axis[i], q[6 + i]);
    liMi.translation() = P.translation();
    Eigen::Isometry3d& oMi = data.oMb[i];
    oMi.linear().noalias() = data.oMb[p].linear() * liMi.linear();
    oMi.translation() = data.oMb[p].translation();
    oMi.translation().noalias() += data.oMb[p].linear() * liMi.translation();
    data.axis_world[i].noalias() = oMi.linear() * model.joint_axis[i];
  }
  data.q_fk = q;
  data.v_fk.setConstant(std::numeric_limits<double>::quiet_NaN());
  ++data.fk_count;
}

void ensurePoses(const Model& model, Data& data, const Eigen::VectorXd& q) {
  checkData(model, data, "model algorithm");
  checkSize("model algorithm", "q", q.size(), model.nq);
  if (data.q_fk.size() != q.size() || !(data.q_fk.array() == q.array()).all()) forwardPoses(model, data, q);
}

void ensureKinematics(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  checkData(model, data, "model algorithm");
  checkSize("model algorithm", "q", q.size(), model.nq);
  checkSize("model algorithm", "v", v.size(), model.nv);
  if (data.q_fk.size() != q.size() || data.v_fk.size() != v.size() || !(data.q_fk.array() == q.array()).all() ||
      !(data.v_fk.array() == v.array()).all())
    forwardKinematics(model, data, q, v);
}

}  // namespace pb::model::detail
