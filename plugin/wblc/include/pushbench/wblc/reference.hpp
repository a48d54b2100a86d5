// The configured standing references (reference.com, reference.contact_ramps),
// built from the reference objects of trajectory.hpp.
#pragma once

#include <Eigen/Core>

#include "pushbench/wblc/config.hpp"
#include "pushbench/wblc/trajectory.hpp"

namespace pb::wblc {

// CoM reference of reference.com: hold the CoM measured at reset() until
// move_start, then a MinJerkReference (move_duration) from the CoM measured at
// move_start to the standing target (xy: contact centre or fixed; z: height
// above the mean contact height, both taken at move_start), then hold it; a
// SinusoidReference is added from sin_start.
class ComReference {
 public:
  void configure(const ComReferenceConfig& c);
  void reset(const Eigen::Vector3d& com_now) {
    hold_.pos = com_now;
    started_ = false;
  }
  // contact_center: mean of the contact points (world) at this tick.
  void evaluate(double t, const Eigen::Vector3d& com_now, const Eigen::Vector3d& contact_center, PointSample& out);
  const Eigen::Vector3d& target() const { return move_.to; }

 private:
  ComReferenceConfig c_;
  HoldReference hold_;
  MinJerkReference move_;
  SinusoidReference sinusoid_;
  bool started_ = false;
};

// Normal-force cap scale in [0, 1] for one contact at time t: 1 unless a ramp
// whose start has passed applies (later ramps in the list override earlier ones).
double contactCapScale(const WblcConfig& cfg, int contact_index, double t);

}  // namespace pb::wblc
