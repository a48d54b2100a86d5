// The step path does not allocate: counts operator new and malloc (ODE allocates
// with malloc) while a contact-rich world steps with torques, a harness and wrenches.
#include <malloc.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "world_test_util.hpp"

extern "C" void* __libc_malloc(size_t);

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_news{0}, g_mallocs{0};
}  // namespace

void* operator new(size_t n) {
  if (g_counting) ++g_news;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, size_t) noexcept { std::free(p); }

extern "C" void* malloc(size_t n) {
  if (g_counting) ++g_mallocs;
  return __libc_malloc(n);
}

using namespace pbtest;

TEST(WorldNoAlloc, StepAndReadStateDoNotAllocate) {
  std::string legs;
  for (const char* s : {"l", "r"}) {
    const std::string n = s, y = n == "l" ? "0.1" : "-0.1";
    legs += "<link name=\"" + n + "Leg\">" + inertial("1", "0 0 -0.2") +
            "<collision><origin xyz=\"0 0 -0.4\"/><geometry><box size=\"0.1 0.05 0.02\"/></geometry></collision></link>"
            "<joint name=\"" + n + "Hip\" type=\"revolute\"><parent link=\"base\"/><child link=\"" + n + "Leg\"/>"
            "<origin xyz=\"0 " + y + " 0\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"50\" velocity=\"10\"/></joint>";
  }
  const std::string text =
      robot("<link name=\"base\">" + inertial("5") + "<collision><geometry><box size=\"0.2 0.3 0.1\"/></geometry></collision></link>" + legs);
  pb::world::PhysicsSettings p;
  p.substeps = 2;
  p.joint_damping = 0.1;
  pb::world::HarnessSettings hs;
  hs.enabled = true;
  hs.release_time = 0.05;
  pb::world::World w(writeUrdf("noalloc", text), p, hs);
  w.setInitialState(Eigen::Vector3d(0, 0, 0.43), Eigen::Quaterniond::Identity(), Eigen::Vector2d(0.1, -0.1));
  pb::world::RobotState s;
  const Eigen::VectorXd tau = Eigen::Vector2d(1.0, -1.0);
  const pb::world::ExternalWrench push{"lLeg", Eigen::Vector3d(0, 0, -0.2), Eigen::Vector3d(5, 0, 0), Eigen::Vector3d::Zero()};
  for (int i = 0; i < 100; ++i) {  // warm up: ODE sizes its step arena and contact pools
    w.setJointTorques(tau);
    w.addExternalWrench(push);
    w.step();
    w.readState(s);
  }
  g_news = 0;
  g_mallocs = 0;
  g_counting = true;
  for (int i = 0; i < 300; ++i) {
    w.setJointTorques(tau);
    w.addExternalWrench(push);
    w.step();
    w.readState(s);
  }
  g_counting = false;
  EXPECT_FALSE(w.linksTouchingGround().empty());  // contacts were exercised
  EXPECT_EQ(g_news.load(), 0);
  EXPECT_EQ(g_mallocs.load(), 0);
}
