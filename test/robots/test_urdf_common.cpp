// Checks every pushbench robot URDF must pass: physical inertias, sane limits, the
// documented joint order, primitive collision shapes only, and (when pb_model is built)
// agreement between pb_model and the independent FK of robot_checks.cpp.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <functional>
#include <random>

#include "robot_cases.hpp"
#include "robot_checks.hpp"

#ifdef PUSHBENCH_HAVE_PB_MODEL
#include <pushbench/model/model.hpp>
#endif

namespace pb::test_robots {
namespace {

struct RobotCase {
  std::string name;
  std::string urdf;                  // relative to the source tree
  std::string root;
  double mass;                       // documented total [kg]
  std::vector<std::string> joints;   // documented actuated joints, document order
  std::vector<std::string> frames;   // frames pb_model must expose
};

void PrintTo(const RobotCase& c, std::ostream* os) { *os << c.name; }

class EveryRobot : public ::testing::TestWithParam<RobotCase> {
 protected:
  void SetUp() override {
    path_ = sourcePath(GetParam().urdf);
    model_ = loadUrdf(path_);
  }
  std::string path_;
  urdf::ModelInterfaceSharedPtr model_;
};

TEST_P(EveryRobot, RootAndTotalMass) {
  EXPECT_EQ(model_->getRoot()->name, GetParam().root);
  // Masses are copied figures: the sum must equal the documented total to rounding.
  EXPECT_NEAR(totalMass(*model_), GetParam().mass, 1e-6);
}

TEST_P(EveryRobot, InertiasArePhysical) {
  int checked = 0;
  for (const auto& [name, link] : model_->links_) {
    if (!link->inertial) continue;
    SCOPED_TRACE(name);
    EXPECT_GT(link->inertial->mass, 0.0);
    const Eigen::Matrix3d I = inertiaMatrix(*link->inertial);
    EXPECT_LT((I - I.transpose()).norm(), 1e-15);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(I);
    const Eigen::Vector3d p = es.eigenvalues();  // ascending
    EXPECT_GT(p(0), 0.0) << "not positive definite";
    // Triangle inequality of the principal moments (any real mass distribution obeys it).
    EXPECT_GE(p(0) + p(1), p(2)) << "principal moments " << p.transpose();
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

TEST_P(EveryRobot, RevoluteJointLimitsAreSane) {
  int revolute = 0;
  for (const auto& [name, joint] : model_->joints_) {
    if (joint->type != urdf::Joint::REVOLUTE) continue;
    SCOPED_TRACE(name);
    ASSERT_TRUE(joint->limits);
    EXPECT_LT(joint->limits->lower, joint->limits->upper);
    EXPECT_GT(joint->limits->effort, 0.0);
    EXPECT_GT(joint->limits->velocity, 0.0);
    const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
    EXPECT_NEAR(axis.norm(), 1.0, 1e-12);
    ++revolute;
  }
  EXPECT_EQ(revolute, static_cast<int>(GetParam().joints.size()));
}

TEST_P(EveryRobot, JointCountAndDocumentOrder) {
  EXPECT_EQ(jointNamesInDocumentOrder(path_, "revolute"), GetParam().joints);
  // Only revolute and fixed joints: the host actuates every non-fixed joint.
  for (const auto& t : jointTypesInFile(path_)) EXPECT_TRUE(t == "revolute" || t == "fixed") << t;
  // Depth-first from the root with each link's children in document order (the order
  // pb_model uses, model.hpp) must give the document order back. urdfdom's child lists are
  // sorted by name, so they are re-sorted by document position here.
  const auto all = jointNamesInDocumentOrder(path_, "");
  std::map<std::string, std::size_t> position;
  for (std::size_t i = 0; i < all.size(); ++i) position[all[i]] = i;
  std::vector<std::string> dfs;
  std::function<void(const urdf::Link&)> walk = [&](const urdf::Link& l) {
    auto children = l.child_joints;
    std::sort(children.begin(), children.end(),
              [&](const auto& a, const auto& b) { return position.at(a->name) < position.at(b->name); });
    for (const auto& j : children) {
      if (j->type == urdf::Joint::REVOLUTE) dfs.push_back(j->name);
      walk(*model_->getLink(j->child_link_name));
    }
  };
  walk(*model_->getRoot());
  EXPECT_EQ(dfs, GetParam().joints);
}

TEST_P(EveryRobot, ShapesArePrimitives) {
  int collisions = 0;
  for (const auto& [name, link] : model_->links_) {
    for (const auto& c : link->collision_array) {
      EXPECT_NE(c->geometry->type, urdf::Geometry::MESH) << name;
      ++collisions;
    }
    // The repository ships no meshes: a mesh visual would be a dangling file reference.
    for (const auto& v : link->visual_array) EXPECT_NE(v->geometry->type, urdf::Geometry::MESH) << name;
  }
  EXPECT_GT(collisions, 5);
}

#ifdef PUSHBENCH_HAVE_PB_MODEL
// pb_model must agree with the independent FK: same mass, joint order, CoM and frames, at
// a random configuration within the limits and a rotated, shifted base.
TEST_P(EveryRobot, PbModelAgreesWithIndependentFk) {
  namespace pm = pb::model;
  const pm::Model model = pm::buildModelFromUrdfFile(path_);
  pm::Data data(model);
  EXPECT_EQ(model.joint_names, GetParam().joints);
  EXPECT_NEAR(model.total_mass, GetParam().mass, 1e-6);

  std::mt19937 rng(7);
  Eigen::VectorXd q = model.neutral();
  std::map<std::string, double> qmap;
  for (int j = 0; j < model.nj; ++j) {
    std::uniform_real_distribution<double> u(model.lower(j), model.upper(j));
    q(7 + j) = u(rng);
    qmap[model.joint_names[j]] = q(7 + j);
  }
  const Eigen::Quaterniond quat = Eigen::Quaterniond(0.9, 0.1, -0.2, 0.3).normalized();
  q.head<3>() << 0.3, -0.2, 1.1;
  q.segment<4>(3) << quat.w(), quat.x(), quat.y(), quat.z();
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.linear() = quat.toRotationMatrix();
  base.translation() = q.head<3>();

  pm::forwardKinematics(model, data, q, Eigen::VectorXd::Zero(model.nv));
  pm::centerOfMass(model, data);
  const Poses poses = linkPoses(*model_, qmap, base);
  EXPECT_LT((data.com - centerOfMass(*model_, poses)).norm(), 1e-9);
  for (const auto& f : GetParam().frames) {
    SCOPED_TRACE(f);
    const int id = model.frameId(f);
    ASSERT_GE(id, 0);
    const Eigen::Isometry3d T = pm::framePlacement(model, data, id);
    EXPECT_LT((T.translation() - poses.at(f).translation()).norm(), 1e-9);
    EXPECT_LT((T.linear() - poses.at(f).linear()).norm(), 1e-9);
  }
}
#endif

INSTANTIATE_TEST_SUITE_P(
    Robots, EveryRobot,
    ::testing::Values(
        RobotCase{"Draco2", "robots/draco2/draco2.urdf", "Torso", kDracoMass, kDracoJoints,
                  {"Torso", "lFootFront", "lFootBack", "lFootCenter", "rFootFront", "rFootBack", "rFootCenter", "rKnee"}},
        RobotCase{"Valkyrie", "robots/valkyrie/valkyrie.urdf", "pelvis", kValkyrieMass, kValkyrieJoints,
                  {"pelvis", "torso", "leftCOP_Frame", "rightCOP_Frame", "leftFoot", "rightPalm", "head", "head_imu_link"}}),
    [](const ::testing::TestParamInfo<RobotCase>& info) { return info.param.name; });

}  // namespace
}  // namespace pb::test_robots
