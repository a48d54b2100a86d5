// Hierarchical IK (eqs. 3-4) on random Jacobians: strict priorities.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "pushbench/wblc/kinematic_wbc.hpp"

using namespace pb::wblc;

namespace {
// Tasks of the given dimensions with random Jacobians and targets.
std::vector<TaskState> randomTasks(const std::vector<int>& dims, int nv) {
  std::vector<TaskState> tasks(dims.size());
  for (std::size_t i = 0; i < dims.size(); ++i) {
    TaskState& t = tasks[i];
    t.resize(dims[i], nv);
    t.J.setRandom();
    t.Jdot_v.setRandom();
    t.error.setRandom();
    t.xd_ref.setRandom();
    t.xdd_cmd.setRandom();
  }
  return tasks;
}
}  // namespace

TEST(KinematicWbc, PrioritiesHold) {
  std::srand(11);
  const int nv = 16;
  Eigen::MatrixXd Jc = Eigen::MatrixXd::Random(8, nv);
  // The 6-row last task is over-constrained with the rest: only partly achievable.
  const std::vector<TaskState> tasks = randomTasks({3, 3, 6}, nv);
  KinematicWbc k;
  k.resize(nv, 8, {3, 3, 6});
  k.solve(Jc, tasks, 1e-3);
  // Contact null space first: the contacts do not move.
  EXPECT_LT((Jc * k.dq).norm(), 1e-9);
  EXPECT_LT((Jc * k.qd_des).norm(), 1e-9);
  EXPECT_LT((Jc * k.qdd_des).norm(), 1e-9);
  // Tasks 1 and 2 (3 + 3 rows in the 8-dim contact null space) are met exactly.
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT((tasks[i].J * k.dq - tasks[i].error).norm(), 1e-9) << i;
    EXPECT_LT((tasks[i].J * k.qd_des - tasks[i].xd_ref).norm(), 1e-9) << i;
    EXPECT_LT((tasks[i].J * k.qdd_des - (tasks[i].xdd_cmd - tasks[i].Jdot_v)).norm(), 1e-9) << i;
  }
  // Task 3 gets the least-squares best in the remaining 2-dim null space:
  // its residual is orthogonal to J3 N2 (normal equations).
  Eigen::MatrixXd N = Eigen::MatrixXd::Identity(nv, nv) - Jc.completeOrthogonalDecomposition().pseudoInverse() * Jc;
  for (int i = 0; i < 2; ++i) {
    Eigen::MatrixXd JN = tasks[i].J * N;
    N -= JN.completeOrthogonalDecomposition().pseudoInverse() * JN;
  }
  const Eigen::MatrixXd J3N = tasks[2].J * N;
  const Eigen::VectorXd r = tasks[2].error - tasks[2].J * k.dq;
  EXPECT_LT((J3N.transpose() * r).norm(), 1e-8);
  EXPECT_GT(r.norm(), 1e-3);  // really over-constrained
}

TEST(KinematicWbc, WithoutContactsAndFeasibleTasksEverythingIsExact) {
  std::srand(5);
  const int nv = 10;
  const std::vector<TaskState> tasks = randomTasks({4, 5}, nv);
  KinematicWbc k;
  k.resize(nv, 0, {4, 5});
  k.solve(Eigen::MatrixXd::Zero(0, nv), tasks, 1e-3);
  for (const auto& t : tasks) EXPECT_LT((t.J * k.dq - t.error).norm(), 1e-9);
}

TEST(KinematicWbc, ATaskInTheSpanOfThoseAboveChangesNothing) {
  // Contacts (8) + two 4-row tasks use all 16 DoF; a third task then has J N ~ rounding noise, rank 0,
  // and must leave dq, qd^d, qdd^d exactly as they are without it, whatever its targets.
  std::srand(13);
  const int nv = 16;
  const Eigen::MatrixXd Jc = Eigen::MatrixXd::Random(8, nv);
  const std::vector<TaskState> tasks = randomTasks({4, 4, 5}, nv);
  KinematicWbc two, three;
  two.resize(nv, 8, {4, 4});
  three.resize(nv, 8, {4, 4, 5});
  const std::vector<TaskState> first_two(tasks.begin(), tasks.begin() + 2);
  two.solve(Jc, first_two, 1e-3);
  three.solve(Jc, tasks, 1e-3);
  EXPECT_TRUE(three.dq == two.dq);
  EXPECT_TRUE(three.qd_des == two.qd_des);
  EXPECT_TRUE(three.qdd_des == two.qdd_des);
  // Sanity: the same task placed first is not ignored.
  KinematicWbc first;
  first.resize(nv, 8, {5});
  first.solve(Jc, std::vector<TaskState>(tasks.begin() + 2, tasks.end()), 1e-3);
  EXPECT_LT((tasks[2].J * first.dq - tasks[2].error).norm(), 1e-9);
}
