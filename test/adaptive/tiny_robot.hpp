// A small floating-base test robot (5 revolute joints, asymmetric inertias,
// non-trivial axes) and a reference integrator of the model's own dynamics
//   M(q) qdd + b(q, v) = S^T tau + sum_i J_i^T F_i
// used to check the disturbance estimate against a known external wrench.
#pragma once

#include <Eigen/Geometry>
#include <functional>
#include <pushbench/model/model.hpp>
#include <string>
#include <vector>

namespace pbtest {

inline const char* kTinyUrdf = R"(<?xml version="1.0"?>
<robot name="tiny">
  <link name="base">
    <inertial><origin xyz="0.01 -0.02 0.03" rpy="0 0 0"/><mass value="4.0"/>
      <inertia ixx="0.05" ixy="0.001" ixz="-0.002" iyy="0.04" iyz="0.0015" izz="0.03"/></inertial>
  </link>
  <joint name="l_hip" type="revolute"><parent link="base"/><child link="l_thigh"/>
    <origin xyz="0 0.1 -0.05" rpy="0.1 0 0"/><axis xyz="1 0 0"/><limit lower="-2" upper="2" effort="100" velocity="10"/></joint>
  <link name="l_thigh">
    <inertial><origin xyz="0 0.01 -0.1" rpy="0 0 0"/><mass value="1.2"/>
      <inertia ixx="0.006" ixy="0" ixz="0.0002" iyy="0.005" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="l_knee" type="revolute"><parent link="l_thigh"/><child link="l_shank"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="100" velocity="10"/></joint>
  <link name="l_shank">
    <inertial><origin xyz="0.02 0 -0.1" rpy="0 0 0"/><mass value="0.8"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.0008"/></inertial>
  </link>
  <joint name="l_sole" type="fixed"><parent link="l_shank"/><child link="l_foot"/><origin xyz="0 0 -0.2" rpy="0 0 0"/></joint>
  <link name="l_foot"/>
  <joint name="r_hip" type="revolute"><parent link="base"/><child link="r_thigh"/>
    <origin xyz="0 -0.1 -0.05" rpy="-0.1 0.05 0"/><axis xyz="0.8 0 0.6"/><limit lower="-2" upper="2" effort="100" velocity="10"/></joint>
  <link name="r_thigh">
    <inertial><origin xyz="0 -0.01 -0.1" rpy="0 0 0"/><mass value="1.1"/>
      <inertia ixx="0.006" ixy="0.0001" ixz="0" iyy="0.005" iyz="0" izz="0.0012"/></inertial>
  </link>
  <joint name="r_knee" type="revolute"><parent link="r_thigh"/><child link="r_shank"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="100" velocity="10"/></joint>
  <link name="r_shank">
    <inertial><origin xyz="-0.01 0 -0.1" rpy="0 0 0"/><mass value="0.9"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.0045" iyz="0" izz="0.0009"/></inertial>
  </link>
  <joint name="r_sole" type="fixed"><parent link="r_shank"/><child link="r_foot"/><origin xyz="0 0 -0.2" rpy="0 0 0"/></joint>
  <link name="r_foot"/>
  <joint name="waist" type="revolute"><parent link="base"/><child link="torso"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="100" velocity="10"/></joint>
  <link name="torso">
    <inertial><origin xyz="0.02 0 0.15" rpy="0 0 0"/><mass value="2.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0.001" iyy="0.018" iyz="0" izz="0.008"/></inertial>
  </link>
</robot>
)";

inline Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d s;
  s << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return s;
}

// A wrench [force; torque] (world) acting at a point fixed in a body.
struct BodyWrench {
  int body = 0;
  Eigen::Vector3d point_in_body = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 6, 1> wrench = Eigen::Matrix<double, 6, 1>::Zero();
};

// Generalized force of a world wrench at a body point. Built from
// pointJacobian (linear rows) and the body's angular velocity rows taken from
// any frame on that body, so it does not share code with pb_adaptation's J_t.
inline Eigen::VectorXd generalizedForce(const pb::model::Model& m, const pb::model::Data& d, const BodyWrench& w) {
  pb::model::Matrix3Xd Jp(3, m.nv);
  pb::model::pointJacobian(m, d, w.body, w.point_in_body, Jp);
  int fid = -1;
  for (int i = 0; i < static_cast<int>(m.frames.size()); ++i)
    if (m.frames[i].body == w.body) { fid = i; break; }
  pb::model::Matrix6Xd Jf(6, m.nv);
  pb::model::frameJacobian(m, d, fid, Jf);
  return Jp.transpose() * w.wrench.head<3>() + Jf.bottomRows<3>().transpose() * w.wrench.tail<3>();
}

// Fourth-order Runge-Kutta in the coordinates q = [p, quat, joints]:
// p_dot = R v_b, quat_dot = 1/2 quat (x) (0, w_b), joints_dot = qd.
class ReferenceSim {
 public:
  using Loads = std::function<void(const pb::model::Data&, Eigen::VectorXd& gen_force)>;

  explicit ReferenceSim(const pb::model::Model& m) : m_(m), d_(m) {}

  // Accelerations with the generalized load added by `loads` (evaluated on
  // forward kinematics at the stage state).
  void derivative(const Eigen::VectorXd& q_in, const Eigen::VectorXd& v, const Eigen::VectorXd& tau,
                  const Loads& loads, Eigen::VectorXd& qdot, Eigen::VectorXd& a) {
    Eigen::VectorXd q = q_in;
    q.segment<4>(3).normalize();
    pb::model::forwardKinematics(m_, d_, q, v);
    Eigen::MatrixXd M = pb::model::crba(m_, d_, q);
    M.triangularView<Eigen::StrictlyLower>() = M.transpose();
    Eigen::VectorXd gen = Eigen::VectorXd::Zero(m_.nv);
    gen.tail(m_.nj) = tau;
    pb::model::forwardKinematics(m_, d_, q, v);
    loads(d_, gen);
    const Eigen::VectorXd b = pb::model::nonLinearEffects(m_, d_, q, v);
    a = M.ldlt().solve(gen - b);
    const Eigen::Quaterniond quat(q[3], q[4], q[5], q[6]);
    qdot.resize(m_.nq);
    qdot.head<3>() = quat.toRotationMatrix() * v.head<3>();
    const Eigen::Quaterniond w(0, v[3], v[4], v[5]);
    const Eigen::Quaterniond qd = quat * w;
    qdot[3] = 0.5 * qd.w();
    qdot[4] = 0.5 * qd.x();
    qdot[5] = 0.5 * qd.y();
    qdot[6] = 0.5 * qd.z();
    qdot.tail(m_.nj) = v.tail(m_.nj);
  }

  void rk4(Eigen::VectorXd& q, Eigen::VectorXd& v, const Eigen::VectorXd& tau, const Loads& loads, double h) {
    Eigen::VectorXd dq1, dq2, dq3, dq4, a1, a2, a3, a4;
    derivative(q, v, tau, loads, dq1, a1);
    derivative(q + 0.5 * h * dq1, v + 0.5 * h * a1, tau, loads, dq2, a2);
    derivative(q + 0.5 * h * dq2, v + 0.5 * h * a2, tau, loads, dq3, a3);
    derivative(q + h * dq3, v + h * a3, tau, loads, dq4, a4);
    q += h / 6.0 * (dq1 + 2 * dq2 + 2 * dq3 + dq4);
    v += h / 6.0 * (a1 + 2 * a2 + 2 * a3 + a4);
    q.segment<4>(3).normalize();
  }

 private:
  const pb::model::Model& m_;
  pb::model::Data d_;
};

}  // namespace pbtest
