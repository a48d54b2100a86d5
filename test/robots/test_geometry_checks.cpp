// The geometry helpers of robot_checks.cpp against hand-worked cases, so that the
// clearance and overlap checks of the robot tests can fail.
#include <gtest/gtest.h>

#include <cmath>

#include "robot_checks.hpp"

namespace pb::test_robots {
namespace {

Shape box(const Eigen::Vector3d& size, const Eigen::Vector3d& at, const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  Shape s;
  s.type = urdf::Geometry::BOX;
  s.half = 0.5 * size;
  s.pose = Eigen::Isometry3d::Identity();
  s.pose.linear() = R;
  s.pose.translation() = at;
  return s;
}
Shape sphere(double r, const Eigen::Vector3d& at) {
  Shape s = box(Eigen::Vector3d::Constant(2 * r), at);
  s.type = urdf::Geometry::SPHERE;
  return s;
}

TEST(GeometryChecks, LowestPointOfRotatedBoxAndSphere) {
  // A unit cube turned 45 deg about x: its lowest edge is sqrt(2)/2 below the centre.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitX()).toRotationMatrix();
  EXPECT_NEAR(lowestZ(box(Eigen::Vector3d::Ones(), Eigen::Vector3d(0, 0, 2), R)), 2 - std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(lowestZ(sphere(0.01, Eigen::Vector3d(0.08, 0, 0.01))), 0.0, 1e-15);
}

TEST(GeometryChecks, BoxOverlapNeedsTheCrossAxes) {
  const Eigen::Vector3d unit = Eigen::Vector3d::Ones();
  EXPECT_TRUE(overlap(box(unit, Eigen::Vector3d::Zero()), box(unit, Eigen::Vector3d(0.99, 0, 0))));
  EXPECT_FALSE(overlap(box(unit, Eigen::Vector3d::Zero()), box(unit, Eigen::Vector3d(1.01, 0, 0))));
  // Two long bars crossed at right angles, each turned 45 deg about its own axis so that an
  // edge faces the other: every face axis overlaps, only the cross axis z (= x cross y)
  // separates them. Edge heights are 0.05 * sqrt(2) each, so they touch at h = 0.1 * sqrt(2).
  const Eigen::Matrix3d Rx = Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d Ry = Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Shape a = box(Eigen::Vector3d(4, 0.1, 0.1), Eigen::Vector3d::Zero(), Rx);
  const double touch = 0.1 * std::sqrt(2.0);
  EXPECT_FALSE(overlap(a, box(Eigen::Vector3d(0.1, 4, 0.1), Eigen::Vector3d(0, 0, touch + 0.005), Ry)));
  EXPECT_TRUE(overlap(a, box(Eigen::Vector3d(0.1, 4, 0.1), Eigen::Vector3d(0, 0, touch - 0.005), Ry)));
}

TEST(GeometryChecks, SphereAgainstBoxAndSphere) {
  const Shape b = box(Eigen::Vector3d(0.2, 0.2, 0.2), Eigen::Vector3d::Zero());
  EXPECT_TRUE(overlap(sphere(0.05, Eigen::Vector3d(0.14, 0, 0)), b));
  EXPECT_FALSE(overlap(sphere(0.05, Eigen::Vector3d(0.14, 0.14, 0)), b));  // corner distance 0.0566 > 0.05
  EXPECT_TRUE(overlap(b, sphere(0.05, Eigen::Vector3d(0.13, 0.13, 0))));   // corner distance 0.0424 < 0.05
  EXPECT_FALSE(overlap(sphere(0.01, Eigen::Vector3d::Zero()), sphere(0.01, Eigen::Vector3d(0.0201, 0, 0))));
}

}  // namespace
}  // namespace pb::test_robots
