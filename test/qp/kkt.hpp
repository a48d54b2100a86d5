// Independent optimality check: the KKT conditions of
//   min 1/2 x'Hx + c'x  s.t.  A_eq x = b_eq,  A_in x >= b_in
// evaluated from the data and a candidate (x, l_eq, l_in), each residual made
// relative to the size of the terms it balances (see docs/qp.md, "Tests").
#pragma once

#include <algorithm>
#include <cmath>

#include "pushbench/qp/qp.hpp"

namespace pb::qp::testing {

struct Kkt {
  double stationarity = 0;     // |Hx + c - A_eq'l_eq - A_in'l_in|inf / (1 + max term)
  double primal_eq = 0;        // max |a_i'x - b_i| / (1 + |b_i| + |a_i|inf |x|inf)
  double primal_in = 0;        // max (b_i - a_i'x)+ / (same)
  double dual = 0;             // max (-l_in)+
  double complementarity = 0;  // max |l_i s_i| / (1 + |l_i| (|b_i| + |a_i|inf |x|inf))
  double worst() const {
    return std::max({stationarity, primal_eq, primal_in, dual, complementarity});
  }
};

inline Kkt kkt(const Problem& p, const Eigen::VectorXd& x, const Eigen::VectorXd& l_eq,
               const Eigen::VectorXd& l_in) {
  Kkt k;
  const Eigen::VectorXd Hx = p.H * x;
  const Eigen::VectorXd Ae = p.A_eq.transpose() * l_eq;
  const Eigen::VectorXd Ai = p.A_in.transpose() * l_in;
  const auto inf = [](const Eigen::VectorXd& v) { return v.size() ? v.lpNorm<Eigen::Infinity>() : 0.0; };
  const double scale = 1.0 + std::max({inf(Hx), inf(p.c), inf(Ae), inf(Ai)});
  k.stationarity = inf(Hx + p.c - Ae - Ai) / scale;
  const double xi = inf(x);
  for (Eigen::Index i = 0; i < p.b_eq.size(); ++i) {
    const double sc = 1.0 + std::abs(p.b_eq[i]) + p.A_eq.row(i).lpNorm<Eigen::Infinity>() * xi;
    k.primal_eq = std::max(k.primal_eq, std::abs(p.A_eq.row(i).dot(x) - p.b_eq[i]) / sc);
  }
  for (Eigen::Index i = 0; i < p.b_in.size(); ++i) {
    const double sc = 1.0 + std::abs(p.b_in[i]) + p.A_in.row(i).lpNorm<Eigen::Infinity>() * xi;
    const double s = p.A_in.row(i).dot(x) - p.b_in[i];
    k.primal_in = std::max(k.primal_in, std::max(0.0, -s) / sc);
    k.dual = std::max(k.dual, std::max(0.0, -l_in[i]));
    k.complementarity =
        std::max(k.complementarity, std::abs(l_in[i] * s) / (1.0 + std::abs(l_in[i]) * sc));
  }
  return k;
}

inline Kkt kkt(const Problem& p, const Result& r) {
  return kkt(p, r.x, r.multipliers_eq, r.multipliers_in);
}

// Inequalities active at x by slack: a_i'x - b_i <= tol (1 + |b_i|).
inline Eigen::VectorXi activeBySlack(const Problem& p, const Eigen::VectorXd& x, double tol) {
  Eigen::VectorXi a = Eigen::VectorXi::Zero(p.b_in.size());
  for (Eigen::Index i = 0; i < p.b_in.size(); ++i)
    a[i] = (p.A_in.row(i).dot(x) - p.b_in[i]) <= tol * (1.0 + std::abs(p.b_in[i]));
  return a;
}

}  // namespace pb::qp::testing
