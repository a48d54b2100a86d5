// PseudoInverse against the Moore-Penrose conditions and Eigen's Jacobi SVD.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <limits>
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

TEST(PseudoInverse, NullSpaceProjectorIsIMinusPinvTimesJ) {
  std::srand(5);
  for (int rows : {3, 12, 16, 20}) {
    for (int rank_def : {0, 2}) {
      const int cols = 16;
      Eigen::MatrixXd J = Eigen::MatrixXd::Random(rows, cols);
      if (rank_def) J.row(1) = 0.3 * J.row(0) - 2.0 * J.row(rows - 1);
      PseudoInverse p(rows, cols);
      Eigen::MatrixXd N(cols, cols);
      const int rank = p.nullSpaceProjector(J, 1e-3, N);
      const Eigen::MatrixXd ref = Eigen::MatrixXd::Identity(cols, cols) - svdPinv(J, 1e-3) * J;
      EXPECT_LT((N - ref).norm(), 1e-9) << rows << "x" << cols;
      EXPECT_LT((N * N - N).norm(), 1e-9);              // a projector
      EXPECT_LT((N.transpose() - N).norm(), 1e-12);     // orthogonal
      EXPECT_LT((J * N).norm(), 1e-9);                  // onto the null space of J
      EXPECT_NEAR(N.trace(), cols - rank, 1e-9);        // of dimension n - rank
      EXPECT_EQ(rank, std::min(rows, cols) - (rank_def && rows <= cols ? 1 : 0));  // 20 x 16 stays full rank
    }
  }
}

TEST(PseudoInverse, RankZeroBelowAndNearTheThreshold) {
  // Trace of J J^T below threshold^2 / 2: rank 0 without a decomposition, J^+ = 0 and N = I exactly.
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(3, 5);
  J(0, 0) = 4e-4;
  J(1, 2) = 5e-4;  // trace 4.1e-7 < 5e-7
  PseudoInverse p(3, 5);
  Eigen::MatrixXd X = Eigen::MatrixXd::Constant(5, 3, 7.0), N(5, 5);
  EXPECT_EQ(p.compute(J, 1e-3, X), 0);
  EXPECT_EQ(X.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(p.nullSpaceProjector(J, 1e-3, N), 0);
  EXPECT_TRUE(N == Eigen::MatrixXd::Identity(5, 5));
  // Trace above threshold^2 / 2 but every singular value below the threshold: decomposed, still 0.
  J(2, 4) = 6e-4;  // trace 7.7e-7
  EXPECT_EQ(p.compute(J, 1e-3, X), 0);
  EXPECT_EQ(X.cwiseAbs().maxCoeff(), 0.0);
  // Many small singular values whose squares sum past threshold^2: each is judged alone.
  J(2, 4) = 9.9e-4;  // trace 1.39e-6 > 1e-6, all s_i < 1e-3
  EXPECT_EQ(p.compute(J, 1e-3, X), 0);
  J(2, 4) = 1.01e-3;  // one just above
  EXPECT_EQ(p.compute(J, 1e-3, X), 1);
  EXPECT_NEAR(X(4, 2), 1.0 / 1.01e-3, 1e-6);
  EXPECT_EQ(p.nullSpaceProjector(J, 1e-3, N), 1);
  EXPECT_NEAR(N(4, 4), 0.0, 1e-12);
  EXPECT_NEAR(N(0, 0), 1.0, 1e-12);
  // A NaN in J is not mistaken for rank 0: it reaches the output.
  J(0, 0) = std::numeric_limits<double>::quiet_NaN();
  p.compute(J, 1e-3, X);
  EXPECT_TRUE(X.hasNaN());
  p.nullSpaceProjector(J, 1e-3, N);
  EXPECT_TRUE(N.hasNaN());
}
