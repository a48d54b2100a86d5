#include "pushbench/wblc/pseudo_inverse.hpp"

#include <algorithm>

namespace pb::wblc {

void PseudoInverse::resize(int rows, int cols) {
  rows_ = rows;
  cols_ = cols;
  const int k = std::min(rows, cols);
  gram_.resize(k, k);
  tmp_.resize(k, k);
  scaled_.resize(k, k);
  tri_ = Eigen::Tridiagonalization<Eigen::MatrixXd>(k);
  Q_.resize(k, k);
  U_.resize(k, k);
  diag_.resize(k);
  subdiag_.resize(std::max(k - 1, 0));
  work_.resize(k);
  eig_ = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(k);
}

int PseudoInverse::compute(const Eigen::Ref<const Eigen::MatrixXd>& J, double threshold, Eigen::Ref<Eigen::MatrixXd> out) {
  if (J.rows() != rows_ || J.cols() != cols_) resize(static_cast<int>(J.rows()), static_cast<int>(J.cols()));
  const bool wide = rows_ <= cols_;
  if (wide)
    gram_.noalias() = J * J.transpose();
  else
    gram_.noalias() = J.transpose() * J;
  // gram = Q T Q^T, T = U_T diag(lambda) U_T^T, so gram = (Q U_T) diag(lambda) (Q U_T)^T.
  tri_.compute(gram_);
  diag_ = tri_.diagonal();
  subdiag_ = tri_.subDiagonal();
  tri_.matrixQ().evalTo(Q_, work_);
  eig_.computeFromTridiagonal(diag_, subdiag_, Eigen::ComputeEigenvectors);
  U_.noalias() = Q_ * eig_.eigenvectors();
  const auto& lambda = eig_.eigenvalues();
  const auto& U = U_;
  const double lam_min = threshold * threshold;
  int rank = 0;
  // scaled_ = U diag(1/lambda) (kept eigenpairs only); tmp_ = scaled_ U^T.
  for (int i = 0; i < gram_.rows(); ++i) {
    const double l = lambda[i];
    if (l > lam_min) {
      scaled_.col(i) = U.col(i) / l;
      ++rank;
    } else {
      scaled_.col(i).setZero();
    }
  }
  tmp_.noalias() = scaled_ * U.transpose();
  if (wide)
    out.noalias() = J.transpose() * tmp_;   // J^T (J J^T)^+
  else
    out.noalias() = tmp_ * J.transpose();   // (J^T J)^+ J^T
  return rank;
}

}  // namespace pb::wblc
