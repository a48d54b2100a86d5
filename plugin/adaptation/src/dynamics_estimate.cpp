// Option `estimate_contacts: dynamics`: the contact wrenches and the push that the
// full rigid-body dynamics, eq. (1) with the external wrench J_t^T F_t added, require
// for the motion measured over the last interval and the torques actually applied
// (docs/adaptation.md, "Estimate").
//
// Why: (16)-(17) subtract the contact wrenches the QP *planned*; the world's contact
// wrenches differ from the plan (the QP's contact-acceleration slack, compliant
// contacts), and the difference reads as a push. The joint torques are the
// controller's own output and every joint row of (1) sees the contact wrenches of
// the limbs below it, so the wrenches that really acted follow from the dynamics
// without a force sensor; the floating-base rows then give the push.
#include <pushbench/adaptation/adaptation.hpp>

namespace pb::adaptation {

void estimateFromDynamics(const AdaptationModel& am, AdaptationData& ad, const Snapshot& prev, const Snapshot& cur,
                          const Eigen::VectorXd& tau_applied) {
  if (tau_applied.size() != am.nj)
    throw AdaptationError("adaptation: estimateFromDynamics: the applied torques need one entry per actuated joint");
  const int nc = am.contact_dim;
  // q_ddot over the interval: exact for semi-implicit Euler (v = v^P + dt q_ddot).
  ad.qdd = (cur.v - prev.v) / am.dt;
  // M q_ddot + b - S^T tau: the generalized force the contacts and the push supplied.
  ad.residual.noalias() = prev.data.M * ad.qdd;
  ad.residual += prev.data.b;
  ad.residual.tail(am.nj) -= tau_applied;
  // [J_c; J_t] [F_c; F_t] in least squares: (J J^T + lambda I) x = J residual.
  ad.J_stack.topRows(nc) = prev.J_c;
  ad.J_stack.bottomRows<6>() = prev.J_t;
  ad.normal_matrix.noalias() = ad.J_stack * ad.J_stack.transpose();
  ad.normal_matrix.diagonal().array() += am.config.estimate_regularisation;
  ad.wrenches.noalias() = ad.J_stack * ad.residual;
  ad.llt_wrench.compute(ad.normal_matrix);
  ad.llt_wrench.solveInPlace(ad.wrenches);
  ad.contact_wrench = ad.wrenches.head(nc);
  ad.F_hat = ad.wrenches.tail<6>();
  ad.com_acceleration = (cur.data.vcom - prev.data.vcom) / am.dt;
  ad.com_velocity = cur.data.vcom;
  ad.hdot = (cur.data.h_G.tail<3>() - prev.data.h_G.tail<3>()) / am.dt;
}

}  // namespace pb::adaptation
