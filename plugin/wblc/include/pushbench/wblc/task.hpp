// WBLC tasks as small classes (TSID's shape). A task is handed its reference
// (a sample of a reference object, trajectory.hpp) each tick and returns, in
// a TaskState (kinematic_wbc.hpp), its Jacobian J [dim x nv], Jdot v, the
// position error e = x_ref - x, the reference velocity and the commanded
// acceleration
//   xdd_cmd = xdd_ref + kp e + kd (xd_ref - xd)
// whose feedback part (kp e + kd (xd_ref - xd), eq. 4's task-space PD) is one
// separate term, on by default and switched by `feedback`.
//
// Preconditions of update(): pb::model forwardKinematics(q, v) and
// centerOfMass() have run on `data` at this (q, v). Nothing allocates after
// construction. Every kind is listed once in taskKinds() (task.cpp), which
// the config parser and the factory both read.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "pushbench/model/model.hpp"
#include "pushbench/wblc/config.hpp"
#include "pushbench/wblc/kinematic_wbc.hpp"
#include "pushbench/wblc/trajectory.hpp"

namespace pb::wblc {

class Task {
 public:
  Task(std::string name, int dim) : name_(std::move(name)), dim_(dim) {}
  virtual ~Task() = default;
  const std::string& name() const { return name_; }
  int dim() const { return dim_; }

  // At reset: capture the hold references that the config does not give
  // (frame pose, joints, CoM at this state).
  virtual void hold(const pb::model::Model& model, pb::model::Data& data, const Eigen::VectorXd& q) = 0;
  // Sample the reference source at t and fill `out` (sized dim x nv).
  virtual void update(double t, const pb::model::Model& model, pb::model::Data& data, const Eigen::VectorXd& q,
                      const Eigen::VectorXd& v, TaskState& out) = 0;

  // Kinematic-level task feedback in xdd_cmd (false: xdd_cmd = xdd_ref).
  bool feedback = true;

 protected:
  // out.xdd_cmd = acc_ref, plus kp e + kd vel_error when feedback is on: the
  // one place the task-space PD enters.
  template <class A, class K, class E, class V>
  void command(const A& acc_ref, const K& kp, const E& e, const K& kd, const V& vel_error, TaskState& out) const {
    out.xdd_cmd = acc_ref;
    if (feedback) {
      out.xdd_cmd += kp.cwiseProduct(e);
      out.xdd_cmd += kd.cwiseProduct(vel_error);
    }
  }

 private:
  std::string name_;
  int dim_;
};

// Orientation error log(R_ref R^T) as a rotation vector in world axes.
Eigen::Vector3d orientationError(const Eigen::Quaterniond& ref, const Eigen::Quaterniond& now);

// Tasks on a point trajectory (CoM, frame origin): follow a PointReference.
class PointTask : public Task {
 public:
  using Task::Task;
  // Follow `source` (not owned; nullptr = the task's hold reference) from the next update on.
  void setSource(const PointReference* source) { source_ = source; }
  const PointReference* source() const { return source_; }
  const PointSample& reference() const { return ref_; }
  HoldReference& holdReference() { return hold_; }
  Eigen::Vector3d kp = Eigen::Vector3d::Zero(), kd = Eigen::Vector3d::Zero();

 protected:
  void sample(double t) { (source_ ? *source_ : static_cast<const PointReference&>(hold_)).sample(t, ref_); }
  const PointReference* source_ = nullptr;
  HoldReference hold_;
  PointSample ref_;
};

// Tasks on a frame pose trajectory: follow a PoseReference.
class PoseTask : public Task {
 public:
  PoseTask(std::string name, int dim, int frame_id, int nv);
  void setSource(const PoseReference* source) { source_ = source; }
  const PoseReference* source() const { return source_; }
  const PoseSample& reference() const { return ref_; }
  HoldPoseReference& holdReference() { return hold_; }
  int frameId() const { return frame_id_; }
  // Capture the frame pose at reset for the parts the config does not give.
  bool hold_position = true, hold_orientation = true;
  void hold(const pb::model::Model& model, pb::model::Data& data, const Eigen::VectorXd& q) override;

 protected:
  void sample(double t) { (source_ ? *source_ : static_cast<const PoseReference&>(hold_)).sample(t, ref_); }
  const PoseReference* source_ = nullptr;
  HoldPoseReference hold_;
  PoseSample ref_;
  int frame_id_;
  pb::model::Matrix6Xd J6_;
};

// CoM position (3): J_com, Jdot_com v.
class TaskCom final : public PointTask {
 public:
  explicit TaskCom(std::string name) : PointTask(std::move(name), 3) {}
  void hold(const pb::model::Model& model, pb::model::Data& data, const Eigen::VectorXd& q) override;
  void update(double t, const pb::model::Model& model, pb::model::Data& data, const Eigen::VectorXd& q,
              const Eigen::VectorXd& v, TaskState& out) override;
};

// Frame origin position (3), world axes.
class TaskFramePosition final : public PointTask {
 public:
  TaskFramePosition(std::string name, int frame_id, int nv);
  bool hold_from_reset = true;  // false: hold_ was given by the config
  void hold(const pb::model::Model& model, pb::model::Data& data, const Eigen::VectorXd& q) override;
  void update(double t, const pb::model::Model& model, pb::model::Data& data, const Eigen::VectorXd& q,
              const Eigen::VectorXd& v, TaskState& out) override;
  int frameId() const { return frame_id_; }

 private:
  int frame_id_;
  pb::model::Matrix6Xd J6_;
};

// Frame orientation (3; base_orientation is the root link's frame).
class TaskFrameOrientation final : public PoseTask {
 public:
  TaskFrameOrientation(std::string name, int frame_id, int nv) : PoseTask(std::move(name), 3, frame_id, nv) {}
  void update(double t, const pb::model::Model& model, pb::model::Data& data, const Eigen::VectorXd& q,
              const Eigen::VectorXd& v, TaskState& out) override;
  Eigen::Vector3d kp = Eigen::Vector3d::Zero(), kd = Eigen::Vector3d::Zero();
};

// Frame pose (6): [position; orientation], the rows of the frame Jacobian.
class TaskFramePose final : public PoseTask {
 public:
  TaskFramePose(std::string name, int frame_id, int nv) : PoseTask(std::move(name), 6, frame_id, nv) {}
  void update(double t, const pb::model::Model& model, pb::model::Data& data, const Eigen::VectorXd& q,
              const Eigen::VectorXd& v, TaskState& out) override;
  pb::model::Vector6d kp = pb::model::Vector6d::Zero(), kd = pb::model::Vector6d::Zero();

 private:
  pb::model::Vector6d e_, w_;
};

// Joint posture (nj): J = [0 I]. Reference: per-joint position, velocity and
// acceleration (held at reset for the joints the config does not give).
class TaskJointPosture final : public Task {
 public:
  TaskJointPosture(std::string name, int nj);
  void hold(const pb::model::Model& model, pb::model::Data& data, const Eigen::VectorXd& q) override;
  void update(double t, const pb::model::Model& model, pb::model::Data& data, const Eigen::VectorXd& q,
              const Eigen::VectorXd& v, TaskState& out) override;
  // Per-tick reference; precondition: every vector has nj entries.
  void setReference(const Eigen::VectorXd& pos, const Eigen::VectorXd& vel, const Eigen::VectorXd& acc);
  Eigen::VectorXd kp, kd, ref_pos, ref_vel, ref_acc;
  std::vector<int> given;  // 1 if the config set the target of that joint

 private:
  Eigen::VectorXd e_, ve_;
};

// Centroidal angular momentum k_G (3): J = the angular rows of A_G, Jdot v =
// those of Adot_G v. Reference momentum and rate (default 0); no position
// level (e = 0), xd_ref = k_ref, xdd_cmd = kdot_ref + kd (k_ref - k).
class TaskAngularMomentum final : public Task {
 public:
  explicit TaskAngularMomentum(std::string name) : Task(std::move(name), 3) {}
  void hold(const pb::model::Model&, pb::model::Data&, const Eigen::VectorXd&) override {}
  void update(double t, const pb::model::Model& model, pb::model::Data& data, const Eigen::VectorXd& q,
              const Eigen::VectorXd& v, TaskState& out) override;
  Eigen::Vector3d kd = Eigen::Vector3d::Zero();
  Eigen::Vector3d ref_momentum = Eigen::Vector3d::Zero(), ref_rate = Eigen::Vector3d::Zero();
};

// What a task kind takes in the config (tasks[] entries).
enum class TaskTarget { None, Position, Orientation, Pose, Joints };
struct TaskKind {
  const char* name;
  bool needs_frame;
  TaskTarget target;
  int gain_axes;  // 3 or 6 per-axis gains; 0 = per-joint gains
};
// Every task kind, in the order the config's error message lists them.
const std::vector<TaskKind>& taskKinds();
const TaskKind* findTaskKind(const std::string& name);

// Build the task of tasks[index] for `model` (frames, joints resolved; errors
// as ConfigError "SOURCE: tasks[i].key: problem").
std::unique_ptr<Task> makeTask(const TaskConfig& c, const pb::model::Model& model, const pb::config::Source& source, int index);

}  // namespace pb::wblc
