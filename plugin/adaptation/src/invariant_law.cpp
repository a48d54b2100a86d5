// Laws `invariant` and `coupling`: the paper's linearisation gains (20), (24)
// with the magnitude of the desired joint increment instead of its signed value.
//
// z_i of (28) factors as z_i = k_i [M^-1 J_t^T A]_ii, with A = d F^_t / d q
// per unit k (columns of (22), (25)). Reversing joint i's axis (q_i -> -q_i)
// negates row i of M^-1 J_t^T and column i of A, so [M^-1 J_t^T A]_ii is
// unchanged; the signed k_i = eta (q^d_i - q^P_i) then flips z_i. With
// |q^d_i - q^P_i| every factor is axis-invariant (law `coupling`); law
// `invariant` then takes |z_i| (docs/adaptation.md, "Laws").
#include <pushbench/adaptation/adaptation.hpp>

namespace pb::adaptation {

void invariantLinearisationGains(const model::Model& model, const AdaptationModel& am, AdaptationData& ad,
                                 const Snapshot& prev, const Eigen::Ref<const Eigen::VectorXd>& q_des) {
  if (q_des.size() != model.nq)
    throw AdaptationError("adaptation: invariantLinearisationGains: q_des has the wrong size");
  model::differenceInPlace(model, prev.q, q_des, ad.dq_des);
  ad.kp_f = am.eta_f * ad.dq_des.cwiseAbs();
  ad.kd_f = (am.xi_f * am.dt) * ad.kp_f;
  ad.kp_tau = am.eta_tau * ad.dq_des.cwiseAbs();
  ad.kd_tau = (am.xi_tau * am.dt) * ad.kp_tau;
}

}  // namespace pb::adaptation
