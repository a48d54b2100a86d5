// Centroidal momentum h_G = A_G(q) v about the CoM, world axes (Orin, Goswami
// & Lee 2013, "Centroidal dynamics of a humanoid robot"), its bias Adot_G v,
// and H_G = d(A_G(q) v)/dq at fixed v (paper eq. 23), all O(n).
//
// Everything here is expressed at the CoM point G with world axes, so that
// composite inertias and subtree momenta add up without transforms.
// A_G column of joint j: Y^c_j xi_j, with xi_j = [(p_j - G) x w_j; w_j] the
// unit twist of joint j and Y^c_j the composite inertia of its subtree.
//
// H_G (derivation in docs/model.md): a tangent step along joint k moves the
// subtree of k rigidly by the twist xi_k, which rotates every motion, force
// and inertia of that subtree (d m = xi x m, d f = xi x* f,
// d Y = xi x* Y - Y xi x) and leaves the rest alone. Summing over the subtree:
//   d h_{G0} / dq_k = xi_k x* h_sub(k) - Y^c_k (xi_k x v_parent(k)),
// about the fixed point G0; the moving CoM adds -J_com,k x l to the angular
// rows. For the base (k < 6) v_parent = 0.
#include "spatial.hpp"

namespace pb::model {
namespace {

// Unit twist at G (world axes) of base tangent direction k.
Vector6d baseTwist(const Data& data, const Eigen::Vector3d& G, int k) {
  const Eigen::Matrix3d& R0 = data.oMb[0].linear();
  Vector6d xi;
  if (k < 3) {
    xi.head<3>() = R0.col(k);
    xi.tail<3>().setZero();
  } else {
    xi.tail<3>() = R0.col(k - 3);
    xi.head<3>() = (data.oMb[0].translation() - G).cross(xi.tail<3>());
  }
  return xi;
}

Vector6d jointTwist(const Data& data, const Eigen::Vector3d& G, int body) {
  Vector6d xi;
  xi.tail<3>() = data.axis_world[body];
  xi.head<3>() = (data.oMb[body].translation() - G).cross(xi.tail<3>());
  return xi;
}

}  // namespace

void centroidalMomentum(const Model& model, Data& data) {
  detail::checkData(model, data, "centroidalMomentum");
  const int nb = static_cast<int>(model.parent.size());
  Eigen::Vector3d G = Eigen::Vector3d::Zero();
  for (int i = 0; i < nb; ++i) G.noalias() += model.inertias[i].mass * (data.oMb[i] * model.inertias[i].com);
  G /= model.total_mass;
  data.com = G;

  // Per body, in CoM form (d = c_i - G, I_w = R I_c R^T):
  //   Y_G = {m, m d, I_w + m (|d|^2 1 - d d^T)},  h = [m v_c; d x m v_c + I_w w],
  //   d/dt h at vdot = 0 = [m a_c; d x m a_c + I_w alpha + w x I_w w].
  data.dAG_v.setZero();
  for (int i = 0; i < nb; ++i) {
    const Inertia& in = model.inertias[i];
    const Eigen::Matrix3d R = data.oMb[i].linear();
    const Eigen::Vector3d d = data.oMb[i] * in.com - G;
    const Eigen::Matrix3d Iw = R * in.inertia_com * R.transpose();
    SpatialInertia& Y = data.Y_G[i];
    Y.mass = in.mass;
    Y.h = in.mass * d;
    Y.I = Iw - Y.h * d.transpose();
    Y.I.diagonal().array() += in.mass * d.squaredNorm();

    const Vector6d& vb = data.v_body[i];
    const Vector6d& ab = data.a_bias[i];
    const Eigen::Vector3d vc_b = vb.head<3>() + vb.tail<3>().cross(in.com);
    const Eigen::Vector3d w = R * vb.tail<3>();
    const Eigen::Vector3d vc = R * vc_b;
    const Eigen::Vector3d ac = R * (ab.head<3>() + ab.tail<3>().cross(in.com) + vb.tail<3>().cross(vc_b));
    const Eigen::Vector3d alpha = R * ab.tail<3>();
    data.v_G[i].head<3>() = vc - w.cross(d);
    data.v_G[i].tail<3>() = w;
    const Eigen::Vector3d l = in.mass * vc;
    const Eigen::Vector3d Iw_w = Iw * w;
    data.h_sub[i].head<3>() = l;
    data.h_sub[i].tail<3>() = d.cross(l) + Iw_w;
    const Eigen::Vector3d f = in.mass * ac;
    data.dAG_v.head<3>() += f;
    data.dAG_v.tail<3>() += d.cross(f) + Iw * alpha + w.cross(Iw_w);
  }
  for (int i = nb - 1; i >= 1; --i) {
    SpatialInertia& Yp = data.Y_G[model.parent[i]];
    const SpatialInertia& Yi = data.Y_G[i];
    Yp.mass += Yi.mass;
    Yp.h += Yi.h;
    Yp.I += Yi.I;
    data.h_sub[model.parent[i]] += data.h_sub[i];
  }
  for (int k = 0; k < 6; ++k) data.A_G.col(k) = detail::inertiaTimes(data.Y_G[0], baseTwist(data, G, k));
  for (int i = 1; i < nb; ++i) data.A_G.col(5 + i) = detail::inertiaTimes(data.Y_G[i], jointTwist(data, G, i));
  data.h_G = data.h_sub[0];
  data.centroidal_at = data.fk_count;
}

void centroidalMomentumDerivativeWrtQ(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  detail::ensureKinematics(model, data, q, v);
  if (data.centroidal_at != data.fk_count) centroidalMomentum(model, data);
  const int nb = static_cast<int>(model.parent.size());
  const Eigen::Vector3d& G = data.com;
  const Eigen::Vector3d l = data.h_G.head<3>();
  const double M = model.total_mass;
  for (int k = 0; k < 6; ++k) {
    const Vector6d xi = baseTwist(data, G, k);
    data.H_G.col(k) = detail::crossForce(xi, data.h_sub[0]);
  }
  for (int i = 1; i < nb; ++i) {
    const Vector6d xi = jointTwist(data, G, i);
    data.H_G.col(5 + i) = detail::crossForce(xi, data.h_sub[i]) -
                          detail::inertiaTimes(data.Y_G[i], detail::crossMotion(xi, data.v_G[model.parent[i]]));
  }
  // Moving reference point: k_G = k_{G0} - (G - G0) x l, dG/dq = J_com = A_G(lin rows) / M.
  for (int c = 0; c < model.nv; ++c)
    data.H_G.col(c).tail<3>() -= (data.A_G.col(c).head<3>() / M).cross(l);
}

}  // namespace pb::model
