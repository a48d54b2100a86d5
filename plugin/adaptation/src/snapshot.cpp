// Model quantities at one control tick (inputs of eqs. 15-28).
#include <pushbench/adaptation/adaptation.hpp>

namespace pb::adaptation {

Snapshot::Snapshot(const model::Model& model, const AdaptationModel& amodel)
    : data(model), q(model.neutral()), v(Eigen::VectorXd::Zero(model.nv)), J_t(6, model.nv) {
  J_t.setZero();
  if (amodel.config.estimate_contacts == Config::Contacts::Dynamics) {
    J_c = Eigen::MatrixXd::Zero(amodel.contact_dim, model.nv);
    J6 = model::Matrix6Xd::Zero(6, model.nv);
  }
}

void evaluateSnapshot(const model::Model& model, const AdaptationModel& amodel, Snapshot& snap,
                      const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v) {
  if (q.size() != model.nq || v.size() != model.nv)
    throw AdaptationError("adaptation: evaluateSnapshot: q or v has the wrong size");
  snap.q = q;
  snap.v = v;
  model::forwardKinematics(model, snap.data, snap.q, snap.v);
  model::crba(model, snap.data, snap.q);
  model::centerOfMass(model, snap.data);
  model::centroidalMomentum(model, snap.data);
  model::centroidalMomentumDerivativeWrtQ(model, snap.data, snap.q, snap.v);
  // J_t at the disturbance point: frame Jacobian, then shift the linear rows
  // to the offset point (v_point = v_frame + omega x d, d = R o).
  const Eigen::Isometry3d oMf = model::framePlacement(model, snap.data, amodel.disturbance_frame_id);
  const Eigen::Vector3d d = oMf.linear() * amodel.disturbance_offset;
  snap.r_t = oMf.translation() + d;
  model::frameJacobian(model, snap.data, amodel.disturbance_frame_id, snap.J_t);
  Eigen::Matrix3d skew_d;
  skew_d << 0, -d.z(), d.y(), d.z(), 0, -d.x(), -d.y(), d.x(), 0;
  snap.J_t.topRows<3>().noalias() -= skew_d * snap.J_t.bottomRows<3>();
  if (amodel.config.estimate_contacts == Config::Contacts::Dynamics) {
    model::nonLinearEffects(model, snap.data, snap.q, snap.v);
    Eigen::Index row = 0;
    for (std::size_t l = 0; l < amodel.contact_frame.size(); ++l) {
      // The frame Jacobian's linear rows are those of its origin, the contact point of a point contact.
      const int rows = amodel.contact_rows[l];
      model::frameJacobian(model, snap.data, amodel.contact_frame[l], snap.J6);
      snap.J_c.middleRows(row, rows) = snap.J6.topRows(rows);
      row += rows;
    }
  }
  snap.valid = true;
}

}  // namespace pb::adaptation
