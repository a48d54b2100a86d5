// pb_qp: Goldfarb-Idnani against known solutions, against NLopt SLSQP, and
// against the KKT conditions; statuses on bad, infeasible and degenerate input.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "kkt.hpp"
#include "pushbench/qp/goldfarb_idnani.hpp"
#include "pushbench/qp/nlopt_slsqp.hpp"
#include "random_qp.hpp"

namespace pb::qp {
namespace {

using testing::activeBySlack;
using testing::kkt;

// Tolerances (docs/qp.md, "Tests").
constexpr double kKktTol = 1e-8;       // every relative KKT residual, GI
constexpr double kAgreeTol = 1e-6;     // |x_GI - x_SLSQP|inf / (1 + |x|inf)
constexpr double kKnownTol = 1e-9;     // |x_GI - x*|inf / (1 + |x*|inf)
constexpr double kActiveSlack = 1e-7;  // active <=> slack <= 1e-7 (1 + |b_i|)

double relErr(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).lpNorm<Eigen::Infinity>() / (1.0 + b.lpNorm<Eigen::Infinity>());
}

Problem boxProblem2d() {
  // Nocedal & Wright, Numerical Optimization (2006), Example 16.4:
  // min (x1-1)^2 + (x2-2.5)^2, five inequalities; solution (1.4, 1.7), only the
  // first constraint active with multiplier 0.8.
  Problem p;
  p.resize(2, 0, 5);
  p.H << 2, 0, 0, 2;
  p.c << -2, -5;
  p.A_in << 1, -2, -1, -2, -1, 2, 1, 0, 0, 1;
  p.b_in << -2, -6, -2, 0, 0;
  return p;
}

TEST(QpHandMade, Unconstrained) {
  Problem p;
  p.resize(2, 0, 0);
  p.H << 2, 0, 0, 4;
  p.c << -2, -4;
  GoldfarbIdnaniSolver gi;
  Result r;
  ASSERT_EQ(gi.solve(p, r), Status::Optimal);
  EXPECT_NEAR(r.x[0], 1.0, 1e-15);
  EXPECT_NEAR(r.x[1], 1.0, 1e-15);
  EXPECT_NEAR(r.objective, -3.0, 1e-14);
}

TEST(QpHandMade, DenseUnconstrainedSolvesLinearSystem) {
  Problem p;
  p.resize(3, 0, 0);
  p.H << 4, 1, 0.5, 1, 3, 0.2, 0.5, 0.2, 2;
  p.c << 1, -2, 3;
  GoldfarbIdnaniSolver gi;
  Result r;
  ASSERT_EQ(gi.solve(p, r), Status::Optimal);
  const Eigen::Vector3d expected = p.H.ldlt().solve(-p.c);
  EXPECT_LT(relErr(r.x, expected), 1e-14);
}

TEST(QpHandMade, BoundIn1d) {
  // min (x-3)^2 s.t. x <= 1  ->  x = 1, 2x - 6 = l * (-1)  ->  l = 4.
  Problem p;
  p.resize(1, 0, 1);
  p.H(0, 0) = 2;
  p.c[0] = -6;
  p.A_in(0, 0) = -1;
  p.b_in[0] = -1;
  for (auto& s : {makeSolver("goldfarb_idnani"), makeSolver("nlopt_slsqp")}) {
    Result r;
    ASSERT_EQ(s->solve(p, r), Status::Optimal) << s->name();
    EXPECT_NEAR(r.x[0], 1.0, 1e-9) << s->name();
    EXPECT_EQ(r.active[0], 1) << s->name();
    EXPECT_NEAR(r.multipliers_in[0], 4.0, 1e-8) << s->name();
    EXPECT_NEAR(r.objective, 1.0 - 6.0, 1e-9) << s->name();
  }
}

TEST(QpHandMade, NocedalWrightExample16_4) {
  const Problem p = boxProblem2d();
  for (auto& s : {makeSolver("goldfarb_idnani"), makeSolver("nlopt_slsqp")}) {
    Result r;
    ASSERT_EQ(s->solve(p, r), Status::Optimal) << s->name();
    EXPECT_NEAR(r.x[0], 1.4, 1e-9) << s->name();
    EXPECT_NEAR(r.x[1], 1.7, 1e-9) << s->name();
    EXPECT_EQ(r.active, (Eigen::VectorXi(5) << 1, 0, 0, 0, 0).finished()) << s->name();
    EXPECT_NEAR(r.multipliers_in[0], 0.8, 1e-8) << s->name();
  }
}

TEST(QpHandMade, ProjectionOntoSimplex) {
  // Euclidean projection of y = (0.5, 0.8, -0.2) onto {x >= 0, sum x = 1}:
  // threshold 0.15 gives (0.35, 0.65, 0); 2(x - y) = l_eq 1 + l_in e3 gives
  // l_eq = -0.3, l_in3 = 0.7.
  Problem p;
  p.resize(3, 1, 3);
  p.H = 2.0 * Eigen::Matrix3d::Identity();
  p.c = -2.0 * Eigen::Vector3d(0.5, 0.8, -0.2);
  p.A_eq << 1, 1, 1;
  p.b_eq << 1;
  p.A_in = Eigen::Matrix3d::Identity();
  GoldfarbIdnaniSolver gi;
  Result r;
  ASSERT_EQ(gi.solve(p, r), Status::Optimal);
  EXPECT_LT(relErr(r.x, Eigen::Vector3d(0.35, 0.65, 0.0)), 1e-15);
  EXPECT_NEAR(r.multipliers_eq[0], -0.3, 1e-14);
  EXPECT_EQ(r.active, Eigen::Vector3i(0, 0, 1));
  EXPECT_NEAR(r.multipliers_in[2], 0.7, 1e-14);
}

TEST(QpHandMade, EqualityOnlyMinimumNorm) {
  // min 1/2 |x|^2 s.t. x1 + x2 + x3 = 3  ->  x = (1, 1, 1), l = 1.
  Problem p;
  p.resize(3, 1, 0);
  p.H.setIdentity();
  p.A_eq << 1, 1, 1;
  p.b_eq << 3;
  GoldfarbIdnaniSolver gi;
  Result r;
  ASSERT_EQ(gi.solve(p, r), Status::Optimal);
  EXPECT_LT(relErr(r.x, Eigen::Vector3d::Ones()), 1e-15);
  EXPECT_NEAR(r.multipliers_eq[0], 1.0, 1e-15);
}

TEST(QpHandMade, NonSymmetricHUsesSymmetricPart) {
  // x'Hx only sees (H + H')/2.
  Problem p = boxProblem2d();
  p.H << 2, 1, -1, 2;
  Result r;
  GoldfarbIdnaniSolver gi;
  ASSERT_EQ(gi.solve(p, r), Status::Optimal);
  EXPECT_NEAR(r.x[0], 1.4, 1e-12);
  EXPECT_NEAR(r.x[1], 1.7, 1e-12);
}

// --- known solutions by construction ----------------------------------------

struct Size {
  int n, m_eq, m_in, n_active;
};

class QpKnownSolution : public ::testing::TestWithParam<Size> {};

TEST_P(QpKnownSolution, GoldfarbIdnaniRecoversConstructedKktPoint) {
  const Size s = GetParam();
  GoldfarbIdnaniSolver gi(s.n, s.m_eq, s.m_in);
  Result r;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const auto k = testing::knownSolution(s.n, s.m_eq, s.m_in, s.n_active, seed);
    ASSERT_EQ(gi.solve(k.p, r), Status::Optimal) << "seed " << seed;
    EXPECT_LT(relErr(r.x, k.x), kKnownTol) << "seed " << seed;
    EXPECT_EQ(r.active, k.active) << "seed " << seed;
    EXPECT_LT(relErr(r.multipliers_in, k.l_in), 1e-7) << "seed " << seed;
    EXPECT_LT(relErr(r.multipliers_eq, k.l_eq), 1e-7) << "seed " << seed;
    EXPECT_LT(kkt(k.p, r).worst(), kKktTol) << "seed " << seed;
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, QpKnownSolution,
                         ::testing::Values(Size{5, 2, 8, 2}, Size{40, 18, 40, 12},
                                           Size{40, 0, 60, 30}, Size{100, 30, 150, 50}));

// --- Goldfarb-Idnani vs NLopt SLSQP on random feasible problems ---------------

void expectAgreement(const Problem& p, const std::string& what) {
  GoldfarbIdnaniSolver gi;
  NloptSlsqpSolver sq;
  Result a, b;
  ASSERT_EQ(gi.solve(p, a), Status::Optimal) << what;
  ASSERT_EQ(sq.solve(p, b), Status::Optimal) << what << " nlopt code " << sq.last_nlopt_code;
  const testing::Kkt k = kkt(p, a);
  EXPECT_LT(k.stationarity, kKktTol) << what;
  EXPECT_LT(k.primal_eq, kKktTol) << what;
  EXPECT_LT(k.primal_in, kKktTol) << what;
  EXPECT_LT(k.dual, kKktTol) << what;
  EXPECT_LT(k.complementarity, kKktTol) << what;
  EXPECT_LT(relErr(a.x, b.x), kAgreeTol) << what;
  EXPECT_NEAR(a.objective, b.objective, 1e-9 * (1.0 + std::abs(b.objective))) << what;
  // Same active set, by slack at each solver's own solution, and GI's
  // reported set is the slack set (no degenerate ties in these problems).
  const Eigen::VectorXi act_a = activeBySlack(p, a.x, kActiveSlack);
  EXPECT_EQ(act_a, activeBySlack(p, b.x, kActiveSlack)) << what;
  EXPECT_EQ(a.active, act_a) << what;
  EXPECT_LT(relErr(a.multipliers_in, b.multipliers_in), 1e-5) << what;
}

class QpRandom : public ::testing::TestWithParam<Size> {};

TEST_P(QpRandom, MatchesSlsqpAndKkt) {
  const Size s = GetParam();
  for (unsigned seed = 1; seed <= 6; ++seed) {
    expectAgreement(testing::randomFeasible(s.n, s.m_eq, s.m_in, seed, false),
                    "dense seed " + std::to_string(seed));
    expectAgreement(testing::randomFeasible(s.n, s.m_eq, s.m_in, 100 + seed, true),
                    "diagonal seed " + std::to_string(seed));
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, QpRandom,
                         ::testing::Values(Size{3, 1, 4, 0}, Size{10, 3, 15, 0},
                                           Size{40, 18, 40, 0}, Size{80, 20, 120, 0}));

TEST(QpWblcShaped, Draco2AndValkyrieMatchSlsqp) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    expectAgreement(testing::draco2Like(seed), "draco2 seed " + std::to_string(seed));
    expectAgreement(testing::valkyrieLike(seed), "valkyrie seed " + std::to_string(seed));
  }
}

TEST(QpWblcShaped, TorqueLimitsBind) {
  // The generator must produce problems where inequalities matter, or the
  // agreement test above would only check an equality-constrained solve.
  GoldfarbIdnaniSolver gi;
  Result r;
  int total_active = 0;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    ASSERT_EQ(gi.solve(testing::draco2Like(seed), r), Status::Optimal);
    total_active += r.active.sum();
  }
  EXPECT_GE(total_active, 6);
}

TEST(QpRobustness, IllConditionedHessian) {
  // cond(H) = 1e8: GI still meets the KKT tolerance and agrees with SLSQP.
  for (unsigned seed = 1; seed <= 8; ++seed) {
    Problem p = testing::randomFeasible(40, 18, 44, seed);
    testing::Rng rng(1000 + seed);
    p.H = testing::randomSpd(40, 1e-4, 1e4, rng);
    expectAgreement(p, "cond 1e8 seed " + std::to_string(seed));
  }
}

TEST(QpRobustness, ScalingCostOrConstraintsKeepsSolution) {
  const Problem base = testing::draco2Like(3);
  GoldfarbIdnaniSolver gi;
  Result r0, r;
  ASSERT_EQ(gi.solve(base, r0), Status::Optimal);
  for (double k : {1e-6, 1e6}) {
    Problem a = base;  // same minimizer, multipliers scale by k
    a.H *= k;
    a.c *= k;
    ASSERT_EQ(gi.solve(a, r), Status::Optimal) << k;
    EXPECT_LT(relErr(r.x, r0.x), 1e-10) << k;
    EXPECT_LT(relErr(r.multipliers_in / k, r0.multipliers_in), 1e-9) << k;
    Problem b = base;  // same feasible set, multipliers scale by 1/k
    b.A_eq *= k;
    b.b_eq *= k;
    b.A_in *= k;
    b.b_in *= k;
    ASSERT_EQ(gi.solve(b, r), Status::Optimal) << k;
    EXPECT_LT(relErr(r.x, r0.x), 1e-10) << k;
    EXPECT_EQ(r.active, r0.active) << k;
  }
}

// --- statuses -----------------------------------------------------------------

void expectStatus(const Problem& p, Status expected, const std::string& what) {
  for (auto& s : {makeSolver("goldfarb_idnani"), makeSolver("nlopt_slsqp")}) {
    Result r;
    EXPECT_EQ(s->solve(p, r), expected) << what << " / " << s->name() << ": got "
                                        << toString(r.status);
    EXPECT_EQ(r.status, expected) << what << " / " << s->name();
    EXPECT_TRUE(r.x.allFinite()) << what << " / " << s->name();
    EXPECT_TRUE(r.multipliers_in.allFinite() && r.multipliers_eq.allFinite())
        << what << " / " << s->name();
    EXPECT_TRUE(std::isfinite(r.objective)) << what << " / " << s->name();
  }
}

TEST(QpStatus, Infeasible) {
  Problem p;
  p.resize(2, 0, 2);  // x1 >= 1 and x1 <= 0
  p.H.setIdentity();
  p.A_in << 1, 0, -1, 0;
  p.b_in << 1, 0;
  expectStatus(p, Status::Infeasible, "contradictory inequalities");

  Problem e;
  e.resize(2, 1, 1);  // x1 + x2 = 1 and x1 + x2 >= 2
  e.H.setIdentity();
  e.A_eq << 1, 1;
  e.b_eq << 1;
  e.A_in << 1, 1;
  e.b_in << 2;
  expectStatus(e, Status::Infeasible, "equality vs inequality");

  Problem d;
  d.resize(2, 2, 0);  // x1 = 1 and x1 = 2
  d.H.setIdentity();
  d.A_eq << 1, 0, 1, 0;
  d.b_eq << 1, 2;
  expectStatus(d, Status::Infeasible, "inconsistent equalities");

  // A random WBLC-sized problem made infeasible by a slab of negative width.
  Problem w = testing::randomFeasible(40, 18, 40, 7);
  const Eigen::RowVectorXd a = w.A_in.row(3);
  w.A_in.conservativeResize(42, Eigen::NoChange);
  w.b_in.conservativeResize(42);
  w.A_in.row(40) = a;
  w.A_in.row(41) = -a;
  w.b_in[40] = 5.0;
  w.b_in[41] = -4.0;  // 5 <= a'x <= 4
  expectStatus(w, Status::Infeasible, "random + empty slab");
}

TEST(QpStatus, NotConvex) {
  Problem p = boxProblem2d();
  p.H << 1, 2, 2, 1;  // eigenvalues 3, -1
  expectStatus(p, Status::NotConvex, "indefinite");
  p.H << 1, 1, 1, 1;  // PSD, singular
  expectStatus(p, Status::NotConvex, "singular");
  p.H.setZero();
  expectStatus(p, Status::NotConvex, "zero");
  p.H << 2, 0, 0, -1;
  expectStatus(p, Status::NotConvex, "negative diagonal");
  Problem big = testing::randomFeasible(40, 18, 40, 3);
  big.H(5, 5) = -1.0;
  expectStatus(big, Status::NotConvex, "dense with one bad pivot");
}

TEST(QpStatus, InvalidInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const Problem base = testing::randomFeasible(10, 3, 15, 5);
  {
    Problem p = base;
    p.H(2, 3) = nan;
    expectStatus(p, Status::InvalidInput, "NaN in H");
  }
  {
    Problem p = base;
    p.c[0] = nan;
    expectStatus(p, Status::InvalidInput, "NaN in c");
  }
  {
    Problem p = base;
    p.A_eq(1, 1) = inf;
    expectStatus(p, Status::InvalidInput, "Inf in A_eq");
  }
  {
    Problem p = base;
    p.b_eq[2] = nan;
    expectStatus(p, Status::InvalidInput, "NaN in b_eq");
  }
  {
    Problem p = base;
    p.A_in(4, 9) = -inf;
    expectStatus(p, Status::InvalidInput, "-Inf in A_in");
  }
  {
    Problem p = base;
    p.b_in[14] = nan;
    expectStatus(p, Status::InvalidInput, "NaN in b_in");
  }
  {
    Problem p = base;
    p.c.resize(9);
    expectStatus(p, Status::InvalidInput, "c too short");
  }
  {
    Problem p = base;
    p.b_in.resize(14);
    expectStatus(p, Status::InvalidInput, "b_in too short");
  }
  {
    Problem p = base;
    p.A_eq.conservativeResize(Eigen::NoChange, 9);
    expectStatus(p, Status::InvalidInput, "A_eq too narrow");
  }
}

TEST(QpStatus, MaxIterations) {
  const Problem p = testing::randomFeasible(40, 18, 40, 11);
  GoldfarbIdnaniSolver gi;
  Result r;
  ASSERT_EQ(gi.solve(p, r), Status::Optimal);
  ASSERT_GT(r.iterations, 3);
  gi.max_iterations = 2;
  EXPECT_EQ(gi.solve(p, r), Status::MaxIterations);
  EXPECT_TRUE(r.x.allFinite());
}

TEST(QpStatus, Names) {
  EXPECT_STREQ(toString(Status::Optimal), "optimal");
  EXPECT_STREQ(toString(Status::Infeasible), "infeasible");
  EXPECT_STREQ(toString(Status::NotConvex), "not_convex");
  EXPECT_STREQ(toString(Status::MaxIterations), "max_iterations");
  EXPECT_STREQ(toString(Status::InvalidInput), "invalid_input");
  EXPECT_STREQ(toString(Status::NumericalError), "numerical_error");
  EXPECT_STREQ(makeSolver("goldfarb_idnani")->name(), "goldfarb_idnani");
  EXPECT_STREQ(makeSolver("nlopt_slsqp")->name(), "nlopt_slsqp");
  EXPECT_THROW(makeSolver("quadprog"), std::invalid_argument);
  try {
    makeSolver("quadprog");
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("quadprog"), std::string::npos);
  }
}

// --- degenerate input ---------------------------------------------------------

TEST(QpDegenerate, DuplicateActiveInequalities) {
  Problem p = boxProblem2d();
  p.A_in.conservativeResize(7, Eigen::NoChange);
  p.b_in.conservativeResize(7);
  p.A_in.row(5) = p.A_in.row(0);  // the active row, twice more
  p.A_in.row(6) = 2.0 * p.A_in.row(0);
  p.b_in[5] = p.b_in[0];
  p.b_in[6] = 2.0 * p.b_in[0];
  GoldfarbIdnaniSolver gi;
  Result r;
  ASSERT_EQ(gi.solve(p, r), Status::Optimal);
  EXPECT_NEAR(r.x[0], 1.4, 1e-12);
  EXPECT_NEAR(r.x[1], 1.7, 1e-12);
  EXPECT_LT(kkt(p, r).worst(), kKktTol);
  // The multiplier 0.8 of the row is shared among its copies.
  EXPECT_NEAR(r.multipliers_in[0] + r.multipliers_in[5] + 2.0 * r.multipliers_in[6], 0.8, 1e-12);
}

TEST(QpDegenerate, DuplicatesInRandomProblem) {
  Problem p = testing::randomFeasible(40, 18, 40, 21);
  GoldfarbIdnaniSolver gi;
  Result r0, r;
  ASSERT_EQ(gi.solve(p, r0), Status::Optimal);
  // Append a copy of every inequality (scaled by 3): same solution.
  Problem d = p;
  d.A_in.conservativeResize(80, Eigen::NoChange);
  d.b_in.conservativeResize(80);
  d.A_in.bottomRows(40) = 3.0 * p.A_in;
  d.b_in.tail(40) = 3.0 * p.b_in;
  ASSERT_EQ(gi.solve(d, r), Status::Optimal);
  EXPECT_LT(relErr(r.x, r0.x), 1e-10);
  EXPECT_LT(kkt(d, r).worst(), kKktTol);
}

TEST(QpDegenerate, ZeroRows) {
  Problem p = boxProblem2d();
  p.A_in.conservativeResize(7, Eigen::NoChange);
  p.b_in.conservativeResize(7);
  p.A_in.bottomRows(2).setZero();
  p.b_in[5] = 0.0;   // 0 >= 0: always true
  p.b_in[6] = -1.0;  // 0 >= -1: always true
  GoldfarbIdnaniSolver gi;
  Result r;
  ASSERT_EQ(gi.solve(p, r), Status::Optimal);
  EXPECT_NEAR(r.x[0], 1.4, 1e-12);
  EXPECT_NEAR(r.x[1], 1.7, 1e-12);
  p.b_in[6] = 1e-3;  // 0 >= 1e-3: never
  expectStatus(p, Status::Infeasible, "zero inequality row, positive bound");

  Problem e;
  e.resize(2, 1, 0);
  e.H.setIdentity();
  e.b_eq[0] = 1.0;  // 0 = 1
  expectStatus(e, Status::Infeasible, "zero equality row, nonzero rhs");
}

TEST(QpDegenerate, DependentEqualities) {
  // Consistent but dependent: x1 + x2 = 1 twice, and a zero row 0 = 0.
  Problem p;
  p.resize(2, 3, 0);
  p.H.setIdentity();
  p.A_eq << 1, 1, 2, 2, 0, 0;
  p.b_eq << 1, 2, 0;
  GoldfarbIdnaniSolver gi;
  Result r;
  EXPECT_EQ(gi.solve(p, r), Status::NumericalError);
  EXPECT_TRUE(r.x.allFinite());
  gi.skip_redundant_equalities = true;
  ASSERT_EQ(gi.solve(p, r), Status::Optimal);
  EXPECT_NEAR(r.x[0], 0.5, 1e-15);
  EXPECT_NEAR(r.x[1], 0.5, 1e-15);
  EXPECT_LT(kkt(p, r).worst(), kKktTol);
  p.b_eq[1] = 3.0;  // now inconsistent
  EXPECT_EQ(gi.solve(p, r), Status::Infeasible);
  EXPECT_TRUE(r.x.allFinite());
}

TEST(QpDegenerate, DegenerateVertex) {
  // Three constraints through the optimum (1, 1) in 2-D: x1 <= 1, x2 <= 1,
  // x1 + x2 <= 2; target (3, 3). Multipliers are not unique, x is.
  Problem p;
  p.resize(2, 0, 3);
  p.H.setIdentity();
  p.c << -3, -3;
  p.A_in << -1, 0, 0, -1, -1, -1;
  p.b_in << -1, -1, -2;
  GoldfarbIdnaniSolver gi;
  Result r;
  ASSERT_EQ(gi.solve(p, r), Status::Optimal);
  EXPECT_NEAR(r.x[0], 1.0, 1e-14);
  EXPECT_NEAR(r.x[1], 1.0, 1e-14);
  EXPECT_LT(kkt(p, r).worst(), kKktTol);
}

TEST(QpSizes, ResizesOnTheFlyAndHandlesEmpty) {
  GoldfarbIdnaniSolver gi(5, 1, 3);
  Result r;
  const Problem p = testing::randomFeasible(12, 4, 9, 2);
  ASSERT_EQ(gi.solve(p, r), Status::Optimal);
  EXPECT_EQ(r.x.size(), 12);
  EXPECT_LT(kkt(p, r).worst(), kKktTol);
  Problem empty;
  empty.resize(0, 0, 0);
  EXPECT_EQ(gi.solve(empty, r), Status::Optimal);
  EXPECT_THROW(gi.resize(-1, 0, 0), std::invalid_argument);
}

}  // namespace
}  // namespace pb::qp
