// Physical identities and finite-difference checks of pb_model on random trees
// (and on the project's robots when their URDFs exist). Tolerances are stated
// per check; FD steps are chosen so that truncation and rounding are both
// below them.
#include "random_urdf.hpp"
#include "test_helpers.hpp"

#include <gtest/gtest.h>
#include <pushbench/model/model.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <filesystem>

using namespace pb::model;
using namespace pb::model::test;

namespace {

struct Case {
  std::string name;
  Model model;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    RandomTreeOptions opt;
    opt.links = 4 + static_cast<int>(seed) * 2;
    opt.chain = seed == 3;
    out.push_back({"random" + std::to_string(seed), buildModelFromUrdfString(randomTreeUrdf(seed, opt), "random")});
  }
  for (const char* rel : {"robots/draco2/draco2.urdf", "robots/valkyrie/valkyrie.urdf"}) {
    const std::string path = std::string(PB_SOURCE_DIR) + "/" + rel;
    if (std::filesystem::exists(path)) out.push_back({rel, buildModelFromUrdfFile(path)});
  }
  return out;
}

const std::vector<Case>& allCases() {
  static const std::vector<Case> c = cases();
  return c;
}

constexpr int kStates = 8;

}  // namespace

TEST(ModelBuild, RandomTreeStructure) {
  const std::string xml = randomTreeUrdf(7, {12, 0.3, false});
  const Model m = buildModelFromUrdfString(xml, "random7");
  EXPECT_EQ(m.nq, 7 + m.nj);
  EXPECT_EQ(m.nv, 6 + m.nj);
  EXPECT_EQ(static_cast<int>(m.body_names.size()), m.nj + 1);
  EXPECT_EQ(m.frames.size(), 12u);  // every link is a frame
  for (std::size_t i = 1; i < m.parent.size(); ++i) EXPECT_LT(m.parent[i], static_cast<int>(i));
  // Total mass equals the sum of the link masses written in the URDF.
  double sum = 0;
  for (std::size_t pos = xml.find("<mass value=\""); pos != std::string::npos; pos = xml.find("<mass value=\"", pos + 1))
    sum += std::stod(xml.substr(pos + 13));
  EXPECT_NEAR(m.total_mass, sum, 1e-12 * sum);
  for (const Frame& f : m.frames) EXPECT_EQ(m.frameId(f.name), &f - m.frames.data());
  EXPECT_EQ(m.frameId("nope"), -1);
}

TEST(ModelIdentities, MassMatrixSymmetricPositiveDefinite) {
  for (const Case& c : allCases()) {
    std::mt19937 rng(11);
    Data d(c.model);
    for (int s = 0; s < kStates; ++s) {
      const Eigen::VectorXd q = randomConfiguration(c.model, rng);
      forwardKinematics(c.model, d, q, Eigen::VectorXd::Zero(c.model.nv));
      const Eigen::MatrixXd& M = crba(c.model, d, q);
      EXPECT_EQ((M - M.transpose()).norm(), 0.0) << c.name;
      Eigen::LLT<Eigen::MatrixXd> llt(M);
      EXPECT_EQ(llt.info(), Eigen::Success) << c.name;
      EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues().minCoeff(), 0) << c.name;
      // Base block: total mass times identity.
      EXPECT_LT((M.topLeftCorner<3, 3>() - c.model.total_mass * Eigen::Matrix3d::Identity()).norm(), 1e-12 * c.model.total_mass);
    }
  }
}

TEST(ModelIdentities, RneaInvertsForwardDynamics) {
  // rnea(q, v, M^-1 (tau - b)) = tau ; rnea(q, v, a) = M a + b ; rel. tol 1e-10
  for (const Case& c : allCases()) {
    std::mt19937 rng(12);
    Data d(c.model);
    for (int s = 0; s < kStates; ++s) {
      const Eigen::VectorXd q = randomConfiguration(c.model, rng);
      const Eigen::VectorXd v = randomVector(c.model.nv, rng, 2.0);
      const Eigen::VectorXd tau = randomVector(c.model.nv, rng, 50.0);
      forwardKinematics(c.model, d, q, v);
      const Eigen::MatrixXd M = crba(c.model, d, q);
      const Eigen::VectorXd b = nonLinearEffects(c.model, d, q, v);
      const Eigen::VectorXd a = M.llt().solve(tau - b);
      EXPECT_LT(relErr(rnea(c.model, d, q, v, a), tau), 1e-10) << c.name;
      const Eigen::VectorXd a2 = randomVector(c.model.nv, rng, 3.0);
      EXPECT_LT(relErr(rnea(c.model, d, q, v, a2), M * a2 + b), 1e-10) << c.name;
      // g(q) = -M_tot J_com^T g_vec  (virtual work of gravity on the CoM)
      centerOfMass(c.model, d);
      const Eigen::VectorXd g_ref = -c.model.total_mass * d.J_com.transpose() * c.model.gravity;
      EXPECT_LT(relErr(computeGravity(c.model, d, q), g_ref), 1e-10) << c.name;
      // b(q, 0) = g(q)
      EXPECT_LT(relErr(nonLinearEffects(c.model, d, q, Eigen::VectorXd::Zero(c.model.nv)), d.g), 1e-12) << c.name;
    }
  }
}

// Body CoM velocities and angular velocities (world) by central differences of
// forward-kinematics poses along q(t) = integrate(q, v, t).
static void bodyVelocitiesFD(const Model& m, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                             std::vector<Eigen::Vector3d>& vc, std::vector<Eigen::Vector3d>& w) {
  const double h = 1e-6;
  Data dp(m), dm(m);
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(m.nv);
  forwardKinematics(m, dp, integrate(m, q, v, h), z);
  forwardKinematics(m, dm, integrate(m, q, v, -h), z);
  vc.resize(m.parent.size());
  w.resize(m.parent.size());
  for (std::size_t i = 0; i < m.parent.size(); ++i) {
    vc[i] = (dp.oMb[i] * m.inertias[i].com - dm.oMb[i] * m.inertias[i].com) / (2 * h);
    w[i] = angularRateFD(dm.oMb[i].linear(), dp.oMb[i].linear(), h);
  }
}

TEST(ModelIdentities, KineticEnergyAndMomentumFromBodies) {
  // 1/2 v^T M v = sum of body kinetic energies; A_G v = sum of body momenta
  // about the CoM. Body velocities by FD of FK (h = 1e-6): rel. tol 1e-7.
  for (const Case& c : allCases()) {
    std::mt19937 rng(13);
    Data d(c.model);
    for (int s = 0; s < kStates; ++s) {
      const Eigen::VectorXd q = randomConfiguration(c.model, rng);
      const Eigen::VectorXd v = randomVector(c.model.nv, rng, 2.0);
      forwardKinematics(c.model, d, q, v);
      crba(c.model, d, q);
      centerOfMass(c.model, d);
      centroidalMomentum(c.model, d);
      std::vector<Eigen::Vector3d> vc, w;
      bodyVelocitiesFD(c.model, q, v, vc, w);
      double T = 0;
      Vector6d h = Vector6d::Zero();
      for (std::size_t i = 0; i < vc.size(); ++i) {
        const Inertia& in = c.model.inertias[i];
        const Eigen::Matrix3d& R = d.oMb[i].linear();
        const Eigen::Matrix3d Iw = R * in.inertia_com * R.transpose();
        T += 0.5 * in.mass * vc[i].squaredNorm() + 0.5 * w[i].dot(Iw * w[i]);
        h.head<3>() += in.mass * vc[i];
        h.tail<3>() += (d.oMb[i] * in.com - d.com).cross(in.mass * vc[i]) + Iw * w[i];
      }
      EXPECT_NEAR(0.5 * v.dot(d.M * v), T, 1e-7 * std::max(1.0, T)) << c.name;
      EXPECT_LT(relErr(d.A_G * v, h), 1e-7) << c.name;
      EXPECT_LT(relErr(d.h_G, d.A_G * v), 1e-12) << c.name;
      EXPECT_LT(relErr(d.vcom, h.head<3>() / c.model.total_mass), 1e-7) << c.name;
      // J_com = linear rows of A_G / M (both computed independently).
      EXPECT_LT(relErr(d.J_com, d.A_G.topRows<3>() / c.model.total_mass), 1e-12) << c.name;
    }
  }
}

TEST(ModelIdentities, JacobiansMatchFiniteDifferences) {
  // J e_k = d/dt [p; R] along integrate(q, e_k t), central FD h = 1e-6: abs. tol 1e-7.
  // J_dot v = d2/dt2 p along integrate(q, v t), h = 1e-4: abs. tol 1e-5 * scale.
  for (const Case& c : allCases()) {
    const Model& m = c.model;
    std::mt19937 rng(14);
    Data d(m), dp(m), dm(m);
    Matrix6Xd J(6, m.nv), Jp(6, m.nv), Jm(6, m.nv);
    Matrix3Xd Jpt(3, m.nv);
    const Eigen::VectorXd z = Eigen::VectorXd::Zero(m.nv);
    for (int s = 0; s < 3; ++s) {
      const Eigen::VectorXd q = randomConfiguration(m, rng);
      const Eigen::VectorXd v = randomVector(m.nv, rng, 1.0);
      forwardKinematics(m, d, q, v);
      centerOfMass(m, d);
      for (int f = 0; f < static_cast<int>(m.frames.size()); ++f) {
        frameJacobian(m, d, f, J);
        Matrix6Xd Jfd(6, m.nv);
        const double h = 1e-6;
        for (int k = 0; k < m.nv; ++k) {
          const Eigen::VectorXd ek = Eigen::VectorXd::Unit(m.nv, k);
          forwardKinematics(m, dp, integrate(m, q, ek, h), z);
          forwardKinematics(m, dm, integrate(m, q, ek, -h), z);
          const Eigen::Isometry3d Tp = framePlacement(m, dp, f), Tm = framePlacement(m, dm, f);
          Jfd.col(k).head<3>() = (Tp.translation() - Tm.translation()) / (2 * h);
          Jfd.col(k).tail<3>() = angularRateFD(Tm.linear(), Tp.linear(), h);
        }
        EXPECT_LT((J - Jfd).cwiseAbs().maxCoeff(), 1e-7) << c.name << " frame " << m.frames[f].name;
        // Point Jacobian of the frame origin = linear rows.
        const Frame& fr = m.frames[f];
        pointJacobian(m, d, fr.body, fr.placement.translation(), Jpt);
        EXPECT_LT((Jpt - J.topRows<3>()).norm(), 1e-13) << c.name;

        // J_dot v: second difference of the position, first difference of omega = J v.
        const double h2 = 1e-4;
        forwardKinematics(m, dp, integrate(m, q, v, h2), v);
        forwardKinematics(m, dm, integrate(m, q, v, -h2), v);
        const Eigen::Vector3d p0 = framePlacement(m, d, f).translation();
        const Eigen::Vector3d acc = (framePlacement(m, dp, f).translation() - 2 * p0 + framePlacement(m, dm, f).translation()) / (h2 * h2);
        frameJacobian(m, dp, f, Jp);
        frameJacobian(m, dm, f, Jm);
        const Eigen::Vector3d wdot = ((Jp - Jm) * v).tail<3>() / (2 * h2);
        const Vector6d jdv = frameJdotV(m, d, f);
        EXPECT_LT((jdv.head<3>() - acc).norm(), 1e-5 * std::max(1.0, acc.norm())) << c.name;
        EXPECT_LT((jdv.tail<3>() - wdot).norm(), 1e-6 * std::max(1.0, wdot.norm())) << c.name;
        EXPECT_LT((pointJdotV(m, d, fr.body, fr.placement.translation()) - jdv.head<3>()).norm(), 1e-13);
        // Velocity: J v = [p_dot; omega] by FD of the pose.
        const Eigen::Vector3d pd = (framePlacement(m, dp, f).translation() - framePlacement(m, dm, f).translation()) / (2 * h2);
        EXPECT_LT(((J * v).head<3>() - pd).norm(), 1e-6 * std::max(1.0, pd.norm())) << c.name;
      }
      // CoM: J_com vs FD, dJcom_v vs second difference.
      Matrix3Xd Jc(3, m.nv);
      const double h = 1e-6;
      for (int k = 0; k < m.nv; ++k) {
        const Eigen::VectorXd ek = Eigen::VectorXd::Unit(m.nv, k);
        forwardKinematics(m, dp, integrate(m, q, ek, h), z);
        forwardKinematics(m, dm, integrate(m, q, ek, -h), z);
        centerOfMass(m, dp);
        centerOfMass(m, dm);
        Jc.col(k) = (dp.com - dm.com) / (2 * h);
      }
      EXPECT_LT((d.J_com - Jc).cwiseAbs().maxCoeff(), 1e-7) << c.name;
      EXPECT_LT((d.vcom - d.J_com * v).norm(), 1e-12) << c.name;
      const double h2 = 1e-4;
      forwardKinematics(m, dp, integrate(m, q, v, h2), v);
      forwardKinematics(m, dm, integrate(m, q, v, -h2), v);
      centerOfMass(m, dp);
      centerOfMass(m, dm);
      const Eigen::Vector3d acc = (dp.com - 2 * d.com + dm.com) / (h2 * h2);
      EXPECT_LT((d.dJcom_v - acc).norm(), 1e-5 * std::max(1.0, acc.norm())) << c.name;
    }
  }
}

TEST(ModelIdentities, CentroidalDerivativesMatchFiniteDifferences) {
  // Adot_G v = d/dt (A_G(q(t)) v) along integrate(q, v t) (h = 1e-5, rel. tol 1e-7);
  // H_G e_k = d/de (A_G(q + e e_k) v) at fixed v (h = 1e-6, rel. tol 1e-7).
  for (const Case& c : allCases()) {
    const Model& m = c.model;
    std::mt19937 rng(15);
    Data d(m), dp(m), dm(m);
    for (int s = 0; s < kStates; ++s) {
      const Eigen::VectorXd q = randomConfiguration(m, rng);
      const Eigen::VectorXd v = randomVector(m.nv, rng, 2.0);
      forwardKinematics(m, d, q, v);
      centerOfMass(m, d);
      centroidalMomentum(m, d);
      centroidalMomentumDerivativeWrtQ(m, d, q, v);
      auto hG = [&](Data& dd, const Eigen::VectorXd& qq) {
        forwardKinematics(m, dd, qq, v);
        centerOfMass(m, dd);
        centroidalMomentum(m, dd);
        return Vector6d(dd.A_G * v);
      };
      const double h = 1e-5;
      const Vector6d dh = (hG(dp, integrate(m, q, v, h)) - hG(dm, integrate(m, q, v, -h))) / (2 * h);
      EXPECT_LT(relErr(d.dAG_v, dh), 1e-7) << c.name;
      Matrix6Xd Hfd(6, m.nv);
      const double e = 1e-6;
      for (int k = 0; k < m.nv; ++k) {
        const Eigen::VectorXd ek = Eigen::VectorXd::Unit(m.nv, k);
        Hfd.col(k) = (hG(dp, integrate(m, q, ek, e)) - hG(dm, integrate(m, q, ek, -e))) / (2 * e);
      }
      EXPECT_LT(relErr(d.H_G, Hfd), 1e-7) << c.name;
      // H_G is not Adot_G: H_G v differs from Adot_G v in general (docs/model.md, "H_G, analytic").
    }
  }
}

TEST(ModelIdentities, CentroidalDerivativeRecomputesWhenStale) {
  const Model m = buildModelFromUrdfString(randomTreeUrdf(21), "random21");
  std::mt19937 rng(16);
  Data d(m), ref(m);
  const Eigen::VectorXd q = randomConfiguration(m, rng), v = randomVector(m.nv, rng);
  const Eigen::VectorXd q2 = randomConfiguration(m, rng);
  forwardKinematics(m, ref, q, v);
  centerOfMass(m, ref);
  centroidalMomentum(m, ref);
  centroidalMomentumDerivativeWrtQ(m, ref, q, v);
  forwardKinematics(m, d, q2, v);  // stale state: must be refreshed, not reused
  centroidalMomentumDerivativeWrtQ(m, d, q, v);
  EXPECT_LT((d.H_G - ref.H_G).norm(), 1e-12);
}

TEST(Configuration, IntegrateDifferenceRoundTrip) {
  const Model m = buildModelFromUrdfString(randomTreeUrdf(22), "random22");
  std::mt19937 rng(17);
  for (int s = 0; s < 50; ++s) {
    const Eigen::VectorXd q = randomConfiguration(m, rng);
    const Eigen::VectorXd v = randomVector(m.nv, rng, 1.5);  // |w| < pi
    const Eigen::VectorXd q1 = integrate(m, q, v, 1.0);
    EXPECT_NEAR(q1.segment<4>(3).norm(), 1.0, 1e-14);
    EXPECT_LT((difference(m, q, q1) - v).norm(), 1e-11);
    // Constant body twist: two half steps = one full step (one-parameter subgroup).
    const Eigen::VectorXd qh = integrate(m, integrate(m, q, v, 0.5), v, 0.5);
    EXPECT_LT((difference(m, q1, qh)).norm(), 1e-12);
    EXPECT_LT(difference(m, q, q).norm(), 1e-15);
  }
  // Near-pi rotations and tiny ones.
  Eigen::VectorXd q = m.neutral(), v = Eigen::VectorXd::Zero(m.nv);
  for (double t : {1e-12, 1e-7, 1e-3, 3.0, M_PI - 1e-6}) {
    v.segment<3>(3) = t * Eigen::Vector3d(0.6, -0.8, 0).normalized();
    v.head<3>() << 0.3, -0.2, 0.1;
    EXPECT_LT((difference(m, q, integrate(m, q, v, 1.0)) - v).norm(), 1e-9 * std::max(1.0, t)) << t;
  }
}

TEST(Configuration, BaseTwistConversions) {
  // The base-link frame Jacobian maps v to the world twist: both must agree.
  const Model m = buildModelFromUrdfString(randomTreeUrdf(23), "random23");
  std::mt19937 rng(18);
  Data d(m);
  Matrix6Xd J(6, m.nv);
  for (int s = 0; s < 20; ++s) {
    const Eigen::VectorXd q = randomConfiguration(m, rng);
    Eigen::VectorXd v = Eigen::VectorXd::Zero(m.nv);
    v.head<6>() = randomVector(6, rng);
    forwardKinematics(m, d, q, v);
    frameJacobian(m, d, m.frameId(m.body_names[0]), J);
    const Eigen::Vector4d quat = q.segment<4>(3);
    const Vector6d tw = worldTwistFromBaseVelocity(quat, v.head<6>());
    EXPECT_LT((J * v - tw).norm(), 1e-14);
    EXPECT_LT((baseVelocityFromWorldTwist(quat, tw.head<3>(), tw.tail<3>()) - v.head<6>()).norm(), 1e-14);
  }
  EXPECT_THROW(baseVelocityFromWorldTwist(Eigen::Vector4d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()), ModelError);
}

TEST(ModelErrors, BadStateSizesThrow) {
  const Model m = buildModelFromUrdfString(randomTreeUrdf(24), "random24");
  Data d(m);
  Eigen::VectorXd q = m.neutral(), v = Eigen::VectorXd::Zero(m.nv);
  EXPECT_THROW(forwardKinematics(m, d, Eigen::VectorXd::Zero(3), v), ModelError);
  EXPECT_THROW(forwardKinematics(m, d, Eigen::VectorXd::Zero(m.nq), v), ModelError);  // zero quaternion
  q[8] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(forwardKinematics(m, d, q, v), ModelError);
  q = m.neutral();
  forwardKinematics(m, d, q, v);
  Matrix6Xd J(6, m.nv);
  EXPECT_THROW(frameJacobian(m, d, 999, J), ModelError);
  EXPECT_THROW(rnea(m, d, q, v, Eigen::VectorXd::Zero(2)), ModelError);
  // Data built for another model.
  const Model other = buildModelFromUrdfString(randomTreeUrdf(25, {5, 0.0, true}), "random25");
  Data wrong(other);
  EXPECT_THROW(forwardKinematics(m, wrong, q, v), ModelError);
  EXPECT_THROW(centerOfMass(m, wrong), ModelError);
  EXPECT_THROW(centroidalMomentum(m, wrong), ModelError);
  EXPECT_THROW(crba(m, wrong, q), ModelError);
  EXPECT_THROW(frameJacobian(m, wrong, 0, J), ModelError);
}
