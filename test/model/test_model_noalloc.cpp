// No heap allocation in any algorithm after Data construction: a counting
// global operator new, and counting malloc-family functions (Eigen allocates
// its dynamic matrices with malloc, not operator new), wrap every allocation
// of this test binary (glibc: the executable's definitions interpose).
#include "random_urdf.hpp"

#include <gtest/gtest.h>
#include <pushbench/model/model.hpp>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <new>

namespace {
std::atomic<long> g_allocs{0};
}

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t n) {
  ++g_allocs;
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t s) {
  ++g_allocs;
  return __libc_calloc(n, s);
}
void* realloc(void* p, std::size_t n) {
  ++g_allocs;
  return __libc_realloc(p, n);
}
void* aligned_alloc(std::size_t a, std::size_t n) {
  ++g_allocs;
  return __libc_memalign(a, n);
}
int posix_memalign(void** out, std::size_t a, std::size_t n) {
  ++g_allocs;
  *out = __libc_memalign(a, n);
  return *out ? 0 : 12;  // ENOMEM
}
void free(void* p) { __libc_free(p); }
}

void* operator new(std::size_t n) {
  ++g_allocs;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, std::align_val_t al) {
  ++g_allocs;
  const std::size_t a = static_cast<std::size_t>(al);
  if (void* p = std::aligned_alloc(a, (n + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t al) { return operator new(n, al); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

using namespace pb::model;

static void checkNoAlloc(const Model& m) {
  Data d(m);
  Eigen::VectorXd q = m.neutral(), v = Eigen::VectorXd::Constant(m.nv, 0.3), a = Eigen::VectorXd::Constant(m.nv, -0.2);
  q.segment<4>(3) = Eigen::Vector4d(0.8, 0.2, -0.4, 0.1).normalized();
  Eigen::VectorXd q2 = q, dv(m.nv);
  Matrix6Xd J(6, m.nv);
  Matrix3Xd Jp(3, m.nv);
  const long before = g_allocs.load();
  for (int rep = 0; rep < 3; ++rep) {
    q[7 % m.nq] += 0.01;  // new state each time: no cached shortcut
    forwardKinematics(m, d, q, v);
    crba(m, d, q);
    nonLinearEffects(m, d, q, v);
    computeGravity(m, d, q);
    rnea(m, d, q, v, a);
    for (int f = 0; f < static_cast<int>(m.frames.size()); ++f) {
      frameJacobian(m, d, f, J);
      volatile double x = frameJdotV(m, d, f)[0] + framePlacement(m, d, f).translation()[0];
      (void)x;
    }
    pointJacobian(m, d, m.nj, Eigen::Vector3d(0.1, 0.2, 0.3), Jp);
    volatile double y = pointJdotV(m, d, m.nj, Eigen::Vector3d(0.1, 0.2, 0.3))[0];
    (void)y;
    centerOfMass(m, d);
    centroidalMomentum(m, d);
    centroidalMomentumDerivativeWrtQ(m, d, q, v);
    q2[0] += 0.5;
    centroidalMomentumDerivativeWrtQ(m, d, q2, v);  // stale-state path recomputes
    computeGravity(m, d, q);                        // poses-only path
    crba(m, d, q2);
    integrateInPlace(m, q2, v, 1e-3);
    differenceInPlace(m, q, q2, dv);
  }
  EXPECT_EQ(g_allocs.load() - before, 0);
}

TEST(ModelNoAlloc, AlgorithmsDoNotAllocate) {
  checkNoAlloc(buildModelFromUrdfString(pb::model::test::randomTreeUrdf(41, {14, 0.3, false}), "random41"));
  const std::string valk = std::string(PUSHBENCH_SOURCE_DIR) + "/robots/valkyrie/valkyrie.urdf";
  if (std::filesystem::exists(valk)) checkNoAlloc(buildModelFromUrdfFile(valk));
}

TEST(ModelNoAlloc, CounterSeesNewAndEigen) {
  long before = g_allocs.load();
  int* p = new int(3);
  delete p;
  EXPECT_GE(g_allocs.load() - before, 1);
  before = g_allocs.load();
  Eigen::VectorXd x = Eigen::VectorXd::Random(100);  // Eigen: malloc
  EXPECT_GE(g_allocs.load() - before, 1);
  EXPECT_GT(x.size(), 0);
}
