// WalkingMeter on synthetic walks: every figure is known by construction, and
// each check would fail if the metric measured at another moment (plan
// touchdown instead of landing), along another axis (3-D slip), over another
// window (the initial stand) or against another reference.
#include <gtest/gtest.h>
#include <pushbench/telemetry_names.h>

#include <nlohmann/json.hpp>

#include "pushbench/host/record/run_record.hpp"
#include "pushbench/host/record/walking_metrics.hpp"

using pb::host::WalkingFootSample;
using pb::host::WalkingMeter;
using pb::host::WalkingMetrics;

namespace {

constexpr double kDt = 0.001;

// Channel layout of the synthetic controller.
enum Channel { kPhase, kStep, kComX, kComY, kComZ, kLc, kLx, kLy, kLz, kRc, kRx, kRy, kRz, kCount };
const std::vector<std::string> kNames = {PB_TM_WALK_PHASE, PB_TM_WALK_STEP, PB_TM_COM_DES_X, PB_TM_COM_DES_Y, PB_TM_COM_DES_Z,
                                         "walk.contact.L", "walk.target.L.x", "walk.target.L.y", "walk.target.L.z",
                                         "walk.contact.R", "walk.target.R.x", "walk.target.R.y", "walk.target.R.z"};
const std::vector<std::string> kFeet = {"L", "R"};

// One step of the left foot, then the final stand. Times [s]:
//   [0, 0.5) initial stand (CoM error 1 m: must not count), [0.5, 1.0) transfer,
//   [1.0, 1.2) lift-off L, [1.2, 2.0) swing L, [2.0, 2.5) transfer, [2.5, 3.0) final stand.
// The left foot is still 4 mm up at the plan's touchdown (2.0 s) and lands at 2.05 s at
// (0.213, 0.1, 0), 13 mm past its target (0.2, 0.1, 0); it then slides (4, 3) mm and sinks
// 3 mm. The right foot slides 2 mm during its stance. CoM error: 10 mm during the walk,
// 20 mm in the final stand.
struct Walk {
  double land_time = 2.05;
  Eigen::Vector3d land = {0.213, 0.1, 0.0};
  Eigen::Vector2d slide = {0.004, 0.003};
  double fall_at = NAN;  // the fall detector fires from then on
  bool publish_feet = true;
  bool publish_phase = true;

  WalkingMetrics run() const {
    std::vector<std::string> names = kNames;
    if (!publish_feet) names.resize(kLc);
    if (!publish_phase) names[kPhase] = "something.else";
    WalkingMeter meter(names, kFeet, kDt);
    std::vector<double> tm(kCount, 0.0);
    WalkingFootSample feet[2];
    for (long k = 0; k < 3000; ++k) {
      const double t = k * kDt;
      const double phase = t < 0.5 ? 0 : t < 1.0 ? 1 : t < 1.2 ? 2 : t < 2.0 ? 3 : t < 2.5 ? 1 : 4;
      tm[kPhase] = phase;
      tm[kStep] = t < 0.5 ? -1 : t < 2.0 ? 0 : 1;
      const Eigen::Vector3d com(0.1, 0.05, 0.9);
      const double err = t < 0.5 ? 1.0 : t < 2.5 ? 0.01 : 0.02;
      tm[kComX] = com.x() + err;
      tm[kComY] = com.y();
      tm[kComZ] = com.z();
      tm[kLc] = (t >= 1.2 && t < 2.0) ? 0.0 : 1.0;
      tm[kLx] = t < 1.2 ? 0.0 : 0.2;
      tm[kLy] = 0.1;
      tm[kLz] = 0.0;
      tm[kRc] = 1.0;
      tm[kRx] = 0.0;
      tm[kRy] = -0.1;
      tm[kRz] = 0.0;
      // Left foot: on the ground at the start, in the air from 1.2 s until land_time.
      if (t < 1.2) {
        feet[0] = {{0.0, 0.1, 0.0}, true};
      } else if (t < land_time) {
        const double u = std::min(1.0, (t - 1.2) / 0.8);
        feet[0] = {Eigen::Vector3d(u * land.x(), 0.1, 0.004), false};
      } else {
        const double s = std::min(1.0, (t - land_time) / 0.3);
        feet[0] = {land + Eigen::Vector3d(s * slide.x(), s * slide.y(), -0.003 * s), true};
      }
      // Right foot: slides 2 mm along y during the swing of the left one.
      feet[1] = {{0.0, -0.1 - 0.002 * std::clamp((t - 1.2) / 0.5, 0.0, 1.0), 0.0}, true};
      meter.push(t, tm.data(), com, feet, t >= fall_at);
    }
    return meter.result(fall_at);
  }
};

}  // namespace

TEST(WalkingMetrics, OneStepWalkFiguresByConstruction) {
  const WalkingMetrics m = Walk().run();
  ASSERT_TRUE(m.available);
  ASSERT_TRUE(m.feet_available);
  EXPECT_DOUBLE_EQ(m.walk_t0, 0.5);
  EXPECT_NEAR(m.walk_t1, 2.5, 1e-12);
  EXPECT_TRUE(m.reached_final_stand);
  EXPECT_FALSE(m.fell);
  EXPECT_EQ(m.swings_planned, 1);
  EXPECT_EQ(m.swings_ended, 1);
  EXPECT_EQ(m.steps_completed, 1);
  // 2000 ticks of 10 mm over the walk window; the initial stand's 1 m does not count.
  EXPECT_NEAR(m.com_iae, 0.02, 1e-9);
  EXPECT_NEAR(m.com_error_max, 0.01, 1e-12);
  EXPECT_NEAR(m.final_com_error, 0.02, 1e-12);
  ASSERT_EQ(m.steps.size(), 1u);
  const auto& st = m.steps[0];
  EXPECT_EQ(st.foot, "L");
  EXPECT_NEAR(st.touchdown_time, 2.0, 1e-12);
  EXPECT_NEAR(st.landed_time, 2.05, 1e-12);
  // Measured where it landed (13 mm), not where it hung at the plan's touchdown (~13.6 mm, 4 mm up).
  EXPECT_NEAR(st.placement_error, 0.013, 1e-12);
  EXPECT_NEAR((st.landed - Eigen::Vector3d(0.213, 0.1, 0.0)).norm(), 0.0, 1e-12);
  // Horizontal slide of 5 mm (3-4-5); the 3 mm sink is not slip.
  EXPECT_NEAR(st.stance_slip, 0.005, 1e-12);
  ASSERT_EQ(m.initial_slip.size(), 2u);
  EXPECT_NEAR(m.initial_slip[0], 0.0, 1e-12);
  EXPECT_NEAR(m.initial_slip[1], 0.002, 1e-12);
  EXPECT_NEAR(m.slip_max, 0.005, 1e-12);
  EXPECT_NEAR(m.placement_error_max, 0.013, 1e-12);
  EXPECT_TRUE(m.completed) << (m.failed_checks.empty() ? "" : m.failed_checks[0]);
  EXPECT_TRUE(m.unchecked.empty());
}

TEST(WalkingMetrics, EachToleranceFailsItsOwnCheck) {
  Walk far;
  far.land = {0.225, 0.1, 0.0};  // 25 mm past the target
  WalkingMetrics m = far.run();
  EXPECT_FALSE(m.completed);
  EXPECT_EQ(m.failed_checks, std::vector<std::string>{"placement"});
  EXPECT_NEAR(m.placement_error_max, 0.025, 1e-12);

  Walk sliding;
  sliding.slide = {0.012, 0.0};  // a stance foot slides 12 mm
  m = sliding.run();
  EXPECT_EQ(m.failed_checks, std::vector<std::string>{"slip"});
  EXPECT_NEAR(m.slip_max, 0.012, 1e-12);

  Walk never;
  never.land_time = 10.0;  // the foot never reaches the ground
  m = never.run();
  EXPECT_EQ(m.steps_completed, 0);
  EXPECT_TRUE(std::isnan(m.steps[0].placement_error));
  EXPECT_EQ(m.failed_checks, (std::vector<std::string>{"steps_landed", "feet_on_ground"}));
}

TEST(WalkingMetrics, AFallStopsTheMeasurement) {
  Walk fall;
  fall.fall_at = 1.5;  // in the swing
  const WalkingMetrics m = fall.run();
  EXPECT_TRUE(m.fell);
  EXPECT_FALSE(m.reached_final_stand);
  EXPECT_EQ(m.swings_ended, 0);
  EXPECT_EQ(m.steps_completed, 0);
  EXPECT_TRUE(m.steps.empty());  // the touchdown at 2.0 s came after the fall
  EXPECT_NEAR(m.walk_t1, 1.5, 1e-9);
  EXPECT_NEAR(m.com_iae, 0.01, 1e-9);  // [0.5, 1.5) only
  EXPECT_EQ(m.failed_checks, (std::vector<std::string>{"not_fallen", "final_stand"}));
  EXPECT_FALSE(m.completed);
}

TEST(WalkingMetrics, WithoutTheFeetChannelsTheFootChecksAreUnchecked) {
  Walk w;
  w.publish_feet = false;
  const WalkingMetrics m = w.run();
  EXPECT_TRUE(m.available);
  EXPECT_FALSE(m.feet_available);
  EXPECT_EQ(m.steps_completed, -1);
  EXPECT_TRUE(std::isnan(m.placement_error_max));
  EXPECT_NEAR(m.com_iae, 0.02, 1e-9);
  EXPECT_EQ(m.unchecked, (std::vector<std::string>{"steps_landed", "placement", "slip", "feet_on_ground"}));
  EXPECT_TRUE(m.completed);

  Walk standing;
  standing.publish_phase = false;
  EXPECT_FALSE(standing.run().available);
}

// The "walking" object of summary.json: written only when available, read back equal.
TEST(WalkingMetrics, SummaryJsonRoundTrip) {
  pb::host::RunResult r;
  r.outcome = "completed";
  nlohmann::ordered_json j = r;
  EXPECT_FALSE(j.contains("walking"));
  Walk far;
  far.land = {0.225, 0.1, 0.0};
  r.walking = far.run();
  j = r;
  ASSERT_TRUE(j.contains("walking"));
  EXPECT_EQ(j["walking"]["failed_checks"], nlohmann::ordered_json::array({"placement"}));
  EXPECT_TRUE(j["walking"]["final_com_error"].is_number());
  pb::host::RunResult back;
  pb::host::from_json(j, back);
  EXPECT_EQ(nlohmann::ordered_json(back).dump(), j.dump());
  EXPECT_EQ(back.walking.steps[0].foot, "L");
  EXPECT_EQ(back.walking.swings_planned, 1);
  j["walking"]["swings_planned"] = -2;
  try {
    pb::host::from_json(j, back);
    FAIL() << "a negative count must be refused";
  } catch (const pb::host::HostError& e) {
    EXPECT_EQ(std::string(e.what()), "walking.swings_planned: must be a count or null");
  }
}
