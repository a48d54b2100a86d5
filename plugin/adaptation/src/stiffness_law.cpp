// Law `stiffness`: the disturbance as a world-frame spring at the CoM, mapped
// to each joint by the diagonal of a congruence.
//
// The estimated horizontal push f_h (world x, y of the filtered F^_t) is read
// as a destabilising spring that would deflect the CoM by `stiffness_length`
// along its own direction: K_w = |f_h| / l u u^T, u = f_h / |f_h|. Joint i,
// moving alone (the decoupling of (34)) with inertia M_ii, sees it as
//   z_pi = [J_CoM^T K_w J_CoM]_ii / M_ii = (|f_h| / l) (u^T J_CoM,i)^2 / M_ii >= 0,
// z_di = xi dt z_pi as in (20). K_w is a world tensor and column i of J_CoM
// enters squared, so nothing depends on how a joint coordinate is signed, and
// a mirrored push gives the mirrored gains (docs/adaptation.md, "Laws").
#include <cmath>
#include <pushbench/adaptation/adaptation.hpp>

namespace pb::adaptation {

void stiffnessTerms(const AdaptationModel& am, AdaptationData& ad, const Snapshot& prev) {
  const Eigen::Vector3d f_h(ad.F_hat_filtered[0], ad.F_hat_filtered[1], 0.0);
  const double norm = f_h.norm();
  // Logged for inspection: K~^s_p = [K_w J_CoM; 0] (a pure force at the CoM).
  ad.Ks_p.setZero();
  ad.Ks_d.setZero();
  ad.z_p.setZero();
  ad.z_d.setZero();
  if (!(norm > 0.0)) return;  // no push, no stiffness (z -> 0 continuously as f_h -> 0)
  const Eigen::Vector3d u = f_h / norm;
  const double k_s = norm / am.config.stiffness_length;  // [N/m]
  const auto& J_com = prev.data.J_com;
  const double kd_per_kp = am.xi_f * am.dt;
  for (int i = 0; i < am.nv; ++i) {
    const double s = u.dot(J_com.col(i));  // CoM motion along the push per unit q_i
    ad.Ks_p.col(i).head<3>() = (k_s * s) * u;
    ad.Ks_d.col(i).head<3>() = (kd_per_kp * k_s * s) * u;
    if (i < 6) continue;
    ad.z_p[i - 6] = k_s * s * s / prev.data.M(i, i);
    ad.z_d[i - 6] = kd_per_kp * ad.z_p[i - 6];
  }
}

}  // namespace pb::adaptation
