// Metrics on synthetic CoM trajectories with closed-form answers.
#include <gtest/gtest.h>

#include <cmath>

#include "pushbench/host/record/metrics.hpp"

using pb::host::computeMetrics;
using pb::host::MetricSamples;
using pb::host::MetricsSettings;

namespace {
const Eigen::Vector3d kNaN = Eigen::Vector3d::Constant(NAN);
}

// CoM y = A sin(w t) on [0, T) with T a whole number of periods, reference at
// the window start (0): IAE = int |A sin| = 2 A T / pi, d_max = A, range 2A,
// RMS = A / sqrt(2).
TEST(Metrics, SinusoidHasClosedFormIaeRangeAndRms) {
  const double A = 0.02, w = 2 * M_PI * 0.5, dt = 1e-4, T = 4.0;
  MetricSamples s;
  const long n = std::lround(T / dt);
  for (long k = 0; k < n; ++k) {
    const double t = k * dt;
    s.push(t, Eigen::Vector3d(0.1, A * std::sin(w * t), 0.7), kNaN, kNaN, Eigen::Vector3d::Zero());
  }
  MetricsSettings ms;
  ms.t0 = 0;
  ms.t1 = T;
  ms.rms_t0 = 0;
  ms.rms_t1 = T;
  const auto m = computeMetrics(s, ms, NAN, dt);
  EXPECT_TRUE(m.window_complete);
  EXPECT_FALSE(m.reference_from_controller);
  EXPECT_NEAR(m.iae, 2 * A * T / M_PI, 1e-7);
  EXPECT_NEAR(m.d_max, A, 1e-9);
  EXPECT_NEAR(m.peak_deviation, A, 1e-9);
  EXPECT_NEAR(m.com_range.y(), 2 * A, 1e-9);
  EXPECT_NEAR(m.com_range.x(), 0.0, 1e-15);
  EXPECT_NEAR(m.com_error_rms, A / std::sqrt(2.0), 1e-9);
  EXPECT_TRUE(std::isnan(m.settling_time));  // no disturbance: no settling time
  EXPECT_FALSE(m.has_estimate);
}

// With the controller's com.des published, the error is measured against it:
// a CoM tracking a moving target with a constant 1 cm lag has IAE = 0.01 * T.
TEST(Metrics, ReferenceComesFromTheControllerWhenPublished) {
  const double dt = 1e-3;
  MetricSamples s;
  for (long k = 0; k < 3000; ++k) {
    const double t = k * dt;
    const Eigen::Vector3d des(0, 0.03 * std::sin(t), 0.7);
    s.push(t, des + Eigen::Vector3d(0, 0, -0.01), des, kNaN, Eigen::Vector3d::Zero());
  }
  MetricsSettings ms;
  ms.t0 = 1.0;
  ms.t1 = 2.0;
  const auto m = computeMetrics(s, ms, NAN, dt);
  EXPECT_TRUE(m.reference_from_controller);
  EXPECT_NEAR(m.iae, 0.01 * 1.0, 1e-12);
  EXPECT_NEAR(m.window_t0, 1.0, 1e-12);
  EXPECT_NEAR(m.window_t1, 2.0, 1e-12);
}

// Error e(t) = A exp(-(t - te) / tau) after the push ends at te: it enters the
// band b for good at te + tau ln(A / b).
TEST(Metrics, SettlingTimeOfAnExponentialDecay) {
  const double A = 0.05, tau = 0.4, band = 0.005, te = 2.0, dt = 1e-3;
  MetricSamples s;
  for (long k = 0; k < 6000; ++k) {
    const double t = k * dt;
    const double e = t < 1.0 ? 0.0 : t < te ? A : A * std::exp(-(t - te) / tau);
    s.push(t, Eigen::Vector3d(0, e, 0.7), kNaN, kNaN, Eigen::Vector3d::Zero());
  }
  MetricsSettings ms;
  ms.t0 = 0.5;
  ms.t1 = 6.0;
  ms.settling_band = band;
  const auto m = computeMetrics(s, ms, te, dt);
  EXPECT_NEAR(m.settling_time, tau * std::log(A / band), dt);
  // A run that ends outside the band has not settled.
  MetricSamples cut;
  for (long k = 0; k < 2500; ++k) cut.push(k * dt, s.com[static_cast<std::size_t>(k)], kNaN, kNaN, Eigen::Vector3d::Zero());
  EXPECT_TRUE(std::isnan(computeMetrics(cut, ms, te, dt).settling_time));
  EXPECT_FALSE(computeMetrics(cut, ms, te, dt).window_complete);
}

// Force estimate statistics: estimate = 0.9 x true force during a 1 s push of -12 N.
TEST(Metrics, ForceEstimateMeanPeakAndError) {
  const double dt = 1e-3;
  MetricSamples s;
  for (long k = 0; k < 2000; ++k) {
    const double t = k * dt;
    const Eigen::Vector3d f = (t >= 0.5 && t < 1.5) ? Eigen::Vector3d(0, -12, 0) : Eigen::Vector3d::Zero();
    s.push(t, Eigen::Vector3d(0, 0, 0.7), kNaN, 0.9 * f, f);
  }
  MetricsSettings ms;
  ms.t0 = 0.0;
  ms.t1 = 2.0;
  const auto m = computeMetrics(s, ms, 1.5, dt);
  ASSERT_TRUE(m.has_estimate);
  EXPECT_NEAR(m.true_force_mean.y(), -6.0, 1e-9);  // pushed half of the window
  EXPECT_NEAR(m.est_force_mean.y(), -5.4, 1e-9);
  EXPECT_NEAR(m.true_force_peak, 12.0, 1e-12);
  EXPECT_NEAR(m.est_force_peak, 10.8, 1e-12);
  EXPECT_NEAR(m.est_force_error_rms, 1.2 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(m.settling_time, 0.0, 1e-12);  // the CoM never moved
}

TEST(Metrics, EmptyWindowGivesNoNumbers) {
  MetricSamples s;
  s.push(0.0, Eigen::Vector3d::Zero(), kNaN, kNaN, Eigen::Vector3d::Zero());
  MetricsSettings ms;
  ms.t0 = 10;
  ms.t1 = 15;
  const auto m = computeMetrics(s, ms, NAN, 1e-3);
  EXPECT_TRUE(std::isnan(m.iae));
  EXPECT_FALSE(m.window_complete);
}
