// QP through NLopt LD_SLSQP (C API: no exceptions cross our interface).
#include "pushbench/qp/nlopt_slsqp.hpp"

#include <nlopt.h>

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <vector>

#include "validate.hpp"

namespace pb::qp {

namespace {

// SLSQP works in y = L'x (H = L L'): the objective becomes 1/2 y'y + c~'y
// with c~ = L^-1 c, and SLSQP's initial quasi-Newton matrix (the identity) is
// then the exact Hessian, so it converges in a few iterations to full
// precision instead of stalling on a poorly scaled BFGS model. The
// constraints keep their values: A~ = A L^-T.
struct Transformed {
  Eigen::VectorXd c;
  Eigen::MatrixXd A_eq, A_in;
  Eigen::VectorXd b_eq, b_in;
};

double objective(unsigned n, const double* y, double* grad, void* data) {
  const auto& t = *static_cast<const Transformed*>(data);
  Eigen::Map<const Eigen::VectorXd> yv(y, n);
  if (grad) Eigen::Map<Eigen::VectorXd>(grad, n) = yv + t.c;
  return 0.5 * yv.squaredNorm() + t.c.dot(yv);
}

// NLopt: result_i(x) = 0; grad is row-major [m x n].
void equalities(unsigned m, double* result, unsigned n, const double* x, double* grad,
                void* data) {
  const auto& p = *static_cast<const Transformed*>(data);
  Eigen::Map<const Eigen::VectorXd> xv(x, n);
  Eigen::Map<Eigen::VectorXd>(result, m) = p.A_eq * xv - p.b_eq;
  if (grad)
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(grad, m,
                                                                                       n) = p.A_eq;
}

// NLopt: result_i(x) <= 0, i.e. b_in - A_in x <= 0.
void inequalities(unsigned m, double* result, unsigned n, const double* x, double* grad,
                  void* data) {
  const auto& p = *static_cast<const Transformed*>(data);
  Eigen::Map<const Eigen::VectorXd> xv(x, n);
  Eigen::Map<Eigen::VectorXd>(result, m) = p.b_in - p.A_in * xv;
  if (grad)
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(grad, m,
                                                                                       n) = -p.A_in;
}

struct OptGuard {
  nlopt_opt opt;
  ~OptGuard() {
    if (opt) nlopt_destroy(opt);
  }
};

// The problem in y = L'x (see Transformed).
Transformed transformed(const Problem& p, const Eigen::LLT<Eigen::MatrixXd>& llt) {
  const int n = p.n();
  Transformed cb;
  const auto L = llt.matrixL();
  cb.c = L.solve(p.c);
  // No rows, no solve: Eigen's triangular solve takes a reference to element (0, 0)
  // of an empty right-hand side (undefined behaviour).
  cb.A_eq = p.b_eq.size() > 0 ? Eigen::MatrixXd(L.solve(p.A_eq.transpose()).transpose()) : Eigen::MatrixXd(0, n);
  cb.A_in = p.b_in.size() > 0 ? Eigen::MatrixXd(L.solve(p.A_in.transpose()).transpose()) : Eigen::MatrixXd(0, n);
  cb.b_eq = p.b_eq;
  cb.b_in = p.b_in;
  return cb;
}

// The objective and the constraints of `cb` on `opt`, with their tolerances and the evaluation budget.
void configure(nlopt_opt opt, Transformed& cb, const NloptSlsqpSolver& s) {
  const int m_eq = static_cast<int>(cb.b_eq.size());
  const int m_in = static_cast<int>(cb.b_in.size());
  nlopt_set_min_objective(opt, objective, &cb);
  nlopt_set_xtol_rel(opt, s.xtol_rel);
  nlopt_set_ftol_rel(opt, s.ftol_rel);
  nlopt_set_maxeval(opt, s.max_iterations > 0 ? s.max_iterations : 20000);
  if (m_eq > 0) {
    const std::vector<double> tol(m_eq, s.constraint_tol);
    nlopt_add_equality_mconstraint(opt, m_eq, equalities, &cb, tol.data());
  }
  if (m_in > 0) {
    const std::vector<double> tol(m_in, s.constraint_tol);
    nlopt_add_inequality_mconstraint(opt, m_in, inequalities, &cb, tol.data());
  }
}

// The largest constraint violation at x, each row scaled by 1 + |b_i|.
double violation(const Problem& p, const Eigen::VectorXd& x) {
  const Eigen::VectorXd r_eq = p.A_eq * x - p.b_eq;
  const Eigen::VectorXd s_in = p.A_in * x - p.b_in;
  double v = 0.0;
  for (int i = 0; i < r_eq.size(); ++i) v = std::max(v, std::abs(r_eq[i]) / (1.0 + std::abs(p.b_eq[i])));
  for (int i = 0; i < s_in.size(); ++i) v = std::max(v, -s_in[i] / (1.0 + std::abs(p.b_in[i])));
  return v;
}

// Multipliers: least squares on H x + c = [A_eq; A_act]' [l_eq; l_act], the active set
// being the inequalities with slack <= active_tol (1 + |b_i|).
void setMultipliers(const Problem& p, const Eigen::MatrixXd& Hs, const Eigen::VectorXd& x, double active_tol,
                    Result& result) {
  const int n = p.n();
  const int m_eq = static_cast<int>(p.b_eq.size());
  const int m_in = static_cast<int>(p.b_in.size());
  const Eigen::VectorXd s_in = p.A_in * x - p.b_in;
  std::vector<int> act;
  for (int i = 0; i < m_in; ++i)
    if (s_in[i] <= active_tol * (1.0 + std::abs(p.b_in[i]))) act.push_back(i);
  const int na = static_cast<int>(act.size());
  Eigen::MatrixXd N(n, m_eq + na);
  if (m_eq > 0) N.leftCols(m_eq) = p.A_eq.transpose();
  for (int j = 0; j < na; ++j) N.col(m_eq + j) = p.A_in.row(act[j]).transpose();
  const Eigen::VectorXd g = Hs * x + p.c;
  if (m_eq + na > 0) {
    const Eigen::VectorXd lambda = N.completeOrthogonalDecomposition().solve(g);
    if (lambda.allFinite()) {
      result.multipliers_eq = lambda.head(m_eq);
      for (int j = 0; j < na; ++j) {
        result.active[act[j]] = 1;
        result.multipliers_in[act[j]] = lambda[m_eq + j];
      }
    }
  }
}

// NLopt's ending, judged with the feasibility of its point.
Status statusOf(nlopt_result code, bool feasible) {
  if (!feasible) return Status::Infeasible;
  switch (code) {
    case NLOPT_SUCCESS:
    case NLOPT_STOPVAL_REACHED:
    case NLOPT_FTOL_REACHED:
    case NLOPT_XTOL_REACHED:
    case NLOPT_ROUNDOFF_LIMITED:  // converged as far as double allows
      return Status::Optimal;
    case NLOPT_MAXEVAL_REACHED:
    case NLOPT_MAXTIME_REACHED:
      return Status::MaxIterations;
    default:
      return Status::NumericalError;
  }
}

}  // namespace

void NloptSlsqpSolver::resize(int n, int, int) { Hs_.setZero(n, n); }

Status NloptSlsqpSolver::solve(const Problem& p, Result& result) {
  detail::sizeResultFor(p, result);
  if (!detail::validProblem(p)) return result.status = Status::InvalidInput;
  const int n = p.n();
  Hs_ = 0.5 * (p.H + p.H.transpose());
  if (n == 0) {
    const bool ok = (p.b_eq.array() == 0.0).all() && (p.b_in.array() <= 0.0).all();
    return result.status = ok ? Status::Optimal : Status::Infeasible;
  }
  const double max_diag = Hs_.diagonal().maxCoeff();
  const Eigen::LLT<Eigen::MatrixXd> llt(Hs_);
  const bool pd = max_diag > 0.0 && llt.info() == Eigen::Success &&
                  llt.matrixLLT().diagonal().minCoeff() > std::sqrt(pd_tol * max_diag);
  if (!pd) return result.status = Status::NotConvex;

  Transformed cb = transformed(p, llt);
  OptGuard guard{nlopt_create(NLOPT_LD_SLSQP, static_cast<unsigned>(n))};
  if (!guard.opt) return result.status = Status::NumericalError;
  configure(guard.opt, cb, *this);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(n);
  double f = 0.0;
  const nlopt_result code = nlopt_optimize(guard.opt, y.data(), &f);
  last_nlopt_code = static_cast<int>(code);
  result.iterations = nlopt_get_numevals(guard.opt);
  if (!y.allFinite()) return result.status = Status::NumericalError;
  const Eigen::VectorXd x = llt.matrixU().solve(y);  // x = L^-T y
  if (!x.allFinite()) return result.status = Status::NumericalError;
  result.x = x;
  result.objective = 0.5 * x.dot(Hs_ * x) + p.c.dot(x);
  const bool feasible = violation(p, x) <= feasibility_tol;
  setMultipliers(p, Hs_, x, active_tol, result);
  return result.status = statusOf(code, feasible);
}

}  // namespace pb::qp
