// Ground contact: a resting box carries its weight, friction holds and slips at
// mu m g, and the Draco2 model (when present) falls without torques.
#include <cmath>
#include <fstream>

#include "world_test_util.hpp"

using pb::world::ExternalWrench;
using pb::world::HarnessSettings;
using pb::world::PhysicsSettings;
using pb::world::TerrainBox;
using pb::world::World;
using namespace pbtest;

namespace {

std::string boxUrdf() {
  // 10 kg, 0.2 m cube: inertia m a^2 / 6.
  return robot("<link name=\"box\">" + inertial("10", "0 0 0", "0 0 0", "0.0666666666666667", "0.0666666666666667",
                                                "0.0666666666666667") +
               "<collision><geometry><box size=\"0.2 0.2 0.2\"/></geometry></collision></link>");
}

}  // namespace

TEST(WorldContact, DroppedBoxRestsWithContactForceMg) {
  PhysicsSettings p;
  World w(writeUrdf("box", boxUrdf()), p, HarnessSettings());
  w.setInitialState(Eigen::Vector3d(0, 0, 0.15), Eigen::Quaterniond::Identity(), Eigen::VectorXd());
  for (int i = 0; i < 1500; ++i) w.step();
  const double mg = 10 * 9.81;
  const auto c = w.contacts({"box"});
  ASSERT_EQ(c.size(), 1u);
  EXPECT_TRUE(c[0].in_contact);
  EXPECT_EQ(c[0].num_points, 4);
  EXPECT_NEAR(c[0].force_world.z(), mg, 0.02 * mg);
  EXPECT_LT(c[0].force_world.head<2>().norm(), 1e-3 * mg);
  EXPECT_LT(c[0].torque_world.norm(), 1e-3 * mg * 0.1);  // symmetric support: no moment about the centre
  EXPECT_EQ(w.linksTouchingGround(), std::vector<std::string>{"box"});
  // At rest, sunk by the static spring deflection m g / (4 k) (4 corner contacts).
  const auto s = w.state();
  EXPECT_LT(s.base_linear_velocity.norm(), 1e-4);
  EXPECT_NEAR(s.base_position.z(), 0.1 - mg / (4 * p.contact_stiffness), 1e-5);
}

TEST(WorldContact, GeomOffsetsFromCollisionOriginsAndCom) {
  // CoM away from the link origin; a box collision below it, rotated in yaw, and a
  // cylinder (axis along link y after a 90 deg roll) and a sphere elsewhere. At rest
  // the link origin sits where the URDF geometry says, whatever the CoM offset.
  const std::string text = robot(
      "<link name=\"b\">" + inertial("4", "0.02 -0.01 -0.1", "0.2 0 0", "0.02", "0.03", "0.04") +
      "<collision><origin xyz=\"0 0 -0.2\" rpy=\"0 0 0.3\"/><geometry><box size=\"0.3 0.2 0.06\"/></geometry></collision>"
      "<collision><origin xyz=\"0 0 0.3\"/><geometry><sphere radius=\"0.05\"/></geometry></collision></link>");
  World w(writeUrdf("offsets", text), PhysicsSettings(), HarnessSettings());
  w.setInitialState(Eigen::Vector3d(0.3, 0.1, 0.3), Eigen::Quaterniond::Identity(), Eigen::VectorXd());
  for (int i = 0; i < 800; ++i) w.step();
  const double mg = 4 * 9.81;
  // Box bottom at z = 0 (minus the sink m g / (4 k)): origin at 0.2 + 0.03.
  EXPECT_NEAR(w.state().base_position.z(), 0.23 - mg / 4e6, 1e-5);
  EXPECT_LT(w.state().base_orientation.angularDistance(Eigen::Quaterniond::Identity()), 1e-4);
  EXPECT_EQ(w.contacts({"b"})[0].num_points, 4);
  // Upside down: now the sphere (r = 0.05, 0.3 above the origin) touches and the
  // robot balances on it only if the CoM is above the contact; pin orientation with the harness.
  HarnessSettings hs;
  hs.enabled = true;
  hs.stiffness = 0.0;
  hs.damping = 0.0;
  World v(writeUrdf("offsets", text), PhysicsSettings(), hs);
  const Eigen::Quaterniond flip(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  v.setInitialState(Eigen::Vector3d(0, 0, 0.4), flip, Eigen::VectorXd());
  for (int i = 0; i < 800; ++i) v.step();
  EXPECT_NEAR(v.state().base_position.z(), 0.35 - mg / 1e6, 1e-4);
  EXPECT_EQ(v.contacts({"b"})[0].num_points, 1);
}

TEST(WorldContact, CylinderRestsOnItsSideAndOnItsFace) {
  // URDF and ODE cylinders are both along the local z axis.
  const std::string text = robot("<link name=\"c\">" + inertial("2", "0 0 0", "0 0 0", "0.01", "0.01", "0.005") +
                                 "<collision><geometry><cylinder radius=\"0.05\" length=\"0.4\"/></geometry></collision></link>");
  const double mg = 2 * 9.81;
  World up(writeUrdf("cyl", text), PhysicsSettings(), HarnessSettings());
  up.setInitialState(Eigen::Vector3d(0, 0, 0.25), Eigen::Quaterniond::Identity(), Eigen::VectorXd());
  for (int i = 0; i < 800; ++i) up.step();
  EXPECT_NEAR(up.state().base_position.z(), 0.2, 1e-3);
  EXPECT_NEAR(up.contacts({"c"})[0].force_world.z(), mg, 0.02 * mg);
  World side(writeUrdf("cyl", text), PhysicsSettings(), HarnessSettings());
  side.setInitialState(Eigen::Vector3d(0, 0, 0.08), Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX())),
                       Eigen::VectorXd());
  for (int i = 0; i < 800; ++i) side.step();
  EXPECT_NEAR(side.state().base_position.z(), 0.05, 1e-3);
  EXPECT_NEAR(side.contacts({"c"})[0].force_world.z(), mg, 0.02 * mg);
}

TEST(WorldContact, BoxOnTerrainStepAndFrictionLimit) {
  PhysicsSettings p;
  p.ground_plane = false;
  p.friction = 0.5;
  TerrainBox step;
  step.name = "step";
  step.center = Eigen::Vector3d(0, 0, 0.05);
  step.size = Eigen::Vector3d(4, 4, 0.1);
  p.terrain.push_back(step);
  const double mg = 10 * 9.81;
  for (double ratio : {0.8, 1.2}) {  // push below / above mu m g
    World w(writeUrdf("box", boxUrdf()), p, HarnessSettings());
    w.setInitialState(Eigen::Vector3d(0, 0, 0.2), Eigen::Quaterniond::Identity(), Eigen::VectorXd());
    for (int i = 0; i < 300; ++i) w.step();  // settle on the terrain top (z = 0.1)
    const double x0 = w.state().base_position.x();
    // Push at the CoM height so the box does not tip.
    for (int i = 0; i < 500; ++i) {
      w.addExternalWrench({"box", Eigen::Vector3d::Zero(), Eigen::Vector3d(ratio * p.friction * mg, 0, 0), Eigen::Vector3d::Zero()});
      w.step();
    }
    const auto s = w.state();
    EXPECT_NEAR(s.base_position.z(), 0.2, 1e-3);
    const double dx = s.base_position.x() - x0;
    if (ratio < 1) {
      EXPECT_LT(std::abs(dx), 1e-4) << "sticks";
      EXPECT_NEAR(w.contacts({"box"})[0].force_world.x(), -ratio * p.friction * mg, 0.02 * mg);
    } else {
      // Slides with a = (F - mu m g) / m over 0.5 s: dx = a t^2 / 2.
      const double a = (ratio - 1) * p.friction * 9.81;
      EXPECT_NEAR(dx, 0.5 * a * 0.25, 0.05 * 0.5 * a * 0.25) << "slips";
    }
  }
}

TEST(WorldContact, BoxRestsOnATiltedTerrainBox) {
  // A ramp tilted 20 deg about y (mu 0.9 > tan 20 deg): the box sticks aligned with it,
  // carrying m g cos(th) normal to the ramp and m g sin(th) along it.
  const double th = 20.0 * M_PI / 180.0, mg = 10 * 9.81;
  PhysicsSettings p;
  p.ground_plane = false;
  TerrainBox ramp;
  ramp.name = "ramp";
  ramp.size = Eigen::Vector3d(3, 3, 0.2);
  ramp.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(th, Eigen::Vector3d::UnitY()));
  ramp.center = Eigen::Vector3d(0, 0, 0) - ramp.orientation * Eigen::Vector3d(0, 0, 0.1);  // top face through the origin
  p.terrain.push_back(ramp);
  World w(writeUrdf("box", boxUrdf()), p, HarnessSettings());
  const Eigen::Vector3d n = ramp.orientation * Eigen::Vector3d::UnitZ();
  w.setInitialState(0.1005 * n, ramp.orientation, Eigen::VectorXd());
  for (int i = 0; i < 1000; ++i) w.step();
  const auto s = w.state();
  EXPECT_LT(s.base_linear_velocity.norm(), 1e-4);
  EXPECT_LT(s.base_orientation.angularDistance(ramp.orientation), 1e-3);
  EXPECT_NEAR(s.base_position.dot(n), 0.1, 1e-4);
  const Eigen::Vector3d f = w.contacts({"box"})[0].force_world;
  EXPECT_NEAR(f.dot(n), mg * std::cos(th), 0.02 * mg);
  EXPECT_NEAR((f - f.dot(n) * n).norm(), mg * std::sin(th), 0.02 * mg);
  EXPECT_NEAR(f.z(), mg, 0.02 * mg);
  // A sensor at the box frame reads the same wrench in its own axes: the normal force along
  // the box's z, the friction along its x (the box is aligned with the ramp), about its origin.
  pb::world::ContactReading c;
  w.readContact(w.linkId("box"), c);
  const Eigen::Matrix3d R = w.linkPose("box").linear();
  EXPECT_LT((c.force_link - R.transpose() * c.force_world).norm(), 1e-12 * mg);
  EXPECT_LT((c.torque_link - R.transpose() * c.torque_world).norm(), 1e-12 * mg);
  EXPECT_NEAR(c.force_link.z(), mg * std::cos(th), 0.02 * mg);
  EXPECT_NEAR(std::abs(c.force_link.x()), mg * std::sin(th), 0.02 * mg);
  EXPECT_LT(std::abs(c.force_link.y()), 1e-3 * mg);
}

namespace {

// Newton for the whole robot, one substep per step: the contact forces read back
// (feedback of every contact joint), the harness wrench, gravity and nothing else
// change the total momentum: M (v_com+ - v_com) / h = sum F_contact + F_harness + M g.
void expectMomentumBalance(World& w, int steps, const Eigen::VectorXd& tau, double& worst_rel, int& contact_steps) {
  std::vector<std::string> owners;
  for (const auto& b : w.bodies()) owners.push_back(b.link);
  const double m = w.totalMass(), h = 1e-3, mg = m * 9.81;
  for (int i = 0; i < steps; ++i) {
    const Eigen::Vector3d p0 = m * w.centerOfMassVelocity();
    w.setJointTorques(tau);
    w.step();
    Eigen::Vector3d f = w.harnessWrench().head<3>() + Eigen::Vector3d(0, 0, -mg);
    bool any = false;
    for (const auto& c : w.contacts(owners)) {
      f += c.force_world;
      any = any || c.in_contact;
    }
    contact_steps += any;
    const Eigen::Vector3d dp = m * w.centerOfMassVelocity() - p0;
    worst_rel = std::max(worst_rel, (dp / h - f).norm() / mg);
  }
}

}  // namespace

TEST(WorldContact, ContactForcesReadBackBalanceTheMomentumChange) {
  HarnessSettings hs;
  hs.enabled = true;
  hs.release_time = 0.2;
  World w(writeUrdf("biped", bipedUrdf()), PhysicsSettings(), hs);
  w.setInitialState(Eigen::Vector3d(0, 0, 0.73), Eigen::Quaterniond::Identity(), Eigen::Vector4d(0.3, 0.6, -0.2, 0.4));
  double worst = 0.0;
  int contact_steps = 0;
  expectMomentumBalance(w, 1500, Eigen::Vector4d(2, -3, 1, 4), worst, contact_steps);
  EXPECT_GT(contact_steps, 500);
  EXPECT_LT(worst, 1e-9);
}

TEST(WorldContact, Draco2FallsWithoutTorques) {
  const std::string path = std::string(PB_SOURCE_DIR) + "/robots/draco2/draco2.urdf";
  if (!std::ifstream(path)) GTEST_SKIP() << "no " << path;
  for (auto stepper : {pb::world::Stepper::WorldStep, pb::world::Stepper::QuickStep}) {
    HarnessSettings hs;
    hs.enabled = true;
    hs.release_time = 0.2;
    PhysicsSettings p;
    p.stepper = stepper;
    World w(path, p, hs);
    EXPECT_EQ(w.jointNames().size(), 10u);
    // The standing posture of the reference sim (robot-facts A6: hip pitch -0.785,
    // knee 1.3565, ankle 1.0), by joint name; then lower the robot until its lowest
    // link frame is 5 cm above the ground.
    Eigen::VectorXd q = Eigen::VectorXd::Zero(10);
    const auto& names = w.jointNames();
    auto ends = [](const std::string& s, const std::string& e) {
      return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
    };
    for (size_t j = 0; j < names.size(); ++j) {
      if (ends(names[j], "HipPitch")) q[j] = -0.785;
      if (ends(names[j], "Knee")) q[j] = 1.3565;
      if (ends(names[j], "Ankle")) q[j] = 1.0;
    }
    w.setInitialState(Eigen::Vector3d(0, 0, 3), Eigen::Quaterniond::Identity(), q);
    double lowest = 1e9;
    for (const auto& l : w.linkNames()) lowest = std::min(lowest, w.linkPose(l).translation().z());
    const double z0 = 3 - lowest + 0.05;
    w.setInitialState(Eigen::Vector3d(0, 0, z0), Eigen::Quaterniond::Identity(), q);
    for (int i = 0; i < 200; ++i) w.step();
    EXPECT_NEAR(w.state().base_position.z(), z0, 0.03) << "held by the harness";
    double worst = 0.0;
    int contact_steps = 0;
    expectMomentumBalance(w, 1300, Eigen::VectorXd::Zero(10), worst, contact_steps);
    EXPECT_GT(contact_steps, 1000);
    EXPECT_LT(worst, 1e-9) << "momentum balance with the contact forces read back";
    EXPECT_LT(w.state().base_position.z(), z0 - 0.2) << "falls after release";
    EXPECT_GT(w.state().base_position.z(), 0.0) << "stays above the ground";
  }
}
