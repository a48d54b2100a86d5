// Metrics over the logged ticks. Sums are rectangle rules at the control
// period: sample k stands for the interval [t_k, t_k + dt).
#include "pushbench/host/record/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace pb::host {

void MetricSamples::reserve(std::size_t n) {
  t.reserve(n);
  com.reserve(n);
  com_des.reserve(n);
  est_force.reserve(n);
  true_force.reserve(n);
}

void MetricSamples::push(double time, const Eigen::Vector3d& c, const Eigen::Vector3d& cd, const Eigen::Vector3d& fe,
                         const Eigen::Vector3d& ft) {
  t.push_back(time);
  com.push_back(c);
  com_des.push_back(cd);
  est_force.push_back(fe);
  true_force.push_back(ft);
}

namespace {
// Half a tick of slack so that k * dt lands inside a window given in round decimals.
bool inWindow(double t, double t0, double t1, double dt) { return t >= t0 - 0.5 * dt && t < t1 - 0.5 * dt; }
}  // namespace

Metrics computeMetrics(const MetricSamples& s, const MetricsSettings& w, double disturbance_end, double dt) {
  Metrics m;
  const std::size_t n = s.t.size();
  std::size_t first = n, last = n;
  for (std::size_t k = 0; k < n; ++k) {
    if (inWindow(s.t[k], w.t0, w.t1, dt)) {
      if (first == n) first = k;
      last = k;
    }
  }
  if (first == n) return m;  // the run ended before the window began
  m.window_t0 = s.t[first];
  m.window_t1 = s.t[last] + dt;
  m.window_complete = !(m.window_t1 < w.t1 - 0.5 * dt);
  m.reference_from_controller = s.com_des[first].allFinite();
  const Eigen::Vector3d com0 = s.com[first];
  auto reference = [&](std::size_t k) -> Eigen::Vector3d {
    return m.reference_from_controller && s.com_des[k].allFinite() ? s.com_des[k] : com0;
  };

  double iae = 0, dmax = 0, peak = 0;
  Eigen::Vector3d lo = com0, hi = com0;
  m.has_estimate = s.est_force[first].allFinite();
  Eigen::Vector3d fe_sum = Eigen::Vector3d::Zero(), ft_sum = Eigen::Vector3d::Zero();
  double fe_peak = 0, ft_peak = 0, ferr2 = 0;
  for (std::size_t k = first; k <= last; ++k) {
    const double e = (reference(k) - s.com[k]).norm();
    iae += e * dt;  // eq. (36)
    peak = std::max(peak, e);
    dmax = std::max(dmax, (s.com[k] - com0).norm());
    lo = lo.cwiseMin(s.com[k]);
    hi = hi.cwiseMax(s.com[k]);
    ft_sum += s.true_force[k];
    ft_peak = std::max(ft_peak, s.true_force[k].norm());
    if (m.has_estimate) {
      fe_sum += s.est_force[k];
      fe_peak = std::max(fe_peak, s.est_force[k].norm());
      ferr2 += (s.est_force[k] - s.true_force[k]).squaredNorm();
    }
  }
  const double count = static_cast<double>(last - first + 1);
  m.iae = iae;
  m.d_max = dmax;
  m.com_range = hi - lo;
  m.peak_deviation = peak;
  m.true_force_mean = ft_sum / count;
  m.true_force_peak = ft_peak;
  if (m.has_estimate) {
    m.est_force_mean = fe_sum / count;
    m.est_force_peak = fe_peak;
    m.est_force_error_rms = std::sqrt(ferr2 / count);
  }

  // RMS of the CoM error over its own window (same reference as the IAE).
  double e2 = 0;
  std::size_t rn = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (!inWindow(s.t[k], w.rms_t0, w.rms_t1, dt)) continue;
    e2 += (reference(k) - s.com[k]).squaredNorm();
    ++rn;
  }
  if (rn > 0) m.com_error_rms = std::sqrt(e2 / static_cast<double>(rn));

  // Settling: the first time t_s >= disturbance_end after which the error stays
  // inside the band until the last sample; reported as t_s - disturbance_end.
  if (std::isfinite(disturbance_end) && n > 0 && s.t[n - 1] >= disturbance_end - 0.5 * dt) {
    std::size_t k = n;
    while (k > 0 && s.t[k - 1] >= disturbance_end - 0.5 * dt && (reference(k - 1) - s.com[k - 1]).norm() <= w.settling_band)
      --k;
    // k is the first sample of the final in-band stretch; k == n means the last sample is outside.
    if (k < n) m.settling_time = std::max(0.0, s.t[k] - disturbance_end);
  }
  return m;
}

}  // namespace pb::host
