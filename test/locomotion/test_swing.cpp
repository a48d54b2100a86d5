// Swing foot: end conditions, apex, and derivatives that are true time derivatives.
#include <gtest/gtest.h>

#include <cmath>
#include <pushbench/locomotion/swing_trajectory.hpp>

namespace loco = pb::locomotion;

namespace {
struct SwingCase {
  loco::SwingTrajectory swing;
  loco::FootPose start, target;
  double t0 = 2.0, T = 0.75, h = 0.05;
  SwingCase() {
    start.position = Eigen::Vector3d(0.1, -0.135, 0.0);
    start.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.05, Eigen::Vector3d(0.3, 1, 0.2).normalized()));
    target.position = Eigen::Vector3d(0.5, -0.12, 0.01);
    target.orientation = loco::yawRotation(0.3);
    swing.set(t0, T, start, target, h);
  }
  loco::FootMotion at(double t) const {
    loco::FootMotion m;
    swing.evaluate(t, m);
    return m;
  }
};
double angle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) { return a.angularDistance(b); }
}  // namespace

TEST(LocomotionSwing, EndConditionsAndApex) {
  const SwingCase c;
  const auto s = c.at(c.t0), e = c.at(c.t0 + c.T), m = c.at(c.t0 + 0.5 * c.T);
  EXPECT_LT((s.pos - c.start.position).norm(), 1e-12);
  EXPECT_LT((e.pos - c.target.position).norm(), 1e-12);
  EXPECT_LT(s.lin_vel.norm() + e.lin_vel.norm(), 1e-12);
  EXPECT_LT(angle(s.quat, c.start.orientation), 1e-9);
  EXPECT_LT(angle(e.quat, c.target.orientation), 1e-9);
  EXPECT_LT(s.ang_vel.norm() + e.ang_vel.norm(), 1e-12);
  // Apex: mid-point raised by h (the mid-way orientation's z axis is within 0.05 rad of up).
  const Eigen::Vector3d mid = 0.5 * (c.start.position + c.target.position);
  EXPECT_NEAR((m.pos - mid).norm(), c.h, 1e-12);
  EXPECT_NEAR(m.pos.z() - mid.z(), c.h, 2e-4);
  EXPECT_LT((m.lin_vel - (c.target.position - c.start.position) / c.T).norm(), 1e-12);
  // Highest point of the flat swing is the apex.
  loco::SwingTrajectory flat;
  loco::FootPose a, b;
  b.position = Eigen::Vector3d(0.4, 0, 0);
  flat.set(0.0, 0.75, a, b, 0.05);
  double zmax = 0;
  for (double t = 0; t <= 0.75; t += 1e-3) {
    loco::FootMotion f;
    flat.evaluate(t, f);
    zmax = std::max(zmax, f.pos.z());
    EXPECT_GE(f.pos.z(), -1e-12);
  }
  EXPECT_NEAR(zmax, 0.05, 1e-6);
  // Held at rest outside the window.
  const auto before = c.at(c.t0 - 1), after = c.at(c.t0 + c.T + 1);
  EXPECT_LT((before.pos - c.start.position).norm() + (after.pos - c.target.position).norm(), 1e-12);
  EXPECT_LT(before.lin_vel.norm() + after.lin_acc.norm() + after.ang_vel.norm(), 1e-12);
}

// Central differences of position and orientation reproduce the returned
// velocities and accelerations (a normalised-time derivative would be off by T).
TEST(LocomotionSwing, DerivativesMatchFiniteDifferences) {
  const SwingCase c;
  const double h = 1e-5;
  double wv = 0, wa = 0, ww = 0, wwd = 0;
  for (double t = c.t0 + 0.01; t < c.t0 + c.T - 0.01; t += 0.0123) {
    const auto m = c.at(t - h), q = c.at(t), p = c.at(t + h);
    wv = std::max(wv, ((p.pos - m.pos) / (2 * h) - q.lin_vel).norm());
    wa = std::max(wa, ((p.lin_vel - m.lin_vel) / (2 * h) - q.lin_acc).norm());
    // World angular velocity: log(q(t+h) q(t-h)^-1) / 2h.
    const Eigen::Vector3d w_fd = loco::quaternionLog(p.quat * m.quat.conjugate()) / (2 * h);
    ww = std::max(ww, (w_fd - q.ang_vel).norm());
    wwd = std::max(wwd, ((p.ang_vel - m.ang_vel) / (2 * h) - q.ang_acc).norm());
  }
  EXPECT_LT(wv, 1e-6);
  EXPECT_LT(wa, 1e-5);
  EXPECT_LT(ww, 1e-6);
  EXPECT_LT(wwd, 1e-5);
  // The speed is of the right size: mean of |v| over the swing ~ path length / T.
  double path = 0, speed_integral = 0;
  loco::FootMotion prev = c.at(c.t0);
  for (double t = c.t0 + 1e-3; t <= c.t0 + c.T + 1e-12; t += 1e-3) {
    const auto f = c.at(t);
    path += (f.pos - prev.pos).norm();
    speed_integral += f.lin_vel.norm() * 1e-3;
    prev = f;
  }
  EXPECT_NEAR(speed_integral, path, 1e-3 * path);
}

TEST(LocomotionOrientation, LogExpRoundTripAndShortestWay) {
  const Eigen::Vector3d phi(0.3, -1.2, 0.7);
  EXPECT_LT((loco::quaternionLog(loco::quaternionExp(phi)) - phi).norm(), 1e-12);
  const Eigen::Quaterniond q = loco::quaternionExp(phi);
  const Eigen::Quaterniond neg(-q.w(), -q.x(), -q.y(), -q.z());
  EXPECT_LT((loco::quaternionLog(neg) - phi).norm(), 1e-12);
  EXPECT_NEAR(loco::yawOf(loco::yawRotation(2.5)), 2.5, 1e-12);
}
