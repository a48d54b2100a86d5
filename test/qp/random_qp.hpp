// Generators of test/benchmark QPs whose feasibility (or solution) is known by
// construction. Shared by test_qp and bench_qp.
#pragma once

#include <Eigen/Core>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "pushbench/qp/qp.hpp"

namespace pb::qp::testing {

class Rng {
 public:
  explicit Rng(unsigned seed) : gen_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen_); }
  double normal() { return std::normal_distribution<double>(0.0, 1.0)(gen_); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(gen_); }
  Eigen::MatrixXd normal(int r, int c) {
    Eigen::MatrixXd M(r, c);
    for (int j = 0; j < c; ++j)
      for (int i = 0; i < r; ++i) M(i, j) = normal();
    return M;
  }
  Eigen::VectorXd normalVec(int n) { return normal(n, 1); }
  std::mt19937& gen() { return gen_; }

 private:
  std::mt19937 gen_;
};

// Random orthogonal matrix (QR of a Gaussian matrix).
inline Eigen::MatrixXd randomOrthogonal(int n, Rng& rng) {
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(rng.normal(n, n));
  return qr.householderQ() * Eigen::MatrixXd::Identity(n, n);
}

// Dense SPD matrix with eigenvalues log-uniform in [lo, hi].
inline Eigen::MatrixXd randomSpd(int n, double lo, double hi, Rng& rng) {
  const Eigen::MatrixXd Q = randomOrthogonal(n, rng);
  Eigen::VectorXd e(n);
  for (int i = 0; i < n; ++i) e[i] = std::exp(rng.uniform(std::log(lo), std::log(hi)));
  Eigen::MatrixXd H = Q * e.asDiagonal() * Q.transpose();
  return 0.5 * (H + H.transpose());
}

// Feasible by construction: x0 random, b_eq = A_eq x0, b_in = A_in x0 - slack
// (slack >= 0; up to a third of them zero, but fewer than n - m_eq so that x0
// is not a degenerate vertex). c random, large enough that the unconstrained
// minimum violates many constraints.
inline Problem randomFeasible(int n, int m_eq, int m_in, unsigned seed, bool diagonal_H = false) {
  Rng rng(seed);
  Problem p;
  p.resize(n, m_eq, m_in);
  if (diagonal_H) {
    for (int i = 0; i < n; ++i) p.H(i, i) = std::exp(rng.uniform(std::log(0.1), std::log(10.0)));
  } else {
    p.H = randomSpd(n, 0.1, 10.0, rng);
  }
  const Eigen::VectorXd x0 = rng.normalVec(n);
  p.c = 10.0 * rng.normalVec(n);
  p.A_eq = rng.normal(m_eq, n);
  p.b_eq = p.A_eq * x0;
  p.A_in = rng.normal(m_in, n);
  p.b_in = p.A_in * x0;
  int tight = 0;
  for (int i = 0; i < m_in; ++i) {
    if (rng.integer(0, 2) == 0 && tight < n - m_eq - 1)
      ++tight;
    else
      p.b_in[i] -= rng.uniform(0.01, 2.0);
  }
  return p;
}

// A QP whose unique KKT point is known: pick x*, an active set with strictly
// positive multipliers, inactive rows with slack in [0.1, 1], and set c so that
// H x* + c = A_eq' l_eq + A_in' l_in.
struct KnownQp {
  Problem p;
  Eigen::VectorXd x, l_eq, l_in;
  Eigen::VectorXi active;
};

inline KnownQp knownSolution(int n, int m_eq, int m_in, int n_active, unsigned seed) {
  Rng rng(seed);
  KnownQp k;
  Problem& p = k.p;
  p.resize(n, m_eq, m_in);
  p.H = randomSpd(n, 0.1, 10.0, rng);
  k.x = rng.normalVec(n);
  p.A_eq = rng.normal(m_eq, n);
  p.b_eq = p.A_eq * k.x;
  p.A_in = rng.normal(m_in, n);
  p.b_in = p.A_in * k.x;
  k.l_eq = rng.normalVec(m_eq);
  k.l_in.setZero(m_in);
  k.active.setZero(m_in);
  std::vector<int> idx(m_in);
  for (int i = 0; i < m_in; ++i) idx[i] = i;
  std::shuffle(idx.begin(), idx.end(), rng.gen());
  for (int j = 0; j < m_in; ++j) {
    const int i = idx[j];
    if (j < n_active) {
      k.active[i] = 1;
      k.l_in[i] = rng.uniform(0.5, 2.0);
    } else {
      p.b_in[i] -= rng.uniform(0.1, 1.0);
    }
  }
  p.c = -p.H * k.x + p.A_eq.transpose() * k.l_eq + p.A_in.transpose() * k.l_in;
  return k;
}

// Contact types of wblcLike().
enum class Contact { Point, Surface };

// A QP shaped like the WBLC dynamic level (paper eq. (5), docs/qp.md):
// x = [dqdd (ndof), F (nc), xcdd (nc)], diagonal cost, equalities = 6
// floating-base rows of the dynamics + contact accelerations, inequalities =
// contact wrench cones (point: 4-row pyramid + normal bounds, 6 rows; surface:
// Caron et al. 2015 16 rows + normal bounds, 18 rows) and torque limits. Random M, J_c, inputs;
// feasible by construction around a planned x0 with torque limits close to
// the planned torques so that some of them bind.
inline Problem wblcLike(int ndof, const std::vector<Contact>& contacts, unsigned seed) {
  Rng rng(seed);
  const double mu = 0.7, f_max = 1000.0, X = 0.135, Y = 0.08;
  int nc = 0, m_cone = 0;
  for (Contact c : contacts) {
    nc += c == Contact::Point ? 3 : 6;
    m_cone += c == Contact::Point ? 6 : 18;
  }
  const int na = ndof - 6;
  const int n = ndof + 2 * nc, m_eq = 6 + nc, m_in = m_cone + 2 * na;
  Problem p;
  p.resize(n, m_eq, m_in);

  // Cost: W_qdd = 10, W_F = 1 (normal 0.001), W_xcdd = 100 (Draco configuration).
  for (int i = 0; i < ndof; ++i) p.H(i, i) = 10.0;
  for (int i = 0; i < nc; ++i) p.H(ndof + i, ndof + i) = 1.0;
  for (int i = 0; i < nc; ++i) p.H(ndof + nc + i, ndof + nc + i) = 100.0;

  const Eigen::MatrixXd B = rng.normal(ndof, ndof);
  const Eigen::MatrixXd M = B * B.transpose() / ndof + Eigen::MatrixXd::Identity(ndof, ndof);
  const Eigen::MatrixXd Jc = rng.normal(nc, ndof);
  const Eigen::VectorXd qdd = rng.normalVec(ndof);
  const Eigen::VectorXd Jdqd = 0.1 * rng.normalVec(nc);

  // Planned, strictly admissible contact forces.
  Eigen::VectorXd F0(nc);
  int off = 0;
  for (Contact c : contacts) {
    const double fz = rng.uniform(100.0, 400.0);
    F0[off + 0] = rng.uniform(-0.3, 0.3) * mu * fz;
    F0[off + 1] = rng.uniform(-0.3, 0.3) * mu * fz;
    F0[off + 2] = fz;
    if (c == Contact::Surface) {
      F0[off + 3] = rng.uniform(-0.2, 0.2) * Y * fz;
      F0[off + 4] = rng.uniform(-0.2, 0.2) * X * fz;
      F0[off + 5] = rng.uniform(-0.05, 0.05) * mu * (X + Y) * fz;
      p.H(ndof + off + 2, ndof + off + 2) = 0.001;
      off += 6;
    } else {
      p.H(ndof + off + 2, ndof + off + 2) = 0.001;
      off += 3;
    }
  }
  const Eigen::VectorXd dqdd0 = 0.5 * rng.normalVec(ndof);
  // Bias forces chosen so the floating-base rows hold at x0.
  Eigen::VectorXd b = 5.0 * rng.normalVec(ndof);
  b.head(6) = (Jc.transpose() * F0 - M * (qdd + dqdd0)).head(6);

  // Equalities.
  p.A_eq.block(0, 0, 6, ndof) = M.topRows(6);
  p.A_eq.block(0, ndof, 6, nc) = -Jc.transpose().topRows(6);
  p.b_eq.head(6) = -(M * qdd + b).head(6);
  p.A_eq.block(6, 0, nc, ndof) = Jc;
  p.A_eq.block(6, ndof + nc, nc, nc) = -Eigen::MatrixXd::Identity(nc, nc);
  p.b_eq.tail(nc) = -Jc * qdd - Jdqd;

  // Contact wrench cones U F >= u.
  int row = 0;
  off = 0;
  auto setRow = [&](std::initializer_list<std::pair<int, double>> coefs, double rhs) {
    for (const auto& [k, v] : coefs) p.A_in(row, ndof + off + k) = v;
    p.b_in[row] = rhs;
    ++row;
  };
  for (Contact c : contacts) {
    setRow({{2, 1.0}}, 0.0);            // fz >= 0
    setRow({{2, -1.0}}, -f_max);        // fz <= f_max
    setRow({{0, -1.0}, {2, mu}}, 0.0);  // |fx| <= mu fz
    setRow({{0, 1.0}, {2, mu}}, 0.0);
    setRow({{1, -1.0}, {2, mu}}, 0.0);  // |fy| <= mu fz
    setRow({{1, 1.0}, {2, mu}}, 0.0);
    if (c == Contact::Surface) {
      // The rest of the Caron et al. (2015) rectangle cone (fz >= 0 above is
      // implied by friction, kept for uniformity).
      setRow({{3, -1.0}, {2, Y}}, 0.0);  // |tx| <= Y fz
      setRow({{3, 1.0}, {2, Y}}, 0.0);
      setRow({{4, -1.0}, {2, X}}, 0.0);  // |ty| <= X fz
      setRow({{4, 1.0}, {2, X}}, 0.0);
      for (double s1 : {-1.0, 1.0})
        for (double s2 : {-1.0, 1.0}) {
          // tz >= -mu(X+Y)fz + |Y fx - mu tx| + |X fy - mu ty|
          setRow({{5, 1.0}, {2, mu * (X + Y)}, {0, -s1 * Y}, {3, s1 * mu}, {1, -s2 * X},
                  {4, s2 * mu}},
                 0.0);
          // tz <= mu(X+Y)fz - |Y fx + mu tx| - |X fy + mu ty|
          setRow({{5, -1.0}, {2, mu * (X + Y)}, {0, -s1 * Y}, {3, -s1 * mu}, {1, -s2 * X},
                  {4, -s2 * mu}},
                 0.0);
        }
      off += 6;
    } else {
      off += 3;
    }
  }
  // Torque limits: tau = S_a [M (qdd + dqdd) + b - Jc' F] in [-tau_max, tau_max].
  const Eigen::MatrixXd T_dq = M.bottomRows(na);
  const Eigen::MatrixXd T_F = -Jc.transpose().bottomRows(na);
  const Eigen::VectorXd tau_bias = (M * qdd + b).tail(na);
  const Eigen::VectorXd tau0 = T_dq * dqdd0 + T_F * F0 + tau_bias;
  for (int i = 0; i < na; ++i) {
    const double tau_max = std::abs(tau0[i]) * rng.uniform(1.02, 1.5) + 1.0;
    p.A_in.block(row, 0, 1, ndof) = T_dq.row(i);
    p.A_in.block(row, ndof, 1, nc) = T_F.row(i);
    p.b_in[row] = -tau_max - tau_bias[i];
    ++row;
    p.A_in.block(row, 0, 1, ndof) = -T_dq.row(i);
    p.A_in.block(row, ndof, 1, nc) = -T_F.row(i);
    p.b_in[row] = -tau_max + tau_bias[i];
    ++row;
  }
  return p;
}

inline Problem draco2Like(unsigned seed) {
  return wblcLike(16, {Contact::Point, Contact::Point, Contact::Point, Contact::Point}, seed);
}
inline Problem valkyrieLike(unsigned seed) {
  return wblcLike(34, {Contact::Surface, Contact::Surface}, seed);
}

}  // namespace pb::qp::testing
