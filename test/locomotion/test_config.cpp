// The `walking:` section: values read, defaults kept, every bad input named.
#include <gtest/gtest.h>

#include <pushbench/locomotion/config.hpp>
#include <string>

namespace loco = pb::locomotion;

namespace {
std::string errorOf(const std::string& yaml) {
  try {
    loco::parseWalkingConfigText(yaml, "walk.yaml");
  } catch (const loco::WalkingConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(LocomotionConfig, ReadsEveryKey) {
  const auto c = loco::parseWalkingConfigText(R"(
walking:
  steps: 3
  stride: 0.3
  width: 0.25
  first_side: right
  yaw: 0.1
  square_up: false
  swing_height: 0.07
  t_ss: 0.8
  t_ds: 0.4
  alpha: 0.4
  initial_transfer: 0.2
  settle: 0.95
  start_time: 1.5
  stand_time: 0.5
  com_height: 1.0
  touchdown: force
  touchdown_tolerance: 0.003
  touchdown_force: 12
  touchdown_after: 0.6
  touchdown_extension: 0.1
  nominal_cap: 1200
  weights: {contact_stance: 50, contact_swing: 0.01, foot_stance: 30, foot_swing: 10}
  dcm_velocity_filter: 0.2
  replan_from: reference
  com_restart: measured_dcm
)",
                                                "walk.yaml");
  EXPECT_EQ(c.steps, 3);
  EXPECT_DOUBLE_EQ(c.stride, 0.3);
  EXPECT_DOUBLE_EQ(c.width, 0.25);
  EXPECT_EQ(c.first_side, loco::kRight);
  EXPECT_DOUBLE_EQ(c.yaw, 0.1);
  EXPECT_FALSE(c.square_up);
  EXPECT_DOUBLE_EQ(c.swing_height, 0.07);
  EXPECT_DOUBLE_EQ(c.t_ss, 0.8);
  EXPECT_DOUBLE_EQ(c.t_ds, 0.4);
  EXPECT_DOUBLE_EQ(c.alpha, 0.4);
  EXPECT_DOUBLE_EQ(c.initial_transfer, 0.2);
  EXPECT_DOUBLE_EQ(c.settle, 0.95);
  EXPECT_DOUBLE_EQ(c.start_time, 1.5);
  EXPECT_DOUBLE_EQ(c.stand_time, 0.5);
  EXPECT_DOUBLE_EQ(c.com_height, 1.0);
  EXPECT_EQ(c.touchdown, loco::Touchdown::kForce);
  EXPECT_DOUBLE_EQ(c.touchdown_tolerance, 0.003);
  EXPECT_DOUBLE_EQ(c.touchdown_force, 12);
  EXPECT_DOUBLE_EQ(c.touchdown_after, 0.6);
  EXPECT_DOUBLE_EQ(c.touchdown_extension, 0.1);
  EXPECT_DOUBLE_EQ(c.nominal_cap, 1200);
  EXPECT_DOUBLE_EQ(c.w_contact_stance, 50);
  EXPECT_DOUBLE_EQ(c.w_contact_swing, 0.01);
  EXPECT_DOUBLE_EQ(c.w_foot_stance, 30);
  EXPECT_DOUBLE_EQ(c.w_foot_swing, 10);
  EXPECT_DOUBLE_EQ(c.dcm_velocity_filter, 0.2);
  EXPECT_EQ(c.replan_from, loco::ReplanFrom::kReference);
  EXPECT_EQ(c.com_restart, loco::ComRestart::kMeasuredDcm);
}

TEST(LocomotionConfig, ComRestartValues) {
  auto restart = [](const std::string& v) {
    return loco::parseWalkingConfigText("walking:\n  com_restart: " + v + "\n", "walk.yaml").com_restart;
  };
  EXPECT_EQ(restart("reference"), loco::ComRestart::kReference);
  EXPECT_EQ(restart("measured_com"), loco::ComRestart::kMeasuredCom);
  EXPECT_EQ(restart("measured_dcm"), loco::ComRestart::kMeasuredDcm);
  EXPECT_EQ(restart("measured_dcm_literal"), loco::ComRestart::kMeasuredDcmLiteral);
  EXPECT_THROW(restart("dcm"), loco::WalkingConfigError);
}

TEST(LocomotionConfig, AbsentSectionGivesDefaults) {
  const auto c = loco::parseWalkingConfigText("other: 1\n", "walk.yaml");
  const loco::WalkingConfig d;
  EXPECT_EQ(c.steps, d.steps);
  EXPECT_DOUBLE_EQ(c.com_height, 1.015);
  EXPECT_DOUBLE_EQ(c.t_ss, 0.75);
  EXPECT_DOUBLE_EQ(c.t_ds, 0.45);
  EXPECT_DOUBLE_EQ(c.stride, 0.2);
}

TEST(LocomotionConfig, BadInputIsOneLineNamingFileLineAndKey) {
  EXPECT_EQ(errorOf("walking:\n  stepz: 3\n"), "walk.yaml:2: walking.stepz: unknown key (allowed: alpha, com_height, com_restart, dcm_velocity_filter, first_side, initial_transfer, lean_margin, nominal_cap, replan_from, settle, square_up, stand_time, start_time, steps, stride, swing_height, t_ds, t_ss, touchdown, touchdown_after, touchdown_extension, touchdown_force, touchdown_tolerance, weights, width, yaw)");
  EXPECT_EQ(errorOf("walking:\n  alpha: 1.5\n"), "walk.yaml:2: walking.alpha: must be <= 0.95, got 1.5");
  EXPECT_EQ(errorOf("walking:\n  touchdown: contact\n"),
            "walk.yaml:2: walking.touchdown: must be time or force, got 'contact'");
  EXPECT_EQ(errorOf("walking:\n  steps: 2.5\n"), "walk.yaml:2: walking.steps: must be an integer, got '2.5'");
  EXPECT_EQ(errorOf("walking:\n  t_ss: fast\n"), "walk.yaml:2: walking.t_ss: must be a number, got 'fast'");
  EXPECT_EQ(errorOf("walking:\n  first_side: up\n"),
            "walk.yaml:2: walking.first_side: must be left or right, got 'up'");
  EXPECT_EQ(errorOf("walking:\n  weights: {foot: 3}\n"), "walk.yaml:2: walking.weights.foot: unknown key (allowed: contact_stance, contact_swing, foot_stance, foot_swing)");
  EXPECT_EQ(errorOf("walking:\n  t_ds: .nan\n"), "walk.yaml:2: walking.t_ds: must be a number, got NaN");
  EXPECT_EQ(errorOf("walking:\n  start_time: 0.5\n  stand_time: 1.0\n"),
            "walk.yaml:3: walking.stand_time: must not exceed start_time");
  EXPECT_EQ(errorOf("walking: 3\n"), "walk.yaml:1: walking: must be a map, got '3'");
  const std::string syntax = errorOf("walking: [\n");
  EXPECT_EQ(syntax.rfind("walk.yaml:2: invalid YAML: ", 0), 0u) << syntax;
  EXPECT_EQ(syntax.find('\n'), std::string::npos);
}
