// Valkyrie URDF against the documented figures (docs/robots.md, robot-facts ids in brackets).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "robot_cases.hpp"
#include "robot_checks.hpp"

#ifdef PUSHBENCH_HAVE_PB_MODEL
#include <pushbench/model/model.hpp>
#endif

namespace pb::test_robots {
namespace {

class Valkyrie : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { model_ = loadUrdf(sourcePath("robots/valkyrie/valkyrie.urdf")); }
  static void TearDownTestSuite() { model_.reset(); }
  static urdf::ModelInterfaceSharedPtr model_;
};
urdf::ModelInterfaceSharedPtr Valkyrie::model_;

constexpr double kSoleBelowCop = 0.088 - 0.0783;  // box bottom z = -0.056 - 0.032 in the foot frame

TEST_F(Valkyrie, LimitsAreThoseOfVPnC) {
  // [V-PnC] robot-facts B1: lower, upper, velocity, effort.
  struct Lim { const char* name; double lo, hi, vel, eff; };
  const Lim table[] = {
      {"leftHipYaw", -0.4141, 1.1, 5.89, 190},        {"rightHipYaw", -1.1, 0.4141, 5.89, 190},
      {"leftHipRoll", -0.467, 0.5515, 7, 350},        {"rightHipRoll", -0.5515, 0.467, 7, 350},
      {"leftHipPitch", -2.42, 1.619, 6.11, 350},      {"rightHipPitch", -2.42, 1.619, 6.11, 350},
      {"leftKneePitch", -0.083, 2.057, 6.11, 350},    {"rightKneePitch", -0.083, 2.057, 6.11, 350},
      {"leftAnklePitch", -0.8644, 0.875, 11, 205},    {"rightAnklePitch", -0.8644, 0.875, 11, 205},
      {"leftAnkleRoll", -0.349, 0.348, 11, 205},      {"rightAnkleRoll", -0.349, 0.348, 11, 205},
      {"torsoYaw", -1.329, 1.181, 5.89, 190},         {"torsoPitch", -0.13, 0.666, 9, 150},
      {"torsoRoll", -0.23, 0.255, 9, 150},            {"lowerNeckPitch", 0, 1.162, 5, 26},
      {"neckYaw", -1.04719755, 1.04719755, 5, 26},    {"upperNeckPitch", -0.872, 0, 5, 26},
      {"leftShoulderPitch", -2.85, 2.0, 5.89, 190},   {"rightShoulderPitch", -2.85, 2.0, 5.89, 190},
      {"leftShoulderRoll", -1.519, 1.266, 5.89, 190}, {"rightShoulderRoll", -1.266, 1.519, 5.89, 190},
      {"leftShoulderYaw", -3.1, 2.18, 11.5, 65},      {"rightShoulderYaw", -3.1, 2.18, 11.5, 65},
      {"leftElbowPitch", -2.174, 0.12, 11.5, 65},     {"rightElbowPitch", -0.12, 2.174, 11.5, 65},
      {"leftForearmYaw", -2.019, 3.14, 5, 26},        {"rightForearmYaw", -2.019, 3.14, 5, 26}};
  for (const auto& l : table) {
    SCOPED_TRACE(l.name);
    const auto j = model_->getJoint(l.name);
    ASSERT_TRUE(j && j->limits);
    EXPECT_DOUBLE_EQ(j->limits->lower, l.lo);
    EXPECT_DOUBLE_EQ(j->limits->upper, l.hi);
    EXPECT_DOUBLE_EQ(j->limits->velocity, l.vel);
    EXPECT_DOUBLE_EQ(j->limits->effort, l.eff);
  }
}

TEST_F(Valkyrie, WristsFingersAndLidarAreFixedAndMerged) {
  for (const char* s : {"left", "right"}) {
    const std::string side(s);
    for (const char* j : {"WristRoll", "WristPitch"}) EXPECT_EQ(model_->getJoint(side + j)->type, urdf::Joint::FIXED);
    EXPECT_DOUBLE_EQ(model_->getLink(side + "WristRollLink")->inertial->mass, 0.14);
    // palm 0.712 kg + fingers 0.178 kg [V-PnC B3]
    EXPECT_NEAR(model_->getLink(side + "Palm")->inertial->mass, 0.712 + 0.178, 1e-12);
    EXPECT_FALSE(model_->getLink(side + "IndexFingerPitch1Link"));
    EXPECT_FALSE(model_->getLink(side + "ThumbRollLink"));
    // COP frame: 0.1 kg fixed child of the foot at (0.0189, 0, -0.0783).
    const auto cop = model_->getLink(side + "COP_Frame");
    ASSERT_TRUE(cop && cop->inertial);
    EXPECT_DOUBLE_EQ(cop->inertial->mass, 0.1);
    EXPECT_EQ(cop->parent_joint->type, urdf::Joint::FIXED);
    EXPECT_EQ(cop->parent_joint->parent_link_name, side + "Foot");
    EXPECT_LT((toIsometry(cop->parent_joint->parent_to_joint_origin_transform).translation() -
               Eigen::Vector3d(0.0189, 0, -0.0783)).norm(), 1e-12);
  }
  EXPECT_FALSE(model_->getLink("hokuyo_link"));
  EXPECT_NEAR(model_->getLink("head")->inertial->mass, 1.4198 + 0.0577, 1e-12);
  EXPECT_FALSE(model_->getLink("head_imu_link")->inertial);  // 1e-5 kg marker dropped
}

TEST_F(Valkyrie, FeetAreTheVNasaSoleBoxes) {
  for (const char* s : {"leftFoot", "rightFoot"}) {
    SCOPED_TRACE(s);
    const auto foot = model_->getLink(s);
    ASSERT_EQ(foot->collision_array.size(), 1u);
    const auto& c = *foot->collision_array[0];
    ASSERT_EQ(c.geometry->type, urdf::Geometry::BOX);
    const auto& d = static_cast<const urdf::Box&>(*c.geometry).dim;
    EXPECT_DOUBLE_EQ(d.x, 0.27);
    EXPECT_DOUBLE_EQ(d.y, 0.16);
    EXPECT_DOUBLE_EQ(d.z, 0.064);
    EXPECT_LT((toIsometry(c.origin).translation() - Eigen::Vector3d(0.045, 0, -0.056)).norm(), 1e-12);
    EXPECT_TRUE(toIsometry(c.origin).linear().isIdentity(1e-12));
  }
}

// robot-facts B1/B6 derived these from the full V-PnC model (fingers articulated, lidar
// on its spindle): merging them must not move the CoM by more than a fraction of a mm.
TEST_F(Valkyrie, NominalPoseCom) {
  const Poses p = linkPoses(*model_, valkyrieNominal());
  const Eigen::Vector3d com = centerOfMass(*model_, p);
  const Eigen::Vector3d cop_l = p.at("leftCOP_Frame").translation();
  const Eigen::Vector3d cop_r = p.at("rightCOP_Frame").translation();
  // Feet flat: hip pitch + knee + ankle pitch = 0.
  EXPECT_TRUE(p.at("leftFoot").linear().isIdentity(1e-12));
  EXPECT_TRUE(p.at("rightFoot").linear().isIdentity(1e-12));
  EXPECT_NEAR(cop_l.z(), cop_r.z(), 1e-12);
  EXPECT_NEAR(-cop_l.z(), 1.0097, 2e-4);
  EXPECT_NEAR(com.x(), 0.0185, 1e-3);
  EXPECT_NEAR(com.y(), 0.0000, 1e-3);
  EXPECT_NEAR(com.z(), -0.0432, 1e-3);
  const double above_cop = com.z() - cop_l.z();
  EXPECT_NEAR(above_cop, 0.966, 0.02);   // the brief's requirement
  EXPECT_NEAR(above_cop, 0.9665, 1e-3);  // the documented value
  EXPECT_NEAR(above_cop + kSoleBelowCop, 0.976, 1e-3);
}

#ifdef PUSHBENCH_HAVE_PB_MODEL
// The same nominal-pose requirement through the project's model library.
TEST_F(Valkyrie, NominalPoseComWithPbModel) {
  namespace pm = pb::model;
  const pm::Model model = pm::buildModelFromUrdfFile(sourcePath("robots/valkyrie/valkyrie.urdf"));
  pm::Data data(model);
  Eigen::VectorXd q = model.neutral();
  for (const auto& [name, value] : valkyrieNominal()) q(7 + model.jointId(name)) = value;
  pm::forwardKinematics(model, data, q, Eigen::VectorXd::Zero(model.nv));
  pm::centerOfMass(model, data);
  const double cop_l = pm::framePlacement(model, data, model.frameId("leftCOP_Frame")).translation().z();
  const double cop_r = pm::framePlacement(model, data, model.frameId("rightCOP_Frame")).translation().z();
  EXPECT_NEAR(cop_l, cop_r, 1e-12);
  EXPECT_NEAR(data.com.z() - cop_l, 0.966, 0.02);
  EXPECT_NEAR(data.com.z() - cop_l, 0.9665, 1e-3);
}
#endif

TEST_F(Valkyrie, NominalPoseIsInsideTheLimits) {
  for (const auto& [name, value] : valkyrieNominal()) {
    const auto& lim = *model_->getJoint(name)->limits;
    EXPECT_GT(value, lim.lower + 0.05) << name;
    EXPECT_LT(value, lim.upper - 0.05) << name;
  }
}

TEST_F(Valkyrie, ZeroPoseCom) {
  const Poses p = linkPoses(*model_, {});
  const Eigen::Vector3d com = centerOfMass(*model_, p);
  const double cop_z = p.at("leftCOP_Frame").translation().z();
  EXPECT_NEAR(-cop_z, 1.1617, 2e-4);
  EXPECT_NEAR(com.z() - cop_z, 1.138, 1e-3);
  EXPECT_NEAR(-cop_z + kSoleBelowCop, 1.1714, 2e-4);  // pelvis above the sole [B1]
}

TEST_F(Valkyrie, OnlyTheFeetReachTheGroundAndNoShapesOverlap) {
  // Nominal pose with the soles on z = 0.
  const Poses at_origin = linkPoses(*model_, valkyrieNominal());
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation().z() = -(at_origin.at("leftCOP_Frame").translation().z() - kSoleBelowCop);
  EXPECT_NEAR(base.translation().z(), 1.0194, 2e-4);  // [B6] box sole 1.0194 below the pelvis
  const auto shapes = collisionShapes(*model_, linkPoses(*model_, valkyrieNominal(), base));
  ASSERT_EQ(shapes.size(), 15u);  // pelvis, torso, head, 2 x (thigh, shank, foot, upper arm, forearm, palm)
  for (const auto& s : shapes) {
    if (s.link == "leftFoot" || s.link == "rightFoot") {
      EXPECT_NEAR(lowestZ(s), 0.0, 1e-9) << s.link;
    } else {
      EXPECT_GE(lowestZ(s), 0.02) << s.link;
    }
  }
  for (std::size_t i = 0; i < shapes.size(); ++i)
    for (std::size_t j = i + 1; j < shapes.size(); ++j)
      EXPECT_FALSE(overlap(shapes[i], shapes[j])) << shapes[i].link << " / " << shapes[j].link;
}

}  // namespace
}  // namespace pb::test_robots
