// The external-wrench estimate F^_t = [f^_t; tau^_t], eqs. (15)-(17).
#include <pushbench/adaptation/adaptation.hpp>

namespace pb::adaptation {

void estimateDisturbance(const AdaptationModel& am, AdaptationData& ad, const Snapshot& prev, const Snapshot& cur,
                         const PlannedContacts& contacts, const Eigen::VectorXd* tau_applied) {
  if (am.config.estimate_contacts == Config::Contacts::Dynamics) {
    if (tau_applied == nullptr)
      throw AdaptationError("adaptation: estimateDisturbance: estimate_contacts dynamics needs the applied torques");
    estimateFromDynamics(am, ad, prev, cur, *tau_applied);
    return;
  }
  const double dt = am.dt;
  const Eigen::Vector3d& p = cur.data.com;
  const Eigen::Vector3d& pP = prev.data.com;
  const Eigen::Vector3d& vP = prev.data.vcom;  // J_CoM(q^P) q_dot^P
  if (am.config.estimate_acceleration == Config::Acceleration::Paper) {
    // (15): exact when positions follow the trapezoidal rule p - p^P = (p_dot^P + p_dot) dt / 2.
    ad.com_velocity = 2.0 * (p - pP) / dt - vP;
  } else {
    // The measured CoM velocity: under semi-implicit Euler (p - p^P = p_dot dt) the velocity
    // difference is the acceleration that acted over the interval, where (15) gives twice it.
    ad.com_velocity = cur.data.vcom;
  }
  ad.com_acceleration = (ad.com_velocity - vP) / dt;
  ad.hdot = (cur.data.h_G.tail<3>() - prev.data.h_G.tail<3>()) / dt;

  // (16): f^_t = M_r (p_ddot - g) - sum f_l*
  Eigen::Vector3d f_hat = am.total_mass * (ad.com_acceleration - am.gravity);
  // (17): moments about the CoM. (h - h^P)/dt is a central difference at the
  // middle of the interval, so the lever arms are taken there too.
  const Eigen::Vector3d c_mid = 0.5 * (p + pP);
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  if (contacts.forces != nullptr) {
    const Eigen::Matrix3Xd& F = *contacts.forces;
    if (contacts.points == nullptr || contacts.points->cols() != F.cols())
      throw AdaptationError("adaptation: estimateDisturbance: contact points and forces differ in count");
    const bool has_torques = contacts.torques != nullptr && contacts.torques->cols() > 0;
    if (has_torques && contacts.torques->cols() != F.cols())
      throw AdaptationError("adaptation: estimateDisturbance: contact torques and forces differ in count");
    for (Eigen::Index l = 0; l < F.cols(); ++l) {
      f_hat -= F.col(l);
      moment += (contacts.points->col(l) - c_mid).cross(F.col(l));
      if (has_torques) moment += contacts.torques->col(l);
    }
  }
  const Eigen::Vector3d r_t = 0.5 * (cur.r_t + prev.r_t) - c_mid;
  ad.F_hat.head<3>() = f_hat;
  ad.F_hat.tail<3>() = ad.hdot - moment - r_t.cross(f_hat);
}

}  // namespace pb::adaptation
