// Config parsing: the shipped Draco2 file loads; bad input names file, key and problem.
#include <gtest/gtest.h>

#include <string>

#include "pushbench/wblc/config.hpp"

using namespace pb::wblc;

#ifndef PB_SOURCE_DIR
#error "PB_SOURCE_DIR must be defined"
#endif

namespace {
const char* kMinimal = R"(
ik: {task_feedback: true}
tasks:
  - {name: com, type: com, kp: 10, kd: [1, 2, 3]}
contacts:
  list:
    - {frame: a}
)";

std::string errorOf(const std::string& yaml) {
  try {
    parseConfig(yaml, "x.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(WblcConfig, ShippedDraco2ConfigLoads) {
  const WblcConfig c = loadConfigFile(std::string(PB_SOURCE_DIR) + "/robots/draco2/wblc.yaml");
  ASSERT_EQ(c.tasks.size(), 3u);
  EXPECT_EQ(c.tasks[0].type, "com");
  EXPECT_EQ(c.tasks[1].type, "base_orientation");
  EXPECT_EQ(c.contacts.size(), 4u);
  EXPECT_EQ(c.contacts[0].frame, "lFootFront");
  EXPECT_DOUBLE_EQ(c.contacts[3].mu, 0.7);
  EXPECT_DOUBLE_EQ(c.contacts[3].f_max, 1000.0);
  EXPECT_DOUBLE_EQ(c.kd.per_joint.at("lAnkle"), 1.0);
  EXPECT_DOUBLE_EQ(c.kp_h.default_value, 150.0);
  EXPECT_DOUBLE_EQ(c.pinv_threshold, 1e-3);
  EXPECT_DOUBLE_EQ(c.com.height, 0.70);
}

TEST(WblcConfig, MinimalAndGains) {
  const WblcConfig c = parseConfig(kMinimal, "x.yaml");
  EXPECT_EQ(Eigen::Vector3d(c.tasks[0].kp.head<3>()), Eigen::Vector3d(10, 10, 10));
  EXPECT_EQ(Eigen::Vector3d(c.tasks[0].kd.head<3>()), Eigen::Vector3d(1, 2, 3));
  GainSpec g;
  g.default_value = 2.0;
  g.per_joint["b"] = 5.0;
  const Eigen::VectorXd v = resolveGains(g, {"a", "b", "c"}, "x.yaml", "qp.kp_h");
  EXPECT_EQ(v, Eigen::Vector3d(2, 5, 2));
  g.per_joint["zz"] = 1.0;
  try {
    resolveGains(g, {"a", "b"}, "x.yaml", "qp.kp_h");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "x.yaml: qp.kp_h.zz: not a joint of the model");
  }
}

TEST(WblcConfig, Eq4HasNoTaskFeedbackByDefault) {
  const WblcConfig c = parseConfig("tasks: [{name: c, type: com}]\ncontacts: {list: [{frame: a}]}\n", "x.yaml");
  EXPECT_FALSE(c.task_feedback);
  EXPECT_EQ(c.tasks[0].kp, (Eigen::Matrix<double, 6, 1>::Zero()));
  // Gains without the switch would do nothing: refused, not ignored.
  EXPECT_EQ(errorOf("tasks: [{name: c, type: com, kp: 10}]\ncontacts: {list: [{frame: a}]}\n"),
            "x.yaml: tasks.0.kp: task gains act only with ik.task_feedback: true (eq. 4 has no task feedback)");
  EXPECT_TRUE(parseConfig(kMinimal, "x.yaml").task_feedback);
}

TEST(WblcConfig, ErrorsNameFileKeyAndProblem) {
  EXPECT_EQ(errorOf(std::string(kMinimal) + "bogus: 1\n"), "x.yaml: bogus: unknown key (allowed: contacts, ik, joint_pd, model, qp, reference, tasks, walking, walking_map)");
  EXPECT_EQ(errorOf(std::string(kMinimal) + "qp: {kp_h: abc}\n"), "x.yaml: qp.kp_h: must be a number, got 'abc'");
  EXPECT_EQ(errorOf(std::string(kMinimal) + "qp: {solver: osqp}\n"),
            "x.yaml: qp.solver: must be goldfarb_idnani or nlopt_slsqp, got 'osqp'");
  EXPECT_EQ(errorOf(std::string(kMinimal) + "qp: {w_force: 0}\n"), "x.yaml: qp.w_force: must be >= 1e-09, got 0");
  EXPECT_EQ(errorOf("contacts: {list: [{frame: a}]}\n"), "x.yaml: (top level): missing 'tasks'");
  EXPECT_EQ(errorOf(std::string(kMinimal) + "reference: {contact_ramps: [{frames: [b]}]}\n"),
            "x.yaml: reference.contact_ramps.0.frames: 'b' is not a configured contact");
  EXPECT_EQ(errorOf("tasks: [{name: c, type: foot}]\ncontacts: {list: [{frame: a}]}\n"),
            "x.yaml: tasks.0.type: 'foot' is not one of com | base_orientation | frame_position | frame_orientation | frame_pose | "
            "joint_posture | angular_momentum");
  EXPECT_EQ(errorOf("tasks: [{name: c, type: frame_position}]\ncontacts: {list: [{frame: a}]}\n"),
            "x.yaml: tasks.0: a frame_position task needs a 'frame'");
  EXPECT_EQ(errorOf("tasks: [{name: c, type: com, frame: a}]\ncontacts: {list: [{frame: a}]}\n"),
            "x.yaml: tasks.0.frame: only frame_* tasks take a frame");
  EXPECT_EQ(errorOf("tasks: [{name: c, type: frame_pose, frame: a, kp: [1, 2]}]\ncontacts: {list: [{frame: a}]}\n"),
            "x.yaml: tasks.0.kp: expected a number or a list of 3 or 6 numbers");
  EXPECT_EQ(errorOf("tasks: [{name: c, type: frame_pose, frame: a, target: {position: [0, 0], orientation: [1, 0, 0, 0]}}]\n"
                    "contacts: {list: [{frame: a}]}\n"),
            "x.yaml: tasks.0.target.position: expected a position [x, y, z]");
  EXPECT_EQ(errorOf("tasks: [{name: c, type: angular_momentum, target: 0}]\ncontacts: {list: [{frame: a}]}\n"),
            "x.yaml: tasks.0.target: angular_momentum tasks take no target");
  EXPECT_EQ(errorOf("tasks: [{name: c, type: com}]\ncontacts: {list: [{frame: a, type: surface}]}\n"),
            "x.yaml: contacts.list.0: a surface contact needs half_length > 0 and half_width > 0");
  EXPECT_EQ(errorOf("tasks: [\n"), errorOf("tasks: [\n"));  // deterministic
  EXPECT_EQ(errorOf("tasks: [\n").rfind("x.yaml:2: invalid YAML: ", 0), 0u) << errorOf("tasks: [\n");
  EXPECT_EQ(errorOf(std::string(kMinimal) + "joint_pd: {kd: {lAnkle: 1}}\n"),
            "x.yaml: joint_pd.kd: a per-joint gain map needs a 'default'");
}

// An input the config fuzzer found: a null key in a per-joint gain map escaped as YAML::InvalidNode.
TEST(WblcConfig, NullKeyInAGainMapIsAnError) {
  const std::string e = errorOf(std::string(kMinimal) + "joint_pd:\n  kp: 100\n  kd: {default: 20, , x: 1}\n");
  EXPECT_NE(e.find("x.yaml: joint_pd.kd: a per-joint gain map's keys are joint names"), std::string::npos) << e;
}
