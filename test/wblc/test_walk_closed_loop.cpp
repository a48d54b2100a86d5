// Closed loop through the real host (`pushbench run`, ODE world): Valkyrie walks
// scenarios/valkyrie_walk.yaml with wblc_fixed and wblc_adaptive, judged on the
// logged states against the footstep plan (issue tolerances, docs/locomotion.md
// "Closed loop"):
//   - every foot lands within 2 cm (horizontal) of its planned footstep, and stays
//     within it for the whole stance that follows;
//   - stance slip <= 1 cm: a foot in contact moves at most that far (horizontal)
//     from where its stance began;
//   - the final CoM is within 3 cm of the planned one (mid-point of the last two
//     footsteps, com_height above them);
//   - the CoM reference the controller tracks (com.des) steps by at most 5 mm at
//     a touchdown, where the DCM is replanned.
// Both the default restart and the authors' measured-DCM restart (seed corrected,
// com_restart: measured_dcm) are run, and touchdown by force (walking.touchdown: force,
// the authors' rule on the host's measured foot wrench, ABI 1.2).
// The plan is rebuilt here with pb_locomotion's footstep planner from the contact
// frames measured (by pb_model on the logged q) at the walk start, the same
// inputs the controller's generator uses. The run stops at 11.2 s, 0.08 s after
// the plan (with its settling) ends, so only the seconds the walk needs are simulated.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <pushbench/locomotion/config.hpp>
#include <pushbench/locomotion/footstep_plan.hpp>
#include <pushbench/model/model.hpp>
#include <pushbench/wblc/plugin_glue.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "abi_create_info.hpp"
#include "log_rows.hpp"
#include "pushbench/host/scenario/scenario.hpp"

namespace {

namespace pl = pb::locomotion;
namespace pm = pb::model;
using Log = pbtest::LogRows;


// Contact-frame poses of the model at the logged state of row r.
struct Feet {
  pl::FootPose pose[2];
};

class FootKinematics {
 public:
  FootKinematics(const std::string& urdf, const Log& log) : model_(pm::buildModelFromUrdfFile(urdf)), data_(model_), log_(log) {
    frame_[0] = model_.frameId("leftCOP_Frame");
    frame_[1] = model_.frameId("rightCOP_Frame");
    q_ = model_.neutral();
    v_.setZero(model_.nv);
  }
  Feet at(std::size_t r) {
    const char* ax[] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) q_[a] = log_.at(r, std::string("base.pos.") + ax[a]);
    const char* qa[] = {"w", "x", "y", "z"};
    for (int a = 0; a < 4; ++a) q_[3 + a] = log_.at(r, std::string("base.quat.") + qa[a]);
    for (int j = 0; j < model_.nj; ++j) q_[7 + j] = log_.at(r, "q." + model_.joint_names[static_cast<std::size_t>(j)]);
    pm::forwardKinematics(model_, data_, q_, v_);
    Feet f;
    for (int s = 0; s < 2; ++s) {
      const Eigen::Isometry3d X = pm::framePlacement(model_, data_, frame_[s]);
      f.pose[s].position = X.translation();
      f.pose[s].orientation = Eigen::Quaterniond(X.rotation());
    }
    return f;
  }

 private:
  pm::Model model_;
  pm::Data data_;
  const Log& log_;
  int frame_[2] = {-1, -1};
  Eigen::VectorXd q_, v_;
};

double horizontal(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - b).head<2>().norm(); }

void walks(const std::string& controller, const std::string& tag, const std::string& sets = "") {
  const std::string scenario = std::string(PB_SOURCE_DIR) + "/scenarios/valkyrie_walk.yaml";
  const std::string out = std::string(PB_RUN_DIR) + "/valkyrie_walk" + tag;
  const std::string cmd = std::string("\"") + PB_PUSHBENCH_EXE + "\" run \"" + scenario + "\" --controller \"" + controller +
                          "\" --quiet --out \"" + out + "\" --set duration=11.2 --set 'metrics.window=[2.5,11.2]'" + sets;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream sf(out + "/summary.json");
  std::stringstream ss;
  ss << sf.rdbuf();
  const std::string summary = ss.str();
  EXPECT_NE(summary.find("\"outcome\": \"completed\""), std::string::npos) << "the run did not complete: " << out;
  // The host's walking metrics (true ODE feet, docs/cli.md "walking") judge the same tolerances with
  // every check evaluated; the computation below is an independent one on the controller's model.
  const auto walking = summary.find("\"walking\":");
  ASSERT_NE(walking, std::string::npos) << "no walking section in " << out << "/summary.json";
  EXPECT_NE(summary.find("\"completed\": true", walking), std::string::npos) << out << "/summary.json: walking not completed";
  EXPECT_NE(summary.find("\"unchecked\": []", walking), std::string::npos) << out << "/summary.json: walking checks missing";

  const pl::WalkingConfig cfg = pl::parseWalkingConfig(YAML::LoadFile(scenario)["controller"]["walking"], scenario);
  const pbtest::LogRows log = pbtest::readLogRows(out);
  ASSERT_GT(log.rows.size(), 100u);
  FootKinematics kin(std::string(PB_SOURCE_DIR) + "/robots/valkyrie/valkyrie.urdf", log);

  // The walk starts on the first tick of the transfer phase (walk.phase 1).
  std::size_t r0 = 0;
  while (r0 < log.rows.size() && log.at(r0, "tm.walk.phase") != 1.0) ++r0;
  ASSERT_LT(r0, log.rows.size()) << "the walk never started";
  const Feet start = kin.at(r0);
  std::vector<pl::Footstep> plan;
  pl::buildFootstepPlan(cfg, start.pose[0], start.pose[1], plan);
  ASSERT_EQ(plan.size(), 6u);

  const char* contact[2] = {"tm.walk.contact.leftCOP_Frame", "tm.walk.contact.rightCOP_Frame"};
  Eigen::Vector3d stance_origin[2] = {start.pose[0].position, start.pose[1].position};
  int target[2] = {-1, -1};  // footstep the foot stands on (-1: its start pose)
  double prev[2] = {1.0, 1.0};
  std::size_t landed = 0;
  double worst_place = 0.0, worst_slip = 0.0, worst_com_step = 0.0;
  auto comRef = [&](std::size_t r) {
    return Eigen::Vector3d(log.at(r, "tm.com.des.x"), log.at(r, "tm.com.des.y"), log.at(r, "tm.com.des.z"));
  };
  for (std::size_t r = r0; r < log.rows.size(); ++r) {
    const Feet f = kin.at(r);
    for (int s = 0; s < 2; ++s) {
      const double c = log.at(r, contact[s]);
      if (c == 1.0 && prev[s] == 0.0) {  // touchdown: the next footstep of this side
        worst_com_step = std::max(worst_com_step, (comRef(r) - comRef(r - 1)).norm());
        ASSERT_LT(landed, plan.size());
        EXPECT_EQ(static_cast<int>(plan[landed].side), s) << "touchdown " << landed << " on the wrong side";
        target[s] = static_cast<int>(landed++);
        stance_origin[s] = f.pose[s].position;
      }
      if (c == 1.0) {
        worst_slip = std::max(worst_slip, horizontal(f.pose[s].position, stance_origin[s]));
        if (target[s] >= 0)
          worst_place = std::max(worst_place, horizontal(f.pose[s].position, plan[static_cast<std::size_t>(target[s])].pose.position));
      }
      prev[s] = c;
    }
  }
  EXPECT_EQ(landed, plan.size()) << "not every swing landed";
  EXPECT_LE(worst_place, 0.02);
  EXPECT_LE(worst_slip, 0.01);
  EXPECT_LE(worst_com_step, 0.005) << "the CoM reference steps at a touchdown";

  const std::size_t last = log.rows.size() - 1;
  const Eigen::Vector3d com(log.at(last, "com.x"), log.at(last, "com.y"), log.at(last, "com.z"));
  const Eigen::Vector3d com_plan = 0.5 * (plan[plan.size() - 1].pose.position + plan[plan.size() - 2].pose.position) +
                                   Eigen::Vector3d(0.0, 0.0, cfg.com_height);
  const double com_err = (com - com_plan).norm();
  EXPECT_LE(com_err, 0.03);
  std::cout << "valkyrie_walk (" << tag << "): " << landed << " touchdowns, worst placement " << worst_place
            << " m, worst stance slip " << worst_slip << " m, final CoM error " << com_err << " m (xy "
            << horizontal(com, com_plan) << ", z " << com.z() - com_plan.z() << "), largest CoM-reference step at a touchdown "
            << worst_com_step << " m\n";
}

}  // namespace

TEST(WblcWalking, ValkyrieWalksFiveStepsFixed) { walks(PB_WBLC_FIXED_SO, "-fixed"); }

#ifdef PB_WBLC_ADAPTIVE_SO
TEST(WblcWalking, ValkyrieWalksFiveStepsAdaptive) { walks(PB_WBLC_ADAPTIVE_SO, "-adaptive"); }
#endif

namespace {

// summary.json of `pushbench run valkyrie_walk_push.yaml` (the paper's 100 N from -y on [6.5, 8.5) s).
std::string pushedWalk(const std::string& controller, const std::string& sets, const std::string& tag) {
  const std::string scenario = std::string(PB_SOURCE_DIR) + "/scenarios/valkyrie_walk_push.yaml";
  const std::string out = std::string(PB_RUN_DIR) + "/valkyrie_walk_push" + tag;
  const std::string cmd = std::string("\"") + PB_PUSHBENCH_EXE + "\" run \"" + scenario + "\" --controller \"" + controller +
                          "\" --quiet --force --out \"" + out + "\" --set duration=11.2 --set log.format=none " + sets;
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(rc, 0) << cmd;  // also when the robot fell: a result
  std::ifstream sf(out + "/summary.json");
  std::stringstream ss;
  ss << sf.rdbuf();
  return ss.str();
}

bool walkCompleted(const std::string& summary) {
  const auto walking = summary.find("\"walking\":");
  return walking != std::string::npos && summary.find("\"completed\": true", walking) != std::string::npos;
}

}  // namespace

#ifdef PB_WBLC_ADAPTIVE_SO
// Paper 4.3.2: with fixed gains the 100 N push ends the walk; the adaptive controller with the
// estimate read from the dynamics and the plan leaning into it walks through it, within the
// walking tolerances (docs/results_walking.md).
TEST(WblcWalking, ValkyrieWalksThroughThePaperPushLeaningIntoIt) {
  EXPECT_FALSE(walkCompleted(pushedWalk(PB_WBLC_FIXED_SO, "", "-fixed"))) << "the fixed controller walked through it";
  const std::string lean = pushedWalk(
      PB_WBLC_ADAPTIVE_SO, "--set controller_configs.wblc_adaptive=../robots/valkyrie/wblc_adaptive_lean.yaml", "-lean");
  EXPECT_NE(lean.find("\"outcome\": \"completed\""), std::string::npos) << lean;
  EXPECT_TRUE(walkCompleted(lean)) << lean;
}
#endif

// The authors' replanning: the DCM plan restarts from the measured DCM at every
// touchdown (replan_from: measured, the default) and the CoM reference from the
// measured DCM split by eq. (37) with the position kept (com_restart: measured_dcm).
const char* const kMeasuredDcm = " --set controller.walking.com_restart=measured_dcm";
TEST(WblcWalking, ValkyrieWalksFiveStepsMeasuredDcmFixed) { walks(PB_WBLC_FIXED_SO, "-fixed-measured-dcm", kMeasuredDcm); }

#ifdef PB_WBLC_ADAPTIVE_SO
TEST(WblcWalking, ValkyrieWalksFiveStepsMeasuredDcmAdaptive) {
  walks(PB_WBLC_ADAPTIVE_SO, "-adaptive-measured-dcm", kMeasuredDcm);
}
#endif

// The authors' touchdown: after half the swing, |Fz| >= 10 N on the swing foot ends it, read
// from the host's measured contact wrench (pb_state.contact_wrench).
const char* const kForceTouchdown = " --set controller.walking.touchdown=force";
TEST(WblcWalking, ValkyrieWalksFiveStepsForceTouchdownFixed) { walks(PB_WBLC_FIXED_SO, "-fixed-force", kForceTouchdown); }

#ifdef PB_WBLC_ADAPTIVE_SO
TEST(WblcWalking, ValkyrieWalksFiveStepsForceTouchdownAdaptive) {
  walks(PB_WBLC_ADAPTIVE_SO, "-adaptive-force", kForceTouchdown);
}
#endif

// With touchdown: force the WBLC plugin needs the contact wrenches: create refuses a host below
// ABI 1.2 and a scenario whose contacts.frames lack a walking contact, each with one line.
TEST(WblcWalking, ForceTouchdownRefusesAHostWithoutTheWrench) {
  const std::string scenario = std::string(PB_SOURCE_DIR) + "/scenarios/valkyrie_walk.yaml";
  const pb::host::Scenario sc = pb::host::loadScenario(scenario, {"controller.walking.touchdown=force"});
  const pb::host::ControllerConfig& cfg = sc.configFor("wblc_fixed");
  const std::string urdf_path = std::string(PB_SOURCE_DIR) + "/robots/valkyrie/valkyrie.urdf";
  std::ifstream uf(urdf_path);
  std::stringstream us;
  us << uf.rdbuf();
  const pm::Model m = pm::buildModelFromUrdfFile(urdf_path);
  const pb_controller_api api = pb::wblc::PluginGlue<pb::wblc::WblcController>::table("wblc_fixed", "1", "test");
  char err[512] = "";
  auto create = [&](const std::vector<std::string>& frames, uint32_t host_minor) {
    const pbtest::AbiCreateInfo ci(us.str(), urdf_path, m.joint_names, frames, cfg.text, cfg.path);
    pb_create_info info = *ci.get();
    info.host_abi_minor = host_minor;
    err[0] = '\0';
    pb_controller* c = api.create(&info, err, sizeof err);
    if (c) api.destroy(c);
    return c != nullptr;
  };
  const std::vector<std::string> feet = {"leftCOP_Frame", "rightCOP_Frame"};
  EXPECT_TRUE(create(feet, PB_ABI_MINOR)) << err;
  EXPECT_FALSE(create(feet, 1));
  EXPECT_EQ(std::string(err), cfg.path + ": walking.touchdown: force needs the measured contact wrenches of ABI 1.2; the host speaks 1.1");
  EXPECT_FALSE(create({"leftCOP_Frame"}, PB_ABI_MINOR));
  EXPECT_EQ(std::string(err),
            cfg.path + ": walking.touchdown: force needs the wrench of 'rightCOP_Frame', which is not among the scenario's contacts.frames");
}
