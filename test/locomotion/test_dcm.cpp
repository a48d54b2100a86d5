// DCM plan (eqs. 37-38): end-of-step values against hand computation and the
// sanity figures of a 5-step walk, continuity at every phase boundary, and the
// CoM reference against eq. (38)'s Euler recursion.
#include <gtest/gtest.h>

#include <cmath>
#include <pushbench/locomotion/walking_generator.hpp>

#include "walk_driver.hpp"

namespace loco = pb::locomotion;

namespace {
// A generator whose walk starts at t = 0 from the standing input (feet at y = +-0.135).
struct Planned {
  loco::WalkingGenerator gen;
  explicit Planned(const loco::WalkingConfig& c) : gen(c) { gen.update(pbtest::standingInput()); }
  const loco::DcmPlanner& plan() const { return gen.dcmPlan(); }
};
loco::WalkingConfig startAtZero() {
  loco::WalkingConfig c;
  c.start_time = 0.0;
  c.stand_time = 0.0;
  return c;
}
}  // namespace

// Steps = 2, no square-up: L to (0.1, 0.135), R to (0.2, -0.135). VRPs Dz above
// r1 = (0, -0.135) (stance), r2 = (0.1, 0.135), r3 = mid of the last two = (0.15, 0).
// With b = sqrt(1.015 / 9.81) = 0.321661 s, e = exp(-1.2 / b) = 0.0239776:
//   xi_eos,3 = xi_eos,2 = r3; xi_eos,1 = r2 + e (r3 - r2) = (0.101199, 0.131763);
//   xi_eos,0 = r1 + e (xi_eos,1 - r1) = (0.0024265, -0.1286037);
// the first DS ends 0.225 s into interval 1 at r1 + exp(0.225 / b)(xi_eos,0 - r1)
//   = (0.0048839, -0.1221259).
TEST(LocomotionDcm, EndOfStepValuesOfAHandComputedTwoStepPlan) {
  loco::WalkingConfig c = startAtZero();
  c.steps = 2;
  c.square_up = false;
  Planned p(c);
  const auto& plan = p.plan();
  ASSERT_EQ(plan.intervalCount(), 4);
  EXPECT_NEAR(p.gen.timeConstant(), 0.3216611, 1e-7);
  const double dz = 1.015;
  EXPECT_TRUE(plan.vrp(1).isApprox(Eigen::Vector3d(0, -0.135, dz), 1e-12));
  EXPECT_TRUE(plan.vrp(2).isApprox(Eigen::Vector3d(0.1, 0.135, dz), 1e-12));
  EXPECT_TRUE(plan.vrp(3).isApprox(Eigen::Vector3d(0.15, 0, dz), 1e-12));
  const double dur[4] = {0.45, 1.2, 1.2, 0.225};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(plan.intervalDuration(i), dur[i], 1e-12);
  auto near = [](const Eigen::Vector3d& v, double x, double y) {
    return std::abs(v.x() - x) < 1e-6 && std::abs(v.y() - y) < 1e-6 && std::abs(v.z() - 1.015) < 1e-9;
  };
  EXPECT_TRUE(near(plan.endOfStep(3), 0.15, 0.0));
  EXPECT_TRUE(near(plan.endOfStep(2), 0.15, 0.0));
  EXPECT_TRUE(near(plan.endOfStep(1), 0.1011989, 0.1317630)) << plan.endOfStep(1).transpose();
  EXPECT_TRUE(near(plan.endOfStep(0), 0.0024265, -0.1286037)) << plan.endOfStep(0).transpose();
  loco::DcmState s;
  plan.dcm(0.45 + 0.225, s);
  EXPECT_TRUE(near(s.pos, 0.0048839, -0.1221259)) << s.pos.transpose();
  // The plan starts at the measured DCM, at rest.
  plan.dcm(0.0, s);
  EXPECT_TRUE(s.pos.isApprox(Eigen::Vector3d(0, 0, dz), 1e-12));
  EXPECT_LT(s.vel.norm(), 1e-12);
}

// d = 0.1, w = 0.27, 5 steps + square-up: lateral xi_eos alternates +-0.1287, the
// forward xi_eos leads the next VRP by 0.0025 (steady middle steps), xi_eos before the square-up is
// (0.500, 0.1318), the final one (0.5, 0), and the plan lasts 8.616 s.
TEST(LocomotionDcm, SanityValuesOfTheFiveStepWalk) {
  Planned p(startAtZero());
  const auto& plan = p.plan();
  ASSERT_EQ(plan.intervalCount(), 8);  // transfer, 6 swings, end
  // The middle steps (the last two feel the end of the walk).
  for (int i = 1; i <= 3; ++i) {
    const Eigen::Vector3d& e = plan.endOfStep(i);
    EXPECT_NEAR(std::abs(e.y()), 0.1287, 5e-5) << i;
    EXPECT_GT(e.y() * plan.vrp(i + 1).y(), 0.0) << "xi_eos lies on the side of the next VRP, " << i;
    EXPECT_NEAR(e.x() - plan.vrp(i + 1).x(), 0.0025, 5e-5) << i;
  }
  EXPECT_NEAR(plan.endOfStep(5).x(), 0.500, 5e-4);
  EXPECT_NEAR(plan.endOfStep(5).y(), 0.1318, 5e-5);
  EXPECT_NEAR(plan.endOfStep(7).x(), 0.5, 1e-12);
  EXPECT_NEAR(plan.endOfStep(7).y(), 0.0, 1e-12);
  EXPECT_NEAR(plan.duration(), 8.616, 5e-4);
  EXPECT_NEAR(plan.timing().settle, 0.741, 5e-4);
}

// Position and velocity of the DCM and of the CoM reference are continuous at
// every piece boundary, and the boundaries fall where the phases change.
TEST(LocomotionDcm, ContinuousAtEveryPhaseBoundary) {
  for (double alpha : {0.5, 0.3}) {
    loco::WalkingConfig c = startAtZero();
    c.alpha = alpha;
    Planned p(c);
    const auto& plan = p.plan();
    const double b = p.gen.timeConstant();
    ASSERT_EQ(plan.segmentCount(), 2 * 7);
    for (int k = 1; k < plan.segmentCount(); ++k) {
      const auto& a = plan.segment(k - 1);
      const auto& s = plan.segment(k);
      ASSERT_NEAR(a.t1, s.t0, 1e-12);
      loco::DcmState xa, xs;
      loco::ComState ca, cs;
      loco::dcmOnSegment(a, b, a.t1 - a.t0, xa);
      loco::dcmOnSegment(s, b, 0.0, xs);
      loco::comOnSegment(a, b, a.t1 - a.t0, ca);
      loco::comOnSegment(s, b, 0.0, cs);
      EXPECT_LT((xa.pos - xs.pos).norm(), 1e-10) << "alpha " << alpha << " boundary " << k;
      EXPECT_LT((xa.vel - xs.vel).norm(), 1e-9) << "alpha " << alpha << " boundary " << k;
      EXPECT_LT((ca.pos - cs.pos).norm(), 1e-10) << k;
      EXPECT_LT((ca.vel - cs.vel).norm(), 1e-9) << k;
    }
    // Piece k >= 1 alternates single support (exponential, t_ss long) and double support (t_ds long).
    const double t_ds = c.t_ds, first = c.t_ds + (1 - alpha) * c.t_ds;
    EXPECT_NEAR(plan.segment(0).t1, first, 1e-12);
    for (int k = 1; k + 1 < plan.segmentCount(); ++k) {
      const auto& s = plan.segment(k);
      const bool ss = (k % 2) == 1;
      EXPECT_EQ(s.kind == loco::DcmSegment::kExponential, ss) << k;
      EXPECT_NEAR(s.t1 - s.t0, ss ? c.t_ss : t_ds, 1e-12) << k;
    }
    // In single support the DCM obeys xi_dot = (xi - r) / b around the stance VRP.
    const auto& ss1 = plan.segment(1);
    loco::DcmState x;
    loco::dcmOnSegment(ss1, b, 0.3, x);
    EXPECT_LT((x.vel - (x.pos - plan.vrp(1)) / b).norm(), 1e-12);
    // The last DS ends on the final VRP at rest.
    plan.dcm(plan.endTime(), x);
    EXPECT_LT((x.pos - plan.vrp(7)).norm(), 1e-12);
    EXPECT_LT(x.vel.norm(), 1e-12);
  }
}

// The closed-form CoM is the limit of eq. (38): x_k = x_{k-1} + dt (xi(t_k) - x_{k-1}) / b.
// Euler's error is first order in dt, so halving dt halves it; and the closed
// form's velocity and acceleration are the derivatives of its position.
TEST(LocomotionDcm, ComReferenceIsConsistentWithEq38) {
  loco::WalkingConfig c = startAtZero();
  Planned p(c);
  const auto& plan = p.plan();
  const double b = p.gen.timeConstant();
  const double T = plan.duration() + 1.0;
  auto eulerError = [&](double dt) {
    loco::ComState cf;
    loco::DcmState xi;
    plan.com(0.0, cf);
    Eigen::Vector3d x = cf.pos;
    double worst = 0.0;
    const long n = static_cast<long>(T / dt + 0.5);
    for (long k = 1; k <= n; ++k) {
      const double t = static_cast<double>(k) * dt;
      plan.dcm(t, xi);
      const Eigen::Vector3d xd = -(x - xi.pos) / b;
      x += xd * dt;
      plan.com(t, cf);
      worst = std::max(worst, (x - cf.pos).norm());
    }
    return worst;
  };
  const double e1 = eulerError(1e-3), e2 = eulerError(5e-4);
  EXPECT_LT(e1, 1e-3);
  EXPECT_GT(e1, 1e-6) << "the comparison must see Euler's error";
  EXPECT_NEAR(e1 / e2, 2.0, 0.1);

  const double h = 1e-6;
  double worst_v = 0, worst_a = 0, worst_ode = 0;
  for (double t = 0.01; t < T; t += 0.0137) {
    loco::ComState m, q, pl;
    loco::DcmState xi;
    plan.com(t - h, m);
    plan.com(t, q);
    plan.com(t + h, pl);
    plan.dcm(t, xi);
    worst_v = std::max(worst_v, ((pl.pos - m.pos) / (2 * h) - q.vel).norm());
    worst_a = std::max(worst_a, ((pl.vel - m.vel) / (2 * h) - q.acc).norm());
    worst_ode = std::max(worst_ode, (q.pos + b * q.vel - xi.pos).norm());  // eq. (37)
  }
  EXPECT_LT(worst_v, 1e-6);
  EXPECT_LT(worst_a, 1e-4);
  EXPECT_LT(worst_ode, 1e-12);
  // After settling the CoM has covered the fraction `settle` of its last move and keeps converging.
  loco::ComState end;
  plan.com(plan.duration() + 3.0, end);
  EXPECT_LT((end.pos - plan.vrp(7)).norm(), 1e-4);
}

TEST(LocomotionDcm, PlannerRejectsBadPreconditions) {
  loco::DcmPlanner planner(3);
  loco::DcmTiming t;
  const Eigen::Vector3d z = Eigen::Vector3d::Zero();
  Eigen::Vector3d v[4] = {z, z, z, z};
  EXPECT_THROW(planner.plan(t, z, z, z, 0.0, v, 0), std::invalid_argument);
  EXPECT_THROW(planner.plan(t, z, z, z, 0.0, v, 4), std::invalid_argument);
  EXPECT_THROW(planner.plan(t, z, z, z, -t.t_ds, v, 2), std::invalid_argument);
  t.alpha = 1.0;
  EXPECT_THROW(planner.plan(t, z, z, z, 0.0, v, 2), std::invalid_argument);
}
