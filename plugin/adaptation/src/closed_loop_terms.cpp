// The joint-space linearisation of the estimated disturbance, eqs. (20)-(28).
#include <pushbench/adaptation/adaptation.hpp>

namespace pb::adaptation {

void linearisationGains(const model::Model& model, const AdaptationModel& am, AdaptationData& ad, const Snapshot& prev,
                        const Eigen::Ref<const Eigen::VectorXd>& q_des) {
  if (q_des.size() != model.nq) throw AdaptationError("adaptation: linearisationGains: q_des has the wrong size");
  // q^d (-) q^P in the tangent space, so the base entries are base-frame
  // increments like every other column of J_CoM, H_G and J_t.
  model::differenceInPlace(model, prev.q, q_des, ad.dq_des);
  // (20): k^f_pi = eta^f (q^d_i - q^P_i), k^f_di = xi^f dt k^f_pi; (24) likewise.
  ad.kp_f = am.eta_f * ad.dq_des;
  ad.kd_f = (am.xi_f * am.dt) * ad.kp_f;
  ad.kp_tau = am.eta_tau * ad.dq_des;
  ad.kd_tau = (am.xi_tau * am.dt) * ad.kp_tau;
}

void closedLoopTerms(const AdaptationModel& am, AdaptationData& ad, const Snapshot& prev) {
  const int nv = am.nv;
  const auto& J_com = prev.data.J_com;                // 3 x nv at q^P
  const auto H_ang = prev.data.H_G.bottomRows<3>();   // angular rows of (23) at (q^P, q_dot^P)
  // r_t relative to the CoM; (25) treats it as constant, taken at q^P like J_t and M.
  const Eigen::Vector3d r = prev.r_t - prev.data.com;
  Eigen::Matrix3d skew_r;
  skew_r << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  for (int i = 0; i < nv; ++i) {
    // (22): K~^f = M_r J_CoM K^f (diagonal K^f scales columns)
    const Eigen::Vector3d mj = am.total_mass * J_com.col(i);
    const Eigen::Vector3d kf_p = mj * ad.kp_f[i];
    const Eigen::Vector3d kf_d = mj * ad.kd_f[i];
    // (25): K~^tau = H_G K^tau - [r_t]x K~^f; (27): force rows on top.
    ad.Ks_p.col(i).head<3>() = kf_p;
    ad.Ks_d.col(i).head<3>() = kf_d;
    ad.Ks_p.col(i).tail<3>() = H_ang.col(i) * ad.kp_tau[i] - skew_r * kf_p;
    ad.Ks_d.col(i).tail<3>() = H_ang.col(i) * ad.kd_tau[i] - skew_r * kf_d;
  }
  // (28): Z = diag( M(q^P)^-1 Sigma_a J_t(q^P)^T K~^s ), Sigma_a = S^T S zeroes
  // the floating-base rows of J_t^T (optional: the reference omitted it).
  ad.JtT = prev.J_t.transpose();
  if (am.config.sigma_a) ad.JtT.topRows<6>().setZero();
  ad.llt.compute(prev.data.M);
  if (ad.llt.info() != Eigen::Success)
    throw AdaptationError("adaptation: closedLoopTerms: mass matrix M(q^P) is not positive definite");
  ad.G = ad.JtT;
  ad.llt.solveInPlace(ad.G);
  // Only the diagonal is needed: z_i = G.row(i) . K~^s.col(i), actuated i.
  for (int j = 0; j < am.nj; ++j) {
    const int i = 6 + j;
    ad.z_p[j] = ad.G.row(i).dot(ad.Ks_p.col(i));
    ad.z_d[j] = ad.G.row(i).dot(ad.Ks_d.col(i));
  }
}

}  // namespace pb::adaptation
