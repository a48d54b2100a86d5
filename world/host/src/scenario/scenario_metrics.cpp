#include "scenario_metrics.hpp"

#include <cmath>

#include "scenario_values.hpp"

namespace pb::host {

MetricsSettings parseMetrics(const Value& m, double duration) {
  MetricsSettings s;
  s.t1 = duration;
  s.rms_t1 = duration;
  if (m.defined()) {
    m.allowKeys({"window", "settling_band", "rms_window"});
    window(m, "window", s.t0, s.t1);
    s.settling_band = m.number("settling_band", s.settling_band, pb::config::above(0.0));
    s.rms_t0 = s.t0;
    s.rms_t1 = s.t1;
    window(m, "rms_window", s.rms_t0, s.rms_t1);
  }
  if (std::isinf(s.t1)) s.t1 = duration;
  if (std::isinf(s.rms_t1)) s.rms_t1 = duration;
  return s;
}

}  // namespace pb::host
