// Goldfarb & Idnani (1983), "A numerically stable dual method for solving
// strictly convex quadratic programs", Math. Programming 27:1-33.
//
// Dual active-set method: start from the unconstrained minimum -H^-1 c, add
// the equalities, then repeatedly add the most violated inequality, dropping
// active inequalities whose multiplier would turn negative. The active set is
// represented by J = L^-T Q and R, where H = L L' and L^-1 N = Q [R; 0] for
// the matrix N of active constraint normals; J and R are updated with Givens
// rotations as constraints are added and dropped (paper, Section 4). J starts
// lower triangular and the zero rows at the top of each column are tracked,
// so early rotations skip them.
//
// The solver object is the workspace ("data"); the Problem is the "model".
// resize() allocates everything; solve() on a problem of that size does not
// allocate.
#pragma once

#include "pushbench/qp/qp.hpp"

namespace pb::qp {

class GoldfarbIdnaniSolver final : public Solver {
 public:
  GoldfarbIdnaniSolver() = default;
  GoldfarbIdnaniSolver(int n, int m_eq, int m_in) { resize(n, m_eq, m_in); }

  const char* name() const override { return "goldfarb_idnani"; }
  void resize(int n, int m_eq, int m_in) override;
  // A problem of another (consistent) size than the last resize() is accepted
  // and resizes the workspace first (which allocates).
  Status solve(const Problem& problem, Result& result) override;

  // Inequality i counts as violated when
  //   a_i'x - b_i < -feasibility_tol * (|b_i| + |a_i| |x|).
  double feasibility_tol = 1e-12;
  // A new constraint normal is linearly dependent on the active ones when
  // the part of J'n outside the active span is below dependence_tol * |J'n|.
  double dependence_tol = 1e-10;
  // A Cholesky pivot below pd_tol * max(diag H) means H is not positive definite.
  double pd_tol = 1e-13;
  // Linearly dependent equalities: false -> NumericalError (consistent) or
  // Infeasible (inconsistent); true -> consistent redundant rows are skipped
  // (multiplier 0) and the solve continues.
  bool skip_redundant_equalities = false;

  // Inequalities dropped from the active set during the last solve
  // (Result::iterations counts adds and drops).
  int dropped() const { return drops_; }

 private:
  bool factorize(const Eigen::MatrixXd& H);  // J = L^-T; false if not PD
  // d = J'n_p, rotated so that d(q+1..) = 0; returns d(q) = +-|J2'n_p|.
  double projectNewConstraint(const double* np, int q);
  // The rotation part of projectNewConstraint for a given d_; also rotates
  // the rows eq_from.. of Dt_ (the equalities not yet added).
  double rotateD(int q, int eq_from);
  void backSolveR(int q);                    // r = R^-1 d(0..q-1)
  void addConstraint(int q);                 // R(:,q) = d(0..q)
  void dropConstraint(int k, int q);         // remove active position k of q
  void finish(const Problem& problem, Result& result, Status status, int q, int iterations);

  int n_ = -1, m_eq_ = -1, m_in_ = -1;
  int drops_ = 0;
  Eigen::MatrixXd J_;      // [n x n] L^-T Q
  Eigen::MatrixXd R_;      // [n x n] upper triangular, first q columns used
  Eigen::MatrixXd Dt_;     // [m_eq x n] A_eq J, kept rotated during the equality phase
  Eigen::VectorXd x_, d_, z_, r_, u_, s_, row_norm_, Hx_, np_;
  Eigen::VectorXi active_;     // [n] constraint id per active position: eq i -> i, in i -> m_eq + i
  Eigen::VectorXi in_active_;  // [m_in] 1 if inequality i is active
  Eigen::VectorXi first_row_;  // [n] J(i, j) == 0 for i < first_row_[j]
};

}  // namespace pb::qp
