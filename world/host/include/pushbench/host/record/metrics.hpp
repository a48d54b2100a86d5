// Run metrics (docs/scenarios.md "Metrics"): IAE (paper eq. 36), d_max^CoM,
// CoM range per axis, peak deviation, settling time, CoM error RMS, and the
// external-force estimate against the true applied force.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "pushbench/host/scenario/scenario.hpp"

namespace pb::host {

// One sample per control tick, at the tick's start time.
struct MetricSamples {
  void reserve(std::size_t n);
  void push(double t, const Eigen::Vector3d& com, const Eigen::Vector3d& com_des, const Eigen::Vector3d& est_force,
            const Eigen::Vector3d& true_force);
  std::vector<double> t;
  std::vector<Eigen::Vector3d> com;         // [m] world, from the simulated bodies
  std::vector<Eigen::Vector3d> com_des;     // controller's telemetry com.des.*; NaN if not published
  std::vector<Eigen::Vector3d> est_force;   // controller's telemetry est.force.*; NaN if not published
  std::vector<Eigen::Vector3d> true_force;  // [N] sum of the applied disturbance forces
};

// NaN means "not available" (written as null).
struct Metrics {
  double window_t0 = 0, window_t1 = 0;  // the window actually covered by samples
  bool window_complete = false;         // the run reached the end of the window
  bool reference_from_controller = false;  // com.des.* was published
  double iae = NAN;                     // [m s] eq. (36)
  double d_max = NAN;                   // [m] max ||CoM - CoM(t0)||
  Eigen::Vector3d com_range = Eigen::Vector3d::Constant(NAN);  // [m] max - min per axis
  double peak_deviation = NAN;          // [m] max ||CoM_ref - CoM||
  double settling_time = NAN;           // [s] after the last disturbance ends
  double com_error_rms = NAN;           // [m] over the rms window
  bool has_estimate = false;
  Eigen::Vector3d est_force_mean = Eigen::Vector3d::Constant(NAN), true_force_mean = Eigen::Vector3d::Constant(NAN);
  double est_force_peak = NAN, true_force_peak = NAN;  // [N] max norm over the window
  double est_force_error_rms = NAN;                    // [N] RMS of ||F_est - F_true||
};

// `disturbance_end` is the time the last disturbance ends (NaN if none); `dt` the control period.
Metrics computeMetrics(const MetricSamples& s, const MetricsSettings& settings, double disturbance_end, double dt);

}  // namespace pb::host
