// The walking channels: names and values side by side, so they cannot drift apart.
#include <pushbench/locomotion/telemetry.hpp>

namespace pb::locomotion {
namespace {

constexpr const char* kNames[] = {
    "walk.phase",       "walk.step",        "walk.swing_side",  "walk.early_touchdowns", "walk.late_touchdowns",
    "walk.com.x",       "walk.com.y",       "walk.com.z",       "walk.com.vx",
    "walk.com.vy",      "walk.com.vz",      "walk.com.ax",      "walk.com.ay",
    "walk.com.az",      "walk.dcm.x",       "walk.dcm.y",       "walk.dcm.z",
    "walk.dcm_meas.x",  "walk.dcm_meas.y",  "walk.dcm_meas.z",  "walk.lf.x",
    "walk.lf.y",        "walk.lf.z",        "walk.rf.x",        "walk.rf.y",
    "walk.rf.z",        "walk.lf.contact",  "walk.rf.contact",  "walk.lf.cap",
    "walk.rf.cap",      "walk.lf.w_contact", "walk.rf.w_contact", "walk.lf.w_task",
    "walk.rf.w_task",
};
constexpr std::size_t kCount = sizeof(kNames) / sizeof(kNames[0]);

}  // namespace

std::size_t walkingChannelCount() { return kCount; }
const char* walkingChannelName(std::size_t i) { return i < kCount ? kNames[i] : nullptr; }

void writeWalkingChannels(const WalkingReference& r, double* out) {
  std::size_t k = 0;
  auto put = [&](double v) { out[k++] = v; };
  auto put3 = [&](const Eigen::Vector3d& v) {
    put(v.x());
    put(v.y());
    put(v.z());
  };
  put(static_cast<double>(static_cast<int>(r.phase)));
  put(r.step);
  put(r.swing_side);
  put(r.touchdowns_early);
  put(r.touchdowns_late);
  put3(r.com.pos);
  put3(r.com.vel);
  put3(r.com.acc);
  put3(r.dcm.pos);
  put3(r.dcm_measured);
  put3(r.foot[kLeft].pos);
  put3(r.foot[kRight].pos);
  put(r.foot[kLeft].in_contact);
  put(r.foot[kRight].in_contact);
  put(r.foot[kLeft].normal_force_cap);
  put(r.foot[kRight].normal_force_cap);
  put(r.foot[kLeft].contact_weight);
  put(r.foot[kRight].contact_weight);
  put(r.foot[kLeft].task_weight);
  put(r.foot[kRight].task_weight);
}

}  // namespace pb::locomotion
