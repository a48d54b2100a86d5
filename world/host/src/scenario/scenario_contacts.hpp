// The `contacts:` section (docs/scenarios.md "Keys", `contacts.*`).
#pragma once

#include <pushbench/sdk/config.hpp>
#include <string>
#include <vector>

namespace pb::host {

struct ContactSettings {
  std::vector<std::string> frames;                // the robot's contact frames, handed to the controller
  std::vector<std::string> allowed_ground_links;  // links besides the feet that may touch the ground
};

ContactSettings parseContacts(const pb::config::Value& contacts);

}  // namespace pb::host
