// Joint posture task.
#include "pushbench/wblc/task.hpp"

namespace pb::wblc {

TaskJointPosture::TaskJointPosture(std::string name, int nj) : Task(std::move(name), nj) {
  kp.setZero(nj);
  kd.setZero(nj);
  ref_pos.setZero(nj);
  ref_vel.setZero(nj);
  ref_acc.setZero(nj);
  given.assign(static_cast<std::size_t>(nj), 0);
  e_.setZero(nj);
  ve_.setZero(nj);
}

void TaskJointPosture::hold(const pb::model::Model&, pb::model::Data&, const Eigen::VectorXd& q) {
  const int nj = dim();
  for (int j = 0; j < nj; ++j)
    if (!given[static_cast<std::size_t>(j)]) ref_pos[j] = q[7 + j];
}

void TaskJointPosture::setReference(const Eigen::VectorXd& pos, const Eigen::VectorXd& vel, const Eigen::VectorXd& acc) {
  ref_pos = pos;
  ref_vel = vel;
  ref_acc = acc;
}

void TaskJointPosture::update(double, const pb::model::Model&, pb::model::Data&, const Eigen::VectorXd& q,
                              const Eigen::VectorXd& v, TaskState& out) {
  const int nj = dim();
  out.J.leftCols(6).setZero();
  out.J.rightCols(nj).setIdentity();
  out.Jdot_v.setZero();
  e_ = ref_pos - q.tail(nj);
  out.error = e_;
  out.xd_ref = ref_vel;
  ve_ = ref_vel - v.tail(nj);
  command(ref_acc, kp, e_, kd, ve_, out);
}

}  // namespace pb::wblc
