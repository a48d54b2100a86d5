// No heap allocation inside Wblc::step() after construction: a counting global
// operator new in this test binary.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "draco_fixture.hpp"

namespace {
std::atomic<long> g_allocs{0};
std::atomic<bool> g_counting{false};
}  // namespace

void* operator new(std::size_t n) {
  if (g_counting.load()) g_allocs.fetch_add(1);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, std::align_val_t a) {
  if (g_counting.load()) g_allocs.fetch_add(1);
  const std::size_t al = static_cast<std::size_t>(a);
  if (void* p = std::aligned_alloc(al, (n + al - 1) / al * al)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }

TEST(WblcAlloc, StepDoesNotAllocate) {
  for (const char* solver : {"goldfarb_idnani"}) {  // (SLSQP is a reference backend, not for the loop)
    std::string cfg = draco_test::readFile(draco_test::configPath());
    auto w = pb::wblc::makeWblc(cfg, draco_test::configPath(), draco_test::readFile(draco_test::urdfPath()),
                                draco_test::urdfPath(), Eigen::Vector3d(0, 0, -9.81), 1e-3);
    pb::wblc::RobotInput in = draco_test::standInput(*w);
    w->reset(in);
    Eigen::VectorXd tau(w->model().nj);
    w->step(in, tau.data());  // warm-up
    g_allocs = 0;
    g_counting = true;
    for (int k = 0; k < 50; ++k) {
      in.time = 0.5 + 0.1 * k;  // ramp, move and hold phases
      in.v[8] = 0.01 * k;
      w->step(in, tau.data());
    }
    g_counting = false;
    EXPECT_EQ(g_allocs.load(), 0) << solver;
    EXPECT_TRUE(tau.allFinite());
  }
}

TEST(WblcAlloc, ValkyrieSurfaceContactsStepDoesNotAllocate) {
  const std::string up = std::string(PB_SOURCE_DIR) + "/robots/valkyrie/valkyrie.urdf";
  const std::string cp = std::string(PB_SOURCE_DIR) + "/robots/valkyrie/wblc.yaml";
  auto w = pb::wblc::makeWblc(draco_test::readFile(cp), cp, draco_test::readFile(up), up, Eigen::Vector3d(0, 0, -9.81), 1e-3);
  pb::wblc::RobotInput in = w->makeInput();
  const auto& m = w->model();
  for (const char* side : {"left", "right"}) {
    in.q[7 + m.jointId(std::string(side) + "HipPitch")] = -0.6;
    in.q[7 + m.jointId(std::string(side) + "KneePitch")] = 1.2;
    in.q[7 + m.jointId(std::string(side) + "AnklePitch")] = -0.6;
  }
  in.q[2] = 1.01;
  w->reset(in);
  Eigen::VectorXd tau(m.nj);
  w->step(in, tau.data());
  g_allocs = 0;
  g_counting = true;
  for (int k = 0; k < 30; ++k) {
    in.time = 0.1 * k;
    in.v[10] = 0.01 * k;
    w->step(in, tau.data());
  }
  g_counting = false;
  EXPECT_EQ(g_allocs.load(), 0);
  EXPECT_TRUE(tau.allFinite());
}
