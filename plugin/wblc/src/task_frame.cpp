// Frame tasks: position (3), orientation (3), pose (6), world axes.
#include "pushbench/wblc/task.hpp"

namespace pb::wblc {

namespace pm = pb::model;

TaskFramePosition::TaskFramePosition(std::string name, int frame_id, int nv)
    : PointTask(std::move(name), 3), frame_id_(frame_id), J6_(pm::Matrix6Xd::Zero(6, nv)) {}

void TaskFramePosition::hold(const pm::Model& model, pm::Data& data, const Eigen::VectorXd&) {
  if (hold_from_reset) hold_.pos = pm::framePlacement(model, data, frame_id_).translation();
}

void TaskFramePosition::update(double t, const pm::Model& model, pm::Data& data, const Eigen::VectorXd&,
                               const Eigen::VectorXd& v, TaskState& out) {
  sample(t);
  pm::frameJacobian(model, data, frame_id_, J6_);
  out.J = J6_.topRows(3);
  out.Jdot_v = pm::frameJdotV(model, data, frame_id_).head<3>();
  const Eigen::Vector3d e = ref_.pos - pm::framePlacement(model, data, frame_id_).translation();
  const Eigen::Vector3d pd = out.J * v;
  out.error = e;
  out.xd_ref = ref_.vel;
  const Eigen::Vector3d ve = ref_.vel - pd;
  command(ref_.acc, kp, e, kd, ve, out);
}

void TaskFrameOrientation::update(double t, const pm::Model& model, pm::Data& data, const Eigen::VectorXd&,
                                  const Eigen::VectorXd& v, TaskState& out) {
  sample(t);
  pm::frameJacobian(model, data, frame_id_, J6_);
  out.J = J6_.bottomRows(3);
  out.Jdot_v = pm::frameJdotV(model, data, frame_id_).tail<3>();
  const Eigen::Quaterniond q(pm::framePlacement(model, data, frame_id_).rotation());
  const Eigen::Vector3d e = orientationError(ref_.rot, q);
  const Eigen::Vector3d w = out.J * v;
  out.error = e;
  out.xd_ref = ref_.ang_vel;
  const Eigen::Vector3d we = ref_.ang_vel - w;
  command(ref_.ang_acc, kp, e, kd, we, out);
}

void TaskFramePose::update(double t, const pm::Model& model, pm::Data& data, const Eigen::VectorXd&,
                           const Eigen::VectorXd& v, TaskState& out) {
  sample(t);
  pm::frameJacobian(model, data, frame_id_, J6_);
  out.J = J6_;
  out.Jdot_v = pm::frameJdotV(model, data, frame_id_);
  const Eigen::Isometry3d X = pm::framePlacement(model, data, frame_id_);
  e_.head<3>() = ref_.pos - X.translation();
  e_.tail<3>() = orientationError(ref_.rot, Eigen::Quaterniond(X.rotation()));
  w_.noalias() = J6_ * v;
  out.error = e_;
  out.xd_ref.head(3) = ref_.lin_vel;
  out.xd_ref.tail(3) = ref_.ang_vel;
  pm::Vector6d acc, ve;
  acc << ref_.lin_acc, ref_.ang_acc;
  ve = out.xd_ref - w_;
  command(acc, kp, e_, kd, ve, out);
}

}  // namespace pb::wblc
