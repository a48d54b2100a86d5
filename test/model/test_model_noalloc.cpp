// No heap allocation in any algorithm after Data construction: every
// malloc-family call of the process is counted (test/common/alloc_counter.hpp;
// Eigen allocates with malloc, operator new goes through malloc too).
#include "random_urdf.hpp"

#include <alloc_counter.hpp>
#include <gtest/gtest.h>
#include <pushbench/model/model.hpp>

#include <filesystem>

using namespace pb::model;

static void checkNoAlloc(const Model& m) {
  Data d(m);
  Eigen::VectorXd q = m.neutral(), v = Eigen::VectorXd::Constant(m.nv, 0.3), a = Eigen::VectorXd::Constant(m.nv, -0.2);
  q.segment<4>(3) = Eigen::Vector4d(0.8, 0.2, -0.4, 0.1).normalized();
  Eigen::VectorXd q2 = q, dv(m.nv);
  Matrix6Xd J(6, m.nv);
  Matrix3Xd Jp(3, m.nv);
  pbtest::startCountingAllocations();
  for (int rep = 0; rep < 3; ++rep) {
    q[7 % m.nq] += 0.01;  // new state each time: no cached shortcut
    forwardKinematics(m, d, q, v);
    crba(m, d, q);
    nonLinearEffects(m, d, q, v);
    computeGravity(m, d, q);
    rnea(m, d, q, v, a);
    for (int f = 0; f < static_cast<int>(m.frames.size()); ++f) {
      frameJacobian(m, d, f, J);
      volatile double x = frameJdotV(m, d, f)[0] + framePlacement(m, d, f).translation()[0];
      (void)x;
    }
    pointJacobian(m, d, m.nj, Eigen::Vector3d(0.1, 0.2, 0.3), Jp);
    volatile double y = pointJdotV(m, d, m.nj, Eigen::Vector3d(0.1, 0.2, 0.3))[0];
    (void)y;
    centerOfMass(m, d);
    centroidalMomentum(m, d);
    centroidalMomentumDerivativeWrtQ(m, d, q, v);
    q2[0] += 0.5;
    centroidalMomentumDerivativeWrtQ(m, d, q2, v);  // stale-state path recomputes
    computeGravity(m, d, q);                        // poses-only path
    crba(m, d, q2);
    integrateInPlace(m, q2, v, 1e-3);
    differenceInPlace(m, q, q2, dv);
  }
  EXPECT_EQ(pbtest::stopCountingAllocations(), 0u);
}

TEST(ModelNoAlloc, AlgorithmsDoNotAllocate) {
  checkNoAlloc(buildModelFromUrdfString(pb::model::test::randomTreeUrdf(41, {14, 0.3, false}), "random41"));
  const std::string valk = std::string(PB_SOURCE_DIR) + "/robots/valkyrie/valkyrie.urdf";
  if (std::filesystem::exists(valk)) checkNoAlloc(buildModelFromUrdfFile(valk));
}

TEST(ModelNoAlloc, CounterSeesNewAndEigen) {
  PBTEST_SKIP_UNLESS_ALLOCATIONS_COUNTED();
  pbtest::startCountingAllocations();
  void* raw = ::operator new(16);  // an explicit call: not elidable
  ::operator delete(raw);
  EXPECT_GE(pbtest::stopCountingAllocations(), 1u);
  pbtest::startCountingAllocations();
  Eigen::VectorXd x = Eigen::VectorXd::Random(100);  // Eigen: malloc
  EXPECT_GE(pbtest::stopCountingAllocations(), 1u);
  EXPECT_GT(x.size(), 0);
}
