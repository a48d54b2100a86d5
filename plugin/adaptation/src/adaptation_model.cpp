// Static part of the adaptation: resolves names and the paper's defaults once.
#include <algorithm>
#include <cmath>
#include <pushbench/adaptation/adaptation.hpp>
#include <pushbench/sdk/config.hpp>

namespace pb::adaptation {

AdaptationModel::AdaptationModel(const model::Model& model, const Config& cfg, double dt_in, const std::string& source,
                                 const std::vector<SupportContact>& contacts)
    : AdaptationModel(model, cfg, dt_in, pb::config::Source::composed(source, {}), contacts) {}

AdaptationModel::AdaptationModel(const model::Model& model, const Config& cfg, double dt_in, const pb::config::Source& source,
                                 const std::vector<SupportContact>& contacts)
    : config(cfg), nv(model.nv), nj(model.nj), dt(dt_in), total_mass(model.total_mass), gravity(model.gravity) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw AdaptationError(source.file() + ": control_period: must be > 0");
  if (!(total_mass > 0.0)) throw AdaptationError(source.file() + ": model: total mass must be > 0");
  // r_t: a frame (default the root link, Draco's Torso = pelvis) plus an offset.
  const std::string frame = cfg.disturbance_frame.empty() ? model.body_names.at(0) : cfg.disturbance_frame;
  const int fid = model.frameId(frame);
  if (fid < 0) throw AdaptationError(source.at("adaptation.disturbance_frame") + ": no frame '" + frame + "' in the model");
  disturbance_frame_id = fid;
  disturbance_offset = cfg.disturbance_offset;
  // Reference figures: eta = 2 / dt, xi = 100 (K_d^f = 0.1 K_p^f at 1 kHz); torque side the same.
  eta_f = cfg.eta_f > 0.0 ? cfg.eta_f : 2.0 / dt;
  xi_f = cfg.xi_f;
  eta_tau = cfg.eta_tau > 0.0 ? cfg.eta_tau : eta_f;
  xi_tau = cfg.xi_tau >= 0.0 ? cfg.xi_tau : xi_f;
  eps_d_mask = Eigen::VectorXd::Ones(nj);
  for (const auto& name : cfg.zero_eps_d_joints) {
    const int j = model.jointId(name);
    if (j < 0) throw AdaptationError(source.at("adaptation.zero_eps_d_joints") + ": no joint '" + name + "' in the model");
    eps_d_mask[j] = 0.0;
  }
  estimate_filter_length = std::max(1, static_cast<int>(std::lround(cfg.estimate_filter_window / dt)));
  z_filter_length = std::max(1, static_cast<int>(std::lround(cfg.z_filter_window / dt)));
  // Support weight: contacts on frames of the same body are one foot.
  contact_normal.resize(3, static_cast<Eigen::Index>(contacts.size()));
  std::vector<int> foot_body;
  for (std::size_t l = 0; l < contacts.size(); ++l) {
    const int fid = model.frameId(contacts[l].frame);
    if (fid < 0) throw AdaptationError(source.at("contacts") + ": no frame '" + contacts[l].frame + "' in the model");
    const int body = model.frames[static_cast<std::size_t>(fid)].body;
    // A surface contact is a foot of its own (its CoP margin is its balance).
    const auto it = contacts[l].surface ? foot_body.end() : std::find(foot_body.begin(), foot_body.end(), body);
    const int foot = static_cast<int>(it - foot_body.begin());
    if (it == foot_body.end()) {
      foot_body.push_back(body);
      foot_size.push_back(0);
    }
    ++foot_size[static_cast<std::size_t>(foot)];
    contact_foot.push_back(foot);
    const double n = contacts[l].normal.norm();
    if (!(n > 0.0) || !std::isfinite(n))
      throw AdaptationError(source.at("contacts") + ": '" + contacts[l].frame + "' has no usable normal");
    contact_normal.col(static_cast<Eigen::Index>(l)) = contacts[l].normal / n;
    if (contacts[l].surface && cfg.support_weight && cfg.support_lift > 0.0)
      throw AdaptationError(source.at("adaptation.support_lift") + ": contact '" + contacts[l].frame +
                            "' is a surface contact; support_lift is defined for point contacts");
    if (contacts[l].surface && cfg.support_weight && (!(contacts[l].half_length > 0.0) || !(contacts[l].half_width > 0.0)))
      throw AdaptationError(source.at("contacts") + ": surface '" + contacts[l].frame + "' needs a sole rectangle");
    contact_frame.push_back(fid);
    contact_spec.push_back(contacts[l]);
    contact_rows.push_back(contacts[l].surface ? 6 : 3);
    contact_dim += contact_rows.back();
  }
  // Per-foot scope: joint j moves body j + 1; it serves a foot if that body is on the foot
  // body's chain to the root. A joint above several feet (a waist) takes the robot's weight.
  joint_foot.assign(static_cast<std::size_t>(nj), -1);
  for (int foot = 0; foot < static_cast<int>(foot_body.size()); ++foot) {
    for (int b = foot_body[static_cast<std::size_t>(foot)]; b > 0; b = model.parent[static_cast<std::size_t>(b)]) {
      int& jf = joint_foot[static_cast<std::size_t>(b - 1)];
      jf = jf == -1 ? foot : -2;
    }
  }
  for (int& jf : joint_foot) jf = std::max(jf, -1);
  if (cfg.support_weight && contacts.empty())
    throw AdaptationError(source.at("adaptation.support_weight") + ": the controller has no point contacts to weigh");
}

}  // namespace pb::adaptation
