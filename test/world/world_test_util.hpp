// Small URDFs written into a per-process temp dir, and helpers shared by the world tests.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <string>

#include "pushbench/world/world.hpp"

namespace pbtest {

inline std::string writeUrdf(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "pb_world_" + std::to_string(::getpid()) + "_" + name + ".urdf";
  std::ofstream(path) << text;
  return path;
}

// <inertial> with a diagonal inertia; xyz/rpy of the inertial origin.
inline std::string inertial(const std::string& mass, const std::string& xyz = "0 0 0", const std::string& rpy = "0 0 0",
                            const std::string& ixx = "0.01", const std::string& iyy = "0.01",
                            const std::string& izz = "0.01", const std::string& ixy = "0") {
  return "<inertial><origin xyz=\"" + xyz + "\" rpy=\"" + rpy + "\"/><mass value=\"" + mass + "\"/><inertia ixx=\"" +
         ixx + "\" ixy=\"" + ixy + "\" ixz=\"0\" iyy=\"" + iyy + "\" iyz=\"0\" izz=\"" + izz + "\"/></inertial>";
}

inline std::string robot(const std::string& body) { return "<?xml version=\"1.0\"?>\n<robot name=\"t\">\n" + body + "\n</robot>\n"; }

inline pb::world::PhysicsSettings zeroGravity() {
  pb::world::PhysicsSettings p;
  p.gravity.setZero();
  p.ground_plane = false;
  return p;
}

}  // namespace pbtest
