// Task and reference objects (task.hpp, trajectory.hpp): references and their
// derivatives, tasks following moving references through the IK, the
// angular-momentum task's rows, and the per-tick contact setters.
#include <gtest/gtest.h>

#include "draco_fixture.hpp"
#include "pushbench/wblc/task.hpp"
#include "pushbench/wblc/trajectory.hpp"
#include "pushbench/wblc/wblc.hpp"

using namespace pb::wblc;
namespace pm = pb::model;

namespace {

// Central differences of a point reference's position and velocity at t.
void expectConsistentDerivatives(const PointReference& r, double t, double tol) {
  const double h = 1e-5;
  PointSample a, b, c;
  r.sample(t - h, a);
  r.sample(t, b);
  r.sample(t + h, c);
  EXPECT_LT(((c.pos - a.pos) / (2 * h) - b.vel).norm(), tol) << t;
  EXPECT_LT(((c.vel - a.vel) / (2 * h) - b.acc).norm(), tol) << t;
}

std::unique_ptr<Wblc> makeDracoWblc(const std::string& cfg) {
  return makeWblc(cfg, "tasks.yaml", draco_test::readFile(draco_test::urdfPath()), draco_test::urdfPath(),
                  Eigen::Vector3d(0, 0, -9.81), 1e-3);
}

}  // namespace

TEST(WblcReferences, MinJerkStartsAndEndsAtRestWithConsistentDerivatives) {
  MinJerkReference r;
  r.from = Eigen::Vector3d(0.1, -0.2, 0.3);
  r.to = Eigen::Vector3d(1.0, 2.0, -3.0);
  r.start = 1.0;
  r.duration = 2.0;
  PointSample s;
  for (double t : {0.5, 1.0}) {
    r.sample(t, s);
    EXPECT_EQ(s.pos, r.from);
    EXPECT_EQ(s.vel.norm() + s.acc.norm(), 0.0);
  }
  for (double t : {3.0, 4.0}) {
    r.sample(t, s);
    EXPECT_LT((s.pos - r.to).norm(), 1e-15);
    EXPECT_EQ(s.vel.norm() + s.acc.norm(), 0.0);
  }
  r.sample(2.0, s);  // midpoint of a min-jerk move: half way, peak speed 15/8 |d| / T
  EXPECT_LT((s.pos - 0.5 * (r.from + r.to)).norm(), 1e-15);
  EXPECT_NEAR(s.vel.norm(), 1.875 * (r.to - r.from).norm() / 2.0, 1e-12);
  for (double t : {1.2, 1.7, 2.3, 2.9}) expectConsistentDerivatives(r, t, 1e-6);
  r.shape = MoveShape::Cosine;
  for (double t : {1.2, 2.3}) expectConsistentDerivatives(r, t, 1e-6);
}

TEST(WblcReferences, SinusoidAddsItsAnalyticDerivativesFromItsStart) {
  HoldReference base;
  base.pos = Eigen::Vector3d(1, 2, 3);
  SinusoidReference r;
  r.base = &base;
  r.amplitude = 0.03;
  r.frequency = 0.5;
  r.start = 2.0;
  r.axis = 1;
  PointSample s;
  r.sample(1.9, s);
  EXPECT_EQ(s.pos, base.pos);
  r.sample(2.5, s);  // a quarter period: at the crest, at rest, acceleration -A w^2
  EXPECT_NEAR(s.pos.y(), 2.03, 1e-15);
  EXPECT_NEAR(s.vel.y(), 0.0, 1e-15);
  EXPECT_NEAR(s.acc.y(), -0.03 * M_PI * M_PI, 1e-15);
  EXPECT_EQ(s.pos.x(), 1.0);
  for (double t : {2.1, 2.7, 3.3}) expectConsistentDerivatives(r, t, 1e-6);
}

TEST(WblcReferences, TrajectoryPointsReturnWhatWasSet) {
  TrajectoryPointReference p;
  p.set(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(4, 5, 6), Eigen::Vector3d(7, 8, 9));
  PointSample s;
  p.sample(123.0, s);
  EXPECT_EQ(s.pos, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(s.vel, Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(s.acc, Eigen::Vector3d(7, 8, 9));
  TrajectoryPoseReference q;
  q.set(Eigen::Vector3d(1, 0, 0), Eigen::Vector4d(2, 0, 0, 0), Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 1),
        Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  PoseSample ps;
  q.sample(0.0, ps);
  EXPECT_DOUBLE_EQ(ps.rot.w(), 1.0);  // normalized
  EXPECT_EQ(ps.ang_vel, Eigen::Vector3d(0, 0, 1));
}

// Single support on the right foot; the left foot (a 6-D pose task) follows a
// reference that moves: the IK must reproduce its velocity (eq. 4) and the
// task its feed-forward acceleration, which a hold-only task would not.
TEST(WblcTasks, FramePoseFollowsAMovingReference) {
  auto w = makeDracoWblc(R"(
ik: {task_feedback: true}
tasks:
  - {name: com, type: com, kp: 100, kd: 20}
  - {name: lfoot, type: frame_pose, frame: lFootCenter, kp: [100, 100, 100, 50, 50, 50], kd: 20}
  - {name: torso, type: base_orientation, kp: 100, kd: 20}
contacts:
  list: [{frame: rFootFront}, {frame: rFootBack}]
reference:
  com: {move: {start: 100.0}}
)");
  RobotInput in = draco_test::standInput(*w);
  const auto& m = w->model();
  in.v[6 + m.jointId("lKnee")] = 0.3;
  w->reset(in);
  const int k = w->taskIndex("lfoot");
  ASSERT_GE(k, 0);
  auto& foot = dynamic_cast<TaskFramePose&>(w->task(k));
  pm::Data d(m);
  pm::forwardKinematics(m, d, in.q, in.v);
  const Eigen::Isometry3d X = pm::framePlacement(m, d, m.frameId("lFootCenter"));
  TrajectoryPoseReference ref;
  const Eigen::Vector3d lv(0.1, -0.05, 0.2), av(0.0, 0.3, -0.1), la(1.0, 0.5, -2.0), aa(0.2, 0.0, 0.4);
  const Eigen::Quaterniond rot = Eigen::Quaterniond(X.rotation()) * Eigen::Quaterniond(Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY()));
  ref.set(X.translation() + Eigen::Vector3d(0.02, 0.0, 0.03), Eigen::Vector4d(rot.w(), rot.x(), rot.y(), rot.z()), lv, av,
          la, aa);
  foot.setSource(&ref);
  in.time = 1.0;
  Eigen::VectorXd tau(m.nj);
  ASSERT_TRUE(w->step(in, tau.data()));
  const TaskState& st = w->taskStates()[static_cast<std::size_t>(k)];
  pm::Vector6d vel_ref, acc_ref;
  vel_ref << lv, av;
  acc_ref << la, aa;
  EXPECT_EQ(Eigen::VectorXd(st.xd_ref), Eigen::VectorXd(vel_ref));
  EXPECT_NEAR(st.error.head<3>().norm(), Eigen::Vector3d(0.02, 0.0, 0.03).norm(), 1e-12);
  EXPECT_NEAR(st.error.tail<3>().norm(), 0.05, 1e-12);
  pm::Vector6d kp, kd;
  kp << 100, 100, 100, 50, 50, 50;
  kd.setConstant(20);
  const pm::Vector6d expect = acc_ref + kp.cwiseProduct(st.error) + kd.cwiseProduct(vel_ref - st.J * in.v);
  EXPECT_LT((st.xdd_cmd - expect).norm(), 1e-9);
  // Feasible at its priority (contacts rank 5 + CoM 3 + foot 6 <= 16): met exactly.
  const KinematicWbc& kin = w->kinematicWbc();
  EXPECT_LT((st.J * kin.dq - st.error).norm(), 1e-9);
  EXPECT_LT((st.J * kin.qd_des - vel_ref).norm(), 1e-9);
  EXPECT_LT((st.J * kin.qdd_des + st.Jdot_v - st.xdd_cmd).norm(), 1e-9);
  // The feedback term is one switch: off, the command is the reference acceleration.
  foot.feedback = false;
  ASSERT_TRUE(w->step(in, tau.data()));
  EXPECT_EQ(Eigen::VectorXd(st.xdd_cmd), Eigen::VectorXd(acc_ref));
  // Detached: back to the pose held at reset, at rest.
  foot.setSource(nullptr);
  ASSERT_TRUE(w->step(in, tau.data()));
  EXPECT_EQ(st.xd_ref.norm(), 0.0);
  EXPECT_LT(st.error.norm(), 1e-12);
}

TEST(WblcTasks, ComFollowsAnAttachedTrajectoryPoint) {
  auto w = makeDracoWblc(draco_test::readFile(draco_test::configPath()));
  RobotInput in = draco_test::standInput(*w);
  w->reset(in);
  auto& com = dynamic_cast<TaskCom&>(w->task(w->taskIndex("com")));
  EXPECT_EQ(com.source(), &w->configuredComReference());
  TrajectoryPointReference ref;
  const Eigen::Vector3d p = w->last().com + Eigen::Vector3d(0.01, -0.02, 0.005), v(0.05, 0.1, 0.0), a(0.3, -0.2, 0.1);
  ref.set(p, v, a);
  com.setSource(&ref);
  in.time = 5.0;
  Eigen::VectorXd tau(w->model().nj);
  ASSERT_TRUE(w->step(in, tau.data()));
  EXPECT_EQ(w->last().com_des, p);
  EXPECT_EQ(w->last().vcom_des, v);
  const TaskState& st = w->taskStates()[0];
  EXPECT_LT((st.J * w->kinematicWbc().qd_des - v).norm(), 1e-9);  // top task after the contacts
}

TEST(WblcTasks, AngularMomentumTaskUsesTheCentroidalRows) {
  auto w = makeDracoWblc(R"(
ik: {task_feedback: true}
tasks:
  - {name: com, type: com, kp: 100, kd: 20}
  - {name: am, type: angular_momentum, kd: [1, 2, 3]}
contacts:
  list: [{frame: lFootFront}, {frame: lFootBack}, {frame: rFootFront}, {frame: rFootBack}]
)");
  RobotInput in = draco_test::standInput(*w);
  const auto& m = w->model();
  w->reset(in);
  for (int i = 0; i < m.nv; ++i) in.v[i] = 0.01 * (i % 5) - 0.02;
  Eigen::VectorXd tau(m.nj);
  ASSERT_TRUE(w->step(in, tau.data()));
  pm::Data d(m);
  pm::forwardKinematics(m, d, in.q, in.v);
  pm::centroidalMomentum(m, d);
  const TaskState& st = w->taskStates()[1];
  EXPECT_LT((st.J - d.A_G.bottomRows(3)).norm(), 1e-12);
  EXPECT_LT((st.Jdot_v - d.dAG_v.tail<3>()).norm(), 1e-12);
  EXPECT_GT(d.h_G.tail<3>().norm(), 1e-3);
  EXPECT_LT((st.xdd_cmd - Eigen::Vector3d(1, 2, 3).cwiseProduct(-d.h_G.tail<3>())).norm(), 1e-12);
  EXPECT_EQ(st.error.norm(), 0.0);
}

TEST(WblcContacts, PerTickCapsAndAccelerationWeights) {
  auto w = makeDracoWblc(draco_test::readFile(draco_test::configPath()));
  RobotInput in = draco_test::standInput(*w);
  w->reset(in);
  in.time = 5.0;  // configured ramps done: caps at f_max
  const int lf = w->contactIndex("lFootFront"), lb = w->contactIndex("lFootBack");
  ASSERT_GE(lf, 0);
  ASSERT_GE(lb, 0);
  EXPECT_EQ(w->contactIndex("nope"), -1);
  w->setContactCap(lf, 0.0);
  w->setContactCap(lb, 0.0);
  w->setContactAccelerationWeight(lf, 7.0);
  Eigen::VectorXd tau(w->model().nj);
  ASSERT_TRUE(w->step(in, tau.data()));
  for (const ContactOutput& o : w->last().contacts) {
    if (o.frame[0] == 'l') {
      EXPECT_EQ(o.cap, 0.0);
      EXPECT_LT(o.force.norm(), 1e-7) << o.frame;
    } else {
      EXPECT_EQ(o.cap, 1000.0);
    }
  }
  EXPECT_EQ(w->dynamicWbc().w_xc.segment<3>(0), Eigen::Vector3d::Constant(7.0));
  EXPECT_EQ(w->dynamicWbc().w_xc[3], w->config().w_contact_acc);
  w->useConfiguredContactCap(lf);
  ASSERT_TRUE(w->step(in, tau.data()));
  EXPECT_EQ(w->last().contacts[static_cast<std::size_t>(lf)].cap, 1000.0);
  EXPECT_GT(w->last().contacts[static_cast<std::size_t>(lf)].force.z(), 1.0);
  EXPECT_THROW(w->setContactCap(99, 1.0), std::invalid_argument);
  EXPECT_THROW(w->setContactCap(lf, -1.0), std::invalid_argument);
  EXPECT_THROW(w->setContactAccelerationWeight(lf, 0.0), std::invalid_argument);
}

TEST(WblcContacts, AContactLeavesTheKinematicLevel) {
  // Both feet configured; the left foot's pose task asks it to move. With the left
  // contacts in eq. (3)'s N_0 the foot cannot move; out of it (a swing foot), the
  // IK meets the foot task exactly while the right foot stays still.
  auto w = makeDracoWblc(R"(
ik: {task_feedback: true}
tasks:
  - {name: com, type: com, kp: 100, kd: 20}
  - {name: lfoot, type: frame_pose, frame: lFootCenter, kp: 100, kd: 20}
contacts:
  list: [{frame: lFootFront}, {frame: lFootBack}, {frame: rFootFront}, {frame: rFootBack}]
reference:
  com: {move: {start: 100.0}}
)");
  RobotInput in = draco_test::standInput(*w);
  const auto& m = w->model();
  w->reset(in);
  auto& foot = dynamic_cast<TaskFramePose&>(w->task(1));
  foot.holdReference().pos += Eigen::Vector3d(0.0, 0.0, 0.03);  // lift by 3 cm
  Eigen::VectorXd tau(m.nj);
  in.time = 5.0;
  const int k = 1;
  ASSERT_TRUE(w->step(in, tau.data()));
  const TaskState& st = w->taskStates()[k];
  const double stuck = (st.J * w->kinematicWbc().dq - st.error).norm();
  EXPECT_GT(stuck, 0.02);  // the contact null space holds the foot
  for (const char* f : {"lFootFront", "lFootBack"}) {
    const int i = w->contactIndex(f);
    w->setContactInKinematics(i, false);
    w->setContactCap(i, 0.0);
    EXPECT_FALSE(w->contactInKinematics(i));
  }
  ASSERT_TRUE(w->step(in, tau.data()));
  EXPECT_LT((st.J * w->kinematicWbc().dq - st.error).norm(), 1e-9);
  pm::Data d(m);
  pm::forwardKinematics(m, d, in.q, in.v);
  pm::Matrix6Xd J(6, m.nv);
  for (const char* f : {"rFootFront", "rFootBack"}) {
    pm::frameJacobian(m, d, m.frameId(f), J);
    EXPECT_LT((J.topRows<3>() * w->kinematicWbc().dq).norm(), 1e-9) << f;
  }
  w->setContactInKinematics(w->contactIndex("lFootFront"), true);
  w->setContactInKinematics(w->contactIndex("lFootBack"), true);
  ASSERT_TRUE(w->step(in, tau.data()));
  EXPECT_NEAR((st.J * w->kinematicWbc().dq - st.error).norm(), stuck, 1e-12);
  EXPECT_THROW(w->setContactInKinematics(-1, true), std::invalid_argument);
}

// The walking generator drives the WBLC every tick: CoM, pelvis and foot task
// sources, both feet's caps, W_xc and kinematic contact set follow its output.
TEST(WblcWalking, GeneratorDrivesTasksAndContacts) {
  const std::string up = draco_test::valkyrieUrdfPath();
  const std::string cfg = draco_test::valkyrieWalkConfig(0.5, 0.4);
  auto w = makeWblc(cfg, "walk.yaml", draco_test::readFile(up), up, Eigen::Vector3d(0, 0, -9.81), 1e-3);
  ASSERT_NE(w->walking(), nullptr);
  RobotInput in = draco_test::valkyrieStandInput(*w, 1.0194);
  const auto& m = w->model();
  w->reset(in);
  Eigen::VectorXd tau(m.nj);
  bool saw_swing = false;
  for (int k = 0; k <= 1300; ++k) {  // to the first swing: 0.5 + 0.675 s of double support, then 0.1 s
    in.time = 1e-3 * k;
    ASSERT_TRUE(w->step(in, tau.data())) << in.time;
    const pb::locomotion::WalkingReference& r = w->walking()->reference();
    EXPECT_EQ(w->last().com_des, r.com.pos);
    for (int s = 0; s < 2; ++s) {
      const ContactOutput& c = w->last().contacts[static_cast<std::size_t>(s)];
      EXPECT_DOUBLE_EQ(c.cap, r.foot[s].normal_force_cap);
      EXPECT_EQ(w->dynamicWbc().w_xc[6 * s], r.foot[s].contact_weight);
      EXPECT_EQ(w->contactInKinematics(s), r.foot[s].in_contact != 0);
    }
    if (r.phase == pb::locomotion::Phase::kSwing) {
      saw_swing = true;
      const int sw = r.swing_side;
      EXPECT_LT(w->last().contacts[static_cast<std::size_t>(sw)].force.norm(), 1e-9);
      const auto& foot = dynamic_cast<const TaskFramePose&>(w->task(sw));
      EXPECT_EQ(foot.reference().pos, r.foot[sw].pos);
      EXPECT_EQ(foot.reference().lin_vel, r.foot[sw].lin_vel);
    }
  }
  EXPECT_TRUE(saw_swing);
  const std::string no_map = cfg.substr(0, cfg.find("walking_map:"));
  try {
    parseConfig(no_map, "walk.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "walk.yaml: (top level): 'walking' and 'walking_map' go together");
  }
  try {
    parseConfig(cfg.substr(0, cfg.find("pelvis_task")) + "pelvis_task: com}\n", "walk.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "walk.yaml: walking_map.pelvis_task: 'com' is not a base_orientation task");
  }
}
