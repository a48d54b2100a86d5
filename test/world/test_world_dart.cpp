// Oracle: the ODE world's first step from rest against DART 6.12's forward
// dynamics of the same URDF. From rest ODE's velocity step is exact constrained
// dynamics (no gyroscopic or constraint-error terms), so after one step of h the
// joint rates are h qdd and the base velocities h times the base accelerations,
// up to O(h^2) from the position update. Checks masses, inertias, merged links,
// joint origins, axes and torque signs of the URDF -> ODE mapping in one go.
#include <gtest/gtest.h>

#include <dart/dynamics/FreeJoint.hpp>
#include <dart/dynamics/Joint.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/utils/urdf/DartLoader.hpp>
#include <filesystem>
#include <iostream>
#include <random>
#include <sstream>

#include "pushbench/world/world.hpp"

namespace {

dart::dynamics::SkeletonPtr loadDart(const std::string& path) {
  // Links without <inertial> are massless in the world; DART's default is 1 kg.
  dart::utils::DartLoader::Options opt(nullptr, dart::utils::DartLoader::RootJointType::FLOATING,
                                       dart::dynamics::Inertia(0.0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Zero()));
  dart::utils::DartLoader loader(opt);
  std::ostringstream sink;  // DART warns on std::cerr about massless links
  std::streambuf* old = std::cerr.rdbuf(sink.rdbuf());
  auto skel = loader.parseSkeleton(dart::common::Uri::createFromPath(path));
  std::cerr.rdbuf(old);
  return skel;
}

void compareFirstStep(const std::string& path, unsigned seed) {
  SCOPED_TRACE(path);
  // The discrepancy has an O(CFM/h) part (joint_cfm regularises the hinge rows)
  // and an O(h) part; at h = 3e-4 both are small: measured at most 8e-6 relative
  // (Draco2 and Valkyrie, 3 postures each), tolerance 3e-5.
  const double h = 3e-4, tol = 3e-5;
  pb::world::PhysicsSettings p;
  p.control_period = h;
  p.ground_plane = false;
  pb::world::World world(path, p, pb::world::HarnessSettings());
  auto skel = loadDart(path);
  ASSERT_TRUE(skel);
  skel->setGravity(p.gravity);
  const auto& names = world.jointNames();
  const int nj = static_cast<int>(names.size());
  ASSERT_EQ(static_cast<int>(skel->getNumDofs()), 6 + nj);

  // A posture inside the limits, a rotated base and torques of either sign.
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::VectorXd lo = world.jointLowerLimits(), hi = world.jointUpperLimits();
  Eigen::VectorXd q(nj), tau(nj);
  for (int j = 0; j < nj; ++j) {
    const double a = std::isfinite(lo[j]) ? lo[j] : -M_PI, b = std::isfinite(hi[j]) ? hi[j] : M_PI;
    q[j] = 0.5 * (a + b) + 0.4 * (b - a) * u(rng);
    tau[j] = 5.0 * u(rng);
  }
  const Eigen::Quaterniond ob(Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.3, -0.5, 1.0).normalized()));
  const Eigen::Vector3d pb(0.1, -0.2, 1.5);
  world.setInitialState(pb, ob, q);
  world.setJointTorques(tau);

  Eigen::VectorXd dq = Eigen::VectorXd::Zero(6 + nj), forces = Eigen::VectorXd::Zero(6 + nj);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.linear() = ob.toRotationMatrix();
  base.translation() = pb;
  dq.head<6>() = dart::dynamics::FreeJoint::convertToPositions(base);
  for (int j = 0; j < nj; ++j) {
    const auto* dj = skel->getJoint(names[j]);
    ASSERT_NE(dj, nullptr) << names[j];
    dq[static_cast<int>(dj->getIndexInSkeleton(0))] = q[j];
    forces[static_cast<int>(dj->getIndexInSkeleton(0))] = tau[j];
  }
  skel->setPositions(dq);
  skel->setVelocities(Eigen::VectorXd::Zero(6 + nj));
  skel->setForces(forces);
  skel->computeForwardDynamics();
  const Eigen::VectorXd ddq = skel->getAccelerations();

  world.step();
  const pb::world::RobotState s = world.state();
  double scale = 0.0, worst = 0.0;
  for (int j = 0; j < nj; ++j) {
    const double expected = ddq[static_cast<int>(skel->getJoint(names[j])->getIndexInSkeleton(0))];
    scale = std::max(scale, std::abs(expected));
    worst = std::max(worst, std::abs(s.qd[j] / h - expected));
  }
  // FreeJoint accelerations are body-frame [dw; dv]; from rest the classical
  // acceleration of the base origin is R dv.
  const Eigen::Vector3d alpha = ob * ddq.head<3>(), acc = ob * ddq.segment<3>(3);
  EXPECT_LT(worst, tol * scale) << "joint accelerations, scale " << scale;
  EXPECT_LT((s.base_angular_velocity / h - alpha).norm(), tol * std::max(1.0, alpha.norm()));
  EXPECT_LT((s.base_linear_velocity / h - acc).norm(), tol * std::max(1.0, acc.norm()));
}

}  // namespace

TEST(WorldDart, FirstStepMatchesForwardDynamics) {
  int found = 0;
  for (const char* rel : {"robots/draco2/draco2.urdf", "robots/valkyrie/valkyrie.urdf"}) {
    const std::string path = std::string(PB_SOURCE_DIR) + "/" + rel;
    if (!std::filesystem::exists(path)) continue;
    ++found;
    for (unsigned seed : {1u, 2u, 3u}) compareFirstStep(path, seed);
  }
  if (found == 0) GTEST_SKIP() << "robot URDFs not present";
}
