// What the campaign tests share: a scratch folder, the pushbench executable
// run with its output captured, a short campaign on the hanging Draco2.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace pb_test {

namespace fs = std::filesystem;

inline const std::string kSrc = PB_SOURCE_DIR;
inline const std::string kExe = PB_PUSHBENCH;

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("pb_campaign_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A short hanging-robot campaign with joint_pd: 2 grid values x 3 random draws.
inline std::string campaignText(const fs::path& out, const std::string& extra = "") {
  return "scenario: " + kSrc + "/scenarios/draco2_hang.yaml\n"
         "set: {duration: 0.2, metrics.window: [0.0, 0.2]}\n"
         "controllers:\n  - {plugin: joint_pd}\n  - {plugin: joint_pd, label: pd_soft, set: {controller.kp.lKnee: 100}}\n"
         "grid:\n  - {key: physics.friction, values: [0.5, 1.0]}\n"
         "random:\n  samples: 3\n  seed: 11\n  axes:\n"
         "    - {key: harness.stiffness, uniform: [20000, 40000]}\n"
         "timeout: 60\nout: " + out.string() + "\n" + extra;
}

inline int run(const std::vector<std::string>& args, std::string* output = nullptr) {
  std::string cmd = "'" + kExe + "'";
  for (const auto& a : args) cmd += " '" + a + "'";
  cmd += " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char b[4096];
  while (std::fgets(b, sizeof b, p)) out += b;
  const int st = pclose(p);
  if (output) *output = out;
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

inline fs::path write(const fs::path& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir / name) << text;
  return dir / name;
}

}  // namespace pb_test
