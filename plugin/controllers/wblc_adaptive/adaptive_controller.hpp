// AdaptiveController: the WBLC core (pb_wblc, same as wblc_fixed) plus the
// online gain adaptation of Section 3 (pb_adaptation). Every tick, after the
// QP, Algorithm 1 computes the QP gains k^h used by the next tick.
//
// Configuration: one document composed by the host (a file over its `base:`,
// the scenario's `controller:` map, --set overrides; docs/config.md): the WBLC
// keys (docs/wblc.md) plus
//   adaptation: {...} pb_adaptation's keys (docs/adaptation.md); absent: the defaults.
// The plugin opens no file.
#pragma once

#include <chrono>
#include <memory>
#include <pushbench/adaptation/adaptation.hpp>
#include <pushbench/sdk/config.hpp>
#include <pushbench/wblc/plugin_glue.hpp>
#include <string>

namespace pb::wblc_adaptive {

// The config text split into the WBLC part and the `adaptation:` part. Throws pb::adaptation::AdaptationError on bad input.
// `origins`: where each key of `text` came from (CreateContext::config_origins).
struct SplitConfig {
  std::string wblc_text;
  pb::config::Source source{"wblc_adaptive config"};  // names the place of a key in messages (Source::at)
  pb::adaptation::Config adaptation;
};
SplitConfig splitConfig(const std::string& text, const std::string& path, const pb::config::Origins& origins);

class AdaptiveController {
 public:
  explicit AdaptiveController(const pb::wblc::CreateContext& ctx);

  const pb::model::Model& model() const { return wblc_->model(); }
  void reset(const pb::wblc::RobotInput& in);
  bool step(const pb::wblc::RobotInput& in, double* tau);
  const pb::wblc::Telemetry& telemetry() const { return wblc_->telemetry(); }

  pb::wblc::Wblc& wblc() { return *wblc_; }
  const pb::adaptation::AdaptationModel& adaptationModel() const { return *am_; }
  const pb::adaptation::AdaptationData& adaptationData() const { return *ad_; }

 private:
  void useEstimate(const pb::adaptation::Snapshot& now);
  void publish(double adapt_us);

  std::unique_ptr<pb::wblc::Wblc> wblc_;
  std::unique_ptr<pb::adaptation::AdaptationModel> am_;
  std::unique_ptr<pb::adaptation::AdaptationData> ad_;
  std::unique_ptr<pb::adaptation::Snapshot> snaps_[2];
  int cur_ = 0;
  // The contact wrenches the QP planned at the previous tick: they acted over
  // the interval that (15) differentiates.
  Eigen::Matrix3Xd forces_prev_, points_prev_, torques_prev_;
  std::vector<Eigen::Matrix3d> rotations_prev_;
  bool have_prev_contacts_ = false;
  // The joint torques applied over the interval (estimate_contacts dynamics): the last
  // command within the effort limits [nj].
  Eigen::VectorXd tau_applied_;
  Eigen::VectorXd external_;  // [nv] J_t^T F^ (push_feedforward)

  int t_force_ = 0, t_filt_ = 0, t_zp_ = 0, t_zd_ = 0, t_ep_ = 0, t_ed_ = 0, t_cond_ = 0, t_us_ = 0;
};

}  // namespace pb::wblc_adaptive
