// Option `support_weight`: how far the planned contact forces are from an edge
// of each foot's support.
//
// (28)-(34) linearise the disturbance's effect on each joint as if the feet
// were a rigid base. That holds while every contact of a foot carries load:
// once one contact unloads, the centre of pressure sits on the foot's edge and
// the foot can only rotate about it, so a tracking error is the support giving
// way, not a disturbance to stiffen against. For a foot of n point contacts
// with normal forces f_1..f_n, n min_l f_l / sum_l f_l is 1 when the load is
// shared equally and 0 when a contact is unloaded; for a two-point line foot it
// is exactly 1 - |CoP - middle| / (half length). Feet are weighted by their
// load, so an unloaded (swing) foot counts for nothing:
//   w = sum_feet n_foot min_{l in foot} f_n,l / sum_l f_n,l.
// Only normal-force magnitudes enter: w is unchanged by joint conventions and
// by a mirror that swaps the feet (docs/adaptation.md, "Support weight").
//
// The planned loads are the QP's plan for a foot that it takes to be flat; a foot
// already turning about its heel still gets a plan with load on its toe. With
// support_lift, a contact higher than support_lift above the lowest contact of its
// foot counts as unloaded in the foot's balance ("Grounded contacts"): the contact
// heights are measured, not planned. Heights along each contact's normal are
// unchanged by joint conventions and by the mirror.
#include <algorithm>
#include <pushbench/adaptation/adaptation.hpp>

namespace pb::adaptation {

double supportWeight(const AdaptationModel& am, const PlannedContacts& contacts, Eigen::VectorXd* foot_balanced,
                     Eigen::VectorXd* foot_load) {
  const int nfeet = static_cast<int>(am.foot_size.size());
  const bool per_foot = foot_balanced != nullptr && foot_load != nullptr;
  if ((foot_balanced != nullptr) != (foot_load != nullptr) ||
      (per_foot && (foot_balanced->size() != nfeet || foot_load->size() != nfeet)))
    throw AdaptationError("adaptation: supportWeight: foot_balanced and foot_load need one entry per foot each");
  if (per_foot) foot_balanced->setZero(), foot_load->setZero();
  if (contacts.forces == nullptr) return 0.0;  // no plan yet: no support known
  const Eigen::Matrix3Xd& f = *contacts.forces;
  const int nc = static_cast<int>(am.contact_foot.size());
  if (f.cols() != nc)
    throw AdaptationError("adaptation: supportWeight: planned forces do not match the support contacts");
  double total = 0.0, balanced = 0.0;
  for (int l = 0; l < nc; ++l) total += std::max(am.contact_normal.col(l).dot(f.col(l)), 0.0);
  if (!(total > 0.0)) return 0.0;
  const double lift = am.config.support_lift;
  if (lift > 0.0 && (contacts.points == nullptr || contacts.points->cols() != nc))
    throw AdaptationError("adaptation: supportWeight: support_lift needs the contact points");
  for (int foot = 0; foot < nfeet; ++foot) {
    double least = 0.0, load = 0.0;
    bool first = true;
    for (int l = 0; l < nc; ++l) {
      if (am.contact_foot[static_cast<std::size_t>(l)] != foot) continue;
      double fn = std::max(am.contact_normal.col(l).dot(f.col(l)), 0.0);
      load += fn;
      if (lift > 0.0) {
        // Height of contact l above the lowest contact of its foot, along its own normal.
        const Eigen::Vector3d n = am.contact_normal.col(l);
        const double own = n.dot(contacts.points->col(l));
        double lowest = own;
        for (int m = 0; m < nc; ++m)
          if (am.contact_foot[static_cast<std::size_t>(m)] == foot) lowest = std::min(lowest, n.dot(contacts.points->col(m)));
        fn *= std::max(0.0, 1.0 - (own - lowest) / lift);
      }
      least = first ? fn : std::min(least, fn);
      first = false;
    }
    balanced += am.foot_size[static_cast<std::size_t>(foot)] * least;
    if (per_foot) {
      (*foot_balanced)[foot] = am.foot_size[static_cast<std::size_t>(foot)] * least;
      (*foot_load)[foot] = load;
    }
  }
  return std::clamp(balanced / total, 0.0, 1.0);
}

}  // namespace pb::adaptation
