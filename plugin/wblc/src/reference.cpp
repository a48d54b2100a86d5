#include "pushbench/wblc/reference.hpp"

#include <algorithm>
#include <cmath>

namespace pb::wblc {

void smoothStep(MoveShape shape, double s, double& p, double& dp, double& ddp) {
  if (s <= 0.0) {
    p = dp = ddp = 0.0;
    return;
  }
  if (s >= 1.0) {
    p = 1.0;
    dp = ddp = 0.0;
    return;
  }
  if (shape == MoveShape::MinJerk) {
    const double s2 = s * s, s3 = s2 * s;
    p = s3 * (10.0 - 15.0 * s + 6.0 * s2);
    dp = 30.0 * s2 * (1.0 - 2.0 * s + s2);
    ddp = 60.0 * s * (1.0 - 3.0 * s + 2.0 * s2);
  } else {
    p = 0.5 * (1.0 - std::cos(M_PI * s));
    dp = 0.5 * M_PI * std::sin(M_PI * s);
    ddp = 0.5 * M_PI * M_PI * std::cos(M_PI * s);
  }
}

void ComReference::evaluate(double t, const Eigen::Vector3d& com_now, const Eigen::Vector3d& contact_center,
                            Eigen::Vector3d& x, Eigen::Vector3d& xd, Eigen::Vector3d& xdd) {
  xd.setZero();
  xdd.setZero();
  if (t < c_.move_start) {
    x = hold_;
  } else {
    if (!started_) {
      started_ = true;
      from_ = com_now;
      target_.x() = c_.xy_feet_center ? contact_center.x() : c_.xy.x();
      target_.y() = c_.xy_feet_center ? contact_center.y() : c_.xy.y();
      target_.z() = contact_center.z() + c_.height;
    }
    double p, dp, ddp;
    const double T = c_.move_duration;
    smoothStep(c_.move_shape, (t - c_.move_start) / T, p, dp, ddp);
    const Eigen::Vector3d d = target_ - from_;
    x = from_ + p * d;
    xd = (dp / T) * d;
    xdd = (ddp / (T * T)) * d;
  }
  if (c_.sin_amplitude != 0.0 && t >= c_.sin_start) {
    const double w = 2.0 * M_PI * c_.sin_frequency, ph = w * (t - c_.sin_start);
    const int a = c_.sin_axis;
    x[a] += c_.sin_amplitude * std::sin(ph);
    xd[a] += c_.sin_amplitude * w * std::cos(ph);
    xdd[a] -= c_.sin_amplitude * w * w * std::sin(ph);
  }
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
