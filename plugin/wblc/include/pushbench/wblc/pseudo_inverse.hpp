// Damping-free Moore-Penrose pseudo-inverse with a singular-value threshold,
// sized once and then allocation-free (the kinematic WBC calls it per task per tick).
//
// For J (m x n), m <= n: with J = U S V^T, J^+ = V S^-1 U^T = J^T U S^-2 U^T,
// so the singular vectors U and values s_i = sqrt(lambda_i) come from the
// symmetric eigen-decomposition J J^T = U S^2 U^T (m x m, cheaper than a
// Jacobi SVD of J for the wide task Jacobians here). Singular values with
// s_i <= threshold are zeroed (1e-3 in the shipped configurations, docs/wblc.md). For m > n the same is
// done on J^T J. The absolute threshold suits the O(1) Jacobians of a
// metre-sized robot; eigenvalues are accurate to ~eps * ||J||^2, far below
// threshold^2 = 1e-6.
//
// Eigen's SelfAdjointEigenSolver::compute() heap-allocates a workspace when it
// forms the Householder reflectors of the tridiagonalisation, so the
// decomposition is done in its steps here with preallocated storage:
// Tridiagonalization (gram = Q T Q^T), the implicit-QR eigen-decomposition of
// T (computeFromTridiagonal), then U = Q U_T by applying Q's Householder
// reflectors to U_T with an explicit workspace (Q itself is never formed).
// A gram whose trace is below threshold^2 / 2 has rank 0 and is not decomposed.
#pragma once

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

namespace pb::wblc {

class PseudoInverse {
 public:
  PseudoInverse() = default;
  PseudoInverse(int rows, int cols) { resize(rows, cols); }
  void resize(int rows, int cols);

  // out = J^+ (cols x rows). Returns the numerical rank.
  int compute(const Eigen::Ref<const Eigen::MatrixXd>& J, double threshold, Eigen::Ref<Eigen::MatrixXd> out);
  // N = I - J^+ J (cols x cols), the projector onto the numerical null space of J, without forming
  // J^+: for m <= n, N = I - W^T W with W = L_r^-1/2 U_r^T J (r x n, r = rank). Returns the rank.
  int nullSpaceProjector(const Eigen::Ref<const Eigen::MatrixXd>& J, double threshold, Eigen::Ref<Eigen::MatrixXd> N);

 private:
  bool wide() const { return rows_ <= cols_; }
  // Sizes on first use or on a change of J's shape, forms gram_ and (unless the rank is 0) its
  // eigen-decomposition U_, eig_.eigenvalues(). Returns the rank, or -1 if J has a NaN or inf
  // (its results are then NaN: a bad Jacobian must not pass for a rank-0 one).
  int decompose(const Eigen::Ref<const Eigen::MatrixXd>& J, double threshold);

  int rows_ = 0, cols_ = 0;
  Eigen::MatrixXd gram_, tmp_, scaled_;
  Eigen::Tridiagonalization<Eigen::MatrixXd> tri_;
  Eigen::MatrixXd U_;                      // eigenvectors of gram_
  Eigen::MatrixXd Wt_;                     // [n x min(m,n)] W^T of nullSpaceProjector
  Eigen::VectorXd diag_, subdiag_, work_;  // T's diagonals; workspace for applying Q
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig_;
};

}  // namespace pb::wblc
