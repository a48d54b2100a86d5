// Goldfarb-Idnani dual active-set method; notation of the 1983 paper:
// N = active normals, J = L^-T Q, z = J2 J2' n_p (primal step direction),
// r = R^-1 J1' n_p (dual step direction), u = multipliers of the active set.
#include "pushbench/qp/goldfarb_idnani.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "validate.hpp"

namespace pb::qp {

namespace {

// [a b] <- [a b] [c -s; s c] on rows i0..n-1: the rotation applied to two
// columns of J (rows above i0 are zero in both).
inline void rotateColumns(double* __restrict a, double* __restrict b, int i0, int n, double c,
                          double s) {
  for (int i = i0; i < n; ++i) {
    const double ai = a[i], bi = b[i];
    a[i] = c * ai + s * bi;
    b[i] = c * bi - s * ai;
  }
}

inline double dot(const double* a, const double* b, int n) {
  return Eigen::Map<const Eigen::VectorXd>(a, n).dot(Eigen::Map<const Eigen::VectorXd>(b, n));
}

}  // namespace

void GoldfarbIdnaniSolver::resize(int n, int m_eq, int m_in) {
  if (n < 0 || m_eq < 0 || m_in < 0)
    throw std::invalid_argument("goldfarb_idnani.cpp: resize: negative problem size");
  n_ = n;
  m_eq_ = m_eq;
  m_in_ = m_in;
  J_.setZero(n, n);
  R_.setZero(n, n);
  np_.setZero(n);
  Dt_.setZero(m_eq, n);
  x_.setZero(n);
  d_.setZero(n);
  z_.setZero(n);
  r_.setZero(n);
  u_.setZero(n);
  Hx_.setZero(n);
  s_.setZero(m_in);
  row_norm_.setZero(m_in);
  active_.setZero(n);
  in_active_.setZero(m_in);
  first_row_.setZero(n);
}

bool GoldfarbIdnaniSolver::factorize(const Eigen::MatrixXd& H) {
  const int n = n_;
  double max_diag = 0.0;
  bool diagonal = true;
  for (int j = 0; j < n; ++j) {
    max_diag = std::max(max_diag, H(j, j));
    for (int i = 0; i < n; ++i)
      if (i != j && H(i, j) != 0.0) diagonal = false;
  }
  if (n == 0) return true;
  if (!(max_diag > 0.0)) return false;
  const double min_pivot = pd_tol * max_diag;

  J_.setZero();
  for (int j = 0; j < n; ++j) first_row_[j] = j;  // J is lower triangular
  if (diagonal) {  // the WBLC cost: L^-T is diagonal
    for (int i = 0; i < n; ++i) {
      if (!(H(i, i) > min_pivot)) return false;
      J_(i, i) = 1.0 / std::sqrt(H(i, i));
    }
    return true;
  }

  // J must satisfy J J' = H^-1. We take it lower triangular (like the diagonal
  // case): the bottom-up rotations of the adds then fill J only one band per
  // constraint, which first_row_ exploits. With P the reversal permutation,
  // P H P = L L' gives H = (P L P)(P L P)' and J = P L^-T P, lower triangular.
  // Left-looking Cholesky of P (H + H')/2 P into the lower triangle of R_ (scratch).
  Eigen::MatrixXd& L = R_;
  for (int j = 0; j < n; ++j)
    for (int i = j; i < n; ++i)
      L(i, j) = 0.5 * (H(n - 1 - i, n - 1 - j) + H(n - 1 - j, n - 1 - i));
  for (int j = 0; j < n; ++j) {
    double* lj = L.col(j).data();
    for (int k = 0; k < j; ++k) {
      const double ljk = L(j, k);
      if (ljk == 0.0) continue;
      const double* lk = L.col(k).data();
      for (int i = j; i < n; ++i) lj[i] -= lk[i] * ljk;
    }
    if (!(lj[j] > min_pivot)) return false;
    const double pivot = std::sqrt(lj[j]);
    lj[j] = pivot;
    const double inv = 1.0 / pivot;
    for (int i = j + 1; i < n; ++i) lj[i] *= inv;
  }
  // Column j of L^-1 (forward substitution on e_j) is row j of L^-T.
  double* w = z_.data();
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) w[i] = (i == j) ? 1.0 : 0.0;
    for (int k = j; k < n; ++k) {
      const double* lk = L.col(k).data();
      w[k] /= lk[k];
      const double wk = w[k];
      if (wk == 0.0) continue;
      for (int i = k + 1; i < n; ++i) w[i] -= wk * lk[i];
    }
    for (int k = j; k < n; ++k) J_(n - 1 - j, n - 1 - k) = w[k];
  }
  L.setZero();
  return true;
}

double GoldfarbIdnaniSolver::projectNewConstraint(const double* np, int q) {
  const int n = n_;
  for (int j = 0; j < n; ++j) {
    const int i0 = first_row_[j];
    d_[j] = dot(J_.col(j).data() + i0, np + i0, n - i0);
  }
  return rotateD(q, m_eq_);
}

double GoldfarbIdnaniSolver::rotateD(int q, int eq_from) {
  const int n = n_;
  const int m_rest = m_eq_ - eq_from;  // rows of Dt_ rotated along with J
  // Zero d(q+1..n-1) bottom-up with rotations of (j-1, j); rotating
  // J2 = J(:, q..) keeps J2 J2' (= H_A) unchanged, so doing it before knowing
  // whether p is added is harmless. The value carried into rotation j is
  // +-|d(j..)|, so all rotation parameters follow from suffix sums of squares
  // up front (no sqrt/div dependency chain between rotations); d is scaled by
  // its largest entry first so the squares cannot overflow.
  if (q >= n) return 0.0;
  double scale = 0.0;
  for (int j = q; j < n; ++j) scale = std::max(scale, std::abs(d_[j]));
  if (scale == 0.0) return 0.0;
  const double inv_scale = 1.0 / scale;
  double* norm = z_.data();  // norm[j] = |d(j..n-1)| / scale
  double sum = 0.0;
  for (int j = n - 1; j >= q; --j) {
    const double t = d_[j] * inv_scale;
    sum += t * t;
    norm[j] = sum;
  }
  for (int j = q; j < n; ++j) norm[j] = std::sqrt(norm[j]);
  for (int j = n - 1; j > q; --j) {
    // Carried value: d(j) itself while everything below it is zero.
    const double b = (j == n - 1 || norm[j + 1] == 0.0) ? d_[j] * inv_scale : norm[j];
    if (b == 0.0) continue;
    const double inv_h = 1.0 / norm[j - 1];
    const double c = d_[j - 1] * inv_scale * inv_h, s = b * inv_h;
    const int i0 = std::min(first_row_[j - 1], first_row_[j]);
    first_row_[j - 1] = first_row_[j] = i0;
    rotateColumns(J_.col(j - 1).data(), J_.col(j).data(), i0, n, c, s);
    if (m_rest > 0)
      rotateColumns(Dt_.col(j - 1).data() + eq_from, Dt_.col(j).data() + eq_from, 0, m_rest, c, s);
  }
  const double dq = (q == n - 1 || norm[q + 1] == 0.0) ? d_[q] : scale * norm[q];
  d_[q] = dq;
  for (int j = q + 1; j < n; ++j) d_[j] = 0.0;
  return dq;
}

void GoldfarbIdnaniSolver::backSolveR(int q) {
  double* __restrict r = r_.data();
  const double* __restrict d = d_.data();
  for (int j = 0; j < q; ++j) r[j] = d[j];
  for (int j = q - 1; j >= 0; --j) {
    const double* __restrict rj = R_.col(j).data();
    r[j] /= rj[j];
    const double v = r[j];
    for (int i = 0; i < j; ++i) r[i] -= v * rj[i];
  }
}

void GoldfarbIdnaniSolver::addConstraint(int q) {
  double* rq = R_.col(q).data();
  for (int i = 0; i <= q; ++i) rq[i] = d_[i];
}

void GoldfarbIdnaniSolver::dropConstraint(int k, int q) {
  // Delete column k of R; columns k..q-2 then carry one subdiagonal entry,
  // removed by rotating rows (j, j+1) of R and columns (j, j+1) of J.
  for (int j = k; j < q - 1; ++j) {
    double* dst = R_.col(j).data();
    const double* src = R_.col(j + 1).data();
    for (int i = 0; i <= j + 1; ++i) dst[i] = src[i];
    active_[j] = active_[j + 1];
    u_[j] = u_[j + 1];
  }
  for (int i = 0; i < n_; ++i) R_(i, q - 1) = 0.0;
  for (int j = k; j < q - 1; ++j) {
    const double a = R_(j, j), b = R_(j + 1, j);
    if (b == 0.0) continue;
    const double h = std::sqrt(a * a + b * b);
    const double c = a / h, s = b / h;
    R_(j, j) = h;
    R_(j + 1, j) = 0.0;
    for (int l = j + 1; l < q - 1; ++l) {
      const double ra = R_(j, l), rb = R_(j + 1, l);
      R_(j, l) = c * ra + s * rb;
      R_(j + 1, l) = c * rb - s * ra;
    }
    const int i0 = std::min(first_row_[j], first_row_[j + 1]);
    first_row_[j] = first_row_[j + 1] = i0;
    rotateColumns(J_.col(j).data(), J_.col(j + 1).data(), i0, n_, c, s);
  }
}

void GoldfarbIdnaniSolver::finish(const Problem& p, Result& result, Status status, int q,
                                  int iterations) {
  result.status = status;
  result.iterations = iterations;
  result.active.setZero();
  result.multipliers_in.setZero();
  result.multipliers_eq.setZero();
  if (!x_.allFinite() || !u_.head(q).allFinite()) {  // overflow in a near-dependent step
    result.status = Status::NumericalError;
    x_.setZero();
    q = 0;
  }
  if (status == Status::NotConvex) x_.setZero();
  result.x = x_;
  Hx_.noalias() = p.H * x_;
  result.objective = 0.5 * x_.dot(Hx_) + p.c.dot(x_);
  for (int j = 0; j < q; ++j) {
    const int id = active_[j];
    if (id < m_eq_) {
      result.multipliers_eq[id] = u_[j];
    } else {
      result.active[id - m_eq_] = 1;
      result.multipliers_in[id - m_eq_] = u_[j];
    }
  }
}

Status GoldfarbIdnaniSolver::solve(const Problem& p, Result& result) {
  if (!detail::validProblem(p)) {
    detail::sizeResultFor(p, result);
    result.status = Status::InvalidInput;
    return result.status;
  }
  const int n = p.n();
  const int m_eq = static_cast<int>(p.b_eq.size());
  const int m_in = static_cast<int>(p.b_in.size());
  if (n != n_ || m_eq != m_eq_ || m_in != m_in_) resize(n, m_eq, m_in);
  if (result.x.size() != n || result.active.size() != m_in ||
      result.multipliers_in.size() != m_in || result.multipliers_eq.size() != m_eq)
    result.resize(n, m_eq, m_in);

  const int max_iter = max_iterations > 0 ? max_iterations : 10 * (n + m_eq + m_in) + 100;
  in_active_.setZero();
  R_.setZero();
  int q = 0, iterations = 0;
  drops_ = 0;
  x_.setZero();

  if (!factorize(p.H)) {
    finish(p, result, Status::NotConvex, 0, 0);
    return result.status;
  }

  // Unconstrained minimum x = -H^-1 c = -J J' c.
  d_.noalias() = J_.transpose() * p.c;
  x_.noalias() = -J_ * d_;

  // Equalities first: full steps, their multipliers may take any sign and no
  // inequality is active yet, so no dual step-length limit applies. Row i of
  // Dt = A_eq J is J'a_i; the rotations of each add are applied to the rows of
  // the equalities still to come, which replaces recomputing J'a_i.
  if (m_eq > 0) {
    for (int j = 0; j < n; ++j) {
      const int i0 = first_row_[j];
      if (i0 == n - 1 || J_.col(j).tail(n - i0 - 1).isZero(0.0))
        Dt_.col(j) = p.A_eq.col(j) * J_(j, j);  // diagonal J: a column scaling
      else
        Dt_.col(j).noalias() = p.A_eq.middleCols(i0, n - i0) * J_.col(j).tail(n - i0);
    }
  }
  for (int i = 0; i < m_eq; ++i) {
    for (int j = 0; j < n; ++j) d_[j] = Dt_(i, j);
    const double h = rotateD(q, i + 1);
    const double s = p.A_eq.row(i).dot(x_) - p.b_eq[i];
    const double dnorm = d_.norm();
    if (!(std::abs(h) > dependence_tol * dnorm)) {
      const double scale = std::abs(p.b_eq[i]) + p.A_eq.row(i).norm() * x_.norm();
      const bool consistent = std::abs(s) <= 1e3 * feasibility_tol * scale;
      if (consistent && skip_redundant_equalities) continue;
      finish(p, result, consistent ? Status::NumericalError : Status::Infeasible, q, iterations);
      return result.status;
    }
    backSolveR(q);
    const double t = -s / (h * h);
    x_ += (t * h) * J_.col(q);
    for (int j = 0; j < q; ++j) u_[j] -= t * r_[j];
    u_[q] = t;
    active_[q] = i;
    addConstraint(q);
    ++q;
    ++iterations;
  }
  const int q_eq = q;

  if (m_in > 0) row_norm_ = p.A_in.rowwise().norm();

  constexpr double inf = std::numeric_limits<double>::infinity();
  for (;;) {
    // Step 1: the most violated inequality (slack scaled by the row norm).
    s_.noalias() = p.A_in * x_;
    s_ -= p.b_in;
    const double xnorm = x_.norm();
    int ip = -1;
    double worst = 0.0;
    for (int i = 0; i < m_in; ++i) {
      if (in_active_[i]) continue;
      const double tol = feasibility_tol * (std::abs(p.b_in[i]) + row_norm_[i] * xnorm);
      if (!(s_[i] < -tol)) continue;
      if (row_norm_[i] == 0.0) {  // 0 >= b_i > 0
        finish(p, result, Status::Infeasible, q, iterations);
        return result.status;
      }
      const double v = s_[i] / row_norm_[i];
      if (v < worst) {
        worst = v;
        ip = i;
      }
    }
    if (ip < 0) {
      finish(p, result, Status::Optimal, q, iterations);
      return result.status;
    }

    np_ = p.A_in.row(ip).transpose();  // contiguous copy of the normal
    const double* np = np_.data();
    double sp = s_[ip];
    double up = 0.0;  // multiplier of the candidate p
    for (;;) {
      if (iterations >= max_iter) {
        finish(p, result, Status::MaxIterations, q, iterations);
        return result.status;
      }
      ++iterations;
      // Step 2(a): step directions.
      const double h = projectNewConstraint(np, q);
      backSolveR(q);
      // Step 2(b): dual step length t1, over active inequalities only.
      double t1 = inf;
      int k = -1;
      for (int j = q_eq; j < q; ++j) {
        if (r_[j] > 0.0) {
          const double ratio = u_[j] / r_[j];
          if (ratio < t1) {
            t1 = ratio;
            k = j;
          }
        }
      }
      const bool dependent = !(std::abs(h) > dependence_tol * d_.norm());
      if (dependent) {
        // Step 2(c)(i)-(ii): no primal step; infeasible unless a drop helps.
        if (k < 0) {
          finish(p, result, Status::Infeasible, q, iterations);
          return result.status;
        }
        for (int j = 0; j < q; ++j) u_[j] -= t1 * r_[j];
        up += t1;
        in_active_[active_[k] - m_eq] = 0;
        dropConstraint(k, q);
        --q;
        ++drops_;
        continue;
      }
      // Full step t2 makes p active.
      const double t2 = -sp / (h * h);
      const double t = std::min(t1, t2);
      x_ += (t * h) * J_.col(q);
      for (int j = 0; j < q; ++j) u_[j] -= t * r_[j];
      up += t;
      sp += t * h * h;
      if (t2 <= t1) {  // full step: add p, back to step 1
        addConstraint(q);
        active_[q] = m_eq + ip;
        u_[q] = up;
        in_active_[ip] = 1;
        ++q;
        break;
      }
      // Partial step: drop k, retry p.
      in_active_[active_[k] - m_eq] = 0;
      dropConstraint(k, q);
      --q;
      ++drops_;
    }
  }
}

}  // namespace pb::qp
