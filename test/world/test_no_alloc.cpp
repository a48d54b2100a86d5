// The step path does not allocate: every malloc-family call (ODE allocates with
// malloc; operator new goes through malloc too) is counted while a contact-rich
// world steps with torques, a harness and wrenches (test/common/alloc_counter.hpp).
#include <alloc_counter.hpp>

#include "world_test_util.hpp"

using namespace pbtest;

TEST(WorldNoAlloc, StepAndReadStateDoNotAllocate) {
  std::string legs;
  for (const char* s : {"l", "r"}) {
    const std::string n = s, y = n == "l" ? "0.1" : "-0.1";
    legs += "<link name=\"" + n + "Leg\">" + inertial("1", "0 0 -0.2") +
            "<collision><origin xyz=\"0 0 -0.4\"/><geometry><box size=\"0.1 0.05 0.02\"/></geometry></collision></link>"
            "<joint name=\"" + n + "Hip\" type=\"revolute\"><parent link=\"base\"/><child link=\"" + n + "Leg\"/>"
            "<origin xyz=\"0 " + y + " 0\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"50\" velocity=\"10\"/></joint>";
  }
  const std::string text =
      robot("<link name=\"base\">" + inertial("5") + "<collision><geometry><box size=\"0.2 0.3 0.1\"/></geometry></collision></link>" + legs);
  pb::world::PhysicsSettings p;
  p.substeps = 2;
  p.joint_damping = 0.1;
  pb::world::HarnessSettings hs;
  hs.enabled = true;
  hs.release_time = 0.05;
  pb::world::World w(writeUrdf("noalloc", text), p, hs);
  w.setInitialState(Eigen::Vector3d(0, 0, 0.43), Eigen::Quaterniond::Identity(), Eigen::Vector2d(0.1, -0.1));
  pb::world::RobotState s;
  const Eigen::VectorXd tau = Eigen::Vector2d(1.0, -1.0);
  const pb::world::ExternalWrench push{"lLeg", Eigen::Vector3d(0, 0, -0.2), Eigen::Vector3d(5, 0, 0), Eigen::Vector3d::Zero()};
  for (int i = 0; i < 100; ++i) {  // warm up: ODE sizes its step arena and contact pools
    w.setJointTorques(tau);
    w.addExternalWrench(push);
    w.step();
    w.readState(s);
  }
  pbtest::startCountingAllocations();
  for (int i = 0; i < 300; ++i) {
    w.setJointTorques(tau);
    w.addExternalWrench(push);
    w.step();
    w.readState(s);
  }
  const std::size_t allocations = pbtest::stopCountingAllocations();
  EXPECT_FALSE(w.linksTouchingGround().empty());  // contacts were exercised
  EXPECT_EQ(allocations, 0u);
}
