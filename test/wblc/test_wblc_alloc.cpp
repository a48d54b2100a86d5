// No heap allocation inside Wblc::step() after construction: every
// malloc-family call of the process is counted (test/common/alloc_counter.hpp;
// Eigen allocates with malloc, operator new goes through malloc too).
#include <alloc_counter.hpp>
#include <gtest/gtest.h>

#include <adaptive_controller.hpp>

#include "draco_fixture.hpp"
#include "sim_driver.hpp"  // bench/wblc: a scenario's ODE world driven by a controller class

TEST(WblcAlloc, StepDoesNotAllocate) {
  for (const char* solver : {"goldfarb_idnani"}) {  // (SLSQP is a reference backend, not for the loop)
    std::string cfg = draco_test::readFile(draco_test::configPath());
    auto w = pb::wblc::makeWblc(cfg, draco_test::configPath(), draco_test::readFile(draco_test::urdfPath()),
                                draco_test::urdfPath(), Eigen::Vector3d(0, 0, -9.81), 1e-3);
    pb::wblc::RobotInput in = draco_test::standInput(*w);
    w->reset(in);
    Eigen::VectorXd tau(w->model().nj);
    w->step(in, tau.data());  // warm-up
    pbtest::startCountingAllocations();
    for (int k = 0; k < 50; ++k) {
      in.time = 0.5 + 0.1 * k;  // ramp, move and hold phases
      in.v[8] = 0.01 * k;
      w->step(in, tau.data());
    }
    EXPECT_EQ(pbtest::stopCountingAllocations(), 0u) << solver;
    EXPECT_TRUE(tau.allFinite());
  }
}

TEST(WblcAlloc, ValkyrieSurfaceContactsStepDoesNotAllocate) {
  const std::string up = std::string(PB_SOURCE_DIR) + "/robots/valkyrie/valkyrie.urdf";
  const std::string cp = std::string(PB_SOURCE_DIR) + "/robots/valkyrie/wblc.yaml";
  auto w = pb::wblc::makeWblc(draco_test::readFile(cp), cp, draco_test::readFile(up), up, Eigen::Vector3d(0, 0, -9.81), 1e-3);
  pb::wblc::RobotInput in = draco_test::valkyrieStandInput(*w, 1.01);
  const auto& m = w->model();
  w->reset(in);
  Eigen::VectorXd tau(m.nj);
  w->step(in, tau.data());
  pbtest::startCountingAllocations();
  for (int k = 0; k < 30; ++k) {
    in.time = 0.1 * k;
    in.v[10] = 0.01 * k;
    w->step(in, tau.data());
  }
  EXPECT_EQ(pbtest::stopCountingAllocations(), 0u);
  EXPECT_TRUE(tau.allFinite());
}

TEST(WblcAlloc, MovingReferencesAndContactSettersDoNotAllocate) {
  // What a walking layer does every tick: set trajectory references, caps and
  // contact-acceleration weights, then step; with 6-D foot and momentum tasks.
  const std::string cfg = R"(
ik: {task_feedback: true}
tasks:
  - {name: com, type: com, kp: 100, kd: 20}
  - {name: am, type: angular_momentum, kd: 1}
  - {name: lfoot, type: frame_pose, frame: lFootCenter, kp: 100, kd: 20}
  - {name: torso, type: base_orientation, kp: 100, kd: 20}
contacts:
  list: [{frame: lFootFront}, {frame: lFootBack}, {frame: rFootFront}, {frame: rFootBack}]
)";
  auto w = pb::wblc::makeWblc(cfg, "walk.yaml", draco_test::readFile(draco_test::urdfPath()), draco_test::urdfPath(),
                              Eigen::Vector3d(0, 0, -9.81), 1e-3);
  pb::wblc::RobotInput in = draco_test::standInput(*w);
  w->reset(in);
  pb::wblc::TrajectoryPointReference com;
  pb::wblc::TrajectoryPoseReference foot, torso;
  static_cast<pb::wblc::PointTask&>(w->task(0)).setSource(&com);
  static_cast<pb::wblc::PoseTask&>(w->task(2)).setSource(&foot);
  static_cast<pb::wblc::PoseTask&>(w->task(3)).setSource(&torso);
  Eigen::VectorXd tau(w->model().nj);
  const Eigen::Vector3d c0 = w->last().com;
  w->step(in, tau.data());
  pbtest::startCountingAllocations();
  for (int k = 0; k < 50; ++k) {
    const double s = 0.01 * k;
    in.time = 1.0 + 1e-3 * k;
    com.set(c0 + Eigen::Vector3d(0, s, 0), Eigen::Vector3d(0, 0.1, 0), Eigen::Vector3d::Zero());
    foot.set(Eigen::Vector3d(0, 0.1, s), Eigen::Vector4d(1, 0, 0, 0), Eigen::Vector3d(0, 0, 0.2), Eigen::Vector3d::Zero(),
             Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    torso.set(Eigen::Vector3d::Zero(), Eigen::Vector4d(1, 0, 0, 0), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
              Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    w->setContactCap(0, 1000.0 * (1.0 - s));
    w->setContactCap(1, 1000.0 * (1.0 - s));
    w->setContactAccelerationWeight(0, 1000.0 - 10.0 * k);
    w->setContactInKinematics(0, k % 2 == 0);
    w->setContactInKinematics(1, k % 2 == 0);
    in.v[8] = 0.01 * k;
    w->step(in, tau.data());
  }
  EXPECT_EQ(pbtest::stopCountingAllocations(), 0u);
  EXPECT_TRUE(tau.allFinite());
}

TEST(WblcAlloc, WalkingTicksDoNotAllocate) {
  // Valkyrie with the walking generator, through the walk start (a replan), the
  // lift-off ramp and into the first swing.
  const std::string up = draco_test::valkyrieUrdfPath();
  auto w = pb::wblc::makeWblc(draco_test::valkyrieWalkConfig(0.2, 0.1), "walk.yaml", draco_test::readFile(up), up,
                              Eigen::Vector3d(0, 0, -9.81), 1e-3);
  pb::wblc::RobotInput in = draco_test::valkyrieStandInput(*w, 1.0194);
  const auto& m = w->model();
  w->reset(in);
  Eigen::VectorXd tau(m.nj);
  w->step(in, tau.data());
  pbtest::startCountingAllocations();
  for (int k = 1; k <= 1000; ++k) {
    in.time = 1e-3 * k;
    w->step(in, tau.data());
  }
  EXPECT_EQ(pbtest::stopCountingAllocations(), 0u);
  EXPECT_EQ(static_cast<int>(w->walking()->reference().phase), static_cast<int>(pb::locomotion::Phase::kSwing));
  EXPECT_TRUE(tau.allFinite());
}

// Valkyrie walking in closed loop (scenarios/valkyrie_walk.yaml in the ODE world, both
// controller classes): no allocation in any controller tick from the start to just
// after the second touchdown, i.e. through the stand, the walk start (replan), a
// lift-off ramp, a swing and a touchdown replan of each foot. Only the controller's
// step is counted; the world's stepping is outside the counted spans.
template <class Controller>
void walkWithoutAllocating() {
  wblc_bench::BasicSimDriver<Controller> sim(std::string(PB_SOURCE_DIR) + "/scenarios/valkyrie_walk.yaml");
  const int n = static_cast<int>(5.3 / sim.sc.physics.control_period);
  std::size_t allocations = 0;
  for (int k = 0; k < n; ++k) {
    sim.observe();
    pbtest::startCountingAllocations();
    sim.control();
    allocations += pbtest::stopCountingAllocations();
    sim.actuate();
  }
  EXPECT_EQ(allocations, 0u);
  const pb::locomotion::WalkingReference& r = sim.ctrl.wblc().walking()->reference();
  EXPECT_EQ(r.step, 2);  // two swings landed: the third is next
  EXPECT_GT(sim.world.state().base_position.z(), 0.9);  // still walking upright
}

TEST(WblcAlloc, ValkyrieWalkingFixedDoesNotAllocate) { walkWithoutAllocating<pb::wblc::WblcController>(); }
TEST(WblcAlloc, ValkyrieWalkingAdaptiveDoesNotAllocate) {
  walkWithoutAllocating<pb::wblc_adaptive::AdaptiveController>();
}
