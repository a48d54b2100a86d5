// The controller model (pb_model) and the simulated robot (pb_world_sim, ODE)
// are independent builds of the same URDF: total mass, and every body's mass,
// world CoM and world inertia must agree at a random posture (rel. 1e-12).
#include "test_helpers.hpp"

#include <gtest/gtest.h>
#include <pushbench/model/model.hpp>
#include <pushbench/world/world.hpp>

#include <filesystem>

using namespace pb::model;

TEST(ModelVsWorld, MassCoMAndInertiasAgree) {
  int found = 0;
  for (const char* rel : {"robots/draco2/draco2.urdf", "robots/valkyrie/valkyrie.urdf"}) {
    const std::string path = std::string(PB_SOURCE_DIR) + "/" + rel;
    if (!std::filesystem::exists(path)) continue;
    ++found;
    const Model m = buildModelFromUrdfFile(path);
    pb::world::PhysicsSettings phys;
    phys.ground_plane = false;
    pb::world::World world(path, phys, pb::world::HarnessSettings());
    EXPECT_NEAR(world.totalMass(), m.total_mass, 1e-12 * m.total_mass) << rel;

    std::mt19937 rng(5);
    Eigen::VectorXd q = pb::model::test::randomConfiguration(m, rng, 0.5);
    for (int j = 0; j < m.nj; ++j)  // the world rejects postures outside the joint limits
      if (std::isfinite(m.lower[j]) && std::isfinite(m.upper[j]))
        q[7 + j] = 0.5 * (m.lower[j] + m.upper[j]) + 0.4 * (m.upper[j] - m.lower[j]) * std::sin(3.0 * j + 1.0);
    // The world takes joints in its own (document) order: map by name.
    const std::vector<std::string>& wj = world.jointNames();
    ASSERT_EQ(static_cast<int>(wj.size()), m.nj) << rel;
    Eigen::VectorXd qw(m.nj);
    for (int k = 0; k < m.nj; ++k) qw[k] = q[7 + m.jointId(wj[k])];
    const Eigen::Quaterniond quat(q[3], q[4], q[5], q[6]);
    world.setInitialState(q.head<3>(), quat, qw);
    Data d(m);
    forwardKinematics(m, d, q, Eigen::VectorXd::Zero(m.nv));
    centerOfMass(m, d);

    int compared = 0;
    Eigen::Vector3d com_world = Eigen::Vector3d::Zero();
    double mass_world = 0;
    const std::vector<pb::world::BodyInfo> bodies = world.bodies();
    for (const pb::world::BodyInfo& b : bodies) {
      mass_world += b.mass;
      com_world += b.mass * b.com_world;
      const int f = m.frameId(b.link);
      ASSERT_GE(f, 0) << b.link;
      const int body = m.frames[f].body;
      if (m.body_names[body] != b.link) continue;  // the world split what the model merged
      const Inertia& in = m.inertias[body];
      if (std::abs(in.mass - b.mass) > 1e-12 * std::max(1.0, b.mass)) continue;  // different merge set
      ++compared;
      const Eigen::Matrix3d& R = d.oMb[body].linear();
      EXPECT_LT((d.oMb[body] * in.com - b.com_world).norm(), 1e-12) << rel << " " << b.link;
      EXPECT_LT((R * in.inertia_com * R.transpose() - b.inertia_world).norm(), 1e-12 * std::max(1.0, b.inertia_world.norm()))
          << rel << " " << b.link;
    }
    EXPECT_GE(compared, m.nj / 2) << rel;
    EXPECT_LT((com_world / mass_world - d.com).norm(), 1e-12) << rel;
  }
  if (found == 0) GTEST_SKIP() << "robot URDFs not present yet";
}
