// Kinematic level of WBLC: hierarchical inverse kinematics, paper eqs. (3)-(4),
// with the contact null space as the top priority (docs/wblc.md):
//
//   N_0 = I - J_c^+ J_c
//   J_{k|k-1} = J_k N_{k-1}
//   dq_k   = J_{k|k-1}^+ (e_k        - J_k dq_{k-1})            (3)
//   qd_k   = J_{k|k-1}^+ (xd_k^d     - J_k qd_{k-1})            (4)
//   qdd_k  = J_{k|k-1}^+ (xdd_k^cmd  - Jdot_k v - J_k qdd_{k-1}) (4)
//   N_k    = N_{k-1} - J_{k|k-1}^+ J_{k|k-1}
// where dq_{k-1}, qd_{k-1}, qdd_{k-1} are the sums over the tasks above k and
// qd_0 = qdd_0 = 0. Outputs: dq (q^d = q (+) dq), qd^d, qdd^d, all nv.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "pushbench/wblc/pseudo_inverse.hpp"

namespace pb::wblc {

// One task as evaluated at the current state (filled by the caller every tick).
struct TaskState {
  int dim = 0;
  Eigen::MatrixXd J;        // [dim x nv]
  Eigen::VectorXd Jdot_v;   // [dim]  Jdot * v
  Eigen::VectorXd error;    // [dim]  x^d - x (orientation: log map, world axes)
  Eigen::VectorXd xd_ref;   // [dim]  reference velocity
  Eigen::VectorXd xdd_cmd;  // [dim]  xdd_ref + kp e + kd (xd_ref - xd)
  void resize(int d, int nv);
};

class KinematicWbc {
 public:
  void resize(int nv, int contact_rows, const std::vector<int>& task_dims);
  void solve(const Eigen::Ref<const Eigen::MatrixXd>& Jc, const std::vector<TaskState>& tasks, double threshold);

  Eigen::VectorXd dq, qd_des, qdd_des;  // outputs [nv]
  int contact_rank = 0;

 private:
  int nv_ = 0;
  PseudoInverse pinv_c_;
  std::vector<PseudoInverse> pinv_;
  Eigen::MatrixXd N_;
  std::vector<Eigen::MatrixXd> JN_, JN_pinv_;
  std::vector<Eigen::VectorXd> rhs_;
};

}  // namespace pb::wblc
