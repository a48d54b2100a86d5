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
//
// A surface contact (a sole rectangle with a planned wrench) is a foot of its own: its
// balance is its normal force times the CoP's margin inside the rectangle, the surface
// form of the same quantity (1 at the centre, 0 on an edge).
#include <algorithm>
#include <cmath>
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
  const bool surfaces = std::any_of(am.contact_spec.begin(), am.contact_spec.end(), [](const SupportContact& c) { return c.surface; });
  if (surfaces && (contacts.torques == nullptr || contacts.torques->cols() != nc || contacts.rotations == nullptr ||
                   static_cast<int>(contacts.rotations->size()) != nc))
    throw AdaptationError("adaptation: supportWeight: a surface contact needs the planned couples and the contact rotations");
  // Normal load of contact l: along its normal; a surface's along its frame's z axis.
  auto normalLoad = [&](int l) {
    const Eigen::Vector3d n = am.contact_spec[static_cast<std::size_t>(l)].surface
                                  ? Eigen::Vector3d((*contacts.rotations)[static_cast<std::size_t>(l)].col(2))
                                  : Eigen::Vector3d(am.contact_normal.col(l));
    return std::max(n.dot(f.col(l)), 0.0);
  };
  double total = 0.0, balanced = 0.0;
  for (int l = 0; l < nc; ++l) total += normalLoad(l);
  if (!(total > 0.0)) return 0.0;
  const double lift = am.config.support_lift;
  if (lift > 0.0 && (contacts.points == nullptr || contacts.points->cols() != nc))
    throw AdaptationError("adaptation: supportWeight: support_lift needs the contact points");
  for (int foot = 0; foot < nfeet; ++foot) {
    double least = 0.0, load = 0.0;
    bool first = true;
    for (int l = 0; l < nc; ++l) {
      if (am.contact_foot[static_cast<std::size_t>(l)] != foot) continue;
      double fn = normalLoad(l);
      load += fn;
      const SupportContact& spec = am.contact_spec[static_cast<std::size_t>(l)];
      if (spec.surface) {
        if (fn > 0.0) {
          // The planned CoP (u, v) on the sole's plane z = c_z of the contact frame: there the
          // couple is p x f + tau_z e_z.
          const Eigen::Matrix3d& R = (*contacts.rotations)[static_cast<std::size_t>(l)];
          const Eigen::Vector3d fl = R.transpose() * f.col(l), ml = R.transpose() * contacts.torques->col(l);
          const Eigen::Vector3d& c = spec.center;
          const double u = (c.z() * fl.x() - ml.y()) / fl.z(), v = (ml.x() + c.z() * fl.y()) / fl.z();
          fn *= std::clamp(std::min(1.0 - std::abs(u - c.x()) / spec.half_length,
                                    1.0 - std::abs(v - c.y()) / spec.half_width), 0.0, 1.0);
        }
        least = fn;  // one contact per surface foot (foot_size 1)
        first = false;
        continue;
      }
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
