// solve() must not allocate once the solver is sized. Counts every global
// operator new and, since Eigen allocates with std::malloc, every
// malloc/calloc/realloc of the process (glibc: forwarded to __libc_*).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "pushbench/qp/goldfarb_idnani.hpp"
#include "random_qp.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* malloc(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, size);
}
}

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = __libc_malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace pb::qp {
namespace {

TEST(QpAllocation, CounterSeesEigenAndNew) {
  // The counter itself must work, or the test below proves nothing.
  const long before = g_allocations.load();
  Eigen::VectorXd v(100);
  v.setZero();
  void* raw = ::operator new(16);  // an explicit call: not elidable
  ::operator delete(raw);
  EXPECT_GE(g_allocations.load() - before, 2);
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
    const long before = g_allocations.load();
    const Status s = gi.solve(p, r);
    const long count = g_allocations.load() - before;
    EXPECT_EQ(count, 0) << "status " << toString(s);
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
