// PseudoInverse against the Moore-Penrose conditions and Eigen's Jacobi SVD.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "pushbench/wblc/pseudo_inverse.hpp"

using pb::wblc::PseudoInverse;

namespace {
Eigen::MatrixXd svdPinv(const Eigen::MatrixXd& J, double thr) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
  Eigen::VectorXd s = svd.singularValues();
  for (int i = 0; i < s.size(); ++i) s[i] = s[i] > thr ? 1.0 / s[i] : 0.0;
  return svd.matrixV() * s.asDiagonal() * svd.matrixU().transpose();
}
}  // namespace

TEST(PseudoInverse, MatchesSvdAndPenroseConditions) {
  std::srand(3);
  for (int rows : {3, 6, 12, 16, 20}) {
    for (int rank_def : {0, 2}) {
      const int cols = 16;
      Eigen::MatrixXd J = Eigen::MatrixXd::Random(rows, cols);
      if (rank_def && rows > 2) J.row(1) = 0.3 * J.row(0) - 2.0 * J.row(rows - 1);  // rank loss
      PseudoInverse p(rows, cols);
      Eigen::MatrixXd X(cols, rows);
      p.compute(J, 1e-3, X);
      const Eigen::MatrixXd ref = svdPinv(J, 1e-3);
      EXPECT_LT((X - ref).norm(), 1e-9) << rows << "x" << cols;
      EXPECT_LT((J * X * J - J).norm(), 1e-9);
      EXPECT_LT((X * J * X - X).norm(), 1e-9);
      EXPECT_LT(((J * X).transpose() - J * X).norm(), 1e-9);
      EXPECT_LT(((X * J).transpose() - X * J).norm(), 1e-9);
    }
  }
}

TEST(PseudoInverse, ThresholdZeroesSmallSingularValues) {
  // J = U diag(1, 5e-4) V^T: the second direction is below 1e-3 and is dropped.
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(2, 4);
  J(0, 0) = 1.0;
  J(1, 1) = 5e-4;
  PseudoInverse p(2, 4);
  Eigen::MatrixXd X(4, 2);
  EXPECT_EQ(p.compute(J, 1e-3, X), 1);
  EXPECT_NEAR(X(0, 0), 1.0, 1e-12);
  EXPECT_NEAR(X(1, 1), 0.0, 1e-12);
  J(1, 1) = 2e-3;  // kept
  EXPECT_EQ(p.compute(J, 1e-3, X), 2);
  EXPECT_NEAR(X(1, 1), 500.0, 1e-6);
}
