// The documented facts the robot tests check (docs/robots.md is the prose version).
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

namespace pb::test_robots {

// ---- Draco2 -----------------------------------------------------------------------
inline const std::vector<std::string> kDracoJoints = {
    "lHipYaw", "lHipRoll", "lHipPitch", "lKnee", "lAnkle",
    "rHipYaw", "rHipRoll", "rHipPitch", "rKnee", "rAnkle"};
// D-19 masses: 9.67 + 2 * (2.962 + 0.408 + 6 + 3.5 + 0.4) = 36.21 kg.
constexpr double kDracoMass = 36.21;

// Per leg [HipYaw, HipRoll, HipPitch, Knee, Ankle], left = right.
using DracoLeg = std::array<double, 5>;
// D-FGA SIMULATION.yaml initial_configuration (the robot hangs above the ground).
constexpr DracoLeg kDracoHang = {0.0, 0.0, -0.87, 1.4565, 1.0};
// Foot flat (HipPitch + Knee + Ankle = 1.57, the D-19 ankle-origin pitch), CoM 0.70 m above
// the contact points and over the middle of the foot line.
constexpr DracoLeg kDracoStand = {0.0, 0.0, -0.725, 1.254, 1.57 + 0.725 - 1.254};
// D-FGA WALKING_PARAMS.yaml target_pos, for comparison with the robot-facts FK.
constexpr DracoLeg kDracoTargetPos = {0.0, 0.0, -0.785, 1.3565, 1.0};
constexpr DracoLeg kDracoStraight = {0.0, 0.0, 0.0, 0.0, 1.5708};

inline std::map<std::string, double> dracoPose(const DracoLeg& leg) {
  std::map<std::string, double> q;
  for (int i = 0; i < 5; ++i) {
    q[kDracoJoints[i]] = leg[i];
    q[kDracoJoints[5 + i]] = leg[i];
  }
  return q;
}

// ---- Valkyrie ---------------------------------------------------------------------
// Legs first, then torso, neck, left arm, right arm (depth-first from the pelvis).
inline const std::vector<std::string> kValkyrieJoints = {
    "leftHipYaw", "leftHipRoll", "leftHipPitch", "leftKneePitch", "leftAnklePitch", "leftAnkleRoll",
    "rightHipYaw", "rightHipRoll", "rightHipPitch", "rightKneePitch", "rightAnklePitch", "rightAnkleRoll",
    "torsoYaw", "torsoPitch", "torsoRoll",
    "lowerNeckPitch", "neckYaw", "upperNeckPitch",
    "leftShoulderPitch", "leftShoulderRoll", "leftShoulderYaw", "leftElbowPitch", "leftForearmYaw",
    "rightShoulderPitch", "rightShoulderRoll", "rightShoulderYaw", "rightElbowPitch", "rightForearmYaw"};
// V-PnC total 135.90 kg minus the dropped 1e-5 kg head IMU marker (fingers and lidar merged).
constexpr double kValkyrieMass = 135.8995;

// D-FGA Simulator/Dart/Valkyrie/Main.cpp initial pose (robot-facts B6).
inline std::map<std::string, double> valkyrieNominal() {
  return {{"leftHipPitch", -0.6},       {"leftKneePitch", 1.2},      {"leftAnklePitch", -0.6},
          {"rightHipPitch", -0.6},      {"rightKneePitch", 1.2},     {"rightAnklePitch", -0.6},
          {"rightShoulderPitch", 0.2},  {"rightShoulderRoll", 1.1},  {"rightElbowPitch", 0.4},
          {"rightForearmYaw", 1.5},     {"leftShoulderPitch", 0.2},  {"leftShoulderRoll", -1.1},
          {"leftElbowPitch", -0.4},     {"leftForearmYaw", 1.5}};
}

}  // namespace pb::test_robots
