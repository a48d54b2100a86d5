// The controller configuration keys of a scenario (docs/scenarios.md
// "Keys", `controller*`): `controller_config` (every controller),
// `controller_configs` (per controller name, `default` for the others) and
// the `controller:` map deep-merged over each.
#pragma once

#include <map>
#include <pushbench/sdk/config.hpp>
#include <string>

#include "pushbench/host/scenario/scenario.hpp"

namespace pb::host {

// By controller name; "default" is always present (with no file: the
// `controller:` map alone). Relative paths resolve against `base_dir`.
std::map<std::string, ControllerConfig> parseControllerConfigs(const pb::config::Value& root, const std::string& base_dir);

}  // namespace pb::host
