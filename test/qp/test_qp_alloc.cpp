// solve() must not allocate once the solver is sized: every malloc-family
// call of the process is counted (test/common/alloc_counter.hpp; Eigen
// allocates with malloc, operator new goes through malloc too).
#include <alloc_counter.hpp>
#include <gtest/gtest.h>

#include <new>

#include "pushbench/qp/goldfarb_idnani.hpp"
#include "random_qp.hpp"

namespace pb::qp {
namespace {

TEST(QpAllocation, CounterSeesEigenAndNew) {
  PBTEST_SKIP_UNLESS_ALLOCATIONS_COUNTED();
  // The counter itself must work, or the test below proves nothing.
  pbtest::startCountingAllocations();
  Eigen::VectorXd v(100);
  v.setZero();
  void* raw = ::operator new(16);  // an explicit call: not elidable
  ::operator delete(raw);
  EXPECT_GE(pbtest::stopCountingAllocations(), 2u);
}

TEST(QpAllocation, GoldfarbIdnaniSolveDoesNotAllocate) {
  // Dense and diagonal H, equality phase, adds and drops (the random problems
  // drop constraints on the way), infeasible and not-convex exits.
  std::vector<Problem> problems;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    problems.push_back(testing::draco2Like(seed));
    problems.push_back(testing::randomFeasible(40, 18, 44, seed, false));
  }
  Problem bad = testing::randomFeasible(40, 18, 44, 9, false);
  bad.H(3, 3) = -1.0;
  problems.push_back(bad);
  Problem infeasible = testing::randomFeasible(40, 18, 44, 10, false);
  infeasible.A_in.row(1) = -infeasible.A_in.row(0);
  infeasible.b_in[1] = -infeasible.b_in[0] + 1.0;
  problems.push_back(infeasible);

  GoldfarbIdnaniSolver gi(40, 18, 44);
  Result r;
  r.resize(40, 18, 44);
  int optimal = 0, drops = 0;
  for (const Problem& p : problems) {
    pbtest::startCountingAllocations();
    const Status s = gi.solve(p, r);
    EXPECT_EQ(pbtest::stopCountingAllocations(), 0u) << "status " << toString(s);
    optimal += s == Status::Optimal;
    drops += gi.dropped();
  }
  EXPECT_EQ(optimal, 10);
  EXPECT_GT(drops, 0);  // the drop path was exercised
  EXPECT_EQ(gi.solve(bad, r), Status::NotConvex);
  EXPECT_EQ(gi.solve(infeasible, r), Status::Infeasible);
}

}  // namespace
}  // namespace pb::qp
