// VRP intervals, the backward end-of-step recursion, and the DCM pieces.
#include <pushbench/locomotion/dcm_planner.hpp>

#include <cmath>
#include <stdexcept>

namespace pb::locomotion {

DcmPlanner::DcmPlanner(int max_vrps) : capacity_(max_vrps < 1 ? 1 : max_vrps) {
  const auto n = static_cast<std::size_t>(capacity_ + 1);
  vrp_.resize(n);
  eos_.resize(n);
  tstart_.resize(n);
  dur_.resize(n);
  seg_.reserve(2 * n + 2);
  tstart_[0] = 0.0;
  dur_[0] = 0.0;
}

void DcmPlanner::pushPolynomial(double t0, double t1, const Eigen::Vector3d& p0, const Eigen::Vector3d& v0,
                                const Eigen::Vector3d& p1, const Eigen::Vector3d& v1, bool ds) {
  DcmSegment s;
  s.kind = DcmSegment::kPolynomial;
  s.double_support = ds;
  s.t0 = t0;
  s.t1 = t1;
  const double T = t1 - t0;
  if (T > 0.0) {
    const Eigen::Vector3d dp = p1 - p0;
    s.c0 = p0;
    s.c1 = v0;
    s.c2 = (3.0 * dp / T - 2.0 * v0 - v1) / T;
    s.c3 = (-2.0 * dp / T + v0 + v1) / (T * T);
  } else {
    s.c0 = p1;
  }
  seg_.push_back(s);
}

void DcmPlanner::pushExponential(double t0, double t1, const Eigen::Vector3d& r, const Eigen::Vector3d& k) {
  DcmSegment s;
  s.kind = DcmSegment::kExponential;
  s.double_support = false;
  s.t0 = t0;
  s.t1 = t1;
  s.r = r;
  s.k = k;
  seg_.push_back(s);
}

void DcmPlanner::plan(const DcmTiming& timing, const Eigen::Vector3d& xi0, const Eigen::Vector3d& xi_dot0,
                      const Eigen::Vector3d& com0, double first_transfer, const Eigen::Vector3d* vrps, int n) {
  if (n < 1 || n > capacity_) throw std::invalid_argument("DcmPlanner::plan: VRP count outside [1, capacity]");
  if (!(timing.b > 0) || !(timing.t_ss > 0) || !(timing.t_ds > 0) || !(timing.alpha > 0 && timing.alpha < 1) ||
      !(timing.settle >= 0))
    throw std::invalid_argument("DcmPlanner::plan: timing out of range");
  const double a_ds = timing.alpha * timing.t_ds, b_ds = (1.0 - timing.alpha) * timing.t_ds;
  if (!(first_transfer + timing.t_ds > 0.0)) throw std::invalid_argument("DcmPlanner::plan: T_0 <= 0");
  timing_ = timing;
  n_ = n;
  const double b = timing.b;

  // Intervals: VRPs, durations, start times.
  vrp_[0] = xi0;
  dur_[0] = first_transfer + timing.t_ds;
  for (int i = 1; i <= n; ++i) {
    vrp_[static_cast<std::size_t>(i)] = vrps[i - 1];
    dur_[static_cast<std::size_t>(i)] = i < n ? timing.t_ss + timing.t_ds : b_ds;
  }
  tstart_[0] = 0.0;
  for (int i = 1; i <= n; ++i) tstart_[static_cast<std::size_t>(i)] = tstart_[static_cast<std::size_t>(i - 1)] + dur_[static_cast<std::size_t>(i - 1)];

  // Backward recursion: xi_eos,n = r_n; xi_eos,i-1 = r_i + e^{-T_i/b} (xi_eos,i - r_i).
  eos_[static_cast<std::size_t>(n)] = vrp_[static_cast<std::size_t>(n)];
  for (int i = n; i >= 1; --i) {
    const auto u = static_cast<std::size_t>(i);
    eos_[u - 1] = vrp_[u] + std::exp(-dur_[u] / b) * (eos_[u] - vrp_[u]);
  }

  // Double-support end state of boundary i (i >= 1): (1 - alpha) t_ds into interval i.
  auto dsEnd = [&](int i, Eigen::Vector3d& p, Eigen::Vector3d& v) {
    const auto u = static_cast<std::size_t>(i);
    p = vrp_[u] + std::exp(b_ds / b) * (eos_[u - 1] - vrp_[u]);
    v = (p - vrp_[u]) / b;
  };
  // Double-support start state of boundary i (i >= 2): alpha t_ds before it, in interval i-1.
  auto dsStart = [&](int i, Eigen::Vector3d& p, Eigen::Vector3d& v) {
    const auto u = static_cast<std::size_t>(i);
    p = vrp_[u - 1] + std::exp(-a_ds / b) * (eos_[u - 1] - vrp_[u - 1]);
    v = (p - vrp_[u - 1]) / b;
  };

  seg_.clear();
  Eigen::Vector3d p0, v0, p1, v1;
  dsEnd(1, p1, v1);
  pushPolynomial(0.0, tstart_[1] + b_ds, xi0, xi_dot0, p1, v1, true);
  for (int i = 1; i < n; ++i) {
    const auto u = static_cast<std::size_t>(i);
    // Single support of interval i: xi = r_i + (xi_eos,i - r_i) e^{(t - t_{i+1}) / b}.
    const double ts = tstart_[u] + b_ds, te = tstart_[u + 1] - a_ds;
    pushExponential(ts, te, vrp_[u], std::exp((ts - tstart_[u + 1]) / b) * (eos_[u] - vrp_[u]));
    dsStart(i + 1, p0, v0);
    dsEnd(i + 1, p1, v1);
    pushPolynomial(te, tstart_[u + 1] + b_ds, p0, v0, p1, v1, true);
  }
  // Settling: the DCM rests on the final VRP (open-ended; queries past it extrapolate this piece).
  const double tend = endTime();
  pushPolynomial(tend, tend + timing.settle, vrp_[static_cast<std::size_t>(n)], Eigen::Vector3d::Zero(),
                 vrp_[static_cast<std::size_t>(n)], Eigen::Vector3d::Zero(), false);

  // Chain the closed-form CoM through the pieces.
  seg_[0].com0 = com0;
  for (std::size_t k = 1; k < seg_.size(); ++k) {
    ComState c;
    comOnSegment(seg_[k - 1], b, seg_[k - 1].t1 - seg_[k - 1].t0, c);
    seg_[k].com0 = c.pos;
  }
}

int DcmPlanner::findSegment(double t) const {
  // Few pieces (2 per step): a linear scan is the simplest and is allocation-free.
  const int last = static_cast<int>(seg_.size()) - 1;
  for (int k = 0; k < last; ++k)
    if (t < seg_[static_cast<std::size_t>(k)].t1) return k;
  return last;
}

void DcmPlanner::dcm(double t, DcmState& out) const {
  if (t < 0.0) t = 0.0;
  const DcmSegment& s = seg_[static_cast<std::size_t>(findSegment(t))];
  dcmOnSegment(s, timing_.b, t - s.t0, out);
}

void DcmPlanner::com(double t, ComState& out) const {
  if (t < 0.0) t = 0.0;
  const DcmSegment& s = seg_[static_cast<std::size_t>(findSegment(t))];
  comOnSegment(s, timing_.b, t - s.t0, out);
}

}  // namespace pb::locomotion
