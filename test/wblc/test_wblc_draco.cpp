// The WBLC tick on the Draco2 model, checked against physical identities
// computed independently (RNEA, Newton's law on the CoM) and the ABI glue.
#include <abi_create_info.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "draco_fixture.hpp"
#include "pushbench/wblc/plugin_glue.hpp"

using namespace pb::wblc;
namespace pm = pb::model;

namespace {
// The shipped config with `from` replaced by `to` (or `extra` appended).
std::unique_ptr<Wblc> makeDraco(const std::string& extra_yaml = "", const std::string& from = "", const std::string& to = "") {
  std::string text = draco_test::readFile(draco_test::configPath());
  if (!from.empty()) text.replace(text.find(from), from.size(), to);
  return makeWblc(text + extra_yaml, draco_test::configPath(),
                  draco_test::readFile(draco_test::urdfPath()), draco_test::urdfPath(), Eigen::Vector3d(0, 0, -9.81), 1e-3);
}
}  // namespace

TEST(WblcDraco, TickSatisfiesTheDynamicsAndContactModel) {
  auto w = makeDraco();
  RobotInput in = draco_test::standInput(*w);
  w->reset(in);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (int i = 0; i < in.v.size(); ++i) in.v[i] = u(rng);
  in.time = 3.0;  // caps ramped up, CoM move running
  Eigen::VectorXd tau(w->model().nj);
  ASSERT_TRUE(w->step(in, tau.data()));
  const TickOutput& o = w->last();
  const auto& m = w->model();

  // (1) with the planned qdd*, F*: RNEA(q, v, qdd*) - J_c^T F* = [0; tau_ff].
  pm::Data d(m);
  pm::forwardKinematics(m, d, in.q, in.v);
  Eigen::VectorXd gen = pm::rnea(m, d, in.q, in.v, o.qdd_star);
  Eigen::Vector3d fsum = Eigen::Vector3d::Zero();
  for (const ContactOutput& c : o.contacts) {
    Eigen::Matrix3Xd Jp(3, m.nv);
    pm::Matrix6Xd J6(6, m.nv);
    pm::frameJacobian(m, d, m.frameId(c.frame), J6);
    gen -= J6.topRows<3>().transpose() * c.force;
    fsum += c.force;
  }
  EXPECT_LT(gen.head<6>().norm(), 1e-7 * (1.0 + o.tau_ff.norm()));
  EXPECT_LT((gen.tail(m.nj) - o.tau_ff).norm(), 1e-7 * (1.0 + o.tau_ff.norm()));

  // (2) Newton on the CoM: sum F = m (pdd_com - g), pdd_com = J_com qdd* + Jdot_com v.
  pm::centerOfMass(m, d);
  const Eigen::Vector3d pdd = d.J_com * o.qdd_star + d.dJcom_v;
  EXPECT_LT((fsum - m.total_mass * (pdd - m.gravity)).norm(), 1e-6 * m.total_mass * 9.81);

  // (3) every planned force lies in its inscribed pyramid, below its cap.
  for (const ContactOutput& c : o.contacts) {
    EXPECT_GE(c.force.z(), -1e-7);
    EXPECT_LE(c.force.z(), c.cap + 1e-7);
    EXPECT_LE(std::abs(c.force.x()), 0.7 / std::sqrt(2.0) * c.force.z() + 1e-7);
    EXPECT_LE(std::abs(c.force.y()), 0.7 / std::sqrt(2.0) * c.force.z() + 1e-7);
  }
  // (4) torques within the effort limits; command = tau_ff + Kp e + Kd edot.
  for (int j = 0; j < m.nj; ++j) EXPECT_LE(std::abs(o.tau_ff[j]), m.effort_limit[j] + 1e-6);
  const Eigen::VectorXd e = pm::difference(m, in.q, o.q_des).tail(m.nj);
  const Eigen::VectorXd pd = w->jointKp().cwiseProduct(e) + w->jointKd().cwiseProduct(o.qd_des.tail(m.nj) - in.v.tail(m.nj));
  EXPECT_LT((o.tau_cmd - o.tau_ff - pd).norm(), 1e-9);
  EXPECT_LT((tau - o.tau_cmd).norm(), 1e-15);
  // (5) the kinematic level keeps the contacts still.
  EXPECT_FALSE(o.qp_fail);
  EXPECT_EQ(o.qp_status, pb::qp::Status::Optimal);
}

TEST(WblcDraco, QuasiStaticStandCarriesTheWeight) {
  // CoM held where it is (move far in the future), at rest: no task error, so the
  // QP plans only support; the forces then carry the weight, split between the
  // feet, up to the small base sag that the W_F-normal / W_qdd trade-off allows.
  auto w = makeDraco("", "start: 0.0, duration: 3.0", "start: 100.0, duration: 3.0");
  RobotInput in = draco_test::standInput(*w);
  w->reset(in);
  in.time = 3.0;
  Eigen::VectorXd tau(w->model().nj);
  ASSERT_TRUE(w->step(in, tau.data()));
  const double mg = w->model().total_mass * 9.81;
  Eigen::Vector3d fl = Eigen::Vector3d::Zero(), fr = Eigen::Vector3d::Zero();
  for (const ContactOutput& c : w->last().contacts) (c.frame[0] == 'l' ? fl : fr) += c.force;
  EXPECT_NEAR((fl + fr).z(), mg, 0.03 * mg);
  EXPECT_NEAR(fl.z(), fr.z(), 0.05 * mg);  // symmetric robot, symmetric pose
  EXPECT_LT((fl + fr).head<2>().norm(), 0.02 * mg);
}

TEST(WblcDraco, KinematicLevelIsEq4WithoutTaskFeedback) {
  // At rest, CoM reference held (move far ahead), CoM displaced 2 cm in y from it.
  // Eq. (4): the task acceleration is the reference's (0), so J_com qdd^d = 0 while
  // dq still carries the position error; with task feedback J_com qdd^d = kp e.
  std::string text = draco_test::readFile(draco_test::configPath());
  text.replace(text.find("start: 0.0, duration: 3.0"), 25, "start: 100.0, duration: 3.0");
  const pm::Model m = pm::buildModelFromUrdfFile(draco_test::urdfPath());
  WblcConfig with = parseConfig(text, "wblc.yaml");
  ASSERT_TRUE(with.task_feedback);
  WblcConfig without = with;
  without.task_feedback = false;
  for (const WblcConfig* c : {&without, &with}) {
    Wblc w(*c, m, 1e-3);
    RobotInput in = draco_test::standInput(w);
    w.reset(in);
    in.q[1] -= 0.02;
    in.time = 3.0;
    Eigen::VectorXd tau(m.nj);
    ASSERT_TRUE(w.step(in, tau.data()));
    pm::Data d(m);
    pm::forwardKinematics(m, d, in.q, in.v);
    pm::centerOfMass(m, d);
    const Eigen::Vector3d acc = d.J_com * w.last().qdd_des;
    const Eigen::Vector3d dx = d.J_com * w.kinematicWbc().dq;
    EXPECT_NEAR(dx.y(), 0.02, 1e-3);  // the position level sees the error either way
    const double expected = c->task_feedback ? c->tasks[0].kp.y() * 0.02 : 0.0;
    EXPECT_NEAR(acc.y(), expected, 0.05 * c->tasks[0].kp.y() * 0.02) << "task_feedback " << c->task_feedback;
  }
}

TEST(WblcDraco, ForceReferenceCarriesTheComFeedForward) {
  // Paper weights (W_F 1.0 against W_qdd 10), CoM reference a lateral sinusoid,
  // 0.03 m at 0.5 Hz, at its peak acceleration -A w^2 = -0.296 m/s^2 (t = 0.5 s),
  // robot at rest on the reference.
  // Pulling W_F toward zero, the QP plans only a fraction of the lateral force
  // M_r ydd^d the reference needs; pulling it toward the CoM feed-forward share
  // (with qdd^d in the floating rows of the input), it plans it.
  const std::string path = std::string(PB_SOURCE_DIR) + "/robots/draco2/paper/wblc.yaml";
  std::string text = draco_test::readFile(path);
  const std::string move = "move: {start: 0.0, duration: 3.0, shape: min_jerk}";
  text.replace(text.find(move), move.size(),
               "move: {start: 100.0, duration: 3.0, shape: min_jerk}\n    sinusoid: {amplitude: 0.03, frequency: 0.5, axis: y, start: 0.0}");
  const pm::Model m = pm::buildModelFromUrdfFile(draco_test::urdfPath());
  const double ydd = -0.03 * M_PI * M_PI;
  double fy[2];
  for (int k = 0; k < 2; ++k) {
    WblcConfig c = parseConfig(text, path);
    c.force_reference_com = c.floating_base_feedforward = (k == 1);
    Wblc w(c, m, 1e-3);
    RobotInput in = draco_test::standInput(w);
    w.reset(in);
    in.q[1] += 0.03;  // the whole robot translated onto the reference: no tracking error
    in.time = 0.5;
    Eigen::VectorXd tau(m.nj);
    ASSERT_TRUE(w.step(in, tau.data()));
    fy[k] = 0.0;
    for (const ContactOutput& o : w.last().contacts) fy[k] += o.force.y();
  }
  const double need = m.total_mass * ydd;
  std::cout << "lateral force planned / M_r ydd^d: zero reference " << fy[0] / need << ", CoM feed-forward " << fy[1] / need << "\n";
  EXPECT_LT(std::abs(fy[0] / need), 0.5);
  EXPECT_NEAR(fy[1] / need, 1.0, 0.1);
}

TEST(WblcDraco, BackendsAgree) {
  auto a = makeDraco();
  auto b = makeDraco("", "solver: goldfarb_idnani", "solver: nlopt_slsqp");
  RobotInput in = draco_test::standInput(*a);
  a->reset(in);
  b->reset(in);
  in.time = 3.0;
  Eigen::VectorXd ta(a->model().nj), tb(b->model().nj);
  ASSERT_TRUE(a->step(in, ta.data()));
  ASSERT_TRUE(b->step(in, tb.data()));
  EXPECT_LT((ta - tb).norm(), 1e-4 * (1.0 + ta.norm()));
  for (std::size_t i = 0; i < a->last().contacts.size(); ++i)
    EXPECT_LT((a->last().contacts[i].force - b->last().contacts[i].force).norm(), 1e-3);
}

TEST(WblcDraco, GainsAreChangeableBetweenTicks) {
  auto w = makeDraco();
  RobotInput in = draco_test::standInput(*w);
  w->reset(in);
  in.q[7 + 3] += 0.05;  // joint error
  in.time = 3.0;
  const int nj = w->model().nj;
  Eigen::VectorXd t1(nj), t2(nj);
  w->step(in, t1.data());
  const Eigen::VectorXd qdd1 = w->last().qdd_cmd;
  Eigen::VectorXd kp = w->nominalQpKp(), kd = w->nominalQpKd();
  kp *= 2.0;
  w->setQpGains(kp, kd);
  EXPECT_EQ(w->qpKp(), kp);
  w->step(in, t2.data());
  // qdd_cmd actuated rows change by exactly the extra K_p^h e (same state, same e).
  const Eigen::VectorXd e = w->kinematicWbc().dq.tail(nj);
  EXPECT_LT((w->last().qdd_cmd.tail(nj) - qdd1.tail(nj) - w->nominalQpKp().cwiseProduct(e)).norm(), 1e-6);
  EXPECT_THROW(w->setQpGains(Eigen::VectorXd::Zero(3), kd), std::invalid_argument);
  // q^P is the state of the previous tick.
  EXPECT_EQ(w->previousQ(), in.q);
}

TEST(WblcDraco, FailedQpHoldsASafeCommand) {
  // The QP is always feasible (zero forces + free fall satisfy it), so the failure
  // is an iteration cap of 1 with several constraints to activate.
  std::string cfg_text = draco_test::readFile(draco_test::configPath());
  cfg_text.replace(cfg_text.find("solver: goldfarb_idnani"), 23, "solver: goldfarb_idnani\n  max_iterations: 1");
  pm::Model m = pm::buildModelFromUrdfFile(draco_test::urdfPath());
  Wblc w(parseConfig(cfg_text, "wblc.yaml"), m, 1e-3);
  RobotInput in = draco_test::standInput(w);
  w.reset(in);
  in.time = 0.0;  // caps at 0 (ramp start): every normal-force cap must become active

  Eigen::VectorXd tau(m.nj);
  EXPECT_FALSE(w.step(in, tau.data()));
  EXPECT_TRUE(w.last().qp_fail);
  EXPECT_TRUE(tau.allFinite());
  // First tick: gravity torques S g (+ PD, zero here up to the IK's first step).
  pm::Data d(w.model());
  const Eigen::VectorXd g = pm::computeGravity(w.model(), d, in.q).tail(m.nj);
  EXPECT_LT((w.last().tau_ff - g).norm(), 1e-9);
  const auto& names = w.telemetry().names();
  const auto it = std::find(names.begin(), names.end(), "qp.fail");
  ASSERT_NE(it, names.end());
  EXPECT_EQ(w.telemetry().values()[static_cast<std::size_t>(it - names.begin())], 1.0);
}

TEST(WblcDraco, BadConfigAgainstTheModel) {
  try {
    makeDraco("\nbogus_key: 1\n");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("bogus_key: unknown key"), std::string::npos);
  }
  const std::string bad_frame = "tasks: [{name: c, type: com}]\ncontacts: {list: [{frame: nowhere}]}\n";
  pm::Model m = pm::buildModelFromUrdfFile(draco_test::urdfPath());
  try {
    Wblc w(parseConfig(bad_frame, "c.yaml"), m, 1e-3);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "c.yaml: contacts.list.0.frame: 'nowhere' is not a frame of the model");
  }
}

TEST(WblcGlue, AbiTableRunsWblcFixed) {
  const std::string urdf = draco_test::readFile(draco_test::urdfPath());
  const std::string cfg = draco_test::readFile(draco_test::configPath());
  const std::string up = draco_test::urdfPath(), cp = draco_test::configPath();
  pm::Model m = pm::buildModelFromUrdfFile(up);
  // Host order: reversed model order, to exercise the name mapping.
  std::vector<std::string> host_names(m.joint_names.rbegin(), m.joint_names.rend());
  const pbtest::AbiCreateInfo create_info(urdf, up, host_names, {}, cfg, cp);
  const pb_controller_api api = PluginGlue<WblcController>::table("wblc_fixed", "1", "test");
  char err[256] = "";
  pb_controller* c = api.create(create_info.get(), err, sizeof err);
  ASSERT_NE(c, nullptr) << err;

  // State: the stand pose, rotated 90 deg about z, moving with a world twist.
  Wblc ref(parseConfig(cfg, cp), m, 1e-3);
  RobotInput in = draco_test::standInput(ref);
  const Eigen::Quaterniond qb(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  in.q.segment<4>(3) << qb.w(), qb.x(), qb.y(), qb.z();
  std::vector<double> q(host_names.size()), qd(host_names.size(), 0.0), tau(host_names.size());
  for (std::size_t i = 0; i < host_names.size(); ++i) q[i] = in.q[7 + m.jointId(host_names[i])];
  pb_state s{};
  s.struct_size = sizeof s;
  s.num_joints = static_cast<uint32_t>(host_names.size());
  s.time = 0.0;
  for (int k = 0; k < 3; ++k) s.base_position[k] = in.q[k];
  s.base_orientation[0] = qb.w();
  s.base_orientation[1] = qb.x();
  s.base_orientation[2] = qb.y();
  s.base_orientation[3] = qb.z();
  s.base_linear_velocity[0] = 0.1;  // world x = base -y after the 90 deg yaw
  s.base_angular_velocity[2] = 0.2;
  s.q = q.data();
  s.qd = qd.data();
  ASSERT_EQ(api.reset(c, &s), PB_OK) << api.last_error(c);
  pb_command cmd{};
  cmd.struct_size = sizeof cmd;
  cmd.num_joints = static_cast<uint32_t>(host_names.size());
  cmd.tau = tau.data();
  s.time = 3.0;
  ASSERT_EQ(api.step(c, &s, &cmd), PB_OK) << api.last_error(c);

  // The same tick straight on a Wblc with the converted state gives the same torques.
  in.v.head<3>() = qb.toRotationMatrix().transpose() * Eigen::Vector3d(0.1, 0, 0);
  in.v.segment<3>(3) = Eigen::Vector3d(0, 0, 0.2);  // z axis unchanged by a yaw
  EXPECT_NEAR(in.v[1], -0.1, 1e-12);
  ref.reset(in);
  in.time = 3.0;
  Eigen::VectorXd tau_ref(m.nj);
  ref.step(in, tau_ref.data());
  for (std::size_t i = 0; i < host_names.size(); ++i) EXPECT_NEAR(tau[i], tau_ref[m.jointId(host_names[i])], 1e-9);

  pb_telemetry tel{};
  ASSERT_EQ(api.telemetry(c, &tel), PB_OK);
  std::vector<std::string> names(tel.names, tel.names + tel.count);
  for (const char* must : {"tick_us", "qp.status", "qp.iterations", "qp.fail", "com.des.x", "com.z", "fc.lFootFront.z",
                           "gain.kp_h.lKnee", "gain.kd_h.rAnkle"})
    EXPECT_NE(std::find(names.begin(), names.end(), must), names.end()) << must;
  EXPECT_EQ(tel.values[std::find(names.begin(), names.end(), "gain.kp_h.lKnee") - names.begin()], 150.0);

  // Bad input crosses as a status + message, never as an exception or NaN.
  s.base_orientation[0] = s.base_orientation[1] = s.base_orientation[2] = s.base_orientation[3] = 0.0;
  EXPECT_EQ(api.step(c, &s, &cmd), PB_ERROR);
  EXPECT_NE(std::string(api.last_error(c)).find("base_orientation"), std::string::npos);
  api.destroy(c);

  std::string bad = cfg;
  bad.replace(bad.find("kp_h: 150"), 9, "kp_h: nope");
  const pbtest::AbiCreateInfo bad_info(urdf, up, host_names, {}, bad, cp);
  EXPECT_EQ(api.create(bad_info.get(), err, sizeof err), nullptr);
  EXPECT_NE(std::string(err).find("qp.kp_h: must be a number, got 'nope'"), std::string::npos) << err;
}

TEST(WblcDraco, MassWeightedJointPd) {
  auto w = makeDraco("", "  form: plain\n", "  form: mass_weighted\n");
  RobotInput in = draco_test::standInput(*w);
  w->reset(in);
  in.q[7 + 2] += 0.03;
  in.v[6 + 4] = 0.2;
  in.time = 3.0;
  Eigen::VectorXd tau(w->model().nj);
  ASSERT_TRUE(w->step(in, tau.data()));
  const auto& m = w->model();
  const TickOutput& o = w->last();
  pm::Data d(m);
  pm::forwardKinematics(m, d, in.q, in.v);
  pm::crba(m, d, in.q);
  Eigen::VectorXd pd = Eigen::VectorXd::Zero(m.nv);
  const Eigen::VectorXd e = pm::difference(m, in.q, o.q_des).tail(m.nj);
  pd.tail(m.nj) = w->jointKp().cwiseProduct(e) + w->jointKd().cwiseProduct(o.qd_des.tail(m.nj) - in.v.tail(m.nj));
  const Eigen::VectorXd expect = (d.M.selfadjointView<Eigen::Upper>() * pd).tail(m.nj);
  EXPECT_LT((o.tau_cmd - o.tau_ff - expect).norm(), 1e-8 * (1.0 + expect.norm()));
}

// Valkyrie: surface contacts (6-D wrenches in the CWC) on the real 28-DoF model.
TEST(WblcValkyrie, SurfaceContactTickSatisfiesDynamicsAndCwc) {
  const std::string up = std::string(PB_SOURCE_DIR) + "/robots/valkyrie/valkyrie.urdf";
  const std::string cp = std::string(PB_SOURCE_DIR) + "/robots/valkyrie/wblc.yaml";
  // CoM held at its reset value (move far ahead): small errors, quasi-static support.
  std::string cfg = draco_test::readFile(cp);
  cfg.replace(cfg.find("start: 0.0, duration: 2.0"), 25, "start: 100., duration: 2.0");
  auto w = makeWblc(cfg, cp, draco_test::readFile(up), up, Eigen::Vector3d(0, 0, -9.81), 1e-3);
  const auto& m = w->model();
  RobotInput in = w->makeInput();
  for (const char* side : {"left", "right"}) {
    in.q[7 + m.jointId(std::string(side) + "HipPitch")] = -0.6;
    in.q[7 + m.jointId(std::string(side) + "KneePitch")] = 1.2;
    in.q[7 + m.jointId(std::string(side) + "AnklePitch")] = -0.6;
  }
  {
    pm::Data d(m);
    pm::forwardKinematics(m, d, in.q, in.v);
    in.q[2] -= pm::framePlacement(m, d, m.frameId("leftCOP_Frame")).translation().z();
  }
  w->reset(in);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (int i = 0; i < in.v.size(); ++i) in.v[i] = u(rng);
  in.time = 1.5;
  Eigen::VectorXd tau(m.nj);
  ASSERT_TRUE(w->step(in, tau.data()));
  const TickOutput& o = w->last();
  pm::Data d(m);
  pm::forwardKinematics(m, d, in.q, in.v);
  Eigen::VectorXd gen = pm::rnea(m, d, in.q, in.v, o.qdd_star);
  pm::Matrix6Xd J6(6, m.nv);
  const auto cwc = surfaceWrenchCone(0.636, 0.135, 0.08);
  Eigen::Vector3d fsum = Eigen::Vector3d::Zero();
  for (const ContactOutput& c : o.contacts) {
    const int fid = m.frameId(c.frame);
    pm::frameJacobian(m, d, fid, J6);
    pm::Vector6d wrench;
    wrench << c.force, c.torque;
    gen -= J6.transpose() * wrench;
    fsum += c.force;
    // The wrench, in the contact frame, is inside the CWC and below the cap.
    const Eigen::Matrix3d R = pm::framePlacement(m, d, fid).rotation();
    pm::Vector6d wl;
    wl << R.transpose() * c.force, R.transpose() * c.torque;
    EXPECT_GE((cwc * wl).minCoeff(), -1e-6) << c.frame;
    EXPECT_LE(wl[2], 1500.0 + 1e-6);
    EXPECT_GT(wl[2], 0.2 * m.total_mass * 9.81);  // both feet carry load
  }
  const double scale = 1.0 + o.tau_ff.norm();
  EXPECT_LT(gen.head<6>().norm(), 1e-7 * scale);
  EXPECT_LT((gen.tail(m.nj) - o.tau_ff).norm(), 1e-7 * scale);
  pm::centerOfMass(m, d);
  EXPECT_LT((fsum - m.total_mass * (d.J_com * o.qdd_star + d.dJcom_v - m.gravity)).norm(), 1e-6 * m.total_mass * 9.81);
}

TEST(WblcDraco, ContactCapRampsUnloadAFoot) {
  // Ramp the left foot's cap 1 -> 0 over [3, 4] s (a contact transition): its planned
  // forces follow the cap and the right foot takes the load.
  const std::string ramp = "    - {frames: all, start: 0.0, duration: 2.0, from: 0.0, to: 1.0}";
  auto w = makeDraco("", ramp,
                     ramp + "\n    - {frames: [lFootFront, lFootBack], start: 3.0, duration: 1.0, from: 1.0, to: 0.0}");
  const WblcConfig& c = w->config();
  EXPECT_DOUBLE_EQ(contactCapScale(c, 0, 1.0), 0.5);   // first ramp, all contacts
  EXPECT_DOUBLE_EQ(contactCapScale(c, 0, 3.25), 0.75);  // second ramp overrides for the left foot
  EXPECT_DOUBLE_EQ(contactCapScale(c, 2, 3.25), 1.0);   // right foot untouched
  EXPECT_DOUBLE_EQ(contactCapScale(c, 1, 9.0), 0.0);
  RobotInput in = draco_test::standInput(*w);
  w->reset(in);
  Eigen::VectorXd tau(w->model().nj);
  const double mg = w->model().total_mass * 9.81;
  for (double t : {3.9, 4.5}) {
    in.time = t;
    ASSERT_TRUE(w->step(in, tau.data()));
    double right_z = 0.0;
    for (const ContactOutput& o : w->last().contacts) {
      EXPECT_LE(o.force.z(), o.cap + 1e-7) << o.frame;
      if (o.frame[0] == 'l') {
        EXPECT_NEAR(o.cap, t < 4.0 ? 100.0 : 0.0, 1e-9);
      } else {
        right_z += o.force.z();
      }
    }
    if (t > 4.0) {
      for (const ContactOutput& o : w->last().contacts) {
        if (o.frame[0] == 'l') {
          EXPECT_LT(o.force.norm(), 1e-7);
        }
      }
      EXPECT_GT(right_z, 0.5 * mg);
    }
  }
}

TEST(WblcDraco, SwingFootTasksAreMetByTheIk) {
  // Single support on the right foot; the left foot has position + orientation
  // tasks. Contacts (rank 5) + CoM 3 + foot 6 = 14 <= nv = 16: all feasible, so
  // eq. (3) meets each task exactly at first order and the stance foot stays still.
  const std::string cfg = R"(
tasks:
  - {name: com, type: com}
  - {name: lfoot_pos, type: frame_position, frame: lFootCenter}
  - {name: lfoot_ori, type: frame_orientation, frame: lFootCenter}
  - {name: torso, type: base_orientation}
contacts:
  list: [{frame: rFootFront}, {frame: rFootBack}]
reference:
  com: {move: {start: 100.0}}
)";
  auto w = makeWblc(cfg, "single.yaml", draco_test::readFile(draco_test::urdfPath()), draco_test::urdfPath(),
                    Eigen::Vector3d(0, 0, -9.81), 1e-3);
  RobotInput in = draco_test::standInput(*w);
  w->reset(in);  // targets: the poses at reset
  const auto& m = w->model();
  in.q[7 + m.jointId("lKnee")] += 0.05;  // the left foot is now off its target
  in.q[7 + m.jointId("lHipRoll")] += 0.02;
  in.time = 1.0;
  Eigen::VectorXd tau(m.nj);
  ASSERT_TRUE(w->step(in, tau.data()));
  const Eigen::VectorXd& dq = w->kinematicWbc().dq;
  pm::Data d(m), d0(m);
  pm::forwardKinematics(m, d, in.q, in.v);
  const int lf = m.frameId("lFootCenter");
  pm::Matrix6Xd J(6, m.nv);
  pm::frameJacobian(m, d, lf, J);
  // Target = the pose at the reset state.
  const RobotInput ref = draco_test::standInput(*w);
  pm::forwardKinematics(m, d0, ref.q, ref.v);
  const Eigen::Isometry3d X0 = pm::framePlacement(m, d0, lf), X = pm::framePlacement(m, d, lf);
  const Eigen::Vector3d e_pos = X0.translation() - X.translation();
  const Eigen::AngleAxisd aa(Eigen::Quaterniond(X0.rotation() * X.rotation().transpose()));
  EXPECT_GT(e_pos.norm(), 0.01);
  EXPECT_LT((J.topRows<3>() * dq - e_pos).norm(), 1e-9);
  EXPECT_LT((J.bottomRows<3>() * dq - aa.angle() * aa.axis()).norm(), 1e-9);
  for (const char* f : {"rFootFront", "rFootBack"}) {
    pm::frameJacobian(m, d, m.frameId(f), J);
    EXPECT_LT((J.topRows<3>() * dq).norm(), 1e-9) << f;
  }
  for (const ContactOutput& c : w->last().contacts) EXPECT_EQ(c.frame[0], 'r');
}
