// Walking telemetry: every named channel carries the field its name says, and
// exactly walkingChannelCount() values are written.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <pushbench/locomotion/telemetry.hpp>
#include <set>
#include <string>
#include <vector>

#include "walk_driver.hpp"

namespace loco = pb::locomotion;

TEST(LocomotionTelemetry, NamesMatchValues) {
  loco::WalkingGenerator gen{loco::WalkingConfig()};
  loco::WalkingReference mid;
  pbtest::walk(gen, pbtest::standingInput(), 1e-3, 3.0, [&](const loco::WalkingReference& r) {
    if (std::abs(r.time - 2.9) < 1e-9) mid = r;  // the first swing, so every field is non-trivial
  });
  ASSERT_EQ(mid.phase, loco::Phase::kSwing);
  const std::size_t n = loco::walkingChannelCount();
  std::vector<double> buf(n + 1, -12345.0);
  loco::writeWalkingChannels(mid, buf.data());
  EXPECT_EQ(buf[n], -12345.0) << "wrote past walkingChannelCount()";
  EXPECT_EQ(loco::walkingChannelName(n), nullptr);

  std::map<std::string, double> expect{
      {"walk.phase", 3}, {"walk.step", 0}, {"walk.swing_side", loco::kLeft}, {"walk.early_touchdowns", 0}, {"walk.late_touchdowns", 0},
      {"walk.lf.contact", 0}, {"walk.rf.contact", 1}, {"walk.lf.cap", 0}, {"walk.rf.cap", 1500},
      {"walk.lf.w_contact", mid.foot[0].contact_weight}, {"walk.rf.w_contact", mid.foot[1].contact_weight},
      {"walk.lf.w_task", 20}, {"walk.rf.w_task", 40}};
  const char* axes = "xyz";
  for (int i = 0; i < 3; ++i) {
    const std::string a(1, axes[i]);
    expect["walk.com." + a] = mid.com.pos[i];
    expect["walk.com.v" + a] = mid.com.vel[i];
    expect["walk.com.a" + a] = mid.com.acc[i];
    expect["walk.dcm." + a] = mid.dcm.pos[i];
    expect["walk.dcm_meas." + a] = mid.dcm_measured[i];
    expect["walk.lf." + a] = mid.foot[loco::kLeft].pos[i];
    expect["walk.rf." + a] = mid.foot[loco::kRight].pos[i];
  }
  ASSERT_EQ(expect.size(), n) << "every channel is checked";
  std::set<std::string> seen;
  for (std::size_t i = 0; i < n; ++i) {
    const std::string name = loco::walkingChannelName(i);
    ASSERT_TRUE(expect.count(name)) << name;
    EXPECT_TRUE(seen.insert(name).second) << "duplicate " << name;
    EXPECT_DOUBLE_EQ(buf[i], expect[name]) << name;
  }
  EXPECT_GT(mid.foot[0].pos.z(), 0.01);  // the swing foot is in the air: the fields differ
}
