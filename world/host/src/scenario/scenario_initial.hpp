// The `initial:` section (docs/scenarios.md "Keys", `initial.*`).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <map>
#include <pushbench/sdk/config.hpp>
#include <string>

namespace pb::host {

struct InitialSettings {
  Eigen::Vector3d base_position = Eigen::Vector3d(0, 0, 1);  // [m] world
  Eigen::Quaterniond base_orientation = Eigen::Quaterniond::Identity();
  std::map<std::string, double> q;  // [rad] by joint name; missing joints start at 0
  std::map<std::string, int> q_line;  // YAML line of each entry (0 = unknown), for messages
};

InitialSettings parseInitial(const pb::config::Value& initial);

}  // namespace pb::host
