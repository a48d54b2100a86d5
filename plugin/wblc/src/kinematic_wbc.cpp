// Hierarchical IK, eqs. (3)-(4).
#include "pushbench/wblc/kinematic_wbc.hpp"

namespace pb::wblc {

void TaskState::resize(int d, int nv) {
  dim = d;
  J.setZero(d, nv);
  Jdot_v.setZero(d);
  error.setZero(d);
  xd_ref.setZero(d);
  xdd_cmd.setZero(d);
}

void KinematicWbc::resize(int nv, int contact_rows, const std::vector<int>& task_dims) {
  nv_ = nv;
  dq.setZero(nv);
  qd_des.setZero(nv);
  qdd_des.setZero(nv);
  pinv_c_.resize(contact_rows, nv);
  N_.setZero(nv, nv);
  pinv_.clear();
  JN_.clear();
  JN_pinv_.clear();
  rhs_.clear();
  for (int d : task_dims) {
    pinv_.emplace_back(d, nv);
    JN_.emplace_back(Eigen::MatrixXd::Zero(d, nv));
    JN_pinv_.emplace_back(Eigen::MatrixXd::Zero(nv, d));
    rhs_.emplace_back(Eigen::VectorXd::Zero(d));
  }
}

void KinematicWbc::solve(const Eigen::Ref<const Eigen::MatrixXd>& Jc, const std::vector<TaskState>& tasks, double threshold) {
  // N_0: contact null space.
  if (Jc.rows() > 0)
    contact_rank = pinv_c_.nullSpaceProjector(Jc, threshold, N_);
  else
    N_.setIdentity();
  dq.setZero();
  qd_des.setZero();
  qdd_des.setZero();
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    const TaskState& t = tasks[k];
    Eigen::MatrixXd& JN = JN_[k];
    Eigen::MatrixXd& JNp = JN_pinv_[k];
    Eigen::VectorXd& rhs = rhs_[k];
    JN.noalias() = t.J * N_;
    // Rank 0 (the task lies in the span of those above): J_{k|k-1}^+ = 0 exactly, the task
    // changes nothing.
    if (pinv_[k].compute(JN, threshold, JNp) == 0) continue;
    // (3): position increment
    rhs = t.error;
    rhs.noalias() -= t.J * dq;
    dq.noalias() += JNp * rhs;
    // (4): velocity
    rhs = t.xd_ref;
    rhs.noalias() -= t.J * qd_des;
    qd_des.noalias() += JNp * rhs;
    // (4): acceleration
    rhs = t.xdd_cmd - t.Jdot_v;
    rhs.noalias() -= t.J * qdd_des;
    qdd_des.noalias() += JNp * rhs;
    // (3): null space of the tasks so far
    N_.noalias() -= JNp * JN;
  }
}

}  // namespace pb::wblc
