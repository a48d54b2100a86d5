// pb_model against DART 6.12 (independent implementation): M, b, g, every
// frame's Jacobian and J_dot v, CoM and J_com at 50 random states per model,
// relative error (Frobenius, ||ours - dart|| / max(1, ||dart||)) <= 1e-9.
#include "dart_oracle.hpp"
#include "random_urdf.hpp"
#include "test_helpers.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace pb::model;
using namespace pb::model::test;

namespace {

constexpr double kTol = 1e-9;
constexpr int kStates = 50;

struct Worst {
  double M = 0, b = 0, g = 0, J = 0, Jdv = 0, com = 0, Jcom = 0;
};

Worst compare(const std::string& name, const std::string& xml, unsigned seed, double joint_range) {
  const Model m = buildModelFromUrdfString(xml, name);
  DartOracle dart(xml, m);
  Data d(m);
  Matrix6Xd J(6, m.nv);
  std::mt19937 rng(seed);
  Worst w;
  for (int s = 0; s < kStates; ++s) {
    const Eigen::VectorXd q = randomConfiguration(m, rng, joint_range);
    const Eigen::VectorXd v = randomVector(m.nv, rng, 2.0);
    dart.setState(m, q, v);
    forwardKinematics(m, d, q, v);
    crba(m, d, q);
    nonLinearEffects(m, d, q, v);
    computeGravity(m, d, q);
    centerOfMass(m, d);
    const Eigen::MatrixXd& P = dart.P;
    w.M = std::max(w.M, relErr(d.M, P.transpose() * dart.skel->getMassMatrix() * P));
    w.b = std::max(w.b, relErr(d.b, P.transpose() * dart.skel->getCoriolisAndGravityForces()));
    w.g = std::max(w.g, relErr(d.g, P.transpose() * dart.skel->getGravityForces()));
    w.com = std::max(w.com, relErr(d.com, dart.skel->getCOM()));
    w.Jcom = std::max(w.Jcom, relErr(d.J_com, dart.skel->getCOMLinearJacobian() * P));
    for (int f = 0; f < static_cast<int>(m.frames.size()); ++f) {
      const dart::dynamics::BodyNode* bn = dart.skel->getBodyNode(m.frames[f].name);
      EXPECT_NE(bn, nullptr) << m.frames[f].name;
      if (!bn) continue;
      frameJacobian(m, d, f, J);
      const Eigen::MatrixXd Jd = DartOracle::swapRows(dart.skel->getWorldJacobian(bn)) * P;
      w.J = std::max(w.J, relErr(J, Jd));
      // Classical J_dot v of the link origin: DART's classic derivative times dq.
      const Eigen::VectorXd jdv = DartOracle::swapRows(
          dart.skel->getJacobianClassicDeriv(bn, dart::dynamics::Frame::World()) * dart.skel->getVelocities());
      w.Jdv = std::max(w.Jdv, relErr(frameJdotV(m, d, f), jdv));
    }
  }
  EXPECT_LE(w.M, kTol) << name;
  EXPECT_LE(w.b, kTol) << name;
  EXPECT_LE(w.g, kTol) << name;
  EXPECT_LE(w.J, kTol) << name;
  EXPECT_LE(w.Jdv, kTol) << name;
  EXPECT_LE(w.com, kTol) << name;
  EXPECT_LE(w.Jcom, kTol) << name;
  std::printf("%-34s nv %2d  max rel err: M %.1e b %.1e g %.1e J %.1e Jdot_v %.1e com %.1e J_com %.1e\n",
              name.c_str(), m.nv, w.M, w.b, w.g, w.J, w.Jdv, w.com, w.Jcom);
  return w;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

}  // namespace

TEST(ModelVsDart, RandomTrees) {
  for (unsigned seed = 101; seed <= 106; ++seed) {
    RandomTreeOptions opt;
    opt.links = 5 + static_cast<int>(seed - 100) * 3;
    opt.chain = seed == 103;
    compare("random tree " + std::to_string(seed), randomTreeUrdf(seed, opt), seed, 2.0);
  }
}

TEST(ModelVsDart, Robots) {
  int found = 0;
  for (const char* rel : {"robots/draco2/draco2.urdf", "robots/valkyrie/valkyrie.urdf"}) {
    const std::string path = std::string(PB_SOURCE_DIR) + "/" + rel;
    if (!std::filesystem::exists(path)) continue;
    ++found;
    compare(rel, readFile(path), 7, 1.0);
  }
  if (found == 0) GTEST_SKIP() << "robot URDFs not present yet";
}
