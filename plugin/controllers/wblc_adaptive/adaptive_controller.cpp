// The adaptive WBLC tick: pb_wblc's step, then Algorithm 1 (pb_adaptation).
#include "adaptive_controller.hpp"

#include <algorithm>
#include <cmath>
#include <pushbench/telemetry_names.h>
#include <pushbench/sdk/config.hpp>
#include <yaml-cpp/yaml.h>

namespace pb::wblc_adaptive {

namespace pa = pb::adaptation;

SplitConfig splitConfig(const std::string& text, const std::string& path, const pb::config::Origins& origins) {
  SplitConfig out;
  out.source = pb::config::Source::composed(path.empty() ? std::string("wblc_adaptive config") : path, origins);
  YAML::Node root;
  try {
    root = pb::config::parse(text, out.source.file());
    pb::config::Value(root, "", out.source).requireMap();
  } catch (const pb::config::ConfigError& e) {
    throw pa::AdaptationError(e.what());
  }
  out.adaptation = pa::parseConfig(root["adaptation"], out.source);
  YAML::Node wblc(YAML::NodeType::Map);
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (key != "adaptation") wblc[key] = YAML::Clone(kv.second);
  }
  out.wblc_text = pb::config::emit(wblc);
  return out;
}

AdaptiveController::AdaptiveController(const pb::wblc::CreateContext& ctx) {
  const SplitConfig sc = splitConfig(ctx.config_text, ctx.config_path, ctx.config_origins);
  wblc_ = pb::wblc::makeWblc(sc.wblc_text, ctx.config_path, ctx.urdf_text, ctx.urdf_path, pb::wblc::gravityOf(ctx),
                             ctx.control_period, {"adaptation"}, ctx.config_origins);
  const pb::model::Model& m = wblc_->model();
  // The contacts in the order of the QP's forces (TickOutput::contacts), for the support weight.
  std::vector<pa::SupportContact> support;
  for (const auto& c : wblc_->config().contacts)
    support.push_back({c.frame, c.normal, c.type != pb::wblc::ContactType::Point, c.half_length, c.half_width, c.center});
  am_ = std::make_unique<pa::AdaptationModel>(m, sc.adaptation, ctx.control_period, sc.source, support);
  if (sc.adaptation.push_lean && wblc_->walking() == nullptr)
    throw pa::AdaptationError(sc.source.at("adaptation.push_lean") + ": needs a walking: section (it leans the walking plan)");
  external_.setZero(m.nv);
  ad_ = std::make_unique<pa::AdaptationData>(*am_);
  for (auto& s : snaps_) s = std::make_unique<pa::Snapshot>(m, *am_);
  const int nc = static_cast<int>(wblc_->config().contacts.size());
  forces_prev_.setZero(3, nc);
  points_prev_.setZero(3, nc);
  torques_prev_.setZero(3, nc);
  rotations_prev_.assign(static_cast<std::size_t>(nc), Eigen::Matrix3d::Identity());
  tau_applied_.setZero(m.nj);

  // Channels (docs/adaptation.md). Ids are consecutive per group.
  pb::wblc::Telemetry& tel = wblc_->telemetry();
  t_force_ = tel.add(PB_TM_EST_FORCE_X);  // reserved names: compared with the applied push by the host
  for (const char* n : {PB_TM_EST_FORCE_Y, PB_TM_EST_FORCE_Z, "est.torque.x", "est.torque.y", "est.torque.z"}) tel.add(n);
  t_filt_ = tel.add("est.filt.force.x");
  for (const char* n : {"est.filt.force.y", "est.filt.force.z", "est.filt.torque.x", "est.filt.torque.y",
                        "est.filt.torque.z"})
    tel.add(n);
  const auto& jn = m.joint_names;
  t_zp_ = tel.add("adapt.zp." + jn[0]);
  for (int j = 1; j < m.nj; ++j) tel.add("adapt.zp." + jn[j]);
  t_zd_ = tel.add("adapt.zd." + jn[0]);
  for (int j = 1; j < m.nj; ++j) tel.add("adapt.zd." + jn[j]);
  t_ep_ = tel.add("adapt.ep." + jn[0]);
  for (int j = 1; j < m.nj; ++j) tel.add("adapt.ep." + jn[j]);
  t_ed_ = tel.add("adapt.ed." + jn[0]);
  for (int j = 1; j < m.nj; ++j) tel.add("adapt.ed." + jn[j]);
  t_cond_ = tel.add("adapt.cond1");
  tel.add("adapt.cond2");
  tel.add("adapt.cond3");
  tel.add("adapt.applied");
  tel.add("adapt.support");
  t_us_ = tel.add("adapt.us");
}

void AdaptiveController::reset(const pb::wblc::RobotInput& in) {
  wblc_->reset(in);
  wblc_->setQpGains(wblc_->nominalQpKp(), wblc_->nominalQpKd());
  ad_->reset();
  for (auto& s : snaps_) s->valid = false;
  forces_prev_.setZero();
  points_prev_.setZero();
  torques_prev_.setZero();
  tau_applied_.setZero();
  have_prev_contacts_ = false;
  cur_ = 0;
  publish(0.0);
}

bool AdaptiveController::step(const pb::wblc::RobotInput& in, double* tau) {
  // 1. The WBLC tick with the gains chosen at the previous tick.
  const bool ok = wblc_->step(in, tau);
  const auto t0 = std::chrono::steady_clock::now();
  // 2. Algorithm 1 on (q^P, qd^P) -> (q, qd), with the QP forces of the last interval.
  const pb::model::Model& m = wblc_->model();
  pa::evaluateSnapshot(m, *am_, *snaps_[cur_], in.q, in.v);
  pa::PlannedContacts planned;
  if (have_prev_contacts_) {
    planned.forces = &forces_prev_;
    planned.points = &points_prev_;
    planned.torques = &torques_prev_;
    planned.rotations = &rotations_prev_;
  }
  const pb::wblc::TickOutput& out = wblc_->last();
  pa::adaptGains(m, *am_, *ad_, *snaps_[1 - cur_], *snaps_[cur_], out.q_des, planned, wblc_->jointKp(),
                 wblc_->jointKd(), wblc_->nominalQpKp(), wblc_->nominalQpKd(), &tau_applied_);
  // 3. Gains of the next tick's QP, and the uses of the estimate beyond the paper.
  wblc_->setQpGains(ad_->kp_h, ad_->kd_h);
  useEstimate(*snaps_[cur_]);
  for (int l = 0; l < forces_prev_.cols(); ++l) {
    const pb::wblc::ContactOutput& c = out.contacts[static_cast<std::size_t>(l)];
    forces_prev_.col(l) = c.force;
    points_prev_.col(l) = c.point;
    torques_prev_.col(l) = c.torque;
    rotations_prev_[static_cast<std::size_t>(l)] = c.rotation;
  }
  // The torques the world will apply over the next interval: this tick's command within
  // the URDF effort limits, as the host clamps it (docs/abi.md).
  for (int j = 0; j < m.nj; ++j) {
    const double lim = m.effort_limit[j];
    tau_applied_[j] = lim > 0.0 && std::isfinite(lim) ? std::clamp(tau[j], -lim, lim) : tau[j];
  }
  have_prev_contacts_ = true;
  cur_ = 1 - cur_;
  const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  publish(us);
  return ok;
}

void AdaptiveController::useEstimate(const pa::Snapshot& now) {
  const pa::Config& c = am_->config;
  const pb::model::Vector6d& F = ad_->F_hat_filtered;
  if (c.push_feedforward) {
    external_.noalias() = now.J_t.transpose() * F;
    wblc_->setExternalForce(external_);
  }
  if (c.push_lean) {
    // The lean b^2 |a| stays within push_lean_max: an estimate far off must not tip the plan.
    const double b = wblc_->walking()->timeConstant();
    Eigen::Vector3d a(F[0], F[1], 0.0);
    a /= am_->total_mass;
    const double a_max = c.push_lean_max / (b * b);
    if (a.norm() > a_max) a *= a_max / a.norm();
    wblc_->setWalkingExternalAcceleration(a);
  }
}

void AdaptiveController::publish(double adapt_us) {
  pb::wblc::Telemetry& tel = wblc_->telemetry();
  const pa::AdaptationData& d = *ad_;
  for (int i = 0; i < 6; ++i) {
    tel.set(t_force_ + i, d.F_hat[i]);
    tel.set(t_filt_ + i, d.F_hat_filtered[i]);
  }
  for (int j = 0; j < am_->nj; ++j) {
    tel.set(t_zp_ + j, d.z_p_used[j]);
    tel.set(t_zd_ + j, d.z_d_used[j]);
    tel.set(t_ep_ + j, d.eps_p[j]);
    tel.set(t_ed_ + j, d.eps_d[j]);
  }
  tel.set(t_cond_ + 0, d.condition1 ? 1.0 : 0.0);
  tel.set(t_cond_ + 1, d.condition2 ? 1.0 : 0.0);
  tel.set(t_cond_ + 2, d.condition3 ? 1.0 : 0.0);
  tel.set(t_cond_ + 3, d.applied ? 1.0 : 0.0);
  tel.set(t_cond_ + 4, d.support_weight);
  tel.set(t_us_, adapt_us);
}

}  // namespace pb::wblc_adaptive
