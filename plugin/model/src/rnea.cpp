// Recursive Newton-Euler inverse dynamics (Featherstone 2008, sec. 5.3,
// table 5.1), floating base with the gravity trick a_0 = a_base - [R^T g; 0].
// nonLinearEffects = RNEA(q, v, 0), computeGravity = RNEA(q, 0, 0). O(n).
#include "spatial.hpp"

namespace pb::model {
namespace {

// v == nullptr: zero velocity; a == nullptr: zero acceleration.
void rneaImpl(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd* v,
              const Eigen::VectorXd* a, Eigen::VectorXd& out) {
  if (v)
    detail::ensureKinematics(model, data, q, *v);
  else
    detail::ensurePoses(model, data, q);
  const int nb = static_cast<int>(model.parent.size());

  // delta_i: the part of a_i driven by the base acceleration, gravity and qdd;
  // the velocity-product part is data.a_bias (from forwardKinematics).
  std::vector<Vector6d>& delta = data.scratch6;
  delta[0].head<3>() = -data.oMb[0].linear().transpose() * model.gravity;
  delta[0].tail<3>().setZero();
  if (a) delta[0] += a->head<6>();
  for (int i = 1; i < nb; ++i) {
    delta[i] = detail::motionToChild(data.liMi[i], delta[model.parent[i]]);
    if (a) delta[i].tail<3>() += model.joint_axis[i] * (*a)[5 + i];
  }
  for (int i = 0; i < nb; ++i) {
    const SpatialInertia Y = detail::fromBodyInertia(model.inertias[i]);
    if (v) {
      const Vector6d acc = delta[i] + data.a_bias[i];
      data.f[i] = detail::inertiaTimes(Y, acc) + detail::crossForce(data.v_body[i], detail::inertiaTimes(Y, data.v_body[i]));
    } else {
      data.f[i] = detail::inertiaTimes(Y, delta[i]);
    }
  }
  for (int i = nb - 1; i >= 1; --i) {
    out[5 + i] = model.joint_axis[i].dot(data.f[i].tail<3>());
    data.f[model.parent[i]] += detail::forceToParent(data.liMi[i], data.f[i]);
  }
  out.head<6>() = data.f[0];
}

}  // namespace

const Eigen::VectorXd& rnea(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                            const Eigen::VectorXd& a) {
  detail::checkSize("rnea", "a", a.size(), model.nv);
  rneaImpl(model, data, q, &v, &a, data.tau);
  return data.tau;
}

const Eigen::VectorXd& nonLinearEffects(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  rneaImpl(model, data, q, &v, nullptr, data.b);
  return data.b;
}

const Eigen::VectorXd& computeGravity(const Model& model, Data& data, const Eigen::VectorXd& q) {
  rneaImpl(model, data, q, nullptr, nullptr, data.g);
  return data.g;
}

}  // namespace pb::model
