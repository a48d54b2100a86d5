// Problem/Result sizing, status names, input validation and the backend factory.
#include <stdexcept>

#include "pushbench/qp/goldfarb_idnani.hpp"
#include "pushbench/qp/nlopt_slsqp.hpp"
#include "pushbench/qp/qp.hpp"
#include "validate.hpp"

namespace pb::qp {

void Problem::resize(int n, int m_eq, int m_in) {
  if (n < 0 || m_eq < 0 || m_in < 0)
    throw std::invalid_argument("problem.cpp: Problem::resize: negative problem size");
  H.setZero(n, n);
  c.setZero(n);
  A_eq.setZero(m_eq, n);
  b_eq.setZero(m_eq);
  A_in.setZero(m_in, n);
  b_in.setZero(m_in);
}

void Result::resize(int n, int m_eq, int m_in) {
  if (n < 0 || m_eq < 0 || m_in < 0)
    throw std::invalid_argument("problem.cpp: Result::resize: negative problem size");
  status = Status::InvalidInput;
  x.setZero(n);
  objective = 0.0;
  iterations = 0;
  active.setZero(m_in);
  multipliers_in.setZero(m_in);
  multipliers_eq.setZero(m_eq);
}

const char* toString(Status s) {
  switch (s) {
    case Status::Optimal: return "optimal";
    case Status::Infeasible: return "infeasible";
    case Status::NotConvex: return "not_convex";
    case Status::MaxIterations: return "max_iterations";
    case Status::InvalidInput: return "invalid_input";
    case Status::NumericalError: return "numerical_error";
  }
  return "unknown";
}

std::unique_ptr<Solver> makeSolver(const std::string& backend) {
  if (backend == "goldfarb_idnani") return std::make_unique<GoldfarbIdnaniSolver>();
  if (backend == "nlopt_slsqp") return std::make_unique<NloptSlsqpSolver>();
  throw std::invalid_argument("problem.cpp: makeSolver: unknown QP backend '" + backend +
                              "' (known: goldfarb_idnani, nlopt_slsqp)");
}

namespace detail {

bool validProblem(const Problem& p) {
  const Eigen::Index n = p.c.size();
  const auto rowsOk = [n](const Eigen::MatrixXd& A, const Eigen::VectorXd& b) {
    return A.rows() == b.size() && (A.cols() == n || A.rows() == 0);
  };
  if (p.H.rows() != n || p.H.cols() != n) return false;
  if (!rowsOk(p.A_eq, p.b_eq) || !rowsOk(p.A_in, p.b_in)) return false;
  // 0 * v is 0 for finite v and NaN for Inf/NaN; the sum is a vectorized
  // reduction (allFinite() is not), and one NaN makes it NaN.
  const auto finite = [](const auto& M) { return M.size() == 0 || (M.array() * 0.0).sum() == 0.0; };
  return finite(p.H) && finite(p.c) && finite(p.A_eq) && finite(p.b_eq) && finite(p.A_in) &&
         finite(p.b_in);
}

void sizeResultFor(const Problem& p, Result& result) {
  result.resize(static_cast<int>(p.c.size()), static_cast<int>(p.b_eq.size()),
                static_cast<int>(p.b_in.size()));
}

}  // namespace detail
}  // namespace pb::qp
