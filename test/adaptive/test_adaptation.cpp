// Tests of pb_adaptation against independent references: a reference
// simulation of the model's own dynamics with a known external wrench, finite
// differences of the linearised disturbance, and the closed-loop identities
// that eq. (35) is built to satisfy.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <pushbench/adaptation/adaptation.hpp>
#include <sstream>

#include "alloc_counter.hpp"
#include "tiny_robot.hpp"

using namespace pb;
using adaptation::AdaptationData;
using adaptation::AdaptationModel;
using adaptation::Config;
using adaptation::Snapshot;
using Eigen::Vector3d;
using Eigen::VectorXd;
using Vector6d = Eigen::Matrix<double, 6, 1>;

namespace {

model::Model tinyModel() { return model::buildModelFromUrdfString(pbtest::kTinyUrdf, "tiny.urdf"); }

Config torsoConfig() {
  Config c;
  c.disturbance_frame = "torso";
  c.disturbance_offset = Vector3d(0.05, 0.02, 0.2);
  return c;
}

// A generic, non-symmetric state.
void genericState(const model::Model& m, VectorXd& q, VectorXd& v, unsigned seed) {
  std::srand(seed);
  q = m.neutral();
  q.head<3>() = Vector3d(0.1, -0.2, 0.9);
  Eigen::Quaterniond r = Eigen::AngleAxisd(0.3, Vector3d(0.2, 1.0, -0.4).normalized()) *
                         Eigen::AngleAxisd(-0.2, Vector3d::UnitX());
  q[3] = r.w(), q[4] = r.x(), q[5] = r.y(), q[6] = r.z();
  q.tail(m.nj) = 0.6 * VectorXd::Random(m.nj);
  v = 0.8 * VectorXd::Random(m.nv);
}

struct SimRun {
  double max_force_err = 0, max_torque_err = 0, max_torque_excess = -1e300;
  int ticks = 0;
};

// Simulate the model with a constant external wrench F_ext at r_t and
// zero-order-hold joint torques (and, optionally, ZOH contact forces at two
// body points passed to the estimator as "planned"), estimating every tick.
// mid_points: pass the contact points at mid-interval instead of at the start
// (isolates the moment formula from the lever-arm timing).
SimRun simulateAndEstimate(const model::Model& m, const Config& cfg, double dt, bool with_contacts,
                        const std::string& lfoot, const std::string& rfoot, double duration = 0.3,
                        bool mid_points = false) {
  AdaptationModel am(m, cfg, dt);
  AdaptationData ad(am);
  Snapshot snaps[2] = {Snapshot(m, am), Snapshot(m, am)};
  int cur = 0;

  VectorXd q, v;
  genericState(m, q, v, 3);
  v *= 0.5;
  Vector6d F_ext;
  F_ext << 12.0, -7.0, 5.0, 0.8, -0.5, 0.3;
  const model::Frame& tf = m.frames[am.disturbance_frame_id];
  const model::Frame& lf = m.frames[m.frameId(lfoot)];
  const model::Frame& rf = m.frames[m.frameId(rfoot)];
  const double total_weight = m.total_mass * 9.81;

  Eigen::Matrix3Xd forces(3, 2), points(3, 2), forces_prev(3, 2), points_prev(3, 2);
  double speed[2] = {0, 0}, speed_prev[2] = {0, 0};
  adaptation::PlannedContacts planned;
  planned.forces = &forces_prev;
  planned.points = &points_prev;

  pbtest::ReferenceSim sim(m);
  const int substeps = 8;
  SimRun run;
  const int n = static_cast<int>(std::lround(duration / dt));
  for (int k = 0; k <= n; ++k) {
    const double t = k * dt;
    adaptation::evaluateSnapshot(m, am, snaps[cur], q, v);
    const Snapshot& now = snaps[cur];
    const Snapshot& prev = snaps[1 - cur];
    if (prev.valid && mid_points) {
      points_prev.col(0) = 0.5 * (points_prev.col(0) + now.data.oMb[lf.body] * lf.placement.translation());
      points_prev.col(1) = 0.5 * (points_prev.col(1) + now.data.oMb[rf.body] * rf.placement.translation());
    }
    if (prev.valid) {
      adaptation::estimateDisturbance(am, ad, prev, now, with_contacts ? planned : adaptation::PlannedContacts{});
      const double ef = (ad.F_hat.head<3>() - F_ext.head<3>()).norm();
      const double et = (ad.F_hat.tail<3>() - F_ext.tail<3>()).norm();
      run.max_force_err = std::max(run.max_force_err, ef);
      run.max_torque_err = std::max(run.max_torque_err, et);
      if (with_contacts) {
        // The planned points are those of the tick before (where a QP would
        // have run); the true lever arm is mid-interval: first-order error
        // |0.5 dt xdot_l x f_l| per contact, plus O(dt^2) terms (1e-5 N m here).
        double bound = 1e-5;
        for (int l = 0; l < 2; ++l) bound += 0.5 * dt * speed_prev[l] * forces_prev.col(l).norm();
        run.max_torque_excess = std::max(run.max_torque_excess, et - 1.2 * bound);
      }
      ++run.ticks;
    }
    // Loads for the next interval, held constant over it as a controller's are.
    VectorXd tau = VectorXd::Zero(m.nj);
    for (int j = 0; j < m.nj; ++j) tau[j] = 2.0 * std::sin(2 * M_PI * 1.3 * t + j);
    forces.col(0) = total_weight * Vector3d(0.05 * std::sin(5 * t), 0.04 * std::cos(3 * t), 0.4 + 0.1 * std::sin(7 * t));
    forces.col(1) = total_weight * Vector3d(-0.03 + 0.02 * std::cos(4 * t), 0.02 * std::sin(6 * t), 0.5 - 0.1 * std::cos(5 * t));
    points.col(0) = now.data.oMb[lf.body] * lf.placement.translation();
    points.col(1) = now.data.oMb[rf.body] * rf.placement.translation();
    {
      model::Matrix3Xd Jl(3, m.nv), Jr(3, m.nv);
      model::pointJacobian(m, now.data, lf.body, lf.placement.translation(), Jl);
      model::pointJacobian(m, now.data, rf.body, rf.placement.translation(), Jr);
      speed[0] = (Jl * v).norm();
      speed[1] = (Jr * v).norm();
    }
    const Vector3d r_in_body = tf.placement * cfg.disturbance_offset;
    auto loads = [&](const model::Data& d, VectorXd& gen) {
      gen += pbtest::generalizedForce(m, d, pbtest::BodyWrench{tf.body, r_in_body, F_ext});
      if (!with_contacts) return;
      for (int l = 0; l < 2; ++l) {
        const model::Frame& f = l == 0 ? lf : rf;
        Vector6d fw;
        fw << forces.col(l), Vector3d::Zero();
        gen += pbtest::generalizedForce(m, d, pbtest::BodyWrench{f.body, f.placement.translation(), fw});
      }
    };
    for (int s = 0; s < substeps; ++s) sim.rk4(q, v, tau, loads, dt / substeps);
    forces_prev = forces;
    points_prev = points;
    speed_prev[0] = speed[0];
    speed_prev[1] = speed[1];
    cur = 1 - cur;
  }
  return run;
}

std::string draco2Urdf() { return std::string(PB_SOURCE_DIR) + "/robots/draco2/draco2.urdf"; }
bool haveDraco2() { return std::ifstream(draco2Urdf()).good(); }

}  // namespace

// ---- (15)-(17): the estimate recovers a known wrench ------------------------

// No contacts: the CoM acceleration is constant (gravity + F_ext), for which
// (15) is exact, so f^_t is limited only by rounding (~ M_r eps |p| / dt^2 ~
// 1e-9 N) and the RK4 error. tau^_t uses (h - h^P)/dt, a central difference at
// mid-interval with mid-interval lever arms: O(dt^2) (measured ~1e-6 N m at 1 kHz).
TEST(DisturbanceEstimate, RecoversExternalWrenchWithoutContacts) {
  const model::Model m = tinyModel();
  const SimRun r1 = simulateAndEstimate(m, torsoConfig(), 1e-3, false, "l_foot", "r_foot");
  const SimRun r2 = simulateAndEstimate(m, torsoConfig(), 2e-3, false, "l_foot", "r_foot");
  EXPECT_GT(r1.ticks, 250);
  EXPECT_LT(r1.max_force_err, 1e-6);
  EXPECT_LT(r1.max_torque_err, 1e-4);
  // Second order: halving dt divides the torque error by ~4.
  EXPECT_GT(r2.max_torque_err / r1.max_torque_err, 3.0) << r2.max_torque_err << " vs " << r1.max_torque_err;
  std::printf("[ info ] tiny, no contacts, 1 kHz: |f err| %.3g N, |tau err| %.3g N m (2 ms: %.3g)\n", r1.max_force_err,
              r1.max_torque_err, r2.max_torque_err);
}

// Contact forces known exactly and held over each tick (as a QP's are): f^_t
// stays exact up to the integrator (the ~100 N loads swing the light legs at
// several m/s; RK4's position error divided by dt^2 gives ~1e-6 N, so 1e-5 N).
// tau^_t carries the first-order lever-arm error of contact points taken at
// the start of the interval, bounded per tick above (the feet here move fast,
// unlike feet in contact); with mid-interval points it is O(dt^2) again.
TEST(DisturbanceEstimate, RecoversExternalWrenchWithPlannedContacts) {
  const model::Model m = tinyModel();
  const SimRun r = simulateAndEstimate(m, torsoConfig(), 1e-3, true, "l_foot", "r_foot");
  EXPECT_LT(r.max_force_err, 1e-5);
  EXPECT_LE(r.max_torque_excess, 0.0);
  const SimRun rm = simulateAndEstimate(m, torsoConfig(), 1e-3, true, "l_foot", "r_foot", 0.3, true);
  const SimRun rm2 = simulateAndEstimate(m, torsoConfig(), 2e-3, true, "l_foot", "r_foot", 0.3, true);
  EXPECT_LT(rm.max_force_err, 1e-5);
  EXPECT_LT(rm.max_torque_err, 1e-2);  // measured 3.6e-3: the legs accelerate at ~100 m/s^2 here
  EXPECT_GT(rm2.max_torque_err / rm.max_torque_err, 3.0);
  std::printf("[ info ] tiny, planned contacts, 1 kHz: |f err| %.3g N, |tau err| %.3g N m (points at start), "
              "%.3g N m (mid points; 2 ms: %.3g)\n",
              r.max_force_err, r.max_torque_err, rm.max_torque_err, rm2.max_torque_err);
}

TEST(DisturbanceEstimate, Draco2RecoversExternalWrench) {
  if (!haveDraco2()) GTEST_SKIP() << "robots/draco2/draco2.urdf not present yet";
  const model::Model m = model::buildModelFromUrdfFile(draco2Urdf());
  Config cfg;  // default disturbance point: the root link origin (Torso)
  const int lf = m.frameId("lFootFront"), rf = m.frameId("rFootFront");
  if (lf < 0 || rf < 0) GTEST_SKIP() << "draco2.urdf has no lFootFront/rFootFront frames";
  const SimRun r = simulateAndEstimate(m, cfg, 1e-3, true, "lFootFront", "rFootFront", 0.2);
  EXPECT_LT(r.max_force_err, 1e-5);
  EXPECT_LE(r.max_torque_excess, 0.0);
  std::printf("[ info ] draco2, planned contacts, 1 kHz: |f err| %.3g N, |tau err| %.3g N m\n", r.max_force_err,
              r.max_torque_err);
}

// ---- (20)-(28): the z terms against finite differences of psi_t --------------

namespace {

// psi_t of (28) evaluated through the linearisation (19)-(27), every model
// derivative taken by central finite differences (step 1e-6) of pb_model's
// positions, CoM and momentum -- no Jacobian or H_G from the library.
struct PsiFd {
  const model::Model& m;
  model::Data d;
  VectorXd qP, vP;
  Eigen::MatrixXd Minv;
  Eigen::Matrix3Xd Jcom;
  Eigen::Matrix3Xd Hang;
  model::Matrix6Xd Jt;
  Vector3d r;
  VectorXd kpf, kdf, kpt, kdt;
  bool sigma_a;

  Vector3d com(const VectorXd& q) {
    model::forwardKinematics(m, d, q, vP);
    model::centerOfMass(m, d);
    return d.com;
  }
  Vector3d angularMomentum(const VectorXd& q) {
    model::forwardKinematics(m, d, q, vP);
    model::centerOfMass(m, d);
    model::centroidalMomentum(m, d);
    return d.h_G.tail<3>();
  }
  Eigen::Isometry3d pointPose(const VectorXd& q, int fid, const Vector3d& off) {
    model::forwardKinematics(m, d, q, vP);
    Eigen::Isometry3d T = model::framePlacement(m, d, fid);
    T.translation() += T.linear() * off;
    return T;
  }

  PsiFd(const model::Model& model, const AdaptationModel& am, const VectorXd& q0, const VectorXd& v0,
        const VectorXd& q_des)
      : m(model), d(model), qP(q0), vP(v0), Jcom(3, model.nv), Hang(3, model.nv), Jt(6, model.nv),
        sigma_a(am.config.sigma_a) {
    const double h = 1e-6;
    const int fid = am.disturbance_frame_id;
    const Vector3d off = am.disturbance_offset;
    for (int i = 0; i < m.nv; ++i) {
      VectorXd e = VectorXd::Zero(m.nv);
      e[i] = h;
      const VectorXd qp = model::integrate(m, qP, e, 1.0), qm = model::integrate(m, qP, -e, 1.0);
      Jcom.col(i) = (com(qp) - com(qm)) / (2 * h);
      Hang.col(i) = (angularMomentum(qp) - angularMomentum(qm)) / (2 * h);
      const Eigen::Isometry3d Tp = pointPose(qp, fid, off), Tm = pointPose(qm, fid, off);
      Jt.col(i).head<3>() = (Tp.translation() - Tm.translation()) / (2 * h);
      const Eigen::AngleAxisd aa(Tp.linear() * Tm.linear().transpose());
      Jt.col(i).tail<3>() = aa.angle() * aa.axis() / (2 * h);
    }
    model::forwardKinematics(m, d, qP, vP);
    Eigen::MatrixXd M = model::crba(m, d, qP);
    M.triangularView<Eigen::StrictlyLower>() = M.transpose();
    Minv = M.inverse();
    r = pointPose(qP, fid, off).translation() - com(qP);
    // (20), (24): the diagonal linearisation gains.
    const VectorXd dq = model::difference(m, qP, q_des);
    kpf = am.eta_f * dq;
    kdf = am.xi_f * am.dt * kpf;
    kpt = am.eta_tau * dq;
    kdt = am.xi_tau * am.dt * kpt;
  }

  // F^_t(q, qd) - F^_t(q^P, qd^P) through (22), (25) for a tangent
  // displacement dq and a velocity change dv; psi_t = M^-1 Sigma_a J_t^T F^_t.
  VectorXd psi(const VectorXd& dq, const VectorXd& dv) const {
    const Vector3d f = m.total_mass * Jcom * (kpf.cwiseProduct(dq) + kdf.cwiseProduct(dv));
    const Vector3d tau = Hang * (kpt.cwiseProduct(dq) + kdt.cwiseProduct(dv)) - r.cross(f);
    Vector6d F;
    F << f, tau;
    VectorXd gen = Jt.transpose() * F;
    if (sigma_a) gen.head<6>().setZero();
    return Minv * gen;
  }
};

void checkZAgainstFd(bool sigma_a) {
  const model::Model m = tinyModel();
  Config cfg = torsoConfig();
  cfg.sigma_a = sigma_a;
  const double dt = 1e-3;
  AdaptationModel am(m, cfg, dt);
  AdaptationData ad(am);
  Snapshot prev(m, am);
  VectorXd qP, vP;
  genericState(m, qP, vP, 7);
  std::srand(11);
  const VectorXd q_des = model::integrate(m, qP, 0.02 * VectorXd::Random(m.nv), 1.0);
  adaptation::evaluateSnapshot(m, am, prev, qP, vP);
  adaptation::linearisationGains(m, am, ad, prev, q_des);
  adaptation::closedLoopTerms(am, ad, prev);

  PsiFd fd(m, am, qP, vP, q_des);
  const double s = 1e-3;  // psi is affine in (dq, dv): any step is exact up to rounding
  for (int j = 0; j < m.nj; ++j) {
    const int i = 6 + j;
    VectorXd e = VectorXd::Zero(m.nv), zero = VectorXd::Zero(m.nv);
    e[i] = s;
    const double zp = (fd.psi(e, zero)[i] - fd.psi(-e, zero)[i]) / (2 * s);
    const double zd = (fd.psi(zero, e)[i] - fd.psi(zero, -e)[i]) / (2 * s);
    // FD Jacobians (step 1e-6, central): ~1e-9 relative; allow 1e-6 relative.
    EXPECT_NEAR(ad.z_p[j], zp, 1e-6 * (1.0 + std::abs(zp))) << "joint " << m.joint_names[j];
    EXPECT_NEAR(ad.z_d[j], zd, 1e-6 * (1.0 + std::abs(zd))) << "joint " << m.joint_names[j];
    EXPECT_GT(std::abs(zp), 1e-3) << "degenerate test: z_p vanishes at joint " << j;
  }
  // With the torque side's gains equal to the force side's, Z_d = xi dt Z_p.
  EXPECT_NEAR((ad.z_d - 100.0 * dt * ad.z_p).norm(), 0.0, 1e-9 * ad.z_p.norm());
}

}  // namespace

TEST(ClosedLoopTerms, ZMatchesFiniteDifferenceOfPsiWithSigmaA) { checkZAgainstFd(true); }

// Why sigma_a defaults to false: for a disturbance on the floating-base link
// J_t has zero joint columns, so Sigma_a J_t^T = 0 and Z vanishes identically.
TEST(ClosedLoopTerms, SigmaAKillsZForAWrenchOnTheBaseLink) {
  const model::Model m = tinyModel();
  for (bool sigma_a : {true, false}) {
    Config cfg;  // disturbance point: the root link "base"
    cfg.disturbance_offset = Vector3d(0.02, 0.0, 0.1);
    cfg.sigma_a = sigma_a;
    AdaptationModel am(m, cfg, 1e-3);
    AdaptationData ad(am);
    Snapshot prev(m, am);
    VectorXd qP, vP;
    genericState(m, qP, vP, 9);
    std::srand(2);
    adaptation::evaluateSnapshot(m, am, prev, qP, vP);
    EXPECT_EQ(prev.J_t.rightCols(m.nj).norm(), 0.0);
    adaptation::linearisationGains(m, am, ad, prev, model::integrate(m, qP, 0.02 * VectorXd::Random(m.nv), 1.0));
    adaptation::closedLoopTerms(am, ad, prev);
    if (sigma_a) {
      EXPECT_EQ(ad.z_p.norm(), 0.0);
    } else {
      EXPECT_GT(ad.z_p.norm(), 1.0);
    }
  }
}
TEST(ClosedLoopTerms, ZMatchesFiniteDifferenceOfPsiWithoutSigmaA) { checkZAgainstFd(false); }

// (22) is the linearisation of the actual estimator (16): with the "physical"
// gains k^f = 2/dt^2 (L_f's own slope in q), K~^f must equal the derivative
// of f^_t(q) computed by re-running estimateDisturbance at perturbed q.
TEST(ClosedLoopTerms, ForceRowsLineariseTheEstimator) {
  const model::Model m = tinyModel();
  const double dt = 1e-3;
  // (19)-(22) linearise eq. (15) as printed: with the velocity difference f^ does not move with q at fixed qd.
  adaptation::Config cfg = torsoConfig();
  cfg.estimate_acceleration = adaptation::Config::Acceleration::Paper;
  AdaptationModel am(m, cfg, dt);
  AdaptationData ad(am);
  Snapshot prev(m, am), cur(m, am);
  VectorXd qP, vP;
  genericState(m, qP, vP, 5);
  adaptation::evaluateSnapshot(m, am, prev, qP, vP);
  ad.kp_f.setConstant(2.0 / (dt * dt));
  ad.kd_f.setZero();
  ad.kp_tau.setZero();
  ad.kd_tau.setZero();
  adaptation::closedLoopTerms(am, ad, prev);
  const double h = 1e-7;
  for (int i = 0; i < m.nv; ++i) {
    VectorXd e = VectorXd::Zero(m.nv);
    e[i] = h;
    adaptation::evaluateSnapshot(m, am, cur, model::integrate(m, qP, e, 1.0), vP);
    adaptation::estimateDisturbance(am, ad, prev, cur, {});
    const Vector3d fp = ad.F_hat.head<3>();
    adaptation::evaluateSnapshot(m, am, cur, model::integrate(m, qP, -e, 1.0), vP);
    adaptation::estimateDisturbance(am, ad, prev, cur, {});
    const Vector3d dfd = (fp - ad.F_hat.head<3>()) / (2 * h);
    // f^ is quadratic-ish in q around q^P; central FD error ~ h^2, rounding ~ M_r eps / (h dt^2) ~ 1e-2 of 1e7.
    EXPECT_LT((ad.Ks_p.col(i).head<3>() - dfd).norm(), 1e-6 * dfd.norm() + 1e-2) << "column " << i;
  }
}

// ---- (35) and Conditions 1-3 ----------------------------------------------

namespace {
struct GainFixture {
  model::Model m = tinyModel();
  VectorXd kp = VectorXd::Constant(m.nj, 100.0), kd = VectorXd::Constant(m.nj, 20.0);
  VectorXd kph = VectorXd::Constant(m.nj, 150.0), kdh = VectorXd::Constant(m.nj, 10.0);
};
}  // namespace

TEST(GainUpdate, ReachesClosedLoopTargetsWhenUnclamped) {
  GainFixture f;
  for (double wn2 : {0.0, 400.0}) {
    Config cfg = torsoConfig();
    cfg.wn_squared = wn2;
    cfg.damping_ratio = 1.2;
    cfg.eps_p_min = cfg.eps_d_min = -1e9;
    cfg.eps_p_max = cfg.eps_d_max = 1e9;
    AdaptationModel am(f.m, cfg, 1e-3);
    AdaptationData ad(am);
    std::srand(1);
    ad.z_p_used = 60.0 * VectorXd::Random(f.m.nj);
    ad.z_d_used = 8.0 * VectorXd::Random(f.m.nj);
    adaptation::updateGains(am, ad, f.kp, f.kd, f.kph, f.kdh);
    for (int j = 0; j < f.m.nj; ++j) {
      const double W2 = wn2 > 0 ? wn2 : f.kp[j] + f.kph[j];
      // k^_p + eps_p - z_p = (W_n^d)^2 and k^_d + eps_d - z_d = 2 zeta^d W_n^d, with k^ from the nominal gains
      EXPECT_NEAR(f.kp[j] + ad.kp_h[j] - ad.z_p_used[j], W2, 1e-10);
      EXPECT_NEAR(f.kd[j] + ad.kd_h[j] - ad.z_d_used[j], 2 * 1.2 * std::sqrt(W2), 1e-10);
    }
    EXPECT_TRUE(ad.condition1 && ad.condition2 && ad.condition3 && ad.applied);
  }
}

// Notes section 3: reference Draco gains k^_p = 100 + 150, k^_d = 20 + 10,
// zeta^d = 1.5, z = 0  =>  k_d^h: 10 -> 10 + 3 sqrt(250) - 30 = 27.434.
TEST(GainUpdate, ZeroZRetunesReferenceDracoGains) {
  GainFixture f;
  Config cfg = torsoConfig();
  cfg.z_terms = false;
  AdaptationModel am(f.m, cfg, 1e-3);
  AdaptationData ad(am);
  Snapshot s[2] = {Snapshot(f.m, am), Snapshot(f.m, am)};
  VectorXd q, v;
  genericState(f.m, q, v, 2);
  for (int k = 0; k < 3; ++k) {
    adaptation::evaluateSnapshot(f.m, am, s[k % 2], q, v);
    adaptation::adaptGains(f.m, am, ad, s[(k + 1) % 2], s[k % 2], q, {}, f.kp, f.kd, f.kph, f.kdh);
    for (int j = 0; j < f.m.nj; ++j) {
      EXPECT_NEAR(ad.kp_h[j], 150.0, 1e-12);
      EXPECT_NEAR(ad.kd_h[j], 10.0 + 3.0 * std::sqrt(250.0) - 30.0, 1e-12);
      EXPECT_NEAR(ad.kd_h[j], 27.434, 5e-4);
      EXPECT_EQ(ad.z_p[j], 0.0);
    }
    EXPECT_TRUE(ad.applied);
    q = model::integrate(f.m, q, v, 1e-3);
  }
}

// damping_ratio `nominal`: zeta^d is each joint's own k^_d / (2 sqrt(k^_p)), so with
// (W_n^d)^2 = k^_p the update is the pure cancellation eps = z, and z = 0 gives back the
// nominal gains exactly (the fixed controller); with a given (W_n^d)^2 the nominal ratio
// is kept at the new frequency.
TEST(GainUpdate, NominalDampingRatioOnlyCancelsZ) {
  GainFixture f;
  f.kd[1] = 1.0;  // a near-limp joint keeps its own (low) ratio
  for (double wn2 : {0.0, 400.0}) {
    Config cfg = torsoConfig();
    cfg.wn_squared = wn2;
    cfg.damping_ratio = 0.0;  // nominal
    cfg.eps_p_min = cfg.eps_d_min = -1e9;
    cfg.eps_p_max = cfg.eps_d_max = 1e9;
    AdaptationModel am(f.m, cfg, 1e-3);
    AdaptationData ad(am);
    std::srand(3);
    ad.z_p_used = 60.0 * VectorXd::Random(f.m.nj);
    ad.z_d_used = 8.0 * VectorXd::Random(f.m.nj);
    adaptation::updateGains(am, ad, f.kp, f.kd, f.kph, f.kdh);
    for (int j = 0; j < f.m.nj; ++j) {
      const double kp_hat = f.kp[j] + f.kph[j], kd_hat = f.kd[j] + f.kdh[j];
      const double W2 = wn2 > 0 ? wn2 : kp_hat;
      EXPECT_NEAR(f.kp[j] + ad.kp_h[j] - ad.z_p_used[j], W2, 1e-10);
      EXPECT_NEAR(f.kd[j] + ad.kd_h[j] - ad.z_d_used[j], kd_hat / (2 * std::sqrt(kp_hat)) * 2 * std::sqrt(W2), 1e-10);
      if (wn2 == 0.0) {
        EXPECT_NEAR(ad.eps_p[j], ad.z_p_used[j], 1e-12);
        EXPECT_NEAR(ad.eps_d[j], ad.z_d_used[j], 1e-12);
      }
    }
    ad.z_p_used.setZero();
    ad.z_d_used.setZero();
    adaptation::updateGains(am, ad, f.kp, f.kd, f.kph, f.kdh);
    if (wn2 == 0.0) {
      EXPECT_EQ(ad.kp_h, f.kph);  // bit for bit: no re-tuning without a disturbance
      EXPECT_EQ(ad.kd_h, f.kdh);
    }
  }
  EXPECT_EQ(adaptation::parseConfig(YAML::Load("damping_ratio: nominal"), "x.yaml").damping_ratio, 0.0);
}

TEST(GainUpdate, Condition3ClampsAndMasks) {
  GainFixture f;
  Config cfg = torsoConfig();
  cfg.zero_eps_d_joints = {"l_knee"};
  AdaptationModel am(f.m, cfg, 1e-3);
  AdaptationData ad(am);
  ad.z_p_used.setZero();
  ad.z_d_used.setZero();
  ad.z_p_used[0] = 500.0;   // eps_p raw 500 -> 350
  ad.z_p_used[2] = -300.0;  // eps_p raw -300 -> -100
  ad.z_d_used[3] = 80.0;    // eps_d raw 47.43 + 80 - 30 -> 60
  ad.z_d_used[4] = -40.0;   // eps_d raw 47.43 - 40 - 30 = -22.57 -> -10
  adaptation::updateGains(am, ad, f.kp, f.kd, f.kph, f.kdh);
  EXPECT_DOUBLE_EQ(ad.eps_p_raw[0], 500.0);
  EXPECT_DOUBLE_EQ(ad.eps_p[0], 350.0);
  EXPECT_DOUBLE_EQ(ad.eps_p[2], -100.0);
  EXPECT_DOUBLE_EQ(ad.eps_d[3], 60.0);
  EXPECT_DOUBLE_EQ(ad.eps_d[4], -10.0);
  EXPECT_EQ(ad.eps_d[1], 0.0);  // l_knee masked
  EXPECT_NEAR(ad.eps_d_raw[1], 3.0 * std::sqrt(250.0) - 30.0, 1e-12);
  EXPECT_FALSE(ad.condition3);
  EXPECT_TRUE(ad.condition1);
  EXPECT_TRUE(ad.condition2);
  EXPECT_TRUE(ad.applied);
  EXPECT_DOUBLE_EQ(ad.kp_h[0], 150.0 + 350.0);
  EXPECT_DOUBLE_EQ(ad.kd_h[4], 10.0 - 10.0);
}

// The two published clamp sets on the same z: k^_p = 250, k^_d = 30, zeta^d = 1.5,
// (W_n^d)^2 = k^_p, so eps_p = z_p and eps_d = 3 sqrt(250) + z_d - 30 = 17.434 + z_d.
TEST(GainUpdate, PaperAndReferenceClampSets) {
  GainFixture f;
  struct Set {
    double p_lo, p_hi, d_lo, d_hi;
    double eps_p0, eps_d1, eps_d2;  // hand-computed
  };
  // z_p[0] = 450; z_d[1] = -40 (raw -22.566); z_d[2] = 50 (raw 67.434).
  const Set sets[] = {{-100, 350, -10, 60, 350, -10, 60},   // the paper's Draco bounds (Section 4.1)
                      {-100, 500, -5, 60, 450, -5, 60}};    // the reference implementation's
  for (const Set& s : sets) {
    Config cfg = torsoConfig();
    cfg.eps_p_min = s.p_lo;
    cfg.eps_p_max = s.p_hi;
    cfg.eps_d_min = s.d_lo;
    cfg.eps_d_max = s.d_hi;
    AdaptationModel am(f.m, cfg, 1e-3);
    AdaptationData ad(am);
    ad.z_p_used.setZero();
    ad.z_d_used.setZero();
    ad.z_p_used[0] = 450.0;
    ad.z_d_used[1] = -40.0;
    ad.z_d_used[2] = 50.0;
    adaptation::updateGains(am, ad, f.kp, f.kd, f.kph, f.kdh);
    EXPECT_DOUBLE_EQ(ad.eps_p[0], s.eps_p0);
    EXPECT_NEAR(ad.eps_d_raw[1], 3.0 * std::sqrt(250.0) - 70.0, 1e-12);
    EXPECT_DOUBLE_EQ(ad.eps_d[1], s.eps_d1);
    EXPECT_DOUBLE_EQ(ad.eps_d[2], s.eps_d2);
    EXPECT_DOUBLE_EQ(ad.kp_h[0], 150.0 + s.eps_p0);
    EXPECT_DOUBLE_EQ(ad.kd_h[1], 10.0 + s.eps_d1);
  }
}

// Where eps_p is clamped, (35)'s damping line sees the raw or the clamped eps_p.
// z_p = 500: eps_p raw 500 -> 350. Raw: 3 sqrt(250 + 500 - 500) - 30 = 17.434.
// Clamped: 3 sqrt(250 + 350 - 500) - 30 = 3 * 10 - 30 = 0. z_p = 700: clamped
// stiffness 250 + 350 - 700 < 0 asks for no damping: eps_d = 0 - 30 -> clamp -10.
TEST(GainUpdate, ClampInsideTheSquareRoot) {
  GainFixture f;
  for (bool inside : {false, true}) {
    Config cfg = torsoConfig();
    cfg.clamp_inside_sqrt = inside;
    AdaptationModel am(f.m, cfg, 1e-3);
    AdaptationData ad(am);
    ad.z_p_used.setZero();
    ad.z_d_used.setZero();
    ad.z_p_used[0] = 500.0;
    ad.z_p_used[1] = 700.0;
    ad.z_p_used[2] = 100.0;  // unclamped: both placements agree
    adaptation::updateGains(am, ad, f.kp, f.kd, f.kph, f.kdh);
    EXPECT_DOUBLE_EQ(ad.eps_p[0], 350.0);
    EXPECT_NEAR(ad.eps_d_raw[0], inside ? 0.0 : 3.0 * std::sqrt(250.0) - 30.0, 1e-12);
    EXPECT_NEAR(ad.eps_d_raw[1], inside ? -30.0 : 3.0 * std::sqrt(250.0) - 30.0, 1e-12);
    EXPECT_DOUBLE_EQ(ad.eps_d[1], inside ? -10.0 : 3.0 * std::sqrt(250.0) - 30.0);
    EXPECT_NEAR(ad.eps_d_raw[2], 3.0 * std::sqrt(250.0) - 30.0, 1e-12);
    EXPECT_TRUE(ad.eps_d.allFinite());
  }
}

// (20): k^f_d = xi dt k^f_p with k^f_p = eta (q^d - q^P). eta = 2 / dt = 2000,
// q^d - q^P = 0.01 at one joint: k^f_p = 20, k^f_d = 2.0 (xi 100) or 4.0 (xi 200).
TEST(LinearisationGains, XiScalesTheDampingCoefficient) {
  const model::Model m = tinyModel();
  for (double xi : {100.0, 200.0}) {
    Config cfg = torsoConfig();
    cfg.xi_f = xi;
    AdaptationModel am(m, cfg, 1e-3);
    AdaptationData ad(am);
    Snapshot prev(m, am);
    VectorXd q, v;
    genericState(m, q, v, 3);
    adaptation::evaluateSnapshot(m, am, prev, q, v);
    VectorXd e = VectorXd::Zero(m.nv);
    e[7] = 0.01;
    adaptation::linearisationGains(m, am, ad, prev, model::integrate(m, q, e, 1.0));
    EXPECT_NEAR(ad.kp_f[7], 20.0, 1e-9);
    EXPECT_NEAR(ad.kd_f[7], xi == 100.0 ? 2.0 : 4.0, 1e-9);
    EXPECT_NEAR(ad.kd_tau[7], xi == 100.0 ? 2.0 : 4.0, 1e-9);  // torque side follows by default
    adaptation::closedLoopTerms(am, ad, prev);
    EXPECT_NEAR((ad.z_d - xi * 1e-3 * ad.z_p).norm(), 0.0, 1e-9 * (1.0 + ad.z_p.norm()));
  }
}

TEST(GainUpdate, Condition1GatesTheUpdate) {
  GainFixture f;
  for (bool gate : {true, false}) {
    Config cfg = torsoConfig();
    cfg.gate_condition1 = gate;
    AdaptationModel am(f.m, cfg, 1e-3);
    AdaptationData ad(am);
    ad.z_p_used.setConstant(400.0);  // sum(k^_p - z_p) = 5 (250 - 400) < 0
    ad.z_d_used.setZero();
    adaptation::updateGains(am, ad, f.kp, f.kd, f.kph, f.kdh);
    EXPECT_FALSE(ad.condition1);
    EXPECT_TRUE(ad.condition2);  // 250 + 350 - 400 > 0
    EXPECT_EQ(ad.applied, !gate);
    EXPECT_DOUBLE_EQ(ad.kp_h[0], gate ? 150.0 : 150.0 + 350.0);
  }
}

// Condition 1 holds but the clamped/masked adaptation leaves the damping sum
// negative: 4 joints z_d = -25 (55 before, 3 sqrt(250) = 47.43 after), one
// masked joint z_d = 230 (-200 before and after): 20 > 0 but -10.3 < 0.
TEST(GainUpdate, Condition2GatesTheUpdate) {
  GainFixture f;
  Config cfg = torsoConfig();
  cfg.zero_eps_d_joints = {"waist"};
  AdaptationModel am(f.m, cfg, 1e-3);
  AdaptationData ad(am);
  ad.z_p_used.setZero();
  ad.z_d_used.setConstant(-25.0);
  ad.z_d_used[f.m.jointId("waist")] = 230.0;
  adaptation::updateGains(am, ad, f.kp, f.kd, f.kph, f.kdh);
  EXPECT_TRUE(ad.condition1);
  EXPECT_FALSE(ad.condition2);
  EXPECT_TRUE(ad.condition3);
  EXPECT_FALSE(ad.applied);
  EXPECT_EQ(ad.kp_h, f.kph);
  EXPECT_EQ(ad.kd_h, f.kdh);
}

// ---- filters, config, allocation -------------------------------------------

TEST(MovingAverage, AveragesTheLastWindow) {
  adaptation::MovingAverage ma(2, 3);
  Eigen::Vector2d x;
  x << 3, 6;
  EXPECT_TRUE(ma.push(x).isApprox(x));
  x << 6, 0;
  EXPECT_TRUE(ma.push(x).isApprox(Eigen::Vector2d(4.5, 3)));
  x << 0, 0;
  ma.push(x);
  x << 9, 3;
  EXPECT_TRUE(ma.push(x).isApprox(Eigen::Vector2d(5, 1)));  // (6 + 0 + 9) / 3, (0 + 0 + 3) / 3
  const model::Model m = tinyModel();
  EXPECT_EQ(AdaptationModel(m, Config{}, 1e-3).estimate_filter_length, 30);  // reference 30 ms at 1 kHz
  EXPECT_EQ(AdaptationModel(m, Config{}, 1e-3).z_filter_length, 1);
}

TEST(AdaptationConfig, ParsesEveryKey) {
  const YAML::Node n = YAML::Load(R"(
disturbance_frame: torso
disturbance_offset: [0.1, 0, 0.2]
eta: 1500
xi: 50
eta_tau: 1000
xi_tau: 20
wn_squared: 300
damping_ratio: 1.0
eps_p_bounds: [-50, 200]
eps_d_bounds: [-5, 30]
zero_eps_d_joints: [l_knee, r_knee]
sigma_a: true
z_terms: off
gate_condition1: false
gate_condition2: true
estimate_filter_window: 0.01
z_filter_window: 0.005
law: stiffness
stiffness_length: 0.1
clamp_inside_sqrt: true
support_weight: on
support_lift: 0.002
support_scope: foot
)");
  const Config c = adaptation::parseConfig(n, "x.yaml");
  EXPECT_EQ(c.disturbance_frame, "torso");
  EXPECT_DOUBLE_EQ(c.disturbance_offset.z(), 0.2);
  EXPECT_DOUBLE_EQ(c.eta_f, 1500);
  EXPECT_DOUBLE_EQ(c.xi_tau, 20);
  EXPECT_DOUBLE_EQ(c.wn_squared, 300);
  EXPECT_DOUBLE_EQ(c.eps_p_max, 200);
  EXPECT_DOUBLE_EQ(c.eps_d_min, -5);
  EXPECT_EQ(c.zero_eps_d_joints.size(), 2u);
  EXPECT_TRUE(c.sigma_a);
  EXPECT_FALSE(c.z_terms);
  EXPECT_FALSE(c.gate_condition1);
  EXPECT_TRUE(c.clamp_inside_sqrt);
  EXPECT_EQ(c.law, Config::Law::Stiffness);
  EXPECT_DOUBLE_EQ(c.stiffness_length, 0.1);
  EXPECT_TRUE(c.support_weight);
  EXPECT_DOUBLE_EQ(c.support_lift, 0.002);
  EXPECT_EQ(c.support_scope, Config::SupportScope::Foot);
  const Config off = adaptation::parseConfig(YAML::Load("{support_weight: on, support_lift: off, support_scope: robot}"), "x.yaml");
  EXPECT_EQ(off.support_lift, 0.0);
  EXPECT_EQ(off.support_scope, Config::SupportScope::Robot);
  for (const auto& [name, law] : {std::pair{"paper", Config::Law::Paper}, std::pair{"invariant", Config::Law::Invariant},
                                  std::pair{"coupling", Config::Law::Coupling}})
    EXPECT_EQ(adaptation::parseConfig(YAML::Load(std::string("law: ") + name), "x.yaml").law, law) << name;
  const AdaptationModel am(tinyModel(), c, 1e-3, "x.yaml", {{"l_foot"}, {"r_foot"}});
  EXPECT_EQ(am.estimate_filter_length, 10);
  EXPECT_EQ(am.z_filter_length, 5);
  EXPECT_EQ(am.eps_d_mask.sum(), 3.0);
  // defaults
  const Config d = adaptation::parseConfig(YAML::Node(), "x.yaml");
  EXPECT_DOUBLE_EQ(d.eps_p_min, -100);
  EXPECT_DOUBLE_EQ(d.eps_p_max, 350);
  EXPECT_DOUBLE_EQ(d.eps_d_min, -10);
  EXPECT_DOUBLE_EQ(d.eps_d_max, 60);
  EXPECT_DOUBLE_EQ(d.damping_ratio, 1.5);
  EXPECT_TRUE(!d.sigma_a && d.z_terms && !d.clamp_inside_sqrt && !d.support_weight);
  EXPECT_EQ(d.support_lift, 0.0);
  EXPECT_EQ(d.support_scope, Config::SupportScope::Robot);
  EXPECT_EQ(d.law, Config::Law::Paper);  // the paper reproduction's law
  const AdaptationModel ad(tinyModel(), d, 1e-3);
  EXPECT_DOUBLE_EQ(ad.eta_f, 2000.0);
  EXPECT_DOUBLE_EQ(ad.xi_f, 100.0);
  EXPECT_EQ(tinyModel().frames[ad.disturbance_frame_id].name, "base");
}

TEST(AdaptationConfig, RejectsBadInputWithOneLineMessages) {
  auto msg = [](const std::string& text) {
    try {
      adaptation::parseConfig(YAML::Load(text), "cfg.yaml");
    } catch (const adaptation::AdaptationError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(msg("etaa: 3"), "cfg.yaml: adaptation.etaa: unknown key (allowed: clamp_inside_sqrt, damping_ratio, disturbance_frame, disturbance_offset, eps_d_bounds, eps_p_bounds, estimate_acceleration, estimate_contacts, estimate_filter_window, estimate_regularisation, eta, eta_tau, gate_condition1, gate_condition2, gate_condition3, law, push_feedforward, push_lean, push_lean_max, sigma_a, stiffness_length, support_lift, support_scope, support_weight, wn_squared, xi, xi_tau, z_filter_window, z_terms, zero_eps_d_joints)");
  EXPECT_EQ(msg("eps_p_bounds: [3, 1]"), "cfg.yaml: adaptation.eps_p_bounds: min > max");
  EXPECT_EQ(msg("eps_d_bounds: 3"), "cfg.yaml: adaptation.eps_d_bounds: must be a list of 2 numbers, got '3'");
  EXPECT_EQ(msg("damping_ratio: -1"), "cfg.yaml: adaptation.damping_ratio: must be > 0, got -1");
  EXPECT_EQ(msg("xi: .nan"), "cfg.yaml: adaptation.xi: must be a number, got NaN");
  EXPECT_EQ(msg("z_terms: maybe"), "cfg.yaml: adaptation.z_terms: must be true or false, got 'maybe'");
  EXPECT_EQ(msg("[1, 2]"), "cfg.yaml: adaptation: must be a map, got a list");
  EXPECT_EQ(msg("law: sideways"), "cfg.yaml: adaptation.law: must be paper, invariant, coupling or stiffness, got 'sideways'");
  EXPECT_EQ(msg("stiffness_length: 0"), "cfg.yaml: adaptation.stiffness_length: must be > 0, got 0");
  EXPECT_EQ(msg("{support_weight: on, support_lift: 0}"), "cfg.yaml: adaptation.support_lift: must be > 0, got 0");
  EXPECT_EQ(msg("support_lift: 0.001"), "cfg.yaml: adaptation.support_lift: needs support_weight: on");
  EXPECT_EQ(msg("support_scope: foot"), "cfg.yaml: adaptation.support_scope: needs support_weight: on");
  EXPECT_EQ(msg("{support_weight: on, support_scope: leg}"),
            "cfg.yaml: adaptation.support_scope: must be robot or foot, got 'leg'");
  const model::Model m = tinyModel();
  Config c;
  c.disturbance_frame = "nope";
  EXPECT_THROW(AdaptationModel(m, c, 1e-3), adaptation::AdaptationError);
  c = Config{};
  c.zero_eps_d_joints = {"ankle"};
  try {
    AdaptationModel(m, c, 1e-3);
    ADD_FAILURE();
  } catch (const adaptation::AdaptationError& e) {
    EXPECT_STREQ(e.what(), "adaptation: adaptation.zero_eps_d_joints: no joint 'ankle' in the model");
  }
  EXPECT_THROW(AdaptationModel(m, Config{}, 0.0), adaptation::AdaptationError);
  c = Config{};
  c.support_weight = true;
  try {
    AdaptationModel(m, c, 1e-3, "w.yaml");
    ADD_FAILURE();
  } catch (const adaptation::AdaptationError& e) {
    EXPECT_STREQ(e.what(), "w.yaml: adaptation.support_weight: the controller has no point contacts to weigh");
  }
  try {
    AdaptationModel(m, c, 1e-3, "w.yaml", {{"l_foot"}, {"heel"}});
    ADD_FAILURE();
  } catch (const adaptation::AdaptationError& e) {
    EXPECT_STREQ(e.what(), "w.yaml: contacts: no frame 'heel' in the model");
  }
}

TEST(AdaptGains, AllocationCounterSeesAllocations) {
  PBTEST_SKIP_UNLESS_ALLOCATIONS_COUNTED();
  pbtest::startCountingAllocations();
  VectorXd x = VectorXd::Zero(100);
  auto p = std::make_unique<int>(3);
  EXPECT_GE(pbtest::stopCountingAllocations(), 2u);
  EXPECT_EQ(x.size() + *p, 103);
}

TEST(AdaptGains, DoesNotAllocate) {
  for (int variant = 0; variant < 6; ++variant) {
    // Every law, and the invariant law with the support weight: (4) of the robot, (5) per foot
    // with lifted contacts.
    const Config::Law law = variant >= 4 ? Config::Law::Invariant : static_cast<Config::Law>(variant);
    GainFixture f;
    Config cfg = torsoConfig();
    cfg.z_filter_window = 0.01;
    cfg.law = law;
    cfg.support_weight = variant >= 4;
    if (variant == 5) {
      cfg.support_scope = Config::SupportScope::Foot;
      cfg.support_lift = 1e-3;
    }
    AdaptationModel am(f.m, cfg, 1e-3, "adaptation", {{"l_foot"}, {"r_foot"}});
    AdaptationData ad(am);
    Snapshot s[2] = {Snapshot(f.m, am), Snapshot(f.m, am)};
    VectorXd q, v;
    genericState(f.m, q, v, 4);
    const VectorXd q_des = model::integrate(f.m, q, 0.01 * VectorXd::Ones(f.m.nv), 1.0);
    Eigen::Matrix3Xd F = Eigen::Matrix3Xd::Random(3, 2), P = Eigen::Matrix3Xd::Random(3, 2);
    F.row(2) = Eigen::RowVector2d(40.0, 25.0);  // loaded feet: a support weight strictly inside (0, 1) is not
    adaptation::PlannedContacts pc{&F, &P, nullptr};
    std::size_t allocs = 0;
    for (int k = 0; k < 40; ++k) {
      if (k >= 5) pbtest::startCountingAllocations();  // after the first full ticks
      adaptation::evaluateSnapshot(f.m, am, s[k % 2], q, v);
      adaptation::adaptGains(f.m, am, ad, s[(k + 1) % 2], s[k % 2], q_des, pc, f.kp, f.kd, f.kph, f.kdh);
      if (k >= 5) allocs += pbtest::stopCountingAllocations();
      model::integrateInPlace(f.m, q, v, 1e-3);
    }
    EXPECT_EQ(allocs, 0u) << "law " << static_cast<int>(law);
    EXPECT_TRUE(ad.F_hat.allFinite());
    EXPECT_TRUE(ad.kp_h.allFinite() && ad.kd_h.allFinite());
    EXPECT_GT(ad.z_p.norm(), 0.0) << "law " << static_cast<int>(law) << ": degenerate (z = 0)";
    if (cfg.support_weight) {
      EXPECT_EQ(ad.support_weight, 1.0);  // one contact per foot: always balanced
    }
  }
}

// ---- support weight ------------------------------------------------------------

namespace {
// Two line feet of two point contacts each (front, back), as Draco2's.
struct TwoLineFeet {
  model::Model m = tinyModel();
  Config cfg = [] {
    Config c = torsoConfig();
    c.law = Config::Law::Invariant;
    c.support_weight = true;
    return c;
  }();
  AdaptationModel am{m, cfg, 1e-3, "adaptation", {{"l_foot"}, {"l_foot"}, {"r_foot"}, {"r_foot"}}};
  Eigen::Matrix3Xd F = Eigen::Matrix3Xd::Zero(3, 4);
  double weight(double lf, double lb, double rf, double rb) {
    F.row(2) << lf, lb, rf, rb;
    F.row(0) << 3.0, -2.0, 1.0, 4.0;  // tangential forces do not count
    return adaptation::supportWeight(am, {&F, &F, nullptr});
  }
};
}  // namespace

// w = sum_feet n min f_n / sum f_n, by hand: for a two-point foot 2 min / sum is
// 1 - |CoP - middle| / half length.
TEST(SupportWeight, IsTheLoadWeightedCopMarginOfEachFoot) {
  TwoLineFeet t;
  EXPECT_EQ(t.am.foot_size, (std::vector<int>{2, 2}));
  EXPECT_DOUBLE_EQ(t.weight(50, 50, 50, 50), 1.0);          // CoP in the middle of both feet
  EXPECT_DOUBLE_EQ(t.weight(30, 10, 20, 20), 0.75);         // (2 10 + 2 20) / 80
  EXPECT_DOUBLE_EQ(t.weight(0, 60, 5, 35), 0.1);            // left CoP on its heel: (0 + 2 5) / 100
  EXPECT_DOUBLE_EQ(t.weight(0, 60, 0, 40), 0.0);            // both feet at an edge
  EXPECT_DOUBLE_EQ(t.weight(0, 0, 45, 45), 1.0);            // an unloaded (swing) foot counts for nothing
  EXPECT_DOUBLE_EQ(t.weight(-5, 40, 20, 20), 40.0 / 80.0);  // a pulling contact is an unloaded one
  EXPECT_DOUBLE_EQ(t.weight(0, 0, 0, 0), 0.0);              // no load: no support
  // The CoP form: left foot, contacts 0.13 m apart, CoP 0.02 m behind the middle.
  const double L = 0.13, c = -0.02, f_total = 180;
  const double f_front = f_total * (0.5 + c / L), f_back = f_total - f_front;
  EXPECT_NEAR(t.weight(f_front, f_back, 0, 0), 1.0 - std::abs(c) / (L / 2), 1e-14);
  // Tilted normals: only the normal component is load.
  AdaptationModel tilted(t.m, t.cfg, 1e-3, "adaptation", {{"l_foot", Vector3d(0, 0, 2)}, {"l_foot", Vector3d(1, 0, 0)}});
  Eigen::Matrix3Xd F(3, 2);
  F << 10, 30, 0, 0, 30, 10;  // contact 0: normal force 30; contact 1: normal (x) force 30
  EXPECT_DOUBLE_EQ(adaptation::supportWeight(tilted, {&F, &F, nullptr}), 1.0);
  EXPECT_EQ(adaptation::supportWeight(t.am, {}), 0.0);  // no plan yet
  Eigen::Matrix3Xd wrong = Eigen::Matrix3Xd::Zero(3, 3);
  EXPECT_THROW(adaptation::supportWeight(t.am, {&wrong, &wrong, nullptr}), adaptation::AdaptationError);
}

// support_lift: a contact higher than its foot's lowest one counts with its planned load scaled
// by max(0, 1 - height / support_lift), measured from the points along the contact normal.
TEST(SupportWeight, ALiftedContactCountsAsUnloaded) {
  TwoLineFeet t;
  t.cfg.support_lift = 1e-3;
  const AdaptationModel am(t.m, t.cfg, 1e-3, "adaptation", {{"l_foot"}, {"l_foot"}, {"r_foot"}, {"r_foot"}});
  Eigen::Matrix3Xd F = Eigen::Matrix3Xd::Zero(3, 4), P = Eigen::Matrix3Xd::Zero(3, 4);
  F.row(2) << 30, 30, 20, 20;
  P.row(0) << 0.08, -0.05, 0.08, -0.05;
  P.row(1) << 0.1, 0.1, -0.1, -0.1;
  VectorXd balanced(2), load(2);
  auto weight = [&](double front_left_height) {
    P(2, 0) = front_left_height;
    return adaptation::supportWeight(am, {&F, &P, nullptr}, &balanced, &load);
  };
  EXPECT_DOUBLE_EQ(weight(0.0), 1.0);  // flat feet: the planned loads alone
  EXPECT_DOUBLE_EQ(balanced[0], 60.0);
  EXPECT_DOUBLE_EQ(load[0], 60.0);
  EXPECT_DOUBLE_EQ(weight(2.5e-4), (2 * 22.5 + 2 * 20) / 100.0);  // the toe counts 3/4 of its 30 N
  EXPECT_DOUBLE_EQ(balanced[0], 45.0);
  EXPECT_DOUBLE_EQ(load[0], 60.0);  // the load is the plan's
  EXPECT_DOUBLE_EQ(weight(1e-3), 0.4);  // on its heel: the left foot's balance is 0
  EXPECT_DOUBLE_EQ(balanced[0], 0.0);
  EXPECT_DOUBLE_EQ(balanced[1], 40.0);
  EXPECT_DOUBLE_EQ(load[1], 40.0);
  EXPECT_DOUBLE_EQ(weight(-1e-3), 0.4);  // the heel lifted instead (the toe is the lowest contact)
  // A foot raised as a whole is flat, and the off option ignores heights.
  P(2, 0) = P(2, 1) = 0.05;
  EXPECT_DOUBLE_EQ(adaptation::supportWeight(am, {&F, &P, nullptr}), 1.0);
  P(2, 0) = 0.01;
  EXPECT_DOUBLE_EQ(adaptation::supportWeight(t.am, {&F, &P, nullptr}), 1.0);
  // Heights along the contact normal: with normal +x the "height" is the x coordinate.
  const AdaptationModel side(t.m, t.cfg, 1e-3, "adaptation", {{"l_foot", Vector3d(1, 0, 0)}, {"l_foot", Vector3d(1, 0, 0)}});
  Eigen::Matrix3Xd Fs = Eigen::Matrix3Xd::Zero(3, 2), Ps = Eigen::Matrix3Xd::Zero(3, 2);
  Fs.row(0) << 30, 30;
  Ps.row(2) << 0.05, -0.08;  // apart along z, level along x
  EXPECT_DOUBLE_EQ(adaptation::supportWeight(side, {&Fs, &Ps, nullptr}), 1.0);
  Ps(0, 0) = 5e-4;
  EXPECT_DOUBLE_EQ(adaptation::supportWeight(side, {&Fs, &Ps, nullptr}), 0.5);
  // No plan: zeros; the lift needs the points; the per-foot outputs come in pairs of the feet's size.
  balanced.setOnes(), load.setOnes();
  EXPECT_EQ(adaptation::supportWeight(am, {}, &balanced, &load), 0.0);
  EXPECT_EQ(balanced.norm() + load.norm(), 0.0);
  EXPECT_THROW(adaptation::supportWeight(am, {&F, nullptr, nullptr}), adaptation::AdaptationError);
  VectorXd wrong(3);
  EXPECT_THROW(adaptation::supportWeight(am, {&F, &P, nullptr}, &wrong, &load), adaptation::AdaptationError);
  EXPECT_THROW(adaptation::supportWeight(am, {&F, &P, nullptr}, &balanced, nullptr), adaptation::AdaptationError);
}

// support_scope foot: w_j = n_f min f_n / F_max + (1 - F_f / F_max) w. Equal loads: each leg
// gets its own foot's balance; a lighter foot's leg is blended towards w, an unloaded foot's leg
// and a joint above both feet (the waist) get w.
TEST(AdaptGains, FootScopeWeighsEachLegByItsFoot) {
  TwoLineFeet t;
  Config plain = t.cfg;
  plain.support_weight = false;
  t.cfg.support_scope = Config::SupportScope::Foot;
  const AdaptationModel am(t.m, t.cfg, 1e-3, "adaptation", {{"l_foot"}, {"l_foot"}, {"r_foot"}, {"r_foot"}});
  const int lh = t.m.jointId("l_hip"), lk = t.m.jointId("l_knee"), rh = t.m.jointId("r_hip"), rk = t.m.jointId("r_knee");
  const int waist = t.m.jointId("waist");
  EXPECT_EQ(am.joint_foot[lh], 0);
  EXPECT_EQ(am.joint_foot[lk], 0);
  EXPECT_EQ(am.joint_foot[rh], 1);
  EXPECT_EQ(am.joint_foot[rk], 1);
  EXPECT_EQ(am.joint_foot[waist], -1);
  AdaptationModel am_plain(t.m, plain, 1e-3);
  AdaptationData ad(am), ad_plain(am_plain);
  Snapshot s[2] = {Snapshot(t.m, am), Snapshot(t.m, am)};
  VectorXd q, v;
  genericState(t.m, q, v, 6);
  const VectorXd q_des = model::integrate(t.m, q, 0.01 * VectorXd::Ones(t.m.nv), 1.0);
  const VectorXd kp = VectorXd::Constant(t.m.nj, 100.0), kd = VectorXd::Constant(t.m.nj, 20.0);
  const VectorXd kph = VectorXd::Constant(t.m.nj, 150.0), kdh = VectorXd::Constant(t.m.nj, 10.0);
  Eigen::Matrix3Xd P = Eigen::Matrix3Xd::Zero(3, 4);
  for (int k = 0; k < 8; ++k) {
    // Left foot 30 / 10 N (balance 0.5), right 20 / 20 N (1): w = 0.75. Ticks 3-4: right 10 / 10 N,
    // w = 40 / 60, the right leg 20 / 40 + (1 - 20 / 40) w = 5 / 6. From tick 5 the right foot is
    // unloaded: its leg takes w = 0.5.
    if (k < 3) t.F.row(2) << 30, 10, 20, 20;
    else if (k < 5) t.F.row(2) << 30, 10, 10, 10;
    else t.F.row(2) << 30, 10, 0, 0;
    adaptation::evaluateSnapshot(t.m, am, s[k % 2], q, v);
    adaptation::adaptGains(t.m, am, ad, s[(k + 1) % 2], s[k % 2], q_des, {&t.F, &P, nullptr}, kp, kd, kph, kdh);
    adaptation::adaptGains(t.m, am_plain, ad_plain, s[(k + 1) % 2], s[k % 2], q_des, {&t.F, &P, nullptr}, kp, kd,
                           kph, kdh);
    model::integrateInPlace(t.m, q, v, 1e-3);
    if (k == 0) continue;  // no previous sample: z = 0
    const double w = k < 3 ? 0.75 : k < 5 ? 40.0 / 60.0 : 0.5, right = k < 3 ? 1.0 : k < 5 ? 5.0 / 6.0 : w;
    EXPECT_DOUBLE_EQ(ad.support_weight, w);
    EXPECT_EQ(ad.z_p, ad_plain.z_p);  // the law itself is unchanged
    EXPECT_GT(ad.z_p.norm(), 0.0);
    const double expect[] = {0.5, 0.5, right, right, w};
    for (const auto& [j, weight] : {std::pair{lh, expect[0]}, std::pair{lk, expect[1]}, std::pair{rh, expect[2]},
                                    std::pair{rk, expect[3]}, std::pair{waist, expect[4]}}) {
      EXPECT_NEAR(ad.joint_support[j], weight, 1e-15) << "tick " << k << " joint " << j;
      EXPECT_NEAR(ad.z_p_used[j], weight * ad_plain.z_p_used[j], 1e-12 * std::abs(ad_plain.z_p_used[j]));
      EXPECT_NEAR(ad.z_d_used[j], weight * ad_plain.z_d_used[j], 1e-12 * std::abs(ad_plain.z_d_used[j]) + 1e-300);
    }
  }
}

// With the reference rule (W_n^d)^2 = k^_p the weighted update is eps = w eps(w = 1) for
// either damping target; w = 0 is the fixed controller's gains bit for bit.
TEST(GainUpdate, SupportWeightScalesTheAdaptation) {
  GainFixture f;
  f.kd[1] = 1.0;
  for (double ratio : {1.5, 0.0}) {
    Config cfg = torsoConfig();
    cfg.damping_ratio = ratio;
    cfg.eps_p_min = cfg.eps_d_min = -1e9;
    cfg.eps_p_max = cfg.eps_d_max = 1e9;
    std::srand(5);
    const VectorXd zp = 60.0 * VectorXd::Random(f.m.nj).cwiseAbs(), zd = 8.0 * VectorXd::Random(f.m.nj).cwiseAbs();
    AdaptationModel full_model(f.m, cfg, 1e-3);
    AdaptationData full(full_model);
    full.z_p_used = zp, full.z_d_used = zd;
    adaptation::updateGains(full_model, full, f.kp, f.kd, f.kph, f.kdh);
    cfg.support_weight = true;
    AdaptationModel am(f.m, cfg, 1e-3, "adaptation", {{"l_foot"}});
    AdaptationData ad(am);
    for (double w : {1.0, 0.6, 0.25, 0.0}) {
      // adaptGains scales z by w and sets the weights for the damping target.
      ad.support_weight = w;
      ad.joint_support.setConstant(w);
      ad.z_p_used = w * zp, ad.z_d_used = w * zd;
      adaptation::updateGains(am, ad, f.kp, f.kd, f.kph, f.kdh);
      for (int j = 0; j < f.m.nj; ++j) {
        EXPECT_NEAR(ad.eps_p[j], w * full.eps_p[j], 1e-11) << "w " << w << " ratio " << ratio;
        EXPECT_NEAR(ad.eps_d[j], w * full.eps_d[j], 1e-11) << "w " << w << " ratio " << ratio;
      }
      if (w == 0.0) {
        EXPECT_EQ(ad.kp_h, f.kph);
        EXPECT_EQ(ad.kd_h, f.kdh);
      }
    }
  }
}

// In Algorithm 1 the weight comes from the planned forces of the last QP and scales z.
TEST(AdaptGains, SupportWeightScalesZOfTheInvariantLaw) {
  TwoLineFeet t;
  Config plain = t.cfg;
  plain.support_weight = false;
  AdaptationModel am_plain(t.m, plain, 1e-3);
  AdaptationData ad(t.am), ad_plain(am_plain);
  Snapshot s[2] = {Snapshot(t.m, t.am), Snapshot(t.m, t.am)};
  VectorXd q, v;
  genericState(t.m, q, v, 6);
  const VectorXd q_des = model::integrate(t.m, q, 0.01 * VectorXd::Ones(t.m.nv), 1.0);
  const VectorXd kp = VectorXd::Constant(t.m.nj, 100.0), kd = VectorXd::Constant(t.m.nj, 20.0);
  const VectorXd kph = VectorXd::Constant(t.m.nj, 150.0), kdh = VectorXd::Constant(t.m.nj, 10.0);
  t.F.row(2) << 30, 10, 20, 20;
  Eigen::Matrix3Xd P = Eigen::Matrix3Xd::Zero(3, 4);
  for (int k = 0; k < 4; ++k) {
    adaptation::evaluateSnapshot(t.m, t.am, s[k % 2], q, v);
    adaptation::adaptGains(t.m, t.am, ad, s[(k + 1) % 2], s[k % 2], q_des, {&t.F, &P, nullptr}, kp, kd, kph, kdh);
    adaptation::adaptGains(t.m, am_plain, ad_plain, s[(k + 1) % 2], s[k % 2], q_des, {&t.F, &P, nullptr}, kp, kd, kph,
                           kdh);
    if (k > 0) {
      EXPECT_DOUBLE_EQ(ad.support_weight, 0.75);
      EXPECT_EQ(ad.z_p, ad_plain.z_p);  // the law itself is unchanged
      EXPECT_GT(ad.z_p.norm(), 0.0);
      EXPECT_LT((ad.z_p_used - 0.75 * ad_plain.z_p_used).norm(), 1e-12 * ad_plain.z_p_used.norm());
    }
    model::integrateInPlace(t.m, q, v, 1e-3);
  }
}

TEST(AdaptationConfig, EstimateAndItsUsesParse) {
  const adaptation::Config c = adaptation::parseConfig(
      YAML::Load("{estimate_acceleration: paper, estimate_contacts: dynamics, estimate_regularisation: 1e-4, "
                 "push_lean: true, push_lean_max: 0.05, push_feedforward: true}"),
      "cfg.yaml");
  EXPECT_EQ(c.estimate_acceleration, adaptation::Config::Acceleration::Paper);
  EXPECT_EQ(c.estimate_contacts, adaptation::Config::Contacts::Dynamics);
  EXPECT_DOUBLE_EQ(c.estimate_regularisation, 1e-4);
  EXPECT_TRUE(c.push_lean);
  EXPECT_DOUBLE_EQ(c.push_lean_max, 0.05);
  EXPECT_TRUE(c.push_feedforward);
  const adaptation::Config d = adaptation::parseConfig(YAML::Node(), "cfg.yaml");
  EXPECT_EQ(d.estimate_acceleration, adaptation::Config::Acceleration::Velocity);
  EXPECT_EQ(d.estimate_contacts, adaptation::Config::Contacts::Planned);
  EXPECT_FALSE(d.push_lean || d.push_feedforward);
  EXPECT_THROW(adaptation::parseConfig(YAML::Load("{push_lean_max: 0}"), "cfg.yaml"), adaptation::AdaptationError);
  EXPECT_THROW(adaptation::parseConfig(YAML::Load("{estimate_contacts: sensed}"), "cfg.yaml"), adaptation::AdaptationError);
}

// Condition 3 clamps eps by default; gate_condition3 follows Algorithm 1 as printed: a tick on
// which a clamp acted keeps the nominal gains.
TEST(GainUpdate, GateCondition3KeepsTheNominalGainsWhereAClampActed) {
  GainFixture f;
  for (bool gate : {false, true}) {
    Config cfg = torsoConfig();
    cfg.gate_condition3 = gate;
    AdaptationModel am(f.m, cfg, 1e-3);
    AdaptationData ad(am);
    ad.z_p_used = VectorXd::Constant(f.m.nj, 10.0);
    ad.z_p_used[0] = 1000.0;  // eps_p = z_p = 1000 > 350: clamped
    ad.z_d_used.setZero();
    adaptation::updateGains(am, ad, f.kp, f.kd, f.kph, f.kdh);
    EXPECT_FALSE(ad.condition3);
    EXPECT_EQ(ad.applied, !gate);
    EXPECT_DOUBLE_EQ(ad.kp_h[0], gate ? f.kph[0] : f.kph[0] + cfg.eps_p_max);
    EXPECT_DOUBLE_EQ(ad.kp_h[1], gate ? f.kph[1] : f.kph[1] + 10.0);
  }
}

// A surface contact is a foot of its own whose balance is its CoP margin in its sole rectangle,
// min(1 - |u - c_u| / half_length, 1 - |v - c_v| / half_width), by hand; the feet weighted by load.
TEST(SupportWeight, ASurfaceContactWeighsByItsCopMargin) {
  const model::Model m = tinyModel();
  Config cfg = torsoConfig();
  cfg.support_weight = true;
  // Soles 0.27 x 0.16 m centred 0.02 m ahead of the frame and 0.01 m below it.
  const Vector3d c(0.02, 0.0, -0.01);
  const adaptation::SupportContact left{"l_foot", Vector3d::UnitZ(), true, 0.135, 0.08, c};
  const adaptation::SupportContact right{"r_foot", Vector3d::UnitZ(), true, 0.135, 0.08, c};
  const AdaptationModel am(m, cfg, 1e-3, "adaptation", {left, right});
  EXPECT_EQ(am.foot_size, (std::vector<int>{1, 1}));
  // World wrench at the frame origin putting the CoP at local (u, v) on the sole plane, with
  // normal load fz and a tangential force (which moves the couple, not the CoP).
  auto wrench = [&](const Eigen::Matrix3d& R, double u, double v, double fz, Vector3d& f, Vector3d& mo) {
    const Vector3d fl(7.0, -4.0, fz), p(u, v, c.z());
    f = R * fl;
    mo = R * p.cross(fl);
  };
  Eigen::Matrix3Xd F(3, 2), T(3, 2), P = Eigen::Matrix3Xd::Zero(3, 2);
  std::vector<Eigen::Matrix3d> rot(2, Eigen::Matrix3d::Identity());
  const Eigen::Matrix3d yaw = Eigen::AngleAxisd(1.1, Vector3d::UnitZ()).toRotationMatrix();
  rot[1] = yaw;  // the right foot turned: its margin is read in its own frame
  auto weight = [&](double ul, double vl, double fl, double ur, double vr, double fr) {
    Vector3d f, mo;
    wrench(rot[0], ul, vl, fl, f, mo);
    F.col(0) = f, T.col(0) = mo;
    wrench(rot[1], ur, vr, fr, f, mo);
    F.col(1) = f, T.col(1) = mo;
    adaptation::PlannedContacts pc{&F, &P, &T, &rot};
    return adaptation::supportWeight(am, pc);
  };
  EXPECT_NEAR(weight(0.02, 0.0, 600, 0.02, 0.0, 600), 1.0, 1e-12);          // both CoPs centred
  EXPECT_NEAR(weight(0.02 + 0.0675, 0.0, 600, 0.02, 0.0, 0), 0.5, 1e-12);   // half-way to the toe, one foot
  EXPECT_NEAR(weight(0.02, -0.06, 300, 0.02, 0.02, 900), (300 * 0.25 + 900 * 0.75) / 1200, 1e-12);
  EXPECT_NEAR(weight(0.02 - 0.135, 0.0, 500, 0.02, 0.0, 500), 0.5, 1e-12);  // left CoP on its heel edge
  EXPECT_NEAR(weight(0.3, 0.0, 500, 0.02, 0.0, 0), 0.0, 1e-12);             // outside the sole: no margin
  adaptation::PlannedContacts no_rot{&F, &P, &T, nullptr};
  EXPECT_THROW(adaptation::supportWeight(am, no_rot), adaptation::AdaptationError);
}
