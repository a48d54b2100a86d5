// Dense convex quadratic programs for the whole-body controller.
//
//   minimize    1/2 x' H x + c' x
//   subject to  A_eq x  = b_eq          (m_eq rows)
//               A_in x >= b_in          (m_in rows)
//
// H must be symmetric positive definite (the WBLC QP is: its cost is a
// positive diagonal). A solver is sized once with resize(); solve() then does
// not allocate. Bad input never yields NaN: it returns a status.
//
// Multiplier convention (both backends): at the solution
//   H x + c = A_eq' multipliers_eq + A_in' multipliers_in,  multipliers_in >= 0.
// See docs/qp.md. Concrete backends: goldfarb_idnani.hpp, nlopt_slsqp.hpp.
#pragma once

#include <Eigen/Core>
#include <iosfwd>
#include <memory>
#include <stdexcept>
#include <string>

namespace pb::qp {

enum class Status {
  Optimal = 0,
  Infeasible = 1,      // constraints cannot be satisfied (primal infeasible)
  NotConvex = 2,       // H not positive definite
  MaxIterations = 3,   // iteration cap reached before optimality
  InvalidInput = 4,    // wrong sizes or non-finite data
  NumericalError = 5,  // solver broke down (e.g. dependent equalities)
};
const char* toString(Status s);

struct Problem {
  Eigen::MatrixXd H;     // [n x n]
  Eigen::VectorXd c;     // [n]
  Eigen::MatrixXd A_eq;  // [m_eq x n]
  Eigen::VectorXd b_eq;  // [m_eq]
  Eigen::MatrixXd A_in;  // [m_in x n]
  Eigen::VectorXd b_in;  // [m_in]

  void resize(int n, int m_eq, int m_in);  // zero-filled
  int n() const { return static_cast<int>(c.size()); }
};

struct Result {
  Status status = Status::InvalidInput;
  Eigen::VectorXd x;             // [n] solution (last iterate if not Optimal; never NaN)
  double objective = 0.0;        // 1/2 x'Hx + c'x
  int iterations = 0;
  Eigen::VectorXi active;        // [m_in] 1 where inequality i is active at the solution
  Eigen::VectorXd multipliers_in;  // [m_in] Lagrange multipliers (>= 0) of the inequalities
  Eigen::VectorXd multipliers_eq;  // [m_eq] Lagrange multipliers of the equalities (any sign)

  void resize(int n, int m_eq, int m_in);  // zero-filled, status InvalidInput
};

class Solver {
 public:
  virtual ~Solver() = default;
  virtual const char* name() const = 0;
  // Preallocate for problems of this size. Called again if sizes change.
  virtual void resize(int n, int m_eq, int m_in) = 0;
  // Solve; `result` must have been sized by resize() (or is resized here).
  virtual Status solve(const Problem& problem, Result& result) = 0;
  int max_iterations = 0;  // 0 = solver default
};

// "goldfarb_idnani" (default, dense dual active set) or "nlopt_slsqp".
// Throws std::invalid_argument naming the unknown backend.
std::unique_ptr<Solver> makeSolver(const std::string& backend);

// Thrown by loadProblem/saveProblem; what() is "FILE: PLACE: PROBLEM" on one line.
class QpError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Plain-text problem files ("*.qp", format in docs/qp.md), exact round trip
// (%.17g). Used to replay QPs recorded from WBLC runs in test/qp/data/.
void saveProblem(const std::string& path, const Problem& problem);
Problem loadProblem(const std::string& path);
void writeProblem(std::ostream& out, const Problem& problem);
// `source` names the stream in error messages.
Problem readProblem(std::istream& in, const std::string& source);

}  // namespace pb::qp
