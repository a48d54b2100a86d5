// Task references from the configuration (reference.com, reference.contact_ramps).
#pragma once

#include <Eigen/Core>

#include "pushbench/wblc/config.hpp"

namespace pb::wblc {

// Smooth 0 -> 1 profile over [0, 1] and its first two derivatives w.r.t. the
// normalized time (min-jerk: 10s^3 - 15s^4 + 6s^5; cosine: (1 - cos pi s) / 2).
void smoothStep(MoveShape shape, double s, double& p, double& dp, double& ddp);

// CoM reference: hold the CoM measured at reset() until move_start, then move
// smoothly (move_duration) from the CoM measured at move_start to the standing
// target (xy: contact centre or fixed; z: height above the mean contact height,
// both taken at move_start), then hold it; a sinusoid is added from sin_start.
class ComReference {
 public:
  void configure(const ComReferenceConfig& c) { c_ = c; }
  void reset(const Eigen::Vector3d& com_now) {
    hold_ = com_now;
    started_ = false;
  }
  // contact_center: mean of the contact points (world) at this tick.
  void evaluate(double t, const Eigen::Vector3d& com_now, const Eigen::Vector3d& contact_center, Eigen::Vector3d& x,
                Eigen::Vector3d& xd, Eigen::Vector3d& xdd);
  const Eigen::Vector3d& target() const { return target_; }

 private:
  ComReferenceConfig c_;
  Eigen::Vector3d hold_ = Eigen::Vector3d::Zero(), from_ = Eigen::Vector3d::Zero(), target_ = Eigen::Vector3d::Zero();
  bool started_ = false;
};

// Normal-force cap scale in [0, 1] for one contact at time t: 1 unless a ramp
// whose start has passed applies (later ramps in the list override earlier ones).
double contactCapScale(const WblcConfig& cfg, int contact_index, double t);

}  // namespace pb::wblc
