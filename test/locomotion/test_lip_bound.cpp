// The LIP push bound (lip_bound.hpp, walking_support.hpp) against closed forms.
//
// A constant push a = F/m on [0, T) acting on a pendulum at rest whose CoP may
// go up to a distance d beyond the CoM in the push direction: the DCM obeys
// xi' = w (xi - z), z = p - a/w^2, and the best CoP is the edge (p = d), so the
// DCM ends the push at xi(T) = (a/w^2 - d)(e^{wT} - 1) when a/w^2 > d. It
// survives iff xi(T) <= d, i.e.
//   F <= m g d / (h (1 - e^{-w T})),
// which for a long push is the static bound m g d / h (the CoP offset F h/(m g)
// reaching the sole edge).
#include <gtest/gtest.h>

#include <cmath>
#include <pushbench/locomotion/lip_bound.hpp>
#include <pushbench/locomotion/walking_support.hpp>

namespace loco = pb::locomotion;

namespace {

constexpr double kMass = 135.9, kG = 9.81, kH = 0.976;

loco::SoleRectangle sole(double x, double y, double yaw = 0.0) {
  loco::SoleRectangle r;
  r.centre = Eigen::Vector2d(x, y);
  r.yaw = yaw;
  r.half_length = 0.135;
  r.half_width = 0.08;
  return r;
}

loco::LipBoundProblem standing(std::vector<loco::SoleRectangle> soles, double t1) {
  loco::LipBoundProblem p;
  p.mass = kMass;
  p.gravity = kG;
  p.height = kH;
  loco::SupportInterval iv;
  iv.t0 = 0.0;
  iv.t1 = t1;
  iv.soles = std::move(soles);
  p.support.push_back(iv);
  return p;
}

double finiteWindowBound(double d, double T) {
  const double w = std::sqrt(kG / kH);
  return kMass * kG * d / (kH * (1.0 - std::exp(-w * T)));
}

// Steps each LP sample with its CoP by the exact transition (from the LP's own
// state: the open-loop pendulum would amplify the solver's 1e-9 over 30 s by
// e^93) and checks every constraint.
void expectSolutionConsistent(const loco::LipBoundProblem& p, const loco::LipBoundResult& r) {
  ASSERT_EQ(r.cop.size() + 1, r.t.size());
  const double w = std::sqrt(p.gravity / p.height);
  const Eigen::Vector2d u = p.direction.normalized();
  EXPECT_NEAR((r.com[0] - p.com0).norm(), 0.0, 1e-12);
  std::size_t si = 0;
  for (std::size_t k = 0; k < r.cop.size(); ++k) {
    const double t0 = r.t[k], tau = r.t[k + 1] - t0, mid = t0 + 0.5 * tau;
    while (p.support[si].t1 <= mid) ++si;
    const loco::SupportInterval& iv = p.support[si];
    // CoP in the hull: the LP's lifted form is exact, so it is enough that the
    // CoP is a convex combination; check it against the polygon's half-planes
    // through the support function of every axis direction of every sole.
    for (const loco::SoleRectangle& e : iv.soles)
      for (double ang : {e.yaw, e.yaw + M_PI / 2, e.yaw + M_PI, e.yaw - M_PI / 2}) {
        const Eigen::Vector2d n(std::cos(ang), std::sin(ang));
        double support = -INFINITY;
        for (const loco::SoleRectangle& s : iv.soles)
          for (int cx : {-1, 1})
            for (int cy : {-1, 1}) {
              const Eigen::Vector2d corner =
                  s.centre + Eigen::Rotation2Dd(s.yaw) * Eigen::Vector2d(cx * s.half_length, cy * s.half_width);
              support = std::max(support, n.dot(corner));
            }
        EXPECT_LE(n.dot(r.cop[k]), support + 1e-6) << "t " << t0;
      }
    Eigen::Vector2d c = r.com[k], v = r.vel[k];
    const double a = mid >= p.push_t0 && mid < p.push_t1 ? r.fraction * p.gravity : 0.0;
    for (int j = 0; j < 2; ++j) loco::lipStep(w, tau, r.cop[k][j], a * u[j], c[j], v[j]);
    EXPECT_NEAR(c.x(), r.com[k + 1].x(), 1e-6);
    EXPECT_NEAR(c.y(), r.com[k + 1].y(), 1e-6);
    EXPECT_NEAR((v - r.vel[k + 1]).norm(), 0.0, 1e-6);
    EXPECT_GE(c.y(), iv.lateral_min - 1e-6);
    EXPECT_LE(c.y(), iv.lateral_max + 1e-6);
  }
}

}  // namespace

TEST(LocomotionLipBound, ExactStepMatchesTheClosedFormPendulum) {
  // From rest at the pivot offset: c(t) - z = (c0 - z) cosh(wt).
  const double w = 3.0, p = 0.1, a = 0.6, z = p - a / (w * w);
  double c = 0.3, v = 0.0;
  loco::lipStep(w, 0.2, p, a, c, v);
  EXPECT_NEAR(c, z + (0.3 - z) * std::cosh(0.6), 1e-15);
  EXPECT_NEAR(v, (0.3 - z) * w * std::sinh(0.6), 1e-15);
}

TEST(LocomotionLipBound, StaticPushInDoubleSupportReachesTheSoleEdge) {
  // Feet side by side, both rotated by 30 deg with the frame: a push along the
  // feet's lateral axis from a pendulum at rest over their centre. The hull's
  // edge lies d = w/2 + half_width from the centre; a 30 s push is static.
  const double yaw = M_PI / 6, half = 0.135;
  const Eigen::Vector2d lat(-std::sin(yaw), std::cos(yaw));
  loco::LipBoundProblem p = standing({sole(half * lat.x(), half * lat.y(), yaw), sole(-half * lat.x(), -half * lat.y(), yaw)}, 31.0);
  p.direction = -lat;
  p.push_t0 = 0.0;
  p.push_t1 = 30.0;
  p.dt = 0.05;
  const loco::LipBoundResult r = loco::maximalPush(p);
  ASSERT_EQ(r.status, loco::LipBoundStatus::kOptimal) << r.message;
  const double d = half + 0.08, expected = kMass * kG * d / kH;
  EXPECT_NEAR(r.force, expected, 1e-6 * expected);
  EXPECT_NEAR(r.force, 293.68, 0.01);
  expectSolutionConsistent(p, r);
  // The same push along the feet's length: d = half_length.
  p.direction = Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
  const loco::LipBoundResult rx = loco::maximalPush(p);
  ASSERT_EQ(rx.status, loco::LipBoundStatus::kOptimal) << rx.message;
  EXPECT_NEAR(rx.force, kMass * kG * 0.135 / kH, 1e-6 * rx.force);
}

TEST(LocomotionLipBound, ShortPushInSingleSupportFromAnOffCentreCom) {
  // One sole, the CoM at rest 3 cm behind its centre, a forward push for 0.4 s:
  // d = 0.135 + 0.03 to the toe, then 2 s of single support to recover.
  loco::LipBoundProblem p = standing({sole(0.03, 0.0)}, 2.4);
  p.direction = Eigen::Vector2d(1, 0);
  p.push_t0 = 0.0;
  p.push_t1 = 0.4;
  const loco::LipBoundResult r = loco::maximalPush(p);
  ASSERT_EQ(r.status, loco::LipBoundStatus::kOptimal) << r.message;
  const double expected = finiteWindowBound(0.165, 0.4);
  EXPECT_NEAR(r.force, expected, 1e-6 * expected);
  expectSolutionConsistent(p, r);
  // It is a maximum: 0.1 % more is infeasible, 0.1 % less feasible.
  EXPECT_EQ(loco::pushFeasible(p, 1.001 * expected).status, loco::LipBoundStatus::kInfeasible);
  EXPECT_EQ(loco::pushFeasible(p, 0.999 * expected).status, loco::LipBoundStatus::kOptimal);
  // With 1 s of warning (the CoP free before the push) the pendulum first leans
  // into the push; along x nothing bounds the lean but the sole: far more.
  p.support[0].t1 = 3.4;
  p.push_t0 = 1.0;
  p.push_t1 = 1.4;
  EXPECT_GT(loco::maximalPush(p).force, 2.0 * expected);
}

TEST(LocomotionLipBound, LeaningIntoAKnownPushIsLimitedByTheLateralBand) {
  // Full knowledge: 3 s before a long push the pendulum can move its CoM into the
  // push up to the band edge (the far sole centre, w/2 from the middle) and hold
  // it there, so the static bound grows to m g (d + w/2) / h.
  const double half = 0.135;
  loco::LipBoundProblem p = standing({sole(0, half), sole(0, -half)}, 34.0);
  p.support[0].lateral_min = -half;
  p.support[0].lateral_max = half;
  p.direction = Eigen::Vector2d(0, -1);
  p.push_t0 = 3.0;
  p.push_t1 = 33.0;
  p.dt = 0.05;
  const loco::LipBoundResult r = loco::maximalPush(p);
  ASSERT_EQ(r.status, loco::LipBoundStatus::kOptimal) << r.message;
  const double expected = kMass * kG * (half + 0.08 + half) / kH;
  EXPECT_NEAR(r.force, expected, 1e-5 * expected);
  expectSolutionConsistent(p, r);
  // Without the band the lean is limited only by the 3 s of preparation: far more.
  p.support[0].lateral_min = -INFINITY;
  p.support[0].lateral_max = INFINITY;
  EXPECT_GT(loco::maximalPush(p).force, 2.0 * expected);
}

TEST(LocomotionLipBound, DoubleSupportIsTheConvexHullNotTheUnionOfTheSoles) {
  // Feet 0.4 m apart along x and 0.27 m across: the CoM over the middle has no
  // sole under it, but it is inside the hull. A pendulum at rest there needs the
  // CoP at its own position: feasible with the hull, not with either sole.
  loco::LipBoundProblem p = standing({sole(0.2, 0.135), sole(-0.2, -0.135)}, 2.0);
  p.push_t0 = 0.5;
  p.push_t1 = 0.6;
  const loco::LipBoundResult r = loco::pushFeasible(p, 0.0);
  ASSERT_EQ(r.status, loco::LipBoundStatus::kOptimal) << r.message;
  for (const Eigen::Vector2d& c : r.com) EXPECT_LT(c.norm(), 1e-6);
  // The hull's lower edge at x = 0 runs from the corner (-0.065, -0.215) to
  // (0.335, 0.055): y = -0.171125, so a long push along -y that the CoM takes
  // standing still over the middle is m g 0.171125 / h. Moving the CoM toward the
  // right sole (where the hull reaches y = -0.215) while pushed gains a little,
  // never more than the deepest point allows.
  p.support[0].t1 = 31.0;
  p.push_t0 = 0.0;
  p.push_t1 = 30.0;
  p.direction = Eigen::Vector2d(0, -1);
  p.dt = 0.05;
  const loco::LipBoundResult s = loco::maximalPush(p);
  ASSERT_EQ(s.status, loco::LipBoundStatus::kOptimal) << s.message;
  EXPECT_GE(s.force, kMass * kG * 0.171125 / kH * (1 - 1e-6));
  EXPECT_LT(s.force, kMass * kG * 0.215 / kH);
  expectSolutionConsistent(p, s);
}

TEST(LocomotionLipBound, BadProblemsAreRefusedWithOneLine) {
  loco::LipBoundProblem p = standing({sole(0, 0)}, 1.0);
  p.push_t1 = 0.5;
  loco::LipBoundProblem q = p;
  q.support[0].soles.clear();
  EXPECT_THROW(loco::maximalPush(q), std::invalid_argument);
  q = p;
  q.height = 0.0;
  EXPECT_THROW(loco::maximalPush(q), std::invalid_argument);
  q = p;
  q.direction.setZero();
  EXPECT_THROW(loco::maximalPush(q), std::invalid_argument);
  q = p;
  q.com0 = Eigen::Vector2d(0, 0.5);
  q.support[0].lateral_max = 0.1;
  EXPECT_EQ(loco::maximalPush(q).status, loco::LipBoundStatus::kInfeasible);
  // Neighbouring bands that do not overlap: infeasible, decided before GLPK sees the bounds.
  q = p;
  q.support[0].t1 = 0.5;
  q.support.push_back(q.support[0]);
  q.support[1].t0 = 0.5;
  q.support[1].t1 = 1.0;
  q.support[0].lateral_max = 0.1;
  q.support[1].lateral_min = 0.2;
  EXPECT_EQ(loco::maximalPush(q).status, loco::LipBoundStatus::kInfeasible);
  // A CoM far outside the sole, at rest: it cannot be caught.
  q = p;
  q.com0 = Eigen::Vector2d(1.0, 0.0);
  EXPECT_EQ(loco::maximalPush(q).status, loco::LipBoundStatus::kInfeasible);
}

namespace {

struct WalkBound {
  loco::LipBoundProblem problem;
  loco::LipBoundResult result;
};

// The default 5-step walk at a heading of 30 deg, pushed along `dir` (world).
WalkBound walkBound(loco::WalkingConfig cfg, const Eigen::Vector2d& dir, loco::PushKnowledge k) {
  const double yaw = M_PI / 6;
  const loco::WalkingInput first = loco::standingInput(Eigen::Vector3d(0.5, 0.5, 0.0097), yaw, cfg.width, cfg.com_height);
  const loco::WalkPreview pv = loco::previewWalk(cfg, kG, first, 1e-3, 8.0, 1.0);
  loco::WalkingBoundOptions o;
  o.mass = kMass;
  o.gravity = kG;
  for (auto& s : o.sole) {
    s.half_length = 0.135;
    s.half_width = 0.08;
    s.center = Eigen::Vector3d(0.0261, 0.0, -0.0097);
  }
  o.direction = Eigen::Rotation2Dd(yaw) * dir;  // dir is given in the walk's frame
  o.push_t0 = 6.5;
  o.push_t1 = 7.5;
  o.knowledge = k;
  WalkBound w;
  w.problem = loco::walkingBoundProblem(pv, cfg, o);
  w.result = loco::maximalPush(w.problem);
  return w;
}

}  // namespace

TEST(LocomotionLipBound, WalkingSupportFollowsThePlannedContacts) {
  const loco::WalkingConfig cfg;  // 6 swings L R L R L R from t_w = 2 s
  const WalkBound w = walkBound(cfg, Eigen::Vector2d(0, -1), loco::PushKnowledge::kFull);
  const auto& sup = w.problem.support;
  EXPECT_NEAR(w.problem.height, cfg.com_height + 0.0097, 1e-12);
  EXPECT_NEAR(sup.front().t0, 2.0, 1e-12);  // the walk start (before the window)
  // Transfer + lift-off are one double support; then the swings, 0.75 s each.
  ASSERT_EQ(sup.size(), 2u * 6u + 1u);
  for (std::size_t i = 0; i < sup.size(); ++i) {
    const bool swing = i % 2 == 1;
    ASSERT_EQ(sup[i].soles.size(), swing ? 1u : 2u) << i;
    if (swing) {
      const int k = static_cast<int>(i / 2);  // swing k: left for even k, so the right foot stands
      EXPECT_NEAR(sup[i].t0, 2.0 + 0.675 + 1.2 * k, 1.5e-3) << i;
      EXPECT_NEAR(sup[i].t1 - sup[i].t0, 0.75, 1.5e-3) << i;
      const loco::SoleRectangle& st = sup[i].soles[0];
      EXPECT_NEAR(st.centre.y(), k % 2 == 0 ? -0.135 : 0.135, 1e-5) << i;
      // The stance foot stands at x = d k, where the tracked swing reference put it at touchdown (1.4 um short).
      EXPECT_NEAR(st.centre.x(), 0.1 * k + 0.0261, 1e-5) << i;
      EXPECT_NEAR(st.yaw, 0.0, 1e-9);
    }
    // The band between the sole centres: the feet stay 0.27 m apart across the walk.
    EXPECT_NEAR(sup[i].lateral_min, -0.135, 1e-5) << i;
    EXPECT_NEAR(sup[i].lateral_max, 0.135, 1e-5) << i;
  }
  EXPECT_NEAR(w.problem.direction.x(), 0.0, 1e-12);
  EXPECT_NEAR(w.problem.direction.y(), -1.0, 1e-12);
}

TEST(LocomotionLipBound, WalkingBoundIsMaximalConsistentAndMirrorSymmetric) {
  loco::WalkingConfig cfg;
  const WalkBound causal = walkBound(cfg, Eigen::Vector2d(0, -1), loco::PushKnowledge::kCausal);
  const WalkBound full = walkBound(cfg, Eigen::Vector2d(0, -1), loco::PushKnowledge::kFull);
  ASSERT_EQ(causal.result.status, loco::LipBoundStatus::kOptimal) << causal.result.message;
  ASSERT_EQ(full.result.status, loco::LipBoundStatus::kOptimal) << full.result.message;
  EXPECT_GT(causal.result.force, 50.0);
  EXPECT_LE(causal.result.force, full.result.force * (1 + 1e-6));  // knowing more never hurts
  EXPECT_NEAR(causal.problem.support.front().t0, 6.5, 1e-12);
  expectSolutionConsistent(causal.problem, causal.result);
  expectSolutionConsistent(full.problem, full.result);
  const double F = causal.result.force;
  EXPECT_EQ(loco::pushFeasible(causal.problem, 1.001 * F).status, loco::LipBoundStatus::kInfeasible);
  EXPECT_EQ(loco::pushFeasible(causal.problem, 0.999 * F).status, loco::LipBoundStatus::kOptimal);
  // The mirrored walk (right foot first) pushed from the mirrored side: the same bound.
  cfg.first_side = loco::kRight;
  const WalkBound mirror = walkBound(cfg, Eigen::Vector2d(0, 1), loco::PushKnowledge::kCausal);
  ASSERT_EQ(mirror.result.status, loco::LipBoundStatus::kOptimal);
  EXPECT_NEAR(mirror.result.force, F, 1e-5 * F);
}
