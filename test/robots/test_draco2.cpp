// Draco2 URDF against the documented figures (docs/robots.md, robot-facts ids in brackets).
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

class Draco2 : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { model_ = loadUrdf(sourcePath("robots/draco2/draco2.urdf")); }
  static void TearDownTestSuite() { model_.reset(); }

  // Base placed upright with the lowest contact point on z = 0.
  struct Placed {
    Poses poses;
    Eigen::Vector3d com;
    double torso_height;
  };
  static Placed place(const DracoLeg& leg) {
    const auto q = dracoPose(leg);
    const Poses at_origin = linkPoses(*model_, q);
    double lowest = 0.0;
    for (const char* f : {"lFootFront", "lFootBack", "rFootFront", "rFootBack"})
      lowest = std::min(lowest, at_origin.at(f).translation().z());
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    base.translation().z() = -lowest;
    Placed p;
    p.poses = linkPoses(*model_, q, base);
    p.com = centerOfMass(*model_, p.poses);
    p.torso_height = -lowest;
    return p;
  }
  static Eigen::Vector3d at(const Placed& p, const std::string& frame) { return p.poses.at(frame).translation(); }

  static urdf::ModelInterfaceSharedPtr model_;
};
urdf::ModelInterfaceSharedPtr Draco2::model_;

TEST_F(Draco2, LimitsAreTheControllerLimitsInsideTheUrdfLimits) {
  struct Lim { double lo, hi; };
  // [D-FGA INTERFACE.yaml / LOW_LEVEL_CONFIG.yaml] and [D-19 URDF], per joint of the left leg.
  const Lim ctrl[5] = {{-0.6, 0.6}, {-0.4, 0.4}, {-1.15, 0.5}, {-0.2, 1.9}, {0.64, 2.33}};
  const Lim d19_left[5] = {{-1.04, 1.04}, {-0.52, 1.04}, {-1.04, 1.04}, {0.0, 2.13}, {0.901, 2.44}};
  const Lim d19_right[5] = {{-1.04, 1.04}, {-1.04, 0.52}, {-1.04, 1.04}, {0.0, 2.13}, {0.901, 2.44}};
  const double effort[5] = {200, 200, 200, 200, 100};
  for (int i = 0; i < 10; ++i) {
    const auto& name = kDracoJoints[i];
    SCOPED_TRACE(name);
    const auto joint = model_->getJoint(name);
    ASSERT_TRUE(joint && joint->limits);
    const Lim& c = ctrl[i % 5];
    const Lim& u = i < 5 ? d19_left[i] : d19_right[i - 5];
    EXPECT_DOUBLE_EQ(joint->limits->lower, std::max(c.lo, u.lo));
    EXPECT_DOUBLE_EQ(joint->limits->upper, std::min(c.hi, u.hi));
    EXPECT_DOUBLE_EQ(joint->limits->effort, effort[i % 5]);
    EXPECT_DOUBLE_EQ(joint->limits->velocity, 10.0);
  }
}

TEST_F(Draco2, ContactMarkersAreMasslessFramesOnTheAnkle) {
  for (const char* side : {"l", "r"}) {
    const std::string s(side);
    const std::pair<const char*, Eigen::Vector3d> markers[] = {
        {"FootFront", {0.08, 0, -0.044}}, {"FootBack", {-0.05, 0, -0.044}}, {"FootCenter", {0.015, 0, -0.044}}};
    for (const auto& [name, xyz] : markers) {
      SCOPED_TRACE(s + name);
      const auto link = model_->getLink(s + name);
      ASSERT_TRUE(link);
      EXPECT_FALSE(link->inertial);
      EXPECT_TRUE(link->collision_array.empty());
      const auto joint = link->parent_joint;
      ASSERT_TRUE(joint);
      EXPECT_EQ(joint->type, urdf::Joint::FIXED);
      EXPECT_EQ(joint->parent_link_name, s + "Ankle");
      const Eigen::Isometry3d T = toIsometry(joint->parent_to_joint_origin_transform);
      EXPECT_LT((T.translation() - xyz).norm(), 1e-12);
      EXPECT_TRUE(T.linear().isIdentity(1e-12));
    }
  }
}

TEST_F(Draco2, EachFootHasTwoSpheresWhoseBottomsAreTheContactPoints) {
  for (const char* side : {"l", "r"}) {
    const std::string s(side);
    const auto ankle = model_->getLink(s + "Ankle");
    ASSERT_EQ(ankle->collision_array.size(), 2u);
    std::vector<Eigen::Vector3d> bottoms;
    for (const auto& c : ankle->collision_array) {
      ASSERT_EQ(c->geometry->type, urdf::Geometry::SPHERE);
      const double r = static_cast<const urdf::Sphere&>(*c->geometry).radius;
      EXPECT_DOUBLE_EQ(r, 0.01);
      bottoms.push_back(toIsometry(c->origin).translation() - Eigen::Vector3d(0, 0, r));
    }
    std::sort(bottoms.begin(), bottoms.end(), [](auto& a, auto& b) { return a.x() > b.x(); });
    EXPECT_LT((bottoms[0] - Eigen::Vector3d(0.08, 0, -0.044)).norm(), 1e-12) << s;
    EXPECT_LT((bottoms[1] - Eigen::Vector3d(-0.05, 0, -0.044)).norm(), 1e-12) << s;
  }
}

TEST_F(Draco2, PlaceholderInertiasReplacedByMeshBoxes) {
  // Solid box of the link mass with the D-IJRR mesh AABB (robot-facts A7):
  // I = m/12 diag(b^2 + c^2, a^2 + c^2, a^2 + b^2).
  const std::pair<const char*, Eigen::Vector4d> boxes[] = {
      {"HipYaw", {2.962, 0.101, 0.204, 0.247}}, {"HipRoll", {0.408, 0.053, 0.108, 0.109}}, {"Ankle", {0.4, 0.185, 0.050, 0.103}}};
  for (const char* side : {"l", "r"}) {
    for (const auto& [name, mabc] : boxes) {
      SCOPED_TRACE(std::string(side) + name);
      const auto& in = *model_->getLink(std::string(side) + name)->inertial;
      const double m = mabc(0), a = mabc(1), b = mabc(2), c = mabc(3);
      EXPECT_DOUBLE_EQ(in.mass, m);
      EXPECT_NEAR(in.ixx, m / 12 * (b * b + c * c), 1e-8);
      EXPECT_NEAR(in.iyy, m / 12 * (a * a + c * c), 1e-8);
      EXPECT_NEAR(in.izz, m / 12 * (a * a + b * b), 1e-8);
      EXPECT_EQ(in.ixy, 0.0);
      EXPECT_EQ(in.ixz, 0.0);
      EXPECT_EQ(in.iyz, 0.0);
    }
  }
  // Measured tensors kept (D-19), except the knee izz raised 0.0016 -> 0.0017 because the
  // D-19 tensor breaks the triangle inequality (p0 + p1 - p2 = -1.3e-5 kg m^2).
  const auto& knee = *model_->getLink("lKnee")->inertial;
  EXPECT_DOUBLE_EQ(knee.izz, 0.0017);
  EXPECT_DOUBLE_EQ(knee.ixx, 0.0224);
  EXPECT_DOUBLE_EQ(knee.iyy, 0.024);
  const auto& thigh = *model_->getLink("rHipPitch")->inertial;
  EXPECT_DOUBLE_EQ(thigh.ixx, 0.0555);
  EXPECT_DOUBLE_EQ(thigh.ixz, 0.0039);
  EXPECT_DOUBLE_EQ(model_->getLink("Torso")->inertial->ixz, -0.006144);
}

// The FK figures of robot-facts A5/A6 were derived independently from the D-19 file; the
// masses and CoMs here are D-19's, so the CoM must reproduce them (to their 4 digits).
TEST_F(Draco2, ReproducesTheRobotFactsFk) {
  struct Ref {
    DracoLeg leg;
    double com_x, com_z;       // CoM relative to the Torso
    double front, back;        // depth of the FootFront / FootBack points below the Torso
    double com_above_points;   // above the lowest point
  };
  const Ref refs[] = {
      {kDracoStraight, -0.0193, -0.2581, 1.089, 1.089, 0.831},
      {kDracoTargetPos, 0.0754, -0.1942, 0.8730, 0.8728, 0.679},
      {kDracoHang, 0.0851, -0.1822, 0.840, 0.838, 0.658},
      // D-FGA Main.cpp "case 1": Torso at 0.8729 m puts the points on the ground (A5).
      {{0, 0, -M_PI / 4, M_PI / 5.5 + M_PI / 4, M_PI / 2 - M_PI / 5.5}, 0.0754, -0.1942, 0.8730, 0.8728, 0.679},
  };
  for (const auto& r : refs) {
    SCOPED_TRACE(r.leg[2]);
    const Poses p = linkPoses(*model_, dracoPose(r.leg));
    const Eigen::Vector3d com = centerOfMass(*model_, p);
    EXPECT_NEAR(com.x(), r.com_x, 6e-4);
    EXPECT_NEAR(com.z(), r.com_z, 6e-4);
    EXPECT_NEAR(com.y(), 0.0024, 1e-4);  // D-19 is not mirror-symmetric (docs/robots.md)
    EXPECT_NEAR(-p.at("lFootFront").translation().z(), r.front, 6e-4);
    EXPECT_NEAR(-p.at("rFootBack").translation().z(), r.back, 6e-4);
    const double lowest = std::min(p.at("lFootFront").translation().z(), p.at("lFootBack").translation().z());
    EXPECT_NEAR(com.z() - lowest, r.com_above_points, 1.5e-3);
  }
}

TEST_F(Draco2, StandPoseFootFlatCom070OverTheFootLine) {
  EXPECT_DOUBLE_EQ(kDracoStand[2] + kDracoStand[3] + kDracoStand[4], 1.57);
  const Placed p = place(kDracoStand);
  // Foot flat: both contact points of both feet on z = 0, ankle link upright.
  for (const char* f : {"lFootFront", "lFootBack", "rFootFront", "rFootBack"}) EXPECT_NEAR(at(p, f).z(), 0.0, 1e-9) << f;
  EXPECT_TRUE(p.poses.at("lAnkle").linear().isIdentity(1e-9));
  // The brief's requirement and the documented value.
  const double height = p.com.z();
  EXPECT_NEAR(height, 0.70, 0.01);
  EXPECT_NEAR(height, 0.7000, 5e-4);
  const double mid_x = 0.5 * (at(p, "lFootCenter").x() + at(p, "rFootCenter").x());
  EXPECT_NEAR(p.com.x(), mid_x, 0.01);
  EXPECT_NEAR(p.com.x(), mid_x, 5e-4);
  EXPECT_NEAR(p.torso_height, 0.9032, 5e-4);
  // The middle of the foot line is lFootCenter, midway between the points.
  EXPECT_NEAR(at(p, "lFootCenter").x(), 0.5 * (at(p, "lFootFront").x() + at(p, "lFootBack").x()), 1e-12);
}

#ifdef PUSHBENCH_HAVE_PB_MODEL
// The same stand-pose requirement through the project's model library.
TEST_F(Draco2, StandPoseComWithPbModel) {
  namespace pm = pb::model;
  const pm::Model model = pm::buildModelFromUrdfFile(sourcePath("robots/draco2/draco2.urdf"));
  pm::Data data(model);
  Eigen::VectorXd q = model.neutral();
  for (const auto& [name, value] : dracoPose(kDracoStand)) q(7 + model.jointId(name)) = value;
  pm::forwardKinematics(model, data, q, Eigen::VectorXd::Zero(model.nv));
  pm::centerOfMass(model, data);
  const auto frame = [&](const char* f) -> Eigen::Vector3d { return pm::framePlacement(model, data, model.frameId(f)).translation(); };
  const double ground = frame("lFootFront").z();
  for (const char* f : {"lFootBack", "rFootFront", "rFootBack"}) EXPECT_NEAR(frame(f).z(), ground, 1e-9) << f;
  EXPECT_NEAR(data.com.z() - ground, 0.70, 0.01);
  EXPECT_NEAR(data.com.x(), 0.5 * (frame("lFootCenter").x() + frame("rFootCenter").x()), 0.01);
  EXPECT_NEAR(-ground, 0.9032, 5e-4);  // Torso height
}
#endif

TEST_F(Draco2, DocumentedPosesAreInsideTheLimits) {
  for (const auto& leg : {kDracoStand, kDracoHang, kDracoTargetPos}) {
    for (const auto& [name, value] : dracoPose(leg)) {
      const auto& lim = *model_->getJoint(name)->limits;
      EXPECT_GT(value, lim.lower + 0.05) << name;
      EXPECT_LT(value, lim.upper - 0.05) << name;
    }
  }
}

TEST_F(Draco2, HangPoseBaseHeight) {
  const Placed p = place(kDracoHang);
  EXPECT_NEAR(p.torso_height, 0.8402, 5e-4);
  EXPECT_NEAR(p.com.z(), 0.658, 1e-3);
  EXPECT_NEAR(at(p, "lFootFront").z(), 0.0, 1e-12);  // toes down: the front point is the lowest
  EXPECT_NEAR(at(p, "lFootBack").z(), 0.0021, 2e-4);
}

TEST_F(Draco2, OnlyTheFootSpheresReachTheGroundAndNoShapesOverlap) {
  for (const auto& leg : {kDracoStand, kDracoHang, kDracoTargetPos}) {
    SCOPED_TRACE(leg[2]);
    const Placed p = place(leg);
    const auto shapes = collisionShapes(*model_, p.poses);
    ASSERT_EQ(shapes.size(), 13u);  // torso, 2 x (hip yaw, hip roll, thigh, shank, 2 spheres)
    for (const auto& s : shapes) {
      if (s.link == "lAnkle" || s.link == "rAnkle") {
        // Contact points at z = 0; with the foot pitched (hang: 0.0165 rad) the sphere's
        // lowest point is r (1 - cos pitch) = 1.4e-6 m below its contact point.
        EXPECT_GT(lowestZ(s), -2e-6) << s.link;
        EXPECT_LT(lowestZ(s), 0.005) << s.link;
      } else {
        EXPECT_GE(lowestZ(s), 0.02) << s.link;
      }
    }
    for (std::size_t i = 0; i < shapes.size(); ++i)
      for (std::size_t j = i + 1; j < shapes.size(); ++j)
        if (shapes[i].link != shapes[j].link) {
          EXPECT_FALSE(overlap(shapes[i], shapes[j])) << shapes[i].link << " / " << shapes[j].link;
        }
  }
}

}  // namespace
}  // namespace pb::test_robots
