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

// Base box on two two-link legs with sphere feet: contacts, limits and random torques.
inline std::string bipedUrdf() {
  std::string legs;
  for (const char* side : {"l", "r"}) {
    const std::string s = side, y = s == "l" ? "0.1" : "-0.1";
    legs += "<link name=\"" + s + "Thigh\">" + inertial("1", "0 0 -0.15") + "</link>"
            "<link name=\"" + s + "Shank\">" + inertial("0.8", "0 0 -0.15") +
            "<collision><origin xyz=\"0 0 -0.3\"/><geometry><sphere radius=\"0.03\"/></geometry></collision></link>"
            "<joint name=\"" + s + "Hip\" type=\"revolute\"><parent link=\"base\"/><child link=\"" + s + "Thigh\"/>"
            "<origin xyz=\"0 " + y + " -0.1\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"50\" velocity=\"10\"/></joint>"
            "<joint name=\"" + s + "Knee\" type=\"revolute\"><parent link=\"" + s + "Thigh\"/><child link=\"" + s + "Shank\"/>"
            "<origin xyz=\"0 0 -0.3\"/><axis xyz=\"0 1 0\"/><limit lower=\"0\" upper=\"2\" effort=\"50\" velocity=\"10\"/></joint>";
  }
  return robot("<link name=\"base\">" + inertial("5", "0 0 0", "0 0 0", "0.05", "0.05", "0.05") +
               "<collision><geometry><box size=\"0.2 0.3 0.2\"/></geometry></collision></link>" + legs);
}

}  // namespace pbtest
