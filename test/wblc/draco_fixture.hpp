// Shared set-up for the Draco2 WBLC tests: the shipped URDF and config, and a
// standing pose with the contact points on z = 0.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

#include "pushbench/wblc/wblc.hpp"

namespace draco_test {

inline std::string readFile(const std::string& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}
inline std::string urdfPath() { return std::string(PB_SOURCE_DIR) + "/robots/draco2/draco2.urdf"; }
inline std::string configPath() { return std::string(PB_SOURCE_DIR) + "/robots/draco2/wblc.yaml"; }

// Reference stand joints per leg [yaw, roll, pitch, knee, ankle] (robot-facts A6
// target_pos); the base is placed so that the lowest contact point is at z = 0.
inline void placeStanding(const pb::model::Model& m, pb::wblc::RobotInput& in) {
  const double leg[5] = {0.0, 0.0, -0.785, 1.3565, 1.0};
  const char* names[5] = {"HipYaw", "HipRoll", "HipPitch", "Knee", "Ankle"};
  for (const char* side : {"l", "r"})
    for (int k = 0; k < 5; ++k) in.q[7 + m.jointId(std::string(side) + names[k])] = leg[k];
  pb::model::Data d(m);
  pb::model::forwardKinematics(m, d, in.q, in.v);
  double zmin = 1e9;
  for (const char* f : {"lFootFront", "lFootBack", "rFootFront", "rFootBack"})
    zmin = std::min(zmin, pb::model::framePlacement(m, d, m.frameId(f)).translation().z());
  in.q[2] -= zmin;
}
inline pb::wblc::RobotInput standInput(const pb::wblc::Wblc& w) {
  pb::wblc::RobotInput in = w.makeInput();
  placeStanding(w.model(), in);
  return in;
}

// Valkyrie (the tests' second robot): its URDF, the nominal leg pose (legs
// -0.6 / 1.2 / -0.6, arms zero) with the pelvis at `base_z`, and a walking
// config whose walk starts at `start` after a stand of `stand` seconds.
inline std::string valkyrieUrdfPath() { return std::string(PB_SOURCE_DIR) + "/robots/valkyrie/valkyrie.urdf"; }
inline pb::wblc::RobotInput valkyrieStandInput(const pb::wblc::Wblc& w, double base_z) {
  pb::wblc::RobotInput in = w.makeInput();
  const auto& m = w.model();
  for (const char* side : {"left", "right"}) {
    in.q[7 + m.jointId(std::string(side) + "HipPitch")] = -0.6;
    in.q[7 + m.jointId(std::string(side) + "KneePitch")] = 1.2;
    in.q[7 + m.jointId(std::string(side) + "AnklePitch")] = -0.6;
  }
  in.q[2] = base_z;
  return in;
}
inline std::string valkyrieWalkConfig(double start, double stand) {
  return R"(
ik: {task_feedback: true}
tasks:
  - {name: lfoot, type: frame_pose, frame: leftCOP_Frame, kp: 400, kd: 40}
  - {name: rfoot, type: frame_pose, frame: rightCOP_Frame, kp: 400, kd: 40}
  - {name: com, type: com, kp: 100, kd: 20}
  - {name: pelvis, type: base_orientation, kp: 100, kd: 20}
  - {name: posture, type: joint_posture, kp: 100, kd: 20}
contacts:
  defaults: {type: surface, mu: 0.636, f_max: 1500.0, half_length: 0.135, half_width: 0.08}
  list: [{frame: leftCOP_Frame}, {frame: rightCOP_Frame}]
walking: {com_height: 0.9665, start_time: )" +
         std::to_string(start) + ", stand_time: " + std::to_string(stand) + R"(}
walking_map: {contacts: [leftCOP_Frame, rightCOP_Frame], foot_tasks: [lfoot, rfoot], pelvis_task: pelvis}
)";
}

}  // namespace draco_test
