// Frame placement, frame / point Jacobians and the classical acceleration bias
// J_dot v, all in "local world aligned" coordinates: world axes at the frame
// origin. Column of revolute joint j: [w_j x (p - p_j); w_j] (Featherstone
// 2008, sec. 4.1-4.2 / Siciliano et al. 2009 eq. 3.30); base columns follow
// from v_b, w_b being expressed in the base frame. O(depth).
#include "spatial.hpp"

namespace pb::model {
namespace {

void checkFrame(const Model& model, int frame_id, const char* where) {
  if (frame_id < 0 || frame_id >= static_cast<int>(model.frames.size()))
    throw ModelError(std::string("pb_model: ") + where + ": frame id " + std::to_string(frame_id) + " out of range");
}
void checkBody(const Model& model, int body, const char* where) {
  if (body < 0 || body >= static_cast<int>(model.parent.size()))
    throw ModelError(std::string("pb_model: ") + where + ": body " + std::to_string(body) + " out of range");
}

// Linear rows (3 x nv) of the Jacobian of world point p attached to `body`;
// if `ang` is given, the angular rows too.
template <typename JL, typename JA>
void fillJacobian(const Model& model, const Data& data, int body, const Eigen::Vector3d& p, JL&& Jl, JA* Ja) {
  Jl.setZero();
  if (Ja) Ja->setZero();
  const Eigen::Matrix3d& R0 = data.oMb[0].linear();
  Jl.template block<3, 3>(0, 0) = R0;
  Jl.template block<3, 3>(0, 3).noalias() = -detail::skew(p - data.oMb[0].translation()) * R0;
  if (Ja) Ja->template block<3, 3>(0, 3) = R0;
  for (int j = body; j > 0; j = model.parent[j]) {
    const Eigen::Vector3d& w = data.axis_world[j];
    Jl.col(5 + j) = w.cross(p - data.oMb[j].translation());
    if (Ja) Ja->col(5 + j) = w;
  }
}

// Classical acceleration [p_ddot; omega_dot] (world axes) of point r (body frame) at v_dot = 0.
Vector6d classicalBias(const Data& data, int body, const Eigen::Vector3d& r) {
  const Vector6d& v = data.v_body[body];
  const Vector6d& a = data.a_bias[body];
  const Eigen::Vector3d w = v.tail<3>();
  const Eigen::Vector3d vr = v.head<3>() + w.cross(r);
  const Eigen::Vector3d ar = a.head<3>() + a.tail<3>().cross(r) + w.cross(vr);
  const Eigen::Matrix3d& R = data.oMb[body].linear();
  Vector6d out;
  out.head<3>().noalias() = R * ar;
  out.tail<3>().noalias() = R * a.tail<3>();
  return out;
}

}  // namespace

Eigen::Isometry3d framePlacement(const Model& model, const Data& data, int frame_id) {
  checkFrame(model, frame_id, "framePlacement");
  detail::checkData(model, data, "framePlacement");
  const Frame& f = model.frames[frame_id];
  return data.oMb[f.body] * f.placement;
}

void frameJacobian(const Model& model, const Data& data, int frame_id, Eigen::Ref<Matrix6Xd> J) {
  checkFrame(model, frame_id, "frameJacobian");
  detail::checkData(model, data, "frameJacobian");
  detail::checkSize("frameJacobian", "J columns", J.cols(), model.nv);
  const Frame& f = model.frames[frame_id];
  const Eigen::Vector3d p = data.oMb[f.body] * f.placement.translation();
  auto Ja = J.bottomRows<3>();
  fillJacobian(model, data, f.body, p, J.topRows<3>(), &Ja);
}

Vector6d frameJdotV(const Model& model, const Data& data, int frame_id) {
  checkFrame(model, frame_id, "frameJdotV");
  detail::checkData(model, data, "frameJdotV");
  const Frame& f = model.frames[frame_id];
  return classicalBias(data, f.body, f.placement.translation());
}

void pointJacobian(const Model& model, const Data& data, int body, const Eigen::Vector3d& point_in_body,
                   Eigen::Ref<Matrix3Xd> J) {
  checkBody(model, body, "pointJacobian");
  detail::checkData(model, data, "pointJacobian");
  detail::checkSize("pointJacobian", "J columns", J.cols(), model.nv);
  const Eigen::Vector3d p = data.oMb[body] * point_in_body;
  fillJacobian(model, data, body, p, J, static_cast<Matrix3Xd*>(nullptr));
}

Eigen::Vector3d pointJdotV(const Model& model, const Data& data, int body, const Eigen::Vector3d& point_in_body) {
  checkBody(model, body, "pointJdotV");
  detail::checkData(model, data, "pointJdotV");
  return classicalBias(data, body, point_in_body).head<3>();
}

}  // namespace pb::model
