// Rigid-body identities the world must satisfy: mass properties, momentum from a
// known wrench, harness hold/release and free fall, pendulum period, hinge sign,
// determinism. References are derived by hand in each test.
#include <cmath>
#include <cstring>
#include <random>

#include "world_test_util.hpp"

using pb::world::ExternalWrench;
using pb::world::HarnessSettings;
using pb::world::PhysicsSettings;
using pb::world::RobotState;
using pb::world::Stepper;
using pb::world::World;
using namespace pbtest;

namespace {

constexpr double kHalfPi = 1.5707963267948966;

// URDF rpy -> rotation: R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d rpy(double r, double p, double y) {
  return (Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// base (2 kg) + sensor (0.5 kg, fixed, yawed 90 deg) + marker (massless, fixed)
// + arm (1 kg, revolute about y) + wheel (0.3 kg, continuous about y).
std::string treeUrdf() {
  return robot(
      "<link name=\"base\">" + inertial("2", "0.1 0 0", "0 0 0", "0.1", "0.2", "0.3") +
      "<collision><geometry><box size=\"0.2 0.2 0.2\"/></geometry></collision></link>\n"
      "<link name=\"sensor\">" + inertial("0.5", "0.05 0 0", "0 0 0", "0.01", "0.02", "0.03") + "</link>\n"
      "<link name=\"arm\">" + inertial("1", "0.2 0 0") + "</link>\n"
      "<link name=\"marker\"/>\n"
      "<link name=\"wheel\">" + inertial("0.3") + "</link>\n"
      "<joint name=\"sensor_mount\" type=\"fixed\"><parent link=\"base\"/><child link=\"sensor\"/>"
      "<origin xyz=\"0 0 0.2\" rpy=\"0 0 1.5707963267948966\"/></joint>\n"
      "<joint name=\"shoulder\" type=\"revolute\"><parent link=\"base\"/><child link=\"arm\"/>"
      "<origin xyz=\"0.3 0 0\"/><axis xyz=\"0 1 0\"/><limit lower=\"-2\" upper=\"2\" effort=\"40\" velocity=\"5\"/></joint>\n"
      "<joint name=\"marker_mount\" type=\"fixed\"><parent link=\"arm\"/><child link=\"marker\"/><origin xyz=\"0.1 0 0\"/></joint>\n"
      "<joint name=\"spin\" type=\"continuous\"><parent link=\"arm\"/><child link=\"wheel\"/>"
      "<origin xyz=\"0.4 0 0\"/><axis xyz=\"0 1 0\"/></joint>\n");
}

// One free body with isotropic inertia and a fixed "tip" link.
std::string freeBodyUrdf() {
  return robot("<link name=\"body\">" + inertial("2.5", "0 0 0", "0 0 0", "0.05", "0.05", "0.05") + "</link>"
               "<link name=\"tip\"/><joint name=\"t\" type=\"fixed\"><parent link=\"body\"/><child link=\"tip\"/>"
               "<origin xyz=\"0.1 0.2 -0.3\" rpy=\"0.3 0.2 0.1\"/></joint>");
}

double relErr(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - b).norm() / b.norm(); }

}  // namespace

TEST(WorldDynamics, JointOrderNamesAndLimits) {
  World w(writeUrdf("tree", treeUrdf()), zeroGravity(), HarnessSettings());
  EXPECT_EQ(w.jointNames(), (std::vector<std::string>{"shoulder", "spin"}));
  EXPECT_EQ(w.linkNames(), (std::vector<std::string>{"base", "sensor", "arm", "marker", "wheel"}));
  EXPECT_EQ(w.effortLimits()[0], 40.0);
  EXPECT_TRUE(std::isinf(w.effortLimits()[1]));
  EXPECT_EQ(w.jointLowerLimits()[0], -2.0);
  EXPECT_EQ(w.jointUpperLimits()[0], 2.0);
  EXPECT_TRUE(std::isinf(w.jointUpperLimits()[1]));
}

TEST(WorldDynamics, TotalMassComAndMergedInertiaMatchTheUrdf) {
  World w(writeUrdf("tree", treeUrdf()), zeroGravity(), HarnessSettings());
  EXPECT_DOUBLE_EQ(w.totalMass(), 3.8);
  // Zero pose, base at the origin: CoMs by hand from the URDF numbers.
  const Eigen::Vector3d c_base(0.1, 0, 0), c_sensor(0, 0.05, 0.2), c_arm(0.5, 0, 0), c_wheel(0.7, 0, 0);
  Eigen::Vector3d expected = (2 * c_base + 0.5 * c_sensor + 1 * c_arm + 0.3 * c_wheel) / 3.8;
  EXPECT_LT((w.centerOfMass() - expected).norm(), 1e-12);

  // Posed: base rotated and moved, shoulder at q.
  const double q = 0.6;
  const Eigen::Quaterniond ob(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()));
  const Eigen::Vector3d pb(0.3, -0.2, 1.1);
  w.setInitialState(pb, ob, Eigen::Vector2d(q, 1.0));
  const Eigen::Vector3d arm_local(0.3 + 0.2 * std::cos(q), 0, -0.2 * std::sin(q));
  const Eigen::Vector3d wheel_local(0.3 + 0.4 * std::cos(q), 0, -0.4 * std::sin(q));
  expected = pb + ob * ((2 * c_base + 0.5 * c_sensor + 1 * arm_local + 0.3 * wheel_local) / 3.8);
  EXPECT_LT((w.centerOfMass() - expected).norm(), 1e-12);

  // The base body holds base + sensor (+ nothing else): parallel-axis theorem by hand.
  const auto bodies = w.bodies();
  ASSERT_EQ(bodies.size(), 3u);
  EXPECT_EQ(bodies[0].link, "base");
  EXPECT_EQ(bodies[0].merged, (std::vector<std::string>{"sensor"}));
  EXPECT_EQ(bodies[1].merged, (std::vector<std::string>{"marker"}));
  EXPECT_DOUBLE_EQ(bodies[0].mass, 2.5);
  const Eigen::Vector3d c(0.08, 0.01, 0.04);  // (2 * (0.1,0,0) + 0.5 * (0,0.05,0.2)) / 2.5
  auto shift = [](double m, const Eigen::Vector3d& d) {
    return Eigen::Matrix3d(m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  const Eigen::Matrix3d i_base = Eigen::Vector3d(0.1, 0.2, 0.3).asDiagonal();
  const Eigen::Matrix3d i_sensor = Eigen::Vector3d(0.02, 0.01, 0.03).asDiagonal();  // yawed 90 deg: ixx <-> iyy
  const Eigen::Matrix3d i_local = i_base + shift(2, c_base - c) + i_sensor + shift(0.5, c_sensor - c);
  const Eigen::Matrix3d r = ob.toRotationMatrix();
  EXPECT_LT((bodies[0].inertia_world - r * i_local * r.transpose()).norm(), 1e-12);
  EXPECT_LT((bodies[0].com_world - (pb + ob * c)).norm(), 1e-12);
  // Merged link poses: marker on the arm, sensor on the base.
  const Eigen::Isometry3d marker = w.linkPose("marker");
  EXPECT_LT((marker.translation() - (pb + ob * Eigen::Vector3d(0.3 + 0.1 * std::cos(q), 0, -0.1 * std::sin(q)))).norm(), 1e-12);
  EXPECT_LT((w.linkPose("sensor").linear() - r * rpy(0, 0, kHalfPi)).norm(), 1e-12);
  const RobotState s = w.state();
  EXPECT_NEAR(s.q[0], q, 1e-12);
  EXPECT_NEAR(s.q[1], 1.0, 1e-12);
  EXPECT_LT((s.base_position - pb).norm(), 1e-12);
  EXPECT_LT(s.base_orientation.angularDistance(ob), 1e-12);
}

TEST(WorldDynamics, KnownForceGivesMomentumChange) {
  for (int substeps : {1, 4}) {
    PhysicsSettings p = zeroGravity();
    p.substeps = substeps;
    World w(writeUrdf("free", freeBodyUrdf()), p, HarnessSettings());
    w.setInitialState(Eigen::Vector3d(0, 0, 1), Eigen::Quaterniond::Identity(), Eigen::VectorXd());
    const Eigen::Vector3d f(3.0, -2.0, 5.0);
    const int n = 100;
    for (int i = 0; i < n; ++i) {
      w.addExternalWrench({"body", Eigen::Vector3d::Zero(), f, Eigen::Vector3d::Zero()});
      w.step();
    }
    const Eigen::Vector3d dp = w.totalMass() * w.centerOfMassVelocity();
    EXPECT_LT(relErr(dp, f * n * p.control_period), 1e-9) << "substeps " << substeps;
    EXPECT_LT(w.state().base_angular_velocity.norm(), 1e-12);
    // Cleared after the step: no further change.
    w.step();
    EXPECT_LT(relErr(w.totalMass() * w.centerOfMassVelocity(), f * n * p.control_period), 1e-9);
  }
}

TEST(WorldDynamics, OffsetForceOnMergedLinkGivesAngularMomentumChange) {
  World w(writeUrdf("free", freeBodyUrdf()), zeroGravity(), HarnessSettings());
  const Eigen::Quaterniond o(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, -1, 0.5).normalized()));
  w.setInitialState(Eigen::Vector3d(0.5, 0, 1), o, Eigen::VectorXd());
  // Independent FK of the tip link: tip = base * (t, R_rpy); the point is in tip coordinates.
  const Eigen::Vector3d point_in_tip(0.05, -0.02, 0.1);
  const Eigen::Vector3d point_world =
      Eigen::Vector3d(0.5, 0, 1) + o * (Eigen::Vector3d(0.1, 0.2, -0.3) + rpy(0.3, 0.2, 0.1) * point_in_tip);
  const Eigen::Vector3d f(4.0, 1.0, -2.0), couple(0.3, -0.1, 0.2);
  const auto before = w.bodies();
  w.addExternalWrench({"tip", point_in_tip, f, couple});
  w.step();
  const double h = 1e-3;
  const Eigen::Vector3d expected_dl = ((point_world - before[0].com_world).cross(f) + couple) * h;
  // ODE updates w with the inertia at the start of the step; from rest the gyroscopic term is 0.
  const Eigen::Vector3d l = before[0].inertia_world * w.state().base_angular_velocity;
  EXPECT_LT(relErr(l, expected_dl), 1e-9);
  EXPECT_LT(relErr(w.totalMass() * w.centerOfMassVelocity(), f * h), 1e-9);
}

TEST(WorldDynamics, InternalJointTorquesConserveMomentum) {
  // Zero gravity, no contact: joint torques act in equal and opposite pairs, so the
  // total linear momentum stays exactly zero and the angular momentum about the CoM
  // stays zero up to ODE's first-order integration error.
  World w(writeUrdf("tree", treeUrdf()), zeroGravity(), HarnessSettings());
  w.setInitialState(Eigen::Vector3d(0, 0, 1), Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ())),
                    Eigen::Vector2d(0.2, 0.0));
  const Eigen::Vector3d c0 = w.centerOfMass();
  double rate = 0.0, scale = 0.0, worst = 0.0;
  for (int i = 0; i < 1000; ++i) {
    w.setJointTorques(Eigen::Vector2d(0.5 * std::sin(0.01 * i), 0.2));
    w.step();
    ASSERT_LT((w.totalMass() * w.centerOfMassVelocity()).norm(), 1e-12) << "step " << i;
    ASSERT_LT((w.centerOfMass() - c0).norm(), 1e-12) << "step " << i;
    const Eigen::Vector3d c = w.centerOfMass();
    Eigen::Vector3d l = Eigen::Vector3d::Zero();
    double s = 0.0;  // magnitude scale: sum of the bodies' own |L|
    for (const auto& b : w.bodies()) {
      const Eigen::Vector3d li = b.inertia_world * b.angular_velocity_world + b.mass * (b.com_world - c).cross(b.com_velocity_world);
      l += li;
      s += li.norm();
    }
    scale = std::max(scale, s);
    worst = std::max(worst, l.norm());
    rate = std::max(rate, w.state().qd.cwiseAbs().maxCoeff());
  }
  EXPECT_GT(rate, 1.0);      // the joints did move
  EXPECT_GT(scale, 1e-2);    // and the bodies carried angular momentum
  // Measured 4e-6 of the scale (first-order rotation update and joint drift).
  EXPECT_LT(worst, 1e-4 * scale) << "worst |L| " << worst << " vs scale " << scale;
}

TEST(WorldDynamics, HarnessHoldsThenReleasesIntoFreeFall) {
  PhysicsSettings p;
  p.ground_plane = false;
  HarnessSettings hs;
  hs.enabled = true;
  hs.release_time = 1.0;  // overdamped harness (zeta 4.5, slow time constant c / k = 0.1 s): settled by then
  World w(writeUrdf("free", freeBodyUrdf()), p, hs);
  const Eigen::Vector3d anchor(0, 0, 2);
  w.setInitialState(anchor, Eigen::Quaterniond::Identity(), Eigen::VectorXd());
  const double m = w.totalMass(), g = 9.81, h = p.control_period;
  while (w.harnessActive()) {
    w.step();
    // Holds: never further than twice the static sag m g / k.
    ASSERT_LT((w.state().base_position - anchor).norm(), 2 * m * g / hs.stiffness);
  }
  EXPECT_NEAR(w.time(), 1.0, 1e-9);
  // Settled by then: the harness carries the weight (the sag is m g / k).
  EXPECT_NEAR(w.harnessWrench()[2], m * g, 1e-3 * m * g);
  EXPECT_NEAR(w.state().base_position.z(), anchor.z() - m * g / hs.stiffness, 1e-6);
  const double t_r = w.time();
  const double z_r = w.state().base_position.z(), v_r = w.state().base_linear_velocity.z();
  EXPECT_LT(std::abs(v_r), 1e-5);
  for (int i = 0; i < 500; ++i) {
    w.step();
    EXPECT_EQ(w.harnessWrench().norm(), 0.0);
    const double tau = w.time() - t_r;
    const double z = w.state().base_position.z();
    // ODE integrates semi-implicitly (v first, then x): z_n = z_r + v_r t - g t (t + h) / 2 exactly ...
    ASSERT_NEAR(z, z_r + v_r * tau - 0.5 * g * tau * (tau + h), 1e-9) << "t = " << w.time();
    // ... which is the continuous -g t^2 / 2 up to its O(h) term g h t / 2.
    ASSERT_NEAR(z - z_r - v_r * tau, -0.5 * g * tau * tau, 0.5 * g * h * tau + 1e-9);
  }
}

TEST(WorldDynamics, HarnessStaysStableWhenDampingTimesStepExceedsTheBaseInertia) {
  // c h / m = 4 and c_a h / I = 20: an explicit damper would diverge (gain > 2).
  const std::string text = robot("<link name=\"b\">" + inertial("0.5", "0 0 0", "0 0 0", "0.01", "0.01", "0.01") + "</link>");
  PhysicsSettings p;
  p.ground_plane = false;
  HarnessSettings hs;
  hs.enabled = true;
  hs.damping = 2e3;
  hs.angular_damping = 2e2;
  World w(writeUrdf("stiff", text), p, hs);
  w.setInitialState(Eigen::Vector3d(0, 0, 1), Eigen::Quaterniond::Identity(), Eigen::VectorXd());
  w.addExternalWrench({"b", Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d(50, 20, 0), Eigen::Vector3d(1, -2, 3)});
  for (int i = 0; i < 1000; ++i) {
    w.step();
    const auto s = w.state();
    ASSERT_LT((s.base_position - Eigen::Vector3d(0, 0, 1)).norm(), 0.05) << "step " << i;
    ASSERT_LT(s.base_angular_velocity.norm(), 50.0) << "step " << i;
  }
  const auto s = w.state();
  // Back at rest on the anchor, sagging by exactly m g / k.
  EXPECT_LT(s.base_angular_velocity.norm(), 1e-3);
  EXPECT_NEAR(s.base_position.z(), 1 - 0.5 * 9.81 / hs.stiffness, 1e-5);
  EXPECT_LT(s.base_position.head<2>().norm(), 1e-4);
}

TEST(WorldDynamics, PendulumPeriodMatchesSmallAngleTheory) {
  // A 1 kg, 2 cm cube 0.5 m below a hinge on a 1000 kg base held by a stiff harness.
  const std::string text = robot(
      "<link name=\"base\">" + inertial("1000", "0 0 0", "0 0 0", "40", "40", "40") + "</link>"
      "<link name=\"bob\">" + inertial("1", "0 0 -0.5", "0 0 0", "6.6666666666666667e-5", "6.6666666666666667e-5",
                                     "6.6666666666666667e-5") + "</link>"
      "<joint name=\"pivot\" type=\"revolute\"><parent link=\"base\"/><child link=\"bob\"/><axis xyz=\"0 1 0\"/>"
      "<limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"10\"/></joint>");
  PhysicsSettings p;
  p.ground_plane = false;
  HarnessSettings hs;
  hs.enabled = true;
  hs.stiffness = 1e7;
  hs.damping = 2e5;
  hs.angular_stiffness = 1e6;
  hs.angular_damping = 2e3;
  World w(writeUrdf("pendulum", text), p, hs);
  const double theta0 = 0.05;
  w.setInitialState(Eigen::Vector3d(0, 0, 2), Eigen::Quaterniond::Identity(), Eigen::VectorXd::Constant(1, theta0));
  const double d = 0.5, m = 1.0, g = 9.81;
  const double i_pivot = 6.6666666666666667e-5 + m * d * d;
  const double period = 2 * M_PI * std::sqrt(i_pivot / (m * g * d));
  // Upward zero crossings of q, linearly interpolated.
  std::vector<double> crossings;
  double q_prev = theta0, t_prev = 0.0;
  while (w.time() < 3.2 * period) {
    w.step();
    const double q = w.state().q[0];
    if (q_prev < 0.0 && q >= 0.0) crossings.push_back(t_prev + (w.time() - t_prev) * (-q_prev) / (q - q_prev));
    // Sign: gravity pulls a bob displaced by +q about +y back: a quarter period later q is ~0.
    if (std::abs(w.time() - 0.25 * period) < 0.5e-3) {
      EXPECT_NEAR(q, 0.0, 0.005);
    }
    if (std::abs(w.time() - 0.1) < 0.5e-3) {
      EXPECT_LT(q, theta0 * std::cos(2 * M_PI * 0.1 / period) + 1e-4);
      EXPECT_GT(q, theta0 * std::cos(2 * M_PI * 0.1 / period) - 1e-4);
    }
    q_prev = q;
    t_prev = w.time();
  }
  ASSERT_GE(crossings.size(), 3u);
  const double measured = (crossings.back() - crossings.front()) / (crossings.size() - 1);
  EXPECT_NEAR(measured, period, 0.01 * period);
}

TEST(WorldDynamics, ViscousJointDampingDecaysTheRate) {
  // Zero gravity, bob on a hinge of a held 1000 kg base: after a torque impulse the
  // rate decays as (1 - h d / I)^n (explicit damping torque -d qd each substep).
  // The held base still recoils (m / M = 1e-3): measured 1.0e-3 relative, tolerance 2e-3.
  const std::string text = robot(
      "<link name=\"base\">" + inertial("1000", "0 0 0", "0 0 0", "4000", "4000", "4000") + "</link>"
      "<link name=\"bob\">" + inertial("1", "0 0 -0.5", "0 0 0", "1e-4", "1e-4", "1e-4") + "</link>"
      "<joint name=\"pivot\" type=\"continuous\"><parent link=\"base\"/><child link=\"bob\"/><axis xyz=\"0 1 0\"/></joint>");
  PhysicsSettings p = zeroGravity();
  p.joint_damping = 0.5;
  p.substeps = 2;
  HarnessSettings hs;
  hs.enabled = true;
  hs.stiffness = 1e7;
  hs.damping = 2e5;
  hs.angular_stiffness = 1e8;  // the base barely reacts (the harness is implicit, so this is stable)
  hs.angular_damping = 1e6;
  World w(writeUrdf("damping", text), p, hs);
  w.setInitialState(Eigen::Vector3d(0, 0, 2), Eigen::Quaterniond::Identity(), Eigen::VectorXd::Zero(1));
  w.setJointTorques(Eigen::VectorXd::Constant(1, 10.0));
  w.step();
  w.setJointTorques(Eigen::VectorXd::Zero(1));
  const double qd0 = w.state().qd[0];
  ASSERT_GT(qd0, 0.0);
  const int n = 500;
  for (int i = 0; i < n; ++i) w.step();
  const double inertia = 0.25 + 1e-4, h = 0.5e-3;
  const double expected = qd0 * std::pow(1.0 - h * p.joint_damping / inertia, 2 * n);  // ~ e^-1
  EXPECT_NEAR(w.state().qd[0], expected, 2e-3 * expected);
}

TEST(WorldDynamics, HingeAngleAndTorqueFollowTheUrdfAxisConvention) {
  // Tilted unnormalised axis and a rotated joint origin; independent FK below.
  const std::string text = robot(
      "<link name=\"base\">" + inertial("3", "0 0 0", "0 0 0", "0.05", "0.06", "0.07") + "</link>"
      "<link name=\"link\">" + inertial("1", "0.1 0.05 0", "0 0 0", "0.01", "0.02", "0.015") + "</link>"
      "<link name=\"wheel\">" + inertial("0.5", "0 0 0", "0 0 0", "0.002", "0.002", "0.003") + "</link>"
      "<joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"link\"/>"
      "<origin xyz=\"0.1 0.2 0.3\" rpy=\"0.1 0.2 0.3\"/><axis xyz=\"1 1 0\"/>"
      "<limit lower=\"-2\" upper=\"2\" effort=\"10\" velocity=\"10\"/></joint>"
      "<joint name=\"c\" type=\"continuous\"><parent link=\"link\"/><child link=\"wheel\"/>"
      "<origin xyz=\"0.2 0 0\" rpy=\"0 0.5 0\"/><axis xyz=\"0 0 1\"/></joint>");
  World w(writeUrdf("sign", text), zeroGravity(), HarnessSettings());
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 1, 0).normalized();
  auto fk = [&](const RobotState& s, Eigen::Isometry3d& link, Eigen::Isometry3d& wheel) {
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    base.linear() = s.base_orientation.toRotationMatrix();
    base.translation() = s.base_position;
    Eigen::Isometry3d o1 = Eigen::Isometry3d::Identity(), o2 = Eigen::Isometry3d::Identity();
    o1.linear() = rpy(0.1, 0.2, 0.3);
    o1.translation() = Eigen::Vector3d(0.1, 0.2, 0.3);
    o2.linear() = rpy(0, 0.5, 0);
    o2.translation() = Eigen::Vector3d(0.2, 0, 0);
    link = base * o1 * Eigen::AngleAxisd(s.q[0], axis);
    wheel = link * o2 * Eigen::AngleAxisd(s.q[1], Eigen::Vector3d::UnitZ());
  };
  const Eigen::Quaterniond ob(Eigen::AngleAxisd(-0.3, Eigen::Vector3d(0, 1, 1).normalized()));
  w.setInitialState(Eigen::Vector3d(0, 0, 1), ob, Eigen::Vector2d(0.7, 3.0));
  Eigen::Isometry3d link, wheel;
  fk(w.state(), link, wheel);
  EXPECT_LT((w.linkPose("link").matrix() - link.matrix()).norm(), 1e-12);
  EXPECT_LT((w.linkPose("wheel").matrix() - wheel.matrix()).norm(), 1e-12);
  // Positive torques turn both joints positively; the revolute one runs into its
  // upper stop (2 rad), the continuous one past pi (ODE's angle wraps there, ours
  // must not). ODE's bodies and its hinge readings must stay consistent with the
  // FK; the tolerance is ODE's joint drift, O((w h)^2) per step before ERP pulls
  // it back (measured up to 4e-5 at w h = 7.5e-3).
  w.setJointTorques(Eigen::Vector2d(0.5, 0.05));
  double max_rate = 0.0;
  for (int i = 0; i < 1500; ++i) {
    w.step();
    const RobotState s = w.state();
    max_rate = std::max(max_rate, s.qd.cwiseAbs().maxCoeff());
    if (i == 0) {
      fk(s, link, wheel);
      EXPECT_LT((w.linkPose("link").matrix() - link.matrix()).norm(), 1e-9);
      EXPECT_LT((w.linkPose("wheel").matrix() - wheel.matrix()).norm(), 1e-9);
    }
    if (i == 50) {
      EXPECT_GT(s.qd[0], 0.0);
      EXPECT_GT(s.qd[1], 0.0);
    }
    if (i % 25 == 0 || i == 1499) {
      fk(s, link, wheel);
      const double tol = 2.0 * std::pow(max_rate * 1e-3, 2) + 1e-8;
      ASSERT_LT((w.linkPose("link").matrix() - link.matrix()).norm(), tol) << "step " << i;
      ASSERT_LT((w.linkPose("wheel").matrix() - wheel.matrix()).norm(), tol) << "step " << i;
    }
    ASSERT_LT(s.q[0], 2.0 + 0.01) << "upper stop";
  }
  const RobotState s = w.state();
  EXPECT_NEAR(s.q[0], 2.0, 0.01);   // resting on the stop
  EXPECT_NEAR(s.qd[0], 0.0, 1e-6);
  EXPECT_GT(s.q[1], M_PI + 0.5);
  EXPECT_GT(s.qd[1], 0.0);
}

namespace {

// One step with random torques; the resulting state as raw doubles.
void stepRandom(World& w, std::mt19937& rng, std::vector<double>& out) {
  std::uniform_real_distribution<double> u(-8.0, 8.0);
  Eigen::VectorXd tau(4);
  for (int k = 0; k < 4; ++k) tau[k] = u(rng);
  w.setJointTorques(tau);
  w.step();
  const RobotState t = w.state();
  out.assign({t.time, t.base_position.x(), t.base_position.y(), t.base_position.z(), t.base_orientation.w(),
              t.base_orientation.x(), t.base_orientation.y(), t.base_orientation.z(), t.base_linear_velocity.x(),
              t.base_linear_velocity.y(), t.base_linear_velocity.z(), t.base_angular_velocity.x(),
              t.base_angular_velocity.y(), t.base_angular_velocity.z()});
  for (int k = 0; k < 4; ++k) {
    out.push_back(t.q[k]);
    out.push_back(t.qd[k]);
  }
}

}  // namespace

TEST(WorldDynamics, DeterministicBitIdenticalStates) {
  for (Stepper stepper : {Stepper::WorldStep, Stepper::QuickStep}) {
    PhysicsSettings p;
    p.stepper = stepper;
    p.seed = 7;
    const std::string path = writeUrdf("biped", bipedUrdf());
    World a(path, p, HarnessSettings()), b(path, p, HarnessSettings());
    const Eigen::Vector4d q0(0.3, 0.6, -0.2, 0.4);
    a.setInitialState(Eigen::Vector3d(0, 0, 0.75), Eigen::Quaterniond::Identity(), q0);
    b.setInitialState(Eigen::Vector3d(0, 0, 0.75), Eigen::Quaterniond::Identity(), q0);
    std::mt19937 ra(42), rb(42);
    std::vector<double> sa, sb;
    bool touched = false;
    // Interleaved: the worlds share ODE's global RNG, yet each must replay exactly.
    for (int i = 0; i < 2000; ++i) {
      stepRandom(a, ra, sa);
      stepRandom(b, rb, sb);
      ASSERT_EQ(sa.size(), sb.size());
      ASSERT_EQ(std::memcmp(sa.data(), sb.data(), sa.size() * sizeof(double)), 0) << "step " << i;
      touched = touched || !a.linksTouchingGround().empty();
    }
    EXPECT_TRUE(touched);  // the run exercised contacts
  }
}
