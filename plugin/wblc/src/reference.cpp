#include "pushbench/wblc/reference.hpp"

#include <algorithm>
#include <cmath>

namespace pb::wblc {

void ComReference::configure(const ComReferenceConfig& c) {
  c_ = c;
  move_.start = c.move_start;
  move_.duration = c.move_duration;
  move_.shape = c.move_shape;
  sinusoid_.amplitude = c.sin_amplitude;
  sinusoid_.frequency = c.sin_frequency;
  sinusoid_.start = c.sin_start;
  sinusoid_.axis = c.sin_axis;
}

void ComReference::evaluate(double t, const Eigen::Vector3d& com_now, const Eigen::Vector3d& contact_center,
                            PointSample& out) {
  if (t < c_.move_start) {
    hold_.sample(t, out);
  } else {
    if (!started_) {
      started_ = true;
      move_.from = com_now;
      move_.to.x() = c_.xy_feet_center ? contact_center.x() : c_.xy.x();
      move_.to.y() = c_.xy_feet_center ? contact_center.y() : c_.xy.y();
      move_.to.z() = contact_center.z() + c_.height;
    }
    move_.sample(t, out);
  }
  sinusoid_.addTo(t, out);
}

double contactCapScale(const WblcConfig& cfg, int contact_index, double t) {
  double scale = 1.0;
  const std::string& frame = cfg.contacts[static_cast<std::size_t>(contact_index)].frame;
  for (const ContactRamp& r : cfg.ramps) {
    if (t < r.start) continue;
    if (!r.frames.empty() && std::find(r.frames.begin(), r.frames.end(), frame) == r.frames.end()) continue;
    const double s = r.duration > 0.0 ? std::clamp((t - r.start) / r.duration, 0.0, 1.0) : 1.0;
    scale = r.from + s * (r.to - r.from);
  }
  return scale;
}

}  // namespace pb::wblc
