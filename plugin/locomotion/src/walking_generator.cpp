// The contact state machine and the per-tick walking reference.
#include <pushbench/locomotion/walking_generator.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pb::locomotion {

const char* phaseName(Phase p) {
  switch (p) {
    case Phase::kInitialStand: return "initial_stand";
    case Phase::kTransfer: return "transfer";
    case Phase::kLiftOff: return "lift_off";
    case Phase::kSwing: return "swing";
    case Phase::kFinalStand: return "final_stand";
  }
  return "?";
}

WalkingInput standingInput(const Eigen::Vector3d& feet_centre, double yaw, double width, double com_height) {
  WalkingInput in;
  const Eigen::Quaterniond q = yawRotation(yaw);
  const Eigen::Vector3d lat = q * Eigen::Vector3d(0, 0.5 * width, 0);
  in.foot_pos[kLeft] = feet_centre + lat;
  in.foot_pos[kRight] = feet_centre - lat;
  in.foot_quat[kLeft] = in.foot_quat[kRight] = in.pelvis_quat = toWxyz(q);
  in.com_pos = feet_centre + Eigen::Vector3d(0, 0, com_height);
  return in;
}

WalkingInput trackedInput(double t, const WalkingReference& r) {
  WalkingInput in;
  in.time = t;
  in.com_pos = r.com.pos;
  in.com_vel = r.com.vel;
  for (Side s : {kLeft, kRight}) {
    in.foot_pos[s] = r.foot[s].pos;
    in.foot_quat[s] = r.foot[s].quat;
  }
  in.pelvis_quat = r.pelvis_quat;
  return in;
}

namespace {
WalkingConfig checked(const WalkingConfig& c, double gravity) {
  auto bad = [](const std::string& what) { throw WalkingConfigError("walking: " + what); };
  if (!(gravity > 0.0)) bad("gravity must be > 0");
  if (c.steps < 1) bad("steps must be >= 1");
  if (!(c.t_ss > 0.0) || !(c.t_ds > 0.0)) bad("t_ss and t_ds must be > 0");
  if (!(c.alpha > 0.0 && c.alpha < 1.0)) bad("alpha must lie in (0, 1)");
  if (!(c.settle >= 0.0 && c.settle < 1.0)) bad("settle must lie in [0, 1)");
  if (!(c.com_height > 0.0)) bad("com_height must be > 0");
  if (!(c.nominal_cap > 0.0)) bad("nominal_cap must be > 0");
  if (c.stand_time > c.start_time) bad("stand_time must not exceed start_time");
  if (!(c.dcm_velocity_filter > 0.0 && c.dcm_velocity_filter <= 1.0)) bad("dcm_velocity_filter must lie in (0, 1]");
  return c;
}
}  // namespace

WalkingGenerator::WalkingGenerator(const WalkingConfig& cfg, double gravity)
    : cfg_(checked(cfg, gravity)),
      b_(std::sqrt(cfg.com_height / gravity)),
      planner_(footstepCount(cfg) + 2) {
  timing_.b = b_;
  timing_.t_ss = cfg_.t_ss;
  timing_.t_ds = cfg_.t_ds;
  timing_.alpha = cfg_.alpha;
  // Time for the DCM-driven CoM to cover the fraction `settle` of its last move: e^{-T/b} = 1 - settle.
  timing_.settle = -b_ * std::log(1.0 - cfg_.settle);
  const auto m = static_cast<std::size_t>(footstepCount(cfg_));
  steps_.reserve(m);
  vrps_.resize(m + 2);
  liftoff_t_.resize(m);
  touchdown_t_.resize(m);
  reset();
}

void WalkingGenerator::reset() {
  started_ = walking_ = false;
  phase_ = Phase::kInitialStand;
  next_ = 0;
  early_ = late_ = 0;
  waiting_ = false;
  steps_.clear();
  std::fill(liftoff_t_.begin(), liftoff_t_.end(), std::numeric_limits<double>::quiet_NaN());
  std::fill(touchdown_t_.begin(), touchdown_t_.end(), std::numeric_limits<double>::quiet_NaN());
  xi_dot_filt_.setZero();
  leaning_ = false;
  lean_.setZero();
  lean_com_.setZero();
  ref_ = WalkingReference();
}

FootPose WalkingGenerator::measuredFoot(const WalkingInput& in, Side s) const {
  return FootPose{in.foot_pos[s], fromWxyz(in.foot_quat[s])};
}

bool WalkingGenerator::landed(const WalkingInput& in, const Footstep& f) const {
  if (cfg_.touchdown == Touchdown::kForce) return std::abs(in.foot_normal_force[f.side]) >= cfg_.touchdown_force;  // NaN: false
  return in.foot_pos[f.side].z() - f.pose.position.z() <= cfg_.touchdown_tolerance;
}

void WalkingGenerator::firstTick(const WalkingInput& in) {
  for (Side s : {kLeft, kRight}) {
    hold_[s] = measuredFoot(in, s);
    cap_[s].hold(cfg_.nominal_cap);
    w_contact_[s].hold(cfg_.w_contact_stance);
    w_task_[s].hold(cfg_.w_foot_stance);
  }
  stand_t0_ = in.time;
  stand_from_ = in.com_pos;
  stand_to_ = 0.5 * (hold_[kLeft].position + hold_[kRight].position) + Eigen::Vector3d(0, 0, cfg_.com_height);
  const Eigen::Quaterniond qp = fromWxyz(in.pelvis_quat);
  pelvis_.set(in.time, 0.0, qp, qp);
  xi_meas_ = in.com_pos + b_ * in.com_vel;
  xi_dot_filt_.setZero();
  last_t_ = in.time;
  phase_t0_ = in.time;
  started_ = true;
}

void WalkingGenerator::estimateDcm(const WalkingInput& in) {
  const Eigen::Vector3d xi = in.com_pos + b_ * in.com_vel;
  const double dt = in.time - last_t_;
  if (dt > 0.0) {
    const double beta = cfg_.dcm_velocity_filter;
    xi_dot_filt_ = (1.0 - beta) * xi_dot_filt_ + beta * (xi - xi_meas_) / dt;
  }
  xi_meas_ = xi;
}

void WalkingGenerator::updateLean(const WalkingInput& in, const Eigen::Vector3d& plan_dcm) {
  // From the walk start on: before it the robot is getting into its start pose, possibly held
  // (a harness is an external force that grows as the robot leans into it).
  Eigen::Vector3d a(in.external_acceleration.x(), in.external_acceleration.y(), 0.0);
  if (phase_ == Phase::kInitialStand) a.setZero();
  if (!leaning_ && a.isZero(0.0)) return;  // never pushed: the reference stays the plan's, bit for bit
  leaning_ = true;
  // LIP with an external acceleration a: x_ddot = (x - p)/b^2 + a = (x - (p - b^2 a))/b^2. A plan
  // whose VRPs are shifted by -b^2 a keeps the CoP on the planned VRPs; the shift of every VRP
  // shifts the DCM by the same amount, and the CoM follows the DCM through x_dot = (xi - x)/b (38),
  // integrated exactly for a shift held over the tick.
  lean_ = -b_ * b_ * a;
  if (have_soles_ && walking_ && phase_ == Phase::kSwing) boundLeanBySole(plan_dcm);
  const double dt = in.time - last_t_;
  if (dt > 0.0) lean_com_ += (1.0 - std::exp(-dt / b_)) * (lean_ - lean_com_);
}

void WalkingGenerator::setSoles(const Sole& left, const Sole& right) {
  for (const Sole* so : {&left, &right})
    if (!(so->half_length > 0.0) || !(so->half_width > 0.0) || !so->center.allFinite())
      throw WalkingConfigError("walking: setSoles: a sole needs positive, finite half extents");
  sole_[kLeft] = left;
  sole_[kRight] = right;
  have_soles_ = true;
}

// Single support: a push that stops leaves the robot on the stance sole alone, so the lean may
// not carry the DCM beyond that sole less lean_margin: per axis of the sole, into [-h, h] about its
// centre, while the plan's own DCM is inside it. While the plan's DCM is still on its way onto the
// sole (outside it) the lean is left whole: bounding it there, toward the sole as well, made the
// walk through a 100 N push from +y fall (docs/locomotion.md "Lean").
void WalkingGenerator::boundLeanBySole(const Eigen::Vector3d& plan_dcm) {
  const Side stance = otherSide(steps_[static_cast<std::size_t>(next_)].side);
  const FootPose& f = hold_[stance];
  const Sole& so = sole_[stance];
  const Eigen::Matrix3d R = f.orientation.toRotationMatrix();
  const Eigen::Vector3d plan = R.transpose() * (plan_dcm - f.position);
  Eigen::Vector3d lean = R.transpose() * lean_;
  const double half[2] = {so.half_length - cfg_.lean_margin, so.half_width - cfg_.lean_margin};
  for (int k = 0; k < 2; ++k) {
    const double p = plan[k] - so.center[k];
    if (half[k] > 0.0 && std::abs(p) <= half[k]) lean[k] = std::clamp(lean[k], -half[k] - p, half[k] - p);
  }
  lean.z() = 0.0;
  lean_ = R * lean;
  lean_.z() = 0.0;
}

void WalkingGenerator::comReferenceAt(double t, ComState& com, DcmState& dcm) const {
  if (walking_) {
    planner_.com(t - plan_t0_, com);
    planner_.dcm(t - plan_t0_, dcm);
    return;
  }
  // Initial stand: quintic min-jerk from the first measured CoM to mid-feet + Dz.
  const Eigen::Vector3d d = stand_to_ - stand_from_;
  const double T = cfg_.stand_time;
  const double u = T > 0.0 ? std::clamp((t - stand_t0_) / T, 0.0, 1.0) : 1.0;
  const bool moving = T > 0.0 && u > 0.0 && u < 1.0;
  const double s = u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
  const double sd = moving ? 30.0 * u * u * (1.0 - u) * (1.0 - u) / T : 0.0;
  const double sdd = moving ? 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u) / (T * T) : 0.0;
  com.pos = stand_from_ + s * d;
  com.vel = sd * d;
  com.acc = sdd * d;
  dcm.pos = com.pos + b_ * com.vel;
  dcm.vel = com.vel + b_ * com.acc;
}

void WalkingGenerator::enterTransfer(const WalkingInput& in, double t, double first_transfer) {
  ComState com_old;
  DcmState dcm_old;
  comReferenceAt(t, com_old, dcm_old);

  const Eigen::Vector3d up(0, 0, cfg_.com_height);
  const int total = static_cast<int>(steps_.size());
  const int m = total - next_;  // swings left
  int n = 0;
  if (m == 0) {
    vrps_[n++] = 0.5 * (hold_[kLeft].position + hold_[kRight].position) + up;
  } else {
    const Side stance = otherSide(steps_[static_cast<std::size_t>(next_)].side);
    vrps_[n++] = hold_[stance].position + up;
    for (int j = next_; j <= total - 2; ++j) vrps_[n++] = steps_[static_cast<std::size_t>(j)].pose.position + up;
    const Eigen::Vector3d& before_last =
        m >= 2 ? steps_[static_cast<std::size_t>(total - 2)].pose.position : hold_[stance].position;
    vrps_[n++] = 0.5 * (steps_[static_cast<std::size_t>(total - 1)].pose.position + before_last) + up;
  }

  const bool measured = cfg_.replan_from == ReplanFrom::kMeasured;
  // The plan lives in the unleaned frame: a measured state enters it less the lean.
  const Eigen::Vector3d xi0 = measured ? Eigen::Vector3d(xi_meas_ - lean_) : dcm_old.pos;
  const Eigen::Vector3d xid0 = measured ? xi_dot_filt_ : dcm_old.vel;
  // The new CoM reference x(0) = com0 has x + b xdot = xi0 (eq. 37) whatever com0 is, so com0 only
  // chooses how the start DCM is split between position and velocity. The authors' code put all of
  // it into the position (x = xi0 at rest), b xdot away from a moving CoM: 6.6 cm at a walking
  // touchdown. kReference and kMeasuredDcm keep the position and let the velocity take the rest.
  Eigen::Vector3d com0 = com_old.pos;
  if (cfg_.com_restart == ComRestart::kMeasuredCom) com0 = in.com_pos - lean_com_;
  if (cfg_.com_restart == ComRestart::kMeasuredDcmLiteral) com0 = xi0;
  planner_.plan(timing_, xi0, xid0, com0, first_transfer, vrps_.data(), n);
  plan_t0_ = t;
  walking_ = true;

  phase_ = Phase::kTransfer;
  phase_t0_ = t;
  phase_t1_ = m >= 1 ? t + first_transfer + cfg_.t_ds : t + planner_.duration();
  const double ramp = cfg_.alpha * cfg_.t_ds;
  for (Side s : {kLeft, kRight}) {
    cap_[s].start(t, cap_[s].value(t), cfg_.nominal_cap, cfg_.nominal_cap / ramp);
    w_contact_[s].start(t, w_contact_[s].value(t), cfg_.w_contact_stance, ramp);
    w_task_[s].start(t, w_task_[s].value(t), cfg_.w_foot_stance, ramp);
  }
}

void WalkingGenerator::enterLiftOff(double t) {
  const Side s = steps_[static_cast<std::size_t>(next_)].side;
  const double ramp = (1.0 - cfg_.alpha) * cfg_.t_ds;
  phase_ = Phase::kLiftOff;
  phase_t0_ = t;
  phase_t1_ = t + ramp;
  cap_[s].start(t, cap_[s].value(t), 0.0, cfg_.nominal_cap / ramp);
  w_contact_[s].start(t, w_contact_[s].value(t), cfg_.w_contact_swing, ramp);
  w_task_[s].start(t, w_task_[s].value(t), cfg_.w_foot_swing, ramp);
}

void WalkingGenerator::enterSwing(const WalkingInput& in, double t) {
  const Footstep& f = steps_[static_cast<std::size_t>(next_)];
  const Side s = f.side;
  phase_ = Phase::kSwing;
  phase_t0_ = t;
  phase_t1_ = t + cfg_.t_ss;
  waiting_ = false;
  cap_[s].hold(0.0);
  w_contact_[s].hold(cfg_.w_contact_swing);
  w_task_[s].hold(cfg_.w_foot_swing);
  // From the measured lift-off pose, so the swing reference starts where the foot is.
  swing_.set(t, cfg_.t_ss, measuredFoot(in, s), f.pose, cfg_.swing_height);
  // Pelvis: upright, turning to the mean heading of the stance foot and the target.
  Eigen::Quaterniond q;
  Eigen::Vector3d w, wd;
  pelvis_.evaluate(t, q, w, wd);
  const double y1 = yawOf(hold_[otherSide(s)].orientation), y2 = yawOf(f.pose.orientation);
  const double yaw = std::atan2(std::sin(y1) + std::sin(y2), std::cos(y1) + std::cos(y2));
  pelvis_.set(t, cfg_.t_ss, q, yawRotation(yaw));
  liftoff_t_[static_cast<std::size_t>(next_)] = t;
}

bool WalkingGenerator::advance(const WalkingInput& in) {
  const double t = in.time;
  switch (phase_) {
    case Phase::kInitialStand:
      if (t < cfg_.start_time) return false;
      {
        const double t0 = std::max(cfg_.start_time, stand_t0_);
        for (Side s : {kLeft, kRight}) hold_[s] = measuredFoot(in, s);
        frame_ = buildFootstepPlan(cfg_, hold_[kLeft], hold_[kRight], steps_);
        next_ = 0;
        enterTransfer(in, t0, cfg_.initial_transfer);
      }
      return true;
    case Phase::kTransfer:
      if (t < phase_t1_) return false;
      if (next_ < static_cast<int>(steps_.size())) {
        enterLiftOff(phase_t1_);
      } else {
        phase_ = Phase::kFinalStand;
        phase_t0_ = phase_t1_;
        phase_t1_ = std::numeric_limits<double>::infinity();
      }
      return true;
    case Phase::kLiftOff:
      if (t < phase_t1_) return false;
      enterSwing(in, phase_t1_);
      return true;
    case Phase::kSwing: {
      const Footstep& f = steps_[static_cast<std::size_t>(next_)];
      const bool down = landed(in, f);
      const double late = t - phase_t1_;
      double td = t;
      if (late >= 0.0) {
        // Past the planned end: land, unless the extension lets a foot that has not landed
        // come down first (the reference holds the target at rest meanwhile).
        if (!down && late < cfg_.touchdown_extension) {
          waiting_ = true;
          return false;
        }
        if (waiting_) {
          ++late_;
        } else {
          td = phase_t1_;
        }
      } else {
        if (t - phase_t0_ < cfg_.touchdown_after * cfg_.t_ss || !down) return false;
        if (cfg_.touchdown == Touchdown::kTime) {
          // Landed early by height only while the reference is still above the band: a foot
          // that tracks its reference enters the band with it and lands on time, so tracking
          // alone never shortens a step. A force needs no such guard: only the ground makes it.
          FootMotion planned;
          swing_.evaluate(t, planned);
          if (planned.pos.z() - f.pose.position.z() <= cfg_.touchdown_tolerance) return false;
        }
        ++early_;
      }
      hold_[f.side] = measuredFoot(in, f.side);
      touchdown_t_[static_cast<std::size_t>(next_)] = td;
      ++next_;
      enterTransfer(in, td, (cfg_.alpha - 1.0) * cfg_.t_ds);
      return true;
    }
    case Phase::kFinalStand:
      return false;
  }
  return false;
}

void WalkingGenerator::fill(const WalkingInput& in) {
  const double t = in.time;
  WalkingReference& r = ref_;
  r.time = t;
  r.phase = phase_;
  r.step = walking_ ? next_ : -1;
  r.phase_time = t - phase_t0_;
  const bool moving = phase_ == Phase::kLiftOff || phase_ == Phase::kSwing;
  const Side swing_side = moving ? steps_[static_cast<std::size_t>(next_)].side : kLeft;
  r.swing_side = moving ? static_cast<int>(swing_side) : -1;
  // r.com and r.dcm hold the plan's reference at t (update()); the lean goes on top.
  if (leaning_) {
    const Eigen::Vector3d v = (lean_ - lean_com_) / b_;  // the shifted CoM's velocity, (38)
    r.com.pos += lean_com_;
    r.com.vel += v;
    r.com.acc -= v / b_;
    r.dcm.pos += lean_;
    r.lean = lean_;
  }
  r.dcm_measured = xi_meas_;
  for (Side s : {kLeft, kRight}) {
    FootReference& f = r.foot[s];
    if (phase_ == Phase::kSwing && s == swing_side) {
      FootMotion m;
      swing_.evaluate(t, m);
      f.pos = m.pos;
      f.quat = toWxyz(m.quat);
      f.lin_vel = m.lin_vel;
      f.ang_vel = m.ang_vel;
      f.lin_acc = m.lin_acc;
      f.ang_acc = m.ang_acc;
      f.in_contact = 0;
    } else {
      f.pos = hold_[s].position;
      f.quat = toWxyz(hold_[s].orientation);
      f.lin_vel.setZero();
      f.ang_vel.setZero();
      f.lin_acc.setZero();
      f.ang_acc.setZero();
      f.in_contact = 1;
    }
    f.normal_force_cap = cap_[s].value(t);
    f.contact_weight = w_contact_[s].value(t);
    f.task_weight = w_task_[s].value(t);
  }
  Eigen::Quaterniond q;
  pelvis_.evaluate(t, q, r.pelvis_ang_vel, r.pelvis_ang_acc);
  r.pelvis_quat = toWxyz(q);
  r.touchdowns_early = early_;
  r.touchdowns_late = late_;
}

const WalkingReference& WalkingGenerator::update(const WalkingInput& in) {
  if (!started_) firstTick(in);
  estimateDcm(in);
  // Several transitions can fall in one tick only with phases shorter than a tick.
  for (int k = 0; k < 8 && advance(in); ++k) {
  }
  // After the transitions: a replan in them subtracted the lean the measured state was tracking
  // (the last tick's), and the bound by the stance sole is that of the phase now in force.
  comReferenceAt(in.time, ref_.com, ref_.dcm);
  updateLean(in, ref_.dcm.pos);
  fill(in);
  last_t_ = in.time;
  return ref_;
}

}  // namespace pb::locomotion
