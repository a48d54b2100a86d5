// Footstep plan: half first and last steps, alternation, width, mid-feet yaw frame.
#include <gtest/gtest.h>

#include <cmath>
#include <pushbench/locomotion/footstep_plan.hpp>
#include <pushbench/locomotion/orientation.hpp>

namespace loco = pb::locomotion;

namespace {
loco::FootPose foot(double x, double y, double yaw) {
  return loco::FootPose{Eigen::Vector3d(x, y, 0.0), loco::yawRotation(yaw)};
}
}  // namespace

TEST(LocomotionFootsteps, FiveStepsAndSquareUpInTheMidFeetFrame) {
  const loco::WalkingConfig cfg;  // 5 steps, stride 0.2, width 0.27, left first, square-up
  const double yaw = M_PI / 6;
  const Eigen::Vector3d c(0.5207, 0.5121, 0.0);  // the paper's start feet centre
  const Eigen::Vector3d lat = loco::yawRotation(yaw) * Eigen::Vector3d(0, 0.135, 0);
  std::vector<loco::Footstep> steps;
  steps.reserve(6);
  const auto frame = loco::buildFootstepPlan(cfg, foot(c.x() + lat.x(), c.y() + lat.y(), yaw),
                                             foot(c.x() - lat.x(), c.y() - lat.y(), yaw), steps);
  ASSERT_EQ(steps.size(), 6u);
  EXPECT_NEAR(frame.yaw, yaw, 1e-12);
  const Eigen::Quaterniond qinv = loco::yawRotation(-yaw);
  const double expect_x[6] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.5};
  for (int k = 0; k < 6; ++k) {
    const auto& s = steps[static_cast<std::size_t>(k)];
    EXPECT_EQ(s.side, k % 2 == 0 ? loco::kLeft : loco::kRight) << k;
    const Eigen::Vector3d local = qinv * (s.pose.position - c);
    EXPECT_NEAR(local.x(), expect_x[k], 1e-12) << k;
    EXPECT_NEAR(local.y(), s.side == loco::kLeft ? 0.135 : -0.135, 1e-12) << k;
    EXPECT_NEAR(loco::yawOf(s.pose.orientation), yaw, 1e-12);
  }
  // The final feet centre is 5 d = 0.5 m ahead along the heading: within 3 mm of the paper's
  // reported goal (0.9542, 0.7633).
  const Eigen::Vector3d goal = 0.5 * (steps[4].pose.position + steps[5].pose.position);
  EXPECT_LT((goal.head<2>() - Eigen::Vector2d(0.9542, 0.7633)).norm(), 3e-3);
}

TEST(LocomotionFootsteps, RightFirstNoSquareUpAndHeading) {
  loco::WalkingConfig cfg;
  cfg.steps = 2;
  cfg.first_side = loco::kRight;
  cfg.square_up = false;
  cfg.yaw = 0.2;
  std::vector<loco::Footstep> steps;
  const auto frame = loco::buildFootstepPlan(cfg, foot(0, 0.135, 0), foot(0, -0.135, 0), steps);
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_EQ(loco::footstepCount(cfg), 2);
  EXPECT_EQ(steps[0].side, loco::kRight);
  EXPECT_EQ(steps[1].side, loco::kLeft);
  EXPECT_NEAR(frame.yaw, 0.2, 1e-12);
  EXPECT_TRUE(steps[0].pose.position.isApprox(frame.toWorld(0.1, -0.135), 1e-12));
  EXPECT_TRUE(steps[1].pose.position.isApprox(frame.toWorld(0.2, 0.135), 1e-12));
}

TEST(LocomotionFootsteps, MeanHeadingAcrossPlusMinusPi) {
  loco::WalkingConfig cfg;
  cfg.steps = 1;
  std::vector<loco::Footstep> steps;
  const auto frame = loco::buildFootstepPlan(cfg, foot(0, 0, M_PI - 0.01), foot(0, 0.27, -M_PI + 0.01), steps);
  EXPECT_NEAR(std::abs(frame.yaw), M_PI, 1e-9);
}
