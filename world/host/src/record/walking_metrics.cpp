// Walking metrics (walking_metrics.hpp; docs/cli.md "walking"). The CoM sum is
// a rectangle rule at the control period, as in metrics.cpp.
#include "pushbench/host/record/walking_metrics.hpp"

#include <pushbench/telemetry_names.h>

#include <algorithm>
#include <cmath>

namespace pb::host {

namespace {

long indexOf(const std::vector<std::string>& names, const std::string& name) {
  auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<long>(it - names.begin());
}

// Steps beyond this many still count; only their list entry allocates.
constexpr std::size_t kReservedSteps = 128;

}  // namespace

WalkingMeter::WalkingMeter(const std::vector<std::string>& telemetry, const std::vector<std::string>& feet, double dt)
    : dt_(dt), names_(feet), feet_(feet.size()) {
  phase_ = indexOf(telemetry, PB_TM_WALK_PHASE);
  step_ = indexOf(telemetry, PB_TM_WALK_STEP);
  const char* des[3] = {PB_TM_COM_DES_X, PB_TM_COM_DES_Y, PB_TM_COM_DES_Z};
  for (int a = 0; a < 3; ++a) com_des_[a] = indexOf(telemetry, des[a]);
  feet_available_ = !feet.empty();
  const char* axis[3] = {".x", ".y", ".z"};
  for (std::size_t f = 0; f < feet.size(); ++f) {
    Foot& foot = feet_[f];
    foot.contact = indexOf(telemetry, PB_TM_WALK_CONTACT_PREFIX + feet[f]);
    for (int a = 0; a < 3; ++a) foot.target[a] = indexOf(telemetry, PB_TM_WALK_TARGET_PREFIX + feet[f] + axis[a]);
    feet_available_ = feet_available_ && foot.contact >= 0 && foot.target[0] >= 0 && foot.target[1] >= 0 && foot.target[2] >= 0;
  }
  steps_.reserve(kReservedSteps);
  step_foot_.reserve(kReservedSteps);
}

void WalkingMeter::push(double t, const double* tm, const Eigen::Vector3d& com, const WalkingFootSample* feet, bool fallen) {
  if (!enabled() || fallen_) return;
  if (fallen) {
    fallen_ = true;
    return;
  }
  const double phase = tm[phase_];
  if (!started_) {
    if (!(phase >= PB_WALK_PHASE_TRANSFER)) return;  // still in the initial stand (or NaN)
    started_ = true;
    t0_ = t;
    for (std::size_t f = 0; feet_available_ && f < feet_.size(); ++f) {
      Foot& foot = feet_[f];
      foot.was_contact = tm[foot.contact] > 0.5;
      foot.in_stance = foot.was_contact;
      foot.anchor = feet[f].pos;
      foot.step = -1;
      if (foot.in_stance) foot.initial_slip = 0.0;
    }
  }
  t_last_ = t;
  if (step_ >= 0 && std::isfinite(tm[step_])) swings_ended_ = static_cast<int>(tm[step_]);
  if (!final_ && phase == PB_WALK_PHASE_FINAL_STAND) {
    final_ = true;
    t_final_ = t;
    swings_planned_ = swings_ended_;
  }
  if (com_des_[0] >= 0 && com_des_[1] >= 0 && com_des_[2] >= 0) {
    const double e = (Eigen::Vector3d(tm[com_des_[0]], tm[com_des_[1]], tm[com_des_[2]]) - com).norm();
    if (final_) {
      final_err_ = e;
    } else {
      iae_ += e * dt_;
      err_max_ = std::max(err_max_, e);  // NaN-safe: a NaN e leaves err_max_ unchanged, the IAE turns NaN
    }
  }
  for (std::size_t f = 0; feet_available_ && f < feet_.size(); ++f) {
    Foot& foot = feet_[f];
    const WalkingFootSample& s = feet[f];
    const bool contact = tm[foot.contact] > 0.5;
    if (foot.was_contact && !contact) {  // lift-off: the stance ends
      foot.in_stance = false;
      foot.pending = false;
    } else if (!foot.was_contact && contact) {  // the plan's touchdown
      WalkingStep st;
      st.index = static_cast<int>(steps_.size());
      st.touchdown_time = t;
      st.planned = {tm[foot.target[0]], tm[foot.target[1]], tm[foot.target[2]]};
      steps_.push_back(st);
      step_foot_.push_back(static_cast<int>(f));
      foot.step = st.index;
      foot.pending = true;
    }
    if (foot.pending && s.ground) {  // landed: the stance (and its slip) starts here
      WalkingStep& st = steps_[static_cast<std::size_t>(foot.step)];
      st.landed_time = t;
      st.landed = s.pos;
      st.placement_error = (s.pos - st.planned).norm();
      st.stance_slip = 0.0;
      foot.pending = false;
      foot.in_stance = true;
      foot.anchor = s.pos;
    }
    if (foot.in_stance) {
      const double slip = (s.pos - foot.anchor).head<2>().norm();
      double& worst = foot.step < 0 ? foot.initial_slip : steps_[static_cast<std::size_t>(foot.step)].stance_slip;
      worst = std::max(worst, slip);
    }
    foot.was_contact = contact;
    foot.ground = s.ground;
  }
}

WalkingMetrics WalkingMeter::result(double fall_time) const {
  WalkingMetrics m;
  m.available = enabled();
  if (!m.available) return m;
  m.feet_available = feet_available_;
  m.feet = names_;
  m.fell = fallen_ || std::isfinite(fall_time);
  m.reached_final_stand = final_;
  m.swings_planned = swings_planned_;
  m.swings_ended = swings_ended_;
  auto fail = [&m](const char* check, bool ok) {
    if (!ok) m.failed_checks.push_back(check);
  };
  fail("walk_started", started_);
  fail("not_fallen", !m.fell);
  fail("final_stand", final_);
  if (started_) {
    m.walk_t0 = t0_;
    m.walk_t1 = final_ ? t_final_ : t_last_ + dt_;
  }
  const bool com_available = com_des_[0] >= 0 && com_des_[1] >= 0 && com_des_[2] >= 0;
  if (!com_available) {
    m.unchecked.push_back("final_com");
  } else if (started_) {
    m.com_iae = iae_;
    m.com_error_max = err_max_;
    if (final_) {
      m.final_com_error = final_err_;
      fail("final_com", final_err_ <= m.tolerances.final_com);
    }
  }
  if (!feet_available_) {
    for (const char* c : {"steps_landed", "placement", "slip", "feet_on_ground"}) m.unchecked.push_back(c);
    m.completed = m.failed_checks.empty();
    return m;
  }
  m.steps = steps_;
  int landed = 0;
  double placement = NAN, slip = NAN;
  auto worst = [](double& acc, double v) {
    if (std::isfinite(v)) acc = std::isnan(acc) ? v : std::max(acc, v);
  };
  for (std::size_t k = 0; k < m.steps.size(); ++k) {
    WalkingStep& st = m.steps[k];
    st.foot = names_[static_cast<std::size_t>(step_foot_[k])];
    if (std::isfinite(st.landed_time)) ++landed;
    worst(placement, st.placement_error);
    worst(slip, st.stance_slip);
  }
  for (const Foot& foot : feet_) {
    m.initial_slip.push_back(foot.initial_slip);
    worst(slip, foot.initial_slip);
  }
  m.steps_completed = landed;
  m.placement_error_max = placement;
  m.slip_max = slip;
  fail("steps_landed", landed == static_cast<int>(m.steps.size()) && (m.swings_planned < 0 || landed == m.swings_planned));
  fail("placement", !(placement > m.tolerances.placement));
  fail("slip", !(slip > m.tolerances.slip));
  if (final_) {
    bool on_ground = true;
    for (const Foot& foot : feet_) on_ground = on_ground && foot.ground && foot.was_contact;
    fail("feet_on_ground", on_ground);
  }
  m.completed = m.failed_checks.empty();
  return m;
}

}  // namespace pb::host
