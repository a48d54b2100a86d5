// Task references as small objects (TSID's "trajectories"): a reference is
// sampled once per tick and the sample is handed to its task (task.hpp).
//
// Samples are plain fixed-size structs, world axes, SI units:
//   PointSample  position [m], velocity [m/s], acceleration [m/s^2]
//                (CoM, a frame's origin);
//   PoseSample   a frame pose: position, orientation (unit quaternion), linear
//                and angular velocity and acceleration (angular in world axes).
// Sampling never allocates. The walking layer fills its own structs every
// tick and copies them into a TrajectoryPoint*Reference (set()), so a task
// follows any externally computed trajectory the same way it follows a hold.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace pb::wblc {

struct PointSample {
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();
  Eigen::Vector3d vel = Eigen::Vector3d::Zero();
  Eigen::Vector3d acc = Eigen::Vector3d::Zero();
};

struct PoseSample {
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rot = Eigen::Quaterniond::Identity();
  Eigen::Vector3d lin_vel = Eigen::Vector3d::Zero(), ang_vel = Eigen::Vector3d::Zero();
  Eigen::Vector3d lin_acc = Eigen::Vector3d::Zero(), ang_acc = Eigen::Vector3d::Zero();
};

enum class MoveShape { MinJerk, Cosine };

// Smooth 0 -> 1 profile over [0, 1] and its first two derivatives w.r.t. the
// normalized time (min-jerk: 10s^3 - 15s^4 + 6s^5; cosine: (1 - cos pi s) / 2).
void smoothStep(MoveShape shape, double s, double& p, double& dp, double& ddp);

// A point trajectory x(t).
class PointReference {
 public:
  virtual ~PointReference() = default;
  virtual void sample(double t, PointSample& out) const = 0;
};

// x(t) = pos, at rest.
class HoldReference final : public PointReference {
 public:
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();
  void sample(double t, PointSample& out) const override;
};

// From `from` to `to` over [start, start + duration] with a smooth profile;
// `from` before, `from + (to - from)` after (duration > 0).
class MinJerkReference final : public PointReference {
 public:
  Eigen::Vector3d from = Eigen::Vector3d::Zero(), to = Eigen::Vector3d::Zero();
  double start = 0.0, duration = 1.0;
  MoveShape shape = MoveShape::MinJerk;
  void sample(double t, PointSample& out) const override;
};

// A sinusoid added on one axis of a base reference from `start` on:
// amplitude sin(2 pi frequency (t - start)), with its analytic derivatives.
class SinusoidReference final : public PointReference {
 public:
  const PointReference* base = nullptr;  // not owned; required
  double amplitude = 0.0, frequency = 0.5, start = 0.0;
  int axis = 1;  // 0 x, 1 y, 2 z
  void sample(double t, PointSample& out) const override;
  // Adds the sinusoid to `out` (no-op before start or for a zero amplitude).
  void addTo(double t, PointSample& out) const;
};

// The sample given by the last set(): a trajectory computed elsewhere (e.g. the
// DCM-derived CoM reference of the walking layer), one point per tick.
class TrajectoryPointReference final : public PointReference {
 public:
  void set(const Eigen::Vector3d& pos, const Eigen::Vector3d& vel, const Eigen::Vector3d& acc) {
    s_.pos = pos;
    s_.vel = vel;
    s_.acc = acc;
  }
  void set(const PointSample& s) { s_ = s; }
  void sample(double, PointSample& out) const override { out = s_; }

 private:
  PointSample s_;
};

// A frame-pose trajectory.
class PoseReference {
 public:
  virtual ~PoseReference() = default;
  virtual void sample(double t, PoseSample& out) const = 0;
};

// A fixed pose, at rest.
class HoldPoseReference final : public PoseReference {
 public:
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rot = Eigen::Quaterniond::Identity();
  void sample(double t, PoseSample& out) const override;
};

// The pose given by the last set() (e.g. a swing-foot trajectory point).
// quat_wxyz is normalized.
class TrajectoryPoseReference final : public PoseReference {
 public:
  void set(const Eigen::Vector3d& pos, const Eigen::Vector4d& quat_wxyz, const Eigen::Vector3d& lin_vel,
           const Eigen::Vector3d& ang_vel, const Eigen::Vector3d& lin_acc, const Eigen::Vector3d& ang_acc);
  void set(const PoseSample& s) { s_ = s; }
  void sample(double, PoseSample& out) const override { out = s_; }

 private:
  PoseSample s_;
};

}  // namespace pb::wblc
