// The walking metrics in closed loop: scenarios/valkyrie_walk.yaml under
// wblc_fixed until 0.4 s into the final stand, checked against an independent
// reading of the run's own log (the true CoM and the controller's telemetry, as
// logged); the foot checks run when the controller publishes the per-foot
// walking channels.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "pushbench/host/record/log_reader.hpp"
#include "log_rows.hpp"
#include "pushbench/host/run/runner.hpp"
#include "scratch.hpp"

namespace fs = std::filesystem;

namespace {

const pbtest::Scratch kScratch(fs::temp_directory_path(), "pb_test_walking_run_");

}  // namespace

TEST(WalkingRun, ValkyrieWalkMetricsMatchTheLog) {
  const pb::host::Scenario sc =
      pb::host::loadScenario(std::string(PB_SOURCE_DIR) + "/scenarios/valkyrie_walk.yaml", {"duration=11.5"});
  pb::host::RunOptions o;
  o.controller = "wblc_fixed";
  const fs::path out = kScratch.fresh("valkyrie_walk");
  o.out_dir = out.string();
  const pb::host::RunResult r = pb::host::runScenario(sc, o);
  ASSERT_NE(r.outcome, "failed") << r.reason;
  const pb::host::WalkingMetrics& w = r.walking;
  ASSERT_TRUE(w.available);
  EXPECT_EQ(w.fell, r.outcome == "fell");
  // The walk completes: six swings, the final stand from 2.5 s + the plan's 8.598 s (docs/locomotion.md
  // "DCM plan" with com_height 0.9665 m: b = 0.3139 s, settling 0.7227 s), the CoM on its reference.
  EXPECT_EQ(r.outcome, "completed");
  EXPECT_TRUE(w.completed) << (w.failed_checks.empty() ? "" : w.failed_checks[0]);
  EXPECT_TRUE(w.reached_final_stand);
  EXPECT_EQ(w.swings_planned, 6);
  EXPECT_EQ(w.swings_ended, 6);
  EXPECT_NEAR(w.walk_t1, 2.5 + 0.45 + 6 * 1.2 + 0.225 + 0.7227, 0.002);
  EXPECT_LT(w.final_com_error, w.tolerances.final_com);

  // The walk starts at the configuration's start_time (2.5 s): the first transfer tick.
  EXPECT_NEAR(w.walk_t0, 2.5, 1.5 * sc.physics.control_period);

  // The CoM IAE and swing count again, from the log: true CoM against tm.com.des.
  const pbtest::LogRows log = pbtest::readLogRows(out);
  const std::size_t t = log.col("time"), phase = log.col("tm.walk.phase"), step = log.col("tm.walk.step");
  const std::size_t com[3] = {log.col("com.x"), log.col("com.y"), log.col("com.z")};
  const std::size_t des[3] = {log.col("tm.com.des.x"), log.col("tm.com.des.y"), log.col("tm.com.des.z")};
  double iae = 0, last_step = -1;
  const double dt = sc.physics.control_period;
  for (const auto& row : log.rows) {
    if (row[phase] >= 1) last_step = row[step];
    if (row[t] < w.walk_t0 - 0.5 * dt || row[t] >= w.walk_t1 - 0.5 * dt) continue;
    double e2 = 0;
    for (int a = 0; a < 3; ++a) e2 += (row[des[a]] - row[com[a]]) * (row[des[a]] - row[com[a]]);
    iae += std::sqrt(e2) * dt;
  }
  EXPECT_NEAR(w.com_iae, iae, 1e-9 + 1e-9 * iae);
  EXPECT_GT(w.com_iae, 0.0);
  EXPECT_EQ(w.swings_ended, static_cast<int>(last_step));

  // Foot figures where published: every swing lands, after its planned touchdown, and the world's
  // contact frame lands at the height the controller's model planned it (the COP frames sit 9.5 mm
  // above the ground in this model), so world and plan name the same frame.
  if (w.feet_available) {
    EXPECT_EQ(w.steps_completed, 6);
    for (const auto& st : w.steps) {
      EXPECT_GE(st.landed_time, st.touchdown_time) << "step " << st.index;
      EXPECT_NEAR(st.landed.z(), st.planned.z(), 0.005) << "step " << st.index;
      EXPECT_GT(st.planned.z(), 0.005) << "step " << st.index;
    }
  } else {
    EXPECT_EQ(w.unchecked.size(), 4u);
  }
}

// valkyrie_walk_push.yaml is valkyrie_walk.yaml (its `base:`) plus the push: the
// same robot, controller settings, walk and termination, the base's paths
// resolved beside the base, nothing but the three keys it sets changed.
TEST(WalkingRun, PushScenarioIsTheWalkPlusThePush) {
  const std::string dir = std::string(PB_SOURCE_DIR) + "/scenarios/";
  YAML::Node walk = YAML::Load(pb::host::loadScenario(dir + "valkyrie_walk.yaml", {}).effective_yaml);
  YAML::Node push = YAML::Load(pb::host::loadScenario(dir + "valkyrie_walk_push.yaml", {}).effective_yaml);
  const YAML::Node d = push["disturbances"];
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0]["link"].as<std::string>(), "pelvis");
  EXPECT_EQ(d[0]["force"].as<std::vector<double>>(), (std::vector<double>{0, -100, 0}));
  EXPECT_EQ(d[0]["start"].as<double>(), 6.5);
  EXPECT_EQ(d[0]["duration"].as<double>(), 2.0);
  for (const char* key : {"description", "disturbances", "metrics"}) {
    walk.remove(key);
    push.remove(key);
  }
  EXPECT_EQ(YAML::Dump(push), YAML::Dump(walk));
}
