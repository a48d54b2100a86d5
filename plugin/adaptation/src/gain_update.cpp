// The gain update of eq. (35) and Conditions 1-3 (Section 3.2, Algorithm 1).
#include <algorithm>
#include <cmath>
#include <pushbench/adaptation/adaptation.hpp>

namespace pb::adaptation {

void updateGains(const AdaptationModel& am, AdaptationData& ad, const Eigen::Ref<const Eigen::VectorXd>& kp,
                 const Eigen::Ref<const Eigen::VectorXd>& kd, const Eigen::Ref<const Eigen::VectorXd>& kp_h_nom,
                 const Eigen::Ref<const Eigen::VectorXd>& kd_h_nom) {
  const int nj = am.nj;
  if (kp.size() != nj || kd.size() != nj || kp_h_nom.size() != nj || kd_h_nom.size() != nj)
    throw AdaptationError("adaptation: updateGains: gain vectors must have one entry per actuated joint");
  const Config& c = am.config;
  // k^ = k + k^h (joint level + QP, (11)), from the nominal QP gains every tick.
  ad.kp_hat = kp + kp_h_nom;
  ad.kd_hat = kd + kd_h_nom;
  const auto& zp = ad.z_p_used;
  const auto& zd = ad.z_d_used;
  // Condition 1 (the usable reading of (33)): the unadapted loop is stable.
  ad.condition1 = (ad.kp_hat - zp).sum() > 0.0 && (ad.kd_hat - zd).sum() > 0.0;
  bool clamped = false;
  for (int j = 0; j < nj; ++j) {
    // (35): k^_p + eps_p - z_p = (W_n^d)^2, k^_d + eps_d - z_d = 2 zeta^d W_n^d.
    const double wn2 = c.wn_squared > 0.0 ? c.wn_squared : std::max(ad.kp_hat[j], 0.0);
    ad.eps_p_raw[j] = wn2 + zp[j] - ad.kp_hat[j];
    // Condition 3: bounded adaptation.
    ad.eps_p[j] = std::clamp(ad.eps_p_raw[j], c.eps_p_min, c.eps_p_max);
    // The damping target follows the stiffness (35) asks for (= (W_n^d)^2), or, with
    // clamp_inside_sqrt, the one the clamped eps_p delivers; that one can be negative
    // when z_p exceeds k^_p + eps_p_max, and then asks for no damping, not a NaN.
    const double eps_p_in = c.clamp_inside_sqrt ? ad.eps_p[j] : ad.eps_p_raw[j];
    const double stiffness = std::max(ad.kp_hat[j] + eps_p_in - zp[j], 0.0);
    // damping_ratio `nominal` (stored as 0): zeta^d is the joint's own nominal ratio
    // k^_d / (2 sqrt(k^_p)), so 2 zeta^d sqrt(stiffness) = k^_d sqrt(stiffness / k^_p): with
    // (W_n^d)^2 = k^_p the update only cancels z (eps = z) and z = 0 leaves the nominal gains.
    const double nominal = ad.kp_hat[j] > 0.0 ? ad.kd_hat[j] * std::sqrt(stiffness / ad.kp_hat[j]) : ad.kd_hat[j];
    double damping = c.damping_ratio > 0.0 ? 2.0 * c.damping_ratio * std::sqrt(stiffness) : nominal;
    // support_weight: the target ratio moves from the nominal one (w = 0) to zeta^d (w = 1).
    if (c.support_weight) damping = ad.joint_support[j] * damping + (1.0 - ad.joint_support[j]) * nominal;
    ad.eps_d_raw[j] = damping + zd[j] - ad.kd_hat[j];
    if (am.eps_d_mask[j] == 0.0) {
      ad.eps_d[j] = 0.0;
    } else {
      ad.eps_d[j] = std::clamp(ad.eps_d_raw[j], c.eps_d_min, c.eps_d_max);
      clamped = clamped || ad.eps_d[j] != ad.eps_d_raw[j];
    }
    clamped = clamped || ad.eps_p[j] != ad.eps_p_raw[j];
  }
  ad.condition3 = !clamped;
  // Condition 2: the adapted loop (with the clamped eps) is stable.
  ad.condition2 = (ad.kp_hat + ad.eps_p - zp).sum() > 0.0 && (ad.kd_hat + ad.eps_d - zd).sum() > 0.0;
  ad.applied = (!c.gate_condition1 || ad.condition1) && (!c.gate_condition2 || ad.condition2) &&
               (!c.gate_condition3 || ad.condition3);
  if (ad.applied) {
    ad.kp_h = kp_h_nom + ad.eps_p;
    ad.kd_h = kd_h_nom + ad.eps_d;
  } else {
    ad.kp_h = kp_h_nom;
    ad.kd_h = kd_h_nom;
  }
}

}  // namespace pb::adaptation
