// Algorithm 1 of the paper: estimate, linearise, adapt.
#include <algorithm>
#include <pushbench/adaptation/adaptation.hpp>

namespace pb::adaptation {

void adaptGains(const model::Model& model, const AdaptationModel& am, AdaptationData& ad, const Snapshot& prev,
                const Snapshot& cur, const Eigen::Ref<const Eigen::VectorXd>& q_des, const PlannedContacts& contacts,
                const Eigen::Ref<const Eigen::VectorXd>& kp, const Eigen::Ref<const Eigen::VectorXd>& kd,
                const Eigen::Ref<const Eigen::VectorXd>& kp_h_nominal,
                const Eigen::Ref<const Eigen::VectorXd>& kd_h_nominal, const Eigen::VectorXd* tau_applied) {
  if (prev.valid && cur.valid) {
    estimateDisturbance(am, ad, prev, cur, contacts, tau_applied);
    ad.F_hat_filtered = ad.estimate_filter.push(ad.F_hat);
    switch (am.config.law) {
      case Config::Law::Paper:
        linearisationGains(model, am, ad, prev, q_des);
        closedLoopTerms(am, ad, prev);
        break;
      case Config::Law::Invariant:
        invariantLinearisationGains(model, am, ad, prev, q_des);
        closedLoopTerms(am, ad, prev);
        // The sign fixed by construction: the coupling is always read as destabilising.
        ad.z_p = ad.z_p.cwiseAbs();
        ad.z_d = ad.z_d.cwiseAbs();
        break;
      case Config::Law::Coupling:
        invariantLinearisationGains(model, am, ad, prev, q_des);
        closedLoopTerms(am, ad, prev);
        break;
      case Config::Law::Stiffness:
        stiffnessTerms(am, ad, prev);
        break;
    }
    if (!am.config.z_terms) {
      ad.z_p.setZero();
      ad.z_d.setZero();
    }
    if (!ad.F_hat.allFinite() || !ad.z_p.allFinite() || !ad.z_d.allFinite())
      throw AdaptationError("adaptation: adaptGains: non-finite estimate (check the state and the planned forces)");
  } else {
    // First tick: no previous sample, so no estimate and no z terms yet.
    ad.F_hat.setZero();
    ad.z_p.setZero();
    ad.z_d.setZero();
  }
  if (am.z_filter_length > 1) {
    ad.zz.head(am.nj) = ad.z_p;
    ad.zz.tail(am.nj) = ad.z_d;
    const Eigen::VectorXd& m = ad.z_filter.push(ad.zz);
    ad.z_p_used = m.head(am.nj);
    ad.z_d_used = m.tail(am.nj);
  } else {
    ad.z_p_used = ad.z_p;
    ad.z_d_used = ad.z_d;
  }
  if (am.config.support_weight) {
    // The rigid-support linearisation holds in proportion to the support's margin, joint by
    // joint (ad.joint_support); updateGains blends the damping target with the same weights.
    if (am.config.support_scope == Config::SupportScope::Foot) {
      // Each joint's loop rests on the foot its chain ends at, as far as that foot carries load
      // (relative to the most loaded foot), and on the whole support the rest of the way; a
      // joint above several feet rests on the whole support. Continuous as a foot unloads.
      // A foot load at the QP's rounding level (a plan under zero caps is +-1e-14 N) is no load:
      // its balance would be a ratio of rounding errors.
      ad.support_weight = supportWeight(am, contacts, &ad.foot_balanced, &ad.foot_load);
      const double no_load = 1e-9 * am.total_mass * am.gravity.norm();
      double most = 0.0;
      for (int f = 0; f < ad.foot_load.size(); ++f) {
        if (ad.foot_load[f] <= no_load) ad.foot_load[f] = ad.foot_balanced[f] = 0.0;
        most = std::max(most, ad.foot_load[f]);
      }
      for (int j = 0; j < am.nj; ++j) {
        const int foot = am.joint_foot[static_cast<std::size_t>(j)];
        ad.joint_support[j] = foot >= 0 && most > 0.0
                                  ? ad.foot_balanced[foot] / most + (1.0 - ad.foot_load[foot] / most) * ad.support_weight
                                  : ad.support_weight;
      }
    } else {
      ad.support_weight = supportWeight(am, contacts);
      ad.joint_support.setConstant(ad.support_weight);
    }
    ad.z_p_used.array() *= ad.joint_support.array();
    ad.z_d_used.array() *= ad.joint_support.array();
  } else {
    ad.support_weight = 1.0;
  }
  updateGains(am, ad, kp, kd, kp_h_nominal, kd_h_nominal);
  ++ad.ticks;
}

}  // namespace pb::adaptation
