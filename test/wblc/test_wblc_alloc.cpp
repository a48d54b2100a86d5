// No heap allocation inside Wblc::step() after construction: every
// malloc-family call of the process is counted (test/common/alloc_counter.hpp;
// Eigen allocates with malloc, operator new goes through malloc too).
#include <alloc_counter.hpp>
#include <gtest/gtest.h>

#include "draco_fixture.hpp"

TEST(WblcAlloc, StepDoesNotAllocate) {
  for (const char* solver : {"goldfarb_idnani"}) {  // (SLSQP is a reference backend, not for the loop)
    std::string cfg = draco_test::readFile(draco_test::configPath());
    auto w = pb::wblc::makeWblc(cfg, draco_test::configPath(), draco_test::readFile(draco_test::urdfPath()),
                                draco_test::urdfPath(), Eigen::Vector3d(0, 0, -9.81), 1e-3);
    pb::wblc::RobotInput in = draco_test::standInput(*w);
    w->reset(in);
    Eigen::VectorXd tau(w->model().nj);
    w->step(in, tau.data());  // warm-up
    pbtest::startCountingAllocations();
    for (int k = 0; k < 50; ++k) {
      in.time = 0.5 + 0.1 * k;  // ramp, move and hold phases
      in.v[8] = 0.01 * k;
      w->step(in, tau.data());
    }
    EXPECT_EQ(pbtest::stopCountingAllocations(), 0u) << solver;
    EXPECT_TRUE(tau.allFinite());
  }
}

TEST(WblcAlloc, ValkyrieSurfaceContactsStepDoesNotAllocate) {
  const std::string up = std::string(PB_SOURCE_DIR) + "/robots/valkyrie/valkyrie.urdf";
  const std::string cp = std::string(PB_SOURCE_DIR) + "/robots/valkyrie/wblc.yaml";
  auto w = pb::wblc::makeWblc(draco_test::readFile(cp), cp, draco_test::readFile(up), up, Eigen::Vector3d(0, 0, -9.81), 1e-3);
  pb::wblc::RobotInput in = w->makeInput();
  const auto& m = w->model();
  for (const char* side : {"left", "right"}) {
    in.q[7 + m.jointId(std::string(side) + "HipPitch")] = -0.6;
    in.q[7 + m.jointId(std::string(side) + "KneePitch")] = 1.2;
    in.q[7 + m.jointId(std::string(side) + "AnklePitch")] = -0.6;
  }
  in.q[2] = 1.01;
  w->reset(in);
  Eigen::VectorXd tau(m.nj);
  w->step(in, tau.data());
  pbtest::startCountingAllocations();
  for (int k = 0; k < 30; ++k) {
    in.time = 0.1 * k;
    in.v[10] = 0.01 * k;
    w->step(in, tau.data());
  }
  EXPECT_EQ(pbtest::stopCountingAllocations(), 0u);
  EXPECT_TRUE(tau.allFinite());
}
