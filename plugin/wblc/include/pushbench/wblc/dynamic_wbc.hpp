// Dynamic level of WBLC: the QP of paper eq. (5) and the feed-forward torque (6).
//
// Decision variables x = [dqdd (nv), F_c (nc), xdd_c (nc)], nc = sum of contact
// dimensions (3 per point, 6 per surface), F_c in world axes.
//   minimize   1/2 (dqdd' W_qdd dqdd + F_c' W_F F_c + xdd_c' W_xc xdd_c)
//   subject to M_f (qdd + dqdd) + b_f = J_cf^T F_c       (floating-base rows of (1))
//              J_c (qdd + dqdd) + Jdot_c v = xdd_c
//              U F_c >= u                                (friction / CWC, caps)
//              -tau_max <= S [M (qdd + dqdd) + b - J_c^T F_c] <= tau_max
// with qdd the input acceleration (actuated rows qdd^d + K_p^h e + K_d^h edot,
// floating rows 0, built by the caller). Then (6):
//   tau_ff = S [M (qdd + dqdd*) + b - J_c^T F_c*].
// The problem is built into preallocated storage; solve() does not allocate.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

#include "pushbench/qp/qp.hpp"

namespace pb::wblc {

struct DynamicWbcSizes {
  int nv = 0, nc = 0, contact_rows = 0;
  bool torque_limits = true;
};

class DynamicWbc {
 public:
  // weight vectors: w_qdd [nv], w_force [nc], w_xc [nc]; tau_max [nv - 6].
  void configure(const DynamicWbcSizes& sizes, const std::string& solver, int max_iterations);
  Eigen::VectorXd w_qdd, w_force, w_xc, tau_max;
  // Force the W_F term pulls toward (default 0, the reference's cost): the cost is
  // (F - f_ref)' W_F (F - f_ref) / 2 [nc].
  Eigen::VectorXd f_ref;

  // Contact constraint rows (filled by the caller each tick): U_c F_c >= u_c.
  Eigen::MatrixXd U_c;   // [contact_rows x nc]
  Eigen::VectorXd u_c;   // [contact_rows]

  // Build and solve. Returns true on Optimal; outputs below are valid then.
  bool solve(const Eigen::MatrixXd& M, const Eigen::VectorXd& b, const Eigen::MatrixXd& Jc, const Eigen::VectorXd& Jcdot_v,
             const Eigen::VectorXd& qdd_in);

  Eigen::VectorXd dqdd, Fc, xdd_c, tau_ff;  // [nv], [nc], [nc], [nj]
  qp::Status status = qp::Status::InvalidInput;
  int iterations = 0;
  double solve_seconds = 0.0;

  const qp::Problem& problem() const { return problem_; }
  qp::Solver& solver() { return *solver_; }

 private:
  DynamicWbcSizes s_;
  int n_ = 0, m_eq_ = 0, m_in_ = 0;
  std::unique_ptr<qp::Solver> solver_;
  qp::Problem problem_;
  qp::Result result_;
  Eigen::VectorXd qdd_tot_, tau_bias_;  // scratch
  Eigen::MatrixXd SJcT_;                // [nj x nc] actuated rows of J_c^T
};

}  // namespace pb::wblc
