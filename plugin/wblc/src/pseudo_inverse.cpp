#include "pushbench/wblc/pseudo_inverse.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pb::wblc {

void PseudoInverse::resize(int rows, int cols) {
  rows_ = rows;
  cols_ = cols;
  const int k = std::min(rows, cols);
  gram_.resize(k, k);
  tmp_.resize(k, k);
  scaled_.resize(k, k);
  tri_ = Eigen::Tridiagonalization<Eigen::MatrixXd>(k);
  U_.resize(k, k);
  diag_.resize(k);
  subdiag_.resize(std::max(k - 1, 0));
  work_.resize(k);
  eig_ = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(k);
  Wt_.resize(cols, k);
}

int PseudoInverse::decompose(const Eigen::Ref<const Eigen::MatrixXd>& J, double threshold) {
  if (J.rows() != rows_ || J.cols() != cols_) resize(static_cast<int>(J.rows()), static_cast<int>(J.cols()));
  if (wide())
    gram_.noalias() = J * J.transpose();
  else
    gram_.noalias() = J.transpose() * J;
  const double lam_min = threshold * threshold;
  // Every eigenvalue of the positive semi-definite gram is at most its trace, and the computed ones
  // differ from the exact ones by O(eps * trace): below lam_min / 2 no eigenvalue can pass the
  // threshold, so the rank is 0 without a decomposition (a task wholly inside the span of the
  // tasks above it, e.g. the posture task once contacts, CoM and torso use all 16 DoF).
  const double trace = gram_.trace();
  if (!std::isfinite(trace)) return -1;  // a NaN/inf in J: the caller fills its output with NaN
  if (trace <= 0.5 * lam_min) return 0;
  // gram = Q T Q^T, T = U_T diag(lambda) U_T^T, so gram = (Q U_T) diag(lambda) (Q U_T)^T.
  tri_.compute(gram_);
  diag_ = tri_.diagonal();
  subdiag_ = tri_.subDiagonal();
  eig_.computeFromTridiagonal(diag_, subdiag_, Eigen::ComputeEigenvectors);
  U_ = eig_.eigenvectors();
  tri_.matrixQ().applyThisOnTheLeft(U_, work_);
  // Eigenvalues come sorted ascending: the kept ones are the last `rank`.
  const auto& lambda = eig_.eigenvalues();
  int rank = 0;
  for (Eigen::Index i = lambda.size() - 1; i >= 0 && lambda[i] > lam_min; --i) ++rank;
  return rank;
}

int PseudoInverse::compute(const Eigen::Ref<const Eigen::MatrixXd>& J, double threshold, Eigen::Ref<Eigen::MatrixXd> out) {
  const int rank = decompose(J, threshold);
  if (rank <= 0) {
    if (rank < 0) out.setConstant(std::numeric_limits<double>::quiet_NaN());
    else out.setZero();
    return 0;
  }
  const auto& lambda = eig_.eigenvalues();
  // scaled_ = U_r diag(1/lambda_r); tmp_ = scaled_ U_r^T = gram^+.
  auto Ur = U_.rightCols(rank);
  auto S = scaled_.leftCols(rank);
  S = Ur * lambda.tail(rank).cwiseInverse().asDiagonal();
  tmp_.noalias() = S * Ur.transpose();
  if (wide())
    out.noalias() = J.transpose() * tmp_;   // J^T (J J^T)^+
  else
    out.noalias() = tmp_ * J.transpose();   // (J^T J)^+ J^T
  return rank;
}

int PseudoInverse::nullSpaceProjector(const Eigen::Ref<const Eigen::MatrixXd>& J, double threshold, Eigen::Ref<Eigen::MatrixXd> N) {
  const int rank = decompose(J, threshold);
  if (rank < 0) N.setConstant(std::numeric_limits<double>::quiet_NaN());
  else N.setIdentity();
  if (rank <= 0) return 0;
  const auto& lambda = eig_.eigenvalues();
  auto Ur = U_.rightCols(rank);
  auto Wt = Wt_.leftCols(rank);
  if (wide()) {
    // J^+ J = J^T U_r L_r^-1 U_r^T J = W^T W with W^T = J^T U_r L_r^-1/2.
    Wt.noalias() = J.transpose() * Ur;
    Wt = Wt * lambda.tail(rank).cwiseSqrt().cwiseInverse().asDiagonal();
  } else {
    // J^T J = V L V^T: J^+ J = V_r V_r^T.
    Wt = Ur;
  }
  N.noalias() -= Wt * Wt.transpose();
  return rank;
}

}  // namespace pb::wblc
