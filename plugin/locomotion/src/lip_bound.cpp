// The LIP push bound as a linear program (lip_bound.hpp; docs/locomotion.md,
// "The LIP bound"). The states of every sample are LP columns tied by the exact
// transition (equality rows), which keeps the matrix sparse: eliminating them
// would give the same LP in the CoP samples alone, with dense rows.
#include <glpk.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <pushbench/locomotion/lip_bound.hpp>
#include <stdexcept>

namespace pb::locomotion {

const char* toString(LipBoundStatus s) {
  switch (s) {
    case LipBoundStatus::kOptimal: return "optimal";
    case LipBoundStatus::kAtCap: return "at_cap";
    case LipBoundStatus::kInfeasible: return "infeasible";
    case LipBoundStatus::kSolverFailure: return "solver_failure";
  }
  return "?";
}

void lipStep(double omega, double tau, double p, double a, double& c, double& v) {
  const double C = std::cosh(omega * tau), S = std::sinh(omega * tau);
  const double z = p - a / (omega * omega);  // the pivot the pushed pendulum turns about
  const double c1 = z + (c - z) * C + v * S / omega;
  v = (c - z) * omega * S + v * C;
  c = c1;
}

void checkLipBoundProblem(const LipBoundProblem& p) {
  auto bad = [](const std::string& what) { throw std::invalid_argument("LIP bound: " + what); };
  if (!(p.mass > 0) || !std::isfinite(p.mass)) bad("mass must be positive");
  if (!(p.gravity > 0) || !std::isfinite(p.gravity)) bad("gravity must be positive");
  if (!(p.height > 0) || !std::isfinite(p.height)) bad("height must be positive");
  if (!(p.dt > 0) || !std::isfinite(p.dt)) bad("dt must be positive");
  if (!(p.max_fraction > 0) || !std::isfinite(p.max_fraction)) bad("max_fraction must be positive");
  if (p.support.empty()) bad("no support intervals");
  if (!p.com0.allFinite() || !p.vel0.allFinite()) bad("initial state is not finite");
  if (!p.direction.allFinite() || !(p.direction.norm() > 0)) bad("push direction must be a non-zero vector");
  if (!std::isfinite(p.push_t0) || !std::isfinite(p.push_t1) || !(p.push_t1 >= p.push_t0)) bad("push window must be [t0, t1) with t1 >= t0");
  for (std::size_t i = 0; i < p.support.size(); ++i) {
    const SupportInterval& s = p.support[i];
    const std::string at = "support[" + std::to_string(i) + "]: ";
    if (!std::isfinite(s.t0) || !std::isfinite(s.t1) || !(s.t1 > s.t0)) bad(at + "needs t1 > t0");
    if (i > 0 && std::abs(s.t0 - p.support[i - 1].t1) > 1e-9) bad(at + "does not start where the previous one ends");
    if (s.soles.empty()) bad(at + "no sole in contact");
    if (!(s.lateral_min <= s.lateral_max)) bad(at + "lateral_min > lateral_max");
    for (const SoleRectangle& r : s.soles)
      if (!r.centre.allFinite() || !std::isfinite(r.yaw) || !(r.half_length > 0) || !(r.half_width > 0) ||
          !std::isfinite(r.half_length) || !std::isfinite(r.half_width))
        bad(at + "a sole needs a finite centre and yaw and positive half extents");
  }
}

namespace {

// One control interval of the LP.
struct Segment {
  double t0, tau;
  const SupportInterval* support;
  bool pushed;
};

std::vector<Segment> segments(const LipBoundProblem& p) {
  const double T0 = p.support.front().t0, T1 = p.support.back().t1;
  std::vector<double> edges;
  for (const SupportInterval& s : p.support) edges.push_back(s.t0);
  edges.push_back(T1);
  for (double e : {p.push_t0, p.push_t1})
    if (e > T0 && e < T1) edges.push_back(e);
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }),
              edges.end());
  std::vector<Segment> out;
  std::size_t si = 0;
  for (std::size_t e = 0; e + 1 < edges.size(); ++e) {
    const double a = edges[e], b = edges[e + 1], mid = 0.5 * (a + b);
    while (si + 1 < p.support.size() && p.support[si].t1 <= mid) ++si;
    const bool pushed = mid >= p.push_t0 && mid < p.push_t1;
    const int n = std::max(1, static_cast<int>(std::ceil((b - a) / p.dt - 1e-9)));
    for (int k = 0; k < n; ++k) out.push_back({a + (b - a) * k / n, (b - a) / n, &p.support[si], pushed});
  }
  return out;
}

// Rows and columns in GLPK's 1-based triplet form.
class LpBuilder {
 public:
  LpBuilder() : lp_(glp_create_prob(), glp_delete_prob) { ia_.push_back(0); ja_.push_back(0); ar_.push_back(0.0); }
  glp_prob* lp() { return lp_.get(); }
  int column(int type, double lb, double ub) {
    const int j = glp_add_cols(lp(), 1);
    glp_set_col_bnds(lp(), j, type, lb, ub);
    return j;
  }
  int freeColumn() { return column(GLP_FR, 0.0, 0.0); }
  // A column bounded by [lb, ub] where either may be infinite.
  int boundedColumn(double lb, double ub) {
    const bool l = std::isfinite(lb), u = std::isfinite(ub);
    if (l && u) return column(lb == ub ? GLP_FX : GLP_DB, lb, ub);
    if (l) return column(GLP_LO, lb, 0.0);
    if (u) return column(GLP_UP, 0.0, ub);
    return freeColumn();
  }
  int row(int type, double lb, double ub) {
    const int i = glp_add_rows(lp(), 1);
    glp_set_row_bnds(lp(), i, type, lb, ub);
    return i;
  }
  void add(int i, int j, double v) {
    if (v == 0.0) return;
    ia_.push_back(i);
    ja_.push_back(j);
    ar_.push_back(v);
  }
  int load() {
    glp_load_matrix(lp(), static_cast<int>(ia_.size()) - 1, ia_.data(), ja_.data(), ar_.data());
    return static_cast<int>(ia_.size()) - 1;
  }

 private:
  std::unique_ptr<glp_prob, void (*)(glp_prob*)> lp_;
  std::vector<int> ia_, ja_;
  std::vector<double> ar_;
};

// The CoP columns of a segment (or of the end DCM): p = sum_s q_s with q_s in
// lambda_s R_s. One sole: p itself, lambda = 1. Returns the q columns per sole.
std::vector<Eigen::Vector2i> hullColumns(LpBuilder& b, const std::vector<SoleRectangle>& soles) {
  std::vector<Eigen::Vector2i> q;
  const bool one = soles.size() == 1;
  const int sum = one ? 0 : b.row(GLP_FX, 1.0, 1.0);
  for (const SoleRectangle& r : soles) {
    const Eigen::Vector2i qs(b.freeColumn(), b.freeColumn());
    const int lambda = one ? 0 : b.column(GLP_DB, 0.0, 1.0);
    if (!one) b.add(sum, lambda, 1.0);
    const Eigen::Vector2d ex(std::cos(r.yaw), std::sin(r.yaw)), ey(-std::sin(r.yaw), std::cos(r.yaw));
    for (int axis = 0; axis < 2; ++axis) {
      const Eigen::Vector2d e = axis == 0 ? ex : ey;
      const double half = axis == 0 ? r.half_length : r.half_width, mid = e.dot(r.centre);
      if (one) {
        const int i = b.row(GLP_DB, mid - half, mid + half);
        b.add(i, qs.x(), e.x());
        b.add(i, qs.y(), e.y());
      } else {
        // e.q - (mid + half) lambda <= 0 and e.q - (mid - half) lambda >= 0.
        const int hi = b.row(GLP_UP, 0.0, 0.0), lo = b.row(GLP_LO, 0.0, 0.0);
        for (int i : {hi, lo}) {
          b.add(i, qs.x(), e.x());
          b.add(i, qs.y(), e.y());
        }
        b.add(hi, lambda, -(mid + half));
        b.add(lo, lambda, -(mid - half));
      }
    }
    q.push_back(qs);
  }
  return q;
}

LipBoundResult solve(const LipBoundProblem& p, bool fixed, double force) {
  checkLipBoundProblem(p);
  LipBoundResult res;
  const double omega = std::sqrt(p.gravity / p.height), weight = p.mass * p.gravity;
  const Eigen::Vector2d u = p.direction.normalized();
  const std::vector<Segment> seg = segments(p);
  const int N = static_cast<int>(seg.size());

  // The CoM band at a sample: the bands of the intervals on both sides of it.
  auto band = [&](int k, double& lo, double& hi) {
    lo = -INFINITY;
    hi = INFINITY;
    for (int s : {k - 1, k})
      if (s >= 0 && s < N) {
        lo = std::max(lo, seg[static_cast<std::size_t>(s)].support->lateral_min);
        hi = std::min(hi, seg[static_cast<std::size_t>(s)].support->lateral_max);
      }
  };
  for (int k = 0; k <= N; ++k) {
    double lo, hi;
    band(k, lo, hi);
    // The simplex would refuse a column with lo > hi (GLP_EBOUND) as a failure: it is an infeasible problem.
    if (lo > hi) {
      res.status = LipBoundStatus::kInfeasible;
      res.message = "the lateral bands on both sides of t = " + std::to_string(k < N ? seg[static_cast<std::size_t>(k)].t0 : p.support.back().t1) +
                    " s do not overlap";
      return res;
    }
    if (k == 0 && (p.com0.y() < lo - 1e-12 || p.com0.y() > hi + 1e-12)) {
      res.status = LipBoundStatus::kInfeasible;
      res.message = "the initial CoM is outside its lateral band";
      return res;
    }
  }

  glp_term_out(GLP_OFF);
  LpBuilder b;
  glp_set_obj_dir(b.lp(), GLP_MAX);
  const double f_fixed = force / weight;
  const int fcol = fixed ? b.column(GLP_FX, f_fixed, f_fixed) : b.column(GLP_DB, 0.0, p.max_fraction);
  glp_set_obj_coef(b.lp(), fcol, 1.0);

  // State columns [cx, cy, vx, vy] per sample; sample 0 is fixed.
  std::vector<Eigen::Vector4i> x(static_cast<std::size_t>(N + 1));
  for (int k = 0; k <= N; ++k) {
    Eigen::Vector4i& c = x[static_cast<std::size_t>(k)];
    if (k == 0) {
      c << b.column(GLP_FX, p.com0.x(), p.com0.x()), b.column(GLP_FX, p.com0.y(), p.com0.y()),
          b.column(GLP_FX, p.vel0.x(), p.vel0.x()), b.column(GLP_FX, p.vel0.y(), p.vel0.y());
    } else {
      double lo, hi;
      band(k, lo, hi);
      c << b.freeColumn(), b.boundedColumn(lo, hi), b.freeColumn(), b.freeColumn();
    }
  }
  std::vector<std::vector<Eigen::Vector2i>> cop(static_cast<std::size_t>(N));
  for (int k = 0; k < N; ++k) {
    const Segment& s = seg[static_cast<std::size_t>(k)];
    const auto q = hullColumns(b, s.support->soles);
    cop[static_cast<std::size_t>(k)] = q;
    const double C = std::cosh(omega * s.tau), S = std::sinh(omega * s.tau);
    const Eigen::Vector4i &x0 = x[static_cast<std::size_t>(k)], &x1 = x[static_cast<std::size_t>(k + 1)];
    for (int j = 0; j < 2; ++j) {
      // c1 = C c0 + (S / w) v0 + (1 - C) (p - f h u);  v1 = w S c0 + C v0 - w S (p - f h u).
      const int rc = b.row(GLP_FX, 0.0, 0.0), rv = b.row(GLP_FX, 0.0, 0.0);
      b.add(rc, x1[j], 1.0);
      b.add(rc, x0[j], -C);
      b.add(rc, x0[2 + j], -S / omega);
      b.add(rv, x1[2 + j], 1.0);
      b.add(rv, x0[j], -omega * S);
      b.add(rv, x0[2 + j], -C);
      for (const Eigen::Vector2i& qs : q) {
        b.add(rc, qs[j], -(1.0 - C));
        b.add(rv, qs[j], omega * S);
      }
      if (s.pushed) {
        b.add(rc, fcol, (1.0 - C) * p.height * u[j]);
        b.add(rv, fcol, -omega * S * p.height * u[j]);
      }
    }
  }
  // End: the DCM in the hull of the last soles and in the last band.
  {
    const SupportInterval& last = p.support.back();
    const auto q = hullColumns(b, last.soles);
    const Eigen::Vector4i& xe = x[static_cast<std::size_t>(N)];
    for (int j = 0; j < 2; ++j) {
      const int r = b.row(GLP_FX, 0.0, 0.0);
      b.add(r, xe[j], 1.0);
      b.add(r, xe[2 + j], 1.0 / omega);
      for (const Eigen::Vector2i& qs : q) b.add(r, qs[j], -1.0);
    }
    const bool l = std::isfinite(last.lateral_min), h = std::isfinite(last.lateral_max);
    if (l || h) {
      const int r = l && h ? b.row(GLP_DB, last.lateral_min, last.lateral_max)
                           : l ? b.row(GLP_LO, last.lateral_min, 0.0) : b.row(GLP_UP, 0.0, last.lateral_max);
      b.add(r, xe[1], 1.0);
      b.add(r, xe[3], 1.0 / omega);
    }
  }
  res.nonzeros = b.load();
  res.rows = glp_get_num_rows(b.lp());
  res.columns = glp_get_num_cols(b.lp());

  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  parm.presolve = GLP_ON;
  const int rc = glp_simplex(b.lp(), &parm);
  if (rc == GLP_ENOPFS) {
    res.status = LipBoundStatus::kInfeasible;
    res.message = fixed ? "no CoP trajectory survives this push" : "no CoP trajectory satisfies the constraints even without a push";
    return res;
  }
  if (rc != 0 || glp_get_status(b.lp()) != GLP_OPT) {
    res.status = glp_get_status(b.lp()) == GLP_NOFEAS ? LipBoundStatus::kInfeasible : LipBoundStatus::kSolverFailure;
    res.message = "glp_simplex returned " + std::to_string(rc) + ", status " + std::to_string(glp_get_status(b.lp()));
    return res;
  }
  res.fraction = glp_get_col_prim(b.lp(), fcol);
  res.force = res.fraction * weight;
  res.status = !fixed && res.fraction >= p.max_fraction * (1.0 - 1e-9) ? LipBoundStatus::kAtCap : LipBoundStatus::kOptimal;
  for (int k = 0; k <= N; ++k) {
    const Eigen::Vector4i& c = x[static_cast<std::size_t>(k)];
    res.t.push_back(k < N ? seg[static_cast<std::size_t>(k)].t0 : p.support.back().t1);
    res.com.emplace_back(glp_get_col_prim(b.lp(), c[0]), glp_get_col_prim(b.lp(), c[1]));
    res.vel.emplace_back(glp_get_col_prim(b.lp(), c[2]), glp_get_col_prim(b.lp(), c[3]));
    if (k < N) {
      Eigen::Vector2d pk = Eigen::Vector2d::Zero();
      for (const Eigen::Vector2i& qs : cop[static_cast<std::size_t>(k)])
        pk += Eigen::Vector2d(glp_get_col_prim(b.lp(), qs[0]), glp_get_col_prim(b.lp(), qs[1]));
      res.cop.push_back(pk);
    }
  }
  return res;
}

}  // namespace

LipBoundResult maximalPush(const LipBoundProblem& p) { return solve(p, false, 0.0); }

LipBoundResult pushFeasible(const LipBoundProblem& p, double force) {
  if (!(force >= 0) || !std::isfinite(force)) throw std::invalid_argument("LIP bound: the push must be finite and >= 0");
  return solve(p, true, force);
}

}  // namespace pb::locomotion
