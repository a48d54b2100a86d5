// Linear normal-force-cap ramp and the eq. (39) weight blend.
#include <pushbench/locomotion/contact_transition.hpp>

#include <algorithm>

namespace pb::locomotion {

double CapRamp::value(double t) const {
  const double dt = std::max(0.0, t - t0_);
  if (to_ >= from_) return std::min(to_, from_ + slope_ * dt);
  return std::max(to_, from_ - slope_ * dt);
}

double WeightBlend::s(double t) const {
  if (t <= t0_) return T_ > 0.0 ? 0.0 : (t < t0_ ? 0.0 : 1.0);
  if (T_ <= 0.0) return 1.0;
  return std::min(1.0, (t - t0_) / T_);
}

}  // namespace pb::locomotion
