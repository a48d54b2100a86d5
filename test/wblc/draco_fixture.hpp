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
inline pb::wblc::RobotInput standInput(const pb::wblc::Wblc& w) {
  pb::wblc::RobotInput in = w.makeInput();
  const auto& m = w.model();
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
  return in;
}

}  // namespace draco_test
