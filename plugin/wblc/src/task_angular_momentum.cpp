// Centroidal angular momentum task.
#include "pushbench/wblc/task.hpp"

namespace pb::wblc {

void TaskAngularMomentum::update(double, const pb::model::Model& model, pb::model::Data& data, const Eigen::VectorXd&,
                                 const Eigen::VectorXd&, TaskState& out) {
  pb::model::centroidalMomentum(model, data);
  out.J = data.A_G.bottomRows(3);
  out.Jdot_v = data.dAG_v.tail<3>();
  out.error.setZero();
  out.xd_ref = ref_momentum;
  // A momentum task has no position level: its feedback is the momentum error alone.
  const Eigen::Vector3d ve = ref_momentum - data.h_G.tail<3>();
  out.xdd_cmd = ref_rate;
  if (feedback) out.xdd_cmd += kd.cwiseProduct(ve);
}

}  // namespace pb::wblc
