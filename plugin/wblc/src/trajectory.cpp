// Point and pose references (trajectory.hpp).
#include "pushbench/wblc/trajectory.hpp"

#include <cmath>

namespace pb::wblc {

void smoothStep(MoveShape shape, double s, double& p, double& dp, double& ddp) {
  if (s <= 0.0) {
    p = dp = ddp = 0.0;
    return;
  }
  if (s >= 1.0) {
    p = 1.0;
    dp = ddp = 0.0;
    return;
  }
  if (shape == MoveShape::MinJerk) {
    const double s2 = s * s, s3 = s2 * s;
    p = s3 * (10.0 - 15.0 * s + 6.0 * s2);
    dp = 30.0 * s2 * (1.0 - 2.0 * s + s2);
    ddp = 60.0 * s * (1.0 - 3.0 * s + 2.0 * s2);
  } else {
    p = 0.5 * (1.0 - std::cos(M_PI * s));
    dp = 0.5 * M_PI * std::sin(M_PI * s);
    ddp = 0.5 * M_PI * M_PI * std::cos(M_PI * s);
  }
}

void HoldReference::sample(double, PointSample& out) const {
  out.pos = pos;
  out.vel.setZero();
  out.acc.setZero();
}

void MinJerkReference::sample(double t, PointSample& out) const {
  double p, dp, ddp;
  const double T = duration;
  smoothStep(shape, (t - start) / T, p, dp, ddp);
  const Eigen::Vector3d d = to - from;
  out.pos = from + p * d;
  out.vel = (dp / T) * d;
  out.acc = (ddp / (T * T)) * d;
}

void SinusoidReference::addTo(double t, PointSample& out) const {
  if (amplitude == 0.0 || t < start) return;
  const double w = 2.0 * M_PI * frequency, ph = w * (t - start);
  out.pos[axis] += amplitude * std::sin(ph);
  out.vel[axis] += amplitude * w * std::cos(ph);
  out.acc[axis] -= amplitude * w * w * std::sin(ph);
}

void SinusoidReference::sample(double t, PointSample& out) const {
  base->sample(t, out);
  addTo(t, out);
}

void HoldPoseReference::sample(double, PoseSample& out) const {
  out.pos = pos;
  out.rot = rot;
  out.lin_vel.setZero();
  out.ang_vel.setZero();
  out.lin_acc.setZero();
  out.ang_acc.setZero();
}

void TrajectoryPoseReference::set(const Eigen::Vector3d& pos, const Eigen::Vector4d& quat_wxyz,
                                  const Eigen::Vector3d& lin_vel, const Eigen::Vector3d& ang_vel,
                                  const Eigen::Vector3d& lin_acc, const Eigen::Vector3d& ang_acc) {
  s_.pos = pos;
  s_.rot = Eigen::Quaterniond(quat_wxyz[0], quat_wxyz[1], quat_wxyz[2], quat_wxyz[3]).normalized();
  s_.lin_vel = lin_vel;
  s_.ang_vel = ang_vel;
  s_.lin_acc = lin_acc;
  s_.ang_acc = ang_acc;
}

}  // namespace pb::wblc
