#include "pushbench/host/run/sensor_model.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "pushbench/host/util/counter_random.hpp"
#include "pushbench/host/record/run_log.hpp"

namespace pb::host {

namespace {


// Channels of the noise stream: one per measured component.
enum : uint64_t { kPos = 0, kRot = 3, kVel = 6, kAngVel = 9, kJoints = 12 };

}  // namespace

bool SensorSettings::enabled() const {
  return q_std > 0 || qd_std > 0 || base_position_std > 0 || base_orientation_std > 0 || base_linear_velocity_std > 0 ||
         base_angular_velocity_std > 0 || force_std > 0 || torque_std > 0 || encoder_resolution > 0 || delay_ticks > 0;
}

SensorModel::SensorModel(const SensorSettings& settings, std::size_t nj, std::size_t nw) : s_(settings) {
  ring_.resize(static_cast<std::size_t>(s_.delay_ticks) + 1);
  for (auto& r : ring_) {
    r.q.assign(nj, 0.0);
    r.qd.assign(nj, 0.0);
    r.wrench.assign(6 * nw, 0.0);
  }
  out_.q.assign(nj, 0.0);
  out_.qd.assign(nj, 0.0);
  out_.wrench.assign(6 * nw, 0.0);
  state_.struct_size = sizeof(state_);
  state_.num_joints = static_cast<uint32_t>(nj);
  state_.q = out_.q.data();
  state_.qd = out_.qd.data();
  state_.num_contact_wrenches = static_cast<uint32_t>(nw);
  state_.contact_wrench = nw > 0 ? out_.wrench.data() : nullptr;
}

// A standard normal draw that is a function of (seed, tick, channel) alone
// (Box-Muller on two counter-based uniforms): no generator state, so the same
// seed gives the same noise whatever else the run does.
double SensorModel::gauss(long tick, uint64_t channel) const {
  const uint64_t base = mix64(mix64(s_.seed) ^ static_cast<uint64_t>(tick)) ^ (channel * 0x632be59bd9b4e019ULL);
  const double u1 = unitInterval(mix64(base)) + 0.5 / 9007199254740992.0;  // (0, 1): log(u1) finite
  const double u2 = unitInterval(mix64(base ^ 0xda942042e4dd58b5ULL));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

const pb_state& SensorModel::measure(const pb_state& truth, long tick) {
  if (!s_.enabled()) return truth;
  Snapshot& now = ring_[static_cast<std::size_t>(tick % static_cast<long>(ring_.size()))];
  for (int i = 0; i < 3; ++i) {
    now.pos[i] = truth.base_position[i] + s_.base_position_std * gauss(tick, kPos + i);
    now.vel[i] = truth.base_linear_velocity[i] + s_.base_linear_velocity_std * gauss(tick, kVel + i);
    now.angvel[i] = truth.base_angular_velocity[i] + s_.base_angular_velocity_std * gauss(tick, kAngVel + i);
  }
  const Eigen::Quaterniond q(truth.base_orientation[0], truth.base_orientation[1], truth.base_orientation[2],
                             truth.base_orientation[3]);
  Eigen::Quaterniond qm = q;
  if (s_.base_orientation_std > 0) {
    const Eigen::Vector3d rv(gauss(tick, kRot) * s_.base_orientation_std, gauss(tick, kRot + 1) * s_.base_orientation_std,
                             gauss(tick, kRot + 2) * s_.base_orientation_std);
    const double angle = rv.norm();
    if (angle > 0) qm = (q * Eigen::Quaterniond(Eigen::AngleAxisd(angle, rv / angle))).normalized();
  }
  now.quat[0] = qm.w();
  now.quat[1] = qm.x();
  now.quat[2] = qm.y();
  now.quat[3] = qm.z();
  const std::size_t nj = now.q.size();
  for (std::size_t j = 0; j < nj; ++j) {
    double qj = truth.q[j] + s_.q_std * gauss(tick, kJoints + 2 * j);
    if (s_.encoder_resolution > 0) qj = std::round(qj / s_.encoder_resolution) * s_.encoder_resolution;
    now.q[j] = qj;
    now.qd[j] = truth.qd[j] + s_.qd_std * gauss(tick, kJoints + 2 * j + 1);
  }
  // The wrench channels follow the joints': adding them left every earlier channel's noise as it was.
  const uint64_t wrench0 = kJoints + 2 * nj;
  for (std::size_t i = 0; i < now.wrench.size(); ++i) {
    const double sd = i % 6 < 3 ? s_.force_std : s_.torque_std;
    now.wrench[i] = truth.contact_wrench[i] + sd * gauss(tick, wrench0 + i);
  }
  // Before tick delay_ticks the oldest state there is: tick 0's, still in slot 0.
  const long from = std::max(0L, tick - s_.delay_ticks);
  const Snapshot& seen = ring_[static_cast<std::size_t>(from % static_cast<long>(ring_.size()))];
  std::copy(seen.q.begin(), seen.q.end(), out_.q.begin());
  std::copy(seen.qd.begin(), seen.qd.end(), out_.qd.begin());
  std::copy(seen.wrench.begin(), seen.wrench.end(), out_.wrench.begin());
  std::copy(seen.pos, seen.pos + 3, state_.base_position);
  std::copy(seen.quat, seen.quat + 4, state_.base_orientation);
  std::copy(seen.vel, seen.vel + 3, state_.base_linear_velocity);
  std::copy(seen.angvel, seen.angvel + 3, state_.base_angular_velocity);
  state_.time = truth.time;
  return state_;
}

void SensorModel::declareColumns(RunLog& log, const std::vector<std::string>& joints, const std::vector<std::string>& frames) {
  log.group("sensors", "the state the controller was given (noise, quantisation, delay of `sensors:`), as the base and joints groups");
  if (!s_.enabled()) return;
  log.addXyz("meas.base.pos", state_.base_position, "m");
  log.addWxyz("meas.base.quat", state_.base_orientation);
  log.addXyz("meas.base.vel", state_.base_linear_velocity, "m/s");
  log.addXyz("meas.base.angvel", state_.base_angular_velocity, "rad/s");
  for (std::size_t j = 0; j < joints.size(); ++j) log.add("meas.q." + joints[j], &out_.q[j], "rad");
  for (std::size_t j = 0; j < joints.size(); ++j) log.add("meas.qd." + joints[j], &out_.qd[j], "rad/s");
  for (std::size_t f = 0; f < frames.size() && 6 * f < out_.wrench.size(); ++f) {
    log.addXyz("meas.wrench." + frames[f] + ".force", &out_.wrench[6 * f], "N");
    log.addXyz("meas.wrench." + frames[f] + ".torque", &out_.wrench[6 * f + 3], "N m");
  }
}

}  // namespace pb::host
