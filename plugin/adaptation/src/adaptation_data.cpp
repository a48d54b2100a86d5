// Workspace of the adaptation, sized once.
#include <pushbench/adaptation/adaptation.hpp>

namespace pb::adaptation {

AdaptationData::AdaptationData(const AdaptationModel& am)
    : dq_des(Eigen::VectorXd::Zero(am.nv)),
      kp_f(Eigen::VectorXd::Zero(am.nv)),
      kd_f(Eigen::VectorXd::Zero(am.nv)),
      kp_tau(Eigen::VectorXd::Zero(am.nv)),
      kd_tau(Eigen::VectorXd::Zero(am.nv)),
      Ks_p(model::Matrix6Xd::Zero(6, am.nv)),
      Ks_d(model::Matrix6Xd::Zero(6, am.nv)),
      G(Eigen::MatrixXd::Zero(am.nv, 6)),
      z_p(Eigen::VectorXd::Zero(am.nj)),
      z_d(Eigen::VectorXd::Zero(am.nj)),
      z_p_used(Eigen::VectorXd::Zero(am.nj)),
      z_d_used(Eigen::VectorXd::Zero(am.nj)),
      kp_hat(Eigen::VectorXd::Zero(am.nj)),
      kd_hat(Eigen::VectorXd::Zero(am.nj)),
      eps_p_raw(Eigen::VectorXd::Zero(am.nj)),
      eps_d_raw(Eigen::VectorXd::Zero(am.nj)),
      eps_p(Eigen::VectorXd::Zero(am.nj)),
      eps_d(Eigen::VectorXd::Zero(am.nj)),
      kp_h(Eigen::VectorXd::Zero(am.nj)),
      kd_h(Eigen::VectorXd::Zero(am.nj)),
      llt(am.nv),
      JtT(Eigen::MatrixXd::Zero(am.nv, 6)),
      estimate_filter(6, am.estimate_filter_length),
      z_filter(2 * am.nj, am.z_filter_length),
      zz(Eigen::VectorXd::Zero(2 * am.nj)) {
  if (am.config.estimate_contacts == Config::Contacts::Dynamics) {
    const int m = am.contact_dim + 6;
    contact_wrench = Eigen::VectorXd::Zero(am.contact_dim);
    qdd = Eigen::VectorXd::Zero(am.nv);
    residual = Eigen::VectorXd::Zero(am.nv);
    J_stack = Eigen::MatrixXd::Zero(m, am.nv);
    normal_matrix = Eigen::MatrixXd::Identity(m, m);
    wrenches = Eigen::VectorXd::Zero(m);
    llt_wrench.compute(normal_matrix);  // sizes the factorisation's storage
  }
  foot_balanced = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(am.foot_size.size()));
  foot_load = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(am.foot_size.size()));
  joint_support = Eigen::VectorXd::Ones(am.nj);
  // Size the factorisation's storage now so that compute() never allocates.
  llt.compute(Eigen::MatrixXd::Identity(am.nv, am.nv));
}

void AdaptationData::reset() {
  com_velocity.setZero();
  com_acceleration.setZero();
  hdot.setZero();
  F_hat.setZero();
  F_hat_filtered.setZero();
  contact_wrench.setZero();
  z_p.setZero();
  z_d.setZero();
  z_p_used.setZero();
  z_d_used.setZero();
  eps_p.setZero();
  eps_d.setZero();
  condition1 = condition2 = condition3 = applied = false;
  support_weight = 1.0;
  foot_balanced.setZero();
  foot_load.setZero();
  joint_support.setOnes();
  ticks = 0;
  estimate_filter.reset();
  z_filter.reset();
}

}  // namespace pb::adaptation
