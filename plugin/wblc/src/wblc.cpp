// The fixed-gain WBLC tick (Section 2.1, eqs. 1-6).
#include "pushbench/wblc/wblc.hpp"

#include <pushbench/sdk/config.hpp>
#include <pushbench/telemetry_names.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace pb::wblc {

namespace pm = pb::model;

int Telemetry::add(const std::string& name) {
  names_.push_back(name);
  values_.push_back(0.0);
  return static_cast<int>(names_.size()) - 1;
}

Wblc::Wblc(const WblcConfig& config, pm::Model model, double control_period)
    : cfg_(config), model_(std::move(model)), data_(model_), dt_(control_period) {
  const pb::config::Source src = cfg_.places();
  if (!(control_period > 0.0) || !std::isfinite(control_period))
    throw ConfigError(src.file() + ": control_period: must be a positive number");
  nq_ = model_.nq;
  nv_ = model_.nv;
  nj_ = model_.nj;
  buildGains();
  buildContacts();
  const std::vector<int> dims = buildTasks();
  buildWalking();
  com_ref_.configure(cfg_.com);
  buildQp(dims);
  buildBuffers();
  buildTelemetry();
}

// The construction steps, in the order the constructor runs them; each reads what the previous ones built.

// Joint PD and QP gains in model joint order.
void Wblc::buildGains() {
  const pb::config::Source src = cfg_.places();
  const auto& jn = model_.joint_names;
  kp_ = resolveGains(cfg_.kp, jn, src, "joint_pd.kp");
  kd_ = resolveGains(cfg_.kd, jn, src, "joint_pd.kd");
  kp_h_nominal_ = resolveGains(cfg_.kp_h, jn, src, "qp.kp_h");
  kd_h_nominal_ = resolveGains(cfg_.kd_h, jn, src, "qp.kd_h");
  kp_h_ = kp_h_nominal_;
  kd_h_ = kd_h_nominal_;
}

// Contact slots: frame, type, offsets into the stacked forces and cone rows.
void Wblc::buildContacts() {
  const pb::config::Source src = cfg_.places();
  for (std::size_t i = 0; i < cfg_.contacts.size(); ++i) {
    const ContactConfig& c = cfg_.contacts[i];
    ContactSlot s;
    s.frame_id = model_.frameId(c.frame);
    if (s.frame_id < 0)
      throw ConfigError(src.at("contacts.list." + std::to_string(i) + ".frame") + ": '" + c.frame + "' is not a frame of the model");
    s.type = c.type;
    s.offset = nc_;
    s.rows_offset = ncr_;
    if (c.type == ContactType::Surface) s.cwc_local = surfaceWrenchCone(c.mu, c.half_length, c.half_width, c.center);
    nc_ += contactDim(c.type);
    ncr_ += contactRows(c.type);
    slots_.push_back(s);
  }
  cap_external_.assign(cfg_.contacts.size(), std::numeric_limits<double>::quiet_NaN());
  kin_on_.assign(cfg_.contacts.size(), 1);
}

// Tasks in hierarchy order and their per-tick state; returns their dimensions.
std::vector<int> Wblc::buildTasks() {
  const pb::config::Source src = cfg_.places();
  std::vector<int> dims;
  for (std::size_t k = 0; k < cfg_.tasks.size(); ++k) {
    task_objs_.push_back(makeTask(cfg_.tasks[k], model_, src, static_cast<int>(k)));
    Task& task = *task_objs_.back();
    // Eq. (4) as printed (task_feedback off): the reference task acceleration alone.
    task.feedback = cfg_.task_feedback;
    TaskState st;
    st.resize(task.dim(), nv_);
    dims.push_back(st.dim);
    tasks_.push_back(st);
    if (auto* com = dynamic_cast<TaskCom*>(&task); com && com_task_ < 0) {
      com_task_ = static_cast<int>(k);
      com->setSource(&com_cfg_);
    }
  }
  return dims;
}

// The walking generator (config `walking:`) and the task references it drives.
void Wblc::buildWalking() {
  if (cfg_.walking) {
    try {
      walk_ = std::make_unique<pb::locomotion::WalkingGenerator>(cfg_.walk, -model_.gravity.z());
    } catch (const pb::locomotion::WalkingConfigError& e) {
      throw ConfigError(e.what());
    }
    for (int s = 0; s < 2; ++s) {
      walk_contact_[s] = contactIndex(cfg_.walk_contacts[s]);
      static_cast<PoseTask&>(task(taskIndex(cfg_.walk_foot_tasks[s]))).setSource(&foot_walk_[s]);
    }
    // Surface soles bound the walking lean (docs/locomotion.md "Lean").
    const ContactConfig& cl = cfg_.contacts[static_cast<std::size_t>(walk_contact_[0])];
    const ContactConfig& cr = cfg_.contacts[static_cast<std::size_t>(walk_contact_[1])];
    if (cl.type == ContactType::Surface && cr.type == ContactType::Surface) {
      auto sole = [](const ContactConfig& c) {
        pb::locomotion::Sole so;
        so.half_length = c.half_length;
        so.half_width = c.half_width;
        so.center = c.center.head<2>();
        return so;
      };
      walk_->setSoles(sole(cl), sole(cr));
    }
    static_cast<PoseTask&>(task(taskIndex(cfg_.walk_pelvis_task))).setSource(&pelvis_walk_);
    static_cast<TaskCom&>(task(com_task_)).setSource(&com_walk_);
  }
}

// The kinematic WBC and the contact QP (eqs. 3-6): sizes, solver, weights, torque limits.
void Wblc::buildQp(const std::vector<int>& dims) {
  const pb::config::Source src = cfg_.places();
  const auto& jn = model_.joint_names;
  kin_.resize(nv_, nc_, dims);
  DynamicWbcSizes sz;
  sz.nv = nv_;
  sz.nc = nc_;
  sz.contact_rows = ncr_;
  sz.torque_limits = cfg_.torque_limits;
  try {
    dyn_.configure(sz, cfg_.solver, cfg_.max_iterations);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(src.at("qp.solver") + ": " + e.what());
  }
  dyn_.w_qdd.setConstant(cfg_.w_qddot);
  dyn_.w_xc.setConstant(cfg_.w_contact_acc);
  for (const ContactSlot& s : slots_) {
    // World-axis weights; the normal component is world z (flat ground).
    dyn_.w_force.segment(s.offset, contactDim(s.type)).setConstant(cfg_.w_force);
    if (cfg_.w_force_x > 0.0) dyn_.w_force[s.offset] = cfg_.w_force_x;
    if (cfg_.w_force_y > 0.0) dyn_.w_force[s.offset + 1] = cfg_.w_force_y;
    dyn_.w_force[s.offset + 2] = cfg_.w_force_normal;
  }
  if (cfg_.torque_limits) {
    for (int j = 0; j < nj_; ++j) {
      const double lim = model_.effort_limit[j];
      if (!(lim > 0.0)) throw ConfigError(src.at("qp.torque_limits") + ": joint '" + jn[static_cast<std::size_t>(j)] + "' has no positive effort limit in the model");
      dyn_.tau_max[j] = lim;
    }
  }
}

// State and output buffers, sized once (step allocates nothing).
void Wblc::buildBuffers() {
  q_ = model_.neutral();
  v_.setZero(nv_);
  q_prev_ = q_;
  v_prev_ = v_;
  Jc_.setZero(nc_, nv_);
  Jc_kin_.setZero(nc_, nv_);
  Jcdot_v_.setZero(nc_);
  J6_.setZero(6, nv_);
  tau_ff_good_.setZero(nj_);
  pd_.setZero(nj_);
  pd_full_.setZero(nv_);
  mpd_.setZero(nv_);
  external_.setZero(nv_);
  b_external_.setZero(nv_);

  out_.q_des = q_;
  out_.qd_des.setZero(nv_);
  out_.qdd_des.setZero(nv_);
  out_.qdd_cmd.setZero(nv_);
  out_.dqdd.setZero(nv_);
  out_.qdd_star.setZero(nv_);
  out_.tau_ff.setZero(nj_);
  out_.tau_cmd.setZero(nj_);
  for (std::size_t i = 0; i < cfg_.contacts.size(); ++i) {
    ContactOutput co;
    co.frame = cfg_.contacts[i].frame;
    co.type = cfg_.contacts[i].type;
    out_.contacts.push_back(co);
  }
}

// Telemetry channels (fixed from here on).
void Wblc::buildTelemetry() {
  const auto& jn = model_.joint_names;
  t_tick_ = tel_.add("tick_us");
  t_status_ = tel_.add("qp.status");
  t_iter_ = tel_.add("qp.iterations");
  t_fail_ = tel_.add("qp.fail");
  t_solve_ = tel_.add("qp.solve_us");
  t_com_ = tel_.add("com.x");
  tel_.add("com.y");
  tel_.add("com.z");
  t_com_des_ = tel_.add(PB_TM_COM_DES_X);  // reserved names: the host's IAE reference
  tel_.add(PB_TM_COM_DES_Y);
  tel_.add(PB_TM_COM_DES_Z);
  t_fc_ = static_cast<int>(tel_.names().size());
  for (const ContactConfig& c : cfg_.contacts) {
    for (const char* a : {"x", "y", "z"}) tel_.add("fc." + c.frame + "." + a);
    if (c.type == ContactType::Surface)
      for (const char* a : {"tx", "ty", "tz"}) tel_.add("fc." + c.frame + "." + a);
  }
  t_kph_ = static_cast<int>(tel_.names().size());
  for (const auto& j : jn) tel_.add("gain.kp_h." + j);
  t_kdh_ = static_cast<int>(tel_.names().size());
  for (const auto& j : jn) tel_.add("gain.kd_h." + j);
  t_tauff_ = static_cast<int>(tel_.names().size());
  for (const auto& j : jn) tel_.add("tau_ff." + j);
  if (walk_) {
    t_walk_ = tel_.add(PB_TM_WALK_PHASE);
    for (const char* n : {PB_TM_WALK_STEP, "walk.dcm.x", "walk.dcm.y", "walk.cap.left", "walk.cap.right", "walk.w_xc.left",
                          "walk.w_xc.right"})
      tel_.add(n);
    // The reserved per-foot channels the host's walking metrics read (docs/abi.md "Reserved telemetry").
    for (int s = 0; s < 2; ++s) tel_.add(PB_TM_WALK_CONTACT_PREFIX + cfg_.walk_contacts[s]);
    for (int s = 0; s < 2; ++s)
      for (const char* a : {".x", ".y", ".z"}) tel_.add(PB_TM_WALK_TARGET_PREFIX + cfg_.walk_contacts[s] + a);
  }
}

RobotInput Wblc::makeInput() const {
  RobotInput in;
  in.q = model_.neutral();
  in.v.setZero(nv_);
  return in;
}

void Wblc::setQpGains(const Eigen::VectorXd& kp_h, const Eigen::VectorXd& kd_h) {
  if (kp_h.size() != nj_ || kd_h.size() != nj_) throw std::invalid_argument("wblc: setQpGains: expected " + std::to_string(nj_) + " gains");
  if (!kp_h.allFinite() || !kd_h.allFinite()) throw std::invalid_argument("wblc: setQpGains: non-finite gain");
  kp_h_ = kp_h;
  kd_h_ = kd_h;
}

void Wblc::setExternalForce(const Eigen::Ref<const Eigen::VectorXd>& f) {
  if (f.size() != nv_) throw std::invalid_argument("wblc: setExternalForce: expected " + std::to_string(nv_) + " entries");
  if (!f.allFinite()) throw std::invalid_argument("wblc: setExternalForce: non-finite force");
  external_ = f;
  external_on_ = true;
}

void Wblc::setJointGains(const Eigen::VectorXd& kp, const Eigen::VectorXd& kd) {
  if (kp.size() != nj_ || kd.size() != nj_) throw std::invalid_argument("wblc: setJointGains: expected " + std::to_string(nj_) + " gains");
  if (!kp.allFinite() || !kd.allFinite()) throw std::invalid_argument("wblc: setJointGains: non-finite gain");
  kp_ = kp;
  kd_ = kd;
}

void Wblc::reset(const RobotInput& in) {
  if (in.q.size() != nq_ || in.v.size() != nv_) throw std::invalid_argument("wblc: reset: state has the wrong size");
  for (const std::string& f : framesNeedingWrench()) {
    const int id = model_.frameId(f);
    bool found = false;
    for (const MeasuredWrench& w : in.wrenches) found = found || w.frame == id;
    if (!in.wrenches_measured || !found)
      throw std::invalid_argument("wblc: reset: walking.touchdown: force needs the measured wrench of '" + f +
                                  "' (pb_state.contact_wrench, ABI 1.2; the frame among the scenario's contacts.frames)");
  }
  if (!in.q.allFinite() || !in.v.allFinite()) throw std::invalid_argument("wblc: reset: non-finite state");
  q_ = in.q;
  v_ = in.v;
  q_prev_ = q_;
  v_prev_ = v_;
  external_on_ = false;
  external_.setZero();
  walk_in_.external_acceleration.setZero();
  pm::forwardKinematics(model_, data_, q_, v_);
  pm::centerOfMass(model_, data_);
  com_ref_.reset(data_.com);
  com_sample_.pos = data_.com;
  com_sample_.vel.setZero();
  com_sample_.acc.setZero();
  com_cfg_.set(com_sample_);
  for (auto& task : task_objs_) task->hold(model_, data_, q_);
  if (walk_) walk_->reset();
  have_good_ = false;
  out_.q_des = q_;
  out_.qd_des.setZero();
  out_.qdd_des.setZero();
  out_.com = data_.com;
  out_.com_des = data_.com;
}

void Wblc::evaluateTasks(double t) {
  if (com_task_ >= 0) {
    // The configured CoM reference; the CoM task follows it unless another source is attached.
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    for (const ContactOutput& c : out_.contacts) center += c.point;
    if (!out_.contacts.empty()) center /= static_cast<double>(out_.contacts.size());
    com_ref_.evaluate(t, data_.com, center, com_sample_);
    com_cfg_.set(com_sample_);
  }
  for (std::size_t k = 0; k < tasks_.size(); ++k) task_objs_[k]->update(t, model_, data_, q_, v_, tasks_[k]);
  if (com_task_ >= 0) {
    const PointSample& r = static_cast<const TaskCom&>(*task_objs_[static_cast<std::size_t>(com_task_)]).reference();
    out_.com_des = r.pos;
    out_.vcom_des = r.vel;
    com_acc_ref_ = r.acc;
  }
}

std::vector<std::string> Wblc::framesNeedingWrench() const {
  if (!walk_ || cfg_.walk.touchdown != pb::locomotion::Touchdown::kForce) return {};
  return {cfg_.walk_contacts[0], cfg_.walk_contacts[1]};
}

void Wblc::readFootForces(const RobotInput& in) {
  for (int s = 0; s < 2; ++s) {
    walk_in_.foot_normal_force[s] = std::numeric_limits<double>::quiet_NaN();
    if (!in.wrenches_measured) continue;
    const int frame = slots_[static_cast<std::size_t>(walk_contact_[s])].frame_id;
    for (const MeasuredWrench& w : in.wrenches)
      if (w.frame == frame) walk_in_.foot_normal_force[s] = w.wrench[2];
  }
}

void Wblc::updateWalking(double t) {
  namespace pl = pb::locomotion;
  walk_in_.time = t;
  walk_in_.com_pos = data_.com;
  walk_in_.com_vel = data_.vcom;
  for (int s = 0; s < 2; ++s) {
    const ContactSlot& slot = slots_[static_cast<std::size_t>(walk_contact_[s])];
    const Eigen::Isometry3d X = pm::framePlacement(model_, data_, slot.frame_id);
    const Eigen::Quaterniond qf(X.rotation());
    walk_in_.foot_pos[s] = X.translation();
    walk_in_.foot_quat[s] = Eigen::Vector4d(qf.w(), qf.x(), qf.y(), qf.z());
  }
  walk_in_.pelvis_quat = q_.segment<4>(3);
  const pl::WalkingReference& r = walk_->update(walk_in_);
  com_walk_.set(r.com.pos, r.com.vel, r.com.acc);
  pelvis_walk_.set(Eigen::Vector3d::Zero(), r.pelvis_quat, Eigen::Vector3d::Zero(), r.pelvis_ang_vel,
                   Eigen::Vector3d::Zero(), r.pelvis_ang_acc);
  for (int s = 0; s < 2; ++s) {
    const pl::FootReference& f = r.foot[s];
    foot_walk_[s].set(f.pos, f.quat, f.lin_vel, f.ang_vel, f.lin_acc, f.ang_acc);
    const int i = walk_contact_[s];
    cap_external_[static_cast<std::size_t>(i)] = std::max(f.normal_force_cap, 0.0);
    setContactAccelerationWeight(i, f.contact_weight);
    setContactInKinematics(i, f.in_contact != 0);
  }
  int id = t_walk_;
  tel_.set(id++, static_cast<double>(static_cast<int>(r.phase)));
  tel_.set(id++, r.step);
  tel_.set(id++, r.dcm.pos.x());
  tel_.set(id++, r.dcm.pos.y());
  for (int s = 0; s < 2; ++s) tel_.set(id++, r.foot[s].normal_force_cap);
  for (int s = 0; s < 2; ++s) tel_.set(id++, r.foot[s].contact_weight);
  for (int s = 0; s < 2; ++s) tel_.set(id++, r.foot[s].in_contact);
  for (int s = 0; s < 2; ++s) {
    if (r.phase == pl::Phase::kInitialStand)
      walk_target_[s] = walk_in_.foot_pos[s];
    else if (r.swing_side == s && r.step >= 0 && r.step < static_cast<int>(walk_->footsteps().size()))
      walk_target_[s] = walk_->footsteps()[static_cast<std::size_t>(r.step)].pose.position;
    for (int a = 0; a < 3; ++a) tel_.set(id++, walk_target_[s][a]);
  }
}

int Wblc::taskIndex(const std::string& name) const {
  for (std::size_t k = 0; k < task_objs_.size(); ++k)
    if (task_objs_[k]->name() == name) return static_cast<int>(k);
  return -1;
}

int Wblc::contactIndex(const std::string& frame) const {
  for (std::size_t i = 0; i < cfg_.contacts.size(); ++i)
    if (cfg_.contacts[i].frame == frame) return static_cast<int>(i);
  return -1;
}

void Wblc::setContactCap(int i, double cap) {
  if (i < 0 || i >= contactCount()) throw std::invalid_argument("wblc: setContactCap: no contact " + std::to_string(i));
  if (!(cap >= 0.0) || !std::isfinite(cap)) throw std::invalid_argument("wblc: setContactCap: cap must be finite and >= 0");
  cap_external_[static_cast<std::size_t>(i)] = cap;
}

void Wblc::useConfiguredContactCap(int i) {
  if (i < 0 || i >= contactCount()) throw std::invalid_argument("wblc: useConfiguredContactCap: no contact " + std::to_string(i));
  cap_external_[static_cast<std::size_t>(i)] = std::numeric_limits<double>::quiet_NaN();
}

void Wblc::setContactInKinematics(int i, bool on) {
  if (i < 0 || i >= contactCount()) throw std::invalid_argument("wblc: setContactInKinematics: no contact " + std::to_string(i));
  int& flag = kin_on_[static_cast<std::size_t>(i)];
  if (flag != static_cast<int>(on)) kin_off_count_ += on ? -1 : 1;
  flag = on ? 1 : 0;
}

void Wblc::setContactAccelerationWeight(int i, double w) {
  if (i < 0 || i >= contactCount()) throw std::invalid_argument("wblc: setContactAccelerationWeight: no contact " + std::to_string(i));
  if (!(w > 0.0) || !std::isfinite(w)) throw std::invalid_argument("wblc: setContactAccelerationWeight: weight must be finite and > 0");
  const ContactSlot& s = slots_[static_cast<std::size_t>(i)];
  dyn_.w_xc.segment(s.offset, contactDim(s.type)).setConstant(w);
}

bool Wblc::step(const RobotInput& in, double* tau_out) {
  const auto t0 = std::chrono::steady_clock::now();
  acceptState(in);
  const double t = in.time;
  updateModel(t);
  solveKinematics(t);
  setQpInput();
  const bool ok = solveDynamics();
  jointCommand(tau_out);
  out_.com = data_.com;
  out_.vcom = data_.vcom;
  out_.tick_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  publish();
  return ok;
}

// The tick's steps (wblc.hpp "One tick"), in the order step() runs them; none allocates.

// The measured state becomes (q, v); the previous one (q^P, qd^P); the feet's measured force.
void Wblc::acceptState(const RobotInput& in) {
  if (in.q.size() != nq_ || in.v.size() != nv_) throw std::invalid_argument("wblc: step: state has the wrong size");
  if (!in.q.allFinite() || !in.v.allFinite()) throw std::invalid_argument("wblc: step: non-finite state");
  q_prev_ = q_;
  v_prev_ = v_;
  q_ = in.q;
  v_ = in.v;
  out_.time = in.time;
  if (walk_) readFootForces(in);  // the swing feet's measured normal force, for touchdown by force
}

// 1. model quantities at (q, v), the walking references, and each contact's Jacobian and cone.
void Wblc::updateModel(double t) {
  pm::forwardKinematics(model_, data_, q_, v_);
  pm::centerOfMass(model_, data_);
  pm::crba(model_, data_, q_);
  pm::nonLinearEffects(model_, data_, q_, v_);
  if (walk_) updateWalking(t);
  for (std::size_t i = 0; i < slots_.size(); ++i) updateContact(i, t);
}

// Contact i: rows of J_c and Jdot_c v, its application point, its normal-force cap and its cone rows.
void Wblc::updateContact(std::size_t i, double t) {
  const ContactSlot& s = slots_[i];
  const ContactConfig& c = cfg_.contacts[i];
  const int d = contactDim(s.type);
  pm::frameJacobian(model_, data_, s.frame_id, J6_);
  const pm::Vector6d a = pm::frameJdotV(model_, data_, s.frame_id);
  const Eigen::Isometry3d X = pm::framePlacement(model_, data_, s.frame_id);
  Jc_.middleRows(s.offset, d) = J6_.topRows(d);
  Jcdot_v_.segment(s.offset, d) = a.head(d);
  ContactOutput& co = out_.contacts[i];
  co.point = X.translation();
  co.rotation = X.rotation();
  const double ext = cap_external_[i];
  co.cap = std::isnan(ext) ? c.f_max * contactCapScale(cfg_, static_cast<int>(i), t) : ext;
  const double fmin = std::min(c.f_min, co.cap);  // a ramped-down cap wins over f_min
  const int r = contactRows(s.type);
  if (s.type == ContactType::Point)
    pointContactConstraints(c.normal, c.mu, c.pyramid, fmin, co.cap, dyn_.U_c.block(s.rows_offset, s.offset, r, d),
                            dyn_.u_c.segment(s.rows_offset, r));
  else
    surfaceContactConstraints(s.cwc_local, X.rotation(), fmin, co.cap, dyn_.U_c.block(s.rows_offset, s.offset, r, d),
                              dyn_.u_c.segment(s.rows_offset, r));
}

// 2.-3. tasks and the kinematic level (3)-(4): q^d, qd^d, qdd^d.
void Wblc::solveKinematics(double t) {
  evaluateTasks(t);
  if (kin_off_count_ == 0) {
    kin_.solve(Jc_, tasks_, cfg_.pinv_threshold);
  } else {
    // Zero rows add nothing to J_c^+ J_c: those contacts leave N_0.
    Jc_kin_ = Jc_;
    for (std::size_t i = 0; i < slots_.size(); ++i)
      if (!kin_on_[i]) Jc_kin_.middleRows(slots_[i].offset, contactDim(slots_[i].type)).setZero();
    kin_.solve(Jc_kin_, tasks_, cfg_.pinv_threshold);
  }
  out_.q_des = q_;
  pm::integrateInPlace(model_, out_.q_des, kin_.dq, 1.0);
  out_.qd_des = kin_.qd_des;
  out_.qdd_des = kin_.qdd_des;
}

// 4. QP input acceleration: floating rows 0 (or qdd^d), actuated rows with K_p^h, K_d^h;
// the contact force reference when it follows the CoM feed-forward.
void Wblc::setQpInput() {
  const auto e = kin_.dq.tail(nj_);
  if (cfg_.floating_base_feedforward)
    out_.qdd_cmd.head<6>() = kin_.qdd_des.head<6>();
  else
    out_.qdd_cmd.head<6>().setZero();
  out_.qdd_cmd.tail(nj_) = kin_.qdd_des.tail(nj_) + kp_h_.cwiseProduct(e) +
                           kd_h_.cwiseProduct(kin_.qd_des.tail(nj_) - v_.tail(nj_));

  if (cfg_.force_reference_com && !slots_.empty()) {
    const Eigen::Vector3d share = model_.total_mass * (com_acc_ref_ - model_.gravity) / static_cast<double>(slots_.size());
    dyn_.f_ref.setZero();
    for (const ContactSlot& s : slots_) dyn_.f_ref.segment<3>(s.offset) = share;
  }
}

// 5. dynamic level (5)-(6): contact forces, dqdd, tau_ff; on a failed QP the safe feed-forward.
bool Wblc::solveDynamics() {
  if (external_on_) b_external_ = data_.b - external_;
  const bool ok = dyn_.solve(data_.M, external_on_ ? b_external_ : data_.b, Jc_, Jcdot_v_, out_.qdd_cmd);
  out_.qp_status = dyn_.status;
  out_.qp_iterations = dyn_.iterations;
  out_.qp_solve_us = dyn_.solve_seconds * 1e6;
  out_.qp_fail = !ok;
  if (ok) {
    out_.tau_ff = dyn_.tau_ff;
    tau_ff_good_ = dyn_.tau_ff;
    have_good_ = true;
    out_.dqdd = dyn_.dqdd;
    for (std::size_t i = 0; i < slots_.size(); ++i) {
      const ContactSlot& s = slots_[i];
      out_.contacts[i].force = dyn_.Fc.segment<3>(s.offset);
      out_.contacts[i].torque = s.type == ContactType::Surface ? Eigen::Vector3d(dyn_.Fc.segment<3>(s.offset + 3))
                                                                : Eigen::Vector3d::Zero();
    }
  } else {
    // Safe command: the last good feed-forward, or gravity torques before any.
    if (have_good_) {
      out_.tau_ff = tau_ff_good_;
    } else {
      pm::computeGravity(model_, data_, q_);
      out_.tau_ff = data_.g.tail(nj_);
    }
    out_.dqdd.setZero();
  }
  out_.qdd_star = out_.qdd_cmd + out_.dqdd;
  return ok;
}

// 6. joint command (2), in the configured form, written to tau_out.
void Wblc::jointCommand(double* tau_out) {
  const auto e = kin_.dq.tail(nj_);
  pd_ = kp_.cwiseProduct(e) + kd_.cwiseProduct(kin_.qd_des.tail(nj_) - v_.tail(nj_));
  if (cfg_.pd_form == JointPdForm::MassWeighted) {
    pd_full_.head<6>().setZero();
    pd_full_.tail(nj_) = pd_;
    mpd_.noalias() = data_.M * pd_full_;
    pd_ = mpd_.tail(nj_);
  }
  out_.tau_cmd = out_.tau_ff + pd_;
  for (int j = 0; j < nj_; ++j) tau_out[j] = out_.tau_cmd[j];
}

void Wblc::publish() {
  tel_.set(t_tick_, out_.tick_us);
  tel_.set(t_status_, static_cast<double>(static_cast<int>(out_.qp_status)));
  tel_.set(t_iter_, out_.qp_iterations);
  tel_.set(t_fail_, out_.qp_fail ? 1.0 : 0.0);
  tel_.set(t_solve_, out_.qp_solve_us);
  for (int a = 0; a < 3; ++a) {
    tel_.set(t_com_ + a, out_.com[a]);
    tel_.set(t_com_des_ + a, out_.com_des[a]);
  }
  int id = t_fc_;
  for (const ContactOutput& c : out_.contacts) {
    for (int a = 0; a < 3; ++a) tel_.set(id++, c.force[a]);
    if (c.type == ContactType::Surface)
      for (int a = 0; a < 3; ++a) tel_.set(id++, c.torque[a]);
  }
  for (int j = 0; j < nj_; ++j) {
    tel_.set(t_kph_ + j, kp_h_[j]);
    tel_.set(t_kdh_ + j, kd_h_[j]);
    tel_.set(t_tauff_ + j, out_.tau_ff[j]);
  }
}

std::unique_ptr<Wblc> makeWblc(const std::string& config_text, const std::string& config_path, const std::string& urdf_text,
                               const std::string& urdf_path, const Eigen::Vector3d& gravity, double control_period,
                               const std::set<std::string>& plugin_keys, const std::map<std::string, std::string>& config_origins) {
  const std::string source = config_path.empty() ? std::string("wblc config") : config_path;
  WblcConfig cfg = parseConfig(config_text, pb::config::Source::composed(source, config_origins), plugin_keys);
  pm::Model model;
  if (!cfg.model_urdf.empty()) {
    std::string path = cfg.model_urdf;
    if (path.front() != '/' && !config_path.empty()) {
      const auto slash = config_path.find_last_of('/');
      if (slash != std::string::npos) path = config_path.substr(0, slash + 1) + path;
    }
    model = pm::buildModelFromUrdfFile(path);
  } else {
    model = pm::buildModelFromUrdfString(urdf_text, urdf_path);
  }
  model.gravity = gravity;
  return std::make_unique<Wblc>(cfg, std::move(model), control_period);
}

}  // namespace pb::wblc
