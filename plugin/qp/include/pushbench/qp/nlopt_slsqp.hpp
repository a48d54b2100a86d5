// The QP solved by NLopt's LD_SLSQP (Kraft's sequential least squares):
// objective with gradient, vector equality and inequality constraints with
// Jacobians. A general NLP method, hence slower than Goldfarb-Idnani; used as
// the independent reference in the tests and as a selectable backend.
// Allocates in solve(). SLSQP returns no multipliers: they are recovered by a
// least-squares fit of the stationarity condition on the constraints whose
// slack is below active_tol.
#pragma once

#include "pushbench/qp/qp.hpp"

namespace pb::qp {

class NloptSlsqpSolver final : public Solver {
 public:
  const char* name() const override { return "nlopt_slsqp"; }
  void resize(int n, int m_eq, int m_in) override;
  Status solve(const Problem& problem, Result& result) override;

  double xtol_rel = 1e-12;
  double ftol_rel = 1e-14;
  double constraint_tol = 1e-12;   // NLopt's per-constraint tolerance
  double feasibility_tol = 1e-7;   // violation above this afterwards -> Infeasible
  double active_tol = 1e-7;        // slack <= active_tol * (1 + |b_i|) -> active
  double pd_tol = 1e-13;           // as GoldfarbIdnaniSolver::pd_tol
  int last_nlopt_code = 0;         // nlopt_result of the last solve (diagnostics)

 private:
  Eigen::MatrixXd Hs_;  // (H + H')/2
};

}  // namespace pb::qp
