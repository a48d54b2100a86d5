// The same URDF loaded in DART 6.12 (the independent oracle) and the linear
// maps between the two conventions (docs/model.md, "DART mapping"):
//   DART FreeJoint: q = [rotation vector (3); translation (3)],
//                   dq = body-frame twist [w; v]; Jacobian rows [angular; linear].
//   pb_model:       q = [p; quat (w,x,y,z); joints], v = [v_b; w_b; qdot] (base frame),
//                   rows [linear; angular].
// With dq = P v (P a permutation: the base halves swapped, joints placed at
// DART's dof index): M = P^T M_dart P, b = P^T b_dart, g = P^T g_dart,
// J = S J_dart P with S swapping the row halves, J_com = J_com_dart P.
#pragma once

#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/FreeJoint.hpp>
#include <dart/dynamics/Joint.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/utils/urdf/DartLoader.hpp>
#include <pushbench/model/model.hpp>

#include <iostream>
#include <sstream>
#include <stdexcept>

namespace pb::model::test {

struct DartOracle {
  dart::dynamics::SkeletonPtr skel;
  Eigen::MatrixXd P;  // [ndof x nv], dq_dart = P v

  DartOracle(const std::string& urdf_text, const Model& m) {
    // Links without <inertial> are massless in pb_model; DART's default is 1 kg.
    dart::utils::DartLoader::Options opt(nullptr, dart::utils::DartLoader::RootJointType::FLOATING,
                                         dart::dynamics::Inertia(0.0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Zero()));
    dart::utils::DartLoader loader(opt);
    // DART warns (on std::cerr) about the massless frame links: expected, silenced.
    std::ostringstream sink;
    std::streambuf* old = std::cerr.rdbuf(sink.rdbuf());
    skel = loader.parseSkeletonString(urdf_text, dart::common::Uri("file:///tmp/"));
    std::cerr.rdbuf(old);
    if (!skel) throw std::runtime_error("DART could not parse the URDF");
    skel->setGravity(m.gravity);
    const int n = static_cast<int>(skel->getNumDofs());
    if (n != m.nv) throw std::runtime_error("DART dof count differs");
    P = Eigen::MatrixXd::Zero(n, m.nv);
    dart::dynamics::Joint* root = skel->getRootJoint();
    const int r0 = static_cast<int>(root->getIndexInSkeleton(0));
    for (int k = 0; k < 3; ++k) {
      P(r0 + k, 3 + k) = 1.0;      // DART w <- our w_b
      P(r0 + 3 + k, k) = 1.0;      // DART v <- our v_b
    }
    for (int j = 0; j < m.nj; ++j) {
      dart::dynamics::Joint* dj = skel->getJoint(m.joint_names[j]);
      if (!dj) throw std::runtime_error("DART has no joint " + m.joint_names[j]);
      P(static_cast<int>(dj->getIndexInSkeleton(0)), 6 + j) = 1.0;
    }
  }

  void setState(const Model& m, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
    Eigen::VectorXd qd(skel->getNumDofs());
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
    T.translation() = q.head<3>();
    const int r0 = static_cast<int>(skel->getRootJoint()->getIndexInSkeleton(0));
    qd.segment<6>(r0) = dart::dynamics::FreeJoint::convertToPositions(T);
    for (int j = 0; j < m.nj; ++j)
      qd[static_cast<int>(skel->getJoint(m.joint_names[j])->getIndexInSkeleton(0))] = q[7 + j];
    skel->setPositions(qd);
    skel->setVelocities(P * v);
  }

  // DART [angular; linear] rows -> ours.
  static Eigen::MatrixXd swapRows(const Eigen::MatrixXd& J) {
    Eigen::MatrixXd out(J.rows(), J.cols());
    out.topRows(3) = J.bottomRows(3);
    out.bottomRows(3) = J.topRows(3);
    return out;
  }
};

}  // namespace pb::model::test
