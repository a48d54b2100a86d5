// Bad URDFs and bad calls end in a one-line WorldError naming the file and the place; never an abort.
#include <ode/ode.h>

#include "world_test_util.hpp"

using pb::world::HarnessSettings;
using pb::world::PhysicsSettings;
using pb::world::World;
using pb::world::WorldError;
using namespace pbtest;

namespace {

// Expects construction to throw a WorldError whose message contains the file and every fragment.
void expectError(const std::string& path, const std::vector<std::string>& fragments, PhysicsSettings p = PhysicsSettings()) {
  try {
    World w(path, p, HarnessSettings());
    ADD_FAILURE() << "no error for " << path;
  } catch (const WorldError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    for (const auto& f : fragments) EXPECT_NE(msg.find(f), std::string::npos) << "'" << f << "' not in: " << msg;
  }
}

std::string twoLinks(const std::string& child_inertial, const std::string& child_extra = "",
                     const std::string& joint_type = "revolute") {
  return robot("<link name=\"base\">" + inertial("1") + "</link>\n<link name=\"arm\">" + child_inertial + child_extra +
               "</link>\n<joint name=\"j\" type=\"" + joint_type +
               "\"><parent link=\"base\"/><child link=\"arm\"/><axis xyz=\"0 1 0\"/>"
               "<limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"1\"/></joint>");
}

}  // namespace

TEST(WorldUrdf, MissingFile) { expectError(::testing::TempDir() + "does_not_exist.urdf", {"cannot read the file"}); }

TEST(WorldUrdf, BadXml) {
  expectError(writeUrdf("badxml", "<robot name=\"t\"><link name=\"a\"></robot>"), {"XML error"});
}

TEST(WorldUrdf, ZeroMassOnMovingLink) { expectError(writeUrdf("zero", twoLinks(inertial("0"))), {"link 'arm'", "mass is zero"}); }

TEST(WorldUrdf, NoInertialOnMovingLink) { expectError(writeUrdf("noinertial", twoLinks("")), {"link 'arm'", "mass is zero"}); }

TEST(WorldUrdf, NanMass) { expectError(writeUrdf("nan", twoLinks(inertial("nan"))), {"link 'arm'", "mass is NaN"}); }

TEST(WorldUrdf, InfiniteMass) { expectError(writeUrdf("inf", twoLinks(inertial("inf"))), {"link 'arm'", "mass is infinite"}); }

TEST(WorldUrdf, NegativeMass) { expectError(writeUrdf("neg", twoLinks(inertial("-2"))), {"link 'arm'", "mass is negative"}); }

TEST(WorldUrdf, UnparsableMass) {
  expectError(writeUrdf("abc", twoLinks(inertial("1.0kg"))), {"link 'arm'", "'1.0kg' is not a number"});
}

TEST(WorldUrdf, NonPositiveDefiniteInertia) {
  expectError(writeUrdf("npd", twoLinks(inertial("1", "0 0 0", "0 0 0", "0.01", "0.01", "0.01", "0.05"))),
              {"link 'arm'", "not positive definite"});
  expectError(writeUrdf("npd2", twoLinks(inertial("1", "0 0 0", "0 0 0", "-0.01"))), {"link 'arm'", "not positive definite"});
}

TEST(WorldUrdf, MissingInertiaElement) {
  expectError(writeUrdf("noinertia", twoLinks("<inertial><mass value=\"1\"/></inertial>")), {"link 'arm'", "<inertia>"});
}

TEST(WorldUrdf, MeshOnlyCollisionIsAnErrorUnlessSkipped) {
  const std::string mesh =
      "<collision><geometry><mesh filename=\"package://foo/arm.stl\"/></geometry></collision>";
  const std::string path = writeUrdf("mesh", twoLinks(inertial("1"), mesh));
  expectError(path, {"link 'arm'", "arm.stl", "not supported"});
  PhysicsSettings p;
  p.skip_mesh_collisions = true;
  World w(path, p, HarnessSettings());
  EXPECT_EQ(w.jointNames().size(), 1u);
}

TEST(WorldUrdf, UnknownAndUnsupportedJointTypes) {
  expectError(writeUrdf("hinge", twoLinks(inertial("1"), "", "hinge")), {"joint 'j'", "unknown joint type 'hinge'"});
  expectError(writeUrdf("prism", twoLinks(inertial("1"), "", "prismatic")), {"joint 'j'", "not supported"});
}

TEST(WorldUrdf, NoRootAndSeveralRoots) {
  const std::string cycle = robot("<link name=\"a\">" + inertial("1") + "</link><link name=\"b\">" + inertial("1") +
                                  "</link><joint name=\"ab\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>"
                                  "<joint name=\"ba\" type=\"fixed\"><parent link=\"b\"/><child link=\"a\"/></joint>");
  expectError(writeUrdf("cycle", cycle), {"no root link"});
  const std::string two = robot("<link name=\"a\">" + inertial("1") + "</link><link name=\"b\">" + inertial("1") + "</link>");
  expectError(writeUrdf("tworoots", two), {"several root links"});
}

TEST(WorldUrdf, JointToMissingLink) {
  const std::string text = robot("<link name=\"a\">" + inertial("1") +
                                 "</link><joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"zz\"/></joint>");
  expectError(writeUrdf("missinglink", text), {"joint 'j'", "'zz' does not exist"});
}

TEST(WorldUrdf, ZeroMassRootIsFineWhenAMassiveLinkIsFixedToIt) {
  const std::string text = robot("<link name=\"root\"/><link name=\"pelvis\">" + inertial("3") +
                                 "</link><joint name=\"f\" type=\"fixed\"><parent link=\"root\"/><child link=\"pelvis\"/></joint>");
  World w(writeUrdf("zeroroot", text), zeroGravity(), HarnessSettings());
  EXPECT_DOUBLE_EQ(w.totalMass(), 3.0);
  ASSERT_EQ(w.bodies().size(), 1u);
  EXPECT_EQ(w.bodies()[0].link, "root");
}

TEST(WorldUrdf, BadSettings) {
  const std::string path = writeUrdf("settings", twoLinks(inertial("1")));
  PhysicsSettings p;
  p.control_period = 0.0;
  expectError(path, {"physics.control_period"}, p);
  p = PhysicsSettings();
  p.contact_stiffness = -1;
  expectError(path, {"physics.contact_stiffness"}, p);
  p = PhysicsSettings();
  p.substeps = 0;
  expectError(path, {"physics.substeps"}, p);
}

TEST(WorldUrdf, BadCallsThrow) {
  const std::string path = writeUrdf("calls", twoLinks(inertial("1")));
  World w(path, zeroGravity(), HarnessSettings());
  EXPECT_THROW(w.setJointTorques(Eigen::VectorXd::Zero(3)), WorldError);
  EXPECT_THROW(w.setJointTorques(Eigen::VectorXd::Constant(1, std::nan(""))), WorldError);
  EXPECT_THROW(w.linkPose("nope"), WorldError);
  EXPECT_THROW(w.addExternalWrench({"nope", {}, {}, {}}), WorldError);
  EXPECT_THROW(w.contacts({"nope"}), WorldError);
  EXPECT_THROW(w.setInitialState(Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), Eigen::VectorXd::Constant(1, 2.0)),
               WorldError);  // outside [-1, 1]
  EXPECT_THROW(w.setInitialState(Eigen::Vector3d::Zero(), Eigen::Quaterniond(2, 0, 0, 0), Eigen::VectorXd::Zero(1)),
               WorldError);
  try {
    w.setJointTorques(Eigen::VectorXd::Zero(3));
  } catch (const WorldError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": setJointTorques: expected 1 torques, got 3");
  }
}

// The backstop: an invalid call straight into ODE reaches our debug handler and
// throws instead of abort()ing the process.
TEST(WorldUrdf, OdeAssertionsThrowInsteadOfAborting) {
  World w(writeUrdf("ode", twoLinks(inertial("1"))), zeroGravity(), HarnessSettings());
  dWorldID ow = dWorldCreate();
  dBodyID b = dBodyCreate(ow);
  dMass m;
  dMassSetZero(&m);
  m.mass = -1.0;
  EXPECT_THROW(dBodySetMass(b, &m), WorldError);
  dWorldDestroy(ow);
}
