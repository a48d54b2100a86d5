// wblc_critical: the fixed-gain WBLC (Lee et al. 2021, Sec. 2.1) with the
// derivative gains of the QP's joint-space PD (K_d^h of eq. 5) computed in code
// rather than read from the configuration: K_d^h = 2 sqrt(K_p^h) per joint,
// critical damping for a unit joint-space inertia. Everything else is the WBLC
// of pushbench::wblc as the configuration describes it; the gains in use are
// logged by the WBLC's own `gain.kd_h.<joint>` channels.
#include <cmath>

#include "pushbench/wblc/plugin_glue.hpp"

namespace {

class CriticalWblc {
 public:
  explicit CriticalWblc(const pb::wblc::CreateContext& ctx) : base_(ctx) {
    pb::wblc::Wblc& w = base_.wblc();
    const Eigen::VectorXd kp_h = w.nominalQpKp();
    const Eigen::VectorXd kd_h = 2.0 * kp_h.cwiseSqrt();
    w.setQpGains(kp_h, kd_h);
  }
  const pb::model::Model& model() const { return base_.model(); }
  void reset(const pb::wblc::RobotInput& in) { base_.reset(in); }
  bool step(const pb::wblc::RobotInput& in, double* tau) { return base_.step(in, tau); }
  const pb::wblc::Telemetry& telemetry() const { return base_.telemetry(); }

 private:
  pb::wblc::WblcController base_;
};

}  // namespace

PB_WBLC_DEFINE_PLUGIN(CriticalWblc, "wblc_critical", "1.0.0",
                      "WBLC with critically damped QP joint gains, K_d^h = 2 sqrt(K_p^h) (out-of-tree SDK test)")
